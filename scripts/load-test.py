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
The control loop's internal timing (per-iteration latency) is not exported over RLLC; this tool
does not claim to measure it directly. Compare phases of the same run, never across machines.

Logins are limited to 4 at a time: the server allows at most 4 unauthenticated connections
per address (RLLC.md section 3), so a client must not open more than that at once.

  scripts/load-test.py --daemon build/bin/kestrel-onboard [--sim arena] [options]
  scripts/load-test.py --port 1300 --key-file ~/.config/kestrel/rllc.key [--pid PID] [options]
Options: --observers N (64) --seconds S per phase (60; baseline = S/4) --flood-rate R (100000)
         --json (one JSON object on stdout at the end)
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
        except (ConnectionError, asyncio.CancelledError):
            pass
        self.closed = True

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


async def measure(clients, seconds, pid, label, out):
    for c in clients:
        c.start_recording()
    rss = []
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        v = rss_kib(pid)
        if v is not None:
            rss.append(v)
        await asyncio.sleep(min(1.0, max(0.0, end - time.monotonic())))
    for c in clients:
        c.stop_recording()
    pilot = clients[0]
    fig = {"seconds": seconds, "tel": rates(clients, seconds),
           "pilot_arrival_jitter": jitter(pilot.arrivals), "pilot_tel_t_jitter": jitter(pilot.tel_t)}
    if rss:
        fig["rss_kib"] = {"first": rss[0], "last": rss[-1], "max": max(rss)}
    out[label] = fig
    t = fig["tel"]
    print(f"{label}: {t['clients']} clients, TEL min {t['min_hz']} / median {t['median_hz']} Hz, "
          f"closed {t['closed']}; pilot TEL arrival p50/p99/max "
          f"{fig['pilot_arrival_jitter']['p50_ms']}/{fig['pilot_arrival_jitter']['p99_ms']}/"
          f"{fig['pilot_arrival_jitter']['max_ms']} ms; state t step p50/p99 "
          f"{fig['pilot_tel_t_jitter']['p50_ms']}/{fig['pilot_tel_t_jitter']['p99_ms']} ms"
          + (f"; RSS {rss[0]} -> {rss[-1]} KiB (max {max(rss)})" if rss else ""), flush=True)


async def main_async(args, host, port, key, pid):
    out = {"observers": args.observers, "flood_rate": args.flood_rate}
    pilot = Client("pilot")
    await pilot.login(host, port, key)
    clients = [pilot]
    await measure(clients, max(5.0, args.seconds / 4), pid, "baseline", out)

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
