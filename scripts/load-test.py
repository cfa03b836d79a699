#!/usr/bin/env python3
"""Load test for kestrel-onboard's RLLC server (issue 9 §3), on loopback.

Phases (each prints its figures):
  1. baseline  - the pilot alone: its TEL rate and the jitter of TEL arrival and of TEL `t`
  2. load      - the pilot plus N observers: every client's TEL rate (min / median), the same
                 jitter figures, and the daemon's resident memory (RSS) sampled every second
  3. flood     - as 2, plus one more client sending PING lines at --flood-rate lines/s (it reads
                 and discards the PONGs): do the others keep their rate? is the flooder cut off?

What it measures is the server side as a client sees it. "Jitter" is the spread of TEL
inter-arrival times (p50 / p99 / max, ms) at the pilot, and of the steps of TEL `t` between
consecutive lines: `t` is the time of the vehicle state the broadcaster read, so its steps show
how evenly the simulated vehicle loop advances (a stalled control loop shows as a long step).
The control loop's own timing comes from the daemon: `STATUS loop` (onboard/daemon/loop_timing.h)
gives, over its last 4000 iterations (10 s at 400 Hz, --speed 1), each iteration's wall time
(exec), the period jitter |period - 2.5 ms| and the pacing lateness, p50 / p99 / max in us. The
pilot asks for it every 10 s of each phase (non-overlapping windows); the phase line prints the
median and the worst of the windows' p99 and the phase's max. The vehicle hovers at 1 m during
all phases (the pilot takes off once the checklist passes; --no-fly keeps it landed) so the loop
runs the whole flight stack. Compare phases of the same run, never across machines. Each phase
also prints STATUS slam's totals since start (daemons with SLAM on its own thread): fixes,
scans dropped because SLAM was busy, and fixes that reached the estimator late.

Logins are limited to 4 at a time: the server allows at most 4 unauthenticated connections
per address (RLLC.md section 3), so a client must not open more than that at once.

  scripts/load-test.py --daemon build/bin/kestrel-onboard [--sim arena] [options]
  scripts/load-test.py --port 1300 --key-file ~/.config/kestrel/rllc.key [--pid PID] [options]
Options: --observers N (64) --seconds S per phase (60; baseline = S/4, at least 20)
         --flood-rate R (100000) --no-fly --json (one JSON object on stdout at the end)
"""

import argparse
import asyncio
import hashlib
import hmac
import json
import os
import re
import secrets
import statistics
import subprocess
import sys
import tempfile
import time


def percentile(values, p):
    if not values:
        return float("nan")
    s = sorted(values)
    k = min(len(s) - 1, max(0, int(round(p / 100.0 * (len(s) - 1)))))
    return s[k]


def read_key(path):
    with open(path, "rb") as f:
        data = f.read()
    if data.endswith(b"\r\n"):
        data = data[:-2]
    elif data.endswith(b"\n"):
        data = data[:-1]
    if not data:
        raise SystemExit(f"load-test: key file {path} is empty")
    return data


def rss_kib(pid):
    if pid is None:
        return None
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1])
    except OSError:
        return None
    return None


class Client:
    """One logged-in RLLC client counting TEL lines."""

    def __init__(self, name):
        self.name = name
        self.reader = None
        self.writer = None
        self.role = None
        self.tel = 0
        self.arrivals = []  # monotonic s of each TEL line (while recording)
        self.tel_t = []  # the daemon's t of each TEL line (while recording)
        self.recording = False
        self.closed = False
        self.task = None
        self.pending = None  # (future, lines) while a command waits for its reply
        self.messages = []  # MSG lines

    async def login(self, host, port, key, timeout=10.0):
        self.reader, self.writer = await asyncio.wait_for(
            asyncio.open_connection(host, port), timeout)
        hello = await asyncio.wait_for(self.reader.readline(), timeout)
        if not hello.startswith(b"HELLO RLLC/1"):
            raise RuntimeError(f"{self.name}: expected HELLO, got {hello!r}")
        auth = await asyncio.wait_for(self.reader.readline(), timeout)
        nonce = auth.decode().split()[1]
        mac = hmac.new(key, nonce.encode(), hashlib.sha256).hexdigest()
        self.writer.write(f"AUTH {mac}\n".encode())
        ok = await asyncio.wait_for(self.reader.readline(), timeout)
        if not ok.startswith(b"OK "):
            raise RuntimeError(f"{self.name}: login refused: {ok!r}")
        self.role = ok.decode().split()[1]
        self.task = asyncio.ensure_future(self.pump())

    async def pump(self):
        try:
            while True:
                line = await self.reader.readline()
                if not line:
                    break
                if line.startswith(b"TEL "):
                    self.tel += 1
                    if self.recording:
                        self.arrivals.append(time.monotonic())
                        m = re.match(rb"TEL t=([-0-9.]+)", line)
                        if m:
                            self.tel_t.append(float(m.group(1)))
                elif line.startswith(b"MSG "):
                    self.messages.append(line.decode(errors="replace").rstrip())
                elif self.pending and line[:4] in (b"STAT", b"OK S", b"OK T", b"ERR "):
                    future, lines = self.pending
                    text = line.decode(errors="replace").rstrip()
                    lines.append(text)
                    if not text.startswith("STAT ") and not future.done():
                        future.set_result(lines)
        except (ConnectionError, asyncio.CancelledError):
            pass
        self.closed = True

    async def command(self, line, timeout=10.0):
        """Sends one command; returns its reply lines (STAT lines first, then OK/ERR)."""
        future = asyncio.get_running_loop().create_future()
        self.pending = (future, [])
        self.writer.write((line + "\n").encode())
        try:
            return await asyncio.wait_for(future, timeout)
        except asyncio.TimeoutError:
            return None
        finally:
            self.pending = None

    async def loop_timing(self):
        """STATUS loop as a dict of floats (None when the daemon has no such component)."""
        return await self.status("loop")

    async def status(self, component):
        """STATUS <component> as a dict (numbers as floats); None when there is no such one."""
        lines = await self.command("STATUS " + component)
        for text in lines or []:
            parts = text.split()
            if parts[:2] == ["STAT", component]:
                out = {}
                for f in parts[2:]:
                    k, _, v = f.partition("=")
                    try:
                        out[k] = float(v)
                    except ValueError:
                        out[k] = v
                return out
        return None

    def start_recording(self):
        self.tel = 0
        self.arrivals = []
        self.tel_t = []
        self.recording = True

    def stop_recording(self):
        self.recording = False

    async def close(self):
        if self.task:
            self.task.cancel()
        if self.writer:
            self.writer.close()


class Flooder:
    def __init__(self, rate):
        self.rate = rate
        self.sent = 0
        self.replies = 0
        self.disconnected_after = None

    async def run(self, host, port, key, seconds):
        c = Client("flooder")
        await c.login(host, port, key)
        c.task.cancel()  # we read raw bytes ourselves
        chunk_lines = 500
        chunk = b"PING f\n" * chunk_lines
        start = time.monotonic()

        async def drain_replies():
            try:
                while True:
                    data = await c.reader.read(65536)
                    if not data:
                        break
                    self.replies += data.count(b"\n")
            except ConnectionError:
                pass

        reader_task = asyncio.ensure_future(drain_replies())
        try:
            while time.monotonic() - start < seconds:
                due = int((time.monotonic() - start) * self.rate)
                while self.sent + chunk_lines <= due:
                    c.writer.write(chunk)
                    self.sent += chunk_lines
                await c.writer.drain()
                if reader_task.done():
                    self.disconnected_after = time.monotonic() - start
                    break
                await asyncio.sleep(0.005)
        except ConnectionError:
            self.disconnected_after = time.monotonic() - start
        reader_task.cancel()
        c.writer.close()
        return time.monotonic() - start


def jitter(values_s):
    d = [(b - a) * 1000.0 for a, b in zip(values_s, values_s[1:])]
    if not d:
        return {"p50_ms": None, "p99_ms": None, "max_ms": None}
    return {"p50_ms": round(percentile(d, 50), 2), "p99_ms": round(percentile(d, 99), 2),
            "max_ms": round(max(d), 2)}


def rates(clients, seconds):
    r = [c.tel / seconds for c in clients]
    return {"clients": len(r), "min_hz": round(min(r), 1), "median_hz": round(statistics.median(r), 1),
            "max_hz": round(max(r), 1), "closed": sum(1 for c in clients if c.closed)}


LOOP_WINDOW_S = 10.0  # STATUS loop keeps 4000 iterations: 10 s at 400 Hz and --speed 1


def loop_summary(windows):
    """The phase's control-loop figures from its STATUS loop windows (us)."""
    if not windows:
        return None
    fig = {"windows": len(windows)}
    for key in ("exec_us", "jitter_us", "late_us"):
        p99 = [w[key + "_p99"] for w in windows if key + "_p99" in w]
        mx = [w[key + "_max"] for w in windows if key + "_max" in w]
        if p99:
            fig[key] = {"p99_median": round(statistics.median(p99), 1),
                        "p99_worst": round(max(p99), 1), "max": round(max(mx), 1)}
    p50 = [w["exec_us_p50"] for w in windows if "exec_us_p50" in w]
    if p50:
        fig["exec_us"]["p50_median"] = round(statistics.median(p50), 1)
    return fig


async def measure(clients, seconds, pid, label, out):
    for c in clients:
        c.start_recording()
    rss = []
    loop = []
    start = time.monotonic()
    end = start + seconds
    next_loop = start + LOOP_WINDOW_S
    while time.monotonic() < end:
        v = rss_kib(pid)
        if v is not None:
            rss.append(v)
        if time.monotonic() >= next_loop:
            next_loop += LOOP_WINDOW_S
            w = await clients[0].loop_timing()
            if w:
                loop.append(w)
        await asyncio.sleep(min(1.0, max(0.0, end - time.monotonic())))
    for c in clients:
        c.stop_recording()
    if not loop or time.monotonic() - (next_loop - LOOP_WINDOW_S) > LOOP_WINDOW_S / 2:
        w = await clients[0].loop_timing()  # the phase's last window
        if w:
            loop.append(w)
    pilot = clients[0]
    slam = await pilot.status("slam")  # SLAM thread: scans never matched, fixes late (totals)
    fig = {"seconds": seconds, "tel": rates(clients, seconds),
           "pilot_arrival_jitter": jitter(pilot.arrivals), "pilot_tel_t_jitter": jitter(pilot.tel_t)}
    if rss:
        fig["rss_kib"] = {"first": rss[0], "last": rss[-1], "max": max(rss)}
    lf = loop_summary(loop)
    if lf:
        fig["control_loop"] = lf
    if slam and "dropped" in slam:
        fig["slam"] = {k: int(slam[k]) for k in ("scans", "dropped", "late") if k in slam}
    out[label] = fig
    t = fig["tel"]
    print(f"{label}: {t['clients']} clients, TEL min {t['min_hz']} / median {t['median_hz']} Hz, "
          f"closed {t['closed']}; pilot TEL arrival p50/p99/max "
          f"{fig['pilot_arrival_jitter']['p50_ms']}/{fig['pilot_arrival_jitter']['p99_ms']}/"
          f"{fig['pilot_arrival_jitter']['max_ms']} ms; state t step p50/p99 "
          f"{fig['pilot_tel_t_jitter']['p50_ms']}/{fig['pilot_tel_t_jitter']['p99_ms']} ms"
          + (f"; RSS {rss[0]} -> {rss[-1]} KiB (max {max(rss)})" if rss else ""), flush=True)
    if lf:
        parts = []
        for key, what in (("exec_us", "exec"), ("jitter_us", "period jitter"),
                          ("late_us", "lateness")):
            if key in lf:
                f = lf[key]
                parts.append(f"{what} p99 {f['p99_median']}/{f['p99_worst']} (median/worst "
                             f"window), max {f['max']}")
        print(f"{label}: control loop over {lf['windows']} x {LOOP_WINDOW_S:.0f} s windows, us: "
              + "; ".join(parts), flush=True)
    else:
        print(f"{label}: control loop: no STATUS loop from this daemon", flush=True)
    if "slam" in fig:
        g = fig["slam"]
        print(f"{label}: SLAM thread since start: {g.get('scans')} fixes, {g.get('dropped')} "
              f"scans dropped (busy), {g.get('late')} fixes late", flush=True)


async def main_async(args, host, port, key, pid):
    out = {"observers": args.observers, "flood_rate": args.flood_rate}
    pilot = Client("pilot")
    await pilot.login(host, port, key)
    clients = [pilot]
    if not args.no_fly:
        out["flying"] = await take_off(pilot)
    await measure(clients, max(20.0, args.seconds / 4), pid, "baseline", out)

    gate = asyncio.Semaphore(4)

    async def join(i):
        c = Client(f"observer{i}")
        async with gate:
            await c.login(host, port, key)
        return c

    clients += await asyncio.gather(*(join(i) for i in range(args.observers)))
    roles = [c.role for c in clients]
    out["roles"] = {"pilot": roles.count("pilot"), "observer": roles.count("observer")}
    await measure(clients, args.seconds, pid, "load", out)

    flooder = Flooder(args.flood_rate)
    flood_task = asyncio.ensure_future(flooder.run(host, port, key, args.seconds))
    await asyncio.sleep(0.5)
    await measure(clients, args.seconds - 0.5, pid, "flood", out)
    ran = await flood_task
    out["flood"]["flooder"] = {"sent_lines": flooder.sent, "replies": flooder.replies,
                               "sent_per_s": round(flooder.sent / ran),
                               "disconnected_after_s": flooder.disconnected_after}
    print(f"flooder: sent {flooder.sent} lines ({round(flooder.sent / ran)}/s), got {flooder.replies}"
          f" replies, " + ("disconnected after %.1f s" % flooder.disconnected_after
                           if flooder.disconnected_after is not None else "not disconnected"),
          flush=True)
    for c in clients:
        await c.close()
    return out


async def take_off(pilot, timeout=40.0):
    """TAKEOFF 1.0 once the pre-flight checklist passes; True when accepted."""
    if pilot.role != "pilot":
        print("load-test: not the pilot; the vehicle stays landed", flush=True)
        return False
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        reply = await pilot.command("TAKEOFF 1.0")
        last = reply[-1] if reply else "no reply"
        if last == "OK TAKEOFF":
            await asyncio.sleep(5.0)  # climb; the phases measure the hover
            print("load-test: hovering at 1 m", flush=True)
            return True
        if not last.startswith("ERR state preflight"):
            break
        await asyncio.sleep(0.5)
    print(f"load-test: TAKEOFF not accepted ({last}); the vehicle stays landed", flush=True)
    return False


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--daemon", help="kestrel-onboard binary to start (with --sim)")
    ap.add_argument("--sim", default="arena")
    ap.add_argument("--host", default="127.0.0.1")
    ap.add_argument("--port", type=int)
    ap.add_argument("--key-file")
    ap.add_argument("--pid", type=int, help="daemon pid, for RSS (automatic with --daemon)")
    ap.add_argument("--observers", type=int, default=64)
    ap.add_argument("--seconds", type=float, default=60.0)
    ap.add_argument("--flood-rate", type=int, default=100000)
    ap.add_argument("--no-fly", action="store_true", help="keep the vehicle landed")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    if args.host not in ("127.0.0.1", "::1", "localhost"):
        raise SystemExit("load-test: loopback only (--host 127.0.0.1 or ::1)")
    proc = None
    tmp = None
    try:
        if args.daemon:
            tmp = tempfile.TemporaryDirectory(prefix="kestrel-load-")
            key_file = os.path.join(tmp.name, "rllc.key")
            fd = os.open(key_file, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
            os.write(fd, (secrets.token_hex(32) + "\n").encode())
            os.close(fd)
            proc = subprocess.Popen(
                [args.daemon, "--sim", args.sim, "--listen", "127.0.0.1:0", "--key-file",
                 key_file, "--no-blackbox", "--max-clients", str(args.observers + 8)],
                stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
            line = proc.stdout.readline()
            m = re.match(r"listening .*:(\d+)$", line.strip())
            if not m:
                raise SystemExit(f"load-test: daemon did not start: {line!r}")
            port, pid = int(m.group(1)), proc.pid
        else:
            if args.port is None or not args.key_file:
                raise SystemExit("load-test: give --daemon BIN, or --port and --key-file")
            port, key_file, pid = args.port, args.key_file, args.pid
        key = read_key(key_file)
        out = asyncio.run(main_async(args, args.host, port, key, pid))
        if args.json:
            print(json.dumps(out))
    finally:
        if proc:
            proc.terminate()
            try:
                proc.wait(10)
            except subprocess.TimeoutExpired:
                proc.kill()
        if tmp:
            tmp.cleanup()


if __name__ == "__main__":
    sys.exit(main())
