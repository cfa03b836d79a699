#include "kestrel/server/rate_meter.h"

#include <stdexcept>

namespace kestrel::server {

RateMeter::RateMeter(double window_s) : window_(window_s) {
    if (!(window_s > 0)) throw std::invalid_argument("RateMeter window must be > 0 s");
}

void RateMeter::tick(double now_s) {
    ticks_.push_back(now_s);
    expire(now_s);
}

double RateMeter::rate(double now_s) {
    expire(now_s);
    if (ticks_.size() < 2) return 0.0;
    const double span = ticks_.back() - ticks_.front();
    if (!(span > 0)) return 0.0;
    return static_cast<double>(ticks_.size() - 1) / span;
}

void RateMeter::expire(double now_s) {
    while (!ticks_.empty() && ticks_.front() < now_s - window_)
        ticks_.pop_front();
}

}  // namespace kestrel::server
