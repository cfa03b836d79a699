// Hover-throttle estimate: the throttle that balances the weight, learned in flight from the
// measured thrust per unit of throttle, so the controller's feed-forward follows payload changes
// and the battery's sag (a sagging pack gives less thrust per throttle, the estimate rises).
//
// Model: the motors follow the throttle with a first-order lag (motor_time_constant); in the air
// the specific force is thrust / mass along body z, so hover = throttle_eff · g / |f|. A known
// pack voltage (optional) also scales the output instantly: the estimate is kept at the nominal
// voltage and multiplied by nominal / measured (thrust ~ voltage at a given throttle), so a sudden
// sag under load is compensated before the slow estimate notices.
// Units: throttle 0..1, m/s², s, V. Pure, not thread-safe.
#pragma once

#include <optional>
#include <string>

namespace kestrel::control {

struct HoverConfig {
    double initial = 0.5;               // throttle, the vehicle's nominal hover (sim: 0.5)
    double gravity = 9.81;              // m/s²
    double time_constant = 3.0;         // s, learning time constant
    double motor_time_constant = 0.05;  // s, the motors' lag (sim VehicleConfig)
    double min = 0.25, max = 0.8;       // throttle, limits of the estimate
    double nominal_voltage = 14.8;      // V (4S)
};

std::optional<std::string> validate(const HoverConfig& c);

class HoverEstimator {
  public:
    explicit HoverEstimator(const HoverConfig& config = {});

    // Once per control step: the throttle just commanded, |specific force| (m/s²), and whether
    // the vehicle is airborne (on the ground the floor carries the weight: no learning).
    void update(double dt, double throttle_commanded, double specific_force, bool airborne);
    void setVoltage(std::optional<double> volts) { voltage_ = volts; }
    // Hover throttle to use now (at the present voltage).
    double hover() const;
    double learned() const { return hover_nominal_; }  // at the nominal voltage
    void reset();

  private:
    HoverConfig config_;
    double hover_nominal_;
    double throttle_eff_ = 0;
    std::optional<double> voltage_;
};

}  // namespace kestrel::control
