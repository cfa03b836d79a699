#!/usr/bin/env bash
# bench.sh BUILD_DIR: runs every benchmark binary the build produced (on demand, never in ctest)
# with their default arguments and prints their figures. Each compares against a baseline measured
# in the same run where it has one.
set -euo pipefail
build_dir="$1"; shift
found=0
for b in "$build_dir"/bench/*; do
    [ -x "$b" ] && [ -f "$b" ] || continue
    found=1
    echo "== $(basename "$b")"
    "$b"
done
[ "$found" = 1 ] || echo "kestrel: no benchmarks built in $build_dir/bench" >&2
