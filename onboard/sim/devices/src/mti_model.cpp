#include "kestrel/sim/devices/mti_model.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

#include "kestrel/drivers/xbus/data_id.h"
#include "kestrel/drivers/xbus/encoder.h"
#include "kestrel/drivers/xbus/error_message.h"
#include "kestrel/drivers/xbus/message.h"

namespace kestrel::sim::devices {
namespace xbus = drivers::xbus;
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr std::uint32_t kStatusOk = 0x00000003;  // bit 0 self-test, bit 1 filter valid

void putBe(std::vector<std::uint8_t>& out, std::uint64_t v, int bytes) {
    for (int s = 8 * (bytes - 1); s >= 0; s -= 8)
        out.push_back(static_cast<std::uint8_t>(v >> s));
}

// One value in the item's precision (mtdata2.h): the inverse of the parser's decoding.
void putValue(std::vector<std::uint8_t>& out, double v, xbus::Precision p) {
    switch (p) {
        case xbus::Precision::Float32: {
            const float f = static_cast<float>(v);
            std::uint32_t u = 0;
            std::memcpy(&u, &f, 4);
            putBe(out, u, 4);
            break;
        }
        case xbus::Precision::Float64: {
            std::uint64_t u = 0;
            std::memcpy(&u, &v, 8);
            putBe(out, u, 8);
            break;
        }
        case xbus::Precision::Fp1220: {
            const auto x = static_cast<std::int32_t>(std::llround(v * 1048576.0));
            putBe(out, static_cast<std::uint32_t>(x), 4);
            break;
        }
        case xbus::Precision::Fp1632: {
            // 48 bits: the 32-bit fraction first, then the signed 16-bit integer part.
            const std::int64_t x = std::llround(v * 4294967296.0);
            putBe(out, static_cast<std::uint32_t>(x & 0xFFFFFFFF), 4);
            putBe(out, static_cast<std::uint16_t>(static_cast<std::int16_t>(x >> 32)), 2);
            break;
        }
    }
}

void putFloatItem(std::vector<std::uint8_t>& out, std::uint16_t id,
                  std::initializer_list<double> values) {
    const auto p = xbus::precisionOf(id);
    putBe(out, id, 2);
    out.push_back(static_cast<std::uint8_t>(values.size() * xbus::bytesPerValue(p)));
    for (const double v : values)
        putValue(out, v, p);
}

bool producible(std::uint16_t id) {
    switch (xbus::fullType(id)) {
        case xbus::xdi::kPacketCounter:
        case xbus::xdi::kSampleTimeFine:
        case xbus::xdi::kSampleTimeCoarse:
        case xbus::xdi::kStatusWord:
            return (id & 0x000F) == 0;
        case xbus::xdi::kQuaternion:
        case xbus::xdi::kEulerAngles:
            return xbus::coordinatesOf(id) == xbus::CoordinateSystem::EastNorthUp;
        case xbus::xdi::kAcceleration:
        case xbus::xdi::kRateOfTurn:
            // Sensor-frame items: the coordinate bits do not apply; keep them 0.
            return (id & xbus::xdi::kCoordinateMask) == 0;
        default:
            return false;
    }
}

std::vector<std::uint8_t> errorFrame(std::uint8_t code) {
    return xbus::encode(xbus::mid::kError, std::vector<std::uint8_t>{code});
}

}  // namespace

MtiModel::MtiModel(MtiIdentity id) : id_(std::move(id)) {}

std::vector<std::uint8_t> MtiModel::receive(std::span<const std::uint8_t> host_bytes, double) {
    std::vector<std::uint8_t> out;
    for (const auto& m : decoder_.feed(host_bytes)) {
        const auto reply = handle(m.mid, m.data);
        out.insert(out.end(), reply.begin(), reply.end());
    }
    return out;
}

std::vector<std::uint8_t> MtiModel::handle(std::uint8_t request,
                                           const std::vector<std::uint8_t>& data) {
    ++commands_;
    using namespace xbus::mid;
    switch (request) {
        case kGoToConfig:
            measuring_ = false;
            return xbus::encode(kGoToConfigAck);
        case kGoToMeasurement:
            if (!measuring_) next_sample_t_ = -1e300;
            measuring_ = true;
            return xbus::encode(kGoToMeasurementAck);
        case kWakeUpAck:
            return {};
        default:
            break;
    }
    // The remaining requests are configuration-mode requests.
    if (measuring_) return errorFrame(xbus::error_code::kInvalidMessage);
    switch (request) {
        case kReqDid: {
            std::vector<std::uint8_t> d;
            putBe(d, id_.device_id, 4);
            return xbus::encode(kDeviceId, d);
        }
        case kReqProductCode:
            return xbus::encode(kProductCode, std::vector<std::uint8_t>(id_.product_code.begin(),
                                                                        id_.product_code.end()));
        case kReqFwRev:
            return xbus::encode(kFirmwareRev,
                                std::vector<std::uint8_t>{id_.firmware.major, id_.firmware.minor,
                                                          id_.firmware.revision});
        case kSetOutputConfiguration: {
            const auto parse = xbus::parseOutputConfig(data);
            if (parse.error) return errorFrame(xbus::error_code::kInvalidParameter);
            if (!parse.entries.empty()) {
                for (const auto& e : parse.entries)
                    if (!producible(e.data_id))
                        return errorFrame(xbus::error_code::kInvalidParameter);
                config_ = parse.entries;
            }
            return xbus::encode(kOutputConfiguration, xbus::outputConfigPayload(config_));
        }
        default:
            return errorFrame(xbus::error_code::kInvalidMessage);
    }
}

std::vector<std::uint8_t> MtiModel::sample(const sensors::ImuSample& s) {
    if (!measuring_) return {};
    std::uint16_t rate = 0;
    for (const auto& e : config_)
        if (e.rate != xbus::kMaxRate && e.rate != 0) rate = std::max(rate, e.rate);
    if (rate == 0) return {};
    // A small tolerance: the sim's sample times are multiples of its step, not exact periods.
    if (s.t < next_sample_t_ - 1e-6) return {};
    const double period = 1.0 / rate;
    if (next_sample_t_ + period < s.t) next_sample_t_ = s.t;  // first or after a gap: new grid
    next_sample_t_ += period;

    std::vector<std::uint8_t> d;
    for (const auto& e : config_) {
        const std::uint16_t id = e.data_id;
        switch (xbus::fullType(id)) {
            case xbus::xdi::kPacketCounter:
                putBe(d, id, 2);
                d.push_back(2);
                putBe(d, counter_, 2);
                break;
            case xbus::xdi::kSampleTimeFine: {
                putBe(d, id, 2);
                d.push_back(4);
                const auto ticks = static_cast<std::uint64_t>(std::llround(s.t * 10000.0));
                putBe(d, ticks & 0xFFFFFFFF, 4);
                break;
            }
            case xbus::xdi::kSampleTimeCoarse:
                putBe(d, id, 2);
                d.push_back(4);
                putBe(d, static_cast<std::uint32_t>(std::max(0.0, std::floor(s.t))), 4);
                break;
            case xbus::xdi::kStatusWord:
                putBe(d, id, 2);
                d.push_back(4);
                putBe(d, kStatusOk, 4);
                break;
            case xbus::xdi::kEulerAngles:
                putFloatItem(d, id, {s.roll * kRadToDeg, s.pitch * kRadToDeg, s.yaw * kRadToDeg});
                break;
            case xbus::xdi::kQuaternion: {
                // ZYX (yaw, pitch, roll): the inverse of imu_conversion.cpp's extraction.
                const double cr = std::cos(s.roll / 2), sr = std::sin(s.roll / 2);
                const double cp = std::cos(s.pitch / 2), sp = std::sin(s.pitch / 2);
                const double cy = std::cos(s.yaw / 2), sy = std::sin(s.yaw / 2);
                putFloatItem(d, id,
                             {cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy,
                              cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy});
                break;
            }
            case xbus::xdi::kAcceleration:
                putFloatItem(d, id, {s.ax, s.ay, s.az});
                break;
            case xbus::xdi::kRateOfTurn:
                putFloatItem(d, id, {s.gx, s.gy, s.gz});
                break;
            default:
                break;  // refused by SetOutputConfiguration: never configured
        }
    }
    ++counter_;
    ++samples_;
    return xbus::encode(xbus::mid::kMtData2, d);
}

}  // namespace kestrel::sim::devices
