// PreflightChecklist: the seed's "Testing all N registered items … Good-to-Go" messages and the
// first failing item as TAKEOFF's refusal.
#include <gtest/gtest.h>

#include "kestrel/safety/preflight_checklist.h"

namespace kestrel::safety {
namespace {

std::vector<std::string> texts(const std::vector<control::FlightEvent>& events) {
    std::vector<std::string> out;
    for (const auto& e : events)
        out.push_back(e.text);
    return out;
}

TEST(PreflightChecklist, AnnouncesTheItemsThenGoodToGoWithEachItem) {
    bool sonar_ok = false;
    PreflightChecklist c(1.0);
    c.add("IMU", [] { return std::optional<std::string>(); });
    c.add("sonar", [&]() -> std::optional<std::string> {
        if (!sonar_ok) return std::string("no data for 0.6 s");
        return std::nullopt;
    });
    auto first = c.update(0.0);
    ASSERT_EQ(first.size(), 1u);
    EXPECT_EQ(first[0].text, "CheckList - Please wait. Testing all 2 registered items");
    EXPECT_FALSE(c.goodToGo());
    EXPECT_EQ(c.firstFailure(), "sonar: no data for 0.6 s");
    EXPECT_TRUE(c.update(0.5).empty());  // within the grace
    const auto late = c.update(1.0);
    ASSERT_EQ(late.size(), 1u);
    EXPECT_EQ(late[0].level, control::EventLevel::Warning);
    EXPECT_EQ(late[0].text, "CheckList - Not Good-to-Go: sonar: no data for 0.6 s");
    EXPECT_TRUE(c.update(1.5).empty());  // the same failing set is not repeated

    sonar_ok = true;
    EXPECT_EQ(texts(c.update(2.0)),
              (std::vector<std::string>{"CheckList - IMU: ok", "CheckList - sonar: ok",
                                        "CheckList - Good-to-Go"}));
    EXPECT_TRUE(c.goodToGo());
    EXPECT_FALSE(c.firstFailure());
    EXPECT_TRUE(c.update(2.5).empty());

    sonar_ok = false;  // lost after Good-to-Go: said at once
    const auto lost = c.update(3.0);
    ASSERT_EQ(lost.size(), 1u);
    EXPECT_EQ(lost[0].text, "CheckList - Not Good-to-Go: sonar: no data for 0.6 s");
}

}  // namespace
}  // namespace kestrel::safety
