#!/usr/bin/env bash
# Runs Kestrel's libFuzzer targets (tests/fuzz) under ASan+UBSan, each for N minutes.
#
#   scripts/fuzz.sh [-t MINUTES] [-j PARALLEL] [-b BUILD_DIR] [-m] [TARGET...]
#
#   -t MINUTES   time per target (default 10)
#   -j PARALLEL  targets run at once (default 1; each uses one core)
#   -b DIR       build folder configured with the `fuzz` preset (default build-fuzz; built here)
#   -m           afterwards, merge inputs that add coverage into tests/fuzz/corpus/<target>/
#   TARGET       rllc blackbox mission scenario carmen xbus srf02 scip2 mavlink (default: all)
#
# Needs clang and libFuzzer (Debian: clang, libclang-rt-14-dev). The seed corpus in
# tests/fuzz/corpus/<target>/ is read, never written (unless -m); the growing corpus and any
# finding go to BUILD_DIR/fuzz-work/<target>/. Prints one line per target and exits 1 if any
# target found something (crash-*, leak-*, timeout-*, oom-* files are listed with the command
# that reproduces them). A finding, once fixed, is kept as tests/fuzz/regressions/<target>/<name>
# so the ctest replay (GCC build) checks it forever.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
minutes=10
parallel=1
build="$root/build-fuzz"
merge=0
while getopts "t:j:b:mh" opt; do
    case $opt in
        t) minutes=$OPTARG ;;
        j) parallel=$OPTARG ;;
        b) build=$(realpath -m "$OPTARG") ;;
        m) merge=1 ;;
        h) sed -n '2,20p' "$0"; exit 0 ;;
        *) exit 2 ;;
    esac
done
shift $((OPTIND - 1))
all=(rllc blackbox mission scenario carmen xbus srf02 scip2 mavlink)
targets=("${@:-${all[@]}}")
for t in "${targets[@]}"; do
    [[ " ${all[*]} " == *" $t "* ]] || { echo "fuzz.sh: unknown target '$t' (${all[*]})" >&2; exit 2; }
done
[[ $minutes =~ ^[0-9]+([.][0-9]+)?$ ]] || { echo "fuzz.sh: -t needs minutes" >&2; exit 2; }
seconds=$(awk -v m="$minutes" 'BEGIN { printf "%d", m * 60 }')

if [[ ! -f "$build/CMakeCache.txt" ]]; then
    if [[ "$build" == "$root/build-fuzz" ]]; then
        cmake --preset fuzz -S "$root" >/dev/null
    else
        echo "fuzz.sh: $build is not configured (cmake --preset fuzz)" >&2; exit 2
    fi
fi
if ! cmake --build "$build" -j"$(nproc)" --target "${targets[@]/#/fuzz_}" >"$build/fuzz-build.log" 2>&1; then
    tail -40 "$build/fuzz-build.log" >&2
    echo "fuzz.sh: building the targets failed (log: $build/fuzz-build.log)" >&2
    exit 2
fi

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

run_one() {
    local t=$1
    local work="$build/fuzz-work/$t"
    mkdir -p "$work/corpus" "$work/artifacts"
    local log="$work/fuzz.log"
    # -timeout: one input may take at most 10 s; -rss_limit_mb: 2 GiB per process.
    set +e
    "$build/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
        -print_final_stats=1 -artifact_prefix="$work/artifacts/" \
        "$work/corpus" "$root/tests/fuzz/corpus/$t" >"$log" 2>&1
    local rc=$?
    set -e
    local execs cov corpus
    execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || true)
    cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || true)
    corpus=$(find "$work/corpus" -type f | wc -l)
    local findings
    findings=$(find "$work/artifacts" -type f \( -name 'crash-*' -o -name 'leak-*' \
        -o -name 'timeout-*' -o -name 'oom-*' \) | sort)
    if [[ -n "$findings" || $rc -ne 0 ]]; then
        echo "$t: FINDING after ${minutes} min (exit $rc, ${execs:-?} runs, cov ${cov:-?}); log: $log"
        for f in $findings; do
            echo "    $f  (reproduce: $build/tests/fuzz/fuzz_$t $f)"
        done
        return 1
    fi
    echo "$t: clean, ${minutes} min, ${execs:-?} runs, cov ${cov:-?}, corpus $corpus (+seed)"
    if [[ $merge -eq 1 ]]; then
        "$build/tests/fuzz/fuzz_$t" -merge=1 "$root/tests/fuzz/corpus/$t" "$work/corpus" \
            >>"$log" 2>&1
    fi
}

status=0
pids=()
for t in "${targets[@]}"; do
    run_one "$t" &
    pids+=($!)
    if (( ${#pids[@]} >= parallel )); then
        wait "${pids[0]}" || status=1
        pids=("${pids[@]:1}")
    fi
done
for p in "${pids[@]}"; do
    wait "$p" || status=1
done
exit $status
