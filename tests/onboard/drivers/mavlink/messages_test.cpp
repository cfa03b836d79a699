// Wire order (largest element type first, extensions last in XML order), byte-exact packing of a
// few messages, and a round trip of every known message with every field set.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "kestrel/drivers/mavlink/messages.h"

namespace km = kestrel::drivers::mavlink;

namespace {

std::vector<std::string_view> names(const std::vector<km::FieldInfo>& fields) {
    std::vector<std::string_view> out;
    for (const auto& f : fields)
        out.push_back(f.name);
    return out;
}

// Sets every field to a distinct non-zero value derived from a running counter.
struct Filler {
    int n = 1;
    template <class T>
    void set(T& v) {
        if constexpr (std::is_floating_point_v<T>) {
            v = static_cast<T>(n++) + static_cast<T>(0.25);
        } else if constexpr (std::is_same_v<T, char>) {
            v = static_cast<char>('A' + (n++ % 26));
        } else {
            v = static_cast<T>(n++ * 37 + 1);
            if (v == 0) v = 1;
        }
    }
    template <class T>
    void operator()(std::string_view, T& v) {
        if constexpr (requires { v.size(); }) {
            for (auto& e : v)
                set(e);
        } else {
            set(v);
        }
    }
    void extensions() {}
};

// Each field's address, size and name, in XML order.
struct Collect {
    std::vector<const void*> ptrs;
    std::vector<std::size_t> sizes;
    std::vector<std::string_view> names;
    template <class T>
    void operator()(std::string_view name, const T& v) {
        ptrs.push_back(&v);
        sizes.push_back(sizeof(T));
        names.push_back(name);
    }
    void extensions() {}
};

// The names of the fields that differ (compared byte for byte, so floats bit-exact).
template <class M>
std::vector<std::string> diff(const M& a, const M& b) {
    Collect ca, cb;
    M::fields(a, ca);
    M::fields(b, cb);
    std::vector<std::string> out;
    for (std::size_t i = 0; i < ca.ptrs.size(); ++i)
        if (std::memcmp(ca.ptrs[i], cb.ptrs[i], ca.sizes[i]) != 0) out.emplace_back(ca.names[i]);
    return out;
}

template <class M>
void roundTrip() {
    M m{};
    Filler f;
    M::fields(m, f);
    const auto payload = km::pack(m);
    EXPECT_EQ(payload.size(), km::maxPayloadLength<M>()) << M::kName;
    const M back = km::unpack<M>(payload);
    const auto d = diff(m, back);
    EXPECT_TRUE(d.empty()) << M::kName << ": " << (d.empty() ? "" : d.front());
    // Through the variant interface too.
    const auto any = km::unpackMessage(M::kId, payload);
    ASSERT_TRUE(any.has_value()) << M::kName;
    ASSERT_TRUE(std::holds_alternative<M>(*any)) << M::kName;
    EXPECT_EQ(km::packMessage(*any), payload) << M::kName;
    EXPECT_EQ(km::messageId(*any), M::kId);
}

}  // namespace

TEST(MavlinkMessages, WireOrderSortsByElementSizeAndKeepsExtensionsLast) {
    EXPECT_EQ(names(km::wireOrder<km::Heartbeat>()),
              (std::vector<std::string_view>{"custom_mode", "type", "autopilot", "base_mode",
                                             "system_status", "mavlink_version"}));
    // float[4] sorts as a 4-byte element; the extension thrust_body stays last.
    EXPECT_EQ(names(km::wireOrder<km::SetAttitudeTarget>()),
              (std::vector<std::string_view>{
                  "time_boot_ms", "q", "body_roll_rate", "body_pitch_rate", "body_yaw_rate",
                  "thrust", "target_system", "target_component", "type_mask", "thrust_body"}));
    // Extensions in XML order, not sorted: uint8_t progress before int32_t result_param2.
    EXPECT_EQ(names(km::wireOrder<km::CommandAck>()),
              (std::vector<std::string_view>{"command", "result", "progress", "result_param2",
                                             "target_system", "target_component"}));
}

TEST(MavlinkMessages, HeartbeatPacksLittleEndianInWireOrder) {
    km::Heartbeat hb;
    hb.type = 2;
    hb.autopilot = 3;
    hb.base_mode = 0x51;
    hb.custom_mode = 0x01020304;
    hb.system_status = 4;
    hb.mavlink_version = 3;
    EXPECT_EQ(km::pack(hb), (std::vector<std::uint8_t>{0x04, 0x03, 0x02, 0x01, 2, 3, 0x51, 4, 3}));
}

TEST(MavlinkMessages, FloatsAreSentAsTheirIeeeBits) {
    km::Attitude a;
    a.time_boot_ms = 1;
    a.roll = 1.0f;       // 0x3F800000
    a.yawspeed = -2.0f;  // 0xC0000000
    const auto p = km::pack(a);
    ASSERT_EQ(p.size(), 28u);
    EXPECT_EQ((std::vector<std::uint8_t>(p.begin() + 4, p.begin() + 8)),
              (std::vector<std::uint8_t>{0x00, 0x00, 0x80, 0x3F}));
    EXPECT_EQ((std::vector<std::uint8_t>(p.begin() + 24, p.end())),
              (std::vector<std::uint8_t>{0x00, 0x00, 0x00, 0xC0}));
}

TEST(MavlinkMessages, EveryMessageRoundTrips) {
    roundTrip<km::Heartbeat>();
    roundTrip<km::SysStatus>();
    roundTrip<km::ScaledImu>();
    roundTrip<km::ScaledPressure>();
    roundTrip<km::Attitude>();
    roundTrip<km::CommandLong>();
    roundTrip<km::CommandAck>();
    roundTrip<km::SetAttitudeTarget>();
    roundTrip<km::VisionPositionEstimate>();
    roundTrip<km::HighresImu>();
    roundTrip<km::DistanceSensor>();
    roundTrip<km::BatteryStatus>();
    roundTrip<km::StatusText>();
    roundTrip<km::Odometry>();
}

TEST(MavlinkMessages, ShortPayloadIsZeroExtendedAndLongOneCut) {
    // A MAVLink 1 style SCALED_PRESSURE: no temperature_press_diff extension.
    km::ScaledPressure sp;
    sp.time_boot_ms = 7;
    sp.press_abs = 1013.25f;
    sp.temperature = 2150;
    sp.temperature_press_diff = 99;
    auto payload = km::pack(sp);
    payload.resize(km::basePayloadLength<km::ScaledPressure>());
    const auto back = km::unpack<km::ScaledPressure>(payload);
    EXPECT_EQ(back.time_boot_ms, 7u);
    EXPECT_EQ(back.press_abs, 1013.25f);
    EXPECT_EQ(back.temperature, 2150);
    EXPECT_EQ(back.temperature_press_diff, 0);
    // Bytes past the full length (a newer definition's extension) are ignored.
    payload = km::pack(sp);
    payload.push_back(0xAA);
    EXPECT_EQ(km::unpack<km::ScaledPressure>(payload).temperature_press_diff, 99);
    // Nothing at all: every field zero.
    EXPECT_EQ(km::unpack<km::ScaledPressure>({}).time_boot_ms, 0u);
}

TEST(MavlinkMessages, StatusTextIsCutAtFiftyAndReadUpToItsNul) {
    km::StatusText t;
    t.setText("EKF3 IMU0 is using GPS");
    EXPECT_EQ(t.textString(), "EKF3 IMU0 is using GPS");
    t.setText(std::string(60, 'x'));
    EXPECT_EQ(t.textString(), std::string(50, 'x'));
}

TEST(MavlinkMessages, UnknownIdIsNotUnpacked) {
    EXPECT_FALSE(km::unpackMessage(9999, std::vector<std::uint8_t>(4, 1)).has_value());
}
