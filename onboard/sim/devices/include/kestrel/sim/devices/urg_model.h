// UrgModel: the sensor side of a Hokuyo UTM-30LX speaking SCIP 2.0, fed with the simulator's
// scans. Pure: bytes in, bytes out, times passed in (s, the simulator's clock); no I/O, no clock.
//
// Commands (host lines end in LF, CR or CR LF; split and merged lines are reassembled):
//   VV PP II BM QT RS          answered with status 00 (BM: 02 when the laser is already on)
//   SCIP2.0                    0E: already in SCIP 2.0 (00 would be the switch from SCIP 1.1)
//   MD/MS/ME                   00 at once; then one reply (status 99) per published scan, `count`
//                              scans (00 = until QT/RS), `interval` scans skipped between two
//                              sent; switches the laser on as the real sensor does (§8.1; the
//                              URG wiki: "MD, MS light the laser automatically"), and off after
//                              the last of N scans
//   GD/GS/GE                   the last published scan at once, status 00; 10 when the laser is
//                              off (BM first)
//   anything else              the status parseHostCommand gives (0C, 0E, 0G, 0H, 01..07)
// Scan values: NaN -> 1 (UTM-30LX "no object in range"), < DMIN -> 2 ("too near"), > DMAX (or
// > 4095 for the 2-character MS/GS) -> 1, else mm rounded. A cluster sends the minimum of its
// valid ranges, or the first step's error code when none is valid. ME/GE intensities are the
// constant UrgOptions::intensity: the simulator has none.
// Timing (the real sensor's, C-42-03320B 8.1): the sim's scan is one instant at scan.t; the
// sensor stamps a sweep with its timer at step 0, which is scan.t − midSweepOffset(request), so
// that the driver's toLidarScan puts the sweep's middle back at scan.t; the reply leaves after the
// last requested step: it is DUE at stamp + end_step·(60/SCAN)/ARES. Timer = (round(t·1000) +
// timer_offset_ms) mod 2^24 (ms; the offset makes the sensor clock differ from the host's).
// Steps: sim beam i is sensor step i (AMIN 0, AMAX beams − 1), see geometryFor().
// Not thread-safe: one thread calls everything.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kestrel/drivers/scip2/command_parser.h"
#include "kestrel/drivers/scip2/info.h"
#include "kestrel/drivers/scip2/scan.h"
#include "kestrel/sensors/samples.h"
#include "kestrel/sim/lidar.h"

namespace kestrel::sim::devices {

// What VV reports.
struct UrgIdentity {
    std::string vendor = "Hokuyo Automatic Co.,Ltd.";
    std::string product = "SOKUIKI Sensor TOP-URG UTM-30LX";
    std::string firmware = "1.19.03 (Kestrel emulator)";
    std::string protocol = "SCIP 2.0";
    std::string serial = "H0000001";
};

struct UrgOptions {
    std::int64_t timer_offset_ms = 0;  // added to the sensor timer (sensor clock != host clock)
    std::uint32_t intensity = 1000;    // ME/GE intensity of every step (sensor units)
};

// The PP geometry that maps the sim's beams onto sensor steps: ARES = round(2π/bearing_step),
// AFRT = round(−first_bearing/bearing_step) (so step k's bearing (k − AFRT)·2π/ARES is the sim's
// beam k when first_bearing is a multiple of the step, as for the defaults), AMIN 0,
// AMAX beams − 1, DMIN 23 mm, DMAX 60000 mm (the UTM-30LX's), SCAN = round(rate_hz·60) rpm.
drivers::scip2::ScanGeometry geometryFor(const sim::LidarConfig& config);

class UrgModel {
  public:
    explicit UrgModel(UrgIdentity id, drivers::scip2::ScanGeometry g, UrgOptions options = {});

    // Host bytes arriving at time t; returns the immediate replies.
    std::string receive(std::string_view host_bytes, double t);
    // A new sweep of the sim (scan.t = the sweep's instant): queues the reply of the active
    // MD/MS/ME (due after the sweep), keeps it for GD/GS/GE. Beams beyond the geometry's steps
    // are ignored; missing beams are sent as "no object".
    void publish(const sensors::LidarScan& scan);
    // The replies due at time t, in due order.
    std::string due(double t);

    bool laserOn() const { return laser_on_; }
    bool streaming() const { return multi_.has_value(); }
    const drivers::scip2::ScanGeometry& geometry() const { return geometry_; }
    std::uint64_t commands() const { return commands_; }     // complete command lines received
    std::uint64_t scansSent() const { return scans_sent_; }  // scan replies handed out
    // The 24-bit timer at time t.
    std::uint32_t timerAt(double t) const;

  private:
    struct Pending {
        double due = 0;
        std::string bytes;
    };
    std::string handleLine(const std::string& line, double t);
    drivers::scip2::Scan buildScan(const drivers::scip2::HostCommand& command,
                                   const sensors::LidarScan& scan, double* stamp_time) const;
    std::uint32_t encodeRange(float range_m, drivers::scip2::ScanEncoding encoding) const;

    UrgIdentity id_;
    drivers::scip2::ScanGeometry geometry_;
    UrgOptions options_;
    std::string line_;
    bool discarding_ = false;  // an overlong line: skip to its terminator
    bool laser_on_ = false;
    std::optional<drivers::scip2::HostCommand> multi_;  // the active MD/MS/ME
    int remaining_ = 0;                                 // scans still to send (count > 0)
    int skipped_ = 0;                                   // scans skipped since the last sent
    std::optional<sensors::LidarScan> last_;
    std::vector<Pending> pending_;
    std::uint64_t commands_ = 0;
    std::uint64_t scans_sent_ = 0;
};

}  // namespace kestrel::sim::devices
