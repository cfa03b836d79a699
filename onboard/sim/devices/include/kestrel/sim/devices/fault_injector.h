// FaultInjector: byte-level faults on one device's outgoing bytes, by time. Pure (seeded
// randomness, times passed in, s); the I/O part writes what it returns.
//
// A fault is active over [start, start + duration). Several kinds may be active at once; they
// apply in this order:
//   Stop       every byte is dropped (a device that stops talking)
//   WrongBaud  every byte is replaced by garbleByte(b), as a UART at the wrong speed misreads
//              them (deterministic, so a test can predict it)
//   Corrupt    in each write, bit 0 of the third byte from the end is flipped (the last line's
//              sum of a SCIP reply, the last DATA byte or the MID of an Xbus frame): the
//              receiver's checksum fails; an LF or 0xFA preamble there is skipped for the byte
//              before, so the framing survives and only the sum is wrong
//   Garbage    1..8 random bytes (never LF or 0xFA, so they cannot end or start a frame by
//              themselves) are inserted before each write
//   Merge      bytes are held until 50 ms after the first held byte, then released at once
//   Split      the bytes are returned in pieces of 1..3 bytes, each to be written on its own
//   Unplug     no byte change: EmulatedDevices closes the port and reopens it at the end
// Not thread-safe: one thread calls everything.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace kestrel::sim::devices {

enum class FaultKind : std::uint8_t { Corrupt, Split, Merge, Stop, Garbage, WrongBaud, Unplug };

// "corrupt", "split", "merge", "stop", "garbage", "wrong-baud", "unplug".
const char* faultName(FaultKind kind);
// The kind named `name` (also "wrongbaud", "wrong_baud"); nullopt with `error` set otherwise
// ("unknown fault 'x' (corrupt, split, merge, stop, garbage, wrong-baud, unplug)").
std::optional<FaultKind> parseFaultKind(std::string_view name, std::string* error = nullptr);

// The byte a receiver at the wrong speed makes of `b` (a fixed bijection, never b itself).
std::uint8_t garbleByte(std::uint8_t b);

class FaultInjector {
  public:
    explicit FaultInjector(std::uint64_t seed = 1);

    // Active over [start, start + duration) (s); duration <= 0 is ignored.
    void set(FaultKind kind, double start, double duration);
    void clear();
    bool active(FaultKind kind, double t) const;

    // The device's bytes written at time t: the pieces to write now, in order (empty pieces are
    // never returned). Bytes held by Merge come out of a later apply() or poll().
    std::vector<std::vector<std::uint8_t>> apply(std::span<const std::uint8_t> bytes, double t);
    // Held bytes whose time has come (Merge's 50 ms, or the fault's end).
    std::vector<std::vector<std::uint8_t>> poll(double t);

    std::uint64_t dropped() const { return dropped_; }  // bytes lost to Stop

    static constexpr double kMergeHold = 0.05;  // s

  private:
    struct Window {
        FaultKind kind;
        double start, end;
    };
    std::vector<std::vector<std::uint8_t>> release(std::vector<std::uint8_t> bytes, double t);

    std::vector<Window> windows_;
    std::mt19937_64 rng_;
    std::vector<std::uint8_t> held_;
    double held_since_ = 0;
    std::uint64_t dropped_ = 0;
};

}  // namespace kestrel::sim::devices
