#include "kestrel/drivers/xbus/imu_replay.h"

#include "kestrel/drivers/xbus/imu_conversion.h"
#include "kestrel/drivers/xbus/message.h"
#include "kestrel/drivers/xbus/mtdata2.h"

namespace kestrel::drivers::xbus {

void ImuReplay::sent(std::span<const std::uint8_t> bytes, double) {
    // The driver writes whole frames; a decoder keeps it right if one came in two writes.
    for (const Message& m : tx_.feed(bytes))
        if (m.mid == mid::kGoToConfig) measuring_ = false;
}

std::vector<sensors::ImuSample> ImuReplay::received(std::span<const std::uint8_t> bytes, double t) {
    std::vector<sensors::ImuSample> out;
    for (const Message& m : rx_.feed(bytes)) {
        ++stats_.messages;
        if (m.mid == mid::kGoToMeasurementAck) {
            measuring_ = true;
            ++stats_.measurements;
        } else if (m.mid == mid::kWakeUp) {
            measuring_ = false;
        } else if (m.mid == mid::kMtData2) {
            if (!measuring_) {
                ++stats_.outside;
                continue;
            }
            const auto parsed = parseMtData2(m.data);
            const auto conversion = parsed.data ? toImuSample(*parsed.data, t) : ImuConversion{};
            if (!conversion.sample) {
                ++stats_.bad_mtdata2;
                continue;
            }
            ++stats_.samples;
            out.push_back(*conversion.sample);
        }
    }
    return out;
}

}  // namespace kestrel::drivers::xbus
