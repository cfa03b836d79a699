// kestrel-tool decode: one line per message or sample, the summary says what was damaged, and
// files and usage that cannot be decoded are refused with a precise message.
#include "decode_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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

TEST(DecodeCommand, RefusesWhatItCannotDecode) {
    testing::TempDir dir("kestrel-decode");
    EXPECT_EQ(decode({}).rc, 2);
    EXPECT_EQ(decode({"sicp2", "f"}).rc, 2);
    EXPECT_EQ(decode({"xbus", "f", "--frobnicate"}).rc, 2);
    EXPECT_EQ(decode({"srf02", "f", "--unit", "furlong"}).rc, 2);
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
