// The shared RLLC key, kept in a file (RLLC.md §3.1). The key is the file's content without a
// trailing newline. Like ssh, a key file readable or writable by group or others is refused.
#pragma once

#include <cstddef>
#include <string>

namespace kestrel::rllc {

struct KeyFileResult {
    bool ok = false;
    bool created = false;  // a new key was generated and written (mode 0600)
    std::string key;
    std::string error;  // precise reason when !ok, naming the path
};

// Reads the key from `path`. With `create_if_missing`, a missing file is created with a fresh
// random key (32 bytes from the CSPRNG, as 64 hex characters) and mode 0600, atomically.
KeyFileResult loadKeyFile(const std::string& path, bool create_if_missing);

// Writes `key` to `path` with mode 0600 (used by the station's --sim to make a fresh key).
KeyFileResult writeKeyFile(const std::string& path, const std::string& key);

std::string makeRandomKey();

// Any private text file (a TLS private key in PEM): the same rules as a key file — a regular file
// no group or other may access, at most `max_bytes` — and the content returned verbatim in
// KeyFileResult::key (no newline stripped).
KeyFileResult loadPrivateFile(const std::string& path, std::size_t max_bytes);

// Creates `path` holding `content` with mode 0600, atomically (a temporary beside it, then
// link()); fails, naming the path, when it already exists or `content` is empty.
KeyFileResult createPrivateFile(const std::string& path, const std::string& content);

}  // namespace kestrel::rllc
