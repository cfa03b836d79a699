// Time helpers of the drivers' Boost.Asio parts: a timer's duration from seconds, and seconds as
// the short text their messages use ("0.5 s"). Header-only, pure.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

namespace kestrel::drivers {

// A steady_timer duration; negative (or NaN) seconds become 0, so a deadline never lies behind.
inline std::chrono::steady_clock::duration timerDuration(double seconds) {
    return std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(std::max(seconds, 0.0)));
}

// "0.07 s", "1.5 s": three significant digits.
inline std::string secondsText(double seconds) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g s", seconds);
    return text;
}

}  // namespace kestrel::drivers
