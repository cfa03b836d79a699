// kestrel-tool decode: one line per message or sample, the summary says what was damaged, and
// files and usage that cannot be decoded are refused with a precise message.
#include "decode_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "kestrel/drivers/mavlink/messages.h"
#include "kestrel/drivers/mavlink/signing.h"
#include "kestrel/drivers/scip2/info.h"
#include "kestrel/drivers/scip2/responder.h"
#include "kestrel/drivers/scip2/scan.h"
#include "kestrel/drivers/xbus/encoder.h"
#include "kestrel/drivers/xbus/message.h"
#include "kestrel/protocol/blackbox/log_writer.h"
#include "temp_dir.h"

namespace kestrel::tool {
namespace {

struct Decoded {
    int rc = 0;
    std::string out, err;
};

Decoded decode(const std::vector<std::string>& args) {
    std::ostringstream out, err;
    Decoded r;
    r.rc = runDecode(args, out, err);
    r.out = out.str();
    r.err = err.str();
    return r;
}

std::string write(const testing::TempDir& dir, const std::string& name,
                  const std::vector<std::uint8_t>& bytes) {
    const std::string path = dir.file(name);
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<long>(bytes.size()));
    return path;
}

int lines(const std::string& s) {
    return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

TEST(DecodeCommand, XbusFramesAmongGarbageAreDecodedAndTheDamageCounted) {
    testing::TempDir dir("kestrel-decode");
    namespace xb = drivers::xbus;
    std::vector<std::uint8_t> bytes{0x01, 0x02, 0x03};  // garbage before the first frame
    const auto ack = xb::encode(xb::mid::kGoToConfig + 1);
    bytes.insert(bytes.end(), ack.begin(), ack.end());
    auto bad = xb::encodeReqDid();
    bad.back() ^= 0xFF;  // a checksum failure
    bytes.insert(bytes.end(), bad.begin(), bad.end());
    const std::vector<std::uint8_t> error_payload{33};
    const auto error = xb::encode(xb::mid::kError, error_payload);
    bytes.insert(bytes.end(), error.begin(), error.end());
    const Decoded r = decode({"xbus", write(dir, "x.bin", bytes), "--json"});
    EXPECT_EQ(r.rc, 0) << r.err;
    EXPECT_EQ(lines(r.out), 2) << r.out;
    EXPECT_NE(r.out.find("\"message\":\"GoToConfigAck\""), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"error\":\"InvalidParameter\""), std::string::npos) << r.out;
    EXPECT_NE(r.err.find("2 messages, 1 checksum failures"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("bytes skipped"), std::string::npos) << r.err;
}

TEST(DecodeCommand, TheRealMtiCaptureDecodesWhole) {
    const std::filesystem::path capture =
        std::filesystem::path(KESTREL_SHARED_DIR) / "data/devices/xsens-mti-g-710/output.bin";
    if (!std::filesystem::exists(capture)) GTEST_SKIP() << "no " << capture;
    const Decoded r = decode({"xbus", capture.string()});
    EXPECT_EQ(r.rc, 0);
    EXPECT_EQ(lines(r.out), 100);
    EXPECT_NE(r.out.find("message=MTData2"), std::string::npos);
    EXPECT_NE(r.out.find("packet_counter=43398"), std::string::npos);
    EXPECT_NE(r.err.find("100 messages, 0 checksum failures, 0 bytes skipped"), std::string::npos)
        << r.err;
}

TEST(DecodeCommand, Scip2ScansTakeTheirBearingsFromThePpReplyAndBadLinesAreRejected) {
    testing::TempDir dir("kestrel-decode");
    namespace sc = drivers::scip2;
    sc::ScanGeometry g;  // the UTM-30LX's PP reply
    g.model = "UTM-30LX";
    g.dmin_mm = 23;
    g.dmax_mm = 60000;
    g.ares = 1440;
    g.amin = 0;
    g.amax = 1080;
    g.afrt = 540;
    g.scan_rpm = 2400;
    sc::Scan scan;
    scan.command = "MD";
    scan.start_step = 0;
    scan.end_step = 1080;
    scan.cluster_count = 1;
    scan.remaining_scans = 0;
    scan.timestamp_ms = 1234;
    scan.range_mm.assign(1081, 2500);
    scan.range_mm[10] = 0;  // an error code: no return
    const std::string before_pp = sc::encodeScanReply(scan);
    std::string bad = sc::encodeScanReply(scan);
    bad[bad.find('\n', bad.find('\n') + 1) + 5] ^= 0x01;  // one data byte flipped
    const std::string text =
        before_pp + sc::encodeParametersReply(g) + sc::encodeScanReply(scan) + bad;
    const Decoded r =
        decode({"scip2", write(dir, "l.bin", std::vector<std::uint8_t>(text.begin(), text.end())),
                "--json"});
    EXPECT_EQ(r.rc, 0) << r.err;
    EXPECT_EQ(lines(r.out), 4) << r.out;
    EXPECT_NE(r.out.find("\"bearing\":\"unknown: no PP reply before this scan\""),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("\"model\":\"UTM-30LX\""), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"valid\":1080,\"range_m\":[2.5,2.5],\"first_bearing_deg\":-135.0"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.err.find("3 replies (2 scans), 1 rejected (1 checksum failures"), std::string::npos)
        << r.err;
}

TEST(DecodeCommand, Srf02RepliesAreRangesOrNoLock) {
    testing::TempDir dir("kestrel-decode");
    const Decoded r =
        decode({"srf02", write(dir, "s.bin", {0x00, 0x96, 0x00, 0x00, 0x02, 0x58, 0x07})});
    EXPECT_EQ(r.rc, 0) << r.err;
    EXPECT_NE(r.out.find("index=0 raw=150 range_m=1.5 lock=true"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("index=1 raw=0 range_m=null lock=false"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("index=2 raw=600 range_m=6"), std::string::npos) << r.out;
    EXPECT_NE(r.err.find("3 replies, 2 with lock, 1 without, 1 byte left over"), std::string::npos)
        << r.err;
    const Decoded inches = decode({"srf02", write(dir, "i.bin", {0x00, 0x64}), "--unit", "in"});
    EXPECT_NE(inches.out.find("range_m=2.54"), std::string::npos) << inches.out;
}

namespace {

// One .tlog record: the 8-byte big-endian UNIX time stamp in microseconds, then the frame.
void tlogRecord(std::vector<std::uint8_t>& out, std::uint64_t time_us,
                const std::vector<std::uint8_t>& frame) {
    for (int i = 7; i >= 0; --i)
        out.push_back(static_cast<std::uint8_t>(time_us >> (8 * i)));
    out.insert(out.end(), frame.begin(), frame.end());
}

template <class M>
std::vector<std::uint8_t> mavFrame(const M& m, std::uint8_t seq,
                                   const drivers::mavlink::SignParams* sign = nullptr) {
    return drivers::mavlink::encodeV2({.seq = seq, .sysid = 1, .compid = 1}, M::kId,
                                      drivers::mavlink::pack(m), M::kCrcExtra, sign);
}

}  // namespace

TEST(DecodeCommand, MavlinkTlogFramesByNameUnknownIdsByNumberDamageCounted) {
    testing::TempDir dir("kestrel-decode");
    namespace ml = drivers::mavlink;
    std::vector<std::uint8_t> log;
    tlogRecord(log, 1700000000000000ull,
               mavFrame(ml::Heartbeat{.type = 2, .autopilot = 12, .system_status = 4}, 0));
    ml::Attitude a;
    a.time_boot_ms = 5000;
    a.roll = 0.1f;  // printed as 0.1, the shortest decimal of the float
    a.yaw = std::numeric_limits<float>::quiet_NaN();  // printed as null
    tlogRecord(log, 1700000000010000ull, mavFrame(a, 1));
    auto bad = mavFrame(ml::Heartbeat{.type = 2}, 2);
    bad[12] ^= 0xFF;  // a payload byte: the checksum fails
    tlogRecord(log, 1700000000020000ull, bad);
    const std::vector<std::uint8_t> unknown_payload{0xAB, 0xCD};
    tlogRecord(log, 1700000000030000ull,
               ml::encodeV2({.seq = 3, .sysid = 1, .compid = 1}, 24, unknown_payload, 0));
    ml::StatusText t;
    t.severity = 4;
    t.setText("Low battery");
    tlogRecord(log, 1700000000040000ull, mavFrame(t, 4));
    log.insert(log.end(), {0x00, 0x01, 0x02});  // an unfinished record
    const std::string path = write(dir, "flight.tlog", log);

    const Decoded r = decode({"mavlink", path, "--json"});
    EXPECT_EQ(r.rc, 0) << r.err;
    EXPECT_EQ(lines(r.out), 4) << r.out;
    EXPECT_NE(r.out.find("{\"index\":0,\"time_us\":1700000000000000,\"v\":2,\"seq\":0,\"sys\":1,"
                         "\"comp\":1,\"msgid\":0,\"message\":\"HEARTBEAT\",\"type\":2,"
                         "\"autopilot\":12,\"base_mode\":0,\"custom_mode\":0,\"system_status\":4,"
                         "\"mavlink_version\":3}"),
              std::string::npos)
        << r.out;
    EXPECT_NE(
        r.out.find("\"message\":\"ATTITUDE\",\"time_boot_ms\":5000,\"roll\":0.1,\"pitch\":0.0,"
                   "\"yaw\":null"),
        std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("\"msgid\":24,\"message\":\"unknown\",\"checksum\":\"unchecked (no "
                         "CRC_EXTRA for this id)\",\"payload\":\"abcd\""),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("\"severity\":4,\"text\":\"Low battery\""), std::string::npos) << r.out;
    EXPECT_NE(r.err.find("mavlink: 4 frames (0 MAVLink 1), 1 CRC failures, 1 of unknown ids "
                         "(checksum not checkable)"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("5 tlog records, 0 bytes between records, 3 bytes of an unfinished "
                         "record at the end"),
              std::string::npos)
        << r.err;

    // The text form: key=value, arrays comma-separated.
    const Decoded text = decode({"mavlink", path});
    EXPECT_NE(text.out.find("message=HEARTBEAT type=2 autopilot=12"), std::string::npos)
        << text.out;
}

// A flight controller's text is bytes, not necessarily UTF-8: the line is still written, as
// valid JSON (the bad byte replaced), instead of the tool stopping on nlohmann's exception.
TEST(DecodeCommand, MavlinkTextThatIsNotUtf8StillGivesValidJson) {
    testing::TempDir dir("kestrel-decode");
    namespace ml = drivers::mavlink;
    std::vector<std::uint8_t> log;
    ml::StatusText t;
    t.severity = 4;
    t.setText("bad \xff byte");
    tlogRecord(log, 1700000000040000ull, mavFrame(t, 0));
    const Decoded r = decode({"mavlink", write(dir, "text.tlog", log), "--json"});
    EXPECT_EQ(r.rc, 0) << r.err;
    ASSERT_EQ(lines(r.out), 1) << r.out;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("text"), "bad \xef\xbf\xbd byte") << r.out;  // U+FFFD
}

TEST(DecodeCommand, MavlinkRawCaptureAndSignaturesAgainstAKeyFile) {
    testing::TempDir dir("kestrel-decode");
    namespace ml = drivers::mavlink;
    ml::SigningKey key;
    key.secret.fill(0x42);
    const ml::SignParams sign{&key, 1, 5000};
    ml::CommandAck ack;
    ack.command = 400;
    std::vector<std::uint8_t> capture{0x55, 0x55};  // line noise before the first frame
    const auto signed_frame = mavFrame(ack, 0, &sign);
    capture.insert(capture.end(), signed_frame.begin(), signed_frame.end());
    capture.insert(capture.end(), signed_frame.begin(), signed_frame.end());  // a replay
    const auto plain = mavFrame(ml::Heartbeat{}, 1);
    capture.insert(capture.end(), plain.begin(), plain.end());
    const std::string path = write(dir, "link.bin", capture);
    const std::string key_path =
        write(dir, "link.key", std::vector<std::uint8_t>(key.secret.begin(), key.secret.end()));

    const Decoded r = decode({"mavlink", path, "--raw", "--key", key_path, "--json"});
    EXPECT_EQ(r.rc, 0) << r.err;
    EXPECT_EQ(lines(r.out), 3) << r.out;
    EXPECT_NE(r.out.find("\"link\":1,\"sign_ts\":5000,\"signature\":\"ok\",\"message\":"
                         "\"COMMAND_ACK\",\"command\":400"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("\"signature\":\"timestamp 5000 not after 5000 already accepted from "
                         "system 1 component 1 link 1 (replayed or reordered)\""),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.err.find("3 frames (0 MAVLink 1), 0 CRC failures"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("2 bytes skipped, 0 bytes of an unfinished frame at the end, "
                         "signatures: 1 ok, 1 refused, 1 unsigned"),
              std::string::npos)
        << r.err;

    // Read as a .tlog, the same bytes have no time stamps: nothing lines up.
    const Decoded as_tlog = decode({"mavlink", path});
    EXPECT_EQ(as_tlog.rc, 0);
    EXPECT_NE(as_tlog.err.find("bytes between records"), std::string::npos) << as_tlog.err;

    const Decoded bad_key =
        decode({"mavlink", path, "--raw", "--key", write(dir, "short.key", {1, 2, 3})});
    EXPECT_EQ(bad_key.rc, 1);
    EXPECT_NE(bad_key.err.find("signing key: expected 32 raw bytes or 64 hexadecimal digits, "
                               "found 3 bytes"),
              std::string::npos)
        << bad_key.err;
    EXPECT_EQ(decode({"xbus", path, "--raw"}).rc, 2);
}

TEST(DecodeCommand, RefusesWhatItCannotDecode) {
    testing::TempDir dir("kestrel-decode");
    EXPECT_EQ(decode({}).rc, 2);
    EXPECT_EQ(decode({"sicp2", "f"}).rc, 2);
    EXPECT_EQ(decode({"xbus", "f", "--frobnicate"}).rc, 2);
    EXPECT_EQ(decode({"srf02", "f", "--unit", "furlong"}).rc, 2);
    // The command line is CLI11's (command_line.h): the first line names what was refused.
    auto first_line = [](const Decoded& d) { return d.err.substr(0, d.err.find('\n')); };
    EXPECT_EQ(first_line(decode({})), "kestrel-tool decode: FORMAT is required");
    EXPECT_EQ(first_line(decode({"sicp2", "f"})),
              "kestrel-tool decode: FORMAT: sicp2 not in {xbus,scip2,srf02,mavlink}");
    EXPECT_EQ(first_line(decode({"srf02", "f", "--unit", "furlong"})),
              "kestrel-tool decode: --unit: furlong not in {cm,in}");
    EXPECT_EQ(first_line(decode({"xbus", "f", "--jsno"})),
              "kestrel-tool decode: unknown option '--jsno': did you mean --json? (see --help)");
    EXPECT_NE(decodeUsage().find("--device lidar|imu|sonar"), std::string::npos) << decodeUsage();
    const Decoded missing = decode({"xbus", dir.file("nothing.bin")});
    EXPECT_EQ(missing.rc, 1);
    EXPECT_NE(missing.err.find("cannot open"), std::string::npos);
    const Decoded folder = decode({"xbus", dir.path().string()});
    EXPECT_EQ(folder.rc, 1);
    EXPECT_NE(folder.err.find("is a folder"), std::string::npos);
}

// A black-box log recorded with --record-raw: the device's received chunks, in recording order,
// decode exactly like the same bytes in a capture file; the sent chunks and the other devices'
// bytes are not part of it. A log without raw bytes, or without the device's, is said.
TEST(DecodeCommand, ALogsRawBytesDecodeLikeTheCaptureOfTheSameBytes) {
    testing::TempDir dir("kestrel-decode");
    namespace bb = protocol::blackbox;
    const std::vector<std::uint8_t> a{0x00, 0x96, 0x00}, b{0x00, 0x02, 0x58};  // a split reply
    bb::FlightHeader header;
    header.raw_devices = "sonar=srf02 imu=xbus";
    std::string error;
    auto w = bb::LogWriter::create(dir.file("raw.kbb"), header, {}, &error);
    ASSERT_TRUE(w) << error;
    ASSERT_TRUE(w->append(bb::RawRecord{0.1, "sonar", "tx", {0x00, 0x54}}));
    ASSERT_TRUE(w->append(bb::RawRecord{0.2, "sonar", "rx", a}));
    ASSERT_TRUE(w->append(bb::RawRecord{0.2, "imu", "rx", {0xFA, 0xFF}}));
    ASSERT_TRUE(w->append(bb::RawRecord{0.3, "sonar", "rx", b}));
    ASSERT_TRUE(w->close(0.4));
    std::vector<std::uint8_t> both = a;
    both.insert(both.end(), b.begin(), b.end());
    const Decoded capture = decode({"srf02", write(dir, "s.bin", both)});
    const Decoded log = decode({"srf02", dir.file("raw.kbb")});
    EXPECT_EQ(log.rc, 0) << log.err;
    EXPECT_EQ(log.out, capture.out);
    EXPECT_EQ(log.err, capture.err);
    EXPECT_NE(log.out.find("index=2 raw=600"), std::string::npos) << log.out;
    EXPECT_EQ(decode({"srf02", dir.file("raw.kbb"), "--device", "sonar"}).out, capture.out);
    const Decoded none = decode({"scip2", dir.file("raw.kbb")});
    EXPECT_EQ(none.rc, 1);
    EXPECT_NE(none.err.find("holds no bytes received from the lidar (raw devices recorded: "
                            "sonar=srf02 imu=xbus)"),
              std::string::npos)
        << none.err;
    EXPECT_EQ(decode({"srf02", dir.file("raw.kbb"), "--device", "radar"}).rc, 2);
    EXPECT_EQ(decode({"srf02", dir.file("s.bin"), "--device", "sonar"}).rc, 2);
    // A log recorded without --record-raw.
    auto plain = bb::LogWriter::create(dir.file("plain.kbb"), bb::FlightHeader{}, {}, &error);
    ASSERT_TRUE(plain) << error;
    ASSERT_TRUE(plain->close(0));
    const Decoded off = decode({"xbus", dir.file("plain.kbb")});
    EXPECT_EQ(off.rc, 1);
    EXPECT_NE(off.err.find("not recorded with kestrel-onboard --record-raw"), std::string::npos)
        << off.err;
}

}  // namespace
}  // namespace kestrel::tool
