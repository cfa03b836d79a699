#include "kestrel/protocol/blackbox/wal_scan.h"

#include <array>
#include <fstream>
#include <vector>

namespace kestrel::protocol::blackbox {

namespace {

std::uint32_t be32(const unsigned char* p) {
    return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
           std::uint32_t{p[3]};
}
std::uint32_t le32(const unsigned char* p) {
    return (std::uint32_t{p[3]} << 24) | (std::uint32_t{p[2]} << 16) | (std::uint32_t{p[1]} << 8) |
           std::uint32_t{p[0]};
}

// SQLite's WAL checksum: over 32-bit words read in the byte order the magic number selects.
void checksum(bool big_endian, const unsigned char* data, std::size_t n, std::uint32_t& s0,
              std::uint32_t& s1) {
    for (std::size_t i = 0; i + 8 <= n; i += 8) {
        const std::uint32_t a = big_endian ? be32(data + i) : le32(data + i);
        const std::uint32_t b = big_endian ? be32(data + i + 4) : le32(data + i + 4);
        s0 += a + s1;
        s1 += b + s0;
    }
}

constexpr std::uint32_t kMagic = 0x377f0682;
constexpr std::uint32_t kVersion = 3007000;

}  // namespace

WalScan scanWal(const std::string& path) {
    WalScan scan;
    std::ifstream in(path, std::ios::binary);
    if (!in) return scan;
    scan.present = true;
    in.seekg(0, std::ios::end);
    scan.file_bytes = static_cast<std::uint64_t>(in.tellg());
    in.seekg(0);
    std::array<unsigned char, 32> h{};
    if (!in.read(reinterpret_cast<char*>(h.data()), h.size())) return scan;
    const std::uint32_t magic = be32(h.data());
    if ((magic & 0xFFFFFFFEu) != kMagic || be32(h.data() + 4) != kVersion) return scan;
    const bool big_endian = (magic & 1u) != 0;
    std::uint32_t ps = be32(h.data() + 8);
    if (ps == 1) ps = 65536;
    if (ps < 512 || ps > 65536 || (ps & (ps - 1)) != 0) return scan;
    std::uint32_t s0 = 0, s1 = 0;
    checksum(big_endian, h.data(), 24, s0, s1);
    if (s0 != be32(h.data() + 24) || s1 != be32(h.data() + 28)) return scan;
    scan.header_valid = true;
    scan.page_size = ps;
    scan.committed_bytes = 32;

    std::vector<unsigned char> frame(24 + std::size_t{ps});
    std::uint64_t offset = 32, frames = 0;
    while (in.read(reinterpret_cast<char*>(frame.data()),
                   static_cast<std::streamsize>(frame.size()))) {
        const std::uint32_t pgno = be32(frame.data());
        if (pgno == 0 || be32(frame.data() + 8) != be32(h.data() + 16) ||
            be32(frame.data() + 12) != be32(h.data() + 20))
            break;
        checksum(big_endian, frame.data(), 8, s0, s1);
        checksum(big_endian, frame.data() + 24, ps, s0, s1);
        if (s0 != be32(frame.data() + 16) || s1 != be32(frame.data() + 20)) break;
        ++frames;
        offset += frame.size();
        if (be32(frame.data() + 4) != 0) {  // commit frame: the database size in pages
            ++scan.transactions;
            scan.valid_frames = frames;
            scan.committed_bytes = offset;
        }
    }
    return scan;
}

}  // namespace kestrel::protocol::blackbox
