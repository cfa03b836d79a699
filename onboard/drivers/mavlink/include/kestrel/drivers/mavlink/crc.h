// CRC-16/MCRF4XX, the checksum MAVLink calls X.25: polynomial 0x1021 reflected, initial value
// 0xFFFF, no final XOR. A MAVLink frame's checksum runs over every header byte after the magic,
// the payload, and then the message's CRC_EXTRA byte; it is sent low byte first.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace kestrel::drivers::mavlink {

inline constexpr std::uint16_t kCrcInit = 0xFFFF;

// One byte into a running checksum.
constexpr std::uint16_t crcAccumulate(std::uint8_t byte, std::uint16_t crc) {
    std::uint8_t tmp = static_cast<std::uint8_t>(byte ^ (crc & 0xFF));
    tmp = static_cast<std::uint8_t>(tmp ^ (tmp << 4));
    return static_cast<std::uint16_t>((crc >> 8) ^ (tmp << 8) ^ (tmp << 3) ^ (tmp >> 4));
}

std::uint16_t crcAccumulate(std::span<const std::uint8_t> bytes, std::uint16_t crc = kCrcInit);
std::uint16_t crcAccumulate(std::string_view text, std::uint16_t crc = kCrcInit);

}  // namespace kestrel::drivers::mavlink
