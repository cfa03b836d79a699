// The inspector's 3D view in the station: InspectorFeed appends each MAP line's points once (a
// resend adds nothing, a new connection starts afresh), projects SCAN lines to 3D with their pose,
// moves the vehicle on TEL and keeps its dose samples; InspectorWindow marks the hottest spots and
// ranges the dose colours automatically until the operator fixes the range; its readout and the
// map's export (PLY, PCD, XYZ CSV) read back point for point. Offscreen: the CloudView is never
// shown (no GL needed).
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QMenu>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "dose_sources_json.h"
#include "kestrel/station/inspector/dose_sources_overlay.h"
#include "kestrel/station/inspector/inspector_feed.h"
#include "kestrel/station/inspector/inspector_window.h"
#include "kestrel/station/inspector/live_dose_sources.h"
#include "kestrel/widgets/cloud_file.h"
#include "kestrel/widgets/cloud_view.h"
#include "kestrel/widgets/colour_legend.h"
#include "recording_link.h"

using namespace kestrel;
using namespace kestrel::station;

class TestInspector : public QObject {
    Q_OBJECT
  private slots:
    void feedAppendsEachMapLineOnce() {
        RecordingLink link;
        InspectorWindow w(link);
        widgets::CloudView& view = *w.view();
        link.setConnected(true);
        rllc::MapUpdate u;
        u.seq = 0;
        u.points = {{1.0f, 2.0f, 0.5f}, {3.0f, 4.0f, 1.5f}};
        emit link.mapReceived(u);
        QCOMPARE(view.pointCount(), std::size_t(2));
        emit link.mapReceived(u);  // a MAPSYNC resend of the same line
        QCOMPARE(view.pointCount(), std::size_t(2));
        u.seq = 1;
        u.points = {{5.0f, 6.0f, 2.5f}};
        emit link.mapReceived(u);
        QCOMPARE(view.pointCount(), std::size_t(3));
        QCOMPARE(w.feed()->mapLinesApplied(), std::size_t(2));
        const auto pts = view.points();
        QCOMPARE(pts[0][0], 1.0f);  // earlier points stay, in order
        QCOMPARE(pts[2][2], 2.5f);
        // A new connection (maybe another daemon run): the cloud starts afresh.
        link.setConnected(false);
        QCOMPARE(view.pointCount(), std::size_t(3));  // kept while disconnected
        link.setConnected(true);
        QCOMPARE(view.pointCount(), std::size_t(0));
        QCOMPARE(w.feed()->mapLinesApplied(), std::size_t(0));
    }

    void scanIsProjectedIn3dWithItsPose() {
        rllc::ScanLine s;
        s.x = 1;
        s.y = 2;
        s.z = 3;
        s.first = 0;
        s.step = 45;
        s.ranges = {2.0f, NAN, 2.0f};  // ahead, (no return at 45°), left
        s.pitch = 30;                  // nose down: the beam ahead hits below
        auto pts = scanToWorld3d(s);
        QCOMPARE(pts.size(), std::size_t(2));
        QVERIFY(std::abs(pts[0][0] - (1 + 2 * std::cos(M_PI / 6))) < 1e-5);
        QVERIFY(std::abs(pts[0][2] - (3 - 1.0)) < 1e-5);
        QVERIFY(std::abs(pts[1][1] - 4.0) < 1e-5);  // left beam: unaffected by pitch
        QVERIFY(std::abs(pts[1][2] - 3.0) < 1e-5);
        s.pitch = 0;
        s.roll = 30;  // right side down: the beam to the left hits above
        s.yaw = 90;   // and the whole scan turns: ahead is +y
        pts = scanToWorld3d(s);
        QVERIFY(std::abs(pts[0][0] - 1.0) < 1e-5);
        QVERIFY(std::abs(pts[0][1] - 4.0) < 1e-5);
        QVERIFY(std::abs(pts[1][2] - (3 + 1.0)) < 1e-5);
        QVERIFY(std::abs(pts[1][0] - (1 - 2 * std::cos(M_PI / 6))) < 1e-5);
    }

    void telemetryMovesTheVehicleAndExtendsThePath() {
        RecordingLink link;
        InspectorWindow w(link);
        link.setConnected(true);
        rllc::Telemetry t;
        t.x = 0;
        emit link.telemetryReceived(t);
        t.x = 0.01;  // under 5 cm: no new path vertex
        emit link.telemetryReceived(t);
        t.x = 1;
        emit link.telemetryReceived(t);
        QCOMPARE(w.view()->pathLength(), std::size_t(2));
        link.setConnected(false);
        link.setConnected(true);
        QCOMPARE(w.view()->pathLength(), std::size_t(0));
    }

    // The live estimate of the sources: nothing before kMinReadings samples; then the tool is
    // given the samples (time, position, rate) and the live map's points and its estimate is
    // drawn on the live view and said under it; a new sample brings a new estimate (the old one
    // shown meanwhile, "updating"); a new connection clears it.
    void liveDoseSourcesFollowTheSamples() {
        RecordingLink link;
        InspectorWindow w(link);
        LiveDoseSources& live = *w.liveDoseSources();
        QTemporaryDir dir;
        const QString script = dir.filePath(QStringLiteral("tool.sh"));
        QFile f(script);
        QVERIFY(f.open(QIODevice::WriteOnly));
        // Keeps its arguments and input files, answers after 0.3 s.
        f.write("#!/bin/sh\necho \"$@\" > '" + dir.path().toUtf8() + "/args.txt'\ncp \"$3\" '" +
                dir.path().toUtf8() + "/readings.csv'\ncp \"$5\" '" + dir.path().toUtf8() +
                "/map.xyz'\nsleep 0.3\necho '" + kDoseSourcesJson + "'\n");
        f.close();
        f.setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
        w.setToolPath(script);
        live.setPeriodMs(50);
        link.setConnected(true);
        rllc::MapUpdate u;
        u.points = {{3.0f, 0.25f, 1.5f}, {-2.0f, 4.0f, 0.75f}};
        emit link.mapReceived(u);
        int seq = 0;
        auto tel = [&](double t) {
            rllc::Telemetry m;
            m.t = t;
            m.x = 0.5 * t;
            m.y = 1;
            m.z = 1.5;
            m.extra.set("dose", "2.25");
            m.extra.set("dose_seq", std::to_string(++seq));
            emit link.telemetryReceived(m);
        };
        for (int i = 0; i < 29; ++i)
            tel(i);
        QString error;
        QVERIFY(!live.estimateNow(&error));
        QVERIFY2(error.contains(QLatin1String("at least 30")), qPrintable(error));
        QTest::qWait(200);
        QVERIFY(!live.running());
        QVERIFY(live.status().isEmpty());
        tel(29);  // the 30th: the next tick estimates
        QTRY_VERIFY_WITH_TIMEOUT(live.running(), 5000);
        QTRY_VERIFY_WITH_TIMEOUT(!live.running() && live.overlay()->result(), 10000);
        QCOMPARE(live.readingsUsed(), std::size_t(30));
        QFile args(dir.filePath(QStringLiteral("args.txt")));
        QVERIFY(args.open(QIODevice::ReadOnly));
        const QString a = QString::fromUtf8(args.readAll());
        QVERIFY2(a.startsWith(QLatin1String("dose-sources --readings ")) &&
                     a.contains(QLatin1String("--min-hits 3 --cell 0.1 --json")),
                 qPrintable(a));
        QFile csv(dir.filePath(QStringLiteral("readings.csv")));
        QVERIFY(csv.open(QIODevice::ReadOnly));
        const QList<QByteArray> rows = csv.readAll().trimmed().split('\n');
        QCOMPARE(rows.size(), 31);
        QCOMPARE(rows[0], QByteArray("t,x,y,z,rate"));
        QCOMPARE(rows[3], QByteArray("2,1,1,1.5,2.25"));
        QFile xyz(dir.filePath(QStringLiteral("map.xyz")));
        QVERIFY(xyz.open(QIODevice::ReadOnly));
        QCOMPARE(xyz.readAll(), QByteArray("3 0.25 1.5\n-2 4 0.75\n"));
        // Drawn on the live view, said under it.
        widgets::CloudView& view = *w.view();
        QCOMPARE(view.markers(QLatin1String(DoseSourcesOverlay::kMarkerSet)).size(), 2u);
        QCOMPARE(view.ellipsoids().size(), 1u);
        auto* label = w.findChild<QLabel*>(QStringLiteral("liveDose"));
        QVERIFY(label);
        QVERIFY2(label->text().contains(QLatin1String("Live, from 30 dose readings")) &&
                     label->text().contains(QLatin1String("2 found")),
                 qPrintable(label->text()));
        // A new sample: a new estimate, the previous one shown meanwhile.
        tel(30);
        QTRY_VERIFY_WITH_TIMEOUT(live.running(), 5000);
        QCOMPARE(view.markers(QLatin1String(DoseSourcesOverlay::kMarkerSet)).size(), 2u);
        QVERIFY2(live.status().contains(QLatin1String("updating")), qPrintable(live.status()));
        QTRY_VERIFY_WITH_TIMEOUT(!live.running(), 10000);
        QCOMPARE(live.readingsUsed(), std::size_t(31));
        QTest::qWait(200);
        QVERIFY(!live.running());  // nothing new: no new run
        // A new connection clears it.
        link.setConnected(false);
        link.setConnected(true);
        QVERIFY(view.markers(QLatin1String(DoseSourcesOverlay::kMarkerSet)).empty());
        QVERIFY(view.ellipsoids().empty());
        QVERIFY(live.status().isEmpty());
    }

    // TEL `dose`/`dose_seq` (RLLC.md §5.3): each sample once, at that TEL's position; the
    // hottest with its coordinates; lines without a (valid) dose change nothing.
    void liveDoseSamplesAndTheHottestSpot() {
        RecordingLink link;
        InspectorWindow w(link);
        InspectorFeed& feed = *w.feed();
        widgets::CloudView& view = *w.view();
        auto* label = w.findChild<QLabel*>(QStringLiteral("liveDose"));
        QVERIFY(label);
        link.setConnected(true);
        rllc::MapUpdate u;
        u.points = {{3.0f, 0.2f, 1.5f}, {20.0f, 0.0f, 1.0f}};  // near the hot sample; far away
        emit link.mapReceived(u);
        auto tel = [&](double x, const char* dose, const char* seq) {
            rllc::Telemetry t;
            t.x = x;
            t.z = 1;
            if (dose) t.extra.set("dose", dose);
            if (seq) t.extra.set("dose_seq", seq);
            emit link.telemetryReceived(t);
        };
        tel(0, nullptr, nullptr);
        QCOMPARE(feed.doseSamples().size(), std::size_t(0));
        QVERIFY(!feed.hottestDose());
        tel(1, "2.50", "1");
        tel(1.5, "2.50", "1");  // the same sample, repeated: not a second one
        tel(3, "7.25", "2");
        tel(4, "-1.00", "3");  // not a rate
        tel(4.2, "abc", "4");
        tel(4.4, "9.00", nullptr);  // no sequence number: cannot tell a new sample
        tel(4.6, nullptr, "5");
        tel(5, "1.00", "6");
        const auto& samples = feed.doseSamples();
        QCOMPARE(samples.size(), std::size_t(3));
        QCOMPARE(samples[0].position, Eigen::Vector3d(1, 0, 1));
        QCOMPARE(samples[0].rate, 2.5);
        QCOMPARE(samples[1].position, Eigen::Vector3d(3, 0, 1));
        QCOMPARE(samples[2].rate, 1.0);
        const auto hot = feed.hottestDose();
        QVERIFY(hot);
        QCOMPARE(hot->rate, 7.25);
        QCOMPARE(hot->position, Eigen::Vector3d(3, 0, 1));
        QVERIFY2(label->text().contains(QStringLiteral("7.25")), qPrintable(label->text()));
        QVERIFY2(label->text().contains(QStringLiteral("(3.00, 0.00, 1.00)")),
                 qPrintable(label->text()));
        // The view's field: the map point near the hot sample takes its rate, the far one none.
        QTRY_COMPARE_WITH_TIMEOUT(view.doseField().size(), std::size_t(3), 3000);
        QCOMPARE(view.pointDose(0), 7.25);
        QVERIFY(std::isnan(view.pointDose(1)));
        // A later sample reaches the view too (after the rebuild gap), hotter than the rest.
        tel(20, "12.00", "7");
        QCOMPARE(feed.hottestDose()->rate, 12.0);
        QTRY_COMPARE_WITH_TIMEOUT(view.doseField().size(), std::size_t(4), 3000);
        QCOMPARE(view.pointDose(1), 12.0);
        // A new connection starts afresh; its first sample counts even with a seen dose_seq.
        link.setConnected(false);
        link.setConnected(true);
        QCOMPARE(feed.doseSamples().size(), std::size_t(0));
        QVERIFY(!feed.hottestDose());
        QVERIFY(view.doseField().empty());
        QVERIFY(!label->text().contains(QStringLiteral("12.00")));
        tel(0, "0.50", "7");
        QCOMPARE(feed.doseSamples().size(), std::size_t(1));
    }

    void liveInspectorMarksTheHottestSpots() {
        RecordingLink link;
        InspectorWindow w(link);
        widgets::CloudView& view = *w.view();
        link.setConnected(true);
        int seq = 0;
        auto tel = [&](double x, double y, double rate) {
            rllc::Telemetry t;
            t.x = x;
            t.y = y;
            t.z = 1;
            t.extra.set("dose", QByteArray::number(rate, 'f', 2).toStdString());
            t.extra.set("dose_seq", std::to_string(++seq));
            emit link.telemetryReceived(t);
        };
        const QLatin1String set(InspectorWindow::kHotSpotSet);
        QVERIFY(view.markers(set).empty());
        tel(0, 0, 1.0);
        QCOMPARE(view.markers(set).size(), std::size_t(1));
        tel(2, 0, 6.5);
        tel(2.3, 0, 6.0);  // 0.3 m from the 6.5 sample: the same spot, not marked again
        tel(5, 1, 3.0);
        tel(9, -2, 0.5);
        const auto m = view.markers(set);
        QCOMPARE(m.size(), InspectorWindow::kHotSpotMarkers);
        QCOMPARE(m[0].position, Eigen::Vector3d(2, 0, 1));
        QVERIFY(m[0].highlighted);
        QVERIFY2(m[0].text.contains(QStringLiteral("6.50 µSv/h")) &&
                     m[0].text.contains(QStringLiteral("(2.00, 0.00, 1.00) m")),
                 qPrintable(m[0].text));
        QCOMPARE(m[1].position, Eigen::Vector3d(5, 1, 1));
        QVERIFY(!m[1].highlighted);
        QCOMPARE(m[2].position, Eigen::Vector3d(0, 0, 1));
        // A hotter sample elsewhere takes the lead.
        tel(-4, 3, 12.0);
        QCOMPARE(view.markers(set)[0].position, Eigen::Vector3d(-4, 3, 1));
        QCOMPARE(view.markers(set)[1].position, Eigen::Vector3d(2, 0, 1));
        // A new connection clears them with the samples.
        link.setConnected(false);
        link.setConnected(true);
        QVERIFY(view.markers(set).empty());
    }

    void liveDoseRangeFollowsSamplesUntilFixedByHand() {
        RecordingLink link;
        InspectorWindow w(link);
        widgets::CloudView& view = *w.view();
        link.setConnected(true);
        rllc::MapUpdate u;
        u.points = {{0, 0, 1}};
        emit link.mapReceived(u);
        int seq = 0;
        auto tel = [&](double x, double rate) {
            rllc::Telemetry t;
            t.x = x;
            t.z = 1;
            t.extra.set("dose", QByteArray::number(rate, 'f', 2).toStdString());
            t.extra.set("dose_seq", std::to_string(++seq));
            emit link.telemetryReceived(t);
            w.feed()->flushDose();
        };
        QVERIFY(w.doseRangeAuto());
        QVERIFY(!w.doseHighBox()->isEnabled());
        w.colourBox()->setCurrentIndex(2);  // dose: the legend shows the range
        tel(0, 0.7);
        QCOMPARE(view.doseLow(), 0.0);
        QCOMPARE(view.doseHigh(), 1.0);
        QCOMPARE(w.legend()->high(), 1.0);
        tel(1, 3.2);
        QCOMPARE(view.doseHigh(), 5.0);
        tel(2, 2.0);  // cooler: the range keeps the hottest
        QCOMPARE(view.doseHigh(), 5.0);
        tel(3, 48.0);  // near a source: the top follows, nothing saturates at a fixed 10
        QCOMPARE(view.doseHigh(), 50.0);
        QCOMPARE(w.legend()->high(), 50.0);
        QCOMPARE(w.doseHighBox()->value(), 50.0);
        QCOMPARE(w.fileView()->doseHigh(), 50.0);  // one range for both views
        // Fixed by hand: the boxes set it, later samples leave it alone.
        w.setDoseRangeAuto(false);
        QVERIFY(w.doseHighBox()->isEnabled());
        w.doseHighBox()->setValue(20);
        QCOMPARE(view.doseHigh(), 20.0);
        QCOMPARE(w.legend()->high(), 20.0);
        tel(4, 90.0);
        QCOMPARE(view.doseHigh(), 20.0);
        QCOMPARE(w.legend()->high(), 20.0);
        // Automatic again: back to the observed range.
        w.setDoseRangeAuto(true);
        QCOMPARE(view.doseHigh(), 100.0);
        QCOMPARE(w.legend()->high(), 100.0);
        QVERIFY(!w.doseHighBox()->isEnabled());
    }

    void readoutShowsPickAndMeasurement() {
        RecordingLink link;
        InspectorWindow w(link);
        emit w.view()->pointPicked(1.25, -2.5, 3.0);
        QVERIFY2(w.readout()->text().contains(QStringLiteral("1.25")),
                 qPrintable(w.readout()->text()));
        QVERIFY(w.readout()->text().contains(QStringLiteral("-2.50")));
        emit w.view()->measured(widgets::measure({0, 0, 0}, {3, 4, 12}));
        QVERIFY2(w.readout()->text().contains(QStringLiteral("13.000")),
                 qPrintable(w.readout()->text()));
        QVERIFY(w.readout()->text().contains(QStringLiteral("5.000")));
        QVERIFY(w.menu()->actions().contains(w.showAction()));
    }

    void exportRoundTrips_data() {
        QTest::addColumn<QString>("name");
        QTest::newRow("ply") << "map.ply";
        QTest::newRow("pcd") << "map.pcd";
        QTest::newRow("csv") << "map.csv";
        QTest::newRow("xyz") << "map.XYZ";
    }
    void exportRoundTrips() {
        QFETCH(QString, name);
        RecordingLink link;
        InspectorWindow w(link);
        link.setConnected(true);
        rllc::MapUpdate u;
        u.seq = 0;
        u.points = {{1.01f, -2.37f, 0.5f}, {-123.456f, 7.0e-3f, 2.99f}, {0, 0, 0}};
        emit link.mapReceived(u);
        QTemporaryDir dir;
        const QString path = dir.filePath(name);
        QString error;
        QVERIFY2(w.exportMap(path, &error), qPrintable(error));
        std::string why;
        const auto back = widgets::readCloud(path.toStdString(), &why);
        QVERIFY2(back, why.c_str());
        QCOMPARE(back->size(), u.points.size());
        for (std::size_t i = 0; i < u.points.size(); ++i)
            QCOMPARE((*back)[i], u.points[i]);  // bit for bit, CSV included
        QVERIFY(!QFile::exists(path + QStringLiteral(".part")));
    }

    void opensACloudFileNextToTheLiveMap() {
        RecordingLink link;
        InspectorWindow w(link);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("post.pcd"));
        const std::vector<std::array<float, 3>> pts = {{1, 2, 3}, {4, 5, 6}};
        std::string why;
        QVERIFY(widgets::writeCloud(path.toStdString(), widgets::CloudFormat::Pcd, pts, &why));
        QString error;
        QVERIFY2(w.openCloud(path, &error), qPrintable(error));
        QCOMPARE(w.fileView()->pointCount(), std::size_t(2));
        QCOMPARE(w.fileView()->points()[1][2], 6.0f);
        QCOMPARE(w.view()->pointCount(), std::size_t(0));  // the live map is another view
        // A bad file: an error naming it, the opened cloud kept.
        QVERIFY(!w.openCloud(dir.filePath(QStringLiteral("missing.ply")), &error));
        QVERIFY(error.contains(QStringLiteral("missing.ply")));
        QCOMPARE(w.fileView()->pointCount(), std::size_t(2));
    }

    void loadsACloudOffTheGuiThread() {
        RecordingLink link;
        InspectorWindow w(link);
        QTemporaryDir dir;
        std::vector<std::array<float, 3>> big(300'000);
        for (std::size_t i = 0; i < big.size(); ++i)
            big[i] = {float(i % 1000) * 0.01f, float(i / 1000) * 0.01f, 1.5f};
        const QString a = dir.filePath(QStringLiteral("a.ply")),
                      b = dir.filePath(QStringLiteral("b.csv"));
        std::string why;
        QVERIFY(widgets::writeCloud(a.toStdString(), widgets::CloudFormat::Ply, big, &why));
        QVERIFY(widgets::writeCloud(b.toStdString(), widgets::CloudFormat::Csv, {{7, 8, 9}}, &why));
        QSignalSpy ended(&w, &InspectorWindow::cloudLoadEnded);
        // Returns at once: the file is read on a worker; the window says so meanwhile.
        w.loadCloud(a);
        QVERIFY(w.cloudLoading());
        QVERIFY(!w.loadLabel()->isHidden());
        QVERIFY2(w.loadLabel()->text().contains(QStringLiteral("a.ply")),
                 qPrintable(w.loadLabel()->text()));
        QCOMPARE(w.fileView()->pointCount(), std::size_t(0));
        QVERIFY(ended.wait(20000));
        QCOMPARE(ended.count(), 1);
        QVERIFY(ended.last().at(0).toBool());
        QVERIFY(!w.cloudLoading());
        QVERIFY(w.loadLabel()->isHidden());
        QCOMPARE(w.fileView()->pointCount(), big.size());
        QCOMPARE(w.fileView()->points()[123'456], big[123'456]);
        // A later load supersedes one still running: only the last is shown, one signal.
        w.loadCloud(a);
        w.loadCloud(b);
        QVERIFY(ended.wait(20000));
        QTest::qWait(200);  // the superseded read's result, had it not been dropped
        QCOMPARE(ended.count(), 2);
        QCOMPARE(w.fileView()->pointCount(), std::size_t(1));
        QCOMPARE(w.fileView()->points()[0][2], 9.0f);
        // A file that cannot be read: the reason, naming it; the view as it was.
        w.loadCloud(dir.filePath(QStringLiteral("missing.pcd")));
        QVERIFY(ended.wait(20000));
        QVERIFY(!ended.last().at(0).toBool());
        QVERIFY2(ended.last().at(1).toString().contains(QStringLiteral("missing.pcd")),
                 qPrintable(ended.last().at(1).toString()));
        QCOMPARE(w.fileView()->pointCount(), std::size_t(1));
        // Opening a flight log or a cloud synchronously drops a load still running.
        w.loadCloud(a);
        QString error;
        QVERIFY(w.openCloud(b, &error));
        QVERIFY(!w.cloudLoading());
        QTest::qWait(1500);
        QCOMPARE(ended.count(), 3);
        QCOMPARE(w.fileView()->pointCount(), std::size_t(1));
    }

    void exportRefusesWhatItCannotWrite() {
        RecordingLink link;
        InspectorWindow w(link);
        QTemporaryDir dir;
        QString error;
        QVERIFY(!w.exportMap(dir.filePath(QStringLiteral("map.ply")), &error));  // empty map
        QVERIFY(error.contains(QStringLiteral("empty")));
        link.setConnected(true);
        rllc::MapUpdate u;
        u.points = {{1, 2, 3}};
        emit link.mapReceived(u);
        QVERIFY(!w.exportMap(dir.filePath(QStringLiteral("map.las")), &error));
        QVERIFY(error.contains(QStringLiteral(".ply")));
        QVERIFY(!w.exportMap(dir.filePath(QStringLiteral("no/such/dir/map.ply")), &error));
        QVERIFY(error.contains(QStringLiteral("cannot write")));
    }
};

QTEST_MAIN(TestInspector)
#include "tst_inspector.moc"
