// Srf02Emulator: an emulated SRF02 (serial mode) behind a pseudo-terminal, for the I/O tests. The
// test (this object) holds the master side; the driver opens slavePath(). A thread feeds the
// driver's bytes to the simulator's Srf02Model (onboard/sim/devices), whose range is set to the
// next value of the script (cm, cycling) before each ranging command for its address; the model
// answers RangeCentimetresAutoTx (0x54) after its ranging time, `delay_ms` as read when the
// thread starts, with that value (high byte first). Failure modes: silent (no answers), bytes
// injected, the master closed (an unplug). Every wait in the thread is a poll of at most 2 ms;
// the destructor joins promptly.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "pty_master.h"

namespace kestrel::drivers::srf02::testing {

class Srf02Emulator {
  public:
    // throws std::runtime_error when no pty can be made (the test fails)
    explicit Srf02Emulator(std::vector<std::uint16_t> script, std::uint8_t address = 0);
    ~Srf02Emulator();
    Srf02Emulator(const Srf02Emulator&) = delete;
    Srf02Emulator& operator=(const Srf02Emulator&) = delete;

    const std::string& slavePath() const { return pty_.slavePath(); }
    // Every byte sent to the driver / read from it so far (any thread).
    std::vector<std::uint8_t> wireWritten() const { return pty_.wireWritten(); }
    std::vector<std::uint8_t> wireRead() const { return pty_.wireRead(); }

    std::atomic<bool> answer{true};  // false: never replies
    std::atomic<int> delay_ms{5};    // ranging time before the reply (read at construction)
    std::atomic<int> commands{0};    // commands received for this address
    std::atomic<int> replies{0};

    // Written to the master at once (garbage).
    void inject(std::vector<std::uint8_t> bytes);
    // The unplug: stops the thread and closes the master; the slave path goes away.
    void unplug();

  private:
    void run();

    kestrel::testing::PtyMaster pty_;
    std::vector<std::uint16_t> script_;
    std::uint8_t address_;
    std::atomic<bool> quit_{false};
    std::mutex inject_mutex_;
    std::vector<std::uint8_t> injected_;
    std::thread thread_;
};

}  // namespace kestrel::drivers::srf02::testing
