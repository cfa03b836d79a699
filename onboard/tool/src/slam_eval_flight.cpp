#include "slam_eval_flight.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

#include "kestrel/control/flight_stack.h"
#include "kestrel/sim/scenario.h"
#include "kestrel/sim/scenario_config.h"
#include "kestrel/sim/simulator.h"
#include "kestrel/sim/world.h"
#include "kestrel/slam/imu_velocity.h"
#include "kestrel/slam/loop_closure.h"
#include "kestrel/slam/projection.h"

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

// Distance from `p` to the nearest geometry, by bisection on the sphere query (to 1 cm, capped).
double clearanceAt(const sim::World& world, const Eigen::Vector3d& p) {
    double lo = 0, hi = 5.0;
    if (!world.intersectsSphere(p, hi)) return hi;
    while (hi - lo > 0.01) {
        const double mid = 0.5 * (lo + hi);
        (world.intersectsSphere(p, mid) ? hi : lo) = mid;
    }
    return lo;
}

}  // namespace

Eigen::Vector3d clipLeg(const sim::World& world, const Eigen::Vector3d& from,
                        const Eigen::Vector3d& to, double clearance) {
    const Eigen::Vector3d d = to - from;
    const int steps = static_cast<int>(std::ceil(d.norm() / 0.05));
    Eigen::Vector3d last = from;
    for (int i = 1; i <= steps; ++i) {
        // The last sample is `to` itself (from + d may differ from it in the last bit).
        const Eigen::Vector3d p = i == steps ? to : from + d * (static_cast<double>(i) / steps);
        if (world.intersectsSphere(p, clearance)) break;
        last = p;
    }
    return last;
}

namespace {

bool segmentFree(const sim::World& world, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                 double clearance) {
    return clipLeg(world, from, to, clearance) == to;
}

// The points slideLeg walks through (from excluded), one per 5 cm step taken.
std::vector<Eigen::Vector3d> slidePath(const sim::World& world, const Eigen::Vector3d& from,
                                       const Eigen::Vector3d& to, double clearance) {
    std::vector<Eigen::Vector3d> path;
    const Eigen::Vector3d d = to - from;
    const int steps = static_cast<int>(std::ceil(d.norm() / 0.05));
    if (steps == 0) return path;
    const Eigen::Vector3d step = d / steps;
    // Per step: the whole step, else without one axis, else one axis alone (larger first).
    std::vector<Eigen::Vector3d> tries;
    std::array<int, 3> axes{0, 1, 2};
    std::sort(axes.begin(), axes.end(),
              [&](int a, int b) { return std::abs(step[a]) > std::abs(step[b]); });
    tries.push_back(step);
    for (int a : {axes[2], axes[1], axes[0]}) {  // drop the smallest component first
        Eigen::Vector3d t = step;
        t[a] = 0;
        tries.push_back(t);
    }
    for (int a : axes)
        tries.push_back(Eigen::Vector3d::Unit(a) * step[a]);
    Eigen::Vector3d p = from;
    for (int i = 0; i < steps; ++i) {
        bool moved = false;
        for (const Eigen::Vector3d& t : tries) {
            if (t.squaredNorm() == 0 || world.intersectsSphere(p + t, clearance)) continue;
            p += t;
            path.push_back(p);
            moved = true;
            break;
        }
        if (!moved) break;
    }
    return path;
}

}  // namespace

Eigen::Vector3d slideLeg(const sim::World& world, const Eigen::Vector3d& from,
                         const Eigen::Vector3d& to, double clearance) {
    const auto path = slidePath(world, from, to, clearance);
    return path.empty() ? from : path.back();
}

std::vector<Eigen::Vector3d> planLeg(const sim::World& world, const Eigen::Vector3d& from,
                                     const Eigen::Vector3d& to, double clearance) {
    const auto path = slidePath(world, from, to, clearance);
    std::vector<Eigen::Vector3d> waypoints;
    if (path.empty()) return waypoints;
    // String pulling: a corner wherever the straight line from the last corner stops being free.
    Eigen::Vector3d anchor = from;
    for (std::size_t i = 1; i < path.size(); ++i)
        if (!segmentFree(world, anchor, path[i], clearance)) {
            anchor = path[i - 1];
            waypoints.push_back(anchor);
        }
    waypoints.push_back(path.back());
    return waypoints;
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
    if (!(plan.clearance_m >= config.vehicle.radius))
        throw std::runtime_error("the planning clearance must be at least the vehicle's radius");
    control::FlightStackConfig stack_config;
    // PieEye scaled to the planned clearance (header): the path keeps the clearance already.
    const double pie_scale = plan.clearance_m / stack_config.pie_eye.levels.front();
    if (pie_scale < 1)
        for (double& level : stack_config.pie_eye.levels)
            level *= pie_scale;
    control::FlightStack stack{stack_config};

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
    slam::ImuVelocityIntegrator accelerometer;  // the sweeps' ScanInput::imu_velocity
    sensors::VehicleCommand command;
    SimFlight flight;
    bool took_off = false;
    double airborne_since = -1, last_command_t = 0;
    std::size_t next_waypoint = 0;
    Eigen::Vector3d leg_start = home + Eigen::Vector3d(0, 0, 1.5);  // the take-off hover point
    std::deque<Eigen::Vector3d> pending;  // the current leg's remaining waypoints
    flight.min_clearance_m = std::numeric_limits<double>::infinity();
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
        if (frame.imu) {
            imu = frame.imu;
            accelerometer.add(*frame.imu);
        }
        if (frame.lidar && imu && took_off) {
            SimFlightScan s;
            s.input.t = frame.lidar->t;
            s.input.scan = *frame.lidar;
            s.input.roll = imu->roll;
            s.input.pitch = imu->pitch;
            s.input.heading = imu->yaw;
            s.input.height = stack.status().height.height;
            s.input.imu_velocity = accelerometer.at(frame.lidar->t);
            s.truth_position = truth.position;
            s.truth_velocity = truth.velocity;
            s.truth_yaw = truth.yaw;
            flight.scans.push_back(std::move(s));
            if (airborne_since >= 0)  // not the floor under the feet before take-off
                flight.min_clearance_m =
                    std::min(flight.min_clearance_m, clearanceAt(*world, truth.position));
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
            if (pending.empty()) {  // the next leg of the loop, planned from where the last ended
                const Waypoint& w = kLoop[next_waypoint % std::size(kLoop)];
                ++next_waypoint;
                const Eigen::Vector3d bounded = (home + w.offset).cwiseMax(lo).cwiseMin(hi);
                const auto legs = planLeg(*world, leg_start, bounded, plan.clearance_m);
                if (legs.size() != 1 || (legs.front() - bounded).norm() > 1e-6)
                    ++flight.clipped_legs;
                pending.assign(legs.begin(), legs.end());
                if (pending.empty()) pending.push_back(leg_start);  // blocked: turn in place
                stack.yaw(w.yaw_deg * std::numbers::pi / 180.0);
            }
            const Eigen::Vector3d target = pending.front();
            pending.pop_front();
            if (stack.goTo(target)) {  // a refusal just moves on to the next waypoint
                leg_start = target;
                flight.route.push_back(target);
            } else {
                ++flight.refused_commands;
            }
            last_command_t = frame.t;
        }
    }
    // Never measured (no scan once airborne): NaN, null in slam-eval's JSON; 0 would read as a
    // touch.
    if (!std::isfinite(flight.min_clearance_m))
        flight.min_clearance_m = std::numeric_limits<double>::quiet_NaN();
    flight.flight_seconds = airborne_since >= 0 ? sim.time() - airborne_since : 0;
    return flight;
}

SimRunScore runSimFlight(const SimFlight& flight, slam::SlamEngine& engine, std::ostream* trace) {
    engine.reset();
    SimRunScore score;
    if (flight.scans.empty()) return score;
    // Scored against ground truth in the simulator's frame: only the origin is moved (the
    // engine's frame starts at the first scan's body position). Its yaw is the orientation
    // sensor's at the start: the first scan's heading input (truth + noise + drift so far), then
    // refined by the map layers inserted at the predicted heading while the vehicle climbs —
    // so it is not exactly that first input. The heading errors are therefore absolute (they
    // include an initial offset no SLAM can observe); the *_aligned ones subtract frame_yaw,
    // the first heading input's error. Measured: rotating the estimates by
    // −frame_yaw as well made arena seeds 2 / 3 worse (ATE 0.0082 → 0.0107, 0.0089 → 0.0122 m),
    // i.e. that is not the engine's actual frame, so the ATE stays unrotated.
    const Eigen::Vector2d origin = flight.scans.front().truth_position.head<2>();
    const double frame_yaw = std::remainder(
        flight.scans.front().input.heading - flight.scans.front().truth_yaw, 2 * std::numbers::pi);
    score.frame_yaw_deg = frame_yaw * 180 / std::numbers::pi;
    double sq_sum = 0;
    score.scan_ms.reserve(flight.scans.size());
    std::optional<slam::ImuVelocity> last_imu;
    if (trace)
        *trace << "t,x,y,yaw,true_x,true_y,true_yaw,accepted,degenerate,correspondences,rms,"
                  "iterations,retries,sxx,syy,syaw,lambda0,dir0_x,dir0_y,dir0_yaw,degenerate_"
                  "directions,"
                  "inserted,imu_dvx,imu_dvy,true_vx,true_vy\n";
    for (const auto& s : flight.scans) {
        const slam::SlamFix f = engine.process(s.input);
        // The accelerometer's velocity change since the previous scan, for the trace.
        Eigen::Vector2d delta_v = Eigen::Vector2d::Constant(std::nan(""));
        if (s.input.imu_velocity && last_imu && s.input.imu_velocity->epoch == last_imu->epoch)
            delta_v = s.input.imu_velocity->integral - last_imu->integral;
        last_imu = s.input.imu_velocity;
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
        score.poses.push_back(
            {s.input.t, est.x(), est.y(), s.input.height, s.input.roll, s.input.pitch, f.yaw});
        if (trace)
            *trace << s.input.t << ',' << est.x() << ',' << est.y() << ',' << f.yaw << ','
                   << s.truth_position.x() << ',' << s.truth_position.y() << ',' << s.truth_yaw
                   << ',' << f.accepted << ',' << f.degenerate << ',' << f.correspondences << ','
                   << f.rms << ',' << f.iterations << ',' << f.retries << ','
                   << std::sqrt(f.covariance(0, 0)) << ',' << std::sqrt(f.covariance(1, 1)) << ','
                   << std::sqrt(f.covariance(2, 2)) << ',' << f.constraint(0) << ','
                   << f.constraint_directions(0, 0) << ',' << f.constraint_directions(1, 0) << ','
                   << f.constraint_directions(2, 0) << ',' << f.degenerate_directions << ','
                   << f.inserted << ',' << delta_v.x() << ',' << delta_v.y() << ','
                   << s.truth_velocity.x() << ',' << s.truth_velocity.y() << '\n';
        const auto degrees = [](double rad) {
            return std::abs(std::remainder(rad, 2 * std::numbers::pi)) * 180 / std::numbers::pi;
        };
        const double heading_err = degrees(f.yaw - s.truth_yaw);
        const double aligned_err = degrees(f.yaw - frame_yaw - s.truth_yaw);
        score.final_heading_err_deg = heading_err;
        score.max_heading_err_deg = std::max(score.max_heading_err_deg, heading_err);
        score.final_heading_err_aligned_deg = aligned_err;
        score.max_heading_err_aligned_deg =
            std::max(score.max_heading_err_aligned_deg, aligned_err);
        score.map_points = f.map_points;
    }
    score.ate_rmse_m = std::sqrt(sq_sum / static_cast<double>(score.scans));
    return score;
}

SimLoopScore scoreLoopClosure(const SimFlight& flight, const SimRunScore& run,
                              const slam::SlamConfig& config, double slice, double false_distance,
                              double false_angle) {
    SimLoopScore out;
    if (flight.scans.empty() || run.poses.size() != flight.scans.size()) return out;
    slam::LoopCloser closer(config.loop);
    std::vector<Eigen::Vector2d> points;
    for (std::size_t i = 0; i < flight.scans.size(); ++i) {
        const auto& in = flight.scans[i].input;
        const slam::PointCloud body =
            in.body_points.empty() ? slam::scanToBody(in.scan, config.projection) : in.body_points;
        points.clear();
        for (const auto& p : slam::levelPoints(body, in.roll, in.pitch))
            if (std::abs(p.z()) <= slice) points.emplace_back(p.x(), p.y());
        const auto& pose = run.poses[i];
        closer.addScan(slam::Pose2D{pose.x, pose.y, pose.yaw}, points);
    }
    closer.finish();
    out.stats = closer.stats();
    double sq = 0;
    for (std::size_t i = 0; i < flight.scans.size(); ++i) {
        const slam::Pose2D c = closer.correctedPose(i);
        sq += (Eigen::Vector2d(c.x, c.y) - flight.scans[i].truth_position.head<2>()).squaredNorm();
    }
    out.ate_rmse_m = std::sqrt(sq / static_cast<double>(flight.scans.size()));
    const auto truth = [&](std::size_t node) {
        const auto& s = flight.scans[closer.keyframeScan(node)];
        return slam::Pose2D{s.truth_position.x(), s.truth_position.y(), s.truth_yaw};
    };
    for (const auto& loop : closer.loops()) {
        const slam::Pose2D t = slam::between(truth(loop.anchor), truth(loop.keyframe));
        const slam::Pose2D e = slam::between(t, loop.measured);
        const double d = std::hypot(e.x, e.y);
        out.max_loop_error_m = std::max(out.max_loop_error_m, d);
        if (d > false_distance || std::abs(e.yaw) > false_angle) ++out.false_loops;
    }
    return out;
}

}  // namespace kestrel::tool
