// MtiModel: the sensor side of an XSens MTi-G-710 speaking Xbus, fed with the simulator's IMU
// samples. Pure: bytes in, bytes out, times passed in (s); no I/O, no clock.
//
// Requests (frames through the driver's own StreamDecoder; damaged frames are dropped as the
// device drops them):
//   GoToConfig              GoToConfigAck; leaves measurement
//   ReqDID                  DeviceID (4 bytes, MtiIdentity::device_id)
//   ReqProductCode          ProductCode (MtiIdentity::product_code)
//   ReqFWRev                FirmwareRev (major, minor, revision)
//   SetOutputConfiguration  OutputConfiguration echoing the entries, which are recorded; an
//                           empty list reports the current configuration. An entry this model
//                           cannot produce (another type, or a non-ENU orientation) is refused
//                           with Error InvalidParameter (a real MTi would accept more types)
//   GoToMeasurement         GoToMeasurementAck; sample() then produces MTData2
//   WakeUpAck               nothing (the host's answer to a WakeUp)
//   anything else, or a configuration request while measuring: Error InvalidMessage
// SetBaudrate is not emulated (Kestrel's driver never sends it): Error InvalidMessage.
// Output (sample()): one MTData2 per sample when at least 1/rate has passed since the last one,
// rate = the highest configured rate below kMaxRate (items at kMaxRate ride along), every
// configured item in the configured order and precision:
//   PacketCounter (+1 per packet), SampleTimeFine (round(t·10000) mod 2^32), SampleTimeCoarse
//   (floor(t)), StatusWord (0x00000003: self-test and filter valid), EulerAngles (roll, pitch,
//   yaw in degrees) or Quaternion (the same ZYX angles), Acceleration (m/s²) and RateOfTurn
//   (rad/s), all in the sensor frame = Kestrel's body frame, orientation in ENU: the exact inverse
//   of the driver's imu_conversion.h (the emulated device's "East" is the sim's world +x).
// Not thread-safe: one thread calls everything.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "kestrel/drivers/xbus/device_info.h"
#include "kestrel/drivers/xbus/output_config.h"
#include "kestrel/drivers/xbus/stream_decoder.h"
#include "kestrel/sensors/samples.h"

namespace kestrel::sim::devices {

struct MtiIdentity {
    std::uint32_t device_id = 0x037003F2;
    std::string product_code = "MTi-G-710-2A8G4";
    drivers::xbus::FirmwareRevision firmware{1, 8, 2, {}, {}};
};

class MtiModel {
  public:
    explicit MtiModel(MtiIdentity id = {});

    // Host bytes arriving at time t; returns the replies (whole frames).
    std::vector<std::uint8_t> receive(std::span<const std::uint8_t> host_bytes, double t);
    // The MTData2 frame for this sample (sample.t = the sample's time), or nothing when not
    // measuring, when no rated item is configured, or when the configured rate skips it.
    std::vector<std::uint8_t> sample(const sensors::ImuSample& sample);

    bool measuring() const { return measuring_; }
    const std::vector<drivers::xbus::OutputConfigEntry>& outputConfiguration() const {
        return config_;
    }
    std::uint64_t commands() const { return commands_; }    // frames received and answered
    std::uint64_t samplesSent() const { return samples_; }  // MTData2 produced
    const drivers::xbus::StreamDecoderStats& decoderStats() const { return decoder_.stats(); }

  private:
    std::vector<std::uint8_t> handle(std::uint8_t mid, const std::vector<std::uint8_t>& data);

    MtiIdentity id_;
    drivers::xbus::StreamDecoder decoder_;
    std::vector<drivers::xbus::OutputConfigEntry> config_;
    bool measuring_ = false;
    std::uint16_t counter_ = 0;
    double next_sample_t_ = -1e300;
    std::uint64_t commands_ = 0;
    std::uint64_t samples_ = 0;
};

}  // namespace kestrel::sim::devices
