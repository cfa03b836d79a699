#!/usr/bin/env python3
"""Builds the Debian packages from a build tree, unpacks them into a scratch root and starts the
installed daemon from there (README.md, "Installing on a vehicle").

check_packages.py --build-dir DIR --source-dir DIR --cpack CPACK --scratch DIR --version V
                  --release R [--sim ON|OFF] [--station ON|OFF]

Fails (exit 1) on anything missing or wrong, listing every finding; exit 77 (skipped) when the
Debian tools it needs are not installed.
"""
import argparse
import os
import re
import shlex
import shutil
import subprocess
import sys
import time
from pathlib import Path

SKIP = 77
findings = []


def fail(what):
    findings.append(what)
    print("FAIL: " + what, flush=True)


def run(cmd, timeout=120, **kw):
    return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, **kw)


def deb_field(deb, field):
    r = run(["dpkg-deb", "-f", str(deb), field])
    return r.stdout.strip()


def build_packages(args, out):
    """cpack -G DEB from the existing build tree (its install rules, nothing rebuilt)."""
    started = time.monotonic()
    r = run([args.cpack, "-G", "DEB", "--config", str(Path(args.build_dir) / "CPackConfig.cmake"),
             "-B", str(out)], timeout=600)
    print(f"cpack -G DEB: {time.monotonic() - started:.0f} s, exit {r.returncode}", flush=True)
    if r.returncode != 0:
        fail("cpack failed:\n" + r.stdout[-4000:] + r.stderr[-4000:])
        return {}
    debs = {}
    for deb in sorted(out.glob("*.deb")):
        debs[deb_field(deb, "Package")] = deb
        print(f"  {deb.name}", flush=True)
    return debs


def check_control(args, debs):
    """Names, versions, architectures and dependencies, as dpkg-deb -I shows them."""
    expected = ["kestrel-onboard", "kestrel-tool", "kestrel-data"]
    if args.station == "ON":
        expected.append("kestrel-station")
    version = f"{args.version}-{args.release}"
    for name in expected:
        deb = debs.get(name)
        if deb is None:
            fail(f"no package {name} (made: {', '.join(debs) or 'none'})")
            continue
        if deb_field(deb, "Version") != version:
            fail(f"{name}: Version {deb_field(deb, 'Version')!r}, expected {version!r}")
        arch = deb_field(deb, "Architecture")
        if (arch == "all") != (name == "kestrel-data"):
            fail(f"{name}: Architecture {arch}")
        synopsis = (deb_field(deb, "Description").splitlines() or [""])[0]
        if not synopsis.startswith("Kestrel "):
            fail(f"{name}: Description's synopsis {synopsis!r}")
        depends = deb_field(deb, "Depends")
        print(f"  {name} Depends: {depends}", flush=True)
        if name in ("kestrel-onboard", "kestrel-tool") and re.search(r"libqt", depends, re.I):
            fail(f"{name} depends on Qt: {depends}")
        if name != "kestrel-data" and not re.search(r"\blibc6\b", depends):
            fail(f"{name}: no shared-library dependencies found (dpkg-shlibdeps): {depends!r}")
    onboard = debs.get("kestrel-onboard")
    if onboard:
        depends = deb_field(onboard, "Depends")
        if not re.search(r"\badduser\b", depends):
            fail("kestrel-onboard does not depend on adduser (its postinst uses it)")
        data_dep = f"kestrel-data (= {version})"
        if args.sim == "OFF":
            # The flight build: no simulator, so neither VTK nor the scenarios.
            if re.search(r"libvtk", depends, re.I):
                fail(f"kestrel-onboard (KESTREL_ONBOARD_SIM=OFF) depends on VTK: {depends}")
            if "kestrel-data" in depends:
                fail("kestrel-onboard (KESTREL_ONBOARD_SIM=OFF) depends on kestrel-data")
        elif data_dep not in depends:
            fail(f"kestrel-onboard (with the simulator) lacks '{data_dep}': {depends}")
    tool = debs.get("kestrel-tool")
    if tool and f"kestrel-data (= {version})" not in deb_field(tool, "Depends"):
        fail("kestrel-tool does not depend on kestrel-data")


def check_maintainer_scripts(onboard, scratch):
    control = scratch / "control"
    r = run(["dpkg-deb", "-e", str(onboard), str(control)])
    if r.returncode != 0:
        fail("dpkg-deb -e kestrel-onboard: " + r.stderr)
        return
    for script in ("postinst", "prerm", "postrm"):
        path = control / script
        if not path.is_file():
            fail(f"kestrel-onboard has no {script}")
            continue
        if not os.access(path, os.X_OK):
            fail(f"kestrel-onboard's {script} is not executable")
        r = run(["sh", "-n", str(path)])
        if r.returncode != 0:
            fail(f"{script}: sh -n: {r.stderr}")
        if shutil.which("shellcheck"):
            r = run(["shellcheck", "--shell=sh", str(path)])
            if r.returncode != 0:
                fail(f"{script}: shellcheck:\n{r.stdout}")
    postinst = (control / "postinst").read_text() if (control / "postinst").is_file() else ""
    for needed in ("adduser", "dialout", "/var/lib/kestrel"):
        if needed not in postinst:
            fail(f"postinst does not mention {needed}")
    conffiles = (control / "conffiles").read_text() if (control / "conffiles").is_file() else ""
    if "/etc/kestrel/onboard.conf" not in conffiles.split():
        fail("/etc/kestrel/onboard.conf is not a conffile")


def unpack(debs, root):
    for deb in debs.values():
        r = run(["dpkg-deb", "-x", str(deb), str(root)])
        if r.returncode != 0:
            fail(f"dpkg-deb -x {deb.name}: {r.stderr}")


def check_files(args, root):
    src = Path(args.source_dir)
    share = root / "usr/share/kestrel"
    needed = ["usr/bin/kestrel-onboard", "usr/bin/kestrel-tool",
              "usr/lib/systemd/system/kestrel-onboard.service",
              "usr/lib/udev/rules.d/99-kestrel.rules", "etc/kestrel/onboard.conf",
              "usr/share/doc/kestrel-onboard/RLLC.md", "usr/share/doc/kestrel-onboard/README.md"]
    if args.station == "ON":
        needed.append("usr/bin/kestrel-station")
    # Every built-in scenario, mesh and mission of the sources.
    for folder, pattern in (("scenarios", "*.scn"), ("scenarios/meshes", "*"), ("missions", "*.rllc")):
        for f in sorted((src / "resources" / folder).glob(pattern)):
            needed.append(str((share / folder / f.name).relative_to(root)))
    for rel in needed:
        if not (root / rel).is_file():
            fail(f"not in the packages: /{rel}")
    for binary in ("kestrel-onboard", "kestrel-tool", "kestrel-station"):
        path = root / "usr/bin" / binary
        if path.is_file() and not os.access(path, os.X_OK):
            fail(f"/usr/bin/{binary} is not executable")


def unit_settings(unit_text):
    settings = {}
    for line in unit_text.splitlines():
        line = line.strip()
        if not line or line.startswith(("#", ";", "[")):
            continue
        key, _, value = line.partition("=")
        settings.setdefault(key.strip(), []).append(value.strip())
    return settings


def check_unit(root, scratch):
    unit_path = root / "usr/lib/systemd/system/kestrel-onboard.service"
    if not unit_path.is_file():
        return None
    text = unit_path.read_text()
    settings = unit_settings(text)
    want = {"User": "kestrel", "SupplementaryGroups": "dialout", "Restart": "on-failure",
            "EnvironmentFile": "-/etc/kestrel/onboard.conf", "LimitRTPRIO": "20"}
    for key, value in want.items():
        if value not in settings.get(key, []):
            fail(f"unit: {key}={value} missing (has {settings.get(key)})")
    exec_start = settings.get("ExecStart", [""])[0]
    if not exec_start.startswith("/usr/bin/kestrel-onboard "):
        fail(f"unit: ExecStart does not start /usr/bin/kestrel-onboard: {exec_start!r}")
    if "@" in text:
        fail("unit: an unconfigured @VARIABLE@ is left")
    # systemd's own check, on a copy whose program is the unpacked one (verify wants it to exist).
    analyze = shutil.which("systemd-analyze")
    if analyze:
        copy = scratch / "verify" / "kestrel-onboard.service"
        copy.parent.mkdir(parents=True, exist_ok=True)
        copy.write_text(text.replace("/usr/bin/kestrel-onboard", str(root / "usr/bin/kestrel-onboard")))
        r = run([analyze, "verify", str(copy)])
        said = (r.stdout + r.stderr).strip()
        if r.returncode != 0 or "kestrel-onboard" in said:
            fail(f"systemd-analyze verify: exit {r.returncode}: {said}")
        else:
            print("systemd-analyze verify: clean", flush=True)
    else:
        print("systemd-analyze not installed: the unit's keys checked by this script only")
        sections = re.findall(r"^\[(\w+)\]", text, re.M)
        if sections != ["Unit", "Service", "Install"]:
            fail(f"unit: sections {sections}")
    return settings


UDEV_TOKEN = re.compile(
    r'\s*(?P<key>[A-Z_]+)(\{(?P<attr>[^}]+)\})?\s*(?P<op>==|!=|\+=|-=|:=|=)\s*"(?P<value>[^"]*)"\s*')
UDEV_KEYS = {"ACTION", "SUBSYSTEM", "SUBSYSTEMS", "KERNEL", "KERNELS", "DRIVER", "DRIVERS", "ATTR",
             "ATTRS", "ENV", "SYMLINK", "GROUP", "MODE", "OWNER", "TAG", "GOTO", "LABEL", "RUN",
             "IMPORT", "NAME"}


def check_udev(root):
    path = root / "usr/lib/udev/rules.d/99-kestrel.rules"
    if not path.is_file():
        return
    text = path.read_text()
    links = set()
    labels, gotos = set(), set()
    for number, line in enumerate(text.splitlines(), 1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        tokens = []
        for part in re.split(r',(?=(?:[^"]*"[^"]*")*[^"]*$)', line):
            m = UDEV_TOKEN.fullmatch(part)
            if not m or m.group("key") not in UDEV_KEYS:
                fail(f"99-kestrel.rules:{number}: cannot read '{part.strip()}'")
                continue
            tokens.append(m)
        for m in tokens:
            if m.group("key") == "SYMLINK":
                links.add(m.group("value"))
            elif m.group("key") == "LABEL":
                labels.add(m.group("value"))
            elif m.group("key") == "GOTO":
                gotos.add(m.group("value"))
    for name in ("kestrel-lidar", "kestrel-imu", "kestrel-sonar", "kestrel-fc"):
        if name not in links:
            fail(f"99-kestrel.rules names no /dev/{name}")
    if gotos - labels:
        fail(f"99-kestrel.rules: GOTO without LABEL: {gotos - labels}")
    # udevadm verify exists from systemd 253 on (Debian 12 has 252).
    udevadm = shutil.which("udevadm")
    if udevadm and run([udevadm, "verify", "--help"]).returncode == 0:
        r = run([udevadm, "verify", str(path)])
        if r.returncode != 0:
            fail(f"udevadm verify: {r.stdout}{r.stderr}")


def read_conf(path):
    values = {}
    for line in path.read_text().splitlines():
        line = line.strip()
        if line and not line.startswith("#"):
            key, _, value = line.partition("=")
            values[key.strip()] = value.strip()
    return values


def expand_exec_start(exec_start, env):
    """systemd's rules: ${X} is one argument, $X splits at white space."""
    argv = []
    for word in shlex.split(exec_start):
        m = re.fullmatch(r"\$\{(\w+)\}", word)
        if m:
            argv.append(env.get(m.group(1), ""))
            continue
        m = re.fullmatch(r"\$(\w+)", word)
        if m:
            argv.extend(env.get(m.group(1), "").split())
            continue
        argv.append(word)
    return argv


def start_daemon(argv, what, env, timeout=60):
    print("$ " + " ".join(shlex.quote(a) for a in argv), flush=True)
    try:
        r = run(argv, timeout=timeout, env=env)
    except subprocess.TimeoutExpired:
        fail(f"{what}: did not end within {timeout} s")
        return None
    if r.returncode != 0:
        fail(f"{what}: exit {r.returncode}\n{r.stdout[-2000:]}{r.stderr[-3000:]}")
    return r


def check_daemon(args, root, scratch, settings):
    onboard = root / "usr/bin/kestrel-onboard"
    tool = root / "usr/bin/kestrel-tool"
    if not onboard.is_file():
        return
    env = dict(os.environ, HOME=str(scratch / "home"))
    r = start_daemon([str(onboard), "--help"], "kestrel-onboard --help", env)
    if r and "Usage: kestrel-onboard" not in r.stdout:
        fail("kestrel-onboard --help: no usage text")
    r = start_daemon([str(onboard), "--version"], "kestrel-onboard --version", env)
    if r and r.stdout.strip() != f"kestrel-onboard {args.version}":
        fail(f"kestrel-onboard --version says {r.stdout.strip()!r}, expected {args.version}")

    # The unit's command line with the packaged config file: every option it passes must be one
    # the daemon takes. Paths move into the scratch root and the port is any free one.
    if settings and (root / "etc/kestrel/onboard.conf").is_file():
        conf = read_conf(root / "etc/kestrel/onboard.conf")
        for key in ("KESTREL_KEY_FILE", "KESTREL_LISTEN", "KESTREL_BLACKBOX", "KESTREL_DEVICES"):
            if key not in conf:
                fail(f"onboard.conf sets no {key}")
        state = scratch / "var-lib-kestrel"
        conf.update(KESTREL_KEY_FILE=str(state / "rllc.key"), KESTREL_LISTEN="127.0.0.1:0",
                    KESTREL_BLACKBOX=str(state / "blackbox"))
        argv = expand_exec_start(settings.get("ExecStart", [""])[0], conf)
        argv[0] = str(root) + argv[0]
        r = start_daemon(argv + ["--duration", "2"], "the unit's command line", env)
        if r is not None:
            if "listening 127.0.0.1:" not in r.stdout:
                fail("the unit's command line: the daemon never said 'listening'")
            key = state / "rllc.key"
            if not key.is_file() or key.stat().st_mode & 0o077:
                fail("the unit's command line: no key file of mode 0600 was created")

    # Resources from the scratch root, not the sources: a scenario that exists only there.
    scenarios = root / "usr/share/kestrel/scenarios"
    probe = scenarios / "packaging-probe.scn"
    if (scenarios / "sellafield.scn").is_file():  # sellafield loads a mesh beside it
        shutil.copy(scenarios / "sellafield.scn", probe)
    if tool.is_file():
        r = start_daemon([str(tool), "scenarios"], "kestrel-tool scenarios", env)
        if r and "packaging-probe" not in r.stdout:
            fail("kestrel-tool scenarios does not list the scratch root's scenarios:\n" + r.stdout)
    listen = ["--no-blackbox", "--listen", "127.0.0.1:0"]
    if args.sim == "ON":
        r = start_daemon([str(onboard), "--sim", "packaging-probe", "--duration", "2"] + listen,
                         "kestrel-onboard --sim packaging-probe (a mesh scenario)", env)
        if r and "listening 127.0.0.1:" not in r.stdout:
            fail("kestrel-onboard --sim: the daemon never said 'listening'")
    else:
        r = run([str(onboard), "--sim", "arena"] + listen, env=env, timeout=30)
        if r.returncode != 2 or "flight build without the simulator" not in r.stderr:
            fail(f"the flight build did not refuse --sim: exit {r.returncode}, {r.stderr}")

    # The station starts the kestrel-onboard beside it for --sim: the unpacked pair, connected.
    station = root / "usr/bin/kestrel-station"
    if station.is_file():
        station_env = dict(env, QT_QPA_PLATFORM="offscreen", XDG_CONFIG_HOME=str(scratch / "home"))
        r = start_daemon([str(station), "--help"], "kestrel-station --help", station_env)
        if r and "Usage:" not in r.stdout:
            fail("kestrel-station --help: no usage text")
        if args.sim == "ON":
            start_daemon([str(station), "--smoke-test", "--sim"],
                         "kestrel-station --smoke-test --sim (with the unpacked daemon)", station_env)


def main():
    p = argparse.ArgumentParser()
    for name in ("--build-dir", "--source-dir", "--cpack", "--scratch", "--version", "--release"):
        p.add_argument(name, required=True)
    p.add_argument("--sim", default="ON")
    p.add_argument("--station", default="ON")
    args = p.parse_args()

    missing = [t for t in ("dpkg-deb", "dpkg-shlibdeps") if not shutil.which(t)]
    if not Path(args.cpack).is_file():
        missing.append(args.cpack)
    if missing:
        print(f"SKIPPED: {', '.join(missing)} not installed (Debian's dpkg-dev has the dpkg tools)")
        return SKIP

    scratch = Path(args.scratch)
    shutil.rmtree(scratch, ignore_errors=True)
    (scratch / "home").mkdir(parents=True)
    root = scratch / "root"
    debs = build_packages(args, scratch / "out")
    if debs:
        check_control(args, debs)
        if "kestrel-onboard" in debs:
            check_maintainer_scripts(debs["kestrel-onboard"], scratch)
        unpack(debs, root)
        check_files(args, root)
        settings = check_unit(root, scratch)
        check_udev(root)
        check_daemon(args, root, scratch, settings)
    if findings:
        print(f"\n{len(findings)} finding(s); the packages and the root stay in {scratch}")
        return 1
    # CPack's staging copies are the size of the packages' contents again.
    shutil.rmtree(scratch / "out" / "_CPack_Packages", ignore_errors=True)
    print("packages build, unpack, and the installed daemon runs from the scratch root")
    return 0


if __name__ == "__main__":
    sys.exit(main())
