// Every built-in scenario loads, and its take-off mark is on a floor, inside its bounds, with room
// for the vehicle around it.
#include <gtest/gtest.h>

#include <algorithm>

#include "kestrel/sim/scenario.h"

namespace kestrel::sim {
namespace {

TEST(BuiltinScenarios, AllEightArePresent) {
    const auto names = builtinScenarioNames();
    for (const char* expected :
         {"arena", "pit", "hall", "auditorium", "workshop", "chimney", "sellafield", "doorway"})
        EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
}

TEST(BuiltinScenarios, EachLoadsWithAClearTakeoff) {
    for (const auto& name : builtinScenarioNames()) {
        SCOPED_TRACE(name);
        std::string error;
        const auto s = loadScenario(name, &error);
        ASSERT_TRUE(s) << error;
        EXPECT_EQ(s->name, name);
        EXPECT_FALSE(s->description.empty());
        const auto world = buildWorld(*s);
        const Eigen::Vector3d mark = s->takeoff.position;
        ASSERT_TRUE(s->geofence) << "every built-in has bounds";
        EXPECT_TRUE(s->geofence->contains(mark));
        EXPECT_TRUE(world->bounds().contains(mark));
        // The vehicle (a 0.45 m sphere with its centre 0.5 m up) fits, with 1 m to spare sideways.
        const Eigen::Vector3d body = mark + Eigen::Vector3d(0, 0, 0.5);
        EXPECT_FALSE(world->intersectsSphere(body, 0.45));
        EXPECT_FALSE(world->intersectsSphere(body + Eigen::Vector3d(0, 0, 1.0), 1.0));
        // The mark lies on a floor.
        const auto down = world->cast(body, -Eigen::Vector3d::UnitZ(), 10);
        ASSERT_TRUE(down);
        EXPECT_NEAR(down->distance, 0.5, 1e-9);
        EXPECT_NEAR(down->normal.z(), 1, 1e-12);
    }
}

TEST(BuiltinScenarios, SizesFollowTheSeedsSites) {
    std::string error;
    const auto arena = loadScenario("arena", &error);
    ASSERT_TRUE(arena) << error;
    EXPECT_NEAR(arena->geofence->sizes().x(), 20, 1e-9);
    EXPECT_NEAR(arena->geofence->sizes().y(), 12, 1e-9);
    EXPECT_NEAR(arena->geofence->sizes().z(), 8, 1e-9);
    // Ledges: 2 m platforms on the left (+y) and on the right (-y).
    const auto arena_world = buildWorld(*arena);
    for (const double y : {4.5, -4.5}) {
        const auto hit = arena_world->cast(Eigen::Vector3d(9, y, 5), -Eigen::Vector3d::UnitZ(), 10);
        ASSERT_TRUE(hit);
        EXPECT_NEAR(hit->point.z(), 2, 1e-9);
    }

    const auto pit = loadScenario("pit", &error);
    ASSERT_TRUE(pit) << error;
    const auto pit_world = buildWorld(*pit);
    const auto rim = pit_world->cast(Eigen::Vector3d(4, 0, 3), -Eigen::Vector3d::UnitZ(), 10);
    ASSERT_TRUE(rim);
    EXPECT_NEAR(rim->point.z(), 1.5, 1e-9) << "the room's floor is 1.5 m above the pit's";

    const auto chimney = loadScenario("chimney", &error);
    ASSERT_TRUE(chimney) << error;
    const auto chimney_world = buildWorld(*chimney);
    const auto wall = chimney_world->cast(Eigen::Vector3d(0, 0, 60), -Eigen::Vector3d::UnitX(), 30);
    ASSERT_TRUE(wall);
    EXPECT_NEAR(wall->distance, 7.5, 1e-9) << "15 m diameter";
    EXPECT_NEAR(chimney->geofence->max().z(), 125, 1e-9);

    const auto sellafield = loadScenario("sellafield", &error);
    ASSERT_TRUE(sellafield) << error;
    EXPECT_EQ(sellafield->sources.size(), 2u);
    EXPECT_TRUE(std::any_of(sellafield->shapes.begin(), sellafield->shapes.end(),
                            [](const ShapeSpec& s) { return std::holds_alternative<MeshSpec>(s); }))
        << "uses the hopper mesh";
}

TEST(BuiltinScenarios, DoorwayIsTheVehiclePlusTwiceThirtyCentimetres) {
    std::string error;
    const auto doorway = loadScenario("doorway", &error);
    ASSERT_TRUE(doorway) << error;
    const auto world = buildWorld(*doorway);
    // In the door at 1 m height, the jambs are 0.8 m each side: 1.6 m, the 1.0 m vehicle + 2 × 0.3.
    const Eigen::Vector3d door(3, 0, 1);
    for (const double side : {1.0, -1.0}) {
        const auto jamb = world->cast(door, Eigen::Vector3d(0, side, 0), 5);
        ASSERT_TRUE(jamb);
        EXPECT_NEAR(jamb->distance, 0.8, 1e-9);
    }
    EXPECT_FALSE(world->intersectsSphere(door, 0.79));
    const auto lintel = world->cast(door, Eigen::Vector3d::UnitZ(), 5);
    ASSERT_TRUE(lintel);
    EXPECT_NEAR(lintel->point.z(), 2.1, 1e-9);
    // Beside the door the wall is solid.
    EXPECT_TRUE(world->intersectsSphere(Eigen::Vector3d(3, 1.5, 1), 0.2));
}

}  // namespace
}  // namespace kestrel::sim
