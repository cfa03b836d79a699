#include "kestrel/server/component_registry.h"

#include <gtest/gtest.h>

namespace kestrel::server {
namespace {

TEST(ComponentRegistry, RejectsBadNamesDuplicatesAndEmptyReporters) {
    ComponentRegistry r;
    auto rep = [] { return rllc::KeyValues{}; };
    EXPECT_THROW(r.add("", rep), std::invalid_argument);
    EXPECT_THROW(r.add("Two Words", rep), std::invalid_argument);
    EXPECT_THROW(r.add("x", nullptr), std::invalid_argument);
    r.add("sim", rep);
    EXPECT_THROW(r.add("sim", rep), std::invalid_argument);
    EXPECT_EQ(r.names(), std::vector<std::string>{"sim"});
    EXPECT_THROW(r.report("nope"), std::out_of_range);
}

TEST(ComponentRegistry, ReportPutsStateAndRateFirst) {
    ComponentRegistry r;
    r.add("a", [] {
        rllc::KeyValues kv;
        kv.set("z", "1");
        kv.set("state", "failed");
        return kv;
    });
    const auto kv = r.report("a");
    ASSERT_EQ(kv.items.size(), 3u);
    EXPECT_EQ(kv.items[0], (std::pair<std::string, std::string>{"state", "failed"}));
    EXPECT_EQ(kv.items[1], (std::pair<std::string, std::string>{"rate_hz", "0"}));
    EXPECT_EQ(kv.items[2].first, "z");
}

}  // namespace
}  // namespace kestrel::server
