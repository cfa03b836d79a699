// MapFeed: subscribes on login, applies each MAP line once, refills gaps with MAPSYNC, and
// projects SCAN lines with the pose they carry.
#include <QtTest>
#include <cmath>

#include "kestrel/station/link/command_sender.h"
#include "kestrel/station/pilot/map_feed.h"
#include "kestrel/widgets/map_view.h"
#include "recording_link.h"

using namespace kestrel;
using namespace kestrel::station;

class TestMapFeed : public QObject {
    Q_OBJECT
  private slots:
    void subscribesAndSyncsOnLogin() {
        RecordingLink link;
        CommandSender sender(link);
        widgets::MapView map;
        MapFeed feed(link, sender, map);
        link.setConnected(true);
        QCOMPARE(link.housekeeping, QStringList({"STREAM scan on", "STREAM map on", "MAPSYNC 0"}));
        QVERIFY(link.sent.isEmpty());
        // A reconnection subscribes again, once.
        link.setConnected(false);
        link.setConnected(true);
        QCOMPARE(link.housekeeping.size(), 6);
    }

    void appliesEachMapLineOnceAndRefillsGaps() {
        RecordingLink link;
        CommandSender sender(link);
        widgets::MapView map;
        MapFeed feed(link, sender, map);
        link.setConnected(true);
        link.housekeeping.clear();
        rllc::MapUpdate u;
        u.points = {{1.0f, 2.0f, 0.5f}};
        u.seq = 0;
        emit link.mapReceived(u);
        emit link.mapReceived(u);  // a resend
        QCOMPARE(feed.mapLinesApplied(), std::size_t(1));
        u.seq = 1;
        emit link.mapReceived(u);
        QVERIFY(link.housekeeping.isEmpty());  // in order: nothing to ask for
        u.seq = 5;                             // 2..4 were dropped on a slow link
        emit link.mapReceived(u);
        QCOMPARE(feed.mapLinesApplied(), std::size_t(3));
        QCOMPARE(link.housekeeping, QStringList({"MAPSYNC 2"}));
    }

    void scanIsProjectedWithItsPose() {
        rllc::ScanLine s;
        s.x = 1;
        s.y = 2;
        s.yaw = 90;
        s.first = 0;
        s.step = 90;
        s.ranges = {1.0f, NAN, 2.0f};
        const auto pts = scanToWorld(s);
        QCOMPARE(pts.size(), std::size_t(2));
        QVERIFY(std::abs(pts[0].x() - 1.0) < 1e-9 && std::abs(pts[0].y() - 3.0) < 1e-9);
        QVERIFY(std::abs(pts[1].x() - 1.0) < 1e-9 && std::abs(pts[1].y() - 0.0) < 1e-9);
        // A 90° roll turns the left beam straight down: it lands under the vehicle.
        rllc::ScanLine r;
        r.roll = 90;
        r.first = 90;
        r.ranges = {1.0f};
        const auto down = scanToWorld(r);
        QCOMPARE(down.size(), std::size_t(1));
        QVERIFY(std::abs(down[0].x()) < 1e-9 && std::abs(down[0].y()) < 1e-9);
    }
};

QTEST_MAIN(TestMapFeed)
#include "tst_map_feed.moc"
