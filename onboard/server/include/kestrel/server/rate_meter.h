// RateMeter: the achieved rate of a periodic loop, for STATUS (`rate_hz`). Pure: the caller passes
// the time of each tick (s, from an injected Clock).
//
// The rate is the number of tick intervals inside the last `window_s` seconds divided by the time
// they span; 0 until two ticks lie in the window. A stalled loop therefore reads 0 once its last
// ticks leave the window (rate(now) drops them).
// Threads: not thread-safe.
#pragma once

#include <cstddef>
#include <deque>

namespace kestrel::server {

class RateMeter {
  public:
    explicit RateMeter(double window_s = 2.0);

    void tick(double now_s);
    double rate(double now_s);  // Hz
    std::size_t ticksInWindow() const { return ticks_.size(); }

  private:
    void expire(double now_s);
    double window_;
    std::deque<double> ticks_;
};

}  // namespace kestrel::server
