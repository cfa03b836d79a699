// A log that was checkpointed into its main file (e.g. opened read-write by the sqlite3 shell)
// loses the cut-at-any-byte property: a cut B-tree is corrupt to SQLite. The reader must still
// open or refuse it with a message, never crash, and recover a prefix of each stream.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <random>

#include "blackbox_test_support.h"
#include "kestrel/protocol/blackbox/log_format.h"
#include "kestrel/protocol/blackbox/log_reader.h"
#include "kestrel/protocol/blackbox/log_writer.h"

namespace bb = kestrel::protocol::blackbox;
namespace fs = std::filesystem;
using bb::test::TempDir;

namespace {

template <class R>
void expectPrefix(bb::LogReader& r, const std::vector<bb::Record>& written,
                  std::size_t& got_total) {
    std::vector<R> expected;
    for (const auto& w : written) {
        if (std::holds_alternative<R>(w)) expected.push_back(std::get<R>(w));
    }
    std::size_t i = 0, first_bad = 0;
    bool prefix = true;
    r.forEach<R>([&](const R& x) {
        const bool same = i < expected.size() && bb::test::sameRecord(x, expected[i]);
        if (prefix && !same) first_bad = i;
        prefix = prefix && same;
        ++i;
    });
    EXPECT_TRUE(prefix) << R::kStream << ": record " << first_bad << " of " << i
                        << " differs from what was written";
    got_total += i;
}

template <std::size_t... I>
std::size_t prefixes(bb::LogReader& r, const std::vector<bb::Record>& w,
                     std::index_sequence<I...>) {
    std::size_t n = 0;
    (expectPrefix<std::variant_alternative_t<I, bb::Record>>(r, w, n), ...);
    return n;
}

}  // namespace

TEST(BlackboxTruncation, CutCheckpointedLogNeverCrashesTheReader) {
    TempDir dir;
    const std::string path = dir.file("flight.kbb");
    std::vector<bb::Record> written;
    {
        std::string error;
        auto w = bb::LogWriter::create(path, {}, {}, &error);
        ASSERT_TRUE(w) << error;
        for (int k = 0; k < 40; ++k) {
            for (std::size_t s = 0; s < bb::kStreamCount; ++s) {
                written.push_back(bb::test::makeRecord(static_cast<bb::Stream>(s), 0.1 * k, k));
                ASSERT_TRUE(w->append(written.back()));
            }
            ASSERT_TRUE(w->commit());
        }
        ASSERT_TRUE(w->close(4));
    }
    // What a read-write sqlite3 session does on exit: checkpoint, delete the WAL.
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, "PRAGMA journal_mode=DELETE", nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(db);
    ASSERT_FALSE(fs::exists(bb::walPath(path)));
    const auto size = fs::file_size(path);
    ASSERT_GT(size, 100000u);

    std::mt19937_64 rng(17);
    std::size_t opened = 0, recovered = 0, total = 0;
    for (int i = 0; i < 150; ++i) {
        const auto cut = rng() % (size + 1);
        const std::string copy = dir.file("cut.kbb");
        fs::remove(copy);
        fs::copy_file(path, copy);
        fs::resize_file(copy, cut);
        std::string error;
        auto r = bb::LogReader::open(copy, &error);
        if (!r) {
            EXPECT_FALSE(error.empty());
            continue;
        }
        ++opened;
        total += written.size();
        recovered += prefixes(*r, written, std::make_index_sequence<bb::kStreamCount>{});
        if (cut < size) {
            EXPECT_FALSE(r->endedCleanly() && r->problems().empty() &&
                         r->totalRecords() == written.size())
                << "a cut at " << cut << " of " << size << " went unnoticed";
        }
        if (::testing::Test::HasFailure()) break;
    }
    EXPECT_GT(opened, 100u);  // only cuts inside the first page make it unrecognisable
    EXPECT_GT(recovered, total / 4);
    std::printf(
        "checkpointed log cut at 150 random bytes: %zu opened, %.1f %% of records recovered\n",
        opened, total ? 100.0 * static_cast<double>(recovered) / static_cast<double>(total) : 0.0);
}
