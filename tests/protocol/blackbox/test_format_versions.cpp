// Format versions (records.h kFormatVersion): a version-1 log (before slam_fix.update_ms) still
// opens, every v1 column reads back and update_ms is NaN; a version-2 log (before the `raw`
// stream) opens with an empty raw stream and no problem reported; a log of a newer format is
// refused with a precise message. The older logs are made from a current one with the sqlite3 C
// API (drop the table or column, set the version): the v2 schema is exactly the current one
// without the raw table, the v1 schema the v2 one without update_ms.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <array>
#include <cmath>
#include <string>

#include "blackbox_test_support.h"
#include "kestrel/protocol/blackbox/log_reader.h"
#include "kestrel/protocol/blackbox/log_writer.h"

namespace bb = kestrel::protocol::blackbox;
using bb::test::TempDir;

namespace {

// A closed current-format log with `n` SLAM fixes (update_ms = 10 + k) and one IMU record each.
void writeLog(const std::string& path, int n) {
    std::string error;
    auto w = bb::LogWriter::create(path, bb::FlightHeader{}, {}, &error);
    ASSERT_TRUE(w) << error;
    for (int k = 0; k < n; ++k) {
        auto fix = std::get<bb::SlamFixRecord>(bb::test::makeRecord(bb::Stream::SlamFix, k, k));
        fix.update_ms = 10 + k;
        ASSERT_TRUE(w->append(fix));
        ASSERT_TRUE(w->append(bb::test::makeRecord(bb::Stream::Imu, k, k)));
        ASSERT_TRUE(w->append(bb::test::makeRecord(bb::Stream::Raw, k, k)));
    }
    ASSERT_TRUE(w->close(n));
}

// Runs `sql` on the log with SQLite itself (read-write: it checkpoints the WAL on close, which
// the reader handles, BLACKBOX.md §1).
void execSql(const std::string& path, const std::string& sql) {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    char* msg = nullptr;
    const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &msg);
    const std::string text = msg ? msg : "";
    sqlite3_free(msg);
    sqlite3_close(db);
    ASSERT_EQ(rc, SQLITE_OK) << text;
}

}  // namespace

TEST(BlackboxFormatVersions, CurrentFormatIsThreeWithUpdateMsAndRaw) {
    EXPECT_EQ(bb::kFormatVersion, 3);
    TempDir dir;
    const std::string path = dir.file("v2.kbb");
    writeLog(path, 5);
    std::string error;
    auto r = bb::LogReader::open(path, &error);
    ASSERT_TRUE(r) << error;
    EXPECT_EQ(r->formatVersion(), 3);
    const auto fixes = r->read<bb::SlamFixRecord>();
    ASSERT_EQ(fixes.size(), 5u);
    for (int k = 0; k < 5; ++k)
        EXPECT_DOUBLE_EQ(fixes[static_cast<std::size_t>(k)].update_ms, 10 + k);
    const auto raw = r->read<bb::RawRecord>();
    ASSERT_EQ(raw.size(), 5u);
    for (int k = 0; k < 5; ++k)
        EXPECT_TRUE(bb::test::sameRecord(
            raw[static_cast<std::size_t>(k)],
            std::get<bb::RawRecord>(bb::test::makeRecord(bb::Stream::Raw, k, k))))
            << k;
}

TEST(BlackboxFormatVersions, AVersionTwoLogOpensWithAnEmptyRawStream) {
    TempDir dir;
    const std::string path = dir.file("v2.kbb");
    writeLog(path, 4);
    execSql(path,
            "DROP TABLE raw; DELETE FROM meta WHERE key='raw_devices'; PRAGMA user_version=2;"
            "UPDATE meta SET value='2' WHERE key='format_version';");
    std::string error;
    auto r = bb::LogReader::open(path, &error);
    ASSERT_TRUE(r) << error;
    EXPECT_EQ(r->formatVersion(), 2);
    EXPECT_EQ(r->summary(bb::Stream::Raw).count, 0u);
    EXPECT_TRUE(r->read<bb::RawRecord>().empty());
    EXPECT_EQ(r->read<bb::SlamFixRecord>().size(), 4u);
    EXPECT_TRUE(r->header().raw_devices.empty());
    EXPECT_TRUE(r->problems().empty()) << r->damageReport();
}

TEST(BlackboxFormatVersions, ALogWithoutALidarMountReadsAZeroMount) {
    // Recorders before the mount was recorded: the LiDAR's origin and bearings were the body's.
    TempDir dir;
    const std::string path = dir.file("no-mount.kbb");
    writeLog(path, 2);
    execSql(path, "DELETE FROM meta WHERE key='lidar_mount';");
    std::string error;
    auto r = bb::LogReader::open(path, &error);
    ASSERT_TRUE(r) << error;
    EXPECT_EQ(r->header().lidar_mount, (std::array<double, 4>{0, 0, 0, 0}));
    EXPECT_TRUE(r->problems().empty()) << r->damageReport();
}

TEST(BlackboxFormatVersions, AMalformedLidarMountIsReportedAndReadAsZero) {
    for (const char* value : {"0.1 0.2 0.3", "0.1 0.2 0.3 x", "0.1 0.2 0.3 0.4 0.5", "nan 0 0 0",
                              "0.1  0.2 0.3 0.4", " 0.1 0.2 0.3 0.4"}) {
        TempDir dir;
        const std::string path = dir.file("bad-mount.kbb");
        writeLog(path, 2);
        execSql(path,
                std::string("UPDATE meta SET value='") + value + "' WHERE key='lidar_mount';");
        std::string error;
        auto r = bb::LogReader::open(path, &error);
        ASSERT_TRUE(r) << error;
        EXPECT_EQ(r->header().lidar_mount, (std::array<double, 4>{0, 0, 0, 0})) << value;
        ASSERT_EQ(r->problems().size(), 1u) << value;
        EXPECT_NE(r->problems()[0].find("lidar_mount"), std::string::npos) << r->problems()[0];
        EXPECT_EQ(r->read<bb::SlamFixRecord>().size(), 2u) << "the records are all there";
    }
}

TEST(BlackboxFormatVersions, AVersionThreeLogWithoutItsRawTableIsDamage) {
    // Only a log older than the stream may lack its table: in a version-3 log that is reported.
    TempDir dir;
    const std::string path = dir.file("v3-damaged.kbb");
    writeLog(path, 2);
    execSql(path, "DROP TABLE raw;");
    std::string error;
    auto r = bb::LogReader::open(path, &error);
    ASSERT_TRUE(r) << error;
    EXPECT_FALSE(r->problems().empty());
    EXPECT_FALSE(r->forEach<bb::RawRecord>([](const bb::RawRecord&) {}));
}

TEST(BlackboxFormatVersions, AVersionOneLogOpensWithUpdateMsNaN) {
    TempDir dir;
    const std::string path = dir.file("v1.kbb");
    writeLog(path, 7);
    execSql(path,
            "DROP TABLE raw; ALTER TABLE slam_fix DROP COLUMN update_ms; PRAGMA user_version=1;"
            "UPDATE meta SET value='1' WHERE key='format_version';");
    std::string error;
    auto r = bb::LogReader::open(path, &error);
    ASSERT_TRUE(r) << error;
    EXPECT_EQ(r->formatVersion(), 1);
    EXPECT_TRUE(r->problems().empty()) << r->damageReport();
    const auto fixes = r->read<bb::SlamFixRecord>();
    ASSERT_EQ(fixes.size(), 7u);
    for (int k = 0; k < 7; ++k) {
        const auto& f = fixes[static_cast<std::size_t>(k)];
        auto expected =
            std::get<bb::SlamFixRecord>(bb::test::makeRecord(bb::Stream::SlamFix, k, k));
        EXPECT_TRUE(std::isnan(f.update_ms)) << k;
        expected.update_ms = f.update_ms;  // every v1 column as written
        EXPECT_TRUE(bb::test::sameRecord(f, expected)) << k;
    }
    EXPECT_EQ(r->read<bb::ImuRecord>().size(), 7u);
    EXPECT_TRUE(r->problems().empty()) << r->damageReport();
}

TEST(BlackboxFormatVersions, ANewerFormatIsRefusedWithAPreciseMessage) {
    TempDir dir;
    const std::string path = dir.file("v4.kbb");
    writeLog(path, 2);
    execSql(path, "PRAGMA user_version=4;");
    std::string error;
    EXPECT_FALSE(bb::LogReader::open(path, &error));
    EXPECT_NE(error.find("format version 4 is newer than this reader's (3)"), std::string::npos)
        << error;
}
