// Writer → reader round trip of every record type, the header, the end marker and bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "blackbox_test_support.h"
#include "kestrel/protocol/blackbox/log_format.h"
#include "kestrel/protocol/blackbox/log_reader.h"
#include "kestrel/protocol/blackbox/log_writer.h"

namespace bb = kestrel::protocol::blackbox;
using bb::test::TempDir;

namespace {

bb::FlightHeader sampleHeader() {
    return {"2026-12-14T17:05:12.250Z",
            1797267912.25,
            "kestrel-onboard 0.1.0",
            "arena",
            42,
            "telemetry_hz = 25\nscenario = \"arena\"\n",
            3,
            "lidar=scip2 imu=xbus lidar.upside_down=0 lidar.yaw=0.5 lidar.extra_latency_s=0",
            {0.12, -0.03, 0.0875, -0.1}};
}

template <class R>
void expectStream(bb::LogReader& reader, const std::vector<bb::Record>& written) {
    std::vector<R> expected;
    for (const auto& r : written) {
        if (std::holds_alternative<R>(r)) expected.push_back(std::get<R>(r));
    }
    const auto got = reader.read<R>();
    ASSERT_EQ(got.size(), expected.size()) << R::kStream;
    for (std::size_t i = 0; i < got.size(); ++i) {
        EXPECT_TRUE(bb::test::sameRecord(got[i], expected[i])) << R::kStream << " #" << i;
    }
}

template <std::size_t... I>
void expectAll(bb::LogReader& reader, const std::vector<bb::Record>& written,
               std::index_sequence<I...>) {
    (expectStream<std::variant_alternative_t<I, bb::Record>>(reader, written), ...);
}

}  // namespace

TEST(BlackboxLog, RoundTripOfEveryRecordType) {
    TempDir dir;
    const std::string path = dir.file("flight.kbb");
    std::string error;
    auto w = bb::LogWriter::create(path, sampleHeader(), {}, &error);
    ASSERT_TRUE(w) << error;
    std::vector<bb::Record> written;
    for (int k = 0; k < 30; ++k) {
        for (std::size_t s = 0; s < bb::kStreamCount; ++s) {
            written.push_back(bb::test::makeRecord(static_cast<bb::Stream>(s), 0.01 * k, k));
            ASSERT_TRUE(w->append(written.back())) << w->lastError();
        }
        if (k % 7 == 6) {
            ASSERT_TRUE(w->commit()) << w->lastError();
        }
    }
    ASSERT_TRUE(w->close(0.3)) << w->lastError();
    EXPECT_EQ(w->recordsWritten(), written.size());
    // The log stays a WAL: the data is in PATH-wal, the main file is the 1-page header.
    EXPECT_EQ(std::filesystem::file_size(path), 1024u);
    EXPECT_GT(std::filesystem::file_size(bb::walPath(path)), 30u * 4320u);

    auto r = bb::LogReader::open(path, &error);
    ASSERT_TRUE(r) << error;
    EXPECT_EQ(r->formatVersion(), bb::kFormatVersion);
    EXPECT_EQ(r->header().start_wall_time, "2026-12-14T17:05:12.250Z");
    EXPECT_DOUBLE_EQ(r->header().start_unix, 1797267912.25);
    EXPECT_EQ(r->header().daemon_version, "kestrel-onboard 0.1.0");
    EXPECT_EQ(r->header().scenario, "arena");
    EXPECT_EQ(r->header().seed, 42);
    EXPECT_EQ(r->header().config, sampleHeader().config);
    EXPECT_EQ(r->header().log_index, 3);
    EXPECT_EQ(r->header().raw_devices, sampleHeader().raw_devices);
    EXPECT_EQ(r->header().lidar_mount, sampleHeader().lidar_mount);
    EXPECT_TRUE(r->endedCleanly());
    EXPECT_DOUBLE_EQ(*r->endTime(), 0.3);
    EXPECT_EQ(r->totalRecords(), written.size());
    EXPECT_EQ(r->summary(bb::Stream::Imu).count, 30u);
    EXPECT_DOUBLE_EQ(r->summary(bb::Stream::Imu).t_last, 0.29);
    EXPECT_TRUE(r->problems().empty());
    EXPECT_NE(r->damageReport().find("complete"), std::string::npos) << r->damageReport();
    expectAll(*r, written, std::make_index_sequence<bb::kStreamCount>{});

    // Reading never changes the log.
    EXPECT_EQ(std::filesystem::file_size(path), 1024u);
    EXPECT_FALSE(std::filesystem::exists(path + "-shm"));
}

TEST(BlackboxLog, ReadSortsByTimeKeepingRecordingOrderForTies) {
    TempDir dir;
    std::string error;
    auto w = bb::LogWriter::create(dir.file("a.kbb"), sampleHeader(), {}, &error);
    ASSERT_TRUE(w) << error;
    for (double t : {0.3, 0.1, 0.2, 0.1}) {
        ASSERT_TRUE(w->append(bb::BaroRecord{t, t * 10}));
    }
    ASSERT_TRUE(w->append(bb::BaroRecord{0.1, 99}));
    ASSERT_TRUE(w->close(1));
    auto r = bb::LogReader::open(dir.file("a.kbb"), &error);
    ASSERT_TRUE(r) << error;
    const auto v = r->read<bb::BaroRecord>();
    ASSERT_EQ(v.size(), 5u);
    EXPECT_DOUBLE_EQ(v[0].height, 1);
    EXPECT_DOUBLE_EQ(v[1].height, 1);
    EXPECT_DOUBLE_EQ(v[2].height, 99);
    EXPECT_DOUBLE_EQ(v[3].t, 0.2);
    EXPECT_DOUBLE_EQ(v[4].t, 0.3);
}

TEST(BlackboxLog, UncommittedRecordsAreNotInTheLog) {
    TempDir dir;
    std::string error;
    const auto path = dir.file("b.kbb");
    {
        auto w = bb::LogWriter::create(path, sampleHeader(), {}, &error);
        ASSERT_TRUE(w) << error;
        ASSERT_TRUE(w->append(bb::SonarRecord{0.1, 1.0}));
        ASSERT_TRUE(w->commit());
        ASSERT_TRUE(w->append(bb::SonarRecord{0.2, 2.0}));
    }  // destroyed without close(): like a crash between two commits
    auto r = bb::LogReader::open(path, &error);
    ASSERT_TRUE(r) << error;
    EXPECT_FALSE(r->endedCleanly());
    EXPECT_EQ(r->summary(bb::Stream::Sonar).count, 1u);
    EXPECT_NE(r->damageReport().find("did not end cleanly"), std::string::npos)
        << r->damageReport();
}

TEST(BlackboxLog, WriterRefusesToOverwriteAndBadPageSizes) {
    TempDir dir;
    std::string error;
    const auto path = dir.file("c.kbb");
    std::ofstream(path) << "x";
    EXPECT_FALSE(bb::LogWriter::create(path, sampleHeader(), {}, &error));
    EXPECT_NE(error.find("already exists"), std::string::npos) << error;
    bb::WriterOptions o;
    o.page_size = 3000;
    EXPECT_FALSE(bb::LogWriter::create(dir.file("d.kbb"), sampleHeader(), o, &error));
    EXPECT_NE(error.find("page size"), std::string::npos) << error;
    EXPECT_FALSE(bb::LogWriter::create(dir.file("missing/dir/e.kbb"), sampleHeader(), {}, &error));
    EXPECT_NE(error.find("cannot create"), std::string::npos) << error;
}

TEST(BlackboxLog, ReaderRejectsWhatIsNotALog) {
    TempDir dir;
    std::string error;
    EXPECT_FALSE(bb::LogReader::open(dir.file("absent.kbb"), &error));
    EXPECT_NE(error.find("no such log"), std::string::npos) << error;
    // The daemon's --blackbox folder given in place of one of its logs.
    std::filesystem::create_directory(dir.file("flights"));
    EXPECT_FALSE(bb::LogReader::open(dir.file("flights"), &error));
    EXPECT_NE(error.find("is a folder, not a log"), std::string::npos) << error;

    const auto text = dir.file("text.kbb");
    std::ofstream(text) << "this is not a database, just some text of enough length\n";
    EXPECT_FALSE(bb::LogReader::open(text, &error));
    EXPECT_NE(error.find("not a SQLite database"), std::string::npos) << error;

    // Some other application's SQLite database.
    const auto other = dir.file("other.db");
    {
        auto w = bb::LogWriter::create(other, sampleHeader(), {}, &error);
        ASSERT_TRUE(w) << error;
        ASSERT_TRUE(w->close(0));
    }
    // The header page alone (its -wal, which holds every record, not copied with it): not an
    // empty log but a missing file, said so.
    std::filesystem::remove(other + "-wal");
    EXPECT_FALSE(bb::LogReader::open(other, &error));
    EXPECT_NE(error.find("its records are in other.db-wal, which is missing"), std::string::npos)
        << error;
}

TEST(BlackboxLog, FileNamesAndDefaultFolder) {
    EXPECT_EQ(bb::logFileName(1797267912), "kestrel-20261214-170512.kbb");
    EXPECT_EQ(bb::defaultLogDirectory("/home/op"), "/home/op/.local/share/kestrel/blackbox");
    EXPECT_EQ(bb::walPath("/x/a.kbb"), "/x/a.kbb-wal");
}
