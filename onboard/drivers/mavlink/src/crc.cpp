#include "kestrel/drivers/mavlink/crc.h"

#include "kestrel/drivers/mavlink/message_codec.h"

namespace kestrel::drivers::mavlink {

std::uint16_t crcAccumulate(std::span<const std::uint8_t> bytes, std::uint16_t crc) {
    for (std::uint8_t b : bytes)
        crc = crcAccumulate(b, crc);
    return crc;
}

std::uint16_t crcAccumulate(std::string_view text, std::uint16_t crc) {
    for (char c : text)
        crc = crcAccumulate(static_cast<std::uint8_t>(c), crc);
    return crc;
}

std::uint8_t crcExtraOf(std::string_view message_name, std::span<const FieldInfo> wire_order) {
    std::uint16_t crc = crcAccumulate(message_name);
    crc = crcAccumulate(' ', crc);
    for (const FieldInfo& f : wire_order) {
        if (f.extension) continue;
        crc = crcAccumulate(f.type, crc);
        crc = crcAccumulate(' ', crc);
        crc = crcAccumulate(f.name, crc);
        crc = crcAccumulate(' ', crc);
        if (f.is_array) crc = crcAccumulate(static_cast<std::uint8_t>(f.count), crc);
    }
    return static_cast<std::uint8_t>((crc & 0xFF) ^ (crc >> 8));
}

}  // namespace kestrel::drivers::mavlink
