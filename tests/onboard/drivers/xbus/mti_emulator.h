// MtiEmulator: an emulated XSens MTi behind a pseudo-terminal, for the I/O tests. The test (this
// object) holds the master side; the driver opens slavePath(). A thread feeds what the driver
// sends to the simulator's MtiModel (onboard/sim/devices: it answers GoToConfig, ReqDID,
// ReqProductCode, ReqFWRev, SetOutputConfiguration and GoToMeasurement as a device does), then,
// while the model measures, asks it for an MTData2 every 1/rate_hz with fixed values (kRollDeg...)
// in the configured items. Failure modes: silent (no answers), an Error code instead of the
// OutputConfiguration, streaming paused, bytes injected into the stream, the master closed (an
// unplug). Every wait in the thread is a poll of at most 5 ms; the destructor joins promptly.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "kestrel/sim/devices/mti_model.h"
#include "pty_master.h"

namespace kestrel::drivers::xbus::testing {

inline constexpr float kRollDeg = 10.f, kPitchDeg = -5.f, kYawDeg = 45.f;
inline constexpr float kAcc[3] = {0.125f, -0.25f, 9.8125f};
inline constexpr float kGyro[3] = {0.015625f, 0.03125f, -0.0625f};
inline constexpr std::uint32_t kDeviceId = 0x037003F2;

class MtiEmulator {
  public:
    MtiEmulator();  // throws std::runtime_error when no pty can be made (the test fails)
    ~MtiEmulator();
    MtiEmulator(const MtiEmulator&) = delete;
    MtiEmulator& operator=(const MtiEmulator&) = delete;

    const std::string& slavePath() const { return pty_.slavePath(); }
    // Every byte sent to the driver / read from it so far (any thread).
    std::vector<std::uint8_t> wireWritten() const { return pty_.wireWritten(); }
    std::vector<std::uint8_t> wireRead() const { return pty_.wireRead(); }

    std::atomic<bool> answer{true};            // false: never replies
    std::atomic<bool> streaming{true};         // false: measurement mode sends nothing
    std::atomic<int> error_on_set_output{-1};  // >= 0: that Error code instead of the Ack
    std::atomic<double> rate_hz{100};

    std::atomic<int> measurement_entries{0};  // GoToMeasurement answered
    std::atomic<int> samples_sent{0};

    // Written to the master before the next sample (garbage, a corrupt frame).
    void inject(std::vector<std::uint8_t> bytes);
    // The unplug: stops the thread and closes the master; the slave path goes away.
    void unplug();

  private:
    void run();

    kestrel::testing::PtyMaster pty_;
    sim::devices::MtiModel model_;  // used by the thread only
    std::atomic<bool> quit_{false};
    std::mutex inject_mutex_;
    std::vector<std::uint8_t> injected_;
    std::thread thread_;
};

}  // namespace kestrel::drivers::xbus::testing
