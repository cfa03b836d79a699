#include "kestrel/server/write_queue.h"

#include <gtest/gtest.h>

namespace kestrel::server {
namespace {

using R = WriteQueue::PushResult;

TEST(WriteQueue, BatchesEverythingQueued) {
    WriteQueue q(100);
    EXPECT_TRUE(q.idle());
    EXPECT_EQ(q.push("a\n", false), R::Queued);
    EXPECT_EQ(q.push("TEL b\n", true), R::Queued);
    EXPECT_EQ(q.bytes(), 8u);
    EXPECT_EQ(q.beginWrite(), "a\nTEL b\n");
    EXPECT_TRUE(q.writing());
    EXPECT_EQ(q.inFlightDroppable(), 1u);
    EXPECT_EQ(q.bytes(), 8u);  // the batch in flight still counts
    q.endWrite();
    EXPECT_TRUE(q.idle());
    EXPECT_EQ(q.bytes(), 0u);
}

TEST(WriteQueue, FullQueueDropsTelemetry) {
    WriteQueue q(10);
    EXPECT_EQ(q.push("12345678\n", false), R::Queued);
    EXPECT_EQ(q.push("TEL\n", true), R::Dropped);
    EXPECT_EQ(q.droppedLines(), 1u);
    EXPECT_EQ(q.bytes(), 9u);
}

TEST(WriteQueue, OtherLinesEvictQueuedTelemetryOldestFirst) {
    WriteQueue q(12);
    EXPECT_EQ(q.push("T1\n", true), R::Queued);
    EXPECT_EQ(q.push("T2\n", true), R::Queued);
    EXPECT_EQ(q.push("T3\n", true), R::Queued);
    EXPECT_EQ(q.push("OKAY\n", false), R::Queued);  // 9 + 5 > 12: T1 goes
    EXPECT_EQ(q.droppedLines(), 1u);
    EXPECT_EQ(q.beginWrite(), "T2\nT3\nOKAY\n");
}

TEST(WriteQueue, OverflowWhenNothingCanBeEvicted) {
    WriteQueue q(10);
    EXPECT_EQ(q.push("T1\n", true), R::Queued);
    q.beginWrite();  // the batch in flight is never evicted
    EXPECT_EQ(q.push("ERR x\n", false), R::Queued);
    EXPECT_EQ(q.push("ERR y\n", false), R::Overflow);
    EXPECT_EQ(q.bytes(), 9u);  // the refused line was not queued
}

TEST(WriteQueue, MisuseThrows) {
    WriteQueue q(10);
    EXPECT_THROW(q.beginWrite(), std::logic_error);
    EXPECT_THROW(q.endWrite(), std::logic_error);
    EXPECT_THROW(WriteQueue(0), std::invalid_argument);
}

}  // namespace
}  // namespace kestrel::server
