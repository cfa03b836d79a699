// The inspector's flight-log side (issue 8 §2, §4): a black-box log written here opens in the
// second view with its cloud, path and dose samples, and colouring by dose rate gives each point
// the rate measured nearest it (legend and hottest spot shown); ToolJob's progress protocol, its
// failure report and its cancel, against a scripted child; and, when kestrel-onboard and
// kestrel-tool are built, the real dense post-processing of a simulated flight's log from the
// window — its progress, its cancel (nothing changes) and its result (more points than the log's
// re-projected cloud, exported as PLY, PCD and CSV and read back identically). Offscreen.
#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QProcess>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "dose_sources_json.h"
#include "kestrel/station/inspector/dose_sources_overlay.h"
#include "kestrel/station/inspector/inspector_window.h"
#include "kestrel/station/inspector/tool_job.h"
#include "kestrel/widgets/cloud_file.h"
#include "kestrel/widgets/cloud_view.h"
#include "kestrel/widgets/colour_legend.h"
#include "recording_link.h"
#include "short_flight_log.h"

using namespace kestrel;
using namespace kestrel::station;

namespace {

QString writeLog(const QString& dir, bool with_dose) {
    return writeShortFlightLog(dir + QStringLiteral("/flight.kbb"), with_dose);
}

QString toolDouble() {
    return QFINDTESTDATA("tool_double.sh");
}

// A stand-in for kestrel-tool that records its arguments in DIR/args.txt, then runs `body`.
QString scriptedTool(const QString& dir, const QByteArray& body) {
    const QString path = dir + QStringLiteral("/tool.sh");
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly)) qFatal("cannot write %s", qPrintable(path));
    f.write("#!/bin/sh\necho \"$@\" > '" + dir.toUtf8() + "/args.txt'\n" + body + "\n");
    f.close();
    f.setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
    return path;
}

}  // namespace

class TestInspectorLog : public QObject {
    Q_OBJECT
  private slots:
    void parsesTheToolsProgressLines() {
        auto p = parseToolLine("progress 3 10");
        QVERIFY(p && p->kind == ToolLine::Kind::Progress && p->done == 3 && p->total == 10);
        p = parseToolLine("stage filter");
        QVERIFY(p && p->kind == ToolLine::Kind::Stage && p->stage == QStringLiteral("filter"));
        for (const char* bad : {"progress 11 10", "progress -1 10", "progress 1", "progress a b",
                                "progress 1 2 3", "stage", "postprocess: 12 sweeps", ""})
            QVERIFY2(!parseToolLine(bad), bad);
    }

    void toolJobReportsProgressFailureAndCancel() {
        ToolJob job;
        QSignalSpy progress(&job, &ToolJob::progress), stage(&job, &ToolJob::stage),
            finished(&job, &ToolJob::finished), failed(&job, &ToolJob::failed),
            cancelled(&job, &ToolJob::cancelled);
        QVERIFY(job.start(toolDouble(), {QStringLiteral("ok")}));
        QVERIFY(finished.wait(5000));
        QCOMPARE(progress.count(), 3);
        QCOMPARE(progress.last().at(0).toLongLong(), 2);
        QCOMPARE(stage.count(), 1);
        QCOMPARE(job.output(), QStringLiteral("postprocess: 2 sweeps\n"));
        QVERIFY(failed.isEmpty() && cancelled.isEmpty());

        QVERIFY(job.start(toolDouble(), {QStringLiteral("fail")}));
        QVERIFY(failed.wait(5000));
        const QString why = failed.last().at(0).toString();
        QVERIFY2(why.contains(QStringLiteral("code 3")) && why.contains(QStringLiteral("damaged")),
                 qPrintable(why));

        QVERIFY(job.start(toolDouble(), {QStringLiteral("slow")}));
        QVERIFY(progress.wait(5000));
        QVERIFY(!job.start(toolDouble(), {QStringLiteral("ok")}));  // one at a time
        QElapsedTimer timer;
        timer.start();
        job.cancel();
        QVERIFY(cancelled.wait(5000));
        QVERIFY(timer.elapsed() < 3000);
        QVERIFY(!job.running());
        QCOMPARE(finished.count(), 1);  // the cancelled run did not finish

        QVERIFY(!job.start(QStringLiteral("/nonexistent/kestrel-tool"), {}));
        QVERIFY(failed.last().at(0).toString().contains(QStringLiteral("/nonexistent")));
    }

    void flightLogOpensWithItsPathAndDose() {
        RecordingLink link;
        InspectorWindow w(link);
        QTemporaryDir dir;
        QString error;
        QVERIFY2(w.openFlightLog(writeLog(dir.path(), true), &error), qPrintable(error));
        widgets::CloudView& v = *w.fileView();
        QCOMPARE(v.pointCount(), std::size_t(11));  // one return per scan, t = 0, 2, …, 20 s
        QVERIFY(v.pathLength() > 50);
        QVERIFY(w.flightLogHasDose());
        QCOMPARE(v.doseField().maxRate(), 40.0);
        // Each return lies 1 m ahead of the vehicle, on the path's line: the nearest sample is the
        // one taken there (every 2 cm), so its rate is 10 µSv/h per metre of the point's x.
        const auto pts = v.points();
        for (std::size_t i = 0; i < pts.size(); ++i) {
            const double expected = pts[i][0] <= 4.0 ? 10.0 * pts[i][0] : 40.0;
            if (pts[i][0] <= 4.0 + 1e-6)
                QVERIFY2(std::abs(v.pointDose(i) - expected) < 0.15,
                         qPrintable(QStringLiteral("%1: %2").arg(pts[i][0]).arg(v.pointDose(i))));
            else if (pts[i][0] < 4.0 + widgets::DoseField::kDefaultReachM)
                QCOMPARE(v.pointDose(i), 40.0);  // beyond the path's end, within reach
        }
        // Colour by dose: both views, the legend over the flight's range, the hottest spot listed.
        w.colourBox()->setCurrentIndex(2);
        QCOMPARE(v.colourMode(), widgets::CloudView::ColourMode::Dose);
        QCOMPARE(w.view()->colourMode(), widgets::CloudView::ColourMode::Dose);
        QCOMPARE(w.legend()->title(), QStringLiteral("Dose rate"));
        // The automatic range: 0 to the hottest rate (40) rounded up to a nice number.
        QVERIFY(w.doseRangeAuto());
        QCOMPARE(w.legend()->low(), 0.0);
        QCOMPARE(w.legend()->high(), 50.0);
        QCOMPARE(v.doseHigh(), 50.0);
        QCOMPARE(w.view()->doseHigh(), 50.0);
        QCOMPARE(w.doseHighBox()->value(), 50.0);
        // The log's hot spots are marked on its cloud, the hottest first and highlighted.
        const auto hot = v.markers(QLatin1String(InspectorWindow::kHotSpotSet));
        QVERIFY(!hot.empty());
        QCOMPARE(hot[0].position, Eigen::Vector3d(4, 0, 1));
        QVERIFY(hot[0].highlighted);
        QVERIFY2(hot[0].text.contains(QStringLiteral("40.00 µSv/h")) &&
                     hot[0].text.contains(QStringLiteral("(4.00, 0.00, 1.00) m")),
                 qPrintable(hot[0].text));
        QVERIFY(w.view()->markers(QLatin1String(InspectorWindow::kHotSpotSet)).empty());
        QVERIFY2(
            w.fileLabel()->text().contains(QStringLiteral("40.00 µSv/h at (4.00, 0.00, 1.00)")),
            qPrintable(w.fileLabel()->text()));
        QVERIFY(w.postprocessAction()->isEnabled());
        w.colourBox()->setCurrentIndex(0);
        QCOMPARE(w.legend()->title(), QStringLiteral("Height"));

        // A flight without the dosimeter: no field, said so.
        QTemporaryDir dir2;
        QVERIFY(w.openFlightLog(writeLog(dir2.path(), false), &error));
        QVERIFY(!w.flightLogHasDose());
        QVERIFY(v.doseField().empty());
        QVERIFY(std::isnan(v.pointDose(0)));
        QVERIFY(w.fileLabel()->text().contains(QStringLiteral("No dose rate recorded")));
        QVERIFY(v.markers(QLatin1String(InspectorWindow::kHotSpotSet)).empty());
        // Not a log: the reason, the view unchanged.
        QVERIFY(!w.openFlightLog(dir.filePath(QStringLiteral("missing.kbb")), &error));
        QVERIFY(!error.isEmpty());
        QCOMPARE(v.pointCount(), std::size_t(11));
        // Post-processing needs a log; a cloud file is not one.
        const QString cloud = dir.filePath(QStringLiteral("c.ply"));
        std::string why;
        QVERIFY(
            widgets::writeCloud(cloud.toStdString(), widgets::CloudFormat::Ply, {{1, 2, 3}}, &why));
        QVERIFY(w.openCloud(cloud, &error));
        QVERIFY(!w.startPostprocess(&error));
        QVERIFY(error.contains(QStringLiteral("flight log")));
    }

    // A log with dose readings has its sources estimated by the tool while it is shown: the
    // markers (activity ± σ) and the 95 % ellipsoids on its view, the state under its title;
    // opening a cloud removes them; a failing tool, or one whose output is not the estimate,
    // is said so and shows nothing.
    void doseSourcesOfAFlightLogAreShownOnItsView() {
        RecordingLink link;
        InspectorWindow w(link);
        QTemporaryDir dir;
        const QString log = writeLog(dir.path(), true);
        w.setToolPath(
            scriptedTool(dir.path(), QByteArray("sleep 0.3; echo '") + kDoseSourcesJson + "'"));
        QString error;
        QVERIFY2(w.openFlightLog(log, &error), qPrintable(error));
        DoseSourcesOverlay& sources = *w.doseSources();
        QVERIFY(sources.running());
        QVERIFY2(w.fileLabel()->text().contains(QStringLiteral("locating")),
                 qPrintable(w.fileLabel()->text()));
        QTRY_VERIFY_WITH_TIMEOUT(!sources.running(), 10000);
        QFile args(dir.filePath(QStringLiteral("args.txt")));
        QVERIFY(args.open(QIODevice::ReadOnly));
        QCOMPARE(args.readAll().trimmed(), ("dose-sources " + log + " --json").toUtf8());
        QVERIFY(sources.result());
        QCOMPARE(sources.result()->sources.size(), 2u);
        QVERIFY2(w.fileLabel()->text().contains(QStringLiteral("2 found (model chosen by QBIC)")),
                 qPrintable(w.fileLabel()->text()));
        widgets::CloudView& v = *w.fileView();
        const auto markers = v.markers(QLatin1String(DoseSourcesOverlay::kMarkerSet));
        QCOMPARE(markers.size(), 2u);
        QCOMPARE(markers[0].position, Eigen::Vector3d(3.5, 1.0, 0.5));
        QVERIFY(markers[0].highlighted);
        QVERIFY2(markers[0].text == QStringLiteral("source 1\n412.3 ± 9.9 µSv/h at 1 m"),
                 qPrintable(markers[0].text));
        QVERIFY2(markers[1].text == QStringLiteral("source 2\n3.2 µSv/h at 1 m"),
                 qPrintable(markers[1].text));
        QCOMPARE(markers[0].colour, DoseSourcesOverlay::colour());
        // The first source's ellipsoid (its axes as the tool gave them); none for the second.
        QCOMPARE(v.ellipsoids().size(), 1u);
        const widgets::CloudEllipsoid& e = v.ellipsoids()[0];
        QCOMPARE(e.centre, Eigen::Vector3d(3.5, 1.0, 0.5));
        QCOMPARE(e.semi_axes, Eigen::Vector3d(0.6, 0.15, 0.1));
        QCOMPARE(Eigen::Vector3d(e.axes.col(0)), Eigen::Vector3d(0, 0, 1));
        QCOMPARE(Eigen::Vector3d(e.axes.col(1)), Eigen::Vector3d(1, 0, 0));
        // The hot spots stay beside them.
        QVERIFY(!v.markers(QLatin1String(InspectorWindow::kHotSpotSet)).empty());

        // Opening a cloud file removes them.
        const QString cloud = dir.filePath(QStringLiteral("c.ply"));
        std::string why;
        QVERIFY(
            widgets::writeCloud(cloud.toStdString(), widgets::CloudFormat::Ply, {{1, 2, 3}}, &why));
        QVERIFY(w.openCloud(cloud, &error));
        QVERIFY(v.markers(QLatin1String(DoseSourcesOverlay::kMarkerSet)).empty());
        QVERIFY(v.ellipsoids().empty());
        QVERIFY(sources.status().isEmpty());

        // A tool that fails: the reason, nothing shown.
        w.setToolPath(
            scriptedTool(dir.path(), "echo 'the log holds no dose readings' >&2; exit 1"));
        QVERIFY(w.openFlightLog(log, &error));
        QTRY_VERIFY_WITH_TIMEOUT(!sources.running(), 10000);
        QVERIFY2(sources.status().contains(QStringLiteral("not estimated")) &&
                     sources.status().contains(QStringLiteral("no dose readings")),
                 qPrintable(sources.status()));
        QVERIFY(w.fileLabel()->text().contains(sources.status()));
        QVERIFY(v.markers(QLatin1String(DoseSourcesOverlay::kMarkerSet)).empty());
        // Output that is not the estimate.
        w.setToolPath(scriptedTool(dir.path(), "echo 'not json'"));
        QVERIFY(w.openFlightLog(log, &error));
        QTRY_VERIFY_WITH_TIMEOUT(!sources.running(), 10000);
        QVERIFY2(sources.status().contains(QStringLiteral("the tool's output")),
                 qPrintable(sources.status()));
        QVERIFY(!sources.result());
        QVERIFY(v.ellipsoids().empty());
        // A log opened while a run goes on replaces it: the old run reports nothing.
        w.setToolPath(
            scriptedTool(dir.path(), QByteArray("sleep 2; echo '") + kDoseSourcesJson + "'"));
        QVERIFY(w.openFlightLog(log, &error));
        QVERIFY(sources.running());
        w.setToolPath(scriptedTool(dir.path(), "exit 1"));
        QVERIFY(w.openFlightLog(log, &error));
        QTRY_VERIFY_WITH_TIMEOUT(!sources.running(), 10000);
        QTest::qWait(2200);  // beyond the first run's end
        QVERIFY(!sources.result());
        QVERIFY(v.markers(QLatin1String(DoseSourcesOverlay::kMarkerSet)).empty());
        // A log without dose readings: no run, no state.
        QTemporaryDir dir2;
        QVERIFY(w.openFlightLog(writeLog(dir2.path(), false), &error));
        QVERIFY(!sources.running());
        QVERIFY(sources.status().isEmpty());
    }

#if defined(KESTREL_TOOL_PATH) && defined(KESTREL_ONBOARD_PATH)
    void postprocessesARealFlightFromTheWindow() {
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("logs")));
        QFile mission(dir.filePath(QStringLiteral("short.rllc")));
        QVERIFY(mission.open(QIODevice::WriteOnly));
        mission.write("TAKEOFF 1.0\nWAIT reached\nGOTO 1.5 0.5 1.3\nWAIT reached\nLAND\n");
        mission.close();
        QProcess onboard;
        onboard.start(
            QStringLiteral(KESTREL_ONBOARD_PATH),
            {QStringLiteral("--sim"), QStringLiteral("arena"), QStringLiteral("--mission"),
             mission.fileName(), QStringLiteral("--headless"), QStringLiteral("--speed"),
             QStringLiteral("max"), QStringLiteral("--seed"), QStringLiteral("2"),
             QStringLiteral("--blackbox"), dir.filePath(QStringLiteral("logs"))});
        QVERIFY(onboard.waitForFinished(90000));
        QCOMPARE(onboard.exitCode(), 0);
        const QStringList logs =
            QDir(dir.filePath(QStringLiteral("logs"))).entryList({QStringLiteral("*.kbb")});
        QCOMPARE(logs.size(), 1);

        RecordingLink link;
        InspectorWindow w(link);
        w.setToolPath(QStringLiteral(KESTREL_TOOL_PATH));
        QString error;
        QVERIFY2(w.openFlightLog(dir.filePath(QStringLiteral("logs/") + logs.front()), &error),
                 qPrintable(error));
        const std::size_t log_points = w.fileView()->pointCount();
        const auto before = w.fileView()->points();
        QSignalSpy ended(&w, &InspectorWindow::jobEnded);

        // Cancel at the first progress report: nothing changes, the job is gone.
        QVERIFY2(w.startPostprocess(&error), qPrintable(error));
        QVERIFY(w.jobRunning());
        QVERIFY(!w.startPostprocess(&error));  // one at a time
        QTRY_VERIFY_WITH_TIMEOUT(w.progressBar()->value() > 0 || !w.jobRunning(), 30000);
        QVERIFY(w.jobRunning());
        w.cancelButton()->click();
        QVERIFY(ended.wait(5000));
        QCOMPARE(ended.last().at(0).toBool(), false);
        QVERIFY(ended.last().at(1).toString().contains(QStringLiteral("cancelled")));
        QVERIFY(!w.jobRunning());
        QCOMPARE(w.fileView()->points(), before);

        // Run to the end: the dense cloud replaces the log's, with more points.
        QVERIFY(w.startPostprocess(&error));
        QVERIFY(ended.wait(150000));
        QVERIFY2(ended.last().at(0).toBool(), qPrintable(ended.last().at(1).toString()));
        QCOMPARE(w.progressBar()->isVisible(), false);
        const std::size_t dense = w.fileView()->pointCount();
        QVERIFY2(dense > log_points,
                 qPrintable(QStringLiteral("%1 vs %2").arg(dense).arg(log_points)));
        QVERIFY(w.fileView()->pathLength() > 0);  // the log's path stays
        const auto pts = w.fileView()->points();
        for (const char* name : {"dense.ply", "dense.pcd", "dense.csv"}) {
            const QString out = dir.filePath(QLatin1String(name));
            QVERIFY2(w.exportOpenedCloud(out, &error), qPrintable(error));
            std::string why;
            const auto back = widgets::readCloud(out.toStdString(), &why);
            QVERIFY2(back, why.c_str());
            QVERIFY2(*back == pts, name);
        }
    }
#endif
};

QTEST_MAIN(TestInspectorLog)
#include "tst_inspector_log.moc"
