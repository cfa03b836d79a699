// Time is injected: every stateful onboard component takes `now` from a Clock. The daemon uses
// SteadyClock in real time and SimClock under the simulator, so a mission can run faster than
// real time and tests are deterministic.
//
// Units: seconds since the clock's epoch (the daemon's start), as double.
// Threads: SteadyClock is thread-safe. SimClock is advanced by one thread (the sim loop) and
// read by any (atomic).
#pragma once

#include <atomic>
#include <chrono>

namespace kestrel::onboard {

class Clock {
public:
    virtual ~Clock() = default;
    virtual double now() const = 0;
};

class SteadyClock final : public Clock {
public:
    SteadyClock() : start_(std::chrono::steady_clock::now()) {}
    double now() const override {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }

private:
    std::chrono::steady_clock::time_point start_;
};

class SimClock final : public Clock {
public:
    explicit SimClock(double start = 0.0) : t_(start) {}
    double now() const override { return t_.load(std::memory_order_acquire); }
    void set(double t) { t_.store(t, std::memory_order_release); }
    void advance(double dt) { set(now() + dt); }

private:
    std::atomic<double> t_;
};

}  // namespace kestrel::onboard
