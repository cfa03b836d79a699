#!/bin/bash
# The mission report from a real simulated flight's black-box log, headless (issue 8 §3):
# kestrel-onboard flies a short mission and records it; kestrel-station --report turns the log
# into the report's files, with no display.
# Usage: report_from_sim.sh KESTREL_ONBOARD KESTREL_STATION MISSION WORKDIR
set -euo pipefail
onboard=$1 station=$2 mission=$3 work=$4
rm -rf "$work" && mkdir -p "$work/logs"
"$onboard" --sim arena --mission "$mission" --headless --speed max --seed 3 \
    --blackbox "$work/logs" --report "$work/flight.json" > "$work/onboard.txt" 2>&1
log=$(ls "$work"/logs/*.kbb)
env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM "$station" --report "$log" -o "$work/report" \
    > "$work/report.txt" 2>&1 || { cat "$work/report.txt"; exit 1; }
for f in summary.txt summary.json position.png plan.png deviation.png slam.png velocity.png report.pdf; do
    [ -s "$work/report/$f" ] || { echo "missing or empty: $f"; cat "$work/report.txt"; exit 1; }
done
grep -q '"has_truth": true' "$work/report/summary.json" || { echo "no truth in summary"; exit 1; }
grep -q 'ended cleanly' "$work/report/summary.txt" || { echo "log not complete"; cat "$work/report/summary.txt"; exit 1; }
# The hop flies: some flight time, SLAM fixes.
python3 - "$work/report/summary.json" "$work/flight.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
f = json.load(open(sys.argv[2]))
assert s["flight_time_s"] > 5, s
assert s["slam_fixes"] > 100, s
assert s["rmse_target_m"] is not None and s["max_drift_m"] is not None, s
assert s["cloud_points"] > 1000, s
# The station's report of the log and the daemon's report of the flight: the same scans, the same
# percentile definition (protocol/percentile.h), so the same SLAM update figures (the daemon's
# rounded to 3 decimals).
assert s["slam_update_recorded"] == f["slam_scans"], (s, f)
for station, daemon in (("slam_update_median_ms", "slam_update_ms_median"),
                        ("slam_update_p99_ms", "slam_update_ms_p99")):
    assert abs(s[station] - f[daemon]) <= 0.0005 + 1e-9, (station, s[station], f[daemon])
PY
echo "report ok"
