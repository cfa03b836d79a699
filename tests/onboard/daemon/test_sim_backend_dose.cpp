// SimBackend's TEL `dose`/`dose_seq` keys (RLLC.md §5.3): on a scenario with radiation sources
// every TEL from the first dosimeter sample on carries the newest sample's rate (2 decimals,
// finite, ≥ 0) and its number; a number always comes with the same rate, numbers only grow and
// count the samples taken (one per 1/rate_hz of simulation time); without sources neither key
// appears. The simulator runs at --speed max for about a second of wall time.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <map>
#include <string>
#include <thread>

#include "../../integration/test_time_scale.h"
#include "kestrel/sim/scenario.h"
#include "kestrel/sim/scenario_config.h"
#include "options.h"
#include "sim_backend.h"

namespace kestrel::daemon {
namespace {

struct DoseTel {
    double t = 0;
    std::string dose;  // as sent
    std::uint64_t seq = 0;
};

// Polls telemetry() every 2 ms for `wall_s` while the simulation runs as fast as it can.
std::vector<rllc::Telemetry> run(const std::string& scenario_name, double wall_s) {
    std::string error;
    const auto scenario = sim::loadScenario(scenario_name, &error);
    EXPECT_TRUE(scenario) << error;
    if (!scenario) return {};
    Options options;
    options.sim_speed = std::nullopt;  // max
    SimBackend backend(*scenario, options);
    backend.start();
    std::vector<rllc::Telemetry> tels;
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(wall_s);
    while (std::chrono::steady_clock::now() < end) {
        tels.push_back(backend.telemetry());
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    backend.stop();
    tels.push_back(backend.telemetry());
    return tels;
}

TEST(SimBackendDose, EachSampleIsNumberedAndCarriesItsRate) {
    std::string error;
    const auto scenario = sim::loadScenario("sellafield", &error);
    ASSERT_TRUE(scenario) << error;
    ASSERT_FALSE(scenario->sources.empty());
    const double rate_hz = sim::simulatorConfigFor(*scenario, 1).dosimeter.rate_hz;
    ASSERT_GT(rate_hz, 0);

    // About a second of wall time, times the build's slowdown: TSan's simulator reached only
    // t = 1.7 s in one second, short of the two samples asserted below.
    std::vector<DoseTel> seen;
    for (const auto& tel : run("sellafield", kestrel::testing::scaledSeconds(1.0))) {
        const auto dose = tel.extra.get("dose");
        const auto seq = tel.extra.get("dose_seq");
        ASSERT_EQ(dose.has_value(), seq.has_value()) << "t=" << tel.t;
        if (!dose) {
            EXPECT_TRUE(seen.empty()) << "dose vanished at t=" << tel.t;
            continue;
        }
        const double rate = *tel.extra.number("dose");
        EXPECT_TRUE(std::isfinite(rate) && rate >= 0) << *dose;
        const auto dot = dose->find('.');
        ASSERT_NE(dot, std::string_view::npos) << *dose;
        EXPECT_EQ(dose->size() - dot - 1, 2u) << *dose;  // 2 decimals
        seen.push_back({tel.t, std::string(*dose), std::stoull(std::string(*seq))});
    }
    ASSERT_GE(seen.size(), 2u);
    std::map<std::uint64_t, std::string> rate_of;
    for (std::size_t i = 0; i < seen.size(); ++i) {
        const DoseTel& d = seen[i];
        EXPECT_GE(d.seq, 1u);
        if (i > 0) {
            EXPECT_GE(d.seq, seen[i - 1].seq) << "t=" << d.t;
        }
        const auto [it, fresh] = rate_of.emplace(d.seq, d.dose);
        if (!fresh) {
            EXPECT_EQ(it->second, d.dose) << "sample " << d.seq << " changed its rate";
        }
        // The samples taken by simulation time t: one per 1/rate_hz.
        EXPECT_NEAR(static_cast<double>(d.seq), d.t * rate_hz, 1.5) << "t=" << d.t;
    }
    EXPECT_GE(rate_of.size(), 2u);  // more than one sample was seen
    EXPECT_GT(seen.back().t, 2.0 / rate_hz);
}

TEST(SimBackendDose, NoSourcesNoDoseKeys) {
    const auto tels = run("arena", 0.3);
    ASSERT_FALSE(tels.empty());
    EXPECT_GT(tels.back().t, 0.0);
    for (const auto& tel : tels) {
        EXPECT_FALSE(tel.extra.get("dose")) << "t=" << tel.t;
        EXPECT_FALSE(tel.extra.get("dose_seq")) << "t=" << tel.t;
    }
}

}  // namespace
}  // namespace kestrel::daemon
