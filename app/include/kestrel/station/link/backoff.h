// Reconnect backoff: 0.5 s, doubling per failed attempt, at most 8 s; reset() after a successful
// login. Pure (no clock): the caller schedules the returned delay.
#pragma once

#include <chrono>

namespace kestrel::station {

struct BackoffConfig {
    std::chrono::milliseconds initial{500};
    std::chrono::milliseconds maximum{8000};
};

class Backoff {
  public:
    explicit Backoff(BackoffConfig config = {}) : config_(config), next_(config.initial) {}

    // The delay before the next attempt; each call doubles the following one up to the maximum.
    std::chrono::milliseconds next() {
        const auto delay = next_;
        next_ = std::min(next_ * 2, config_.maximum);
        return delay;
    }
    void reset() { next_ = config_.initial; }

  private:
    BackoffConfig config_;
    std::chrono::milliseconds next_;
};

}  // namespace kestrel::station
