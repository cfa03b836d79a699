// One PID loop with observable terms and anti-windup, the building block of both controllers.
//
// Contract: update(error, dt) returns out = P + I + D clamped to [out_min, out_max], where
//   P = kp·error, I = the integral term (ki·∫error, already scaled, clamped to ±i_limit),
//   D = kd·d(error)/dt, or kd·(−measurement rate) when the caller supplies one (avoids the
//       derivative kick of a setpoint step; the thesis loops used the error's derivative).
// Anti-windup: conditional integration (clamping) — the integral does not grow while the output
// is saturated in the direction the error pushes — plus optional back-calculation (the integral
// is bled by kb·(out_sat − out_unsat)), so it recovers quickly from saturation.
// Units are the caller's (error unit in, output unit out); dt in s. Pure, no I/O, not
// thread-safe (one control thread).
#pragma once

#include <optional>
#include <string>

namespace kestrel::control {

struct PidConfig {
    double kp = 0;         // output per error unit
    double ki = 0;         // output per (error unit · s)
    double kd = 0;         // output per (error unit / s)
    double i_limit = 1e9;  // |I term| limit, output units
    double out_min = -1e9;
    double out_max = 1e9;
    double back_calculation = 0;  // 1/s, back-calculation gain kb (0 = clamping only)
};

// Empty when valid, otherwise the reason naming the field.
std::optional<std::string> validate(const PidConfig& c);

// What one update produced: the numbers the seed tuned its gains from (STATUS, telemetry, black
// box).
struct PidTerms {
    double error = 0;
    double p = 0, i = 0, d = 0;
    double out = 0;          // after clamping
    bool saturated = false;  // out was clamped
};

class Pid {
  public:
    Pid() = default;
    explicit Pid(const PidConfig& config) : config_(config) {}

    // error: setpoint − measurement. rate: optional d(measurement)/dt for the D term. dt ≤ 0 →
    // no integration and no derivative (first call after a reset).
    PidTerms update(double error, double dt, std::optional<double> measurement_rate = {});
    // Clears the integral and the derivative memory (on take-off, mode changes, avoidance).
    void reset();
    // Presets the integral term (output units), e.g. to hand over without a jump.
    void setIntegral(double i);

    const PidTerms& last() const { return last_; }
    const PidConfig& config() const { return config_; }

  private:
    PidConfig config_;
    double integral_ = 0;  // output units
    std::optional<double> prev_error_;
    PidTerms last_;
};

}  // namespace kestrel::control
