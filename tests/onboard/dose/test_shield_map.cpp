#include <gtest/gtest.h>

#include "kestrel/dose/shield_map.h"

namespace kestrel::dose {
namespace {

using Eigen::Vector3d;

// A vertical face along x = x0 from y0 to y1, returns up to height `top` (m), 2 cm apart.
void face(ShieldMap& m, double x0, double y0, double y1, double top) {
    for (double y = y0; y <= y1; y += 0.02)
        for (double z = top - 0.1; z <= top; z += 0.05)
            m.insert({x0, y, z});
}

TEST(ShieldMap, AThinSheetIsOneSurfaceAndASolidSeenFromBothSidesIsTwo) {
    ShieldMap m;
    face(m, 5.05, -2, 2, 1.5);
    EXPECT_EQ(m.crossings({0, 0, 1}, {10, 0, 1.2}), 1);
    EXPECT_EQ(m.crossings({0, 0, 1}, {4, 0, 1.2}), 0) << "stops short of the sheet";
    face(m, 6.05, -2, 2, 1.5);  // the block's far face
    EXPECT_EQ(m.crossings({0, 0, 1}, {10, 0, 1.2}), 2);
    EXPECT_EQ(m.crossings({10, 0.5, 1}, {0, -0.3, 1.4}), 2) << "either direction";
}

TEST(ShieldMap, ASurfaceStandsOnTheFloorUpToItsHighestReturn) {
    ShieldMap m;
    face(m, 5.05, -2, 2, 0.9);  // a drum-high object
    EXPECT_EQ(m.crossings({4, 0, 0.2}, {6, 0, 0.5}), 1) << "below its top";
    EXPECT_EQ(m.crossings({4, 0, 2.0}, {6, 0, 2.5}), 0) << "over it";
    EXPECT_TRUE(m.solidAt(5.05, 0, 0.0));
    EXPECT_FALSE(m.solidAt(5.05, 0, 1.2));
}

TEST(ShieldMap, ADiagonalSurfaceDoesNotLeakAndStrayEchoesDoNotCount) {
    ShieldMapConfig config;
    config.cell_m = 0.1;
    ShieldMap m(config);
    for (int i = 0; i < 40; ++i)  // a 45° line of single cells, 8-connected
        for (int k = 0; k < 3; ++k)
            m.insert({0.05 + 0.1 * i, 0.05 + 0.1 * i, 1.0});
    int leaks = 0;
    for (int j = 0; j < 100; ++j) {  // rays across the line at many offsets
        const double o = 0.5 + 0.0237 * j;
        if (m.crossings({o + 1.0, o - 1.0, 0.5}, {o - 1.0, o + 1.0, 0.5}) != 1) ++leaks;
    }
    EXPECT_EQ(leaks, 0);
    m.insert({10.05, 0.05, 1.0});  // one echo: below min_hits
    m.insert({10.05, 0.05, 1.0});
    EXPECT_EQ(m.crossings({9, 0.05, 0.5}, {11, 0.05, 0.5}), 0);
    EXPECT_EQ(m.solidCells(), 40u);
}

TEST(ShieldMap, AFilledDiskIsTwoSurfacesAcrossAndOneFromInside) {
    ShieldMap m;  // a drum seen from all round and from above: its whole disk, 0.9 m high
    for (double x = -0.3; x <= 0.3; x += 0.02)
        for (double y = -0.3; y <= 0.3; y += 0.02)
            if (x * x + y * y <= 0.09) m.insert({10 + x, y, 0.9});
    EXPECT_EQ(m.crossings({5, 0.05, 0.5}, {15, 0.05, 0.6}), 2) << "in and out";
    EXPECT_EQ(m.crossings({10, 0.01, 0.5}, {15, 0.05, 1.5}), 1) << "a source inside it";
    EXPECT_EQ(m.crossings({5, 0.29, 0.5}, {15, 0.29, 0.6}), 1) << "a chord shorter than 0.35 m";
}

}  // namespace
}  // namespace kestrel::dose
