// Height: the seed's sonar step filter over a box (Figures 6.2–6.3), baro hand-over without a
// jump, the ramped-floor flag.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>

#include "kestrel/control/height_estimator.h"

namespace kestrel::control {
namespace {

// Feeds sonar (10 Hz) and baro (25 Hz) for [t0, t1) from `height(t)` (centre above the take-off
// floor) and `floor(t)` (surface below), returning the largest step of the output.
struct Rig {
    HeightEstimator est;
    std::mt19937_64 rng{5};
    std::normal_distribution<double> n{0.0, 1.0};
    double baro_offset = -0.3;  // the baro's zero is the take-off centre (0.3 m up)
    double max_jump = 0;
    std::optional<double> prev;
    HeightEstimate last;

    void run(double t0, double t1, const std::function<double(double)>& height,
             const std::function<double(double)>& floor, double sonar_max = 6.0) {
        for (int k = static_cast<int>(std::lround(t0 * 100)); k < std::lround(t1 * 100); ++k) {
            const double t = k * 0.01;
            if (k % 10 == 0) {
                const double r = height(t) - floor(t);
                sensors::SonarSample s{
                    t, r < sonar_max ? std::round((r + 0.01 * n(rng)) * 100) / 100 : std::nan("")};
                est.addSonar(s, 0, 0);
            }
            if (k % 4 == 0) est.addBaro({t, height(t) + baro_offset + 0.05 * n(rng)});
            last = est.update(t);
            if (prev) max_jump = std::max(max_jump, std::abs(last.height - *prev));
            if (prev && std::abs(last.height - *prev) > 0.06 && std::getenv("KESTREL_TRACE"))
                std::printf("jump t=%.2f %.3f -> %.3f src=%s\n", t, *prev, last.height,
                            heightSourceName(last.source));
            prev = last.height;
        }
    }
};

TEST(HeightEstimator, StepFilterOverflyingABoxKeepsTheHeight) {
    Rig rig;
    auto h = [](double) { return 1.5; };
    auto box = [](double t) { return (t >= 5 && t < 8) ? 0.5 : 0.0; };  // 0.5 m box under it
    rig.run(0, 12, h, box);
    EXPECT_EQ(rig.last.steps, 2);  // on and off the box
    EXPECT_NEAR(rig.last.height, 1.5, 0.05);
    EXPECT_NEAR(rig.last.floor_offset, 0.0, 0.03);
    EXPECT_LT(rig.max_jump, 0.1);
    // Over the box itself: height unchanged, above_ground shows the box.
    Rig over;
    over.run(0, 6.5, h, box);
    EXPECT_NEAR(over.last.height, 1.5, 0.05);
    EXPECT_NEAR(over.last.above_ground, 1.0, 0.05);
    EXPECT_EQ(over.last.source, HeightSource::Sonar);
}

// A ledge whose edge the sonar's cone sweeps over in 0.8 s (2 m high): every sample moves by
// 0.25 m, under the step threshold, so only the contrast with the baro shows it is the floor
// and not the vehicle that moved (the seed mission's ledge, where the vehicle once dropped 2.7 m).
TEST(HeightEstimator, AnEdgeSweptGraduallyIsNotAClimb) {
    Rig rig;
    auto h = [](double) { return 3.0; };
    auto ledge = [](double t) {
        if (t < 4) return 0.0;
        if (t < 4.8) return 2.0 * (t - 4) / 0.8;  // onto the ledge
        if (t < 9) return 2.0;
        if (t < 9.8) return 2.0 * (1 - (t - 9) / 0.8);  // off it again
        return 0.0;
    };
    double worst = 0;
    for (double t0 = 0; t0 < 14; t0 += 0.5) {
        rig.run(t0, t0 + 0.5, h, ledge);
        worst = std::max(worst, std::abs(rig.last.height - 3.0));
    }
    EXPECT_GE(rig.last.steps, 2);
    EXPECT_LT(worst, 0.5) << "the height followed the floor";
    EXPECT_NEAR(rig.last.height, 3.0, 0.1);
    EXPECT_NEAR(rig.last.floor_offset, 0.0, 0.15);
}

// The cone's mixed returns over a 2 m ledge edge, as the simulator produced them at 3 m while
// the vehicle held its height: each sample moves by less than the 0.3 m step threshold, some
// back up. Against the baro-inertial reference (level flight: no vertical acceleration, the
// baro steady), every disagreement beyond ins_edge_gate is the floor: the height stays, the
// floor offset ends at the ledge.
TEST(HeightEstimator, AJumpyEdgeIsFollowedAgainstTheReference) {
    const double ranges[] = {3.00, 3.00, 2.93, 2.78, 2.66, 2.51, 2.34, 2.20, 2.05, 1.94, 1.82,
                             1.67, 1.53, 1.41, 1.31, 1.37, 1.29, 1.18, 1.05, 1.00, 1.01, 0.99};
    for (bool with_ref : {false, true}) {
        HeightEstimator est;
        double t = 0;
        auto step = [&](double range) {  // one sonar period: 10 accelerations, 2–3 baro samples
            est.addSonar({t, range}, 0, 0, 0);
            for (int k = 0; k < 10; ++k) {
                const double tk = t + 0.01 * k;
                if (with_ref) est.addAccel(tk, 0.0, true);
                if (std::lround(tk * 100) % 4 == 0) est.addBaro({tk, 2.7});
                est.update(tk);
            }
            t += 0.1;
        };
        for (int k = 0; k < 30; ++k)  // settle at 3 m over the floor
            step(3.0);
        double worst = 0;
        for (double r : ranges) {
            step(r);
            worst = std::max(worst, std::abs(est.last().height - 3.0));
        }
        if (with_ref) {
            EXPECT_LT(worst, 0.07) << "the height followed the edge";
            EXPECT_NEAR(est.last().floor_offset, 2.0, 0.07);
            EXPECT_EQ(est.last().steps, 1);  // one edge, however many samples it took
        } else {
            std::printf("[height] jumpy 2 m edge without the reference: worst %.2f m\n", worst);
        }
    }
}

// Flying level at 3 m and 0.3 m/s onto a 2 m ledge with the SRF02's wide cone (27.5° half
// angle): the ledge's face enters the cone's rim, then its corner is the nearest echo, at a
// slant range that shrinks slowly to the 1 m clearance while the vehicle moves over it (13 cm
// over the last 0.5 m). That tail is the ledge, not a climb: with the horizontal speed the edge
// stays open until the cone has crossed it, and the floor offset ends at the ledge (without it,
// 1.933 m: the baseline took the tail for baro drift).
TEST(HeightEstimator, ACornersShrinkingSlantRangeIsTheLedgeNotAClimb) {
    const double half = HeightConfig{}.sonar_half_cone;
    auto range = [&](double x) {  // x: horizontal distance to the edge, > 0 before it
        if (x <= 0) return 1.0;
        double r = 3.0;  // the floor, straight below
        if (std::atan2(x, 1.0) <= half) r = std::min(r, std::hypot(x, 1.0));  // the corner
        const double depth = x / std::tan(half);  // the cone's rim on the face
        if (depth >= 1.0 && depth <= 3.0) r = std::min(r, x / std::sin(half));
        return std::round(r * 100) / 100;
    };
    for (bool with_speed : {false, true}) {
        HeightEstimator est;
        double t = 0;
        const double v = 0.3;
        for (int n = 0; n < 120; ++n) {  // 12 s: from 2 m before the edge to 1.6 m past it
            const double x = 2.0 - v * t;
            est.addSonar({t, range(x)}, 0, 0, 0, with_speed ? v : std::nan(""));
            for (int k = 0; k < 10; ++k) {
                const double tk = t + 0.01 * k;
                est.addAccel(tk, 0.0, true);
                if (std::lround(tk * 100) % 4 == 0) est.addBaro({tk, 2.7});
                est.update(tk);
            }
            t += 0.1;
        }
        std::printf("[height] onto a 2 m ledge, %s the horizontal speed: floor offset %.3f m\n",
                    with_speed ? "with" : "without", est.last().floor_offset);
        if (with_speed) {  // within the inner gate and the sonar's 1 cm resolution
            EXPECT_NEAR(est.last().floor_offset, 2.0, 0.05);
            EXPECT_NEAR(est.last().height, 3.0, 0.05);
        }
    }
}

// Hovering 0.4 m over the floor (the rotors' ground effect: the sonar pulls the reference, the
// baro is bent) while the baro drifts 0.2 m, then a smooth climb to 2 m over the same floor. The
// reference is re-anchored on the baro as its pull resumes: no edge is taken for the stale
// offset, the floor offset stays 0 and the height follows the climb (a pull from the stale
// offset moved the reference 0.2 m during the climb, and the edge test absorbed it).
TEST(HeightEstimator, LeavingTheGroundEffectTakesNoEdgeForTheBarosDrift) {
    HeightEstimator est;
    const double z0 = 0.4, z1 = 2.0, climb_start = 25.0, climb_time = 4.0;
    const auto z = [&](double t) {
        const double u = std::clamp((t - climb_start) / climb_time, 0.0, 1.0);
        return z0 + (z1 - z0) * (3 * u * u - 2 * u * u * u);
    };
    const auto az = [&](double t) {
        const double u = (t - climb_start) / climb_time;
        if (u < 0 || u > 1) return 0.0;
        return (z1 - z0) * (6 - 12 * u) / (climb_time * climb_time);
    };
    const auto drift = [](double t) { return std::min(t, 20.0) * 0.01; };  // m
    double worst = 0;
    for (int k = 0; k < 4000; ++k) {  // 40 s
        const double t = k * 0.01;
        est.addAccel(t, az(t), true);
        if (k % 4 == 0) est.addBaro({t, z(t) - 0.3 + drift(t)});
        if (k % 10 == 0) est.addSonar({t, z(t)}, 0, 0);
        est.update(t);
        // At the sonar's samples: in between, the output holds the last one (0.06 m behind at
        // the climb's 0.6 m/s).
        if (t > 5 && k % 10 == 0) worst = std::max(worst, std::abs(est.last().height - z(t)));
    }
    EXPECT_EQ(est.last().steps, 0);
    EXPECT_EQ(est.last().floor_offset, 0.0);
    EXPECT_LT(worst, 0.05);
}

// Multipath off a wall near by: single echoes 0.6 m long every 0.3 s while the vehicle descends
// slowly from 1.2 m (the honest SRF02 in a 2 m wide bay). Each is one sample: dropped, counted,
// never an edge, so the floor offset stays and the height follows the descent. A box that stays
// below is an edge, taken one sample later, with or without the reference.
TEST(HeightEstimator, AStrayEchoIsDroppedAndAnEdgeThatStaysIsTaken) {
    for (bool with_ref : {false, true}) {
        HeightEstimator est;
        double t = 0, h = 1.2;
        auto step = [&](double range, double vz) {  // one sonar period at vertical speed vz
            est.addSonar({t, range}, 0, 0, vz);
            for (int k = 0; k < 10; ++k) {
                const double tk = t + 0.01 * k;
                if (with_ref) est.addAccel(tk, 0.0, true);
                if (std::lround(tk * 100) % 4 == 0) est.addBaro({tk, h - 0.3});
                est.update(tk);
            }
            t += 0.1;
            h += vz * 0.1;
        };
        for (int k = 0; k < 30; ++k)
            step(h, 0);
        double worst = 0;
        for (int k = 0; k < 40; ++k) {  // 4 s at −0.05 m/s, a stray echo every third sample
            step(k % 3 == 2 ? h + 0.6 : h, -0.05);
            worst = std::max(worst, std::abs(est.last().height - h));
        }
        EXPECT_EQ(est.last().steps, 0) << (with_ref ? "reference" : "step filter");
        EXPECT_GE(est.last().sonar_outliers, 12);
        EXPECT_NEAR(est.last().floor_offset, 0.0, 0.03);
        EXPECT_LT(worst, 0.1);
        for (int k = 0; k < 20; ++k)  // hold, then a 0.5 m box comes under the vehicle
            step(h, 0);
        for (int k = 0; k < 20; ++k)
            step(h - 0.5, 0);
        EXPECT_EQ(est.last().steps, 1);
        EXPECT_NEAR(est.last().floor_offset, 0.5, 0.05);
        EXPECT_NEAR(est.last().height, h, 0.07);
    }
}

// Standing on the take-off floor with the rotors off, the first echo comes off the stage behind
// (1.17 m) and later two more in a row: nothing below a vehicle at rest can move, so none of it is
// an edge. The floor offset stays 0 and the height settles on the sonar's 0.3 m.
TEST(HeightEstimator, AtRestNoEchoMovesTheFloor) {
    HeightEstimator est;
    double t = 0;
    auto step = [&](double range, bool thrust) {
        est.addSonar({t, range}, 0, 0, 0);
        for (int k = 0; k < 10; ++k) {
            const double tk = t + 0.01 * k;
            est.addAccel(tk, 0.0, thrust);
            if (std::lround(tk * 100) % 4 == 0) est.addBaro({tk, 0.0});
            est.update(tk);
        }
        t += 0.1;
    };
    step(1.17, false);
    for (int k = 0; k < 30; ++k)
        step(k == 20 || k == 21 ? 1.18 : 0.30, false);
    EXPECT_EQ(est.last().steps, 0);
    EXPECT_NEAR(est.last().floor_offset, 0.0, 1e-9);
    EXPECT_NEAR(est.last().height, 0.30, 0.02);
    // The same first echo with the rotors on (airborne over whatever is below): an edge.
    HeightEstimator flying;
    t = 0;
    auto fly = [&](double range) {
        flying.addSonar({t, range}, 0, 0, 0);
        for (int k = 0; k < 10; ++k) {
            const double tk = t + 0.01 * k;
            flying.addAccel(tk, 0.0, true);
            if (std::lround(tk * 100) % 4 == 0) flying.addBaro({tk, 1.0});
            flying.update(tk);
        }
        t += 0.1;
    };
    for (int k = 0; k < 30; ++k)
        fly(1.3);
    for (int k = 0; k < 10; ++k)
        fly(0.5);
    EXPECT_EQ(flying.last().steps, 1);
    EXPECT_NEAR(flying.last().floor_offset, 0.8, 0.05);
}

// A sonar stuck on one reading while the vehicle climbs (the fault campaign's sonar freeze):
// against the reference it is not a floor that moves with the vehicle but a dead sonar. Its
// samples are dropped, the baro takes over, and the height keeps following the climb.
TEST(HeightEstimator, AFrozenSonarDuringAClimbHandsOverToTheBaro) {
    HeightEstimator est;
    std::mt19937_64 rng(3);
    std::normal_distribution<double> n(0.0, 1.0);
    auto z = [](double t) { return 1.0 + 0.3 * t; };  // climbing 0.3 m/s throughout
    double frozen = 0;
    for (int k = 0; k < 800; ++k) {
        const double t = k * 0.01;
        est.addAccel(t, 0.0, true, 0.3);
        if (k % 10 == 0) {
            const double r = std::round((z(t) + 0.01 * n(rng)) * 100) / 100;
            if (t < 4.0) frozen = r;
            est.addSonar({t, t < 4.0 ? r : frozen}, 0, 0, 0.3);
        }
        if (k % 4 == 0) est.addBaro({t, z(t) - 0.3 + 0.05 * n(rng)});
        est.update(t);
    }
    EXPECT_EQ(est.last().source, HeightSource::Baro);
    EXPECT_GT(est.last().sonar_frozen, 0);
    EXPECT_NEAR(est.last().height, z(7.99), 0.15);
}

TEST(HeightEstimator, AClimbIsNotAStep) {
    Rig rig;
    rig.run(
        0, 10, [](double t) { return 0.3 + 0.2 * t; }, [](double) { return 0.0; });
    EXPECT_EQ(rig.last.steps, 0);
    EXPECT_NEAR(rig.last.height, 0.3 + 0.2 * 9.99, 0.1);
}

TEST(HeightEstimator, BaroTakesOverAboveSonarRangeWithoutAJump) {
    Rig rig;
    rig.baro_offset = -0.3 + 0.4;  // the baro has drifted 0.4 m since take-off
    auto climb = [](double t) { return t < 2 ? 2.0 : std::min(2.0 + 0.3 * (t - 2), 7.0); };
    rig.run(0, 2, climb, [](double) { return 0.0; });
    rig.run(2, 40, climb, [](double) { return 0.0; });  // sonar reads NaN above 6 m
    EXPECT_EQ(rig.last.source, HeightSource::Baro);
    // Sonar samples at 10 Hz while climbing 0.3 m/s step by ≤ 0.07 m; an unblended hand-over
    // would jump by the baro drift, 0.4 m.
    EXPECT_LT(rig.max_jump, 0.1);
    EXPECT_NEAR(rig.last.height, 7.0, 0.15);  // the bias learned under the sonar holds
    EXPECT_NEAR(rig.last.baro_bias, -0.4 + 0.3, 0.15);
    // And back down into sonar range: again no jump.
    rig.run(
        40, 70, [](double t) { return std::max(7.0 - 0.3 * (t - 40), 1.5); },
        [](double) { return 0.0; });
    EXPECT_EQ(rig.last.source, HeightSource::Sonar);
    EXPECT_LT(rig.max_jump, 0.1);
    EXPECT_NEAR(rig.last.height, 1.5, 0.1);
}

TEST(HeightEstimator, SonarDropoutFallsBackToBaro) {
    Rig rig;
    rig.run(
        0, 5, [](double) { return 1.5; }, [](double) { return 0.0; });
    for (int k = 500; k < 1000; ++k) {  // sonar silent for 5 s
        const double t = k * 0.01;
        if (k % 4 == 0) rig.est.addBaro({t, 1.5 - 0.3});
        rig.last = rig.est.update(t);
    }
    EXPECT_EQ(rig.last.source, HeightSource::Baro);
    EXPECT_TRUE(rig.last.healthy);
    EXPECT_NEAR(rig.last.height, 1.5, 0.1);
    HeightEstimate none = rig.est.update(20.0);  // nothing for 10 s
    EXPECT_FALSE(none.healthy);
    EXPECT_EQ(none.source, HeightSource::None);
}

TEST(HeightEstimator, GarbageBarometerReadingsAreDroppedAndARealStepIsTaken) {
    // Above the sonar's range the baro is the height. Garbage (±1e9, random within ±1000 m)
    // for 3 s must not move the height; after the fault the real readings count again.
    Rig rig;
    rig.run(
        0, 5, [](double) { return 8.0; }, [](double) { return 0.0; });
    ASSERT_EQ(rig.last.source, HeightSource::Baro);
    const int rejected_before = rig.last.baro_rejected;
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> garbage(-1000.0, 1000.0);
    for (int k = 500; k < 800; ++k) {
        const double t = k * 0.01;
        if (k % 4 == 0) rig.est.addBaro({t, k % 8 == 0 ? 1e9 : garbage(rng)});
        rig.last = rig.est.update(t);
        EXPECT_NEAR(rig.last.height, 8.0, 0.3) << "t=" << t;
    }
    EXPECT_GE(rig.last.baro_rejected - rejected_before, 70);
    // A genuine 2 m climb reading by reading is followed; the garbage left no trace.
    rig.run(
        8, 14, [](double t) { return 8.0 + std::min(2.0, 0.5 * (t - 8)); },
        [](double) { return 0.0; });
    EXPECT_NEAR(rig.last.height, 10.0, 0.2);
}

TEST(HeightEstimator, RampedFloorIsFlaggedAndNotFollowed) {
    Rig rig;
    auto h = [](double) { return 2.0; };
    // Level flight over a floor that rises 0.15 m/s from t = 5 s to 11 s (0.9 m), then flat.
    auto floor = [](double t) { return std::clamp(0.15 * (t - 5), 0.0, 0.9); };
    rig.run(0, 5, h, floor);
    EXPECT_FALSE(rig.last.ramp);
    bool flagged = false;
    double worst = 0;
    for (double t = 5; t < 11; t += 0.5) {
        rig.run(t, t + 0.5, h, floor);
        flagged = flagged || rig.last.ramp;
        worst = std::max(worst, std::abs(rig.last.height - 2.0));
    }
    EXPECT_TRUE(flagged);
    EXPECT_LT(worst, 0.45);  // a step filter alone would follow the ramp: 0.9 m
    rig.run(11, 20, h, floor);
    EXPECT_FALSE(rig.last.ramp);
    EXPECT_NEAR(rig.last.height, 2.0, 0.2);
    EXPECT_NEAR(rig.last.above_ground, 1.1, 0.05);
}

TEST(HeightEstimator, NoRampOnALevelFloor) {
    Rig rig;
    bool flagged = false;
    for (double t = 0; t < 30; t += 0.5) {
        rig.run(
            t, t + 0.5, [](double) { return 1.8; }, [](double) { return 0.0; });
        flagged = flagged || rig.last.ramp;
    }
    EXPECT_FALSE(flagged);
}

}  // namespace
}  // namespace kestrel::control
