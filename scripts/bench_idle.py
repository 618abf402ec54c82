#!/usr/bin/env python3
"""Idle CPU and memory of the pendant over a lab session, against a minimal Qt window.

usage: bench_idle.py --build DIR [--marks 0,60,600] [--window S] [--traffic-log]
                     [--json FILE] [--markdown]

Starts two programs side by side as fresh processes on the Qt platform in QT_QPA_PLATFORM
(default offscreen; run under `xvfb-run` with QT_QPA_PLATFORM=xcb for a real X server), each
with an empty settings folder (a first start, the default layout):

  baseline   bench/startup/deltalab_startup_baseline: QMainWindow + MDI area + menus + status
             bar, nothing else
  deltalab   deltalab --print-ready: the embedded virtual robot in real time, the link polling
             at its default 20 Hz (three requests per poll), nobody touching it

and leaves them idle. At each mark (seconds after deltalab's ready line) it records, for both,
the CPU used (utime + stime, every thread) over the --window seconds that end at the mark as %
of one core — for mark 0, the window that starts there — and VmRSS / VmHWM from
/proc/PID/status at the end of that window (with its anonymous part from smaps_rollup: heap
and stacks, without the library pages that come in as code runs), plus the load average. The goal: neither CPU nor
RSS grows after the first minute. --traffic-log opens the Traffic log window (hidden in the
default layout) through the saved layout, for the case of a student watching the wire.
Only the standard library.
"""

import argparse
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

sys.dont_write_bytecode = True  # no __pycache__ in scripts/
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_startup import proc_cpu_s, proc_status, stop, wait_line  # noqa: E402


def anonymous_kb(pid):
    """Anonymous (heap, stacks, thread arenas) resident memory of a live process [kB]: VmRSS
    without the pages of the program and its libraries, which page in as code runs."""
    try:
        with open(f"/proc/{pid}/smaps_rollup", encoding="ascii") as f:
            for line in f:
                if line.startswith("Anonymous:"):
                    return int(line.split()[1])
    except OSError:
        pass
    return None


def spawn(command, home, env):
    env = dict(env)
    env["XDG_CONFIG_HOME"] = home
    os.makedirs(home, exist_ok=True)
    log = open(os.path.join(home, "stderr.txt"), "wb")
    proc = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=log, env=env)
    log.close()
    return proc


# The default layout at 1280 × 800 (MainWindow::resetLayout), as a saved one: x, y, w, h.
DEFAULT_LAYOUT = {
    "ControlWindow": (0, 0, 512, 420, True),
    "PositionWindow": (512, 0, 768, 210, True),
    "CommunicationWindow": (512, 210, 307, 210, True),
    "DimensionsWindow": (819, 210, 461, 210, True),
    "ProgrammingWindow": (0, 420, 768, 280, True),
    "RobotViewWindow": (768, 420, 512, 280, True),
    "MonitorWindow": (256, 0, 640, 420, False),
    "IoWindow": (286, 30, 640, 420, False),
    "TrafficLogWindow": (316, 60, 640, 420, False),
    "VirtualRobotWindow": (346, 90, 640, 420, False),
}


def write_layout(home, open_windows):
    """A saved layout: the default one, plus `open_windows` shown."""
    folder = os.path.join(home, "DeltaLab")
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "DeltaLab.conf"), "w", encoding="utf-8") as f:
        f.write("[windows]\n")
        for name, (x, y, w, h, visible) in DEFAULT_LAYOUT.items():
            shown = visible or name in open_windows
            f.write(f"{name}\\rect=@Rect({x} {y} {w} {h})\n")
            f.write(f"{name}\\visible={'true' if shown else 'false'}\n")


def measure(args):
    env = dict(os.environ)
    env.setdefault("QT_QPA_PLATFORM", args.platform)
    tmp = tempfile.TemporaryDirectory(prefix="deltalab-idle-")
    deltalab = os.path.join(args.build, "src", "app", "deltalab")
    baseline = os.path.join(args.build, "bench", "startup", "deltalab_startup_baseline")
    marks = sorted(set(args.marks))
    result = {"marks_s": marks, "window_s": args.window, "platform": env["QT_QPA_PLATFORM"],
              "traffic_log": args.traffic_log, "samples": {"deltalab": [], "baseline": []}}
    procs = {}
    try:
        home = os.path.join(tmp.name, "deltalab")
        if args.traffic_log:
            write_layout(home, {"TrafficLogWindow"})
        procs["deltalab"] = spawn([deltalab, "--print-ready"], home, env)
        procs["baseline"] = spawn([baseline], os.path.join(tmp.name, "baseline"), env)
        for name, proc in procs.items():
            if not wait_line(proc, r"\bready\b", 60):
                raise SystemExit(f"bench_idle: {name} did not report ready")
        t0 = time.monotonic()
        for mark in marks:
            start = max(0.0, mark - args.window) if mark > 0 else 0.0
            end = start + args.window
            time.sleep(max(0.0, t0 + start - time.monotonic()))
            cpu0 = {n: proc_cpu_s(p.pid) for n, p in procs.items()}
            w0 = time.monotonic()
            time.sleep(max(0.0, t0 + end - time.monotonic()))
            elapsed = time.monotonic() - w0
            for n, p in procs.items():
                if p.poll() is not None:
                    raise SystemExit(f"bench_idle: {n} exited early ({p.returncode})")
                mem = proc_status(p.pid)
                result["samples"][n].append({
                    "mark_s": mark, "from_s": start, "to_s": end,
                    "cpu_percent": 100 * (proc_cpu_s(p.pid) - cpu0[n]) / elapsed,
                    "rss_kb": mem["rss"], "hwm_kb": mem["hwm"],
                    "anon_kb": anonymous_kb(p.pid),
                    "loadavg": os.getloadavg()[0]})
            if args.verbose:
                s = result["samples"]["deltalab"][-1]
                print(f"  {mark:>6.0f} s: deltalab {s['cpu_percent']:.1f} % "
                      f"{s['rss_kb'] / 1024:.1f} MiB (load {s['loadavg']:.2f})", flush=True)
    finally:
        for p in procs.values():
            stop(p)
        tmp.cleanup()
    return result


def label(mark):
    if mark == 0:
        return "start"
    if mark % 60 == 0:
        return f"{mark // 60:.0f} min"
    return f"{mark:.0f} s"


def summarize(res, markdown):
    lines = []

    def row(cells):
        lines.append(("| " + " | ".join(cells) + " |") if markdown else "  ".join(
            f"{c:>16}" if i else f"{c:<8}" for i, c in enumerate(cells)))

    def anon(sample):
        return "–" if sample.get("anon_kb") is None else f"{sample['anon_kb'] / 1024:.1f}"

    row(["at", "window [s]", "deltalab CPU [%]", "baseline CPU [%]", "deltalab RSS [MiB]",
         "of it anonymous [MiB]", "HWM [MiB]", "baseline RSS [MiB]", "load avg"])
    if markdown:
        lines.append("|---|---|---:|---:|---:|---:|---:|---:|---:|")
    for ours, base in zip(res["samples"]["deltalab"], res["samples"]["baseline"]):
        row([label(ours["mark_s"]), f"{ours['from_s']:.0f}–{ours['to_s']:.0f}",
             f"{ours['cpu_percent']:.1f}", f"{base['cpu_percent']:.1f}",
             f"{ours['rss_kb'] / 1024:.1f}", anon(ours), f"{ours['hwm_kb'] / 1024:.1f}",
             f"{base['rss_kb'] / 1024:.1f}", f"{ours['loadavg']:.2f}"])
    s = res["samples"]["deltalab"]
    after = [x for x in s if x["mark_s"] >= 60]
    if len(after) >= 2:
        cpu = after[-1]["cpu_percent"] - after[0]["cpu_percent"]
        rss = (after[-1]["rss_kb"] - after[0]["rss_kb"]) / 1024
        an = ""
        if after[0].get("anon_kb") is not None and after[-1].get("anon_kb") is not None:
            an = f" (anonymous {(after[-1]['anon_kb'] - after[0]['anon_kb']) / 1024:+.1f} MiB)"
        lines.append("")
        lines.append(f"from {label(after[0]['mark_s'])} to {label(after[-1]['mark_s'])}: "
                     f"CPU {cpu:+.1f} points, RSS {rss:+.1f} MiB{an} "
                     f"({res['platform']}, traffic log {'open' if res['traffic_log'] else 'hidden'})")
    print("\n".join(lines))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", help="build directory with deltalab and "
                        "deltalab_startup_baseline")
    parser.add_argument("--marks", default="0,60,600",
                        help="seconds after ready, comma-separated (0,60,600)")
    parser.add_argument("--window", type=float, default=30,
                        help="seconds of CPU time per mark (30)")
    parser.add_argument("--traffic-log", action="store_true",
                        help="open the Traffic log window (hidden by default)")
    parser.add_argument("--platform", default="offscreen",
                        help="QT_QPA_PLATFORM when the environment has none (offscreen)")
    parser.add_argument("--json", help="write the raw measurements here")
    parser.add_argument("--from-json", help="only summarize a saved --json file")
    parser.add_argument("--markdown", action="store_true", help="print a Markdown table")
    parser.add_argument("-v", "--verbose", action="store_true", help="print each mark as it "
                        "is measured")
    args = parser.parse_args()
    if args.from_json:
        with open(args.from_json, encoding="utf-8") as f:
            res = json.load(f)
    else:
        if not args.build:
            parser.error("--build is required")
        args.marks = [float(m) for m in args.marks.split(",") if m.strip()]
        if args.window <= 0 or any(m < 0 for m in args.marks) or not args.marks:
            parser.error("--window must be > 0 and --marks ≥ 0")
        res = measure(args)
        if args.json:
            with open(args.json, "w", encoding="utf-8") as f:
                json.dump(res, f, indent=1)
    summarize(res, args.markdown)
    return 0


if __name__ == "__main__":
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(1))
    sys.exit(main())
