#!/usr/bin/env python3
"""An RLLC/1 client written only from protocol/RLLC.md, with nothing but Python's standard library.

It proves the spec is enough to interoperate: it starts a real kestrel-onboard on 127.0.0.1
(ephemeral port, fresh key file), logs in (spec §3), pings (§5.1), reads telemetry for two seconds
and checks the rate and the mandatory keys (§5.3), checks that a wrong key is refused (§3) and that
a second client becomes an observer whose moving command gets `ERR role` (§4.1).

usage: rllc_spec_client.py PATH/TO/kestrel-onboard
Prints one line per check and `N passed, N failed`; exit status 0 only when all passed.
"""
import hashlib
import hmac
import os
import re
import secrets
import socket
import subprocess
import sys
import tempfile
import time

MANDATORY_TEL = ["t", "x", "y", "z", "roll", "pitch", "yaw", "tx", "ty", "tz", "mode", "battery"]
NUMBER = re.compile(r"^-?[0-9]+(\.[0-9]+)?([eE][+-]?[0-9]+)?$")


class Client:
    """One RLLC connection: lines in, lines out (spec §2.1), with a deadline on every read."""

    def __init__(self, port, timeout=5.0):
        self.sock = socket.create_connection(("127.0.0.1", port), timeout=timeout)
        self.buf = b""

    def send(self, line):
        self.sock.sendall(line.encode("utf-8") + b"\n")

    def recv(self, deadline):
        while b"\n" not in self.buf:
            left = deadline - time.monotonic()
            if left <= 0:
                raise TimeoutError("no complete line before the deadline")
            self.sock.settimeout(left)
            chunk = self.sock.recv(65536)
            if not chunk:
                raise ConnectionError("server closed the connection")
            self.buf += chunk
        line, self.buf = self.buf.split(b"\n", 1)
        return line.rstrip(b"\r").decode("utf-8")

    def recv_until(self, predicate, seconds=5.0):
        """Reads lines until predicate(line) holds; pushed lines (TEL, MSG) may come first (§4)."""
        deadline = time.monotonic() + seconds
        while True:
            line = self.recv(deadline)
            if predicate(line):
                return line

    def login(self, key):
        """Spec §3: HELLO RLLC/1, AUTH <nonce>, we answer AUTH hmac, server says OK <role>."""
        deadline = time.monotonic() + 5
        hello = self.recv(deadline).split(" ")
        if hello[0].upper() != "HELLO" or len(hello) < 2 or hello[1] != "RLLC/1":
            raise RuntimeError("unsupported protocol version: %r" % hello)
        auth = self.recv(deadline).split(" ")
        if auth[0].upper() != "AUTH" or not re.fullmatch(r"[0-9a-f]{32,}", auth[1]):
            raise RuntimeError("bad AUTH line: %r" % auth)
        mac = hmac.new(key.encode(), auth[1].encode(), hashlib.sha256).hexdigest()
        self.send("AUTH " + mac)
        return self.recv(deadline)

    def close(self):
        self.sock.close()


def start_daemon(binary, workdir):
    key = secrets.token_hex(32)
    key_path = os.path.join(workdir, "rllc.key")
    fd = os.open(key_path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)  # §3.1: mode 0600
    os.write(fd, (key + "\n").encode())
    os.close(fd)
    proc = subprocess.Popen(
        [binary, "--listen", "127.0.0.1:0", "--key-file", key_path],
        stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    # §6: the ready line `listening <addr>:<port>` on stdout.
    deadline = time.monotonic() + 15
    while time.monotonic() < deadline:
        line = proc.stdout.readline()
        if not line:
            break
        m = re.fullmatch(r"listening 127\.0\.0\.1:([0-9]+)\n?", line)
        if m:
            return proc, key, int(m.group(1))
    proc.kill()
    raise RuntimeError("kestrel-onboard printed no `listening` line")


def parse_tel(line):
    fields = line.split(" ")
    assert fields[0] == "TEL", line
    kv = dict(f.split("=", 1) for f in fields[1:])
    return kv


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    results = []

    def check(name, ok, detail=""):
        results.append(ok)
        print("%s %s%s" % ("PASS" if ok else "FAIL", name, (": " + detail) if detail else ""))

    with tempfile.TemporaryDirectory() as workdir:
        proc, key, port = start_daemon(sys.argv[1], workdir)
        try:
            pilot = Client(port)
            reply = pilot.login(key)
            check("login as the first client gives OK pilot", reply == "OK pilot", reply)

            pilot.send("ping spec42")
            pong = pilot.recv_until(lambda l: l.startswith("PONG") or l.startswith("ERR"))
            check("PING token answered by PONG token", pong == "PONG spec42", pong)

            pilot.send("Ping")  # verbs are case-insensitive (§2.3)
            pong = pilot.recv_until(lambda l: l.startswith("PONG") or l.startswith("ERR"))
            check("lower-case verb accepted", pong == "PONG", pong)

            start = time.monotonic()
            tels = []
            while time.monotonic() - start < 2.0:
                line = pilot.recv_until(lambda l: l.startswith("TEL "), 2.0)
                tels.append(parse_tel(line))
            rate = len(tels) / (time.monotonic() - start)
            check("TEL pushed at >= 20 Hz", rate >= 20.0, "%.1f Hz" % rate)
            missing = [k for k in MANDATORY_TEL if k not in tels[-1]]
            check("TEL carries every mandatory key", not missing, "missing %s" % missing)
            numeric_ok = all(NUMBER.match(tels[-1][k]) for k in MANDATORY_TEL if k != "mode")
            check("TEL numbers follow the number grammar (§2.4)", numeric_ok, str(tels[-1]))
            times = [float(t["t"]) for t in tels]
            check("TEL time never goes backwards", times == sorted(times))

            pilot.send("GOTO 1 2")
            err = pilot.recv_until(lambda l: l.startswith("ERR") or l.startswith("OK"))
            check("wrong field count gives ERR syntax", err.startswith("ERR syntax "), err)

            observer = Client(port)
            reply = observer.login(key)
            check("second client gives OK observer", reply == "OK observer", reply)
            observer.send("TAKEOFF 1.0")
            err = observer.recv_until(lambda l: l.startswith("ERR") or l.startswith("OK"))
            check("observer's TAKEOFF gives ERR role", err.startswith("ERR role "), err)
            observer.close()

            intruder = Client(port)
            reply = intruder.login("not-the-key")
            check("wrong key gives ERR auth", reply.startswith("ERR auth "), reply)
            try:
                intruder.recv(time.monotonic() + 3)
                closed = False
            except ConnectionError:
                closed = True
            except TimeoutError:
                closed = False
            check("server closes the connection after ERR auth", closed)
            intruder.close()

            pilot.send("QUIT")
            bye = pilot.recv_until(lambda l: l.startswith("OK QUIT") or l.startswith("ERR"))
            check("QUIT answered by OK QUIT", bye == "OK QUIT", bye)
            pilot.close()
        finally:
            proc.terminate()
            try:
                proc.wait(timeout=5)
            except subprocess.TimeoutExpired:
                proc.kill()

    passed = sum(results)
    failed = len(results) - passed
    print("%d passed, %d failed" % (passed, failed))
    return 0 if failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
