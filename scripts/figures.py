#!/usr/bin/env python3
"""Every headline figure of the README, measured again, each beside its target (issue 21 §6).

Runs the existing commands that give the README's figures and checks what they report; it
computes nothing the binaries do not report (ranges over seeds are the min and max of the
reports' own figures):

  freiburg    kestrel-tool slam-eval --carmen LOG.clf --relations LOG.relations --mode M --json
              on Intel, ACES and MIT Killian Court (../shared/data/slam-benchmark/), kestrel and
              thesis SLAM
  mission     kestrel-onboard --sim arena --mission resources/missions/thesis-full.rllc
              --headless --speed max --seed N --no-blackbox --report R.json --sensors S
              [--controller thesis] [--slam thesis]: the README's six rows over seeds 1-5
  speed       the whole stack's x real time: the reports' realtime_factor of those flights
  bench-slam  kestrel-tool bench-slam --json (60 s flight, thesis / kestrel / PCL ICP)
  dense       kestrel-tool bench-slam --seconds 900 --dense-map --no-pcl --json (maps >= 10^5)
  load        scripts/load-test.py --daemon BIN/kestrel-onboard --json: TEL rate per client

Writes OUT/figures.json (every figure: name, value, unit, target, met, command, source) and
OUT/figures.md (the README's tables, each checked figure marked, then every figure beside its
target). Exit status: 0 every target met and every command ran; 1 a target missed or a
command failed (both listed at the end); 2 bad usage, binaries or data missing.

  scripts/figures.py [--bin DIR] [--data DIR] [--out DIR] [--jobs N] [--seeds 1-5]
                     [--only GROUP,...] [--quick] [--self-test]

  --bin DIR    kestrel-onboard and kestrel-tool (default: the repository's build/bin)
  --data DIR   the shared data folder (default: ../shared beside the repository, as in CI)
  --out DIR    where figures.json and figures.md go (default: out/figures)
  --jobs N     independent runs at once (default 2: the project's machine has 2 cores;
               bench-slam, the load test and the speed figure's flights run alone: they
               measure time)
  --seeds A-B  the mission's seeds (default 1-5); fewer seeds check "every seed" on fewer
  --only G,..  only these groups (freiburg, mission, speed, bench-slam, dense, load)
  --quick      skip the 900 s dense bench-slam and the thesis SLAM on MIT Killian Court,
               load test 20 s per phase instead of 60: the output says what was shortened
  --self-test  check this script's target checks and table rendering, run nothing else

`./kestrel figures [options]` builds, then runs this with the build's binaries;
`ctest -L figures` runs the same (outside the default `./kestrel test`).
"""

import argparse
import concurrent.futures
import datetime
import json
import os
import shlex
import subprocess
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GROUPS = ("freiburg", "mission", "speed", "bench-slam", "dense", "load")

# The Freiburg logs the README and issue 20 name; the targets are issue 20 §3's (kestrel mode,
# mean translational relation error, whole logs). The README's table states no target itself.
LOGS = (("Intel", "intel", 0.020), ("ACES", "aces", 0.035), ("MIT Killian", "mit-killian", 0.035))

# The six rows of the README's mission table, in its order: (controller, SLAM, sensors).
ROWS = (("kestrel", "kestrel", "simple"), ("thesis", "kestrel", "simple"),
        ("thesis", "thesis", "simple"), ("kestrel", "kestrel", "honest"),
        ("thesis", "kestrel", "honest"), ("thesis", "thesis", "honest"))

# The seed's Table 7.1 (calculated position against the target, its real flights) and issue 17
# §2's target for the reproduction of the seed's system with honest sensors: within +-30 %.
TABLE71_RMSE = (0.72, 1.17)
TABLE71_DRIFT = (2.71, 4.14)


# ---------------------------------------------------------------------------------------------
# Pure parts: targets, figures, tables (checked by --self-test).

def target(op, value, source, hi=None):
    """A target: op is "<=", ">=", "==" or "within" (value..hi inclusive)."""
    t = {"op": op, "value": value, "source": source}
    if op == "within":
        t["hi"] = hi
    return t


def target_text(t):
    if t is None:
        return "none"
    if t["op"] == "within":
        return f"{fmt(t['value'])}–{fmt(t['hi'])}"
    return {"<=": "≤ ", ">=": "≥ ", "==": "= "}[t["op"]] + fmt(t["value"])


def meets(t, v):
    """One value against a target; a figure not measured (None) does not meet it."""
    if v is None or isinstance(v, bool) and t["op"] != "==":
        return False
    if t["op"] == "<=":
        return v <= t["value"]
    if t["op"] == ">=":
        return v >= t["value"]
    if t["op"] == "==":
        return v == t["value"]
    if t["op"] == "within":
        return t["value"] <= v <= t["hi"]
    raise ValueError(t["op"])


def figure(name, value, unit, command, tgt=None, group="", note=None):
    """One figure. value is a number, a bool, None (not measured) or a list (one per seed: a
    target then holds for every element). met is None where there is no target."""
    values = value if isinstance(value, list) else [value]
    met = None
    if tgt is not None:
        met = bool(values) and all(meets(tgt, v) for v in values)
    f = {"name": name, "group": group, "value": value, "unit": unit,
         "target": None if tgt is None else dict(tgt, text=target_text(tgt)),
         "met": met, "command": command}
    if note:
        f["note"] = note
    return f


def fmt(v, digits=None):
    if v is None:
        return "null"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, int):
        return str(v)
    if digits is not None:
        return f"{v:.{digits}f}"
    return f"{v:.4g}"


def value_text(v, digits=None):
    """A list of per-seed figures as the README writes it: min–max (nulls named)."""
    if not isinstance(v, list):
        return fmt(v, digits)
    if any(isinstance(x, bool) for x in v) and all(isinstance(x, bool) or x is None for x in v):
        return f"{sum(1 for x in v if x is True)} / {len(v)} yes"
    nums = [x for x in v if isinstance(x, (int, float)) and not isinstance(x, bool)]
    nulls = len(v) - len(nums)
    if not nums:
        return "null" if v else "—"
    lo, hi = min(nums), max(nums)
    s = fmt(lo, digits) if lo == hi else f"{fmt(lo, digits)}–{fmt(hi, digits)}"
    return s + (f" ({nulls} null)" if nulls else "")


def mark(f):
    return {True: " ✓", False: " ✗", None: ""}[f["met"]] if f else ""


def cell(figs, name, digits=None):
    """A table cell: the figure's value, marked ✓ / ✗ where it has a target."""
    f = figs.get(name)
    if f is None:
        return "—"
    return value_text(f["value"], digits) + mark(f)


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(out)


def render_markdown(result):
    figs = {f["name"]: f for f in result["figures"]}
    md = ["# Kestrel's headline figures", "",
          f"Measured {result['finished']} on {result['host']} ({result['cpus']} CPUs, load "
          f"average {result['loadavg']} at the start, {result.get('loadavg_end', '?')} at the "
          f"end: the timings depend on it), `{result['command']}`; "
          f"binaries {result['bin']}, commit {result['commit']}. ✓ a target met, ✗ missed; "
          "every figure with its target, source and command is in the last table and in "
          "figures.json.", ""]
    for n in result["notes"]:
        md.append(f"- {n}")
    if result["notes"]:
        md.append("")

    if any(f["group"] == "freiburg" for f in result["figures"]):
        rows = []
        for label, _, _ in LOGS:
            def pm(mode, a, b, digits):
                fa, fb = figs.get(f"{label} {mode} {a}"), figs.get(f"{label} {mode} {b}")
                if fa is None:
                    return "—"
                return f"{fmt(fa['value'], digits)} ± {fmt(fb['value'], digits)}" + mark(fa)
            rows.append([label, pm("kestrel", "trans_mean_m", "trans_std_m", 4),
                         pm("kestrel", "rot_mean_deg", "rot_std_deg", 2),
                         pm("thesis", "trans_mean_m", "trans_std_m", 3)])
        md += ["## SLAM on the Freiburg logs (whole logs)", "",
               table(["log", "kestrel: trans. error (m)", "rot. error (°)",
                      "thesis: trans. error (m)"], rows), ""]

    if any(f["group"] == "mission" for f in result["figures"]):
        rows = []
        for c, s, sensors in ROWS:
            p = f"mission {c},{s} {sensors}"
            if f"{p} completed" not in figs:
                continue
            done = figs[f"{p} completed"]
            n = sum(1 for v in done["value"] if v is True)
            rows.append([f"{c}, {s}", sensors, f"{n} / {len(done['value'])}" + mark(done),
                         cell(figs, f"{p} collisions"), cell(figs, f"{p} rmse_target_m", 3),
                         cell(figs, f"{p} max_drift_m", 3),
                         cell(figs, f"{p} rmse_calculated_m", 3) + " / "
                         + cell(figs, f"{p} max_drift_calculated_m", 3)])
        md += [f"## The seed's mission (thesis-full.rllc, arena, seeds {result['seeds']})", "",
               table(["controller, SLAM", "sensors", "completed", "collisions",
                      "RMSE from target (m)", "max drift (m)", "calculated RMSE / drift (m)"],
                     rows), ""]

    other = [f for f in result["figures"] if f["group"] not in ("freiburg", "mission")]
    if other:
        md += ["## Speed, bench-slam, load test", "",
               table(["what", "figure", "target"],
                     [[f["name"], value_text(f["value"]) + (" " + f["unit"] if f["unit"] else "")
                       + mark(f), target_text(f["target"])] for f in other]), ""]

    md += ["## Every figure beside its target", "",
           table(["figure", "value", "unit", "target", "met", "source", "command"],
                 [[f["name"], value_text(f["value"]), f["unit"], target_text(f["target"]),
                   {True: "met", False: "**missed**", None: "—"}[f["met"]],
                   f["target"]["source"] if f["target"] else "", f"`{f['command']}`"]
                  for f in result["figures"]]), ""]
    if result["failures"]:
        md += ["## Commands that failed", ""]
        md += [f"- `{x['command']}`: {x['why']}" for x in result["failures"]]
        md.append("")
    missed = [f["name"] for f in result["figures"] if f["met"] is False]
    md.append(f"**{len(missed)} target(s) missed**" + (": " + "; ".join(missed) if missed else "")
              + f", {len(result['failures'])} command(s) failed.")
    return "\n".join(md) + "\n"


def exit_status(result):
    bad = result["failures"] or any(f["met"] is False for f in result["figures"])
    return 1 if bad else 0


# ---------------------------------------------------------------------------------------------
# Running the commands.

class Runner:
    def __init__(self, args):
        self.args = args
        self.failures = []
        self.outputs = []  # every command's own JSON, kept in figures.json to check against

    def cmdline(self, argv):
        """The command as a reader would type it in the repository root."""
        def short(a):
            # Paths in the repository or beside it (../shared) as the README writes them.
            if os.path.isabs(a) and not os.path.relpath(a, REPO).startswith(".." + os.sep + ".."):
                return os.path.relpath(a, REPO)
            return a
        return " ".join(shlex.quote(short(a)) for a in argv)

    def run(self, argv, timeout, want_json=True, failed=None):
        """Runs argv in the repository root; its JSON (the last stdout line that parses), or
        None with the failure recorded (in the list failed when given, else in failures)."""
        failures = self.failures if failed is None else failed
        line = self.cmdline(argv)
        t0 = time.monotonic()
        print(f"figures: running {line}", file=sys.stderr, flush=True)
        try:
            p = subprocess.run(argv, cwd=REPO, capture_output=True, text=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            failures.append({"command": line, "why": f"no result after {timeout} s"})
            return None
        except OSError as e:
            failures.append({"command": line, "why": str(e)})
            return None
        took = time.monotonic() - t0
        if p.returncode != 0:
            tail = (p.stderr or p.stdout).strip().splitlines()[-3:]
            failures.append({"command": line, "why": f"exit {p.returncode}: "
                                  + " / ".join(tail)})
            return None
        print(f"figures: done in {took:.1f} s: {line}", file=sys.stderr, flush=True)
        if not want_json:
            return p.stdout
        for out in reversed(p.stdout.strip().splitlines()):
            try:
                obj = json.loads(out)
            except ValueError:
                continue
            self.outputs.append({"command": line, "seconds": round(took, 1), "output": obj})
            return obj
        self.failures.append({"command": line, "why": "no JSON object on stdout"})
        return None


def freiburg_jobs(args, r, tool):
    """(key, argv) for every slam-eval run."""
    jobs = []
    for label, stem, _ in LOGS:
        for mode in ("kestrel", "thesis"):
            if args.quick and mode == "thesis" and stem == "mit-killian":
                continue
            clf = os.path.join(args.data, "data", "slam-benchmark", stem + ".clf")
            rel = os.path.join(args.data, "data", "slam-benchmark", stem + ".relations")
            jobs.append(((label, mode), [tool, "slam-eval", "--carmen", clf, "--relations", rel,
                                         "--mode", mode, "--json"]))
    return jobs


def freiburg_figures(results, r):
    figs = []
    for label, _, goal in LOGS:
        for mode in ("kestrel", "thesis"):
            key = (label, mode)
            if key not in results:
                continue
            argv, out = results[key]
            out = out or {}
            cmd = r.cmdline(argv)
            tgt = target("<=", goal, "issue 20 §3") if mode == "kestrel" else None
            figs.append(figure(f"{label} {mode} trans_mean_m", out.get("trans_mean_m"), "m", cmd,
                               tgt, "freiburg"))
            for k, unit in (("trans_std_m", "m"), ("rot_mean_deg", "°"), ("rot_std_deg", "°"),
                            ("slam_ms_per_scan", "ms")):
                figs.append(figure(f"{label} {mode} {k}", out.get(k), unit, cmd, None,
                                   "freiburg"))
    return figs


def mission_argv(onboard, c, s, sensors, seed, report):
    argv = [onboard, "--sim", "arena", "--mission",
            os.path.join(REPO, "resources", "missions", "thesis-full.rllc"), "--headless",
            "--speed", "max", "--seed", str(seed), "--no-blackbox", "--report", report,
            "--sensors", sensors]
    if c != "kestrel":
        argv += ["--controller", c]
    if s != "kestrel":
        argv += ["--slam", s]
    return argv


def mission_command(c, s, sensors, seeds):
    """The row's command as the README writes it (N over the seeds)."""
    argv = mission_argv("build/bin/kestrel-onboard", c, s, sensors, "N", "R.json")
    argv[4] = "resources/missions/thesis-full.rllc"
    return " ".join(argv) + f"  # N = {seeds}"


def mission_figures(reports, seeds, seed_text, want_speed):
    figs, speed = [], []
    for c, s, sensors in ROWS:
        per = [reports.get((c, s, sensors, n)) or {} for n in seeds]
        if not any(per):
            continue
        p = f"mission {c},{s} {sensors}"
        cmd = mission_command(c, s, sensors, seed_text)
        every = "README Status, issue 17 §3: every flight completed, no collision"
        figs.append(figure(f"{p} completed", [r.get("completed") for r in per], "", cmd,
                           target("==", True, every), "mission"))
        figs.append(figure(f"{p} collisions", [r.get("collisions") for r in per], "", cmd,
                           target("==", 0, every), "mission"))
        for k in ("rmse_target_m", "max_drift_m"):
            tgt = None
            if c == "kestrel" and s == "kestrel":
                goal = 0.10 if k == "rmse_target_m" else 0.30
                tgt = target("<=", goal, "README Status (simple), issue 17 §3 (honest): "
                             "every seed")
            figs.append(figure(f"{p} {k}", [r.get(k) for r in per], "m", cmd, tgt, "mission"))
        for k, band in (("rmse_calculated_m", TABLE71_RMSE),
                        ("max_drift_calculated_m", TABLE71_DRIFT)):
            tgt = None
            if c == "thesis" and s == "thesis" and sensors == "honest":
                # Issue 17 §2: the reproduction's calculated figures within +-30 % of Table 7.1.
                tgt = target("within", round(band[0] * 0.7, 3),
                             "issue 17 §2: ±30 % of the seed's Table 7.1", round(band[1] * 1.3, 3))
            figs.append(figure(f"{p} {k}", [r.get(k) for r in per], "m", cmd, tgt, "mission"))
        if want_speed and c == "kestrel" and s == "kestrel":
            tgt = target(">=", 30, "issue 17 §3") if sensors == "honest" else None
            speed.append(figure(f"whole stack, kestrel, {sensors} sensors: x real time",
                                [r.get("realtime_factor") for r in per], "×", cmd, tgt, "speed",
                                note="the reports' realtime_factor, one flight at a time"))
    return figs + speed


def bench_figures(out, cmd, dense):
    out = out or {}
    figs = []
    g = "dense" if dense else "bench-slam"
    pre = "bench-slam dense" if dense else "bench-slam"
    src = "README Benchmarks, issue 20 §3"
    lm = "large_map_" if dense else ""
    for mode in ("kestrel", "thesis", "pcl_icp"):
        if dense and mode == "pcl_icp":
            continue
        m = out.get(mode) or {}
        for k in ("cpu_median_ms", "cpu_p99_ms"):
            tgt = None
            if mode == "kestrel":
                tgt = target("<=", 1.0 if "median" in k else 3.0, src)
            figs.append(figure(f"{pre} {mode} {lm}{k}", m.get(lm + k), "ms", cmd, tgt, g))
        if dense:
            # The whole flight's figures too: thesis's map stays below 10^5 points on the arena,
            # and the README's dense ratio is of these medians.
            for k in ("cpu_median_ms", "cpu_p99_ms"):
                figs.append(figure(f"{pre} {mode} {k}", m.get(k), "ms", cmd, None, g))
        figs.append(figure(f"{pre} {mode} map_points", m.get("map_points"), "points", cmd,
                           None, g))
        if dense:
            figs.append(figure(f"{pre} {mode} large_map_scans", m.get("large_map_scans"),
                               "scans", cmd, None, g))
    if dense:
        for k in ("large_map_speedup_vs_thesis", "cpu_speedup_vs_thesis"):
            figs.append(figure(f"{pre} {k}", out.get(k), "×", cmd, None, g))
    else:
        for k in ("cpu_speedup_vs_thesis", "cpu_speedup_vs_pcl_icp", "speedup_vs_thesis",
                  "speedup_vs_pcl_icp"):
            figs.append(figure(f"{pre} {k}", out.get(k), "×", cmd, None, g))
    return figs


def load_figures(out, cmd):
    out = out or {}
    figs = []
    src = "README Benchmarks, issue 9 §3: every client ≥ 25 Hz TEL"
    for phase in ("baseline", "load", "flood"):
        tel = (out.get(phase) or {}).get("tel") or {}
        figs.append(figure(f"load test {phase}: TEL min per client", tel.get("min_hz"), "Hz",
                           cmd, target(">=", 25, src), "load",
                           note=f"{tel.get('clients')} clients"))
        figs.append(figure(f"load test {phase}: TEL median per client", tel.get("median_hz"),
                           "Hz", cmd, None, "load"))
    rss = (out.get("flood") or {}).get("rss_kib") or {}
    figs.append(figure("load test: daemon RSS max (flood)", rss.get("max"), "KiB", cmd, None,
                       "load"))
    return figs


def parse_seeds(text):
    if "-" in text:
        a, b = text.split("-", 1)
        return list(range(int(a), int(b) + 1))
    return [int(x) for x in text.split(",")]


def measure(args):
    r = Runner(args)
    onboard = os.path.join(args.bin, "kestrel-onboard")
    tool = os.path.join(args.bin, "kestrel-tool")
    groups = set(args.only.split(",")) if args.only else set(GROUPS)
    unknown = groups - set(GROUPS)
    if unknown:
        print(f"figures: unknown group(s) {', '.join(sorted(unknown))}; "
              f"known: {', '.join(GROUPS)}", file=sys.stderr)
        raise SystemExit(2)
    needs = []
    if groups & {"mission", "speed", "load"}:
        needs.append(onboard)
    if groups & {"freiburg", "bench-slam", "dense"}:
        needs.append(tool)
    for b in needs:
        if not os.access(b, os.X_OK):
            print(f"figures: {b} is missing: build first (./kestrel build) or give --bin DIR",
                  file=sys.stderr)
            raise SystemExit(2)
    bench_dir = os.path.join(args.data, "data", "slam-benchmark")
    if "freiburg" in groups and not os.path.isdir(bench_dir):
        print(f"figures: the Freiburg logs are missing: no {bench_dir} (give --data DIR, the "
              f"shared folder that holds data/slam-benchmark/; CI has it beside the checkout)",
              file=sys.stderr)
        raise SystemExit(2)

    seeds = parse_seeds(args.seeds)
    notes = []
    if args.quick:
        notes.append("--quick: the 900 s dense bench-slam and thesis SLAM on MIT Killian Court "
                     "not run; the load test 20 s per phase (60 s by default)")
        groups.discard("dense")
    if args.seeds != "1-5":
        notes.append(f"seeds {args.seeds}, not the README's 1-5: \"every seed\" means these")
    started = datetime.datetime.now(datetime.timezone.utc)
    loadavg = " ".join(f"{x:.2f}" for x in os.getloadavg())
    figs = []
    tmp = tempfile.TemporaryDirectory(prefix="kestrel-figures-")

    # Independent runs (flights, slam-eval) in a pool of --jobs: a kestrel flight's figures do not
    # depend on what runs beside it (a seed gives the same flight at --speed max; thesis SLAM's
    # flights and logs were seen to vary from run to run), its speed does. So with
    # the speed figure the kestrel flights, whose realtime_factor it is, fly one at a time after
    # the pool (on this 2-core machine two at once gave 16-23x where one at a time gave 31-36x).
    pool_jobs, alone_jobs = [], []
    if "freiburg" in groups:
        pool_jobs += [(("freiburg",) + k, a) for k, a in freiburg_jobs(args, r, tool)]
    if groups & {"mission", "speed"}:
        for c, s, sensors in ROWS:
            if "mission" not in groups and not (c == s == "kestrel"):
                continue
            for n in seeds:
                rep = os.path.join(tmp.name, f"{c}-{s}-{sensors}-{n}.json")
                alone = "speed" in groups and c == s == "kestrel"
                (alone_jobs if alone else pool_jobs).append(
                    (("mission", c, s, sensors, n), mission_argv(onboard, c, s, sensors, n, rep)))
    results = {}

    def one(job):
        key, argv = job
        if key[0] == "mission":
            # A failed mission exits 1 and still writes its report (completed false): that is a
            # figure, not a failed command. Without a report it is one.
            why = []
            r.run(argv, 600, want_json=False, failed=why)
            rep = argv[argv.index("--report") + 1]
            try:
                with open(rep) as f:
                    obj = json.load(f)
                r.outputs.append({"command": r.cmdline(argv), "output": obj})
                return key, argv, obj
            except (OSError, ValueError) as e:
                r.failures += why or [{"command": r.cmdline(argv), "why": f"report {rep}: {e}"}]
                return key, argv, None
        return key, argv, r.run(argv, 3600)

    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as ex:
        for key, argv, out in ex.map(one, pool_jobs):
            results[key] = (argv, out)
    for key, argv, out in map(one, alone_jobs):
        results[key] = (argv, out)

    if "freiburg" in groups:
        figs += freiburg_figures({k[1:]: v for k, v in results.items() if k[0] == "freiburg"}, r)
    if groups & {"mission", "speed"}:
        reports = {k[1:]: v[1] for k, v in results.items() if k[0] == "mission"}
        mf = mission_figures(reports, seeds, args.seeds, "speed" in groups)
        if "mission" not in groups:
            mf = [f for f in mf if f["group"] == "speed"]
        figs += mf

    # Alone, one after the other: these measure time (bench-slam) and real-time rates (load).
    if "bench-slam" in groups:
        argv = [tool, "bench-slam", "--json"]
        figs += bench_figures(r.run(argv, 3600), r.cmdline(argv), dense=False)
    if "dense" in groups:
        argv = [tool, "bench-slam", "--seconds", "900", "--dense-map", "--no-pcl", "--json"]
        figs += bench_figures(r.run(argv, 7200), r.cmdline(argv), dense=True)
    if "load" in groups:
        argv = [sys.executable, os.path.join(REPO, "scripts", "load-test.py"), "--daemon",
                onboard, "--json"] + (["--seconds", "20"] if args.quick else [])
        line = r.cmdline(argv).replace(shlex.quote(sys.executable), "python3", 1)
        figs += load_figures(r.run(argv, 1800), line)
    tmp.cleanup()

    return {"command": "scripts/figures.py " + " ".join(shlex.quote(a) for a in sys.argv[1:]),
            "started": started.isoformat(timespec="seconds"),
            "finished": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
            "host": os.uname().nodename, "cpus": os.cpu_count(), "loadavg": loadavg,
            "loadavg_end": " ".join(f"{x:.2f}" for x in os.getloadavg()),
            "bin": args.bin, "data": args.data, "commit": git_commit(), "jobs": args.jobs,
            "quick": args.quick, "seeds": args.seeds, "notes": notes, "figures": figs,
            "failures": r.failures, "outputs": r.outputs}


def git_commit():
    try:
        return subprocess.run(["git", "-C", REPO, "rev-parse", "--short", "HEAD"],
                              capture_output=True, text=True, timeout=10).stdout.strip() or "?"
    except OSError:
        return "?"


# ---------------------------------------------------------------------------------------------

def self_test():
    le = target("<=", 0.10, "t")
    assert meets(le, 0.10) and not meets(le, 0.1001) and not meets(le, None)
    assert meets(target(">=", 25, "t"), 25.0) and not meets(target(">=", 25, "t"), 24.9)
    assert meets(target("==", True, "t"), True) and not meets(target("==", True, "t"), False)
    assert meets(target("==", 0, "t"), 0) and not meets(target("==", 0, "t"), 1)
    assert not meets(le, True)  # a bool is no length
    w = target("within", 0.504, "t", 1.521)
    assert meets(w, 0.504) and meets(w, 1.521) and not meets(w, 0.18)
    f = figure("x", [0.063, 0.075, 0.302], "m", "cmd", target("<=", 0.30, "t"))
    assert f["met"] is False and f["target"]["text"] == "≤ 0.3"
    assert figure("x", [0.06, 0.07], "m", "cmd", le)["met"] is True
    assert figure("x", [0.06, None], "m", "cmd", le)["met"] is False  # one seed not measured
    assert figure("x", [], "m", "cmd", le)["met"] is False
    assert figure("x", 5.0, "m", "cmd")["met"] is None  # no target: neither met nor missed
    assert value_text([0.075, 0.063, 0.07], 3) == "0.063–0.075"
    assert value_text([0.1, None], 3) == "0.100 (1 null)" and value_text(None) == "null"
    assert value_text([True, False, None]) == "1 / 3 yes" and value_text([None]) == "null"
    figs = mission_figures({("kestrel", "kestrel", "honest", 1): {
        "completed": True, "collisions": 0, "rmse_target_m": 0.065, "max_drift_m": 0.31,
        "rmse_calculated_m": 0.04, "max_drift_calculated_m": 0.12, "realtime_factor": 34.1}},
        [1], "1", True)
    by = {f["name"]: f for f in figs}
    assert by["mission kestrel,kestrel honest max_drift_m"]["met"] is False
    assert by["mission kestrel,kestrel honest rmse_target_m"]["met"] is True
    assert by["whole stack, kestrel, honest sensors: x real time"]["met"] is True
    figs += bench_figures({"kestrel": {"cpu_median_ms": 0.16, "cpu_p99_ms": 0.25}}, "b", False)
    dense = {f["name"]: f for f in bench_figures(
        {"kestrel": {"large_map_cpu_median_ms": 0.14, "large_map_cpu_p99_ms": 3.5},
         "thesis": {"cpu_median_ms": 5.5}, "cpu_speedup_vs_thesis": 34.9}, "d", True)}
    assert dense["bench-slam dense kestrel large_map_cpu_median_ms"]["met"] is True
    assert dense["bench-slam dense kestrel large_map_cpu_p99_ms"]["met"] is False
    assert dense["bench-slam dense thesis large_map_cpu_median_ms"]["met"] is None
    assert dense["bench-slam dense cpu_speedup_vs_thesis"]["value"] == 34.9
    figs += load_figures({"load": {"tel": {"clients": 65, "min_hz": 25.0, "median_hz": 25.0}}},
                         "l")
    figs += freiburg_figures({("Intel", "kestrel"): (["t"], {"trans_mean_m": 0.0227,
                                                              "trans_std_m": 0.0407,
                                                              "rot_mean_deg": 0.27,
                                                              "rot_std_deg": 0.35})},
                             Runner(None))
    result = {"finished": "now", "host": "h", "cpus": 2, "loadavg": "0", "command": "c",
              "bin": "b", "commit": "c", "notes": ["n"], "seeds": "1", "figures": figs,
              "failures": []}
    md = render_markdown(result)
    assert "| kestrel, kestrel | honest | 1 / 1 ✓ | 0 ✓ | 0.065 ✓ | 0.310 ✗ |" in md, md
    assert "| Intel | 0.0227 ± 0.0407 ✗ | 0.27 ± 0.35 | — |" in md, md
    assert "bench-slam kestrel cpu_median_ms | 0.16 ms ✓ | ≤ 1 |" in md, md
    assert "load test baseline: TEL min per client | null Hz ✗ | ≥ 25 |" in md, md
    assert exit_status(result) == 1
    ok = dict(result, figures=[f for f in figs if f["met"] is not False])
    assert exit_status(ok) == 0
    assert exit_status(dict(ok, failures=[{"command": "c", "why": "w"}])) == 1
    json.dumps(result)  # every figure serialisable
    assert parse_seeds("1-5") == [1, 2, 3, 4, 5] and parse_seeds("2,4") == [2, 4]
    print("figures: self-test passed")
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog="\n".join(__doc__.split("\n")[1:]))
    ap.add_argument("--bin", default=os.path.join(REPO, "build", "bin"))
    ap.add_argument("--data", default=os.path.join(os.path.dirname(REPO), "shared"))
    ap.add_argument("--out", default=os.path.join(REPO, "out", "figures"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--seeds", default="1-5")
    ap.add_argument("--only")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--self-test", action="store_true")
    args = ap.parse_args()
    if args.self_test:
        return self_test()
    args.bin = os.path.abspath(args.bin)
    args.data = os.path.abspath(args.data)
    result = measure(args)
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "figures.json"), "w") as f:
        json.dump(result, f, indent=1, ensure_ascii=False)
        f.write("\n")
    md = render_markdown(result)
    with open(os.path.join(args.out, "figures.md"), "w") as f:
        f.write(md)
    print(md)
    missed = [f["name"] for f in result["figures"] if f["met"] is False]
    for m in missed:
        print(f"figures: target missed: {m}", file=sys.stderr)
    for x in result["failures"]:
        print(f"figures: command failed: {x['command']}: {x['why']}", file=sys.stderr)
    print(f"figures: wrote {os.path.join(args.out, 'figures.json')} and figures.md", file=sys.stderr)
    return exit_status(result)


if __name__ == "__main__":
    sys.exit(main())
