// FrameGuard: the flight loop's check of every SensorFrame before the stack sees it, so a
// misbehaving source (a driver bug, a device sending garbage, a clock jump) is reported and never
// crashes the loop or corrupts its state.
//   - A frame whose time is not finite or not after the previous frame's is dropped whole.
//   - A sample whose time is not finite, after its frame's, or more than `max_sample_age_s`
//     before it is dropped.
//   - Values: sonar range NaN (no lock) or within [0, 100] m; barometer height finite within
//     ±10 km; dose rate finite and >= 0; LiDAR geometry finite with a step > 0 and ranges NaN
//     (no return) or within [0, 1000] m — a few out-of-range beams (up to 5 %) become NaN, more
//     drop the scan (a broken device: the LiDAR watchdog's Table 5.2 response follows). The IMU's
//     values are the stack's ImuValidator's business (its Table 5.2 response); the battery's the
//     BatteryMonitor's.
// Each problem becomes a Warning from source `Sensors` naming the sensor ("sonar dropped: range
// -3 m (1 so far)"), at most once per `notice_interval_s` per sensor.
// Pure; not thread-safe (the loop thread).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "kestrel/sensors/samples.h"

namespace kestrel::safety {

struct FrameGuardNotice {
    std::string source;  // MSG source (one word): "Sensors"
    std::string text;
};

class FrameGuard {
  public:
    struct Config {
        double max_sample_age_s = 1.0;
        double notice_interval_s = 5.0;
    };
    FrameGuard() : FrameGuard(Config{}) {}
    explicit FrameGuard(Config config) : config_(config) {}

    // The frame as the stack may see it; nullopt when the whole frame is dropped.
    std::optional<sensors::SensorFrame> check(sensors::SensorFrame frame);
    std::vector<FrameGuardNotice> takeNotices();

  private:
    enum Channel { kFrame, kImu, kLidar, kSonar, kBaro, kDose, kBattery, kChannels };
    // `dropped`: a sample or frame was dropped (counted); else only a notice.
    void note(Channel c, double t, const std::string& why, bool dropped = true);
    template <class Sample>
    bool timeOk(Channel c, const std::optional<Sample>& s, double frame_t);

    Config config_;
    std::optional<double> last_t_;
    std::array<std::size_t, kChannels> dropped_{};
    std::array<double, 2 * kChannels> last_notice_t_{};  // per channel: notices, drops
    std::array<bool, 2 * kChannels> noticed_{};
    std::vector<FrameGuardNotice> notices_;
};

}  // namespace kestrel::safety
