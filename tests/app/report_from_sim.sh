#!/bin/bash
# The mission report from a real simulated flight's black-box log, headless (issue 8 §3):
# kestrel-onboard flies a short mission and records it; kestrel-station --report turns the log
# into the report's files, with no display.
# Then the same for FAULT_MISSION (a scheduled sensor timeout): the daemon's --report and the
# station's report of the log list the same failsafes, at the same times, and a flight with
# none says none in both (issue 23 §1).
# Usage: report_from_sim.sh KESTREL_ONBOARD KESTREL_STATION MISSION WORKDIR [FAULT_MISSION]
set -euo pipefail
onboard=$1 station=$2 mission=$3 work=$4 fault_mission=${5:-}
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
# Table 7.1's figures by one definition (armed; the error at the recorded IMU frames): the same
# to the daemon's rounding (2 decimals for times, 4 for metres).
assert abs(s["flight_time_s"] - f["flight_time_s"]) <= 0.005 + 1e-9, (s["flight_time_s"], f["flight_time_s"])
for key in ("rmse_target_m", "max_drift_m", "slam_ate_rmse_m"):
    assert abs(s[key] - f[key]) <= 0.00005 + 1e-9, (key, s[key], f[key])
for station, daemon in (("slam_update_median_ms", "slam_update_ms_median"),
                        ("slam_update_p99_ms", "slam_update_ms_p99")):
    assert abs(s[station] - f[daemon]) <= 0.0005 + 1e-9, (station, s[station], f[daemon])
PY
# Failsafes: the hop has none, in both reports.
failsafes_agree() {
    python3 - "$1" "$2" "$3" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
f = json.load(open(sys.argv[2]))
want = sys.argv[3].split() if sys.argv[3] else []
assert s["failsafes"] == f["failsafes"], (s["failsafes"], f["failsafes"])
for name in want:
    assert name in f["failsafes"], (name, f["failsafes"])
if not want:
    assert f["failsafes"] == [] and s["failsafe_events"] == [] and f["failsafe_events"] == [], (s, f)
assert len(s["failsafe_events"]) == len(f["failsafe_events"]), (s["failsafe_events"], f["failsafe_events"])
for a, b in zip(s["failsafe_events"], f["failsafe_events"]):
    assert a["name"] == b["name"] and a["one_shot"] == b["one_shot"], (a, b)
    # The daemon's figures are rounded to 2 decimals; one control cycle apart at most.
    assert abs(a["t_s"] - b["t_s"]) <= 0.03, (a, b)
    assert abs(a["duration_s"] - b["duration_s"]) <= 0.03, (a, b)
PY
}
failsafes_agree "$work/report/summary.json" "$work/flight.json" ""
grep -q '^failsafes in flight: none' "$work/report/summary.txt" ||
    { echo "the hop's report lists a failsafe"; cat "$work/report/summary.txt"; exit 1; }
grep -q 'failsafes: none' "$work/onboard.txt" ||
    { echo "the daemon's report of the hop lists a failsafe"; cat "$work/onboard.txt"; exit 1; }

if [ -n "$fault_mission" ]; then
    mkdir -p "$work/fault/logs"
    "$onboard" --sim arena --mission "$fault_mission" --headless --speed max --seed 3 \
        --blackbox "$work/fault/logs" --report "$work/fault/flight.json" > "$work/fault/onboard.txt" 2>&1
    # The flight's log is the first; landing opens the next, "-2" when in the same second,
    # which plain name order puts first.
    log=$(ls -tr "$work"/fault/logs/*.kbb | head -1)
    env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM "$station" --report "$log" \
        -o "$work/fault/report" > "$work/fault/report.txt" 2>&1 || { cat "$work/fault/report.txt"; exit 1; }
    failsafes_agree "$work/fault/report/summary.json" "$work/fault/flight.json" "sonar_timeout" ||
        { cat "$work/fault/report/summary.txt" "$work/fault/onboard.txt"; exit 1; }
fi
echo "report ok"
