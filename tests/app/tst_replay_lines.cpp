// ReplayLines (replay_lines.h): recorded streams → the RLLC lines the daemon sends, decoded back
// with protocol/'s parsers: TEL at 25 Hz with every field from its stream, SCAN at 10 Hz with the
// mount applied as the daemon does, a map of one point per 10 cm cell, MSG, time order, and the
// records RLLC cannot carry left out and counted.
#include <QtTest>

#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <tuple>

#include "kestrel/protocol/message.h"
#include "kestrel/protocol/stream_codec.h"
#include "kestrel/protocol/telemetry.h"
#include "kestrel/station/beam_projection.h"
#include "kestrel/station/logs/replay_lines.h"
#include "kestrel/station/pilot/map_feed.h"

namespace bb = kestrel::protocol::blackbox;
namespace rllc = kestrel::rllc;
using kestrel::station::ReplayLines;
using kestrel::station::ReplayStreams;
using kestrel::station::synthesiseReplayLines;

namespace {

constexpr double kPi = std::numbers::pi;

// 2 s at 100 Hz: the estimate climbs (z = 0.5·t), turned 90° left, rolled 0.1 rad; the setpoint
// ahead at (1, 2, 1); take-off at 0.5 s, goto at 1.2 s; truth 0.05 m off in x, battery 90 − t %;
// SLAM fixes every 0.25 s (the one at 1.5 s degenerate); two control loops; dose samples at 0.3 s
// and 1.3 s (and an invalid one at 0.8 s); 40 Hz scans of 4 beams (2 m, none, 3 m, 1 m).
ReplayStreams flight() {
    ReplayStreams s;
    s.header.start_unix = 1797267912.25;
    s.header.lidar_mount = {0.1, 0.0, 0.2, kPi / 2};  // 10 cm ahead, 20 cm up, turned 90°
    for (int k = 0; k <= 200; ++k) {
        const double t = 0.01 * k;
        s.estimator.push_back({t, 0.1 * t, 0, 0.5 * t, 0.1, 0, 0.5, 0.1, 0, kPi / 2});
        s.setpoint.push_back({t, 1, 2, 1, 0, 0, 0, 0});
        s.control.push_back({t, "pos_x", 0.1, 0.2, 0.3, 0.6});
        s.control.push_back({t, "yaw", 0, 0, 0, 0});
        bb::TruthRecord tr;
        tr.t = t, tr.x = 0.1 * t + 0.05, tr.z = 0.5 * t, tr.yaw = kPi / 2;
        tr.battery_percent = 90 - t;
        s.truth.push_back(tr);
    }
    s.event = {{0.0, "state", "flight_state", "landed"},
               {0.0, "state", "height_source", "sonar"},
               {0.0, "state", "localisation", "coasting"},
               {0.0, "state", "pie_eye_level", "0"},
               {0.5, "state", "flight_state", "landed -> takeoff"},
               {0.6, "state", "localisation", "coasting -> fixed"},
               {1.2, "state", "flight_state", "takeoff -> goto"}};
    for (int k = 0; k < 8; ++k) {
        bb::SlamFixRecord f;
        f.t = 0.25 * k;
        f.degenerate = k == 6;
        s.slam_fix.push_back(f);
    }
    s.dose = {{0.3, 1.5}, {0.8, -1.0}, {1.3, 7.25}};
    s.message = {{0.5, "info", "Control", "take-off to 1.00 m"},
                 {1.5, "warning", "Safety", "battery low"},
                 {1.6, "loud", "Safety", "not a level"}};
    for (int k = 0; k < 80; ++k) {
        const double nan = std::numeric_limits<float>::quiet_NaN();
        s.lidar.push_back(
            {0.025 * k, -kPi / 2, kPi / 3, {2.0f, static_cast<float>(nan), 3.0f, 1.0f}});
    }
    return s;
}

rllc::Message parse(const std::string& line) {
    const auto r = rllc::parseLine(line);
    if (!r.ok()) qFatal("unparsable line '%s': %s", line.c_str(), r.error.text.c_str());
    return *r.message;
}

std::vector<std::pair<double, rllc::Message>> linesOf(const ReplayLines& out,
                                                      const std::string& verb) {
    std::vector<std::pair<double, rllc::Message>> v;
    for (const auto& l : out.lines) {
        rllc::Message m = parse(l.text);
        if (m.verb == verb) v.emplace_back(l.t, std::move(m));
    }
    return v;
}

rllc::Telemetry telAt(const ReplayLines& out, double t) {
    for (const auto& [lt, m] : linesOf(out, "TEL")) {
        if (std::abs(lt - t) > 1e-9) continue;
        std::string error;
        auto tel = rllc::telemetryFromMessage(m, &error);
        if (!tel) qFatal("bad TEL: %s", error.c_str());
        return *tel;
    }
    qFatal("no TEL at %f", t);
    return {};
}

}  // namespace

class TestReplayLines : public QObject {
    Q_OBJECT
  private slots:
    void linesAreInTimeOrderAndAllParse() {
        const ReplayLines out = synthesiseReplayLines(flight());
        QVERIFY(!out.lines.empty());
        for (std::size_t i = 1; i < out.lines.size(); ++i)
            QVERIFY(out.lines[i - 1].t <= out.lines[i].t);
        for (const auto& l : out.lines)
            parse(l.text);
        QCOMPARE(out.lines.size(), out.tel + out.scans + out.map_lines + out.messages);
    }

    void telAtTheDaemonsRateCarriesEveryRecordedStream() {
        const ReplayLines out = synthesiseReplayLines(flight());
        // 2 s of estimates at 25 Hz: t = 0, 0.04, …, 2.0.
        QCOMPARE(out.tel, std::size_t(51));
        const auto tels = linesOf(out, "TEL");
        QCOMPARE(tels.size(), out.tel);
        QVERIFY(std::abs(tels[1].first - 0.04) < 1e-9);

        const rllc::Telemetry before = telAt(out, 0.4);
        QCOMPARE(before.mode, std::string("landed"));
        QCOMPARE(std::string(*before.extra.get("est")), std::string("coasting"));
        QCOMPARE(std::string(*before.extra.get("dose_seq")), std::string("1"));

        const rllc::Telemetry tel = telAt(out, 1.4);
        QCOMPARE(tel.t, 1.4);
        QCOMPARE(tel.x, 0.14);
        QCOMPARE(tel.z, 0.7);
        QCOMPARE(tel.roll, 5.73);  // 0.1 rad, 2 decimals
        QCOMPARE(tel.pitch, 0.0);
        QCOMPARE(tel.yaw, 90.0);
        QCOMPARE(tel.tx, 1.0);  // the setpoint stands for the target (not recorded)
        QCOMPARE(tel.ty, 2.0);
        QCOMPARE(tel.tz, 1.0);
        QCOMPARE(tel.mode, std::string("goto"));
        QCOMPARE(tel.battery, 88.6);  // the simulator's charge at 1.4 s
        auto extra = [&](const char* key) {
            const auto v = tel.extra.get(key);
            return v ? std::string(*v) : std::string("<absent>");
        };
        QCOMPARE(extra("sx"), std::string("1.000"));
        QCOMPARE(extra("vx"), std::string("0.100"));
        QCOMPARE(extra("vz"), std::string("0.500"));
        QCOMPARE(extra("est"), std::string("slam"));
        QCOMPARE(extra("height_src"), std::string("sonar"));
        QCOMPARE(extra("pie"), std::string("0"));
        QCOMPARE(extra("degenerate"), std::string("no"));
        QCOMPARE(extra("ctl_pos_x"), std::string("0.1000,0.2000,0.3000,0.6000"));
        QCOMPARE(extra("ctl_yaw"), std::string("0.0000,0.0000,0.0000,0.0000"));
        QCOMPARE(extra("dose"), std::string("7.25"));
        QCOMPARE(extra("dose_seq"), std::string("2"));  // the negative sample is no sample
        QCOMPARE(extra("gt_x"), std::string("0.190"));
        QCOMPARE(extra("gt_yaw"), std::string("90.00"));
        QCOMPARE(extra("gt_battery"), std::string("88.6"));
        QCOMPARE(extra("source"), std::string("sim"));
        QCOMPARE(extra("degenerate"), std::string("no"));
        QCOMPARE(std::string(*telAt(out, 1.6).extra.get("degenerate")), std::string("yes"));
    }

    void aCollisionShowsAsCrashedAndNoEventsAsUnknown() {
        ReplayStreams s = flight();
        s.event.insert(s.event.end() - 1, {1.0, "sim", "collided", "off -> on"});  // by t
        QCOMPARE(telAt(synthesiseReplayLines(s), 1.2).mode, std::string("crashed"));
        s.event.clear();
        s.truth.clear();
        const rllc::Telemetry tel = telAt(synthesiseReplayLines(s), 1.2);
        QCOMPARE(tel.mode, std::string("unknown"));
        QCOMPARE(tel.battery, 0.0);  // the monitor's estimate is not recorded; no truth either
        QVERIFY(!tel.extra.get("gt_x"));
        QVERIFY(!tel.extra.get("est"));
    }

    void scansAtTenHertzWithTheMountAppliedAsTheDaemonDoes() {
        const ReplayStreams s = flight();
        const ReplayLines out = synthesiseReplayLines(s);
        QCOMPARE(out.scans, std::size_t(20));  // 2 s of 40 Hz sweeps at 10 Hz
        const auto scans = linesOf(out, "SCAN");
        QCOMPARE(scans.size(), out.scans);
        std::string error;
        const auto scan = rllc::scanFromMessage(scans[10].second, &error);
        QVERIFY2(scan, error.c_str());
        QVERIFY(std::abs(scan->t - 1.0) < 1e-9);
        // The pose at 1.0 s: (0.1, 0, 0.5), roll 0.1 rad, yaw 90°. Origin = position + R·offset.
        const Eigen::Vector3d origin =
            Eigen::Vector3d(0.1, 0, 0.5) +
            kestrel::frames::bodyToWorld(0.1, 0, kPi / 2) * Eigen::Vector3d(0.1, 0, 0.2);
        QVERIFY(std::abs(scan->x - origin.x()) < 5e-4);
        QVERIFY(std::abs(scan->y - origin.y()) < 5e-4);
        QVERIFY(std::abs(scan->z - origin.z()) < 5e-4);
        QCOMPARE(scan->yaw, 90.0);
        QCOMPARE(scan->first, 0.0);  // −90° + the mount's 90°
        QCOMPARE(scan->step, 60.0);
        QCOMPARE(scan->ranges.size(), std::size_t(4));
        QVERIFY(std::isnan(scan->ranges[1]));
        // The station's projection of the SCAN line = the recorded sweep projected with the mount.
        const auto world = kestrel::station::scanToWorld(*scan);
        QCOMPARE(world.size(), std::size_t(3));
        const kestrel::station::BeamProjection project(
            0.1, 0, 0.5, 0.1, 0, kPi / 2,
            kestrel::frames::LidarMount{Eigen::Vector3d(0.1, 0, 0.2), kPi / 2});
        const auto a = project(2.0, -kPi / 2);
        const auto b = project(3.0, -kPi / 2 + 2 * kPi / 3);
        QVERIFY(std::hypot(world[0].x() - a[0], world[0].y() - a[1]) < 2e-3);
        QVERIFY(std::hypot(world[1].x() - b[0], world[1].y() - b[1]) < 2e-3);
    }

    void aSweepWithMoreBeamsThanALineIsDecimated() {
        ReplayStreams s = flight();
        for (auto& l : s.lidar)
            l.ranges.assign(2000, 4.0f);
        const auto scans = linesOf(synthesiseReplayLines(s), "SCAN");
        std::string error;
        const auto scan = rllc::scanFromMessage(scans.front().second, &error);
        QVERIFY2(scan, error.c_str());
        QCOMPARE(scan->ranges.size(), std::size_t(1000));  // every 2nd beam
        QVERIFY(std::abs(scan->step - 2 * 60.0) < 1e-9);
    }

    void theMapHoldsEachTenCentimetreCellOnceNumberedFromZero() {
        const ReplayLines out = synthesiseReplayLines(flight());
        const auto maps = linesOf(out, "MAP");
        QCOMPARE(maps.size(), out.map_lines);
        QVERIFY(out.map_lines > 0);
        std::set<std::tuple<int, int, int>> cells;
        std::size_t points = 0;
        for (std::size_t i = 0; i < maps.size(); ++i) {
            std::string error;
            const auto u = rllc::mapFromMessage(maps[i].second, &error);
            QVERIFY2(u, error.c_str());
            QCOMPARE(u->seq, std::uint64_t(i));
            for (const auto& p : u->points) {
                const auto cell = std::make_tuple(static_cast<int>(std::floor(p[0] / 0.1 + 1e-3)),
                                                  static_cast<int>(std::floor(p[1] / 0.1 + 1e-3)),
                                                  static_cast<int>(std::floor(p[2] / 0.1 + 1e-3)));
                cells.insert(cell);
                ++points;
            }
        }
        QCOMPARE(points, out.map_points);
        // The vehicle climbs 1 m and moves 0.2 m: the three returns of each sweep sweep through
        // cells; each cell was sent once (centimetre rounding may merge two neighbours' keys).
        QVERIFY(points > 10);
        QVERIFY(cells.size() >= points * 9 / 10);

        // A hovering vehicle sees the same cells again: nothing new after the first sweep.
        ReplayStreams still = flight();
        for (auto& e : still.estimator)
            e.x = 0, e.z = 1;
        const ReplayLines hover = synthesiseReplayLines(still);
        QCOMPARE(hover.map_points, std::size_t(3));
    }

    void messagesAtTheirTimeAndWhatRllcCannotCarryIsCounted() {
        ReplayStreams s = flight();
        // A scan with no estimate within 0.1 s, and a non-finite estimate.
        s.lidar.push_back({5.0, 0, 0.1, {1.0f}});
        s.estimator[100].x = std::numeric_limits<double>::quiet_NaN();  // t = 1.0: a TEL tick
        const ReplayLines out = synthesiseReplayLines(s);
        const auto msgs = linesOf(out, "MSG");
        QCOMPARE(msgs.size(), std::size_t(2));
        QCOMPARE(out.messages, std::size_t(2));
        QCOMPARE(msgs[0].first, 0.5);
        std::string error;
        const auto m = rllc::logMessageFromMessage(msgs[1].second, &error);
        QVERIFY2(m, error.c_str());
        QVERIFY(m->level == rllc::Level::Warning);
        QCOMPARE(m->source, std::string("Safety"));
        QCOMPARE(m->text, std::string("battery low"));
        // The level "loud", the scan at 5 s, the NaN estimate (its TEL, and the scan at 1.0 s
        // whose nearest pose it is: that SCAN cannot be formatted either).
        QCOMPARE(out.skipped, std::size_t(4));
        QCOMPARE(out.tel, std::size_t(50));
    }

    void anEmptyLogGivesNoLines() { QVERIFY(synthesiseReplayLines(ReplayStreams{}).lines.empty()); }
};

QTEST_APPLESS_MAIN(TestReplayLines)
#include "tst_replay_lines.moc"
