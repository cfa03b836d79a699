// Srf02Model: the sensor side of a Devantech SRF02 in serial mode (command.h), fed with the
// simulator's sonar samples. Pure: bytes in, bytes out, times passed in (s); no I/O, no clock.
//
// Commands are byte pairs [address, command]; pairs for another address are ignored, as the
// other sonars on the bus would take them. A lone first byte older than `pair_timeout` is
// dropped (a resync after line noise).
//   0x50..0x55  real ranging: starts a ranging that completes at t + ranging_time; its result is
//               the latest setRange() at completion, in the command's unit (inches =
//               round(cm / 2.54), cm = round(m · 100), µs = round(2 · m / 343 m/s · 1e6)); no lock
//               (NaN) → 0. The AutoTx forms (0x53..0x55) send it, 2 bytes high first, by due().
//   0x56..0x5B  fake ranging (listen only): no other sonar bursts in the simulator, so the
//               result is 0 (no echo); AutoTx forms send it.
//   0x5D        GetVersion → 1 byte, Srf02Config::version, at once
//   0x5E        GetRange → 2 bytes of the latest completed ranging, at once
//   0x5F        GetMinimum → 2 bytes, Srf02Config::minimum_cm in the latest ranging's unit
//   0xA0 0xAA 0xA5 then the new address (four pairs, nothing between): the address changes
//   0x5C (burst only), 0x60 (autotune), anything else: no reply.
// A ranging command while one is in progress restarts it (the real sonar restarts too).
// Not thread-safe: one thread calls everything.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "kestrel/drivers/srf02/command.h"
#include "kestrel/sensors/samples.h"

namespace kestrel::sim::devices {

struct Srf02Config {
    std::uint8_t address = 0x00;    // 0x00..0x0F
    double ranging_time = 0.065;    // s, from the command to the result (datasheet: up to 65 ms)
    std::uint8_t version = 6;       // GetVersion's byte
    std::uint16_t minimum_cm = 16;  // GetMinimum: the autotuned closest range
    double pair_timeout = 0.1;      // s, a lone first byte older than this is dropped
};

class Srf02Model {
  public:
    explicit Srf02Model(Srf02Config config = {});

    // Host bytes arriving at time t; returns the immediate replies (GetVersion/Range/Minimum).
    std::vector<std::uint8_t> receive(std::span<const std::uint8_t> host_bytes, double t);
    // The latest simulated range (m, NaN = no lock).
    void setRange(const sensors::SonarSample& sample);
    // The AutoTx reply once its ranging is done (2 bytes), else nothing.
    std::vector<std::uint8_t> due(double t);

    std::uint8_t address() const { return config_.address; }
    bool ranging() const { return ranging_.has_value(); }
    std::uint64_t commands() const { return commands_; }  // pairs for this address
    std::uint64_t rangings() const { return rangings_; }  // rangings completed

  private:
    struct Ranging {
        double done = 0;
        drivers::srf02::Unit unit = drivers::srf02::Unit::Centimetres;
        bool auto_tx = false;
        bool fake = false;
    };
    std::vector<std::uint8_t> handle(std::uint8_t command, double t);
    std::uint16_t inUnit(double metres, drivers::srf02::Unit unit) const;

    Srf02Config config_;
    std::optional<std::uint8_t> first_;  // the address byte of a pair in progress
    double first_t_ = 0;
    int change_step_ = 0;  // 0..3: how much of the address-change sequence has arrived
    double range_ = std::numeric_limits<double>::quiet_NaN();
    std::optional<Ranging> ranging_;
    std::uint16_t result_ = 0;  // the latest completed ranging
    drivers::srf02::Unit result_unit_ = drivers::srf02::Unit::Centimetres;
    std::uint64_t commands_ = 0;
    std::uint64_t rangings_ = 0;
};

}  // namespace kestrel::sim::devices
