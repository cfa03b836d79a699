#!/bin/bash
# A scripted stand-in for kestrel-tool, for ToolJob's process handling (tests/app/tst_inspector_log):
#   tool_double.sh fail        → one progress line, a stderr line, exit 3
#   tool_double.sh slow        → a progress line every 0.1 s for 60 s (to be cancelled)
#   tool_double.sh ok          → progress 0..2 of 2, a stage, a plain line, exit 0
case "$1" in
    fail) echo "progress 1 4"; echo "kestrel-tool postprocess: the log is damaged" >&2; exit 3 ;;
    slow) for i in $(seq 0 600); do echo "progress $i 600"; sleep 0.1; done ;;
    ok) echo "progress 0 2"; echo "progress 1 2"; echo "progress 2 2"; echo "stage filter";
        echo "postprocess: 2 sweeps"; exit 0 ;;
esac
