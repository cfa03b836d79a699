#!/usr/bin/env bash
# check_links.sh BINARY PATTERN [REQUIRE_PATTERN]
# Fails if `ldd BINARY` resolves any library matching the extended regex PATTERN
# (e.g. a Qt 5 library in the station, any Qt library in the daemon). With REQUIRE_PATTERN, also
# fails unless some library matches it (proves the check looks at the right binary).
set -u
bin="$1"; forbid="$2"; require="${3:-}"
[ -x "$bin" ] || { echo "not an executable: $bin"; exit 1; }
libs="$(ldd "$bin")" || { echo "ldd failed on $bin"; exit 1; }
bad="$(printf '%s\n' "$libs" | grep -E "$forbid")"
if [ -n "$bad" ]; then
    echo "$(basename "$bin") links forbidden libraries (/$forbid/):"
    printf '%s\n' "$bad"
    exit 1
fi
if [ -n "$require" ] && ! printf '%s\n' "$libs" | grep -qE "$require"; then
    echo "$(basename "$bin") was expected to link /$require/ but does not"
    exit 1
fi
echo "$(basename "$bin"): no library matches /$forbid/ ($(printf '%s\n' "$libs" | wc -l) libraries)"
