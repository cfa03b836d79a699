// How much slower than a normal build the code under test runs: the factor the build applies to
// every test's CTest timeout (KESTREL_TEST_TIMEOUT_SCALE, cmake/KestrelTesting.cmake), seen by the
// test as the environment variable KESTREL_TEST_TIME_SCALE (1 without it, e.g. a test executable
// started by hand). A test multiplies the wall time it WAITS for something by it — never what it
// asserts (a count, a rate, a reply): a sanitizer build gets more time, not a weaker check.
// Thread-safe (reads the environment only).
#pragma once

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace kestrel::testing {

// The factor, a whole number >= 1; a malformed value throws (a misconfigured run, not a pass).
inline int testTimeScale() {
    const char* text = std::getenv("KESTREL_TEST_TIME_SCALE");
    if (text == nullptr || *text == '\0') return 1;
    char* end = nullptr;
    const long value = std::strtol(text, &end, 10);
    if (*end != '\0' || value < 1 || value > 1000) {
        throw std::invalid_argument(std::string("KESTREL_TEST_TIME_SCALE must be a whole number "
                                                "from 1 to 1000, got '") +
                                    text + "'");
    }
    return static_cast<int>(value);
}

// `seconds` of a normal build, scaled.
inline double scaledSeconds(double seconds) {
    return seconds * testTimeScale();
}

}  // namespace kestrel::testing
