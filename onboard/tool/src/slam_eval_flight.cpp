#include "slam_eval_flight.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numbers>
#include <random>
#include <stdexcept>

#include "kestrel/control/flight_stack.h"
#include "kestrel/sim/scenario.h"
#include "kestrel/sim/scenario_config.h"
#include "kestrel/sim/simulator.h"

namespace kestrel::tool {

namespace {

struct Waypoint {
    Eigen::Vector3d offset;  // m from the take-off point (z: above the take-off height)
    double yaw_deg;          // absolute heading to turn to on arrival
};

// The loop; see the header. Heights are above the take-off point's ground.
const Waypoint kLoop[] = {
    {{3.0, 0.0, 2.0}, 0},     {{3.0, 2.0, 2.5}, 90}, {{0.0, 2.0, 1.5}, 180},
    {{-1.0, -1.5, 3.0}, -90}, {{2.0, -2.0, 2.0}, 0}, {{0.0, 0.0, 1.5}, 0},
};

}  // namespace

double percentile(std::vector<double> values, double p) {
    if (values.empty()) return 0;
    std::sort(values.begin(), values.end());
    const double rank = std::ceil(p / 100.0 * static_cast<double>(values.size()));
    const auto i = static_cast<std::size_t>(std::clamp(rank, 1.0, double(values.size()))) - 1;
    return values[i];
}

SimFlight recordSimFlight(const SimFlightPlan& plan) {
    std::string err;
    const auto scenario = sim::loadScenario(plan.scenario, &err);
    if (!scenario) throw std::runtime_error(err);
    std::shared_ptr<const sim::World> world = sim::buildWorld(*scenario);
    sim::SimulatorConfig config = sim::simulatorConfigFor(*scenario, plan.seed);
    config.imu.heading_drift_deg_per_min = plan.heading_drift_deg_per_min;
    config.lidar.rate_hz = plan.lidar_rate_hz;
    if (plan.gusts) config.wind.gust_sigma = {0.5, 0.5, 0.2};
    sim::Simulator sim(world, config);
    control::FlightStack stack{control::FlightStackConfig{}};

    // Waypoints inside the scenario's bounds with a 1.5 m margin.
    const Eigen::Vector3d home = config.takeoff_position;
    Eigen::Vector3d lo = home + Eigen::Vector3d(-1e9, -1e9, 0.8);
    Eigen::Vector3d hi = home + Eigen::Vector3d(1e9, 1e9, 1e9);
    if (scenario->geofence) {
        lo = lo.cwiseMax(scenario->geofence->min() + Eigen::Vector3d::Constant(1.5));
        hi = hi.cwiseMin(scenario->geofence->max() - Eigen::Vector3d::Constant(1.5));
    }

    std::mt19937_64 rng(plan.seed * 7919 + 17);
    std::normal_distribution<double> noise(0.0, 1.0);
    std::deque<control::PositionFix> in_flight;
    double next_fix_t = 0;
    std::optional<sensors::ImuSample> imu;
    sensors::VehicleCommand command;
    SimFlight flight;
    bool took_off = false;
    double airborne_since = -1, last_command_t = 0;
    std::size_t next_waypoint = 0;
    const double max_time = plan.seconds + 60;  // take-off allowance

    while (sim.time() < max_time) {
        const sensors::SensorFrame frame = sim.step(command);
        const sim::Truth truth = sim.groundTruth();
        if (truth.collided) {
            flight.collided = true;
            break;
        }
        if (frame.t >= next_fix_t - 1e-9) {  // the SLAM stand-in (header)
            next_fix_t = frame.t + 0.05;
            control::PositionFix f;
            f.t = frame.t;
            f.x = truth.position.x() + 0.02 * noise(rng);
            f.y = truth.position.y() + 0.02 * noise(rng);
            f.yaw = truth.yaw + 0.005 * noise(rng);
            f.covariance = Eigen::Matrix3d::Identity() * 0.02 * 0.02;
            f.yaw_variance = 0.005 * 0.005;
            in_flight.push_back(f);
        }
        std::optional<control::PositionFix> deliver;
        if (!in_flight.empty() && frame.t >= in_flight.front().t + 0.05 - 1e-9) {
            deliver = in_flight.front();
            in_flight.pop_front();
        }
        if (frame.imu) imu = frame.imu;
        if (frame.lidar && imu && took_off) {
            SimFlightScan s;
            s.input.t = frame.lidar->t;
            s.input.scan = *frame.lidar;
            s.input.roll = imu->roll;
            s.input.pitch = imu->pitch;
            s.input.heading = imu->yaw;
            s.input.height = stack.status().height.height;
            s.truth_position = truth.position;
            s.truth_yaw = truth.yaw;
            flight.scans.push_back(std::move(s));
        }
        command = stack.update(frame, deliver);

        if (!took_off) {
            if (frame.t > 1.0) {
                if (!stack.takeoff(1.5)) throw std::runtime_error("take-off refused");
                took_off = true;
                last_command_t = frame.t;
            }
            continue;
        }
        if (airborne_since < 0 && stack.state() == control::FlightState::Hold)
            airborne_since = frame.t;
        if (airborne_since >= 0 && frame.t - airborne_since >= plan.seconds) break;
        if (stack.state() == control::FlightState::Hold && frame.t - last_command_t > 1.0) {
            const Waypoint& w = kLoop[next_waypoint % std::size(kLoop)];
            ++next_waypoint;
            const Eigen::Vector3d target = (home + w.offset).cwiseMax(lo).cwiseMin(hi);
            stack.goTo(target);  // a refusal (geofence) just moves on to the next waypoint
            stack.yaw(w.yaw_deg * std::numbers::pi / 180.0);
            last_command_t = frame.t;
        }
    }
    flight.flight_seconds = airborne_since >= 0 ? sim.time() - airborne_since : 0;
    return flight;
}

SimRunScore runSimFlight(const SimFlight& flight, slam::SlamEngine& engine, std::ostream* trace) {
    engine.reset();
    SimRunScore score;
    if (flight.scans.empty()) return score;
    const Eigen::Vector2d origin = flight.scans.front().truth_position.head<2>();
    double sq_sum = 0;
    score.scan_ms.reserve(flight.scans.size());
    if (trace)
        *trace << "t,x,y,yaw,true_x,true_y,true_yaw,accepted,degenerate,correspondences,rms,"
                  "iterations,retries,sxx,syy,syaw\n";
    for (const auto& s : flight.scans) {
        const slam::SlamFix f = engine.process(s.input);
        ++score.scans;
        score.accepted += f.accepted ? 1 : 0;
        score.degenerate += f.degenerate ? 1 : 0;
        score.scan_ms.push_back(f.time_ms);
        if (f.inserted) {
            ++score.inserted;
            score.insert_ms.push_back(f.insert_ms);
        }
        const Eigen::Vector2d est = origin + Eigen::Vector2d(f.x, f.y);
        sq_sum += (est - s.truth_position.head<2>()).squaredNorm();
        if (trace)
            *trace << s.input.t << ',' << est.x() << ',' << est.y() << ',' << f.yaw << ','
                   << s.truth_position.x() << ',' << s.truth_position.y() << ',' << s.truth_yaw
                   << ',' << f.accepted << ',' << f.degenerate << ',' << f.correspondences << ','
                   << f.rms << ',' << f.iterations << ',' << f.retries << ','
                   << std::sqrt(f.covariance(0, 0)) << ',' << std::sqrt(f.covariance(1, 1)) << ','
                   << std::sqrt(f.covariance(2, 2)) << '\n';
        const double heading_err =
            std::abs(std::remainder(f.yaw - s.truth_yaw, 2 * std::numbers::pi)) * 180 /
            std::numbers::pi;
        score.final_heading_err_deg = heading_err;
        score.max_heading_err_deg = std::max(score.max_heading_err_deg, heading_err);
        score.map_points = f.map_points;
    }
    score.ate_rmse_m = std::sqrt(sq_sum / static_cast<double>(score.scans));
    return score;
}

}  // namespace kestrel::tool
