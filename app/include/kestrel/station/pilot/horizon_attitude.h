// The TEL attitude as the artificial horizon wants it. TEL (and the onboard simulator,
// onboard/sensors/include/kestrel/sensors/frames.h) uses pitch > 0 = nose DOWN; the horizon widget
// uses the aviation convention, pitch > 0 = nose UP (widgets/README.md). Roll agrees in both (> 0 =
// right wing down); yaw is passed through (degrees, anticlockwise from +x). Pure, any thread.
#pragma once

#include "kestrel/protocol/telemetry.h"

namespace kestrel::station {

struct HorizonAttitude {
    double roll_deg = 0;
    double pitch_deg = 0;  // aviation: nose up positive
    double yaw_deg = 0;
};

inline HorizonAttitude horizonAttitude(const rllc::Telemetry& tel) {
    return {tel.roll, -tel.pitch, tel.yaw};
}

}  // namespace kestrel::station
