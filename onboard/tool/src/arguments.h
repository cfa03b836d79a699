// Small helpers for kestrel-tool's option parsing: strict number parsing (whole argument must be
// a finite number) and a usage error carrying its message.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

namespace kestrel::tool {

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The number in `text`, or UsageError("bad number 'text' for WHAT").
double parseDouble(const std::string& text, const std::string& what);
// A whole number >= 0, or UsageError.
unsigned long long parseUnsigned(const std::string& text, const std::string& what);

}  // namespace kestrel::tool
