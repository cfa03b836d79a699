// The mission report (issue 8 §3–4) from a black-box log written here with known figures: the
// analysis must find them, and the report files must be written and readable.
#include <QFile>
#include <QImage>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMenu>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QWidget>
#include <QtTest>

#include <array>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "dose_sources_json.h"
#include "kestrel/protocol/blackbox/log_writer.h"
#include "kestrel/station/logs/dose_sources_result.h"
#include "kestrel/station/logs/flight_log_analysis.h"
#include "kestrel/station/logs/flight_log_menu.h"
#include "kestrel/station/logs/label_placement.h"
#include "kestrel/station/logs/mission_report.h"
#include "kestrel/station/options.h"

using namespace kestrel::station;
namespace bb = kestrel::protocol::blackbox;

namespace {

// A 20 s flight: armed 1–19 s, setpoint (0, 0, 1), truth and estimate 0.1 m off in +x, SLAM
// fixes (0.13, 0.04) off the truth by 0.05 m, every 10th degenerate, a dose peak of 50 µSv/h at
// t = 10 s, one scan at t = 5 s with a 2 m return straight ahead, a repeated failsafe.
// with_update_ms: the fixes carry their SLAM update time (format 2): fix i took 2 + 0.5·i ms.
// mount: the header's lidar_mount (x y z yaw).
QString writeLog(const QString& dir, bool with_dose = true, bool with_update_ms = false,
                 std::array<double, 4> mount = {0, 0, 0, 0}) {
    const QString path = dir + QStringLiteral("/flight.kbb");
    bb::FlightHeader h;
    h.lidar_mount = mount;
    h.start_wall_time = "2026-12-14T10:00:00.000Z";
    h.daemon_version = "test";
    h.scenario = "unit";
    h.seed = 7;
    std::string error;
    auto w = bb::LogWriter::create(path.toStdString(), h, bb::WriterOptions{bb::SyncMode::Normal},
                                   &error);
    if (!w) qFatal("%s", error.c_str());
    for (int k = 0; k <= 2000; ++k) {
        const double t = k * 0.01;
        w->append(bb::CommandRecord{t, 0, 0, 0, 0.5, t >= 1.0 && t < 19.0});
        w->append(bb::SetpointRecord{t, 0, 0, 1, 0, 0, 0, 0});
        bb::TruthRecord tr;
        tr.t = t, tr.x = 0.1, tr.z = 1, tr.battery_percent = 90 - t, tr.collided = false;
        w->append(tr);
        w->append(bb::EstimatorRecord{t, 0.1, 0, 1, 0, 0, 0, 0, 0, 0});
        if (k % 25 == 0) {
            bb::SlamFixRecord f;
            f.t = t, f.x = 0.13, f.y = 0.04, f.z = 1, f.rms = 0.02, f.inliers = 300;
            f.degenerate = (k / 25) % 10 == 0;
            if (with_update_ms) f.update_ms = 2.0 + 0.5 * (k / 25);
            w->append(f);
        }
        if (with_dose && k % 10 == 0) w->append(bb::DoseRecord{t, k == 1000 ? 50.0 : 1.0});
        if (k == 500) {
            bb::LidarRecord scan;
            scan.t = t;
            scan.first_bearing = 0;
            scan.bearing_step = 0.01;
            scan.ranges = {2.0f, NAN, 2.0f};
            w->append(scan);
        }
        if (k == 600 || k == 700) w->append(bb::EventRecord{t, "failsafe", "link_loss", "hold"});
        // Every flag's initial value, a sonar that reports 0.08 s in (on the ground: no
        // failsafe), and an IMU lost in flight for 1.5 s.
        if (k == 0)
            for (const char* flag : {"imu_lost", "height_lost", "localisation_lost"})
                w->append(bb::EventRecord{t, "failsafe", flag,
                                          std::string(flag) == "height_lost" ? "on" : "off"});
        if (k == 8) w->append(bb::EventRecord{t, "failsafe", "height_lost", "on -> off"});
        if (k == 1200) w->append(bb::EventRecord{t, "failsafe", "imu_lost", "off -> on"});
        if (k == 1350) w->append(bb::EventRecord{t, "failsafe", "imu_lost", "on -> off"});
        if (k == 50) w->append(bb::MessageRecord{t, "warning", "checklist", "sonar not ready"});
        if (k == 800) w->append(bb::MessageRecord{t, "warning", "safety", "link lost"});
        if (k == 900) w->append(bb::MessageRecord{t, "error", "slam", "localisation error"});
        if (k % 10 == 0) w->commit();
    }
    if (!w->close(20.0)) qFatal("%s", w->lastError().c_str());
    return path;
}

}  // namespace

class TestMissionReport : public QObject {
    Q_OBJECT
  private slots:
    // The radiation plot's labels: hot spots a few pixels apart (or on one point) get labels
    // that never overlap each other or cover a marker, inside the plot.
    void labelsNeverOverlap() {
        const QRectF area(0, 0, 400, 300);
        std::vector<LabelRequest> requests;
        std::vector<QRectF> markers;
        for (const QPointF& at : {QPointF(100, 100), QPointF(100, 100), QPointF(104, 98),
                                  QPointF(108, 104), QPointF(395, 5), QPointF(200, 150)}) {
            requests.push_back({at, QSizeF(60, 14)});
            markers.push_back(QRectF(at.x() - 8, at.y() - 8, 16, 16));
        }
        // Twenty labels on one point: more than the rings hold near it.
        for (int i = 0; i < 20; ++i)
            requests.push_back({QPointF(300, 200), QSizeF(60, 14)});
        markers.push_back(QRectF(292, 192, 16, 16));
        const std::vector<QRectF> placed = placeLabels(requests, markers, area);
        QCOMPARE(placed.size(), requests.size());
        for (std::size_t i = 0; i < placed.size(); ++i) {
            QCOMPARE(placed[i].size(), requests[i].size);
            for (std::size_t j = i + 1; j < placed.size(); ++j)
                QVERIFY2(!placed[i].intersects(placed[j]),
                         qPrintable(QStringLiteral("%1 %2").arg(i).arg(j)));
        }
        // The first six found room beside their markers.
        for (std::size_t i = 0; i < 6; ++i) {
            QVERIFY(area.contains(placed[i]));
            for (const QRectF& m : markers)
                QVERIFY(!m.intersects(placed[i]));
        }
    }

    void analysisFindsTheFlightsFigures() {
        QTemporaryDir dir;
        const auto a = analyseFlightLog(writeLog(dir.path()).toStdString(), {}, nullptr);
        QVERIFY(a);
        const FlightSummary& s = a->summary;
        QVERIFY(s.has_truth);
        QVERIFY(s.ended_cleanly);
        QCOMPARE(s.scenario, std::string("unit"));
        QVERIFY(std::abs(s.flight_time_s - 18.0) < 0.02);
        QVERIFY2(std::abs(s.rmse_target_m - 0.1) < 1e-9,
                 qPrintable(QString::number(s.rmse_target_m)));
        QVERIFY(std::abs(s.max_drift_m - 0.1) < 1e-9);
        QVERIFY(std::abs(s.slam_ate_rmse_m - 0.05) < 1e-9);
        QCOMPARE(s.slam_fixes, std::size_t(81));
        QCOMPARE(s.slam_degenerate, std::size_t(9));
        QVERIFY(std::abs(s.slam_fix_interval_median_ms - 250.0) < 1e-6);
        QCOMPARE(s.scans, std::size_t(1));
        QCOMPARE(s.failsafes, (std::vector<std::string>{"link_loss", "imu_lost"}));
        QCOMPARE(s.failsafe_spans.size(), std::size_t(3));
        QVERIFY(s.failsafe_spans[0].one_shot && std::abs(s.failsafe_spans[0].t - 6.0) < 1e-9);
        QCOMPARE(s.failsafe_spans[2].name, std::string("imu_lost"));
        QVERIFY(!s.failsafe_spans[2].one_shot && !s.failsafe_spans[2].open);
        QVERIFY(std::abs(s.failsafe_spans[2].t - 12.0) < 1e-9);
        QVERIFY(std::abs(s.failsafe_spans[2].duration_s - 1.5) < 1e-9);
        // The pre-flight warning is a message of the log, not a warning of the flight.
        QCOMPARE(a->flight_problems.size(), std::size_t(2));
        QCOMPARE(s.warnings, std::size_t(1));
        QCOMPARE(s.errors, std::size_t(1));
        QVERIFY(std::abs(s.battery_end_percent - 70.0) < 1e-9);
        // The deviation points +x (actual − target) and only while airborne.
        QVERIFY(!a->deviation.empty());
        QVERIFY(a->deviation.front().t >= 1.0 && a->deviation.back().t <= 19.0 + 1e-9);
        QVERIFY(std::abs(a->deviation.front().dx - 0.1) < 1e-9);
        // Dose: the peak is the hottest spot, where the vehicle was.
        QVERIFY(s.has_dose);
        QCOMPARE(s.dose_max, 50.0);
        QVERIFY(!a->hot_spots.empty());
        QCOMPARE(a->hot_spots.front().rate, 50.0);
        QVERIFY(std::abs(a->hot_spots.front().t - 10.0) < 1e-9);
        QVERIFY(std::abs(a->hot_spots.front().p.x - 0.1) < 1e-9);
        // The scan, projected from the estimate: 2 m ahead of (0.1, 0, 1), the NaN beam skipped.
        QCOMPARE(a->cloud.size(), std::size_t(2));
        QVERIFY(std::abs(a->cloud[0].x - 2.1f) < 1e-5f && std::abs(a->cloud[0].z - 1.0f) < 1e-5f);
        // Raw velocity of motionless fixes is zero.
        QVERIFY(!a->velocity_raw.empty());
        QVERIFY(std::abs(a->velocity_raw.front().vx) < 1e-9);
    }

    void theCloudUsesTheRecordedLidarMount() {
        // A LiDAR 0.1 m ahead of the centre and 0.2 m above it, turned 90° left: the 2 m return
        // straight ahead of the sensor is 2 m to the body's left of the sensor.
        QTemporaryDir dir;
        const auto a = analyseFlightLog(
            writeLog(dir.path(), true, false, {0.1, 0, 0.2, std::numbers::pi / 2}).toStdString(),
            {}, nullptr);
        QVERIFY(a);
        QCOMPARE(a->cloud.size(), std::size_t(2));
        QVERIFY2(std::abs(a->cloud[0].x - 0.2f) < 1e-5f && std::abs(a->cloud[0].y - 2.0f) < 1e-5f &&
                     std::abs(a->cloud[0].z - 1.2f) < 1e-5f,
                 qPrintable(QStringLiteral("%1 %2 %3")
                                .arg(a->cloud[0].x)
                                .arg(a->cloud[0].y)
                                .arg(a->cloud[0].z)));
    }

    void reportFilesAreWritten() {
        QTemporaryDir dir;
        const auto a = analyseFlightLog(writeLog(dir.path()).toStdString(), {}, nullptr);
        QVERIFY(a);
        QStringList written;
        QString error;
        const QString out = dir.path() + QStringLiteral("/report");
        QVERIFY2(writeMissionReport(*a, out, ReportOptions{QSize(800, 500)}, &written, &error),
                 qPrintable(error));
        for (const char* f :
             {"summary.txt", "summary.json", "dose_spots.csv", "position.png", "plan.png",
              "deviation.png", "slam.png", "velocity.png", "radiation.png", "report.pdf"})
            QVERIFY2(written.contains(out + QLatin1Char('/') + QLatin1String(f)), f);
        for (const char* f : {"position.png", "plan.png", "radiation.png"}) {
            QImage img(out + QLatin1Char('/') + QLatin1String(f));
            QCOMPARE(img.size(), QSize(800, 500));
            // Something was drawn: not a blank page.
            int non_white = 0;
            for (int y = 0; y < img.height(); y += 4)
                for (int x = 0; x < img.width(); x += 4)
                    if (img.pixelColor(x, y) != QColor(Qt::white)) ++non_white;
            QVERIFY2(non_white > 200, f);
        }
        QFile pdf(out + QStringLiteral("/report.pdf"));
        QVERIFY(pdf.open(QIODevice::ReadOnly));
        const QByteArray bytes = pdf.readAll();
        QVERIFY(bytes.startsWith("%PDF-"));
        // The title block and the summary tables (one or two pages), then one page per figure.
        const qsizetype pages = bytes.count("/Type /Page") - bytes.count("/Type /Pages");
        QVERIFY2(pages >= 1 + 6 && pages <= 2 + 6, qPrintable(QString::number(pages)));

        // CSV numbers are the shortest that read back exactly (0.1, not 0.10000000000000001).
        QFile spots(out + QStringLiteral("/dose_spots.csv"));
        QVERIFY(spots.open(QIODevice::ReadOnly));
        const QList<QByteArray> rows = spots.readAll().split('\n');
        QVERIFY(rows.size() > 2);
        QCOMPARE(rows[1].trimmed(), QByteArray("10,0.1,0,1,50"));

        QFile json(out + QStringLiteral("/summary.json"));
        QVERIFY(json.open(QIODevice::ReadOnly));
        const QJsonObject o = QJsonDocument::fromJson(json.readAll()).object();
        QVERIFY(std::abs(o.value(QStringLiteral("rmse_target_m")).toDouble() - 0.1) < 1e-9);
        QCOMPARE(o.value(QStringLiteral("failsafes")).toArray().size(), 2);
        QCOMPARE(o.value(QStringLiteral("failsafe_events")).toArray().size(), 3);
        QFile txt(out + QStringLiteral("/summary.txt"));
        QVERIFY(txt.open(QIODevice::ReadOnly));
        const QString summary = QString::fromUtf8(txt.readAll());
        QVERIFY2(summary.contains(QStringLiteral("0 min 18 s")), qPrintable(summary));
        QVERIFY(summary.contains(QStringLiteral("50.00 µSv/h at (0.10, 0.00, 1.00) m")));
    }

    void noDoseMeansNoRadiationFigure() {
        QTemporaryDir dir;
        const auto a = analyseFlightLog(writeLog(dir.path(), false).toStdString(), {}, nullptr);
        QVERIFY(a);
        QVERIFY(!a->summary.has_dose);
        QStringList written;
        QVERIFY(writeMissionReport(*a, dir.path() + QStringLiteral("/r"),
                                   ReportOptions{QSize(400, 300)}, &written, nullptr));
        QVERIFY(!QFile::exists(dir.path() + QStringLiteral("/r/radiation.png")));
        QVERIFY(summaryText(*a).contains(QStringLiteral("dose rate: not recorded")));
    }

    void slamUpdateTimeIsSummarisedOrSaidNotRecorded() {
        QTemporaryDir dir;
        // 81 fixes taking 2.0, 2.5, …, 42.0 ms: median 22.0, nearest-rank p99 (81st) 42.0.
        const auto a =
            analyseFlightLog(writeLog(dir.path(), true, true).toStdString(), {}, nullptr);
        QVERIFY(a);
        QCOMPARE(a->summary.slam_update_recorded, std::size_t(81));
        QCOMPARE(a->summary.slam_update_median_ms, 22.0);
        QCOMPARE(a->summary.slam_update_p99_ms, 42.0);
        QCOMPARE(a->fixes[3].update_ms, 3.5);
        QVERIFY2(summaryText(*a).contains(
                     QStringLiteral("SLAM update time per fix: median 22.00 ms, p99 42.00 ms")),
                 qPrintable(summaryText(*a)));
        const QJsonObject o = QJsonDocument::fromJson(summaryJson(*a)).object();
        QCOMPARE(o.value(QStringLiteral("slam_update_p99_ms")).toDouble(), 42.0);
        QStringList written;
        QVERIFY(writeMissionReport(*a, dir.path() + QStringLiteral("/r"),
                                   ReportOptions{QSize(400, 300)}, &written, nullptr));
        QVERIFY(QFileInfo(dir.path() + QStringLiteral("/r/slam.png")).size() > 0);

        // Without the column (an older log's fixes read NaN): said, not invented.
        QTemporaryDir dir2;
        const auto old = analyseFlightLog(writeLog(dir2.path()).toStdString(), {}, nullptr);
        QVERIFY(old);
        QCOMPARE(old->summary.slam_update_recorded, std::size_t(0));
        QVERIFY(std::isnan(old->summary.slam_update_median_ms));
        QVERIFY(summaryText(*old).contains(
            QStringLiteral("SLAM update time per fix: not recorded in this log")));
        const QJsonObject o2 = QJsonDocument::fromJson(summaryJson(*old)).object();
        QVERIFY(o2.value(QStringLiteral("slam_update_median_ms")).isNull());
    }

    void aCutLogIsReportedUpToTheCut() {
        QTemporaryDir dir;
        const QString path = writeLog(dir.path());
        const QString wal = path + QStringLiteral("-wal");
        std::filesystem::resize_file(wal.toStdString(), QFileInfo(wal).size() / 2);
        const auto a = analyseFlightLog(path.toStdString(), {}, nullptr);
        QVERIFY(a);
        QVERIFY(!a->summary.ended_cleanly);
        QVERIFY2(a->summary.damage.find("incomplete") != std::string::npos,
                 a->summary.damage.c_str());
        QVERIFY(a->summary.log_span_s > 1.0 && a->summary.log_span_s < 20.0);
    }

    void badInputIsAPreciseError() {
        QTemporaryDir dir;
        std::string error;
        QVERIFY(!analyseFlightLog((dir.path() + QStringLiteral("/absent.kbb")).toStdString(), {},
                                  &error));
        QVERIFY2(error.find("absent.kbb") != std::string::npos, error.c_str());
        const QString junk = dir.path() + QStringLiteral("/junk.kbb");
        QFile f(junk);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("this is not a log\n");
        f.close();
        error.clear();
        QVERIFY(!analyseFlightLog(junk.toStdString(), {}, &error));
        QVERIFY(!error.empty());
        // An unwritable report folder: the file that failed is named.
        const auto a = analyseFlightLog(writeLog(dir.path()).toStdString(), {}, nullptr);
        QVERIFY(a);
        QString werr;
        QVERIFY(!writeMissionReport(*a, junk + QStringLiteral("/sub"), {}, nullptr, &werr));
        QVERIFY2(werr.contains(QStringLiteral("junk.kbb/sub")), qPrintable(werr));
    }

    // A dosimeter flight's report from the menu has its sources estimated by the tool first, as
    // --report does: done() comes when it is written, with them; meanwhile another report is
    // refused. A tool that fails: the report is written all the same, saying why.
    void menuReportEstimatesTheSourcesFirst() {
        QTemporaryDir dir;
        QWidget window;
        FlightLogMenu menu(&window, nullptr);
        const QString script = dir.filePath(QStringLiteral("tool.sh"));
        QFile f(script);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QByteArray("#!/bin/sh\nsleep 0.3\necho '") + kDoseSourcesJson + "'\n");
        f.close();
        f.setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
        menu.setToolPath(script);
        QSignalSpy done(&menu, &FlightLogMenu::done);
        const QString log = writeLog(dir.path());
        const QString out = dir.path() + QStringLiteral("/with-sources");
        QVERIFY(menu.writeReport(log, out));
        QCOMPARE(done.count(), 0);
        QVERIFY(menu.reportRunning());
        QVERIFY(!menu.writeReport(log, out + QStringLiteral("2")));
        QCOMPARE(done.count(), 1);
        QVERIFY(done.at(0).at(1).toString().contains(QStringLiteral("still being written")));
        QTRY_COMPARE_WITH_TIMEOUT(done.count(), 2, 10000);
        QVERIFY2(done.at(1).at(0).toBool(), qPrintable(done.at(1).at(1).toString()));
        QVERIFY(!menu.reportRunning());
        QFile summary(out + QStringLiteral("/summary.txt"));
        QVERIFY(summary.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(summary.readAll());
        QVERIFY2(
            text.contains(QStringLiteral("radiation sources (kestrel-tool dose-sources, QBIC): 2")),
            qPrintable(text));
        QVERIFY(QFile::exists(out + QStringLiteral("/dose_sources.csv")));

        menu.setToolPath(dir.filePath(QStringLiteral("absent-tool")));
        const QString out2 = dir.path() + QStringLiteral("/without");
        QVERIFY(menu.writeReport(log, out2));
        QTRY_COMPARE_WITH_TIMEOUT(done.count(), 3, 10000);
        QVERIFY(done.at(2).at(0).toBool());
        QFile summary2(out2 + QStringLiteral("/summary.txt"));
        QVERIFY(summary2.open(QIODevice::ReadOnly));
        QVERIFY(QString::fromUtf8(summary2.readAll())
                    .contains(QStringLiteral("radiation sources: not estimated (")));
    }

    void menuWritesTheReportAndSaysWhere() {
        QTemporaryDir dir;
        QWidget window;
        FlightLogMenu menu(&window, nullptr);
        QVERIFY(!menu.menu()->title().isEmpty());
        QSignalSpy done(&menu, &FlightLogMenu::done);
        const QString out = dir.path() + QStringLiteral("/menu-report");
        QVERIFY(menu.writeReport(writeLog(dir.path()), out));
        QCOMPARE(done.count(), 1);
        QVERIFY(done.at(0).at(0).toBool());
        QVERIFY(done.at(0).at(1).toString().contains(out));
        QVERIFY(QFile::exists(out + QStringLiteral("/report.pdf")));
        QVERIFY(!menu.writeReport(dir.path() + QStringLiteral("/absent.kbb"), out));
        QCOMPARE(done.count(), 2);
        QVERIFY(!done.at(1).at(0).toBool());
        QVERIFY(done.at(1).at(1).toString().contains(QStringLiteral("absent.kbb")));
    }

    // kestrel-tool dose-sources' JSON (onboard/dose/README.md) in the report: the summary, the
    // JSON, dose_sources.csv and the radiation figure's markers with their ellipses.
    void doseSourcesAreReported() {
        const QByteArray tool_json(
            R"({"readings":308,"criterion":"BIC","model_sources":2,"background_usvh":0.1651,)"
            R"("transmission_per_surface":0.2728,"sources":[{"position_m":[23.936,4.222,0.506],)"
            R"("position_sigma_m":[0.016,0.015,0.057],"ellipsoid_95_m":[0.16,0.059,0.019],)"
            R"("ellipsoid_axes":[[-0.0044,0.0156,-0.9999],[-0.7313,-0.682,-0.0074],)"
            R"([-0.6821,0.7311,0.0144]],"activity_usvh_1m":899.09,"activity_sigma_usvh_1m":18.93,)"
            R"("activity_95_usvh_1m":[861.99,936.2]},{"position_m":[0.1,0.0,1.0],)"
            R"("position_sigma_m":[0.03,0.023,0.161],"ellipsoid_95_m":[0.453,0.089,0.04],)"
            R"("ellipsoid_axes":[[1,0,0],[0,1,0],[0,0,1]],"activity_usvh_1m":204.04,)"
            R"("activity_95_usvh_1m":[199.3,208.78]}]})");
        QString error;
        const auto parsed = parseDoseSourcesJson(tool_json, &error);
        QVERIFY2(parsed, qPrintable(error));
        QVERIFY(parsed->estimated);
        QCOMPARE(parsed->sources.size(), std::size_t(2));
        QCOMPARE(parsed->criterion, QStringLiteral("BIC"));
        QCOMPARE(parsed->sources[0].position[0], 23.936);
        QCOMPARE(parsed->sources[0].axes[1][0], -0.7313);
        QCOMPARE(parsed->sources[1].activity_95_high, 208.78);
        QVERIFY(std::isnan(parsed->sources[1].activity_sigma));  // absent: not measured
        QVERIFY(!parseDoseSourcesJson("{\"sources\":[{\"activity_usvh_1m\":1}]}", &error));
        QVERIFY(error.contains(QStringLiteral("position_m")));
        QVERIFY(!parseDoseSourcesJson("not json", &error));
        QVERIFY(!parseDoseSourcesJson("{}", &error));

        QTemporaryDir dir;
        const auto a = analyseFlightLog(writeLog(dir.path()).toStdString(), {}, nullptr);
        QVERIFY(a);
        ReportOptions options{QSize(800, 500)};
        options.dose_sources = *parsed;
        const QString out = dir.path() + QStringLiteral("/report");
        QStringList written;
        QVERIFY2(writeMissionReport(*a, out, options, &written, &error), qPrintable(error));
        QVERIFY(written.contains(out + QStringLiteral("/dose_sources.csv")));
        QFile txt(out + QStringLiteral("/summary.txt"));
        QVERIFY(txt.open(QIODevice::ReadOnly));
        const QString summary = QString::fromUtf8(txt.readAll());
        QVERIFY2(summary.contains(QStringLiteral("S1 at (23.94, 4.22, 0.51) m ± (0.02, 0.01, "
                                                 "0.06) m, activity 899.1 µSv/h at 1 m (95 %: "
                                                 "862.0–936.2)")),
                 qPrintable(summary));
        QFile json(out + QStringLiteral("/summary.json"));
        QVERIFY(json.open(QIODevice::ReadOnly));
        const QJsonObject d = QJsonDocument::fromJson(json.readAll())
                                  .object()
                                  .value(QStringLiteral("dose_sources"))
                                  .toObject();
        QVERIFY(d.value(QStringLiteral("estimated")).toBool());
        QCOMPARE(d.value(QStringLiteral("sources")).toArray().size(), 2);
        QFile csv(out + QStringLiteral("/dose_sources.csv"));
        QVERIFY(csv.open(QIODevice::ReadOnly));
        const QList<QByteArray> rows = csv.readAll().split('\n');
        QVERIFY(rows.size() >= 3);
        QCOMPARE(rows[2].trimmed(), QByteArray("2,0.1,0,1,0.03,0.023,0.161,204.04,199.3,208.78"));
        // The second source sits on the flight's path, inside the figure: its red star and
        // ellipse are drawn (the figure without sources has no such red).
        auto redPixels = [](const QString& path) {
            const QImage img(path);
            int n = 0;
            for (int y = 0; y < img.height(); ++y)
                for (int x = 0; x < img.width(); ++x) {
                    const QColor c = img.pixelColor(x, y);
                    if (c.red() > 150 && c.green() < 60 && c.blue() < 60) ++n;
                }
            return n;
        };
        const int with = redPixels(out + QStringLiteral("/radiation.png"));
        const QString plain = dir.path() + QStringLiteral("/plain");
        QVERIFY(writeMissionReport(*a, plain, ReportOptions{QSize(800, 500)}, nullptr, &error));
        const int without = redPixels(plain + QStringLiteral("/radiation.png"));
        QVERIFY2(with > without + 40, qPrintable(QStringLiteral("%1 %2").arg(with).arg(without)));

        // Not estimated: the reason, never a made-up source.
        DoseSourcesResult none;
        none.reason = QStringLiteral("kestrel-tool dose-sources failed: no LiDAR sweep");
        QVERIFY(summaryText(*a, &none).contains(
            QStringLiteral("radiation sources: not estimated (kestrel-tool dose-sources failed: "
                           "no LiDAR sweep)")));
        const DoseSourcesResult missing =
            runDoseSources(dir.path() + QStringLiteral("/no-such-tool"), QStringLiteral("x.kbb"));
        QVERIFY(!missing.estimated);
        QVERIFY(missing.reason.contains(QStringLiteral("not found")));
    }

    void commandLine() {
        const auto ok =
            parseOptions({QStringLiteral("kestrel-station"), QStringLiteral("--report"),
                          QStringLiteral("a.kbb"), QStringLiteral("-o"), QStringLiteral("out")});
        QVERIFY(ok.options);
        QCOMPARE(ok.options->report_log, QStringLiteral("a.kbb"));
        QCOMPARE(ok.options->report_dir, QStringLiteral("out"));
        const auto no_dir = parseOptions({QStringLiteral("kestrel-station"),
                                          QStringLiteral("--report"), QStringLiteral("a.kbb")});
        QVERIFY(!no_dir.options);
        QVERIFY(no_dir.error.contains(QStringLiteral("-o")));
        const auto named = parseOptions(
            {QStringLiteral("kestrel-station"), QStringLiteral("--report"), QStringLiteral("a.kbb"),
             QStringLiteral("-o"), QStringLiteral("out"), QStringLiteral("--site"),
             QStringLiteral("Hall B30"), QStringLiteral("--operator"), QStringLiteral("A. Pilot")});
        QVERIFY(named.options);
        QCOMPARE(named.options->report_site, QStringLiteral("Hall B30"));
        QCOMPARE(named.options->report_operator, QStringLiteral("A. Pilot"));
        const auto stray = parseOptions(
            {QStringLiteral("kestrel-station"), QStringLiteral("--site"), QStringLiteral("B30")});
        QVERIFY(!stray.options);
        QVERIFY(stray.error.contains(QStringLiteral("--report")));
    }
};

QTEST_MAIN(TestMissionReport)
#include "tst_mission_report.moc"
