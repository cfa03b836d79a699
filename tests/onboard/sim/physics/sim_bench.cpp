// Prints how fast Simulator::step() runs: simulated seconds per wall-clock second for a scripted
// 120 s flight in the built-in `arena`, with and without the LiDAR (the LiDAR's 1080 rays at
// 40 Hz dominate). Not a test: figures only. Usage: kestrel_sim_physics_bench [scenario]
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "kestrel/sim/scenario_config.h"
#include "kestrel/sim/simulator.h"

namespace {

using namespace kestrel;

sensors::VehicleCommand script(double t) {
    sensors::VehicleCommand cmd;
    cmd.t = t;
    cmd.armed = true;
    cmd.throttle = t < 1 ? 0.6 : t < 2 ? 0.4 : 0.5;  // climb, brake, hover at ~2 m
    // Slow figure of eight in the middle of the hall.
    cmd.pitch = 0.03 * std::sin(0.3 * t);
    cmd.roll = 0.03 * std::sin(0.15 * t);
    return cmd;
}

double run(const std::shared_ptr<const sim::World>& world, sim::SimulatorConfig config, bool lidar,
           double seconds) {
    config.lidar_enabled = lidar;
    sim::Simulator s(world, config);
    std::size_t samples = 0;
    s.takeEvents();
    const auto start = std::chrono::steady_clock::now();
    while (s.time() < seconds) {
        const auto f = s.step(script(s.time()));
        samples += f.imu.has_value() + f.lidar.has_value();
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (const auto& e : s.takeEvents())
        std::printf("  event at %.2f s: %s\n", e.t, e.text.c_str());
    std::printf("  lidar %-3s: %.0f s simulated in %.3f s wall -> %.0f x real time (%zu samples)\n",
                lidar ? "on" : "off", seconds, wall, seconds / wall, samples);
    return seconds / wall;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string name = argc > 1 ? argv[1] : "arena";
    std::string err;
    const auto scenario = sim::loadScenario(name, &err);
    if (!scenario) {
        std::fprintf(stderr, "%s\n", err.c_str());
        return 2;
    }
    const std::shared_ptr<const sim::World> world = sim::buildWorld(*scenario);
    const auto config = sim::simulatorConfigFor(*scenario, 1);
    std::printf("Simulator::step() speed in '%s' (step %.4f s):\n", name.c_str(), config.step_dt);
    run(world, config, true, 120.0);
    run(world, config, false, 120.0);
    return 0;
}
