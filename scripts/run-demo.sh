#!/usr/bin/env bash
# run-demo.sh BUILD_DIR [SCENARIO]: what `./kestrel run` does after building.
# With a display: kestrel-station --sim SCENARIO (the station starts kestrel-onboard itself).
# Without one: says so and runs the default demo headless, writing its results to out/demo/.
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
duration="${KESTREL_DEMO_SECONDS:-20}"
echo "kestrel: no display (DISPLAY and WAYLAND_DISPLAY are unset): running the demo headless." >&2
echo "kestrel: kestrel-onboard --sim $scenario for ${duration} s; log in $out/onboard.log" >&2
set +e
"$bin/kestrel-onboard" --sim "$scenario" --listen 127.0.0.1:0 --key-file "$out/rllc.key" \
    --duration "$duration" >"$out/onboard.stdout" 2>"$out/onboard.log"
rc=$?
set -e
echo "kestrel: kestrel-onboard exited with code $rc. Its summary:" >&2
tail -n 15 "$out/onboard.log" >&2
echo "kestrel: results in $out/ (onboard.log, onboard.stdout)" >&2
exit $rc
