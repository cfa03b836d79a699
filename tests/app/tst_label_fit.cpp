// Issue 21 §5: at the station's default window size every instrument label is readable, in each
// of the three languages. The window is built as on a first start (no saved geometry: its default
// size), in the language a previous session saved, and shown offscreen. Then:
//   - every visible one-line QLabel of the window's upper half (instruments, map, state column)
//     has the room its text needs (QLabel clips, it does not elide);
//   - the warning lights' painted labels ("Warning (3)", "Avertissement (999)") fit the rectangle
//     they are drawn (and clipped) in, with counts of one and of three digits.
#include <QLabel>
#include <QSettings>
#include <QSplitter>
#include <QStandardPaths>
#include <QTest>

#include "kestrel/station/main_window.h"
#include "kestrel/station/translations.h"
#include "kestrel/widgets/warning_lights.h"
#include "recording_link.h"

using namespace kestrel::station;
using kestrel::widgets::MessageLevel;
using kestrel::widgets::WarningLights;

namespace {

// A label's problem, or an empty string when its text fits.
QString labelProblem(const QLabel* label) {
    const QString text = label->text();
    if (text.isEmpty() || label->wordWrap() || Qt::mightBeRichText(text)) return {};
    const QFontMetrics fm = label->fontMetrics();
    const QRect room = label->contentsRect();
    const int need = fm.horizontalAdvance(text);
    if (need <= room.width() && fm.height() <= room.height()) return {};
    return QStringLiteral("QLabel %1 '%2': needs %3x%4 px, has %5x%6")
        .arg(label->objectName(), text)
        .arg(need)
        .arg(fm.height())
        .arg(room.width())
        .arg(room.height());
}

QStringList lightProblems(const WarningLights* lights) {
    QStringList problems;
    const QFontMetrics fm = lights->fontMetrics();
    for (MessageLevel level : {MessageLevel::Warning, MessageLevel::Error, MessageLevel::Fatal}) {
        const QString text = lights->lightText(level);
        const QRect room = lights->labelRect(level);
        const int need = fm.horizontalAdvance(text);
        if (room.isValid() && need <= room.width() && fm.height() <= room.height()) continue;
        problems << QStringLiteral("warning light '%1' (elided: '%2'): needs %3x%4 px, has %5x%6")
                        .arg(text, fm.elidedText(text, Qt::ElideRight, room.width()))
                        .arg(need)
                        .arg(fm.height())
                        .arg(room.width())
                        .arg(room.height());
    }
    return problems;
}

}  // namespace

class TestLabelFit : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void init() { QSettings().clear(); }  // a first start: the default size
    void cleanup() { QSettings().clear(); }

    void instrumentLabelsFitAtTheDefaultSize_data() {
        QTest::addColumn<QString>("language");
        QTest::newRow("en") << QStringLiteral("en");
        QTest::newRow("de") << QStringLiteral("de");
        QTest::newRow("fr") << QStringLiteral("fr");
    }
    void instrumentLabelsFitAtTheDefaultSize() {
        QFETCH(QString, language);
        QSettings().setValue(QStringLiteral("ui/language"), language);
        RecordingLink link;
        MainWindow w(link, nullptr, {.gamepad = false});
        QCOMPARE(w.translations().language(), language);
        WarningLights* lights = w.lights();
        lights->setFlashTimerEnabled(false);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        // The default size (1200 x 800), not a saved one; a window whose minimum is wider grows
        // to that minimum.
        QVERIFY(!QSettings().contains(QStringLiteral("window/geometry")));
        QCOMPARE(w.height(), 800);
        QVERIFY(w.width() >= 1200);
        qInfo("%s: window %dx%d", qPrintable(language), w.width(), w.height());
        auto* upper = w.findChild<QSplitter*>(QStringLiteral("upperSplitter"));
        QVERIFY(upper);

        // What does not fit, now: the painted lights and the upper half's labels.
        auto problems = [&](const char* when) {
            QCoreApplication::processEvents();  // layouts settle after a size hint changed
            QStringList out = lightProblems(lights);
            int labels = 0;
            for (const QLabel* label : upper->findChildren<QLabel*>()) {
                if (!label->isVisible()) continue;
                ++labels;
                const QString p = labelProblem(label);
                if (!p.isEmpty()) out << p;
            }
            if (labels < 7)
                out << QStringLiteral("only %1 labels seen").arg(labels);  // telemetry's
            if (!out.isEmpty())
                out.prepend(QStringLiteral("%1, %2:").arg(language, QLatin1String(when)));
            return out.join(QLatin1Char('\n'));
        };
        QString p = problems("no messages");
        QVERIFY2(p.isEmpty(), qPrintable(p));
        for (MessageLevel level : {MessageLevel::Warning, MessageLevel::Error, MessageLevel::Fatal})
            lights->report(level);
        p = problems("one message of each level");
        QVERIFY2(p.isEmpty(), qPrintable(p));
        for (int i = 1; i < 999; ++i) {
            for (MessageLevel level :
                 {MessageLevel::Warning, MessageLevel::Error, MessageLevel::Fatal})
                lights->report(level);
        }
        QCOMPARE(lights->count(MessageLevel::Fatal), 999);
        p = problems("999 messages of each level");
        QVERIFY2(p.isEmpty(), qPrintable(p));
    }

    // Switched while the window is up (Language menu): the lights ask for the new room.
    void lightLabelsFitAfterSwitchingLanguage() {
        RecordingLink link;
        MainWindow w(link, nullptr, {.gamepad = false});
        w.lights()->setFlashTimerEnabled(false);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        for (const QString& language :
             {QStringLiteral("fr"), QStringLiteral("de"), QStringLiteral("en")}) {
            QVERIFY(w.setLanguage(language));
            // The new room is asked for with a posted layout request: give it its turn.
            QTRY_VERIFY2_WITH_TIMEOUT(lightProblems(w.lights()).isEmpty(),
                                      qPrintable(language + QStringLiteral(": ") +
                                                 lightProblems(w.lights()).join(QLatin1Char('\n'))),
                                      5000);
        }
    }
};

QTEST_MAIN(TestLabelFit)
#include "tst_label_fit.moc"
