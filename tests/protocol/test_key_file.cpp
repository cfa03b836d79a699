// Key files: creation (0600, atomic), loading, and the ssh-like permission refusal.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "kestrel/protocol/key_file.h"

namespace kestrel::rllc {
namespace {

namespace fs = std::filesystem;

class KeyFile : public ::testing::Test {
  protected:
    void SetUp() override {
        std::string tmpl = (fs::temp_directory_path() / "kestrel-keyfile-XXXXXX").string();
        ASSERT_NE(::mkdtemp(tmpl.data()), nullptr);
        dir_ = tmpl;
    }
    void TearDown() override { fs::remove_all(dir_); }

    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    void write(const std::string& p, const std::string& content, mode_t mode) const {
        std::ofstream(p, std::ios::binary) << content;
        ASSERT_EQ(::chmod(p.c_str(), mode), 0);
    }
    static mode_t modeOf(const std::string& p) {
        struct stat st {};
        EXPECT_EQ(::stat(p.c_str(), &st), 0);
        return st.st_mode & 07777;
    }

    fs::path dir_;
};

TEST_F(KeyFile, CreatesMissingFileWithMode0600AndLoadsItBack) {
    const std::string p = path("rllc.key");
    const auto created = loadKeyFile(p, true);
    ASSERT_TRUE(created.ok) << created.error;
    EXPECT_TRUE(created.created);
    EXPECT_EQ(created.key.size(), 64u);
    EXPECT_EQ(created.key.find_first_not_of("0123456789abcdef"), std::string::npos);
    EXPECT_EQ(modeOf(p), 0600u);
    EXPECT_EQ(fs::file_size(p), 65u);  // key + "\n"

    const auto loaded = loadKeyFile(p, false);
    ASSERT_TRUE(loaded.ok) << loaded.error;
    EXPECT_FALSE(loaded.created);
    EXPECT_EQ(loaded.key, created.key);
    // No temporary files left behind.
    EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(KeyFile, TwoCreationsAgreeOnOneKey) {
    const std::string p = path("shared.key");
    const auto a = loadKeyFile(p, true);
    const auto b = loadKeyFile(p, true);
    ASSERT_TRUE(a.ok && b.ok);
    EXPECT_TRUE(a.created);
    EXPECT_FALSE(b.created);
    EXPECT_EQ(a.key, b.key);
}

TEST_F(KeyFile, MissingFileWithoutCreate) {
    const auto r = loadKeyFile(path("absent.key"), false);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("'" + path("absent.key") + "' does not exist"), std::string::npos)
        << r.error;
    EXPECT_FALSE(fs::exists(path("absent.key")));
}

TEST_F(KeyFile, MissingDirectoryIsNotCreated) {
    const std::string p = path("no/such/dir/rllc.key");
    const auto r = loadKeyFile(p, true);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("directory '" + path("no/such/dir") + "' does not exist"),
              std::string::npos)
        << r.error;
    EXPECT_FALSE(fs::exists(path("no")));
}

TEST_F(KeyFile, RefusesFilesOthersCanAccess) {
    const std::string p = path("open.key");
    write(p, "secret\n", 0644);
    auto r = loadKeyFile(p, false);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.error, "key file '" + p + "' is readable by others (mode 0644); chmod 600 it");
    EXPECT_TRUE(r.key.empty());

    ::chmod(p.c_str(), 0640);
    r = loadKeyFile(p, true);  // create_if_missing never replaces an existing file
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("readable by others (mode 0640)"), std::string::npos) << r.error;

    ::chmod(p.c_str(), 0620);
    r = loadKeyFile(p, false);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("writable by others (mode 0620)"), std::string::npos) << r.error;

    ::chmod(p.c_str(), 0400);
    r = loadKeyFile(p, false);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.key, "secret");
}

TEST_F(KeyFile, StripsExactlyOneTrailingNewline) {
    const std::string p = path("k");
    write(p, "abc\r\n", 0600);
    EXPECT_EQ(loadKeyFile(p, false).key, "abc");
    write(p, "abc\n\n", 0600);
    EXPECT_EQ(loadKeyFile(p, false).key, "abc\n");
    write(p, "with spaces inside", 0600);
    EXPECT_EQ(loadKeyFile(p, false).key, "with spaces inside");
}

TEST_F(KeyFile, RefusesEmptyKeysAndDirectories) {
    const std::string p = path("empty.key");
    for (const std::string content : {"", "\n", "\r\n"}) {
        write(p, content, 0600);
        const auto r = loadKeyFile(p, false);
        EXPECT_FALSE(r.ok);
        EXPECT_EQ(r.error, "key file '" + p + "' is empty");
    }
    fs::create_directory(path("d"));
    ::chmod(path("d").c_str(), 0700);
    const auto d = loadKeyFile(path("d"), false);
    EXPECT_FALSE(d.ok);
    EXPECT_NE(d.error.find("not a regular file"), std::string::npos) << d.error;
    ASSERT_EQ(::mkfifo(path("fifo").c_str(), 0600), 0);  // must not block on open
    const auto f = loadKeyFile(path("fifo"), false);
    EXPECT_FALSE(f.ok);
    EXPECT_NE(f.error.find("not a regular file"), std::string::npos) << f.error;
}

TEST_F(KeyFile, WriteReplacesAtomicallyWithMode0600) {
    const std::string p = path("station.key");
    write(p, "old", 0644);
    const auto w = writeKeyFile(p, "fresh-key");
    ASSERT_TRUE(w.ok) << w.error;
    EXPECT_EQ(modeOf(p), 0600u);
    EXPECT_EQ(loadKeyFile(p, false).key, "fresh-key");
    EXPECT_FALSE(writeKeyFile(p, "").ok);
    EXPECT_FALSE(writeKeyFile(p, "two\nlines").ok);
    EXPECT_EQ(loadKeyFile(p, false).key, "fresh-key");
    EXPECT_FALSE(writeKeyFile(path("missing/dir.key"), "k").ok);
}

TEST_F(KeyFile, PrivateFilesKeepTheirContentVerbatimUnderTheSameRules) {
    const std::string p = path("tls-key.pem");
    const std::string pem = "-----BEGIN PRIVATE KEY-----\nabc\n-----END PRIVATE KEY-----\n";
    const auto created = createPrivateFile(p, pem);
    ASSERT_TRUE(created.ok) << created.error;
    EXPECT_TRUE(created.created);
    EXPECT_EQ(modeOf(p), 0600u);
    EXPECT_EQ(loadPrivateFile(p, 4096).key, pem);  // line breaks and the last newline kept
    // Never replaced: the stations pinned what belongs to it.
    const auto again = createPrivateFile(p, "other");
    EXPECT_FALSE(again.ok);
    EXPECT_NE(again.error.find("exists"), std::string::npos) << again.error;
    EXPECT_EQ(loadPrivateFile(p, 4096).key, pem);
    EXPECT_FALSE(createPrivateFile(path("empty.pem"), "").ok);
    const auto small = loadPrivateFile(p, 10);
    EXPECT_FALSE(small.ok);
    EXPECT_NE(small.error.find("at most 10"), std::string::npos) << small.error;
    ASSERT_EQ(::chmod(p.c_str(), 0604), 0);
    const auto exposed = loadPrivateFile(p, 4096);
    EXPECT_FALSE(exposed.ok);
    EXPECT_NE(exposed.error.find("readable by others"), std::string::npos) << exposed.error;
}

TEST(RandomKey, SixtyFourHexAndFresh) {
    const std::string a = makeRandomKey();
    EXPECT_EQ(a.size(), 64u);
    EXPECT_EQ(a.find_first_not_of("0123456789abcdef"), std::string::npos);
    EXPECT_NE(a, makeRandomKey());
}

}  // namespace
}  // namespace kestrel::rllc
