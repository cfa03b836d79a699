#!/usr/bin/env python3
"""Real-time flight with a starved SLAM (issue 17 section 3): the seed's mission flown in real time.

Each run is `kestrel-onboard --sim SCENARIO --mission MISSION --headless --speed 1
--slam-timing realtime --slam-delay D --seed N --report R.json`: SLAM on its own thread never
holds the control loop up, and every scan match takes D ms longer, as on a slow or loaded
companion computer (late fixes, dropped scans). With --load K, K busy processes compete for the
CPU during the runs. With --observer, the daemon serves RLLC as well (no --headless) and a
client like a station is attached for the whole flight: logged in, TEL, MSG, and the SCAN and MAP
streams on. The figures are the flight report's (true position against the setpoint, and the
estimate against it).

  scripts/realtime-figures.py --onboard build/bin/kestrel-onboard [--seeds 1-5]
        [--delays 0,25,50,100] [--jobs 2] [--load 0] [--observer] [--controller kestrel]
        [--sensors simple|honest] [--json OUT]

Targets (kestrel controller): RMSE from target <= 0.10 m and max drift <= 0.30 m on every seed up
to 50 ms; no collision at 100 ms. Exit status 1 when a target is missed, 2 on bad usage.
Python 3 standard library only. Runs in real time: 5 seeds x 4 delays of a 2-minute flight take
about 20 minutes at --jobs 2.
"""

import argparse
import concurrent.futures
import importlib.util
import json
import multiprocessing
import os
import re
import subprocess
import sys
import tempfile


def parse_seeds(text):
    m = re.fullmatch(r"(\d+)-(\d+)", text)
    if m:
        return list(range(int(m.group(1)), int(m.group(2)) + 1))
    return [int(s) for s in text.split(",")]


def burn():
    while True:
        pass


def campaign_module():
    """The fault campaign's RLLC client and daemon runner (scripts/fault-campaign.py)."""
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "fault-campaign.py")
    spec = importlib.util.spec_from_file_location("fault_campaign", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def observed_run(opts, extra, work, tag):
    """The daemon with its server and an attached client; returns (exit status, stderr tail)."""
    fc = campaign_module()
    d = fc.Daemon(opts.onboard, tempfile.mkdtemp(dir=work, prefix=tag), extra, tag=tag,
                  speed="1")
    c = fc.Client(d.port, d.key, "observer")
    for stream in ("scan", "map"):
        c.command(f"STREAM {stream} on")
    rc = d.proc.wait(timeout=1800)
    c.close()
    with open(d.stderr_path) as f:
        return rc, f.read()[-400:]


def figure(value, width):
    """A report figure for the table: null (not measured) is "n/a", never 0."""
    return f"{'n/a':>{width}}" if value is None else f"{value:>{width}.3f}"


def under(value, bound):
    """A figure within its bound; a figure not measured (null) never is."""
    return value is not None and value <= bound


def one_run(opts, seed, delay, work):
    report = os.path.join(work, f"s{seed}_d{delay}.json")
    extra = ["--mission", opts.mission, "--slam-timing", "realtime", "--slam-delay", str(delay),
             "--seed", str(seed), "--controller", opts.controller, "--report", report]
    if opts.controller == "thesis":
        extra += ["--slam", "thesis"]
    if opts.sensors:
        extra += ["--sensors", opts.sensors]
    if opts.observer:
        rc, err = observed_run(opts, extra, work, f"s{seed}_d{delay}")
    else:
        cmd = [opts.onboard, "--sim", opts.scenario, "--headless", "--speed", "1",
               "--no-blackbox"] + extra
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=1800)
        rc, err = p.returncode, p.stderr[-400:]
    row = {"seed": seed, "delay_ms": delay, "exit": rc}
    try:
        with open(report) as f:
            r = json.load(f)
        for k in ("completed", "failure", "collisions", "rmse_target_m", "max_drift_m",
                  "rmse_calculated_m", "max_drift_calculated_m", "slam_ate_rmse_m",
                  "flight_time_s"):
            row[k] = r.get(k)
    except (OSError, ValueError) as e:
        row["error"] = f"no report: {e}; stderr: {err}"
    return row


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--onboard", required=True)
    ap.add_argument("--scenario", default="arena")
    ap.add_argument("--mission", default="resources/missions/thesis-full.rllc")
    ap.add_argument("--controller", default="kestrel", choices=["kestrel", "thesis"])
    ap.add_argument("--sensors", choices=["simple", "honest"],
                    help="the daemon's --sensors: every simulated sensor's model")
    ap.add_argument("--seeds", default="1-5")
    ap.add_argument("--delays", default="0,25,50,100")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--load", type=int, default=0, help="busy processes during the runs")
    ap.add_argument("--observer", action="store_true",
                    help="serve RLLC and attach a client with the SCAN and MAP streams")
    ap.add_argument("--json", help="write the rows as JSON here")
    opts = ap.parse_args()
    if not os.access(opts.onboard, os.X_OK):
        print(f"not an executable: {opts.onboard}", file=sys.stderr)
        return 2
    if opts.observer and opts.scenario != "arena":
        print("--observer flies the arena only (the fault campaign's daemon runner)",
              file=sys.stderr)
        return 2
    seeds = parse_seeds(opts.seeds)
    delays = [int(d) for d in opts.delays.split(",")]
    burners = [multiprocessing.Process(target=burn, daemon=True) for _ in range(opts.load)]
    for b in burners:
        b.start()
    rows = []
    try:
        with tempfile.TemporaryDirectory(prefix="kestrel-rt-") as work:
            with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, opts.jobs)) as ex:
                futures = [ex.submit(one_run, opts, s, d, work) for d in delays for s in seeds]
                for f in futures:
                    rows.append(f.result())
    finally:
        for b in burners:
            b.terminate()
    missed = []
    print(f"{'delay ms':>8} {'seed':>4} {'done':>5} {'coll':>4} {'rmse m':>7} {'drift m':>7} "
          f"{'rmse calc':>9} {'drift calc':>10} {'ATE m':>6}")
    for r in sorted(rows, key=lambda r: (r["delay_ms"], r["seed"])):
        if "error" in r:
            print(f"{r['delay_ms']:>8} {r['seed']:>4} error: {r['error']}")
            missed.append(r)
            continue
        print(f"{r['delay_ms']:>8} {r['seed']:>4} {'yes' if r['completed'] else 'no':>5} "
              f"{r['collisions']:>4} {figure(r['rmse_target_m'], 7)} "
              f"{figure(r['max_drift_m'], 7)} {figure(r['rmse_calculated_m'], 9)} "
              f"{figure(r['max_drift_calculated_m'], 10)} {figure(r['slam_ate_rmse_m'], 6)}")
        if opts.controller != "kestrel":
            continue
        if r["collisions"]:
            missed.append(r)
        elif r["delay_ms"] <= 50 and (not r["completed"] or
                                      not under(r["rmse_target_m"], 0.10) or
                                      not under(r["max_drift_m"], 0.30)):
            missed.append(r)
    if opts.json:
        with open(opts.json, "w") as f:
            json.dump({"load": opts.load, "jobs": opts.jobs, "observer": opts.observer,
                       "rows": rows}, f, indent=1)
    if missed:
        print(f"{len(missed)} run(s) miss the target")
        return 1
    print("every run meets the target" if opts.controller == "kestrel" else "")
    return 0


if __name__ == "__main__":
    sys.exit(main())
