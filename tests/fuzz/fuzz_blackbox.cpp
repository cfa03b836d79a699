// Black-box log reader (protocol/blackbox): a log may be cut at any byte, damaged, or not a log
// at all; the reader must say so and recover what it can, never crash or throw.
// Input layout: 4 bytes little-endian n, then n bytes of the main file (PATH), then the rest as
// the write-ahead log (PATH-wal). n larger than what follows means "no main file" (the reader
// rebuilds its header, BLACKBOX.md); an input shorter than 4 bytes is all WAL.
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <variant>

#include "fuzz_target.h"
#include "kestrel/protocol/blackbox/log_format.h"
#include "kestrel/protocol/blackbox/log_reader.h"
#include "kestrel/protocol/blackbox/wal_scan.h"

namespace {

namespace bb = kestrel::protocol::blackbox;

// One private folder per process, under $TMPDIR (or /tmp).
const std::string& workDir() {
    static const std::string dir = [] {
        const char* base = std::getenv("TMPDIR");
        std::string pattern = std::string(base ? base : "/tmp") + "/kestrel-fuzz-bb-XXXXXX";
        if (::mkdtemp(pattern.data()) == nullptr) std::abort();
        return pattern;
    }();
    return dir;
}

void writeFile(const std::string& path, const char* data, std::size_t size) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(data, static_cast<std::streamsize>(size));
}

template <std::size_t I = 0>
void readAllStreams(bb::LogReader& reader) {
    if constexpr (I < bb::kStreamCount) {
        (void)reader.read<std::variant_alternative_t<I, bb::Record>>();
        readAllStreams<I + 1>(reader);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path = workDir() + "/fuzz.kbb";
    const std::string wal = bb::walPath(path);
    ::unlink(path.c_str());
    ::unlink(wal.c_str());
    const char* bytes = reinterpret_cast<const char*>(data);
    std::size_t main_size = 0;
    std::size_t offset = 0;
    bool has_main = false;
    if (size >= 4) {
        std::uint32_t n = 0;
        std::memcpy(&n, data, 4);  // little-endian hosts only (x86-64, arm64)
        offset = 4;
        if (n <= size - 4) {
            has_main = true;
            main_size = n;
        }
    }
    if (has_main) writeFile(path, bytes + offset, main_size);
    writeFile(wal, bytes + offset + main_size, size - offset - main_size);

    const bb::WalScan scan = bb::scanWal(wal);
    fuzzCheck(scan.committed_bytes <= scan.file_bytes, "WAL scan commits past the end of the file");
    std::string error;
    auto reader = bb::LogReader::open(path, &error);
    if (!reader) {
        fuzzCheck(!error.empty(), "log refused without a reason");
        return 0;
    }
    readAllStreams(*reader);
    (void)reader->damageReport();
    return 0;
}
