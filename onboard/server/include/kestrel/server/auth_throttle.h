// AuthThrottle: how long the server waits before answering a failed RLLC handshake, per client
// address (RLLC.md §3). Pure: no clock, no I/O — the caller passes `now` in seconds on any
// monotonic clock.
//
// Why: the key may be weak (a user-chosen key file), and a connection gets exactly one attempt,
// so the guess rate of one address is bounded by (unauthenticated connections allowed per address)
// / (delay). The delay doubles with every consecutive failure from the address:
//   delay(k) = min(base_delay_s · 2^(k−1), max_delay_s)   for the k-th failure in a row.
// A successful login from the address resets it; an address with no failure for forget_after_s is
// forgotten; at most max_peers addresses are tracked (the one with the oldest failure is evicted
// first, so a flood of spoofed addresses cannot grow memory without bound).
//
// Threads: not thread-safe; the server uses it on its I/O thread only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>

namespace kestrel::server {

struct AuthThrottleConfig {
    double base_delay_s = 0.5;      // s, delay after the first failure in a row
    double max_delay_s = 8.0;       // s, cap of the doubling
    double forget_after_s = 600.0;  // s without a failure after which an address starts afresh
    std::size_t max_peers = 1024;   // addresses tracked at once
};

class AuthThrottle {
  public:
    explicit AuthThrottle(AuthThrottleConfig config = {});

    struct Failure {
        double delay_s = 0;          // wait this long before answering ERR auth and closing
        std::uint64_t in_a_row = 0;  // consecutive failures from this address, this one included
    };
    // Records a failed handshake from `address` at `now` (s).
    Failure recordFailure(const std::string& address, double now);
    // A successful login from `address`: its failures are forgotten.
    void recordSuccess(const std::string& address);

    // Consecutive failures currently remembered for `address` (0 when none or forgotten).
    std::uint64_t failuresInARow(const std::string& address, double now) const;
    std::size_t trackedPeers() const { return peers_.size(); }
    const AuthThrottleConfig& config() const { return config_; }

  private:
    struct Peer {
        std::uint64_t failures = 0;
        double last_failure = 0;  // s
    };
    void evictOldest();

    AuthThrottleConfig config_;
    std::map<std::string, Peer, std::less<>> peers_;
};

}  // namespace kestrel::server
