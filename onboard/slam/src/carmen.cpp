#include "kestrel/slam/carmen.h"

#include <charconv>
#include <cmath>
#include <istream>
#include <limits>
#include <numbers>
#include <sstream>

namespace kestrel::slam {

namespace {

struct LineReader {
    const std::string& name;
    int line;
    std::vector<std::string> tokens;
    std::size_t next = 1;  // tokens[0] is the message kind

    [[noreturn]] void fail(const std::string& reason) const {
        throw CarmenError(name + ":" + std::to_string(line) + ": " + reason);
    }
    std::size_t left() const { return tokens.size() - next; }
    void need(std::size_t n, const char* what) const {
        if (left() < n) fail(tokens[0] + ": line ends early (expected " + what + ")");
    }
    double number(const char* what) {
        need(1, what);
        const std::string& tok = tokens[next];
        double v = 0;
        const auto [end, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
        if (ec != std::errc() || end != tok.data() + tok.size() || !std::isfinite(v))
            fail(tokens[0] + ": bad number '" + tok + "' for " + what);
        ++next;
        return v;
    }
    int count(const char* what, int max) {
        const double v = number(what);
        if (v < 0 || v > max || v != std::floor(v))
            fail(tokens[0] + ": bad " + what + " '" + tokens[next - 1] + "'");
        return static_cast<int>(v);
    }
    void end(std::size_t optional_tail) const {  // hostname, logger_timestamp may follow
        if (left() > optional_tail)
            fail(tokens[0] + ": " + std::to_string(left() - optional_tail) +
                 " unexpected extra tokens");
    }
};

std::vector<std::string> split(const std::string& s) {
    std::vector<std::string> out;
    std::istringstream in(s);
    for (std::string tok; in >> tok;)
        out.push_back(tok);
    return out;
}

float noReturn(double r, double max_range) {
    return (r <= 0 || r >= max_range) ? std::numeric_limits<float>::quiet_NaN()
                                      : static_cast<float>(r);
}

double paramNumber(const CarmenLog& log, const std::string& key, double fallback) {
    const auto it = log.params.find(key);
    if (it == log.params.end()) return fallback;
    double v = 0;
    const auto [end, ec] =
        std::from_chars(it->second.data(), it->second.data() + it->second.size(), v);
    return (ec == std::errc() && end == it->second.data() + it->second.size()) ? v : fallback;
}

}  // namespace

CarmenLog parseCarmen(std::istream& in, const std::string& name, const CarmenOptions& options) {
    CarmenLog log;
    std::vector<std::vector<double>> flaser_raw;  // raw ranges of FLASER scans, fixed up at the end
    std::vector<std::size_t> flaser_index;
    std::string text;
    int line_no = 0;
    while (std::getline(in, text)) {
        ++line_no;
        if (!text.empty() && text.back() == '\r') text.pop_back();
        LineReader r{name, line_no, split(text)};
        if (r.tokens.empty() || r.tokens[0][0] == '#') continue;
        const std::string& kind = r.tokens[0];
        if (kind == "PARAM") {
            r.need(2, "name value");
            log.params[r.tokens[1]] = r.tokens[2];
        } else if (kind == "FLASER") {
            const int n = r.count("num_readings", 100000);
            if (n == 0) r.fail("FLASER: no readings");
            CarmenScan s;
            std::vector<double> ranges(static_cast<std::size_t>(n));
            for (auto& v : ranges)
                v = r.number("range reading");
            r.number("x");
            r.number("y");
            r.number("theta");
            s.odometry.x = r.number("odom_x");
            s.odometry.y = r.number("odom_y");
            s.odometry.yaw = r.number("odom_theta");
            s.t = r.number("ipc_timestamp");
            r.end(2);
            const double fov = std::numbers::pi;
            s.scan.first_bearing = -fov / 2;
            s.scan.bearing_step = (n % 2 == 1 && n > 1) ? fov / (n - 1) : fov / n;
            s.line = line_no;
            s.scan.t = s.t;
            flaser_raw.push_back(std::move(ranges));
            flaser_index.push_back(log.scans.size());
            log.scans.push_back(std::move(s));
        } else if (kind == "ROBOTLASER1") {
            CarmenScan s;
            r.number("laser_type");
            s.scan.first_bearing = r.number("start_angle");
            r.number("field_of_view");
            s.scan.bearing_step = r.number("angular_resolution");
            s.max_range = r.number("maximum_range");
            r.number("accuracy");
            r.number("remission_mode");
            const int n = r.count("num_readings", 100000);
            if (n == 0) r.fail("ROBOTLASER1: no readings");
            if (!(s.max_range > 0)) r.fail("ROBOTLASER1: maximum_range must be > 0");
            s.scan.range.resize(static_cast<std::size_t>(n));
            for (auto& v : s.scan.range)
                v = noReturn(r.number("range reading"), s.max_range);
            const int m = r.count("num_remissions", 100000);
            for (int i = 0; i < m; ++i)
                r.number("remission value");
            Pose2D laser, robot;
            laser.x = r.number("laser_pose_x");
            laser.y = r.number("laser_pose_y");
            laser.yaw = r.number("laser_pose_theta");
            robot.x = r.number("robot_pose_x");
            robot.y = r.number("robot_pose_y");
            robot.yaw = r.number("robot_pose_theta");
            for (const char* w :
                 {"laser_tv", "laser_rv", "forward_safety_dist", "side_safety_dist", "turn_axis"})
                r.number(w);
            s.t = r.number("timestamp");
            r.end(2);
            s.odometry = robot;
            s.laser_offset = between(robot, laser);
            s.line = line_no;
            s.scan.t = s.t;
            log.scans.push_back(std::move(s));
        } else if (kind == "ODOM") {
            CarmenOdometry o;
            o.pose.x = r.number("x");
            o.pose.y = r.number("y");
            o.pose.yaw = r.number("theta");
            o.tv = r.number("tv");
            o.rv = r.number("rv");
            r.number("accel");
            o.t = r.number("ipc_timestamp");
            r.end(2);
            log.odometry.push_back(o);
        } else {
            ++log.skipped_lines;
        }
    }
    // FLASER: the PARAMs apply wherever they appear in the file.
    const double max_range = paramNumber(log, "robot_front_laser_max", options.flaser_max_range);
    const Pose2D offset{paramNumber(log, "robot_frontlaser_offset", 0.0),
                        paramNumber(log, "robot_frontlaser_side_offset", 0.0),
                        paramNumber(log, "robot_frontlaser_angular_offset", 0.0)};
    for (std::size_t i = 0; i < flaser_index.size(); ++i) {
        CarmenScan& s = log.scans[flaser_index[i]];
        s.max_range = max_range;
        s.laser_offset = offset;
        s.scan.range.reserve(flaser_raw[i].size());
        for (double v : flaser_raw[i])
            s.scan.range.push_back(noReturn(v, max_range));
    }
    return log;
}

std::vector<Relation> parseRelations(std::istream& in, const std::string& name) {
    std::vector<Relation> out;
    std::string text;
    int line_no = 0;
    while (std::getline(in, text)) {
        ++line_no;
        LineReader r{name, line_no, split(text)};
        if (r.tokens.empty() || r.tokens[0][0] == '#') continue;
        r.tokens.insert(r.tokens.begin(), "relation");
        Relation rel;
        rel.t1 = r.number("t1");
        rel.t2 = r.number("t2");
        rel.delta.x = r.number("x");
        rel.delta.y = r.number("y");
        r.number("z");
        r.number("roll");
        r.number("pitch");
        rel.delta.yaw = r.number("yaw");
        r.end(0);
        out.push_back(rel);
    }
    return out;
}

std::optional<Pose2D> PoseTimeline::at(double t, double tolerance) const {
    auto it = poses_.lower_bound(t - tolerance);
    if (it == poses_.end() || it->first > t + tolerance) return std::nullopt;
    // The closest of the candidates within the tolerance.
    auto best = it;
    for (; it != poses_.end() && it->first <= t + tolerance; ++it)
        if (std::abs(it->first - t) < std::abs(best->first - t)) best = it;
    return best->second;
}

RelationStats evaluateRelations(const std::vector<Relation>& relations,
                                const std::function<std::optional<Pose2D>(double t)>& pose_at) {
    RelationStats s;
    double st = 0, st2 = 0, sr = 0, sr2 = 0;
    for (const auto& rel : relations) {
        const auto p1 = pose_at(rel.t1), p2 = pose_at(rel.t2);
        if (!p1 || !p2) {
            ++s.missing;
            continue;
        }
        const Pose2D e = compose(between(*p1, *p2), inverse(rel.delta));
        const double et = std::hypot(e.x, e.y);
        const double er = std::abs(wrapAngle(e.yaw)) * 180.0 / std::numbers::pi;
        st += et;
        st2 += et * et;
        sr += er;
        sr2 += er * er;
        ++s.relations;
    }
    if (s.relations > 0) {
        const double n = static_cast<double>(s.relations);
        s.trans_mean = st / n;
        s.rot_mean = sr / n;
        s.trans_std = std::sqrt(std::max(0.0, st2 / n - s.trans_mean * s.trans_mean));
        s.rot_std = std::sqrt(std::max(0.0, sr2 / n - s.rot_mean * s.rot_mean));
    }
    return s;
}

}  // namespace kestrel::slam
