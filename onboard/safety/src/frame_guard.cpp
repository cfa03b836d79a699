#include "kestrel/safety/frame_guard.h"

#include <cmath>
#include <cstdio>
#include <utility>

namespace kestrel::safety {
namespace {

// More beams than this share out of range: the scan is garbage, not a scan with a few bad beams.
constexpr double kMaxAbsurdBeamShare = 0.05;

const char* channelName(int c) {
    static constexpr const char* kNames[] = {
        "", "orientation sensor", "LiDAR", "sonar", "barometer", "dosimeter", "battery monitor"};
    return kNames[c];
}

std::string format(const char* fmt, double a, double b = 0) {
    char buf[128];
    std::snprintf(buf, sizeof buf, fmt, a, b);
    return buf;
}

}  // namespace

void FrameGuard::note(Channel c, double t, const std::string& why, bool dropped) {
    const auto i = static_cast<std::size_t>(c);
    if (dropped) ++dropped_[i];
    // Drops and mere notices are rate-limited apart: a drop is never hidden behind a notice.
    const std::size_t slot = 2 * i + (dropped ? 1 : 0);
    if (noticed_[slot] && t - last_notice_t_[slot] < config_.notice_interval_s) return;
    noticed_[slot] = true;
    last_notice_t_[slot] = t;
    const std::string who = c == kFrame ? "sensor frame" : std::string(channelName(c));
    if (!dropped) {
        notices_.push_back({"Sensors", who + ": " + why});
        return;
    }
    notices_.push_back(
        {"Sensors", who + " dropped: " + why + " (" + std::to_string(dropped_[i]) + " so far)"});
}

template <class Sample>
bool FrameGuard::timeOk(Channel c, const std::optional<Sample>& s, double frame_t) {
    if (!s) return true;
    if (!std::isfinite(s->t)) {
        note(c, frame_t, "its time is not a number");
        return false;
    }
    if (s->t > frame_t + 1e-9) {
        note(c, frame_t,
             format("stamped %.3f s after its frame (%.3f s)", s->t - frame_t, frame_t));
        return false;
    }
    if (s->t < frame_t - config_.max_sample_age_s) {
        note(c, frame_t, format("%.3f s older than its frame", frame_t - s->t));
        return false;
    }
    return true;
}

std::optional<sensors::SensorFrame> FrameGuard::check(sensors::SensorFrame f) {
    const double t = f.t;
    if (!std::isfinite(t)) {
        note(kFrame, last_t_.value_or(0), "its time is not a number");
        return std::nullopt;
    }
    if (last_t_ && t <= *last_t_) {
        note(kFrame, *last_t_, format("time went back from %.4f s to %.4f s", *last_t_, t));
        return std::nullopt;
    }
    last_t_ = t;
    if (!timeOk(kImu, f.imu, t)) f.imu.reset();
    if (!timeOk(kLidar, f.lidar, t)) f.lidar.reset();
    if (!timeOk(kSonar, f.sonar, t)) f.sonar.reset();
    if (!timeOk(kBaro, f.baro, t)) f.baro.reset();
    if (!timeOk(kDose, f.dose, t)) f.dose.reset();
    if (!timeOk(kBattery, f.battery, t)) f.battery.reset();

    if (f.sonar && !std::isnan(f.sonar->range) && !(f.sonar->range >= 0 && f.sonar->range <= 100)) {
        note(kSonar, t, format("range %.3g m", f.sonar->range));
        f.sonar.reset();
    }
    if (f.baro && !(std::isfinite(f.baro->height) && std::abs(f.baro->height) <= 1e4)) {
        note(kBaro, t, format("height %.3g m", f.baro->height));
        f.baro.reset();
    }
    if (f.dose && !(std::isfinite(f.dose->rate) && f.dose->rate >= 0)) {
        note(kDose, t, format("rate %.3g uSv/h", f.dose->rate));
        f.dose.reset();
    }
    if (f.lidar) {
        sensors::LidarScan& s = *f.lidar;
        if (!std::isfinite(s.first_bearing) || !(s.bearing_step > 0) ||
            !std::isfinite(s.bearing_step) || s.range.empty()) {
            note(kLidar, t, "scan geometry is not usable");
            f.lidar.reset();
        } else {
            std::size_t bad = 0;
            for (const float r : s.range)
                bad += !std::isnan(r) && !(r >= 0 && r <= 1000);
            if (static_cast<double>(bad) >
                kMaxAbsurdBeamShare * static_cast<double>(s.range.size())) {
                // A device this broken is not a scan with some bad beams: treated as missing,
                // so the LiDAR watchdog's response (Table 5.2: hold, re-initialise) follows.
                note(kLidar, t,
                     format("%.0f of %.0f beams out of range (not in 0..1000 m)",
                            static_cast<double>(bad), static_cast<double>(s.range.size())));
                f.lidar.reset();
            } else if (bad > 0) {
                // The scan is kept: its other beams are good, and SLAM skips NaN beams.
                for (float& r : s.range)
                    if (!std::isnan(r) && !(r >= 0 && r <= 1000)) r = std::nanf("");
                note(kLidar, t,
                     format("%.0f beams out of range (not in 0..1000 m) read as no return",
                            static_cast<double>(bad)),
                     false);
            }
        }
    }
    return f;
}

std::vector<FrameGuardNotice> FrameGuard::takeNotices() {
    return std::exchange(notices_, {});
}

}  // namespace kestrel::safety
