#include "closed_loop.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace kestrel::control::testing {

ClosedLoop::ClosedLoop(const std::string& scenario, std::uint64_t seed,
                       FlightStackConfig stack_config, bool gusts, bool lidar,
                       std::function<void(sim::SimulatorConfig&)> tweak)
    : rng_(seed * 7919 + 17) {
    trace = std::getenv("KESTREL_TRACE") != nullptr;
    std::string err;
    const auto sc = sim::loadScenario(scenario, &err);
    if (!sc) throw std::runtime_error(err);
    std::shared_ptr<const sim::World> world = sim::buildWorld(*sc);
    sim::SimulatorConfig c = sim::simulatorConfigFor(*sc, seed);
    c.lidar_enabled = lidar;
    if (gusts) c.wind.gust_sigma = {0.5, 0.5, 0.2};
    if (tweak) tweak(c);
    sim_ = std::make_unique<sim::Simulator>(world, c);
    stack_ = std::make_unique<FlightStack>(stack_config);
}

void ClosedLoop::runUntil(double max_time, const std::function<bool()>& done) {
    std::normal_distribution<double> n(0.0, 1.0);
    while (sim_->time() < max_time - 1e-9) {
        const sensors::SensorFrame frame = sim_->step(cmd_);
        const sim::Truth truth = sim_->groundTruth();
        // SLAM stand-in: sample the truth now, deliver it delay_s later.
        if (frame.t >= next_fix_t_ - 1e-9) {
            next_fix_t_ = frame.t + 1.0 / slam.rate_hz;
            PositionFix f;
            f.t = frame.t;
            f.x = truth.position.x() + slam.sigma_xy * n(rng_);
            f.y = truth.position.y() + slam.sigma_xy * n(rng_);
            f.yaw = truth.yaw + slam.sigma_yaw * n(rng_);
            f.covariance = Eigen::Matrix3d::Identity() * slam.sigma_xy * slam.sigma_xy;
            f.yaw_variance = slam.sigma_yaw * slam.sigma_yaw;
            f.degenerate = fixes_degenerate;
            in_flight_.push_back(f);
        }
        std::optional<PositionFix> deliver;
        if (!in_flight_.empty() && frame.t >= in_flight_.front().t + slam.delay_s - 1e-9) {
            deliver = in_flight_.front();
            in_flight_.pop_front();
        }
        cmd_ = stack_->update(frame, deliver);
        if (scoring && !truth.landed && stack_->airborne()) {
            const double e = (truth.position - stack_->status().setpoint.position).norm();
            sq_sum_ += e * e;
            max_drift_ = std::max(max_drift_, e);
            airborne_time_ += sim_->stepDt();
            ++samples_;
        }
        if (trace && static_cast<long>(frame.t * 400) % 200 == 0) {
            const FlightStatus& st = stack_->status();
            std::printf(
                "t=%.1f %s true=(%.2f %.2f %.2f) est=(%.2f %.2f %.2f) sp=(%.2f %.2f %.2f) "
                "h=%.2f ag=%.2f src=%s off=%.2f bias=%.2f thr=%.3f hov=%.3f coast=%d "
                "v=(%.2f %.2f) vtrue=(%.2f %.2f) ab=(%.3f %.3f)\n",
                frame.t, flightStateName(st.state), truth.position.x(), truth.position.y(),
                truth.position.z(), st.estimate.position.x(), st.estimate.position.y(),
                st.estimate.position.z(), st.setpoint.position.x(), st.setpoint.position.y(),
                st.setpoint.position.z(), st.height.height, st.height.above_ground,
                heightSourceName(st.height.source), st.height.floor_offset, st.height.baro_bias,
                cmd_.throttle, st.terms.hover, st.estimate.coasting ? 1 : 0,
                st.estimate.velocity.x(), st.estimate.velocity.y(), truth.velocity.x(),
                truth.velocity.y(), st.estimate.accel_bias.x(), st.estimate.accel_bias.y());
        }
        if (done && done()) break;
    }
}

FlightScore ClosedLoop::score() const {
    FlightScore s;
    s.rmse_target_m = samples_ > 0 ? std::sqrt(sq_sum_ / static_cast<double>(samples_)) : 0.0;
    s.max_drift_m = max_drift_;
    s.flight_time_s = airborne_time_;
    const sim::Truth t = sim_->groundTruth();
    s.collided = t.collided;
    s.final_position = t.position;
    return s;
}

void takeOff(ClosedLoop& loop, double h) {
    loop.runFor(1.0);
    const auto r = loop.stack().takeoff(h);
    ASSERT_TRUE(r) << r.error;
    loop.runUntil(loop.sim().time() + 20,
                  [&] { return loop.stack().state() == FlightState::Hold; });
    ASSERT_EQ(loop.stack().state(), FlightState::Hold);
}

}  // namespace kestrel::control::testing
