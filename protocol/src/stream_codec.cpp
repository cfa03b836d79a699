#include "kestrel/protocol/stream_codec.h"

#include <openssl/evp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace kestrel::rllc {
namespace {

void putU16(std::string& out, std::uint16_t v) {
    out.push_back(static_cast<char>(v & 0xff));
    out.push_back(static_cast<char>(v >> 8));
}

std::uint16_t getU16(const std::string& in, std::size_t i) {
    return static_cast<std::uint16_t>(static_cast<unsigned char>(in[i]) |
                                      (static_cast<unsigned char>(in[i + 1]) << 8));
}

bool fail(std::string* error, std::string text) {
    if (error) *error = std::move(text);
    return false;
}

std::optional<double> number(const Message& m, std::size_t i, const char* name,
                             std::string* error) {
    const auto v = parseNumber(m.args[i]);
    if (!v) fail(error, std::string(name) + " is not a number: '" + m.args[i] + "'");
    return v;
}

}  // namespace

std::string base64Encode(std::string_view bytes) {
    std::string out(4 * ((bytes.size() + 2) / 3), '\0');
    const int n = EVP_EncodeBlock(reinterpret_cast<unsigned char*>(out.data()),
                                  reinterpret_cast<const unsigned char*>(bytes.data()),
                                  static_cast<int>(bytes.size()));
    out.resize(static_cast<std::size_t>(n));
    return out;
}

std::optional<std::string> base64Decode(std::string_view text) {
    if (text.size() % 4 != 0) return std::nullopt;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        const bool alpha = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') ||
                           (c >= '0' && c <= '9') || c == '+' || c == '/';
        // '=' only as the last one or two characters.
        const bool pad =
            c == '=' && i + 2 >= text.size() && (i + 1 == text.size() || text[i + 1] == '=');
        if (!alpha && !pad) return std::nullopt;
    }
    std::string out(3 * text.size() / 4, '\0');
    const int n = EVP_DecodeBlock(reinterpret_cast<unsigned char*>(out.data()),
                                  reinterpret_cast<const unsigned char*>(text.data()),
                                  static_cast<int>(text.size()));
    if (n < 0) return std::nullopt;
    // EVP_DecodeBlock counts padding as zero bytes: drop them.
    std::size_t len = static_cast<std::size_t>(n);
    if (!text.empty() && text.back() == '=') --len;
    if (text.size() >= 2 && text[text.size() - 2] == '=') --len;
    out.resize(len);
    return out;
}

void fitScanToLine(ScanLine& scan) {
    if (scan.ranges.size() <= kMaxScanBeams) return;
    const std::size_t k = (scan.ranges.size() + kMaxScanBeams - 1) / kMaxScanBeams;
    std::vector<float> kept;
    kept.reserve(scan.ranges.size() / k + 1);
    for (std::size_t i = 0; i < scan.ranges.size(); i += k)
        kept.push_back(scan.ranges[i]);
    scan.ranges = std::move(kept);
    scan.step *= static_cast<double>(k);
}

Message toMessage(const ScanLine& scan) {
    if (scan.ranges.size() > kMaxScanBeams) {
        throw std::invalid_argument("SCAN carries at most " + std::to_string(kMaxScanBeams) +
                                    " beams, got " + std::to_string(scan.ranges.size()));
    }
    std::string bytes;
    bytes.reserve(2 * scan.ranges.size());
    for (const float r : scan.ranges) {
        std::uint16_t mm = 0;
        if (std::isfinite(r) && r > 0) {
            mm = static_cast<std::uint16_t>(std::min(65535.0, std::round(r * 1000.0)));
            if (mm == 0) mm = 1;  // a return closer than 0.5 mm is still a return
        }
        putU16(bytes, mm);
    }
    return Message{"SCAN",
                   {formatNumber(scan.t, 3), formatNumber(scan.x, 3), formatNumber(scan.y, 3),
                    formatNumber(scan.z, 3), formatNumber(scan.roll, 2),
                    formatNumber(scan.pitch, 2), formatNumber(scan.yaw, 2),
                    formatNumber(scan.first, 3), formatNumber(scan.step, 4), base64Encode(bytes)}};
}

std::optional<ScanLine> scanFromMessage(const Message& msg, std::string* error) {
    if (msg.verb != "SCAN" || msg.args.size() != 10) {
        fail(error, "not a SCAN line with 10 fields");
        return std::nullopt;
    }
    ScanLine s;
    double* targets[] = {&s.t, &s.x, &s.y, &s.z, &s.roll, &s.pitch, &s.yaw, &s.first, &s.step};
    const char* names[] = {"t", "x", "y", "z", "roll", "pitch", "yaw", "first", "step"};
    for (std::size_t i = 0; i < 9; ++i) {
        const auto v = number(msg, i, names[i], error);
        if (!v) return std::nullopt;
        *targets[i] = *v;
    }
    const auto bytes = base64Decode(msg.args[9]);
    if (!bytes) {
        fail(error, "ranges are not valid base64");
        return std::nullopt;
    }
    if (bytes->size() % 2 != 0) {
        fail(error,
             "ranges decode to an odd number of bytes (" + std::to_string(bytes->size()) + ")");
        return std::nullopt;
    }
    s.ranges.reserve(bytes->size() / 2);
    for (std::size_t i = 0; i < bytes->size(); i += 2) {
        const std::uint16_t mm = getU16(*bytes, i);
        s.ranges.push_back(mm == 0 ? std::numeric_limits<float>::quiet_NaN()
                                   : static_cast<float>(mm) / 1000.0f);
    }
    return s;
}

std::vector<Message> toMessages(const std::vector<std::array<float, 3>>& points,
                                std::uint64_t first_seq) {
    std::vector<Message> out;
    for (std::size_t begin = 0; begin < points.size(); begin += kMaxMapPointsPerLine) {
        const std::size_t end = std::min(points.size(), begin + kMaxMapPointsPerLine);
        std::string bytes;
        bytes.reserve(6 * (end - begin));
        for (std::size_t i = begin; i < end; ++i) {
            for (const float c : points[i]) {
                const double cm =
                    std::clamp(std::round(static_cast<double>(c) * 100.0), -32768.0, 32767.0);
                putU16(bytes, static_cast<std::uint16_t>(static_cast<std::int16_t>(cm)));
            }
        }
        out.push_back(Message{"MAP",
                              {std::to_string(first_seq + out.size()), std::to_string(end - begin),
                               base64Encode(bytes)}});
    }
    return out;
}

std::optional<MapUpdate> mapFromMessage(const Message& msg, std::string* error) {
    if (msg.verb != "MAP" || msg.args.size() != 3) {
        fail(error, "not a MAP line with 3 fields");
        return std::nullopt;
    }
    auto whole = [&](const std::string& text, const char* name) -> std::optional<std::uint64_t> {
        if (text.empty() || text.size() > 18 ||
            !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; })) {
            fail(error, std::string(name) + " must be a whole number: '" + text + "'");
            return std::nullopt;
        }
        return std::stoull(text);
    };
    const auto seq = whole(msg.args[0], "seq");
    if (!seq) return std::nullopt;
    const auto count = whole(msg.args[1], "count");
    if (!count) return std::nullopt;
    const auto bytes = base64Decode(msg.args[2]);
    if (!bytes) {
        fail(error, "points are not valid base64");
        return std::nullopt;
    }
    if (bytes->size() != 6 * *count) {
        fail(error, "points decode to " + std::to_string(bytes->size()) + " bytes, expected 6 x " +
                        std::to_string(*count));
        return std::nullopt;
    }
    MapUpdate u;
    u.seq = *seq;
    u.points.reserve(*count);
    for (std::size_t i = 0; i < bytes->size(); i += 6) {
        std::array<float, 3> p{};
        for (std::size_t k = 0; k < 3; ++k) {
            p[k] =
                static_cast<float>(static_cast<std::int16_t>(getU16(*bytes, i + 2 * k))) / 100.0f;
        }
        u.points.push_back(p);
    }
    return u;
}

}  // namespace kestrel::rllc
