// A log cut at any byte still opens and yields exactly the transactions completed before the cut
// (≥ 1000 random cuts of the WAL, and cuts of the main file), with an honest damage report; the
// WAL scanner agrees with what SQLite recovers.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "blackbox_test_support.h"
#include "kestrel/protocol/blackbox/log_format.h"
#include "kestrel/protocol/blackbox/log_reader.h"
#include "kestrel/protocol/blackbox/log_writer.h"

namespace bb = kestrel::protocol::blackbox;
namespace fs = std::filesystem;
using bb::test::TempDir;

namespace {

// A log written as a crash would leave it (no close()), and what was committed when.
struct WrittenLog {
    std::string path;
    std::uint64_t header_end = 0;                    // WAL size after the header transaction
    std::vector<std::uint64_t> commit_end;           // WAL size after transaction k
    std::vector<std::vector<bb::Record>> committed;  // records of transaction k
};

WrittenLog writeLog(const TempDir& dir, int page_size, int transactions, unsigned seed) {
    WrittenLog log;
    log.path = dir.file("flight.kbb");
    std::string error;
    bb::WriterOptions o;
    o.page_size = page_size;
    o.sync = bb::SyncMode::Normal;  // durability against power loss is not what is tested here
    auto w =
        bb::LogWriter::create(log.path, {"2026-12-14T17:05:12Z", 0, "test", "", 0, ""}, o, &error);
    EXPECT_TRUE(w) << error;
    if (!w) return log;
    log.header_end = fs::file_size(bb::walPath(log.path));
    std::mt19937 rng(seed);
    int k = 0;
    for (int tx = 0; tx < transactions; ++tx) {
        std::vector<bb::Record> batch;
        const int n = 1 + static_cast<int>(rng() % 12);
        for (int i = 0; i < n; ++i) {
            const auto s = static_cast<bb::Stream>(rng() % bb::kStreamCount);
            batch.push_back(bb::test::makeRecord(s, 0.1 * tx + 0.001 * i, k++));
            EXPECT_TRUE(w->append(batch.back())) << w->lastError();
        }
        EXPECT_TRUE(w->commit()) << w->lastError();
        log.commit_end.push_back(fs::file_size(bb::walPath(log.path)));
        log.committed.push_back(std::move(batch));
    }
    return log;  // the writer is destroyed without close(): no end marker
}

template <class R>
::testing::AssertionResult streamMatches(bb::LogReader& reader,
                                         const std::vector<bb::Record>& expected_all) {
    std::vector<R> expected;
    for (const auto& r : expected_all) {
        if (std::holds_alternative<R>(r)) expected.push_back(std::get<R>(r));
    }
    std::vector<R> got;
    if (!reader.forEach<R>([&](const R& r) { got.push_back(r); }))
        return ::testing::AssertionFailure() << R::kStream << ": read failed";
    if (got.size() != expected.size())
        return ::testing::AssertionFailure()
               << R::kStream << ": " << got.size() << " records, expected " << expected.size();
    for (std::size_t i = 0; i < got.size(); ++i)
        if (!bb::test::sameRecord(got[i], expected[i]))
            return ::testing::AssertionFailure() << R::kStream << " #" << i << " differs";
    return ::testing::AssertionSuccess();
}

template <std::size_t... I>
::testing::AssertionResult allMatch(bb::LogReader& reader, const std::vector<bb::Record>& expected,
                                    std::index_sequence<I...>) {
    ::testing::AssertionResult result = ::testing::AssertionSuccess();
    ((result = result ? streamMatches<std::variant_alternative_t<I, bb::Record>>(reader, expected)
                      : result),
     ...);
    return result;
}

// Copies the log into `into` with the main file cut to main_bytes and the WAL to wal_bytes.
std::string cutCopy(const WrittenLog& log, const std::string& into, std::uint64_t main_bytes,
                    std::uint64_t wal_bytes) {
    fs::remove_all(into);
    fs::create_directories(into);
    const std::string copy = into + "/flight.kbb";
    fs::copy_file(log.path, copy);
    fs::copy_file(bb::walPath(log.path), bb::walPath(copy));
    fs::resize_file(copy, main_bytes);
    fs::resize_file(bb::walPath(copy), wal_bytes);
    return copy;
}

void checkCut(const WrittenLog& log, const std::string& copy, std::uint64_t wal_cut) {
    std::string error;
    auto r = bb::LogReader::open(copy, &error);
    ASSERT_TRUE(r) << "cut at " << wal_cut << ": " << error;
    std::vector<bb::Record> expected;
    std::uint64_t last_commit = wal_cut >= log.header_end ? log.header_end : 32;
    std::uint64_t transactions = wal_cut >= log.header_end ? 1 : 0;
    for (std::size_t k = 0; k < log.committed.size() && log.commit_end[k] <= wal_cut; ++k) {
        expected.insert(expected.end(), log.committed[k].begin(), log.committed[k].end());
        last_commit = log.commit_end[k];
        ++transactions;
    }
    EXPECT_EQ(r->totalRecords(), expected.size()) << "cut at " << wal_cut;
    EXPECT_TRUE(allMatch(*r, expected, std::make_index_sequence<bb::kStreamCount>{}))
        << "cut at " << wal_cut;
    EXPECT_FALSE(r->endedCleanly());
    if (wal_cut >= 32) {
        EXPECT_TRUE(r->wal().header_valid);
        EXPECT_EQ(r->wal().committed_bytes, last_commit) << "cut at " << wal_cut;
        EXPECT_EQ(r->wal().transactions, transactions) << "cut at " << wal_cut;
        EXPECT_EQ(r->wal().lostBytes(), wal_cut - last_commit);
    }
    const std::string report = r->damageReport();
    EXPECT_TRUE(report.find("incomplete") != std::string::npos ||
                report.find("empty") != std::string::npos)
        << report;
}

}  // namespace

TEST(BlackboxTruncation, ThousandRandomWalCutsYieldEveryCompleteTransaction) {
    TempDir dir;
    const WrittenLog log = writeLog(dir, 1024, 30, 7);
    ASSERT_EQ(log.commit_end.size(), 30u);
    const std::uint64_t wal_size = log.commit_end.back();
    std::mt19937_64 rng(2026);
    std::vector<std::uint64_t> cuts = {
        0, 1, 31, 32, 33, log.header_end - 1, log.header_end, wal_size - 1, wal_size};
    for (auto e : log.commit_end)
        cuts.insert(cuts.end(), {e - 1, e, e + 1});
    while (cuts.size() < 1000)
        cuts.push_back(rng() % (wal_size + 1));
    const auto main_size = fs::file_size(log.path);
    for (const auto cut : cuts) {
        const auto copy = cutCopy(log, dir.file("case"), main_size, std::min(cut, wal_size));
        checkCut(log, copy, std::min(cut, wal_size));
        if (::testing::Test::HasFailure()) break;  // one clear failure, not a thousand
    }
}

TEST(BlackboxTruncation, CutsOfTheMainFileLoseNothing) {
    TempDir dir;
    const WrittenLog log = writeLog(dir, 4096, 12, 11);
    const std::uint64_t wal_size = log.commit_end.back();
    std::mt19937_64 rng(5);
    std::vector<std::uint64_t> cuts = {0, 1, 15, 16, 99, 100, 4095};
    while (cuts.size() < 100)
        cuts.push_back(rng() % fs::file_size(log.path));
    for (const auto cut : cuts) {
        const auto copy = cutCopy(log, dir.file("case"), cut, wal_size);
        checkCut(log, copy, wal_size);
        std::string error;
        auto r = bb::LogReader::open(copy, &error);
        ASSERT_TRUE(r) << error;
        ASSERT_FALSE(r->problems().empty());
        EXPECT_NE(r->problems().front().find("rebuilt"), std::string::npos);
        if (::testing::Test::HasFailure()) break;
    }
    // The main file missing altogether.
    const auto copy = cutCopy(log, dir.file("case"), 0, wal_size);
    fs::remove(copy);
    checkCut(log, copy, wal_size);
}

TEST(BlackboxTruncation, CutsWithBothFilesAndAtPageSize4096) {
    TempDir dir;
    const WrittenLog log = writeLog(dir, 4096, 15, 3);
    const std::uint64_t wal_size = log.commit_end.back();
    std::mt19937_64 rng(99);
    for (int i = 0; i < 100; ++i) {
        const std::uint64_t wal_cut = rng() % (wal_size + 1);
        const auto copy = cutCopy(log, dir.file("case"), rng() % 4097, wal_cut);
        checkCut(log, copy, wal_cut);
        if (::testing::Test::HasFailure()) break;
    }
}

TEST(BlackboxTruncation, GarbageAfterTheLastCommitIsIgnored) {
    TempDir dir;
    const WrittenLog log = writeLog(dir, 1024, 5, 1);
    const auto copy = cutCopy(log, dir.file("case"), fs::file_size(log.path), log.commit_end[2]);
    {
        std::ofstream out(bb::walPath(copy), std::ios::binary | std::ios::app);
        for (int i = 0; i < 5000; ++i)
            out.put(static_cast<char>(i * 31));
    }
    std::string error;
    auto r = bb::LogReader::open(copy, &error);
    ASSERT_TRUE(r) << error;
    EXPECT_EQ(r->wal().committed_bytes, log.commit_end[2]);
    EXPECT_EQ(r->wal().lostBytes(), 5000u);
    std::vector<bb::Record> expected;
    for (int k = 0; k < 3; ++k)
        expected.insert(expected.end(), log.committed[k].begin(), log.committed[k].end());
    EXPECT_TRUE(allMatch(*r, expected, std::make_index_sequence<bb::kStreamCount>{}));
    EXPECT_NE(r->damageReport().find("5000 bytes"), std::string::npos) << r->damageReport();
}
