#include "kestrel/sim/simulator.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "kestrel/sensors/frames.h"
#include "kestrel/sim/rng_streams.h"

namespace kestrel::sim {

namespace {

const World& requireWorld(const std::shared_ptr<const World>& world) {
    if (!world) throw std::invalid_argument("simulator needs a world");
    return *world;
}

const SimulatorConfig& requireValid(const SimulatorConfig& c) {
    if (auto err = validate(c)) throw std::invalid_argument(*err);
    return c;
}

}  // namespace

std::optional<std::string> validate(const SimulatorConfig& c) {
    if (!(c.step_dt > 0 && c.step_dt <= 0.01)) return "step_dt must be in (0, 0.01] s";
    if (!c.takeoff_position.allFinite()) return "takeoff_position must be finite";
    if (!std::isfinite(c.takeoff_yaw)) return "takeoff_yaw must be finite";
    if (auto e = validate(c.lidar); !e.empty()) return e;
    if (auto e = validate(c.vehicle)) return e;
    if (auto e = validate(c.battery)) return e;
    if (auto e = validate(c.wind)) return e;
    if (auto e = validate(c.imu)) return e;
    if (auto e = validate(c.sonar)) return e;
    if (auto e = validate(c.baro)) return e;
    if (auto e = validate(c.dosimeter)) return e;
    if (auto e = validate(c.power_module)) return e;
    if (auto e = validate(c.faults)) return e;
    return std::nullopt;
}

Simulator::Simulator(std::shared_ptr<const World> world, const SimulatorConfig& config)
    : config_(requireValid(config)),
      world_(std::move(world)),
      lidar_(config_.lidar),
      dynamics_(config_.vehicle, config_.battery, requireWorld(world_), config_.takeoff_position,
                config_.takeoff_yaw),
      wind_(config_.wind, makeStream(config_.seed, "wind")),
      imu_(config_.imu, config_.vehicle.gravity, makeStream(config_.seed, "imu"),
           makeStream(config_.seed, "imu.errors")),
      sonar_(config_.sonar, makeStream(config_.seed, "sonar"),
             makeStream(config_.seed, "sonar.multipath")),
      baro_(config_.baro, dynamics_.state().position.z() - config_.vehicle.initial_height,
            makeStream(config_.seed, "baro")),
      dosimeter_(config_.dosimeter, makeStream(config_.seed, "dosimeter")),
      power_module_(config_.power_module, makeStream(config_.seed, "power_module")),
      lidar_rng_(makeStream(config_.seed, "lidar")),
      faults_(config_.faults),
      lidar_out_(makeStream(config_.seed, "fault.lidar")),
      imu_out_(makeStream(config_.seed, "fault.imu")),
      sonar_out_(makeStream(config_.seed, "fault.sonar")),
      baro_out_(makeStream(config_.seed, "fault.baro")),
      dose_out_(makeStream(config_.seed, "fault.dosimeter")),
      battery_out_(makeStream(config_.seed, "fault.battery")) {}

bool Simulator::due(double rate_hz) const {
    const auto period =
        static_cast<std::uint64_t>(std::max(1.0, std::round(1.0 / (rate_hz * config_.step_dt))));
    return steps_ % period == 0;
}

sensors::SensorFrame Simulator::step(const sensors::VehicleCommand& command) {
    const double dt = config_.step_dt;
    const double t = static_cast<double>(steps_ + 1) * dt;
    wind_.advance(dt);
    dynamics_.step(dt, t, command, wind_.velocity(), events_);
    ++steps_;
    clock_.set(t);
    faults_.reportTransitions(t, events_);

    const VehicleState& s = dynamics_.state();
    sensors::SensorFrame frame;
    frame.t = t;
    if (due(config_.imu.rate_hz))
        frame.imu = imu_out_.apply(faults_.active(SensorId::Imu, t),
                                   imu_.sample(t, s, s.thrust / dynamics_.weight()), t);
    if (due(config_.sonar.rate_hz))
        frame.sonar =
            sonar_out_.apply(faults_.active(SensorId::Sonar, t), sonar_.sample(t, s, *world_), t);
    if (due(config_.baro.rate_hz)) {
        auto b = baro_.sample(t, s, dynamics_.clearance(), s.thrust / dynamics_.weight());
        frame.baro = baro_out_.apply(faults_.active(SensorId::Baro, t), b, t);
    }
    if (config_.dosimeter.enabled && due(config_.dosimeter.rate_hz))
        frame.dose = dose_out_.apply(faults_.active(SensorId::Dosimeter, t),
                                     dosimeter_.sample(t, s.position, *world_), t);
    if (due(config_.power_module.rate_hz)) {
        const Battery& pack = dynamics_.battery();
        frame.battery =
            battery_out_.apply(faults_.active(SensorId::Battery, t),
                               power_module_.sample(t, pack.voltage(), pack.current()), t);
    }
    if (config_.lidar_enabled && due(config_.lidar.rate_hz)) {
        auto scan = lidar_.scan(*world_, s.position, frames::bodyToWorld(s.roll, s.pitch, s.yaw), t,
                                lidar_rng_);
        frame.lidar = lidar_out_.apply(faults_.active(SensorId::Lidar, t), std::move(scan), t);
    }
    return frame;
}

Truth Simulator::groundTruth() const {
    const VehicleState& s = dynamics_.state();
    Truth truth;
    truth.t = time();
    truth.position = s.position;
    truth.velocity = s.velocity;
    truth.roll = s.roll;
    truth.pitch = s.pitch;
    truth.yaw = s.yaw;
    truth.battery_percent = dynamics_.battery().percent();
    truth.battery_voltage = dynamics_.battery().voltage();
    const auto clearance = dynamics_.clearance();
    truth.height_above_ground = clearance ? *clearance : std::numeric_limits<double>::quiet_NaN();
    truth.collided = s.crashed;
    truth.landed = s.landed;
    truth.motors_on = s.motors_on;
    return truth;
}

std::vector<SimEvent> Simulator::takeEvents() {
    return std::exchange(events_, {});
}

void Simulator::injectFault(SensorId sensor, FaultKind kind, std::optional<double> at) {
    faults_.inject(sensor, kind, std::max(time(), at.value_or(time())));
}

void Simulator::clearFault(SensorId sensor) {
    faults_.clear(sensor, time());
}

}  // namespace kestrel::sim
