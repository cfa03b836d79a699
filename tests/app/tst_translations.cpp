// Translations: every tr() string of app/ and widgets/ (found by running lupdate on the sources
// into a temporary file) has a finished German and French translation in translations/*.ts, with
// the same placeholders; the embedded .qm files translate each one; switching the language at run
// time changes visible texts (a button, a menu title, a log tab), and --lang is parsed.
#include <QAction>
#include <QDomDocument>
#include <QFile>
#include <QMenu>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTabBar>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <QTranslator>

#include "kestrel/station/main_window.h"
#include "kestrel/station/options.h"
#include "kestrel/station/pilot/control_panel.h"
#include "kestrel/station/pilot/station_controls.h"
#include "kestrel/station/translations.h"
#include "kestrel/widgets/message_log_view.h"
#include "kestrel/widgets/rllc_console.h"
#include "recording_link.h"

using namespace kestrel::station;

namespace {

struct Message {
    QString context, source, comment;
    bool numerus = false;
    QString type;              // "", "unfinished", "vanished", "obsolete"
    QStringList translations;  // one, or the numerus forms
};

std::vector<Message> parseTs(const QString& path, QString* error) {
    QFile f(path);
    std::vector<Message> out;
    if (!f.open(QIODevice::ReadOnly)) {
        *error = QStringLiteral("cannot open %1").arg(path);
        return out;
    }
    QDomDocument doc;
    if (!doc.setContent(&f)) {
        *error = QStringLiteral("%1 is not XML").arg(path);
        return out;
    }
    for (QDomElement ctx = doc.documentElement().firstChildElement(QStringLiteral("context"));
         !ctx.isNull(); ctx = ctx.nextSiblingElement(QStringLiteral("context"))) {
        const QString name = ctx.firstChildElement(QStringLiteral("name")).text();
        for (QDomElement m = ctx.firstChildElement(QStringLiteral("message")); !m.isNull();
             m = m.nextSiblingElement(QStringLiteral("message"))) {
            Message msg;
            msg.context = name;
            msg.source = m.firstChildElement(QStringLiteral("source")).text();
            msg.comment = m.firstChildElement(QStringLiteral("comment")).text();
            msg.numerus = m.attribute(QStringLiteral("numerus")) == QLatin1String("yes");
            const QDomElement tr = m.firstChildElement(QStringLiteral("translation"));
            msg.type = tr.attribute(QStringLiteral("type"));
            if (msg.numerus) {
                for (QDomElement nf = tr.firstChildElement(QStringLiteral("numerusform"));
                     !nf.isNull(); nf = nf.nextSiblingElement(QStringLiteral("numerusform")))
                    msg.translations << nf.text();
            } else {
                msg.translations << tr.text();
            }
            out.push_back(msg);
        }
    }
    return out;
}

QStringList placeholders(const QString& text) {
    static const QRegularExpression re(QStringLiteral("%(\\d|n)"));
    QStringList out;
    for (auto it = re.globalMatch(text); it.hasNext();)
        out << it.next().captured(0);
    out.sort();
    return out;
}

}  // namespace

class TestTranslations : public QObject {
    Q_OBJECT
  private:
    std::vector<Message> sources_;  // what lupdate finds in the sources now

  private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString ts = dir.filePath(QStringLiteral("sources.ts"));
        QProcess lupdate;
        lupdate.start(QStringLiteral(KESTREL_LUPDATE),
                      {QStringLiteral(KESTREL_SOURCE_DIR "/app"),
                       QStringLiteral(KESTREL_SOURCE_DIR "/widgets"),
                       // The headers' namespaces give the contexts (kestrel::station::TcpLink):
                       // lupdate finds a source's headers only on the include path.
                       QStringLiteral("-I"), QStringLiteral(KESTREL_SOURCE_DIR "/app/include"),
                       QStringLiteral("-I"), QStringLiteral(KESTREL_SOURCE_DIR "/widgets/include"),
                       QStringLiteral("-ts"), ts, QStringLiteral("-locations"),
                       QStringLiteral("none"), QStringLiteral("-silent")});
        QVERIFY(lupdate.waitForFinished(60000));
        QVERIFY2(lupdate.exitCode() == 0, lupdate.readAllStandardError().constData());
        QString error;
        sources_ = parseTs(ts, &error);
        QVERIFY2(error.isEmpty(), qPrintable(error));
        QVERIFY(sources_.size() > 150);  // the station really has that many strings
    }

    void tsFilesAreCompleteAndFinished_data() {
        QTest::addColumn<QString>("language");
        QTest::newRow("de") << QStringLiteral("de");
        QTest::newRow("fr") << QStringLiteral("fr");
    }
    void tsFilesAreCompleteAndFinished() {
        QFETCH(QString, language);
        QString error;
        const auto ts = parseTs(
            QStringLiteral(KESTREL_SOURCE_DIR "/translations/kestrel_%1.ts").arg(language), &error);
        QVERIFY2(error.isEmpty(), qPrintable(error));
        QStringList problems;
        for (const Message& m : ts) {
            if (m.type == QLatin1String("unfinished"))
                problems << QStringLiteral("unfinished: %1 / %2").arg(m.context, m.source);
        }
        for (const Message& s : sources_) {
            const auto it = std::find_if(ts.begin(), ts.end(), [&](const Message& m) {
                return m.context == s.context && m.source == s.source && m.comment == s.comment;
            });
            if (it == ts.end()) {
                problems << QStringLiteral("missing: %1 / %2").arg(s.context, s.source);
                continue;
            }
            if (!it->type.isEmpty()) {
                problems << QStringLiteral("%1: %2 / %3").arg(it->type, s.context, s.source);
                continue;
            }
            for (const QString& t : it->translations) {
                if (t.isEmpty()) {
                    problems << QStringLiteral("empty: %1 / %2").arg(s.context, s.source);
                } else if (placeholders(t) != placeholders(s.source)) {
                    problems << QStringLiteral("placeholders differ: %1 / %2 → %3")
                                    .arg(s.context, s.source, t);
                }
            }
        }
        QVERIFY2(problems.isEmpty(), qPrintable(problems.join(QLatin1Char('\n'))));
    }

    void embeddedQmTranslatesEverySource_data() { tsFilesAreCompleteAndFinished_data(); }
    void embeddedQmTranslatesEverySource() {
        QFETCH(QString, language);
        QTranslator translator;
        QVERIFY(translator.load(Translations::resourcePath(language)));
        QStringList untranslated;
        for (const Message& s : sources_) {
            const QByteArray ctx = s.context.toUtf8();
            const QByteArray src = s.source.toUtf8();
            const QByteArray comment = s.comment.toUtf8();
            for (int n : s.numerus ? std::vector<int>{1, 5} : std::vector<int>{-1}) {
                if (translator
                        .translate(ctx.constData(), src.constData(),
                                   comment.isEmpty() ? nullptr : comment.constData(), n)
                        .isEmpty())
                    untranslated << QStringLiteral("%1 / %2").arg(s.context, s.source);
            }
        }
        QVERIFY2(untranslated.isEmpty(), qPrintable(untranslated.join(QLatin1Char('\n'))));
    }

    void switchingChangesVisibleTexts() {
        RecordingLink link;
        MainWindow w(link, nullptr, {.gamepad = false});
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QToolButton* takeoff = w.controlPanel()->button(StationControls::TakeOff);
        const int general = kestrel::widgets::messageTabIndex(QStringLiteral("general"));
        QTabBar* tabs = w.messageLog()->tabBar();
        QCOMPARE(takeoff->text(), QStringLiteral("Take off"));
        QCOMPARE(w.vehicleMenu()->title(), QStringLiteral("&Vehicle"));
        QVERIFY(tabs->tabText(general).startsWith(QStringLiteral("General")));

        QVERIFY(w.setLanguage(QStringLiteral("de")));
        QCOMPARE(w.translations().language(), QStringLiteral("de"));
        QCOMPARE(takeoff->text(), QStringLiteral("Starten"));
        QCOMPARE(w.vehicleMenu()->title(), QStringLiteral("&Fahrzeug"));
        QTRY_VERIFY(tabs->tabText(general).startsWith(QStringLiteral("Allgemein")));
        QVERIFY(w.windowTitle().contains(QStringLiteral("nicht verbunden")));

        // From the Language menu, as the operator does it.
        QAction* french = nullptr;
        for (QAction* a : w.languageMenu()->actions())
            if (a->data().toString() == QLatin1String("fr")) french = a;
        QVERIFY(french);
        french->trigger();
        QCOMPARE(takeoff->text(), QStringLiteral("Décoller"));
        QCOMPARE(w.vehicleMenu()->title(), QStringLiteral("&Véhicule"));
        QTRY_VERIFY(tabs->tabText(general).startsWith(QStringLiteral("Général")));
        QVERIFY(french->isChecked());

        QVERIFY(w.setLanguage(QStringLiteral("en")));
        QCOMPARE(takeoff->text(), QStringLiteral("Take off"));
        QTRY_VERIFY(tabs->tabText(general).startsWith(QStringLiteral("General")));
        QVERIFY(!w.setLanguage(QStringLiteral("xx")));
        QCOMPARE(w.translations().language(), QStringLiteral("en"));
    }

    void languageOption() {
        const ParsedOptions de = parseOptions(
            {QStringLiteral("kestrel-station"), QStringLiteral("--lang"), QStringLiteral("de")});
        QVERIFY(de.options);
        QCOMPARE(de.options->language, QStringLiteral("de"));
        const ParsedOptions bad = parseOptions(
            {QStringLiteral("kestrel-station"), QStringLiteral("--lang"), QStringLiteral("xx")});
        QVERIFY(!bad.options);
        QVERIFY(bad.error.contains(QStringLiteral("xx")));
    }
};

QTEST_MAIN(TestTranslations)
#include "tst_translations.moc"
