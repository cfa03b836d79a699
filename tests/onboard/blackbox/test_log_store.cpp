// The daemon's side of a log download: LogStore (list, byte ranges, SHA-256 of a prefix in bounded
// steps) and the LOG verb's replies — including the log being recorded, whose committed prefix is
// downloaded while the recorder goes on and must open as a log.
#include <openssl/sha.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <thread>

#include "blackbox_test_support.h"
#include "kestrel/blackbox/log_store.h"
#include "kestrel/blackbox/log_verbs.h"
#include "kestrel/blackbox/recorder.h"
#include "kestrel/protocol/blackbox/log_reader.h"
#include "kestrel/protocol/message.h"
#include "kestrel/protocol/stream_codec.h"

namespace bb = kestrel::protocol::blackbox;
using kestrel::blackbox::ActiveLog;
using kestrel::blackbox::handleLog;
using kestrel::blackbox::LogStore;
using kestrel::protocol::blackbox::test::TempDir;
using kestrel::rllc::Message;

namespace {

void writeFile(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

std::string randomBytes(std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::string s(n, '\0');
    for (auto& c : s)
        c = static_cast<char>(rng() & 0xff);
    return s;
}

std::string sha256Hex(std::string_view bytes) {
    unsigned char md[SHA256_DIGEST_LENGTH];
    SHA256(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), md);
    std::string out;
    const char* digits = "0123456789abcdef";
    for (unsigned char b : md) {
        out.push_back(digits[b >> 4]);
        out.push_back(digits[b & 15]);
    }
    return out;
}

// The words of an OK reply's detail ("get NAME 0 1024 size=1024 state=done" → 6 words).
std::vector<std::string> words(const Message& ok) {
    std::vector<std::string> out;
    std::istringstream in(ok.args.size() > 1 ? ok.args[1] : "");
    for (std::string w; in >> w;)
        out.push_back(w);
    return out;
}

bool waitUntil(const std::function<bool()>& done) {
    for (int i = 0; i < 400 && !done(); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    return done();
}

Message log(std::vector<std::string> args) {
    return Message{"LOG", std::move(args)};
}

// Downloads `name` through the LOG verb as a station would: get in 128 KiB steps from `from`,
// appending to `out`; returns the size the daemon reported last.
std::uint64_t download(LogStore& store, const std::string& name, std::string& out) {
    std::uint64_t size = 0;
    for (int guard = 0; guard < 100000; ++guard) {
        const auto r = handleLog(store, log({"get", name, std::to_string(out.size()), "131072"}));
        EXPECT_FALSE(r.empty());
        const Message& ok = r.back();
        EXPECT_EQ(ok.verb, "OK") << ok.args.at(0);
        if (ok.verb != "OK") return 0;
        for (std::size_t i = 0; i + 1 < r.size(); ++i) {
            EXPECT_EQ(r[i].verb, "LOGDATA");
            EXPECT_EQ(r[i].args[1], std::to_string(out.size()));  // consecutive
            const auto bytes = kestrel::rllc::base64Decode(r[i].args[2]);
            EXPECT_TRUE(bytes);
            if (bytes) out += *bytes;
        }
        const auto w = words(ok);  // get NAME OFFSET BYTES size=N state=S
        EXPECT_EQ(w.size(), 6u);
        if (w.size() != 6) return 0;
        size = std::stoull(w[4].substr(5));
        if (std::stoull(w[3]) == 0) break;  // nothing more now
    }
    return size;
}

std::string sumVerb(LogStore& store, const std::string& name, std::uint64_t length, int* calls) {
    for (*calls = 1; *calls < 1000; ++*calls) {
        const auto r = handleLog(store, log({"sum", name, "0", std::to_string(length)}));
        EXPECT_EQ(r.size(), 1u);
        EXPECT_EQ(r[0].verb, "OK");
        const std::string last = words(r[0]).back();
        if (last.rfind("sha256=", 0) == 0) return last.substr(7);
        EXPECT_EQ(last.rfind("pending=", 0), 0u) << last;
    }
    return {};
}

}  // namespace

TEST(BlackboxLogStore, ListsOnlyLogFilesSortedWithTheirSizes) {
    TempDir dir;
    writeFile(dir.file("kestrel-20261214-170512.kbb"), std::string(1024, 'a'));
    writeFile(dir.file("kestrel-20261214-170512.kbb-wal"), std::string(5000, 'b'));
    writeFile(dir.file("kestrel-20261213-090000-2.kbb"), std::string(10, 'c'));
    writeFile(dir.file("notes.txt"), "x");
    writeFile(dir.file("kestrel-20261214-170512.kbb-shm"), "scratch");
    LogStore store(dir.path(), nullptr);
    std::string error;
    const auto files = store.list(&error);
    ASSERT_TRUE(files) << error;
    ASSERT_EQ(files->size(), 3u);
    EXPECT_EQ((*files)[0].name, "kestrel-20261213-090000-2.kbb");
    EXPECT_EQ((*files)[1].name, "kestrel-20261214-170512.kbb");
    EXPECT_EQ((*files)[2].name, "kestrel-20261214-170512.kbb-wal");
    EXPECT_EQ((*files)[2].size, 5000u);
    EXPECT_FALSE((*files)[2].recording);
    const auto r = handleLog(store, log({"list"}));
    ASSERT_EQ(r.size(), 4u);
    EXPECT_EQ(kestrel::rllc::formatLine(r[0]), "LOGFILE kestrel-20261213-090000-2.kbb 10 done");
    EXPECT_EQ(kestrel::rllc::formatLine(r[3]), "OK LOG list 3");

    // Two logs started in the same second: NAME.kbb, then NAME-2.kbb, then NAME-10.kbb (by start
    // time, not by plain name order, which would put "-" before ".").
    writeFile(dir.file("kestrel-20261214-170512-2.kbb"), "d");
    writeFile(dir.file("kestrel-20261214-170512-10.kbb"), "e");
    writeFile(dir.file("kestrel-20261214-170512-2.kbb-wal"), "f");
    const auto same = store.list(&error);
    ASSERT_TRUE(same) << error;
    std::vector<std::string> names;
    for (const auto& f : *same)
        names.push_back(f.name);
    EXPECT_EQ(names, (std::vector<std::string>{
                         "kestrel-20261213-090000-2.kbb", "kestrel-20261214-170512.kbb",
                         "kestrel-20261214-170512.kbb-wal", "kestrel-20261214-170512-2.kbb",
                         "kestrel-20261214-170512-2.kbb-wal", "kestrel-20261214-170512-10.kbb"}));

    LogStore missing(dir.file("nope"), nullptr);
    EXPECT_FALSE(missing.list(&error));
    EXPECT_NE(error.find("cannot read the black-box folder"), std::string::npos) << error;
}

TEST(BlackboxLogStore, DownloadsInChunksResumesAndVerifiesBySha256) {
    TempDir dir;
    // Larger than one hashing step, not a multiple of a chunk or a LOGDATA line.
    const std::string content = randomBytes(LogStore::kHashStepBytes + 300001, 1);
    const std::string name = "kestrel-20261214-170512.kbb-wal";
    writeFile(dir.file(name), content);
    LogStore store(dir.path(), nullptr);

    std::string got = content.substr(0, 777777);  // an interrupted earlier download
    EXPECT_EQ(download(store, name, got), content.size());
    EXPECT_EQ(got, content);
    int calls = 0;
    EXPECT_EQ(sumVerb(store, name, content.size(), &calls), sha256Hex(content));
    EXPECT_EQ(calls, 2);  // bounded work per request: one 4 MiB step, then the rest
    // A prefix shorter than what was hashed starts again, and is right.
    EXPECT_EQ(sumVerb(store, name, 1000, &calls), sha256Hex(content.substr(0, 1000)));
    EXPECT_EQ(calls, 1);
    // Each LOGDATA line stays well inside the 4096-byte line limit.
    const auto r = handleLog(store, log({"get", name, "0", "131072"}));
    ASSERT_EQ(r.size(), 131072 / kestrel::blackbox::kLogDataBytesPerLine + 1);
    for (const auto& m : r)
        EXPECT_LT(kestrel::rllc::formatLine(m).size(), kestrel::rllc::kMaxLineBytes);
}

TEST(BlackboxLogStore, RefusesBadNamesRangesAndActions) {
    TempDir dir;
    const std::string name = "kestrel-20261214-170512.kbb";
    writeFile(dir.file(name), std::string(100, 'z'));
    writeFile(dir.file("secret"), "s");
    LogStore store(dir.path(), nullptr);
    auto first = [&](std::vector<std::string> args) {
        return kestrel::rllc::formatLine(handleLog(store, log(std::move(args))).front());
    };
    EXPECT_EQ(first({"get", "../secret", "0", "10"}).rfind("ERR range", 0), 0u);
    EXPECT_EQ(first({"get", "secret", "0", "10"}).rfind("ERR range", 0), 0u);
    EXPECT_EQ(first({"get", "kestrel-20990101-000000.kbb", "0", "10"}).rfind("ERR range no log", 0),
              0u);
    EXPECT_EQ(first({"get", name, "101", "10"}).rfind("ERR range offset 101 is beyond", 0), 0u);
    EXPECT_EQ(first({"get", name, "100", "10"}),
              "OK LOG get " + name + " 100 0 size=100 state=done");
    EXPECT_EQ(first({"get", name, "0", "131073"}).rfind("ERR range length", 0), 0u);
    EXPECT_EQ(first({"get", name, "-1", "10"}).rfind("ERR range", 0), 0u);
    EXPECT_EQ(first({"get", name, "1.5", "10"}).rfind("ERR range", 0), 0u);
    EXPECT_EQ(first({"get", name}).rfind("ERR syntax", 0), 0u);
    EXPECT_EQ(first({"sum", name, "5", "10"}).rfind("ERR range LOG sum hashes a prefix", 0), 0u);
    EXPECT_EQ(first({"sum", name, "0", "101"}).rfind("ERR range size 101 is beyond", 0), 0u);
    EXPECT_EQ(first({"delete", name}).rfind("ERR range unknown LOG action", 0), 0u);
    EXPECT_EQ(first({"list", "x"}).rfind("ERR syntax", 0), 0u);
    EXPECT_EQ(first({}), "ERR syntax LOG needs an action (list|get|sum)");
}

TEST(BlackboxLogStore, TheLogBeingRecordedDownloadsAsAVerifiedPrefixThatOpens) {
    TempDir dir;
    kestrel::onboard::SteadyClock clock;
    std::vector<std::string> errors;
    kestrel::blackbox::RecorderConfig config;
    config.directory = dir.file("logs");
    kestrel::blackbox::Recorder recorder(config, {"", 0, "test", "", 0, "", 0}, clock,
                                         [&](const std::string& e) { errors.push_back(e); });
    ASSERT_TRUE(recorder.recording());
    LogStore store(config.directory, [&] { return recorder.active(); });
    auto feed = [&](int n) {
        for (int i = 0; i < n; ++i)
            recorder.event("state", "step", std::to_string(i) + std::string(200, 'x'));
    };
    feed(300);
    // Wait (bounded) until something beyond the header is committed.
    const auto start_bytes = recorder.committedWalBytes();
    for (int i = 0; i < 200 && recorder.committedWalBytes() == start_bytes; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));

    const std::string main_name = std::filesystem::path(recorder.path()).filename().string();
    const std::string wal_name = main_name + "-wal";
    const auto files = store.list(nullptr);
    ASSERT_TRUE(files);
    ASSERT_EQ(files->size(), 2u);
    EXPECT_TRUE((*files)[1].recording);
    std::string main_bytes, wal_bytes;
    download(store, main_name, main_bytes);
    const std::uint64_t first_size = download(store, wal_name, wal_bytes);
    EXPECT_EQ(wal_bytes.size(), first_size);
    feed(300);  // the recording goes on while the station holds its first part
    int calls = 0;
    EXPECT_EQ(sumVerb(store, wal_name, wal_bytes.size(), &calls), sha256Hex(wal_bytes));

    // The prefix is a log: it opens and holds the first events.
    TempDir copy;
    writeFile(copy.file(main_name), main_bytes);
    writeFile(copy.file(wal_name), wal_bytes);
    std::string error;
    auto partial = bb::LogReader::open(copy.file(main_name), &error);
    ASSERT_TRUE(partial) << error;
    const auto first_events = partial->read<bb::EventRecord>();
    ASSERT_FALSE(first_events.empty());
    EXPECT_EQ(first_events[0].name, "step");

    // While it records, resuming from the held bytes extends the same prefix.
    ASSERT_TRUE(waitUntil([&] { return recorder.committedWalBytes() > first_size; }));
    const std::uint64_t later_size = download(store, wal_name, wal_bytes);
    EXPECT_GT(later_size, first_size);
    EXPECT_EQ(sumVerb(store, wal_name, wal_bytes.size(), &calls),
              sha256Hex(wal_bytes));  // the early prefix did not change underneath

    // After the recording ends the log is one file (BLACKBOX.md §1.3): the -wal is gone, and the
    // one file downloads verified and opens complete on its own.
    recorder.stop();
    ASSERT_TRUE(errors.empty()) << errors.front();
    const auto done = store.list(nullptr);
    ASSERT_TRUE(done);
    ASSERT_EQ(done->size(), 1u);
    EXPECT_EQ((*done)[0].name, main_name);
    EXPECT_FALSE((*done)[0].recording);
    const auto gone = handleLog(store, log({"get", wal_name, "0", "1024"}));
    ASSERT_EQ(gone.size(), 1u);
    EXPECT_EQ(gone[0].verb, "ERR");
    std::string whole;
    EXPECT_EQ(download(store, main_name, whole), (*done)[0].size);
    EXPECT_EQ(sumVerb(store, main_name, whole.size(), &calls), sha256Hex(whole));
    TempDir station;
    writeFile(station.file(main_name), whole);
    auto full = bb::LogReader::open(station.file(main_name), &error);
    ASSERT_TRUE(full) << error;
    EXPECT_TRUE(full->endedCleanly());
    EXPECT_EQ(full->read<bb::EventRecord>().size(), 600u);
}

namespace {

// The LOGFILE lines of `LOG list` (formatted), and the key=value facts of the one for `file`.
std::vector<std::string> listLines(LogStore& store) {
    std::vector<std::string> out;
    for (const auto& m : handleLog(store, log({"list"})))
        out.push_back(kestrel::rllc::formatLine(m));
    return out;
}

std::string lineOf(const std::vector<std::string>& lines, const std::string& file) {
    for (const auto& l : lines)
        if (l.rfind("LOGFILE " + file + " ", 0) == 0) return l;
    return {};
}

// "LOGFILE NAME SIZE STATE k=v..." → NAME STATE and the facts, size left out (it grows).
std::string withoutSize(const std::string& line) {
    std::istringstream in(line);
    std::string verb, name, size, rest;
    in >> verb >> name >> size;
    std::getline(in, rest);
    return verb + " " + name + rest;
}

}  // namespace

// LOGFILE's facts (RLLC.md §5.8) are the recorder's: a ground log (max_ground_s without a
// take-off), a flight's log (its take-off time and time in flight; one file once done), the log
// being recorded (in flight, then on the ground after the cut), and a log of an earlier run that
// the recorder did not write — listed without facts, exactly as before.
TEST(BlackboxLogStore, LogFileSaysWhichLogsHoldAFlightFromTheRecordersOwnAccount) {
    TempDir dir;
    kestrel::onboard::SimClock clock(0.0);
    kestrel::blackbox::RecorderConfig config;
    config.directory = dir.file("logs");
    config.segmenter.max_ground_s = 1.0;
    config.segmenter.post_landing_s = 0.5;
    std::filesystem::create_directories(config.directory);
    const std::string earlier = "kestrel-20200101-000000.kbb";  // another run's log
    writeFile(config.directory + "/" + earlier, std::string(1024, 'a'));
    kestrel::blackbox::Recorder rec(config, {}, clock, nullptr);
    LogStore store(config.directory, [&] { return rec.active(); });
    std::vector<std::string> names;  // this run's main files, in order
    auto step = [&](int k, bool in_flight) {
        const double t = 0.01 * k;
        clock.set(t);
        rec.observe(t, in_flight);
        rec.record(kestrel::sensors::ImuSample{t, 0, 0, 0, 0, 0, 9.81, 0, 0, 0});
    };
    auto current = [&] { return std::filesystem::path(rec.path()).filename().string(); };
    names.push_back(current());
    for (int k = 0; k <= 100; ++k)  // 1 s on the ground: a ground log, cut at t = 1.0
        step(k, false);
    ASSERT_TRUE(waitUntil([&] { return current() != names[0]; }));
    names.push_back(current());
    for (int k = 101; k < 200; ++k)  // take-off at t = 1.5 (0.5 s into log 2)
        step(k, k >= 150);
    auto start = [&](std::size_t i) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.3f", rec.active()->logs.at(i).start_unix);
        return std::string(buf);
    };
    // In flight: the log being recorded already holds a flight.
    EXPECT_EQ(withoutSize(lineOf(listLines(store), names[1])),
              "LOGFILE " + names[1] + " recording index=2 start_unix=" + start(1) +
                  " duration_s=1.0 flight=yes takeoffs=1 takeoff_t=0.5 airborne_s=0.5 "
                  "in_flight=yes");
    for (int k = 200; k <= 380; ++k)  // lands at t = 3.0; log 2 closes at 3.5; 0.3 s of log 3
        step(k, k < 300);
    ASSERT_TRUE(waitUntil([&] { return current() != names[1]; }));
    names.push_back(current());
    // Logs 1 and 2 are done and one file each (BLACKBOX.md §1.3); log 3 is recorded, two files.
    ASSERT_TRUE(waitUntil([&] { return listLines(store).size() == 6u; }));

    const auto lines = listLines(store);
    ASSERT_EQ(lines.size(), 6u);  // the earlier log's main file, 1 + 1 + 2 files, OK
    EXPECT_EQ(lines.front(), "LOGFILE " + earlier + " 1024 done");  // no facts: not this run's
    EXPECT_EQ(lines.back(), "OK LOG list 5");
    const auto facts = rec.active()->logs;
    ASSERT_EQ(facts.size(), 3u);
    const std::string ground = " done index=1 start_unix=" + start(0) +
                               " duration_s=1.0 flight=no takeoffs=0 airborne_s=0.0";
    const std::string flight = " done index=2 start_unix=" + start(1) +
                               " duration_s=2.5 flight=yes takeoffs=1 takeoff_t=0.5 airborne_s=1.5";
    const std::string recording =
        " recording index=3 start_unix=" + start(2) +
        " duration_s=0.3 flight=no takeoffs=0 airborne_s=0.0 in_flight=no";
    EXPECT_EQ(withoutSize(lineOf(lines, names[0])), "LOGFILE " + names[0] + ground);
    EXPECT_EQ(withoutSize(lineOf(lines, names[1])), "LOGFILE " + names[1] + flight);
    for (const std::string& suffix : {std::string(), std::string("-wal")})
        EXPECT_EQ(withoutSize(lineOf(lines, names[2] + suffix)),
                  "LOGFILE " + names[2] + suffix + recording);
    // Every line parses against the verb table, old three-field lines included.
    for (const auto& l : lines)
        EXPECT_TRUE(kestrel::rllc::parseLine(l).ok()) << l;

    // True to the logs themselves: the flight's log header and its take-off event say the same.
    rec.stop();
    std::string error;
    auto flown = bb::LogReader::open(config.directory + "/" + names[1], &error);
    ASSERT_TRUE(flown) << error;
    EXPECT_EQ(flown->header().log_index, 2);
    EXPECT_DOUBLE_EQ(flown->header().start_unix, facts[1].start_unix);
    int takeoffs = 0;
    for (const auto& e : flown->read<bb::EventRecord>())
        if (e.kind == "flight" && e.name == "takeoff") {
            ++takeoffs;
            EXPECT_NEAR(e.t, 0.5, 1e-9);
        }
    EXPECT_EQ(takeoffs, 1);
    ASSERT_TRUE(flown->endTime());
    EXPECT_NEAR(*flown->endTime(), 2.5, 1e-9);
    auto idle = bb::LogReader::open(config.directory + "/" + names[0], &error);
    ASSERT_TRUE(idle) << error;
    for (const auto& e : idle->read<bb::EventRecord>())
        EXPECT_FALSE(e.kind == "flight" && e.name == "takeoff");
    // After stop() nothing is recording; the facts stay (the station can still choose).
    const auto after = rec.active();
    ASSERT_TRUE(after);
    EXPECT_TRUE(after->path.empty());
    EXPECT_EQ(after->logs.size(), 3u);
    EXPECT_EQ(withoutSize(lineOf(listLines(store), names[1])), "LOGFILE " + names[1] + flight);
}
