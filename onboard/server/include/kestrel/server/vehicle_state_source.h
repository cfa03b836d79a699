// VehicleStateSource: where TEL comes from. The daemon plugs in whatever knows the vehicle's
// state — the flight loop's estimate and targets (simulator or real devices), or, with neither,
// an idle, landed vehicle (VehicleBackend::stateSource(), onboard/daemon/vehicle_backend.h).
//
// Contract: telemetry() returns the current state with `t` in s since the daemon started, the
// position in m (world frame, z up, take-off point origin), attitude in degrees, the current
// target in m, `mode` and `battery` in %, plus any extra keys. It is called by the
// TelemetryBroadcaster on the server's I/O thread at the telemetry rate, so it must be
// thread-safe with respect to the thread that updates the state and must not block (copy a
// snapshot under a short lock, or read atomics). It may throw; the broadcaster then skips the
// tick and reports state=failed in STATUS.
#pragma once

#include "kestrel/protocol/telemetry.h"

namespace kestrel::server {

class VehicleStateSource {
  public:
    virtual ~VehicleStateSource() = default;
    virtual rllc::Telemetry telemetry() const = 0;
};

}  // namespace kestrel::server
