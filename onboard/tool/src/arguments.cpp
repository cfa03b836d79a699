#include "arguments.h"

#include <charconv>
#include <cmath>

namespace kestrel::tool {

double parseDouble(const std::string& text, const std::string& what) {
    double value = 0;
    const char* begin = text.data();
    if (!text.empty() && text.front() == '+') ++begin;
    const auto [ptr, ec] = std::from_chars(begin, text.data() + text.size(), value);
    if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() ||
        !std::isfinite(value))
        throw UsageError("bad number '" + text + "' for " + what);
    return value;
}

unsigned long long parseUnsigned(const std::string& text, const std::string& what) {
    unsigned long long value = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc() || ptr != text.data() + text.size())
        throw UsageError("bad whole number '" + text + "' for " + what);
    return value;
}

}  // namespace kestrel::tool
