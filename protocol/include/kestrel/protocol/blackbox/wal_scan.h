// An independent check of a SQLite write-ahead log (the black box's -wal file), used by the reader
// to say precisely what a crash or a cut lost. It walks the WAL exactly as SQLite's recovery does
// (https://www.sqlite.org/fileformat2.html#walformat): a 32-byte header, then frames of 24 header
// bytes + one page, each valid only if its salts match the header and its running checksum
// matches; the database state is the one at the last valid commit frame. Read-only, pure.
#pragma once

#include <cstdint>
#include <string>

namespace kestrel::protocol::blackbox {

struct WalScan {
    bool present = false;               // the file exists
    bool header_valid = false;          // magic, version, page size and header checksum are right
    std::uint32_t page_size = 0;        // bytes, from the header (0 when the header is invalid)
    std::uint64_t file_bytes = 0;       // size of the file
    std::uint64_t valid_frames = 0;     // frames up to the last valid commit frame
    std::uint64_t transactions = 0;     // commit frames among them
    std::uint64_t committed_bytes = 0;  // end offset of the last valid commit frame (≥ 32 if valid)
    // Bytes after the last valid commit frame: an unfinished transaction or a cut frame.
    std::uint64_t lostBytes() const { return file_bytes - committed_bytes; }
};

// Scans the WAL at `path`. Never throws; an unreadable or absent file gives present = false.
WalScan scanWal(const std::string& path);

}  // namespace kestrel::protocol::blackbox
