// Typed SCAN and MAP lines (RLLC.md §5.6): binary payloads as base64 (RFC 4648, standard
// alphabet, '=' padding). Pure; used by the daemon to send and by the station to read.
//
// SCAN ranges: uint16 little-endian millimetres, 0 = no return. Ranges are rounded to the
// nearest millimetre and values above 65.534 m are sent as 65535 (the largest encodable).
// MAP points: int16 little-endian x, y, z in centimetres (world frame), ≈ ±327 m.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kestrel/protocol/message.h"

namespace kestrel::rllc {

std::string base64Encode(std::string_view bytes);
// nullopt for anything but canonical base64 (wrong alphabet, bad padding, bad length).
std::optional<std::string> base64Decode(std::string_view text);

struct ScanLine {
    double t = 0;                         // s
    double x = 0, y = 0, z = 0;           // m, estimated sensor position, world frame
    double roll = 0, pitch = 0, yaw = 0;  // deg, as TEL (RLLC.md §5.3)
    double first = 0, step = 0;           // deg, bearing of beam 0 and the increment
    std::vector<float> ranges;            // m; NaN = no return
};

// The most beams one SCAN line can carry within kMaxLineBytes.
inline constexpr std::size_t kMaxScanBeams = 1440;

// Keeps every k-th beam (the smallest k) so that `scan` fits kMaxScanBeams, its step scaled by
// k; a scan that fits is left as it is.
void fitScanToLine(ScanLine& scan);

// Throws std::invalid_argument if there are more than kMaxScanBeams ranges.
Message toMessage(const ScanLine& scan);
std::optional<ScanLine> scanFromMessage(const Message& msg, std::string* error);

struct MapUpdate {
    std::uint64_t seq = 0;
    std::vector<std::array<float, 3>> points;  // m, world frame
};

inline constexpr std::size_t kMaxMapPointsPerLine = 500;

// Splits into as many MAP lines as needed (≤ kMaxMapPointsPerLine points each), numbered from
// `first_seq`; coordinates outside ±327.67 m are clamped.
std::vector<Message> toMessages(const std::vector<std::array<float, 3>>& points,
                                std::uint64_t first_seq);
std::optional<MapUpdate> mapFromMessage(const Message& msg, std::string* error);

}  // namespace kestrel::rllc
