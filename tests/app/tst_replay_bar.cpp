// ReplayBar drives a ReplayLink: slider seeks, speed box sets the speed, play runs to the end and
// comes back off, next message jumps to the following MSG, step pauses; and the station window
// runs on the replay (`--replay`'s wiring).
#include <QAction>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSignalSpy>
#include <QSlider>
#include <QTemporaryDir>
#include <QtTest>

#include "kestrel/protocol/blackbox/log_writer.h"
#include "kestrel/protocol/message.h"
#include "kestrel/protocol/telemetry.h"
#include "kestrel/station/link/replay_link.h"
#include "kestrel/station/logs/replay_bar.h"
#include "kestrel/station/main_window.h"
#include "kestrel/station/options.h"

namespace bb = kestrel::protocol::blackbox;
using namespace kestrel::station;

namespace {

// One pilot session: TEL every 0.1 s for 2 s, MSGs at 0.5 s and 1.5 s.
QString writeLog(const QTemporaryDir& dir) {
    const std::string path = dir.filePath("kestrel-20261214-120000.kbb").toStdString();
    std::string error;
    auto w = bb::LogWriter::create(path, {"", 0, "test", "", 0, ""}, {}, &error);
    if (!w) qFatal("%s", error.c_str());
    auto out = [&](double t, const std::string& line) {
        w->append(bb::RllcRecord{t, 1, "out", line});
    };
    out(0.0, "HELLO RLLC/1 kestrel-onboard test");
    out(0.0, "OK pilot");
    for (int k = 0; k <= 20; ++k) {
        kestrel::rllc::Telemetry tel;
        tel.t = 0.1 * k;
        tel.z = 0.05 * k;
        out(0.1 * k, kestrel::rllc::formatLine(kestrel::rllc::toMessage(tel)));
        if (k == 5) out(0.5, "MSG info Control take-off");
        if (k == 15) out(1.5, "MSG warning Safety low battery");
    }
    w->commit();
    w->close(2.0);
    return QString::fromStdString(path);
}

}  // namespace

class TestReplayBar : public QObject {
    Q_OBJECT
  private slots:
    void barDrivesTheReplay() {
        QTemporaryDir dir;
        ReplayLink link;
        QString error;
        QVERIFY2(link.load(writeLog(dir), std::nullopt, &error), qPrintable(error));
        ReplayBar bar(link);
        link.open();
        QVERIFY(bar.positionLabel()->text().contains(QStringLiteral("2.0 s")));

        bar.slider()->setSliderPosition(ReplayBar::kSliderSteps / 2);
        bar.slider()->triggerAction(QAbstractSlider::SliderMove);
        QVERIFY2(std::abs(link.position() - 1.0) < 0.01,
                 qPrintable(QString::number(link.position())));
        QVERIFY(bar.positionLabel()->text().startsWith(QStringLiteral("1.0 /")));

        bar.speedBox()->setValue(2.5);
        QCOMPARE(link.speed(), 2.5);

        link.seek(0.0);
        bar.nextMessageAction()->trigger();
        QVERIFY2(std::abs(link.position() - 0.5) < 1e-9,
                 qPrintable(QString::number(link.position())));
        bar.nextMessageAction()->trigger();
        QVERIFY(std::abs(link.position() - 1.5) < 1e-9);
        bar.nextMessageAction()->trigger();  // none after: stays
        QVERIFY(std::abs(link.position() - 1.5) < 1e-9);

        bar.speedBox()->setValue(10.0);
        bar.playAction()->trigger();
        QVERIFY(link.playing());
        QTRY_VERIFY_WITH_TIMEOUT(!link.playing(), 5000);  // reached the end
        QTRY_VERIFY_WITH_TIMEOUT(!bar.playAction()->isChecked(), 2000);
        QCOMPARE(bar.slider()->value(), ReplayBar::kSliderSteps);

        link.seek(0.2);
        bar.playAction()->trigger();
        bar.stepAction()->trigger();
        QVERIFY(!link.playing());
        QVERIFY(!bar.playAction()->isChecked());
    }

    void windowRunsOnTheReplay() {
        QTemporaryDir dir;
        ReplayLink link;
        QVERIFY(link.load(writeLog(dir), std::nullopt, nullptr));
        MainWindowOptions options;
        options.gamepad = false;
        MainWindow window(link, nullptr, options);
        QSignalSpy tel(&link, &Link::telemetryReceived);
        link.open();
        link.seek(2.0);
        QCOMPARE(tel.count(), 21);
        QVERIFY(!link.send(QStringLiteral("TAKEOFF 1.0")));  // nothing reaches a vehicle
    }

    void commandLine() {
        const auto ok = parseOptions({QStringLiteral("kestrel-station"), QStringLiteral("--replay"),
                                      QStringLiteral("a.kbb"), QStringLiteral("--replay-session"),
                                      QStringLiteral("3")});
        QVERIFY2(ok.options, qPrintable(ok.error));
        QCOMPARE(ok.options->replay_log, QStringLiteral("a.kbb"));
        QCOMPARE(ok.options->replay_session.value_or(-1), qint64(3));
        const auto both =
            parseOptions({QStringLiteral("kestrel-station"), QStringLiteral("--replay"),
                          QStringLiteral("a.kbb"), QStringLiteral("--sim")});
        QVERIFY(!both.options);
        const auto orphan = parseOptions({QStringLiteral("kestrel-station"),
                                          QStringLiteral("--replay-session"), QStringLiteral("3")});
        QVERIFY(!orphan.options);
    }
};

QTEST_MAIN(TestReplayBar)
#include "tst_replay_bar.moc"
