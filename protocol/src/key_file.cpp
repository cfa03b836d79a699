// Key files (key_file.h, RLLC.md §3.1). POSIX file handling: permissions are checked on the open
// descriptor (no check-then-open race) and new files appear atomically with their full content.
#include "kestrel/protocol/key_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

#include "kestrel/protocol/handshake.h"

namespace kestrel::rllc {
namespace {

constexpr std::size_t kMaxKeyFileBytes = 4096;

std::string quote(const std::string& path) {
    return "'" + path + "'";
}

std::string modeText(mode_t mode) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "%04o", static_cast<unsigned>(mode & 07777));
    return buf;
}

KeyFileResult failure(std::string error) {
    KeyFileResult r;
    r.error = std::move(error);
    return r;
}

std::string directoryOf(const std::string& path) {
    const auto slash = path.rfind('/');
    if (slash == std::string::npos) return ".";
    if (slash == 0) return "/";
    return path.substr(0, slash);
}

bool writeAll(int fd, std::string_view data) {
    while (!data.empty()) {
        const ssize_t n = ::write(fd, data.data(), data.size());
        if (n < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        data.remove_prefix(static_cast<std::size_t>(n));
    }
    return true;
}

struct Fd {
    int fd = -1;
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
};

// Writes `content` to a fresh temporary file (mode 0600) beside `path` and fsyncs it.
// Returns the temporary's path, or "" with `error` set.
std::string writeTemp(const std::string& path, const std::string& content, std::string* error) {
    const std::string dir = directoryOf(path);
    std::string tmpl = path + ".tmp.XXXXXX";
    std::vector<char> name(tmpl.begin(), tmpl.end());
    name.push_back('\0');
    Fd f;
    f.fd = ::mkstemp(name.data());  // creates with mode 0600, O_EXCL
    if (f.fd < 0) {
        const int err = errno;
        struct stat st {};
        if (err == ENOENT && ::stat(dir.c_str(), &st) != 0) {
            *error = "cannot create key file " + quote(path) + ": directory " + quote(dir) +
                     " does not exist";
        } else {
            *error = "cannot create key file " + quote(path) + ": " + std::strerror(err);
        }
        return {};
    }
    const std::string tmp(name.data());
    if (::fchmod(f.fd, 0600) != 0 || !writeAll(f.fd, content) || ::fsync(f.fd) != 0) {
        *error = "cannot write key file " + quote(tmp) + ": " + std::strerror(errno);
        ::unlink(tmp.c_str());
        return {};
    }
    return tmp;
}

void syncDirectory(const std::string& path) {
    Fd d;
    d.fd = ::open(directoryOf(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (d.fd >= 0) ::fsync(d.fd);  // best effort: the rename itself is already atomic
}

bool acceptableKey(const std::string& key, const std::string& path, std::string* error) {
    if (key.empty()) {
        *error = "refusing to write an empty key to " + quote(path);
        return false;
    }
    if (key.find_first_of("\r\n") != std::string::npos) {
        *error = "refusing to write a key containing a line break to " + quote(path);
        return false;
    }
    return true;
}

// Opens and reads `path` under the key file rules (regular file, no group/other access, at most
// `max_bytes`); `missing` is set when it does not exist. The content is returned verbatim.
KeyFileResult readPrivate(const std::string& path, std::size_t max_bytes, bool* missing) {
    Fd f;
    // O_NONBLOCK: a FIFO planted at the path must not hang the daemon (it fails S_ISREG below).
    f.fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (f.fd < 0) {
        const int err = errno;
        if (err == ENOENT) *missing = true;
        if (err != ENOENT) {
            return failure("cannot open key file " + quote(path) + ": " + std::strerror(err));
        }
        return failure("key file " + quote(path) + " does not exist");
    }

    struct stat st {};
    if (::fstat(f.fd, &st) != 0) {
        return failure("cannot stat key file " + quote(path) + ": " + std::strerror(errno));
    }
    if (!S_ISREG(st.st_mode)) return failure("key file " + quote(path) + " is not a regular file");
    if ((st.st_mode & 077) != 0) {
        const char* what = (st.st_mode & 044) != 0 ? "readable" : "writable";
        return failure("key file " + quote(path) + " is " + what + " by others (mode " +
                       modeText(st.st_mode) + "); chmod 600 it");
    }
    if (static_cast<std::size_t>(st.st_size) > max_bytes) {
        return failure("key file " + quote(path) + " is " + std::to_string(st.st_size) +
                       " bytes; it may hold at most " + std::to_string(max_bytes));
    }

    std::string content;
    char buf[1024];
    for (;;) {
        const ssize_t n = ::read(f.fd, buf, sizeof buf);
        if (n < 0) {
            if (errno == EINTR) continue;
            return failure("cannot read key file " + quote(path) + ": " + std::strerror(errno));
        }
        if (n == 0) break;
        content.append(buf, static_cast<std::size_t>(n));
        if (content.size() > max_bytes) {
            return failure("key file " + quote(path) + " holds more than " +
                           std::to_string(max_bytes) + " bytes");
        }
    }
    KeyFileResult r;
    r.ok = true;
    r.key = std::move(content);
    return r;
}

// Creates `path` with `content` atomically: link() fails with EEXIST instead of replacing, so
// when two daemons start at once the first file written wins. `exists` is set in that case.
KeyFileResult createExclusive(const std::string& path, const std::string& content, bool* exists) {
    std::string error;
    const std::string tmp = writeTemp(path, content, &error);
    if (tmp.empty()) return failure(error);
    const int linked = ::link(tmp.c_str(), path.c_str());
    const int link_err = errno;
    ::unlink(tmp.c_str());
    if (linked != 0) {
        if (link_err == EEXIST) *exists = true;
        return failure("cannot create key file " + quote(path) + ": " + std::strerror(link_err));
    }
    syncDirectory(path);
    KeyFileResult r;
    r.ok = true;
    r.created = true;
    r.key = content;
    return r;
}

}  // namespace

std::string makeRandomKey() {
    return makeNonce();
}  // 32 CSPRNG bytes as 64 lowercase hex

KeyFileResult loadKeyFile(const std::string& path, bool create_if_missing) {
    bool missing = false;
    KeyFileResult read = readPrivate(path, kMaxKeyFileBytes, &missing);
    if (!read.ok) {
        if (!missing || !create_if_missing) return read;
        const std::string key = makeRandomKey();
        bool exists = false;
        KeyFileResult created = createExclusive(path, key + "\n", &exists);
        if (exists) return loadKeyFile(path, false);  // another daemon's key won: use it
        if (created.ok) created.key = key;
        return created;
    }
    std::string content = std::move(read.key);
    if (content.ends_with("\r\n")) {
        content.resize(content.size() - 2);
    } else if (content.ends_with('\n')) {
        content.pop_back();
    }
    if (content.empty()) return failure("key file " + quote(path) + " is empty");

    KeyFileResult r;
    r.ok = true;
    r.key = std::move(content);
    return r;
}

KeyFileResult writeKeyFile(const std::string& path, const std::string& key) {
    std::string error;
    if (!acceptableKey(key, path, &error)) return failure(error);
    const std::string tmp = writeTemp(path, key + "\n", &error);
    if (tmp.empty()) return failure(error);
    if (::rename(tmp.c_str(), path.c_str()) != 0) {
        const int err = errno;
        ::unlink(tmp.c_str());
        return failure("cannot replace key file " + quote(path) + ": " + std::strerror(err));
    }
    syncDirectory(path);
    KeyFileResult r;
    r.ok = true;
    r.created = true;
    r.key = key;
    return r;
}

KeyFileResult loadPrivateFile(const std::string& path, std::size_t max_bytes) {
    bool missing = false;
    return readPrivate(path, max_bytes, &missing);
}

KeyFileResult createPrivateFile(const std::string& path, const std::string& content) {
    if (content.empty()) return failure("refusing to write an empty file to " + quote(path));
    bool exists = false;
    return createExclusive(path, content, &exists);
}

}  // namespace kestrel::rllc
