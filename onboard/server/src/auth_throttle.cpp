#include "kestrel/server/auth_throttle.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kestrel::server {

AuthThrottle::AuthThrottle(AuthThrottleConfig config) : config_(config) {
    if (!(config_.base_delay_s >= 0) || !(config_.max_delay_s >= config_.base_delay_s)) {
        throw std::invalid_argument("AuthThrottle: need 0 <= base_delay_s <= max_delay_s");
    }
    if (!(config_.forget_after_s > 0)) {
        throw std::invalid_argument("AuthThrottle: forget_after_s must be > 0");
    }
    if (config_.max_peers == 0) throw std::invalid_argument("AuthThrottle: max_peers must be > 0");
}

AuthThrottle::Failure AuthThrottle::recordFailure(const std::string& address, double now) {
    auto it = peers_.find(address);
    if (it != peers_.end() && now - it->second.last_failure >= config_.forget_after_s) {
        it->second.failures = 0;
    }
    if (it == peers_.end()) {
        if (peers_.size() >= config_.max_peers) evictOldest();
        it = peers_.emplace(address, Peer{}).first;
    }
    Peer& peer = it->second;
    ++peer.failures;
    peer.last_failure = now;
    // 2^(k-1) overflows nothing: the exponent is capped where the cap is reached anyway.
    const double exponent = static_cast<double>(std::min<std::uint64_t>(peer.failures - 1, 62));
    const double delay = std::min(config_.base_delay_s * std::exp2(exponent), config_.max_delay_s);
    return Failure{delay, peer.failures};
}

void AuthThrottle::recordSuccess(const std::string& address) {
    peers_.erase(address);
}

std::uint64_t AuthThrottle::failuresInARow(const std::string& address, double now) const {
    const auto it = peers_.find(address);
    if (it == peers_.end() || now - it->second.last_failure >= config_.forget_after_s) return 0;
    return it->second.failures;
}

void AuthThrottle::evictOldest() {
    const auto oldest = std::min_element(
        peers_.begin(), peers_.end(),
        [](const auto& a, const auto& b) { return a.second.last_failure < b.second.last_failure; });
    if (oldest != peers_.end()) peers_.erase(oldest);
}

}  // namespace kestrel::server
