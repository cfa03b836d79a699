#!/usr/bin/env bash
# run-demo.sh BUILD_DIR [SCENARIO]: what `./kestrel run` does after building.
# With a display: kestrel-station --sim SCENARIO (the station starts kestrel-onboard itself).
# Without one: says so and flies the seed's full-system mission headless (the whole stack),
# writing its results to out/demo/.
set -euo pipefail
build_dir="$1"; shift
scenario="${1:-arena}"
bin="$build_dir/bin"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
    echo "kestrel: starting kestrel-station --sim $scenario (it starts kestrel-onboard itself)" >&2
    exec "$bin/kestrel-station" --sim "$scenario"
fi

out="$here/out/demo"
mkdir -p "$out"
seed="${KESTREL_DEMO_SEED:-1}"
mission="$here/resources/missions/thesis-full.rllc"
echo "kestrel: no display (DISPLAY and WAYLAND_DISPLAY are unset): flying the demo headless." >&2
echo "kestrel: the seed's full-system mission ($mission) in '$scenario', seed $seed, whole" >&2
echo "kestrel: stack (simulator, SLAM, flight control), as fast as this machine allows..." >&2
set +e
"$bin/kestrel-onboard" --sim "$scenario" --mission "$mission" --headless --speed max \
    --seed "$seed" --key-file "$out/rllc.key" --report "$out/report.json" \
    --blackbox "$out/blackbox" \
    >"$out/summary.txt" 2>"$out/onboard.log"
rc=$?
set -e
cat "$out/summary.txt"
echo "kestrel: kestrel-onboard exited with code $rc (0 = mission completed)." >&2
echo "kestrel: results in $out/: summary.txt (the seed's Table 7.1 form), report.json," >&2
echo "kestrel: onboard.log (every message of the flight), blackbox/ (the flight log:" >&2
echo "kestrel: kestrel-tool log-info|export, or the sqlite3 shell)." >&2
exit $rc
