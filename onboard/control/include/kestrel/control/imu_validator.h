// ImuValidator: is an orientation-sensor sample physically plausible? Finite is not enough: a
// sensor that outputs garbage (a corrupted frame, a failing chip) produces finite values far
// outside what this vehicle can do, or jumps no airframe can make in one sample, and a controller
// fed with them acts on them. Table 5.2 treats an implausible sample like a missing one (the
// flight stack's IMU timeout: level trim, throttle just below hover; the safety monitor: notify,
// re-initialise).
//
// Checks, in order (the first failure is reported): every value finite; |roll|, |pitch| ≤
// max_tilt; |yaw| ≤ π + 0.01 (the sensor reports a wrapped heading); each specific-force axis
// within ±max_accel and its norm within [min_accel_norm, max_accel]; each body rate within
// ±max_rate; and against the last ACCEPTED sample, the attitude change no larger than
// max_rate · Δt + jump_margin (a rate no airframe reaches, or a jump); and not frozen: a sample
// whose nine values all equal the previous sample's, max_identical times in a row, is a sensor
// repeating itself (a real IMU's noise never repeats all nine readings), not a still vehicle.
// Units: rad, m/s², rad/s, s. Pure; one instance per consumer (it keeps the last accepted
// sample); not thread-safe.
#pragma once

#include <optional>
#include <string>

#include "kestrel/sensors/samples.h"

namespace kestrel::control {

struct ImuValidatorConfig {
    double max_tilt = 1.0;        // rad (57°; the controllers cap the tilt at 0.35 rad)
    double max_accel = 40.0;      // m/s² per axis and in norm (≈ 4 g)
    double min_accel_norm = 2.0;  // m/s²: below, the vehicle would be in free fall
    double max_rate = 10.0;       // rad/s (≈ 570°/s)
    double jump_margin = 0.05;    // rad, allowed beyond max_rate · Δt (sensor noise)
    int max_identical = 10;       // consecutive bit-identical samples → frozen (0.1 s at 100 Hz)
};

std::optional<std::string> validate(const ImuValidatorConfig& c);

class ImuValidator {
  public:
    explicit ImuValidator(const ImuValidatorConfig& config = {});
    // nullopt: plausible (and remembered as the last accepted sample); else why not, e.g.
    // "roll 2.41 rad beyond 1.00 rad".
    std::optional<std::string> check(const sensors::ImuSample& s);
    void reset() {
        last_.reset();
        prev_raw_.reset();
        identical_ = 0;
    }

  private:
    ImuValidatorConfig config_;
    std::optional<sensors::ImuSample> last_;
    std::optional<sensors::ImuSample> prev_raw_;  // the previous sample, accepted or not
    int identical_ = 0;                           // consecutive repeats of prev_raw_
};

}  // namespace kestrel::control
