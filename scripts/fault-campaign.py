#!/usr/bin/env python3
"""Fault campaign for kestrel-onboard (issue 9 section 4): one run per fault, one line per run.

Each run starts a fresh `kestrel-onboard --sim arena --speed max` on 127.0.0.1 (ephemeral port,
fresh key, its own black-box folder), flies, injects ONE fault, and checks:
  - the documented response (the seed's Table 5.2 as RLLC.md section 5.2 and
    onboard/daemon/safety_monitor.h state it; link loss; VEL timeout): the MSG with its level and
    source, the flight state (TEL mode) it leads to;
  - the invariants: the daemon did not crash (no signal, no abort), no collision (TEL never says
    mode=crashed, the flight report's collisions = 0), the vehicle's TRUE position (TEL gt_x
    gt_y gt_z) never left the scenario's geofence, and the black box opens (`kestrel-tool
    log-info`): it ended cleanly, or, where the run kills the daemon, it is recovered.

Two ways of flying:
  mission  the daemon flies resources/missions/thesis-full.rllc itself (`--mission`); the script
           is a client that watches TEL/MSG, sends `FAULT <sensor> <kind>` once the vehicle is
           moving (mode=goto) after --fault-after s of simulation, and `FAULT <sensor> clear`
           --fault-for s later. The run ends when the daemon ends the mission (completed or
           failed) or, after the fault, when the vehicle has landed.
  leg      the script is the pilot: TAKEOFF 1.0 and the mission's first leg GOTO 5 2 1, with
           the fault injected mid-GOTO. Used where the daemon must not fly a mission: link loss
           is watched only when no mission flies (RLLC.md 5.2), and VEL comes from a pilot.
  device   `dev-<device>-<kind>`: `--through-devices --speed 1`, the simulator behind the
           emulated UTM-30LX, MTi and SRF02 on ptys, read back through the real drivers, and one
           byte-level fault (`--device-fault DEVICE:KIND:16:DURATION`: corrupt, split, merge,
           stop, garbage, wrong-baud, unplug) on a leg flight whose GOTO starts 1 s before it.
           Real time: 35-45 s each. The expected response of each is in FAULTS.md.
What "daemon restart mid-flight" means here: the simulator runs inside the daemon, so killing
the daemon kills the simulated vehicle too; a restarted daemon starts a new simulated vehicle,
landed, at t = 0. The run checks what a restart can show: the old log is recovered, the new
daemon starts landed with no command replayed, its own log, and TAKEOFF gated by the checklist.
Disk full: a file-size limit (RLIMIT_FSIZE with SIGXFSZ ignored) makes the black box's writes
fail like ENOSPC (the same hook as tests/integration/test_blackbox_flight.cpp).

  scripts/fault-campaign.py --onboard build/bin/kestrel-onboard [--tool build/bin/kestrel-tool]
        [--only NAME[,NAME...]] [--quick] [--seed N] [--json] [--keep DIR] [--list]
--quick runs a short subset on `leg` flights (the ctest `integration_fault_campaign_quick`).
Exit status: 0 when every run passes, 1 when one fails, 2 on bad usage.
Python 3 standard library only.

Sanitizer builds: KESTREL_TEST_TIME_SCALE (set by ctest, tests/integration/test_time_scale.h)
stretches every wall-clock wait by its factor, and the one run paced in wall time
(gamepad-unplug, --speed 1) flies at --speed 1/factor instead; what is asserted is unchanged.
"""

import argparse
import hashlib
import hmac
import json
import os
import re
import resource
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time

# How much slower than a release build this one runs (1 unless a sanitizer build's ctest says).
try:
    TIME_SCALE = max(1.0, float(os.environ.get("KESTREL_TEST_TIME_SCALE", "1")))
except ValueError:
    TIME_SCALE = 1.0

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
MISSION = os.path.join(ROOT, "resources", "missions", "thesis-full.rllc")
SCENARIO = os.path.join(ROOT, "resources", "scenarios", "arena.scn")
GEOFENCE_TOLERANCE_M = 0.05  # the vehicle's centre on the floor may read a hair below z = 0


# --------------------------------------------------------------------------------------------
# RLLC client (RLLC.md section 3) with a reader thread that keeps every line.

def parse_kv(fields):
    kv = {}
    for f in fields:
        k, sep, v = f.partition("=")
        if sep:
            kv[k] = v
    return kv


class Client:
    def __init__(self, port, key, name="client"):
        self.name = name
        self.sock = socket.create_connection(("127.0.0.1", port), timeout=10)
        self.rfile = self.sock.makefile("r", encoding="utf-8", newline="\n")
        hello = self.rfile.readline().strip()
        if not hello.startswith("HELLO RLLC/1"):
            raise RuntimeError(f"{name}: unexpected greeting {hello!r}")
        auth = self.rfile.readline().split()
        if len(auth) != 2 or auth[0] != "AUTH":
            raise RuntimeError(f"{name}: expected AUTH <nonce>, got {auth!r}")
        mac = hmac.new(key, auth[1].encode(), hashlib.sha256).hexdigest()
        self.sock.sendall(f"AUTH {mac}\n".encode())
        ok = self.rfile.readline().split()
        if len(ok) != 2 or ok[0] != "OK":
            raise RuntimeError(f"{name}: login refused: {' '.join(ok)}")
        self.role = ok[1]
        self.sock.settimeout(None)
        self.lock = threading.Condition()
        self.tel = []      # dicts: every TEL line parsed (t, mode, gt_x, ...)
        self.msgs = []     # (sim t of the last TEL, level, source, text)
        self.replies = []  # OK/ERR/STAT/PONG lines in order
        self.closed = False
        self.thread = threading.Thread(target=self._read, daemon=True)
        self.thread.start()

    def _read(self):
        try:
            for raw in self.rfile:
                line = raw.rstrip("\r\n")
                parts = line.split(" ")
                with self.lock:
                    if parts[0] == "TEL":
                        kv = parse_kv(parts[1:])
                        self.tel.append(kv)
                    elif parts[0] == "MSG" and len(parts) >= 3:
                        t = float(self.tel[-1]["t"]) if self.tel else 0.0
                        self.msgs.append((t, parts[1], parts[2], " ".join(parts[3:])))
                    elif parts[0] in ("OK", "ERR", "STAT", "PONG", "ROLE"):
                        self.replies.append(line)
                    self.lock.notify_all()
        except (OSError, ValueError):
            pass
        with self.lock:
            self.closed = True
            self.lock.notify_all()

    def send(self, line):
        self.sock.sendall((line + "\n").encode())

    def command(self, line, timeout=10.0):
        """Sends a command and returns its OK/ERR reply (STAT lines are skipped)."""
        with self.lock:
            start = len(self.replies)
        self.send(line)
        deadline = time.monotonic() + timeout * TIME_SCALE
        with self.lock:
            while True:
                for r in self.replies[start:]:
                    if r.startswith("OK ") or r.startswith("ERR "):
                        return r
                left = deadline - time.monotonic()
                if left <= 0 or self.closed:
                    return None
                self.lock.wait(left)

    def status(self, component, timeout=10.0):
        """STATUS <component> → its key=value dict (None when refused or no answer)."""
        with self.lock:
            start = len(self.replies)
        reply = self.command("STATUS " + component, timeout)
        if not reply or not reply.startswith("OK STATUS"):
            return None
        with self.lock:
            for r in self.replies[start:]:
                parts = r.split(" ")
                if parts[0] == "STAT" and len(parts) > 1 and parts[1] == component:
                    return parse_kv(parts[2:])
        return None

    def last_tel(self):
        with self.lock:
            return dict(self.tel[-1]) if self.tel else None

    def wait(self, predicate, timeout):
        """Waits until predicate(self) is true (called under the lock); False on timeout/EOF.
        timeout is in wall s of a release build (times TIME_SCALE)."""
        deadline = time.monotonic() + timeout * TIME_SCALE
        with self.lock:
            while not predicate(self):
                left = deadline - time.monotonic()
                if left <= 0 or self.closed:
                    return predicate(self)
                self.lock.wait(min(left, 0.5))
            return True

    def sim_time(self):
        tel = self.last_tel()
        return float(tel["t"]) if tel else 0.0

    def close(self, abort=False):
        try:
            if abort:
                # A link that dies: RST, no QUIT, no FIN. The fd is closed at once (detach):
                # socket.close() would wait for the reader's makefile() to let go of it.
                self.sock.setsockopt(socket.SOL_SOCKET, socket.SO_LINGER,
                                     b"\x01\x00\x00\x00\x00\x00\x00\x00")
                os.close(self.sock.detach())
            else:
                self.sock.shutdown(socket.SHUT_RDWR)
                self.sock.close()
        except OSError:
            pass
        self.thread.join(timeout=5)


# --------------------------------------------------------------------------------------------
# The daemon.

def read_geofence(path):
    with open(path) as f:
        for line in f:
            if line.split("#")[0].strip().startswith("bounds"):
                kv = parse_kv(line.split())
                lo = [float(v) for v in kv["min"].split(",")]
                hi = [float(v) for v in kv["max"].split(",")]
                return lo, hi
    raise SystemExit(f"fault-campaign: no bounds line in {path}")


class Daemon:
    def __init__(self, binary, workdir, extra, fsize_kib=None, tag="daemon", speed="max"):
        self.workdir = workdir
        self.key_file = os.path.join(workdir, "rllc.key")
        if not os.path.exists(self.key_file):
            fd = os.open(self.key_file, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
            os.write(fd, (secrets.token_hex(32) + "\n").encode())
            os.close(fd)
        with open(self.key_file, "rb") as f:
            self.key = f.read().rstrip(b"\n")
        self.blackbox = os.path.join(workdir, "blackbox")
        self.stderr_path = os.path.join(workdir, tag + ".stderr")
        args = [binary, "--sim", "arena", "--speed", speed, "--listen", "127.0.0.1:0",
                "--key-file", self.key_file, "--blackbox", self.blackbox] + extra

        def limit():
            if fsize_kib is not None:
                signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # write() fails with EFBIG
                resource.setrlimit(resource.RLIMIT_FSIZE, (fsize_kib * 1024, fsize_kib * 1024))

        self.stderr = open(self.stderr_path, "w")
        self.proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=self.stderr, text=True,
                                     preexec_fn=limit)
        self.port = None
        deadline = time.monotonic() + 30 * TIME_SCALE
        while time.monotonic() < deadline:
            line = self.proc.stdout.readline()
            if not line:
                break
            m = re.match(r"listening [^ ]+:(\d+)", line)
            if m:
                self.port = int(m.group(1))
                break
        if self.port is None:
            self.proc.kill()
            raise RuntimeError("the daemon did not print 'listening': see " + self.stderr_path)
        # Drain stdout so the daemon never blocks on a full pipe.
        threading.Thread(target=self.proc.stdout.read, daemon=True).start()

    def wait(self, timeout):
        try:
            return self.proc.wait(timeout=timeout * TIME_SCALE)
        except subprocess.TimeoutExpired:
            return None

    def stop(self, sig=signal.SIGTERM, timeout=20):
        if self.proc.poll() is None:
            self.proc.send_signal(sig)
        rc = self.wait(timeout)
        if rc is None:
            self.proc.kill()
            rc = self.proc.wait()
        self.stderr.close()
        return rc

    def logs(self):
        if not os.path.isdir(self.blackbox):
            return []
        return sorted(os.path.join(self.blackbox, f) for f in os.listdir(self.blackbox)
                      if f.endswith(".kbb"))


# --------------------------------------------------------------------------------------------
# Checks shared by every run.

class Run:
    """What one run observed, and its verdict."""

    def __init__(self, name, fault):
        self.name = name
        self.fault = fault
        self.failures = []
        self.notes = []
        self._tel = []
        self._msgs = []
        self.client = None  # while set, tel and msgs are the live client's (read under its lock)
        self.fault_t = None

    @property
    def tel(self):
        if self.client:
            with self.client.lock:
                return list(self.client.tel)
        return self._tel

    @tel.setter
    def tel(self, value):
        self._tel = value

    @property
    def msgs(self):
        if self.client:
            with self.client.lock:
                return list(self.client.msgs)
        return self._msgs

    @msgs.setter
    def msgs(self, value):
        self._msgs = value

    def check(self, ok, why):
        if not ok:
            self.failures.append(why)
        return ok

    def msgs_after(self, t0=None):
        t0 = self.fault_t if t0 is None else t0
        return [m for m in self.msgs if t0 is None or m[0] >= t0 - 0.5]

    def saw(self, level, source, pattern, t0=None):
        rx = re.compile(pattern)
        return any(m[1] == level and m[2] == source and rx.search(m[3])
                   for m in self.msgs_after(t0))

    def modes_after(self, t0=None):
        t0 = self.fault_t if t0 is None else t0
        return [tel.get("mode") for tel in self.tel if t0 is None or float(tel["t"]) >= t0]

    def expect_msg(self, level, source, pattern, what, wait_s=5.0):
        """While a client is live, waits up to wait_s wall s for the MSG: messages are flushed
        after each simulation batch, TEL's mode can show a change before them."""
        if self.client:
            rx = re.compile(pattern)
            t0 = self.fault_t
            self.client.wait(lambda c: any(
                m[1] == level and m[2] == source and rx.search(m[3]) and
                (t0 is None or m[0] >= t0 - 0.5) for m in c.msgs), wait_s)
        self.check(self.saw(level, source, pattern), f"no 'MSG {level} {source}' {what}")

    def expect_mode(self, mode, what):
        self.check(mode in self.modes_after(), f"never mode={mode} ({what})")


def check_invariants(run, geofence, daemon_rc, killed, report_path=None):
    lo, hi = geofence
    if daemon_rc is not None and daemon_rc < 0 and not killed:
        run.check(False, f"daemon died by signal {-daemon_rc}")
    if daemon_rc is not None and daemon_rc not in (0, 1, -signal.SIGTERM) and not killed:
        run.check(False, f"daemon exit status {daemon_rc}")
    crashed = [t for t in run.tel if t.get("mode") == "crashed"]
    run.check(not crashed, f"collision at t={crashed[0]['t']} s" if crashed else "")
    for tel in run.tel:
        try:
            p = [float(tel["gt_x"]), float(tel["gt_y"]), float(tel["gt_z"])]
        except (KeyError, ValueError):
            continue
        if any(p[i] < lo[i] - GEOFENCE_TOLERANCE_M or p[i] > hi[i] + GEOFENCE_TOLERANCE_M
               for i in range(3)):
            run.check(False, "outside the geofence at t=%s s: (%.2f, %.2f, %.2f)" %
                      (tel["t"], *p))
            break
    if report_path and os.path.exists(report_path):
        with open(report_path) as f:
            report = json.load(f)
        run.check(report.get("collisions", 0) == 0,
                  f"flight report: {report.get('collisions')} collisions")
        run.report = report


def check_logs(run, tool, logs, last_clean):
    """Every log of the run (one per flight, BLACKBOX.md section 1.1) opens; every one but the
    last ended cleanly (it was closed when the vehicle landed); the last as last_clean says."""
    if not logs:
        return run.check(False, "no black-box log was written")
    for i, path in enumerate(logs):
        check_blackbox(run, tool, path, expect_clean=last_clean or i + 1 < len(logs))
    if len(logs) > 1:
        run.notes.append(f"{len(logs)} logs")
    return True


def check_blackbox(run, tool, path, expect_clean):
    """Opens the log with kestrel-tool log-info; True when it opens as expected."""
    if path is None:
        return run.check(False, "no black-box log was written")
    if not tool or not os.path.exists(tool):
        return check_blackbox_sqlite(run, path, expect_clean)
    p = subprocess.run([tool, "log-info", path], capture_output=True, text=True, timeout=60)
    if p.returncode != 0:
        return run.check(False, f"log-info failed ({p.returncode}): {p.stderr.strip()[:200]}")
    out = p.stdout
    if expect_clean:
        return run.check("complete: the recording ended cleanly" in out,
                         "black box did not end cleanly: " + damage_line(out))
    return run.check("incomplete:" in out or "complete:" in out,
                     "black box not recovered: " + damage_line(out))


def damage_line(out):
    for line in out.splitlines():
        if line.startswith(("complete", "incomplete", "empty")):
            return line[:160]
    return out.strip()[-160:]


def check_blackbox_sqlite(run, path, expect_clean):
    """Fallback without kestrel-tool: opens a COPY with Python's sqlite3 (opening the original
    read-write would checkpoint it), runs integrity_check and looks for records."""
    import sqlite3
    note = "logs checked with sqlite3 (kestrel-tool not found)"
    if note not in run.notes:
        run.notes.append(note)
    with tempfile.TemporaryDirectory() as tmp:
        for suffix in ("", "-wal"):
            if os.path.exists(path + suffix):
                shutil.copy(path + suffix, os.path.join(tmp, "copy.kbb" + suffix))
        try:
            db = sqlite3.connect(os.path.join(tmp, "copy.kbb"))
            ok = db.execute("PRAGMA integrity_check").fetchone()[0]
            tables = [r[0] for r in db.execute("SELECT name FROM sqlite_master WHERE type='table'")]
            db.close()
        except sqlite3.Error as e:
            return run.check(False, f"black box does not open: {e}")
    return run.check(ok == "ok" and tables, f"black box integrity: {ok}")


# --------------------------------------------------------------------------------------------
# Flying.

def wait_mode(c, modes, timeout):
    return c.wait(lambda s: s.tel and s.tel[-1].get("mode") in modes, timeout)


def takeoff(c, height=1.0, timeout=60.0):
    """TAKEOFF once the pre-flight checklist passes (the daemon refuses it before).
    It first waits for 2 s of simulation: a TAKEOFF accepted within the daemon's first
    simulation batch at --speed max is followed at once by a link-loss HOLD (and a landing
    30 s later) although the pilot is connected - a daemon bug the campaign reports
    (FAULTS.md), not one every leg run should trip over."""
    c.wait(lambda s: s.tel and float(s.tel[-1]["t"]) >= 2.0, timeout)
    deadline = time.monotonic() + timeout * TIME_SCALE
    while time.monotonic() < deadline:
        r = c.command(f"TAKEOFF {height}")
        if r == "OK TAKEOFF":
            break
        if r is None or not r.startswith("ERR state preflight"):
            raise RuntimeError(f"TAKEOFF refused: {r}")
        time.sleep(0.2)
    else:
        raise RuntimeError("the checklist never passed")
    ok = c.wait(lambda s: s.tel and s.tel[-1].get("mode") == "hold" and
                abs(float(s.tel[-1]["z"]) - height) < 0.15, timeout)
    if not ok:
        raise RuntimeError("did not reach the take-off height")


def sim_wait(c, seconds, timeout=60.0):
    t0 = c.sim_time()
    return c.wait(lambda s: s.tel and float(s.tel[-1]["t"]) >= t0 + seconds, timeout)


# --------------------------------------------------------------------------------------------
# Expected responses: one function per fault kind, over what the run recorded after the fault.

SENSOR_LABEL = {"imu": "orientation sensor", "lidar": "LiDAR", "sonar": "sonar",
                "baro": "barometer"}


def expect_timeout_response(run, sensor, cleared):
    label = SENSOR_LABEL[sensor]
    if sensor == "imu":
        run.expect_msg("error", "Safety", r"orientation sensor timeout .*level trim",
                       "orientation-sensor timeout: level trim, just below hover")
    elif sensor == "sonar":
        run.expect_msg("error", "Safety", r"sonar timeout .*controlled descent",
                       "sonar timeout: controlled descent")
        run.expect_mode("land", "sonar timeout → controlled descent")
        run.expect_mode("landed", "sonar timeout → landed")
    elif sensor == "lidar":
        run.expect_msg("error", "Safety", r"LiDAR timeout .*holding", "LiDAR timeout: holding")
        if cleared:
            run.expect_mode("hold", "LiDAR timeout → hold")
        else:
            # The hold ended the mission (it abandons the GOTO), possibly before a TEL showed
            # mode=hold: the abandonment's MSG says where the vehicle held.
            run.check(run.saw("warning", "Safety", r"LiDAR timeout stopped the "),
                      "no 'LiDAR timeout stopped the …' (the hold that ended the mission)")
    elif sensor == "baro":
        run.expect_msg("warning", "Safety", r"barometer timeout", "barometer timeout")
    run.expect_msg("warning", "Safety", rf"re-initialising the {label}",
                   "re-initialisation request")
    if cleared and sensor != "sonar":
        run.expect_msg("info", "Safety", rf"{label} re-initialised",
                       "re-initialised once the data is back")


def flight_outcome(run, report):
    """Note how the mission ended (the fault decides whether completing it is expected)."""
    if report is None:
        return
    if report.get("completed"):
        run.notes.append("mission completed")
    else:
        run.notes.append("mission not completed: " + report.get("failure", "?"))
    fs = report.get("failsafes") or []
    if fs:
        run.notes.append("failsafes " + ",".join(fs))


# --------------------------------------------------------------------------------------------
# Runs.

def sensor_fault_run(opts, geofence, sensor, kind, flight):
    name = f"{sensor}-{kind}"
    run = Run(name, f"FAULT {sensor} {kind}, cleared after {opts.fault_for:g} s ({flight})")
    work = tempfile.mkdtemp(prefix=f"kfc-{name}-", dir=opts.workdir)
    report_path = os.path.join(work, "report.json")
    extra = ["--seed", str(opts.seed)]
    if flight == "mission":
        extra += ["--mission", MISSION, "--report", report_path]
    d = Daemon(opts.onboard, work, extra)
    c = None
    rc = None
    try:
        c = Client(d.port, d.key, "watcher")
        if flight == "leg":
            takeoff(c)
            if c.command("GOTO 5.0 2.0 1.0") != "OK GOTO":
                raise RuntimeError("GOTO refused")
        # The fault once the vehicle is moving (mode=goto) after fault_after s of flight.
        after = 0.5 if flight == "leg" else opts.fault_after
        if not c.wait(lambda s: s.tel and s.tel[-1].get("mode") == "goto" and
                      float(s.tel[-1]["t"]) >= after, 120):
            raise RuntimeError("the vehicle never moved (mode=goto)")
        reply = c.command(f"FAULT {sensor} {kind}")
        if not run.check(reply == f"OK FAULT {sensor} {kind}", f"FAULT refused: {reply}"):
            raise RuntimeError(f"FAULT refused: {reply}")
        run.fault_t = c.sim_time()
        sim_wait(c, opts.fault_for)
        # A mission may end during the fault (a LiDAR timeout's hold abandons the GOTO it
        # interrupts, and WAIT reached fails there): then nothing can be re-initialised.
        run.cleared = c.command(f"FAULT {sensor} clear") == f"OK FAULT {sensor} clear"
        if not run.cleared:
            run.notes.append("the daemon ended the mission before the fault was cleared")
        clear_t = c.sim_time()
        # Then to the end: the mission ends (the daemon exits), or the vehicle is down, or the
        # leg's target is reached (the leg then lands).
        end_wall = time.monotonic() + opts.run_timeout * TIME_SCALE
        if flight == "leg":
            c.wait(lambda s: s.tel and float(s.tel[-1]["t"]) >= clear_t + 3 and
                   s.tel[-1].get("mode") in ("hold", "landed", "crashed"), 60)
            if c.last_tel() and c.last_tel().get("mode") == "hold":
                c.command("LAND")
            wait_mode(c, ("landed", "crashed", "estop"), 60)
        else:
            landed_since = [None]

            def over(s):
                if not s.tel:
                    return False
                tel = s.tel[-1]
                t = float(tel["t"])
                if tel.get("mode") in ("landed", "crashed", "estop") and t > clear_t:
                    if landed_since[0] is None:
                        landed_since[0] = t
                    return t - landed_since[0] >= 2.0
                landed_since[0] = None
                return False
            while time.monotonic() < end_wall and d.proc.poll() is None:
                if c.wait(over, 1.0):
                    break
        rc = d.wait(1.0 if d.proc.poll() is None else 10)
    except RuntimeError as e:
        run.check(False, str(e))
    finally:
        if c:
            with c.lock:
                run.tel, run.msgs = list(c.tel), list(c.msgs)
            c.close()
        still_running = d.proc.poll() is None
        rc2 = d.stop()
        rc = rc2 if rc is None else rc
        if still_running and flight == "mission":
            run.notes.append("stopped with SIGTERM after the vehicle was down")
    if run.fault_t is not None:
        expect_timeout_or_other(run, sensor, kind, getattr(run, "cleared", False))
    check_invariants(run, geofence, rc, False, report_path if flight == "mission" else None)
    flight_outcome(run, getattr(run, "report", None))
    check_logs(run, opts.tool, d.logs(), last_clean=True)
    run.workdir = work
    return run


def expect_timeout_or_other(run, sensor, kind, cleared):
    if kind == "timeout" and sensor in SENSOR_LABEL:
        expect_timeout_response(run, sensor, cleared=cleared)
        return
    if sensor == "battery" and kind in ("timeout", "garbage"):
        # The battery monitor (onboard/daemon/battery_monitor.h): silent for 2 s, or only
        # implausible samples, is a stale monitor: a Warning, and an Info once it is back.
        run.check(run.saw("warning", "Safety", r"battery monitor silent for"),
                  "no 'battery monitor silent' warning")
        run.check(run.saw("info", "Safety", r"battery monitor back"),
                  "no 'battery monitor back' after the fault cleared")
        if kind == "garbage":
            run.check(run.saw("warning", "Safety", r"battery monitor: implausible sample"),
                      "no 'implausible sample' warning")
        return
    # No response is documented for a frozen or garbled sensor, nor for the dosimeter (not
    # flight-critical): the invariants decide.
    noticed = [m for m in run.msgs_after() if m[2] in ("Safety", "Control") and
               m[1] in ("warning", "error", "fatal")]
    # The first such warning is not necessarily about the fault (a ramped floor, a SLAM
    # coast): it is printed so a reader can judge, not counted as a detection.
    if noticed:
        run.notes.append("first Safety/Control warning after the fault: '%s %s %s'" %
                         noticed[0][1:4])
    elif sensor != "dosimeter":
        run.notes.append("no Safety/Control warning after the fault")


def link_run(opts, geofence, how):
    """how = 'drop' (RST, reconnect without claiming: lands after --link-loss-land) or
    'pilot-quit' (QUIT mid-GOTO, reconnect, PILOT claim, a command cancels the landing)."""
    name = "link-drop" if how == "drop" else "pilot-disconnect"
    land_s = opts.link_loss_land
    run = Run(name, ("pilot's link dies (RST) mid-GOTO" if how == "drop" else
                     "pilot sends QUIT mid-GOTO, reconnects, claims the seat") +
              f"; --link-loss-land {land_s:g}")
    work = tempfile.mkdtemp(prefix=f"kfc-{name}-", dir=opts.workdir)
    d = Daemon(opts.onboard, work, ["--seed", str(opts.seed), "--link-loss-land", str(land_s)],
               speed=opts.link_speed)
    pilot = watcher = None
    rc = None
    try:
        pilot = Client(d.port, d.key, "pilot")
        if not run.check(pilot.role == "pilot", f"first client is {pilot.role}, not pilot"):
            raise RuntimeError("no pilot")
        watcher = Client(d.port, d.key, "watcher")
        run.client = watcher
        takeoff(pilot)
        if pilot.command("GOTO 5.0 2.0 1.0") != "OK GOTO":
            raise RuntimeError("GOTO refused")
        sim_wait(watcher, 2.0)
        run.fault_t = watcher.sim_time()
        if how == "drop":
            pilot.close(abort=True)
        else:
            pilot.command("QUIT")
            pilot.close()
        pilot = None
        # Hold at once: the stale GOTO is not continued.
        run.check(wait_mode(watcher, ("hold",), 10), "no HOLD after the pilot went")
        hold_tel = watcher.last_tel()
        run.expect_msg("warning", "Safety", r"link lost: no pilot connected; holding",
                       "link lost: holding")
        sim_wait(watcher, 1.0)
        again = Client(d.port, d.key, "reconnected")
        run.check(again.role == "observer",
                  f"a reconnecting client got '{again.role}' without claiming the seat")
        if how == "drop":
            # A pilot merely reconnecting does not cancel the landing (it is an observer here).
            ok = wait_mode(watcher, ("land",), 60)
            run.check(ok, f"no LAND {land_s:g} s after the link loss")
            if ok:
                t_land = watcher.sim_time()
                run.check(t_land - run.fault_t >= land_s - 1.0,  # TEL t: 1 s batches
                          f"landed after {t_land - run.fault_t:.1f} s, before {land_s:g} s")
            run.expect_msg("warning", "Safety", r"link lost for .* landing", "landing after it")
            run.check(wait_mode(watcher, ("landed",), 60), "never landed")
            tx_after = watcher.last_tel()
            run.check(abs(float(tx_after["tx"]) - 5.0) > 0.5 or
                      abs(float(tx_after["ty"]) - 2.0) > 0.5,
                      "the stale GOTO target was continued")
            again.close()
        else:
            r = again.command("PILOT claim")
            run.check(r is not None and r.startswith("OK PILOT"), f"PILOT claim: {r}")
            r = again.command("GOTO 2.0 0.0 1.0")
            run.check(r == "OK GOTO", f"GOTO from the new pilot refused ({r})")
            run.expect_msg("info", "Safety", r"link-loss landing cancelled",
                           "the pilot's command cancels the landing")
            run.check(wait_mode(watcher, ("goto",), 10), "the new pilot's GOTO not flown")
            # Fly home well past --link-loss-land: the cancelled countdown must not land it.
            sim_wait(watcher, land_s + 2)
            run.check("land" not in watcher_modes_since(watcher, run.fault_t + 1.5),
                      "landed although the pilot's command cancelled the countdown")
            again.command("LAND")
            run.check(wait_mode(watcher, ("landed",), 60), "never landed after LAND")
            again.close()
        if hold_tel:
            run.notes.append("held at (%s, %s, %s)" % (hold_tel["x"], hold_tel["y"],
                                                       hold_tel["z"]))
    except RuntimeError as e:
        run.check(False, str(e))
    finally:
        if pilot:
            pilot.close()
        if watcher:
            run.client = None
            with watcher.lock:
                run.tel, run.msgs = list(watcher.tel), list(watcher.msgs)
            watcher.close()
        rc = d.stop()
    check_invariants(run, geofence, rc, False)
    check_logs(run, opts.tool, d.logs(), last_clean=True)
    run.workdir = work
    return run


def watcher_modes_since(c, t0):
    with c.lock:
        return [tel.get("mode") for tel in c.tel if float(tel["t"]) >= t0]


def gamepad_run(opts, geofence):
    """The pilot flies on VEL at 10 Hz (a gamepad), then the refreshes stop (unplugged, no HOLD
    sent): the vehicle holds by itself after the VEL timeout (0.2 s) and stops. At --speed 1:
    at --speed max the simulation runs in batches of 1 s, longer than the VEL timeout, so a
    client cannot refresh VEL at a rate the vehicle sees."""
    run = Run("gamepad-unplug", "VEL 0.4 m/s forward at 10 Hz, then no refresh, no HOLD")
    work = tempfile.mkdtemp(prefix="kfc-gamepad-", dir=opts.workdir)
    # Real time, or as much slower as the build is: the daemon must keep the pace for the
    # 10 Hz refreshes (wall time) to mean 10 Hz to the vehicle.
    d = Daemon(opts.onboard, work, ["--seed", str(opts.seed)], speed=f"{1 / TIME_SCALE:g}")
    pilot = None
    rc = None
    try:
        pilot = Client(d.port, d.key, "pilot")
        run.client = pilot
        takeoff(pilot)
        for _ in range(round(20 * TIME_SCALE)):  # 2 s of simulation, refreshed at 10 Hz wall
            pilot.send("VEL 0.40 0 0 0")
            time.sleep(0.1)
        run.check("vel" in [tel.get("mode") for tel in pilot.tel[-50:]], "VEL was never flown")
        run.fault_t = pilot.sim_time()
        run.check(wait_mode(pilot, ("hold",), 10), "no hold after the VEL refreshes stopped")
        run.expect_msg("warning", "Control", r"VEL timeout: holding", "VEL timeout")
        with pilot.lock:
            held = [tel for tel in pilot.tel if tel.get("mode") == "hold" and
                    float(tel["t"]) >= run.fault_t]
        if held:
            dt = float(held[0]["t"]) - run.fault_t
            run.check(dt <= 0.2 + 0.15, f"held {dt:.2f} s after the last VEL (timeout 0.2 s)")
            run.notes.append(f"hold {dt:.2f} s after the last VEL (TEL resolution ~0.1 s)")
        sim_wait(pilot, 5.0)
        tel = pilot.last_tel()
        # How far the vehicle went after the last VEL, and whether it has stopped 5 s later:
        # the stale VEL continued would be 2 m in 5 s. The hold brakes on the planner's ramp.
        with pilot.lock:
            after = [t for t in pilot.tel if float(t["t"]) >= run.fault_t]
        p0 = (float(after[0]["gt_x"]), float(after[0]["gt_y"]))
        dist = [((float(t["gt_x"]) - p0[0]) ** 2 + (float(t["gt_y"]) - p0[1]) ** 2) ** 0.5
                for t in after]
        far = max(dist)
        stop_t = next((float(t["t"]) - run.fault_t for t, d_ in zip(after, dist)
                       if d_ >= far - 0.02), None)
        run.check(far < 1.0, f"went {far:.2f} m after the last VEL (the stale command: 2 m)")
        last = [t for t in after if float(t["t"]) >= float(tel["t"]) - 0.5]
        moved = ((float(last[-1]["gt_x"]) - float(last[0]["gt_x"])) ** 2 +
                 (float(last[-1]["gt_y"]) - float(last[0]["gt_y"])) ** 2) ** 0.5
        run.check(moved < 0.05, f"still moving 5 s after the last VEL ({moved:.2f} m in 0.5 s)")
        run.notes.append(f"braked over {far:.2f} m, stopped {stop_t:.1f} s after the last VEL")
        run.check(tel.get("mode") == "hold", f"mode={tel.get('mode')} 5 s after the unplug")
    except RuntimeError as e:
        run.check(False, str(e))
    finally:
        if pilot:
            run.client = None
            with pilot.lock:
                run.tel, run.msgs = list(pilot.tel), list(pilot.msgs)
            pilot.close()
        rc = d.stop()
    check_invariants(run, geofence, rc, False)
    check_logs(run, opts.tool, d.logs(), last_clean=True)
    run.workdir = work
    return run


def restart_run(opts, geofence):
    """kill -9 mid-mission, then a new daemon on the same black-box folder."""
    run = Run("daemon-restart", "kill -9 mid-mission, restart on the same folders")
    work = tempfile.mkdtemp(prefix="kfc-restart-", dir=opts.workdir)
    d = Daemon(opts.onboard, work, ["--seed", str(opts.seed), "--mission", MISSION], tag="first")
    c = None
    try:
        c = Client(d.port, d.key, "watcher")
        if not c.wait(lambda s: s.tel and s.tel[-1].get("mode") == "goto" and
                      float(s.tel[-1]["t"]) >= opts.fault_after, 120):
            raise RuntimeError("the vehicle never moved (mode=goto)")
        run.fault_t = c.sim_time()
        before = c.last_tel()
        d.proc.send_signal(signal.SIGKILL)
        rc = d.stop()
        run.check(rc == -signal.SIGKILL, f"first daemon exit {rc}")
        with c.lock:
            run.tel, run.msgs = list(c.tel), list(c.msgs)
        c.close()
        c = None
        check_invariants(run, geofence, None, True)
        first_logs = d.logs()
        check_logs(run, opts.tool, first_logs, last_clean=False)
        run.notes.append("killed at t=%s s, z=%s m, mode=%s" %
                         (before["t"], before["z"], before["mode"]))
        # The restart: a new simulated vehicle, on the ground. No mission: nothing to fly.
        d2 = Daemon(opts.onboard, work, ["--seed", str(opts.seed)], tag="second")
        try:
            c = Client(d2.port, d2.key, "reconnected")
            c.wait(lambda s: len(s.tel) >= 5, 20)
            modes = {tel.get("mode") for tel in c.tel}
            run.check(modes == {"landed"}, f"after the restart: modes {sorted(modes)}")
            tel = c.last_tel()
            run.check(abs(float(tel["tx"])) < 0.5 and abs(float(tel["ty"])) < 0.5 and
                      float(tel["tz"]) < 0.5,
                      f"a target survived the restart: ({tel['tx']}, {tel['ty']}, {tel['tz']})")
            logs = d2.logs()
            run.check(set(first_logs) < set(logs),
                      f"expected the old logs and a new one, found {len(logs)}")
            r = c.command("TAKEOFF 1.0")
            run.check(r is not None and (r == "OK TAKEOFF" or r.startswith("ERR state preflight")),
                      f"TAKEOFF after the restart: {r}")
            if r and r.startswith("ERR state preflight"):
                run.notes.append("TAKEOFF gated: " + r[len("ERR state "):][:60])
            c.close()
            c = None
        finally:
            rc2 = d2.stop()
            run.check(rc2 == 0, f"second daemon exit {rc2}")
        new_logs = [p for p in d2.logs() if p not in first_logs]
        check_logs(run, opts.tool, new_logs, last_clean=True)
    except RuntimeError as e:
        run.check(False, str(e))
    finally:
        if c:
            c.close()
        if d.proc.poll() is None:
            d.stop(signal.SIGKILL)
    run.workdir = work
    return run


def disk_full_run(opts, geofence):
    run = Run("disk-full", "black box writes fail after 600 KiB (RLIMIT_FSIZE), whole mission")
    work = tempfile.mkdtemp(prefix="kfc-diskfull-", dir=opts.workdir)
    report_path = os.path.join(work, "report.json")
    d = Daemon(opts.onboard, work, ["--seed", str(opts.seed), "--mission", MISSION,
                                    "--report", report_path], fsize_kib=600)
    c = None
    rc = None
    try:
        c = Client(d.port, d.key, "watcher")
        rc = d.wait(opts.run_timeout)
        with c.lock:
            run.tel, run.msgs = list(c.tel), list(c.msgs)
    except RuntimeError as e:
        run.check(False, str(e))
    finally:
        if c:
            c.close()
        rc = d.stop() if rc is None else rc
    run.fault_t = 0.0
    run.expect_msg("fatal", "Blackbox", r"recording stopped: .*the flight goes on",
                   "recording stopped")
    check_invariants(run, geofence, rc, False, report_path)
    report = getattr(run, "report", None)
    run.check(report is not None and report.get("completed"),
              "the mission did not complete on a full disk")
    flight_outcome(run, report)
    check_logs(run, opts.tool, d.logs(), last_clean=False)
    run.workdir = work
    return run


# --------------------------------------------------------------------------------------------
# Device runs: the simulator behind the emulated UTM-30LX, MTi and SRF02 (`--through-devices`),
# read back through the real drivers, with one byte-level fault (`--device-fault`) mid-GOTO.
# Real time (the drivers' timeouts are wall-clock): `--speed 1`.

LEG_TARGET = (5.0, 2.0, 1.0)
DEVICE_SOURCE = {"lidar": "LiDAR", "imu": "IMU", "sonar": "Sonar"}
DEVICE_FAULT_AT = 16.0  # s of simulation: after the handshakes, the checklist and the take-off


def device_fault_run(opts, geofence, spec):
    """spec: name, device, kind, duration, expect (list of (level, source, regex, what)),
    absent (the same, must not appear), reach (the leg's target must be reached), land (the
    vehicle must land by itself)."""
    name, device, kind, duration = spec["name"], spec["device"], spec["kind"], spec["duration"]
    at = DEVICE_FAULT_AT
    run = Run(name, f"--through-devices --device-fault {device}:{kind}:{at:g}:{duration:g} "
                    "mid-GOTO (leg)")
    work = tempfile.mkdtemp(prefix=f"kfc-{name}-", dir=opts.workdir)
    d = Daemon(opts.onboard, work,
               ["--seed", str(opts.seed), "--through-devices",
                "--device-fault", f"{device}:{kind}:{at:g}:{duration:g}"], speed="1")
    c = None
    rc = None
    regoto = False
    try:
        c = Client(d.port, d.key, "pilot")
        run.client = c
        takeoff(c, timeout=at)
        if c.sim_time() > at - 1.5:
            raise RuntimeError(f"the take-off ended at t={c.sim_time():.1f} s, too late for the "
                               f"fault at {at:g} s")
        # The GOTO 1 s before the fault, so that it is flying when the bytes go bad.
        c.wait(lambda s: s.tel and float(s.tel[-1]["t"]) >= at - 1.0, 30)
        if c.command("GOTO %g %g %g" % LEG_TARGET) != "OK GOTO":
            raise RuntimeError("GOTO refused")
        c.wait(lambda s: s.tel and float(s.tel[-1]["t"]) >= at, 30)
        run.fault_t = at
        tel = c.last_tel()
        run.notes.append(f"mode={tel.get('mode')} at the fault")
        end = at + duration
        c.wait(lambda s: s.tel and float(s.tel[-1]["t"]) >= end + 3.0, duration + 30)

        def at_target(s):
            # The flight stack's own verdict (its estimate within the GOTO's tolerance); how far
            # the truth is from the target then is noted below.
            return any(m[1] == "info" and m[2] == "Control" and m[3] == "target reached" and
                       m[0] >= at - 0.5 for m in s.msgs)
        tel = c.last_tel() or {}
        if tel.get("mode") == "hold" and not at_target(c):
            # A LiDAR timeout's hold abandons the GOTO (safety_monitor.cpp): once the data is
            # back the pilot sends it again, as a pilot would.
            regoto = c.command("GOTO %g %g %g" % LEG_TARGET) == "OK GOTO"
            if regoto:
                run.notes.append("GOTO sent again after the hold")
        c.wait(lambda s: at_target(s) or (s.tel and s.tel[-1].get("mode") in
                                          ("landed", "crashed", "estop")), 40)
        reached = at_target(c)
        tel = c.last_tel()
        if reached:
            err = sum((float(tel[k]) - v) ** 2
                      for k, v in zip(("gt_x", "gt_y", "gt_z"), LEG_TARGET)) ** 0.5
            run.notes.append(f"leg target reached (true position {err:.2f} m from it)")
        else:
            run.notes.append(f"leg target not reached (mode={tel.get('mode')})")
        # The driver's own account: link state and error count (checksums, bad frames, failed
        # opens, missed replies) as STATUS gives them to the station.
        st = c.status(device) or {}
        run.device_errors = int(st.get("errors", "0"))
        run.notes.append(f"STATUS {device}: link={st.get('link')} errors={st.get('errors')}")
        if spec.get("errors"):
            run.check(run.device_errors > 0, f"STATUS {device} counted no error")
        if spec.get("no_errors"):
            run.check(run.device_errors == 0, f"STATUS {device} counted {run.device_errors} errors")
        if spec.get("reach"):
            run.check(reached, "the leg's target was not reached")
        if spec.get("land"):
            run.check(c.last_tel().get("mode") in ("land", "landed"),
                      f"expected a landing, mode={c.last_tel().get('mode')}")
        for level, source, pattern, what in spec.get("expect", []):
            run.expect_msg(level, source, pattern, what, wait_s=3.0)
        for level, source, pattern, what in spec.get("absent", []):
            run.check(not run.saw(level, source, pattern),
                      f"unexpected 'MSG {level} {source}' {what}")
        # What the stack and the driver said, for the reader: the first of each source.
        for src in (DEVICE_SOURCE[device], "Safety"):
            said = [m for m in run.msgs_after() if m[2] == src and m[1] != "info"]
            if said:
                run.notes.append(f"first {src}: '{said[0][1]} {said[0][3][:120]}'")
        back = [m for m in run.msgs_after() if m[2] == "Safety" and
                "re-initialised: data again" in m[3]]
        if back:
            run.notes.append(back[0][3])
        if device != "imu":
            # An IMU timeout without an IMU fault: a gap of 0.1 s in the orientation samples
            # (seen on the loaded 2-core build machine, FAULTS.md); counted, for the reader.
            imu_t = [m[0] for m in run.msgs if m[2] == "Safety" and
                     "orientation sensor timeout" in m[3]]
            if imu_t:
                run.notes.append("IMU timeout without an IMU fault at t=" +
                                 ",".join(f"{t:.1f}" for t in imu_t))
        if c.last_tel().get("mode") not in ("land", "landed", "crashed", "estop"):
            c.command("LAND")
        wait_mode(c, ("landed", "crashed", "estop"), 40)
    except RuntimeError as e:
        run.check(False, str(e))
    finally:
        if c:
            run.client = None
            with c.lock:
                run.tel, run.msgs = list(c.tel), list(c.msgs)
            c.close()
        rc = d.stop()
    check_invariants(run, geofence, rc, False)
    check_logs(run, opts.tool, d.logs(), last_clean=True)
    run.workdir = work
    return run


def dev(device, kind, duration, **kw):
    return dict(name=f"dev-{device}-{kind}", device=device, kind=kind, duration=duration, **kw)


# The responses observed and judged right (FAULTS.md, "Device runs").
LIDAR_TIMEOUT = [
    ("error", "Safety", r"LiDAR timeout \(no data for 0\.[0-9]+ s\): holding on the IMU",
     "LiDAR timeout: holding on the IMU"),
    ("warning", "Safety", r"re-initialising the LiDAR", "re-initialisation request"),
    ("info", "LiDAR", r"UTM-30LX .* on .*: MD steps", "the driver's handshake again"),
    ("info", "Safety", r"LiDAR re-initialised: data again after [0-9.]+ s", "data again"),
]
IMU_TIMEOUT = [
    ("error", "Safety", r"orientation sensor timeout \(no data for 0\.[0-9]+ s\): level trim",
     "IMU timeout: level trim (Table 5.2)"),
    ("warning", "Safety", r"re-initialising the orientation sensor", "re-initialisation request"),
    ("info", "IMU", r"MTi-G-710.* firmware", "the driver's configuration again"),
    ("info", "Safety", r"orientation sensor re-initialised: data again after [0-9.]+ s",
     "data again"),
]
SONAR_TIMEOUT = [
    ("error", "Safety", r"sonar timeout \(no data for 0\.[0-9]+ s\): controlled descent",
     "sonar timeout: controlled descent"),
    ("warning", "Safety", r"re-initialising the sonar", "re-initialisation request"),
    ("info", "Safety", r"sonar re-initialised: data again after [0-9.]+ s", "data again"),
]
NO_LIDAR_TIMEOUT = [("error", "Safety", r"LiDAR timeout", "LiDAR timeout")]
NO_IMU_TIMEOUT = [("error", "Safety", r"orientation sensor timeout", "IMU timeout")]
QUIET = {"lidar": [("warning", "LiDAR", r".", "(nothing was lost)"),
                   ("error", "LiDAR", r".", "(nothing was lost)")] + NO_LIDAR_TIMEOUT,
         "imu": [("warning", "IMU", r".", "(nothing was lost)"),
                 ("error", "IMU", r".", "(nothing was lost)")] + NO_IMU_TIMEOUT}

DEVICE_RUNS = [
    # Short byte damage (shorter than the LiDAR timeout, 0.3 s): replies dropped, the first one
    # named; the flight goes on.
    dev("lidar", "corrupt", 0.2, reach=True, errors=True, absent=NO_LIDAR_TIMEOUT,
        expect=[("warning", "LiDAR", r"reply dropped on .*: line [0-9]+ sum is",
                 "naming the dropped reply and its bad sum")]),
    dev("lidar", "garbage", 0.2, reach=True, errors=True, absent=NO_LIDAR_TIMEOUT,
        expect=[("warning", "LiDAR", r"reply dropped on .*line 1 .* does not start with a "
                 r"command symbol", "naming the garbled echo")]),
    # No byte lost: nothing to say, nothing counted.
    dev("lidar", "split", 3.0, reach=True, no_errors=True, absent=QUIET["lidar"]),
    dev("lidar", "merge", 3.0, reach=True, no_errors=True, absent=QUIET["lidar"]),
    # Longer than the LiDAR timeout: hold, re-initialisation, data again; the pilot re-sends
    # the GOTO the hold abandoned.
    dev("lidar", "stop", 2.0, reach=True, expect=[
        ("warning", "LiDAR", r"no scan from .* for 0\.2[0-9]* s", "the driver's stall")] +
        LIDAR_TIMEOUT),
    dev("lidar", "unplug", 2.0, reach=True, errors=True, expect=[
        ("error", "LiDAR", r"read from .* failed: End of file", "the unplug")] + LIDAR_TIMEOUT),
    dev("lidar", "wrong-baud", 2.0, reach=True, errors=True, expect=[
        ("warning", "LiDAR", r"reply dropped on .*", "the garbled replies")] + LIDAR_TIMEOUT),
    # Short damage: the Xbus driver drops the frames (STATUS imu errors counts them) and warns
    # once per connection.
    dev("imu", "corrupt", 0.05, reach=True, errors=True, absent=NO_IMU_TIMEOUT,
        expect=[("warning", "IMU", r"frame dropped on .*: bad checksum", "the dropped frames")]),
    # Garbage between frames: the Xbus decoder resynchronises on the preamble, no frame lost.
    dev("imu", "garbage", 2.0, reach=True, absent=NO_IMU_TIMEOUT),
    dev("imu", "split", 3.0, reach=True, no_errors=True, absent=QUIET["imu"]),
    dev("imu", "merge", 3.0, reach=True, no_errors=True, absent=QUIET["imu"]),
    # IMU lost longer than its timeout (0.1 s): Table 5.2's response, level trim, then data
    # again once the driver is re-initialised.
    dev("imu", "stop", 2.0, reach=True, expect=[
        ("error", "Control", r"IMU timeout: level trim", "the flight stack's level trim")] +
        IMU_TIMEOUT),
    dev("imu", "unplug", 2.0, reach=True, expect=[
        ("error", "IMU", r"read from .* failed: End of file", "the unplug")] + IMU_TIMEOUT),
    # Garbled bytes: the IMU timeout (0.1 s) re-initialises the driver before its own stall
    # (0.2 s) would speak; the restarted driver cannot configure the device and says so (a
    # re-initialisation leaves a driver that is configuring alone, so its 3 tries can end).
    dev("imu", "wrong-baud", 3.0, reach=True, expect=IMU_TIMEOUT + [
        ("error", "IMU", r"no answer to GoToConfig after 3 tries at 921600 baud",
         "the configuration that fails")]),
    # The SRF02's reply has no checksum: a flipped bit is a wrong range the driver cannot see
    # (+2.56 m at 1 m); the height estimator takes it as a floor edge. Nothing said.
    dev("sonar", "corrupt", 2.0, reach=True),
    dev("sonar", "garbage", 2.0, reach=True, expect=[
        ("warning", "Control", r"sonar out of range or lost: height from barometer",
         "height handed to the barometer")]),
    # Sonar lost longer than its timeout (0.5 s): controlled descent, landed.
    dev("sonar", "stop", 2.0, land=True, expect=[
        ("warning", "Sonar", r"no reply from the SRF02 .* to 3 requests in a row",
         "the driver's stall")] + SONAR_TIMEOUT),
    dev("sonar", "unplug", 2.0, land=True, errors=True, expect=[
        ("error", "Sonar", r"read from .* failed: End of file", "the unplug")] + SONAR_TIMEOUT),
]
# In --quick (ctest): the LiDAR's and the IMU's unplug, the whole reconnection path of each.
QUICK_DEVICE_RUNS = ["dev-lidar-unplug", "dev-imu-unplug"]


# --------------------------------------------------------------------------------------------

SENSORS = ["imu", "lidar", "sonar", "baro", "dosimeter", "battery"]
KINDS = ["timeout", "freeze", "garbage"]


def campaign(quick):
    """(name, callable(opts, geofence)) in order."""
    runs = []
    if quick:
        for sensor, kind in (("sonar", "timeout"), ("lidar", "timeout"), ("lidar", "freeze"),
                             ("imu", "garbage")):
            runs.append((f"{sensor}-{kind}",
                         lambda o, g, s=sensor, k=kind: sensor_fault_run(o, g, s, k, "leg")))
        runs.append(("link-drop", lambda o, g: link_run(o, g, "drop")))
        runs.append(("pilot-disconnect", lambda o, g: link_run(o, g, "pilot-quit")))
        runs.append(("gamepad-unplug", gamepad_run))
        for spec in DEVICE_RUNS:
            if spec["name"] in QUICK_DEVICE_RUNS:
                runs.append((spec["name"], lambda o, g, sp=spec: device_fault_run(o, g, sp)))
        return runs
    for sensor in SENSORS:
        for kind in KINDS:
            runs.append((f"{sensor}-{kind}",
                         lambda o, g, s=sensor, k=kind: sensor_fault_run(o, g, s, k, "mission")))
    runs.append(("link-drop", lambda o, g: link_run(o, g, "drop")))
    runs.append(("pilot-disconnect", lambda o, g: link_run(o, g, "pilot-quit")))
    runs.append(("gamepad-unplug", gamepad_run))
    runs.append(("daemon-restart", restart_run))
    runs.append(("disk-full", disk_full_run))
    for spec in DEVICE_RUNS:
        runs.append((spec["name"], lambda o, g, sp=spec: device_fault_run(o, g, sp)))
    return runs


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--onboard", required=True, help="the kestrel-onboard binary")
    ap.add_argument("--tool", help="kestrel-tool, for log-info (default: next to --onboard)")
    ap.add_argument("--only", help="comma-separated run names (see --list)")
    ap.add_argument("--quick", action="store_true", help="the short subset on leg flights")
    ap.add_argument("--list", action="store_true", help="print the run names and exit")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--fault-after", type=float, default=30.0,
                    help="mission runs: s of simulation before the fault (default 30)")
    ap.add_argument("--fault-for", type=float, default=5.0,
                    help="s of simulation the fault lasts before FAULT clear (default 5)")
    ap.add_argument("--link-loss-land", type=float, default=5.0,
                    help="the daemon's --link-loss-land for the link runs (default 5 s)")
    ap.add_argument("--link-speed", default="max",
                    help="--speed of the daemon in the link runs (default max)")
    ap.add_argument("--run-timeout", type=float, default=240.0,
                    help="wall s a mission run may take (default 240)")
    ap.add_argument("--keep", help="keep each run's folder (logs, stderr) under this folder")
    ap.add_argument("--json", action="store_true", help="one JSON object on stdout at the end")
    opts = ap.parse_args()

    runs = campaign(opts.quick)
    if opts.list:
        print("\n".join(n for n, _ in runs))
        return 0
    if opts.only:
        wanted = opts.only.split(",")
        unknown = [w for w in wanted if w not in [n for n, _ in runs]]
        if unknown:
            print(f"fault-campaign: unknown run(s) {','.join(unknown)} (see --list)",
                  file=sys.stderr)
            return 2
        runs = [(n, f) for n, f in runs if n in wanted]
    if not os.access(opts.onboard, os.X_OK):
        print(f"fault-campaign: {opts.onboard} is not an executable", file=sys.stderr)
        return 2
    if opts.tool is None:
        opts.tool = os.path.join(os.path.dirname(os.path.abspath(opts.onboard)), "kestrel-tool")
    if opts.keep:
        os.makedirs(opts.keep, exist_ok=True)
    opts.workdir = opts.keep or tempfile.mkdtemp(prefix="kestrel-fault-campaign-")
    geofence = read_geofence(SCENARIO)

    results = []
    failed = 0
    out = sys.stderr if opts.json else sys.stdout
    for name, fn in runs:
        t0 = time.monotonic()
        try:
            run = fn(opts, geofence)
        except Exception as e:  # a bug in the campaign itself is a FAIL, not a traceback
            run = Run(name, "?")
            run.failures.append(f"campaign error: {type(e).__name__}: {e}")
        wall = time.monotonic() - t0
        verdict = "FAIL" if run.failures else "PASS"
        failed += bool(run.failures)
        why = "; ".join(run.failures) if run.failures else "; ".join(run.notes) or "as documented"
        if run.failures and run.notes:
            why += " [" + "; ".join(run.notes) + "]"
        print(f"{verdict} {name:18s} {wall:5.1f}s  {why}", file=out, flush=True)
        results.append({"name": name, "fault": run.fault, "outcome": verdict,
                        "failures": run.failures, "notes": run.notes,
                        "fault_t": run.fault_t, "wall_s": round(wall, 1),
                        "workdir": getattr(run, "workdir", None)})
    print(f"{len(results) - failed}/{len(results)} passed", file=out)
    if opts.json:
        print(json.dumps({"seed": opts.seed, "passed": len(results) - failed,
                          "failed": failed, "runs": results}, indent=1))
    if not opts.keep:
        shutil.rmtree(opts.workdir, ignore_errors=True)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
