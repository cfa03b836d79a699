#include "kestrel/protocol/blackbox/log_format.h"

namespace kestrel::protocol::blackbox {

std::string logFileName(std::time_t unix_s) {
    std::tm tm{};
    gmtime_r(&unix_s, &tm);
    char buf[64];
    std::strftime(buf, sizeof buf, "kestrel-%Y%m%d-%H%M%S", &tm);
    return std::string(buf) + kFileExtension;
}

std::string defaultLogDirectory(const std::string& home) {
    if (home.empty()) return "kestrel-blackbox";
    return home + "/.local/share/kestrel/blackbox";
}

}  // namespace kestrel::protocol::blackbox
