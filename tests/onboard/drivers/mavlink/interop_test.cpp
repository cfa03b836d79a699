// Kestrel's MAVLink codec against node-mavlink (npm), an independent implementation whose
// message classes are generated from the same XML definitions: CRC_EXTRA and payload lengths,
// frames Kestrel writes decoded there (signature included), frames written there decoded here.
// Optional: skipped, with the reason, when node or npm is absent or node-mavlink cannot be
// installed (no registry); installed once into the build folder.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "kestrel/drivers/mavlink/messages.h"
#include "kestrel/drivers/mavlink/signing.h"
#include "kestrel/drivers/mavlink/stream_decoder.h"

namespace km = kestrel::drivers::mavlink;
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

const fs::path kDir = KESTREL_INTEROP_DIR;  // npm prefix: .cache/test-peers
const char* const kVersion = "node-mavlink@2.3.0";

struct Run {
    int rc = -1;
    std::string out;
};

Run run(const std::string& command) {
    Run r;
    FILE* p = popen(command.c_str(), "r");
    if (!p) return r;
    char buf[4096];
    std::size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0)
        r.out.append(buf, n);
    r.rc = pclose(p);
    return r;
}

// Empty when node-mavlink can be run; otherwise why not. The test never installs anything:
// `./kestrel setup` (and `./kestrel test`) put node-mavlink into .cache/test-peers.
std::string prepare() {
    if (run("command -v node >/dev/null 2>&1").rc != 0)
        return "node not found: the node-mavlink interop check is skipped";
    const fs::path package = kDir / "node_modules/node-mavlink/package.json";
    if (!fs::exists(package)) {
        return std::string(kVersion) + " is not installed in " + kDir.string() +
               " (./kestrel setup installs it): the interop check is skipped";
    }
    return {};
}

std::vector<json> node(const std::string& args) {
    const Run r = run("NODE_PATH='" + (kDir / "node_modules").string() + "' node '" +
                      KESTREL_INTEROP_SCRIPT + "' " + args + " 2>&1");
    EXPECT_EQ(r.rc, 0) << r.out;
    std::vector<json> lines;
    std::istringstream in(r.out);
    for (std::string line; std::getline(in, line);)
        if (!line.empty()) lines.push_back(json::parse(line));
    return lines;
}

std::string keyHex(const km::SigningKey& k) {
    std::string s;
    for (std::uint8_t b : k.secret) {
        s += "0123456789abcdef"[b >> 4];
        s += "0123456789abcdef"[b & 15];
    }
    return s;
}

class MavlinkInterop : public testing::Test {
  protected:
    void SetUp() override {
        const std::string why = prepare();
        if (!why.empty()) GTEST_SKIP() << why;
        key_.secret.fill(0x42);
    }
    km::SigningKey key_;
};

}  // namespace

TEST_F(MavlinkInterop, CrcExtraAndLengthsAgree) {
    std::string ids;
    for (const auto& m : km::knownMessages())
        ids += " " + std::to_string(m.id);
    const auto lines = node("magic" + ids);
    ASSERT_EQ(lines.size(), km::knownMessages().size());
    for (const json& j : lines) {
        const km::MessageInfo* info = km::messageInfo(j["id"].get<std::uint32_t>());
        ASSERT_NE(info, nullptr);
        ASSERT_FALSE(j.contains("missing")) << info->name;
        EXPECT_EQ(j["name"].get<std::string>(), info->name);
        EXPECT_EQ(j["magic"].get<int>(), info->crc_extra) << info->name;
        // node-mavlink 2.3.0 knows ODOMETRY's later `quality` extension (one byte more); any
        // other difference is a field list that disagrees.
        EXPECT_EQ(j["length"].get<std::size_t>(), info->max_length + (info->id == 331 ? 1 : 0))
            << info->name;
    }
}

TEST_F(MavlinkInterop, NodeMavlinkDecodesWhatKestrelWrites) {
    std::vector<std::uint8_t> bytes;
    const auto add = [&](const auto& m, std::uint8_t seq, const km::SignParams* sign = nullptr) {
        using M = std::decay_t<decltype(m)>;
        const auto f = km::encodeV2({.seq = seq, .sysid = 1, .compid = 1}, M::kId, km::pack(m),
                                    M::kCrcExtra, sign);
        bytes.insert(bytes.end(), f.begin(), f.end());
    };
    add(km::Heartbeat{.type = 2, .autopilot = 12, .custom_mode = 0x30000, .system_status = 4}, 0);
    km::SetAttitudeTarget sat;
    sat.time_boot_ms = 1234;
    sat.type_mask = 7;
    sat.q = {0.5f, 0.5f, -0.5f, 0.5f};
    sat.thrust = 0.375f;
    add(sat, 1);
    km::Odometry o;
    o.time_usec = 9000000000ull;  // past 2^32: a 64-bit field
    o.frame_id = 1;
    o.x = 1.5f;
    o.q = {1, 0, 0, 0};
    o.pose_covariance[20] = 0.125f;
    o.estimator_type = 6;
    add(o, 2);
    km::StatusText t;
    t.severity = 3;
    t.setText("Kestrel: link up");
    add(t, 3);
    km::VisionPositionEstimate v;
    v.usec = 77;
    v.z = -1.25f;
    v.reset_counter = 2;
    const km::SignParams sign{&key_, 2, km::signingTimestampFromUnixMicros(1767225600000000ull)};
    add(v, 4, &sign);
    const fs::path file = kDir / "kestrel_frames.bin";
    std::ofstream(file, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<long>(bytes.size()));

    const auto lines = node("decode '" + file.string() + "' " + keyHex(key_));
    ASSERT_EQ(lines.size(), 6u);
    EXPECT_EQ(lines[5]["crcErrors"], 0);
    EXPECT_EQ(lines[0]["fields"]["customMode"], 0x30000);
    EXPECT_EQ(lines[0]["fields"]["autopilot"], 12);
    EXPECT_EQ(lines[1]["fields"]["timeBootMs"], 1234);
    EXPECT_EQ(lines[1]["fields"]["q"], json::parse("[0.5,0.5,-0.5,0.5]"));
    EXPECT_EQ(lines[1]["fields"]["thrust"], 0.375);
    EXPECT_EQ(lines[2]["fields"]["timeUsec"], "9000000000");
    EXPECT_EQ(lines[2]["fields"]["x"], 1.5);
    EXPECT_EQ(lines[2]["fields"]["poseCovariance"][20], 0.125);
    EXPECT_EQ(lines[2]["fields"]["estimatorType"], 6);
    EXPECT_EQ(lines[3]["fields"]["text"], "Kestrel: link up");
    EXPECT_EQ(lines[4]["msgid"], 102);
    EXPECT_EQ(lines[4]["signed"], true);
    EXPECT_EQ(lines[4]["signatureOk"], true);
    EXPECT_EQ(lines[4]["fields"]["z"], -1.25);
    EXPECT_EQ(lines[4]["fields"]["resetCounter"], 2);
}

TEST_F(MavlinkInterop, KestrelDecodesWhatNodeMavlinkWrites) {
    const fs::path file = kDir / "node_frames.bin";
    node("encode '" + file.string() + "' " + keyHex(key_));
    std::ifstream in(file, std::ios::binary);
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                          std::istreambuf_iterator<char>());
    km::StreamDecoder d;
    const auto frames = d.feed(bytes);
    ASSERT_EQ(frames.size(), 5u);
    EXPECT_EQ(d.stats().crc_failures, 0u);
    EXPECT_EQ(d.stats().skipped_bytes, 0u);
    for (const auto& f : frames) {
        EXPECT_TRUE(f.checksum_verified);
        EXPECT_EQ(f.sysid, 7);
        EXPECT_EQ(f.compid, 191);
    }
    const auto hb = km::unpack<km::Heartbeat>(frames[0].payload);
    EXPECT_EQ(hb.type, 18);
    EXPECT_EQ(hb.custom_mode, 123456u);
    const auto sat = km::unpack<km::SetAttitudeTarget>(frames[1].payload);
    EXPECT_EQ(sat.time_boot_ms, 4242u);
    EXPECT_EQ(sat.type_mask, 7);
    EXPECT_EQ(sat.q[0], 1.0f);
    EXPECT_EQ(sat.thrust, 0.625f);
    const auto cmd = km::unpack<km::CommandLong>(frames[2].payload);
    EXPECT_EQ(cmd.command, 400);
    EXPECT_EQ(cmd.param1, 1.0f);
    EXPECT_EQ(km::unpack<km::StatusText>(frames[3].payload).textString(),
              "interop from node-mavlink");
    // The signed ATTITUDE: node-mavlink's signature verifies with our verifier, and its
    // timestamp for 2026-01-01 00:00:00 UTC is ours for the same instant (same 2015 epoch).
    ASSERT_TRUE(frames[4].signature.has_value());
    EXPECT_EQ(frames[4].signature->link_id, 2);
    EXPECT_EQ(frames[4].signature->timestamp,
              km::signingTimestampFromUnixMicros(1767225600000000ull));
    km::SignatureVerifier verifier(key_);
    const auto check = verifier.check(frames[4]);
    EXPECT_TRUE(check.ok()) << check.reason;
    const auto att = km::unpack<km::Attitude>(frames[4].payload);
    EXPECT_EQ(att.pitch, -0.5f);
}
