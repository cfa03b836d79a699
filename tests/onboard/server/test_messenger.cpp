#include "kestrel/server/messenger.h"

#include <gtest/gtest.h>

namespace kestrel::server {
namespace {

TEST(Messenger, BacklogIsBoundedAndKeepsTheNewest) {
    Messenger m(200);
    for (int i = 1; i <= 250; ++i)
        m.info("Test", "message " + std::to_string(i));
    const auto backlog = m.backlog();
    ASSERT_EQ(backlog.size(), 200u);
    EXPECT_EQ(backlog.front().message.text, "message 51");
    EXPECT_EQ(backlog.front().seq, 51u);
    EXPECT_EQ(backlog.back().message.text, "message 250");
    EXPECT_EQ(m.lastSeq(), 250u);
}

TEST(Messenger, SinkGetsEveryMessageInOrder) {
    Messenger m(3);
    std::vector<Messenger::Entry> seen;
    m.info("A", "before the sink");  // only in the backlog
    m.setSink([&](const Messenger::Entry& e) { seen.push_back(e); });
    m.warning("Safety", "two");
    m.error("Sim", "three");
    ASSERT_EQ(seen.size(), 2u);
    EXPECT_EQ(seen[0].seq, 2u);
    EXPECT_EQ(seen[0].message.level, rllc::Level::Warning);
    EXPECT_EQ(seen[1].message.source, "Sim");
    EXPECT_EQ(m.backlog().size(), 3u);
}

TEST(Messenger, KeepsLinesWellFormed) {
    Messenger m;
    m.info("Two Words", "line one\nline two");
    const auto e = m.backlog().at(0);
    EXPECT_EQ(e.message.source, "Two_Words");
    EXPECT_EQ(e.message.text, "line one line two");
    EXPECT_EQ(rllc::formatLine(rllc::toMessage(e.message)), "MSG info Two_Words line one line two");
    EXPECT_THROW(Messenger(0), std::invalid_argument);
}

}  // namespace
}  // namespace kestrel::server
