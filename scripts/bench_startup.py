#!/usr/bin/env python3
"""GUI start-up time and memory of deltalab, against a minimal Qt Widgets window, in one run.

usage: bench_startup.py --build DIR [-r N] [--hold S] [--hold-runs N] [--json FILE] [--markdown]

Three programs, each started as a fresh process on the Qt platform in QT_QPA_PLATFORM
(default offscreen) with an empty settings folder (a first start):

  baseline   bench/startup/deltalab_startup_baseline: QMainWindow + MDI area + menus + status
             bar, nothing else; "ready" = its first repaint done
  external   deltalab --print-ready --host 127.0.0.1 --port P: the pendant with the embedding
             off, linked to a `deltasim` process (real time) started by this script; "ready" =
             window painted and link Connected
  embedded   deltalab --print-ready: the default, the virtual robot in its own thread

Start-up time = from just before the process is spawned to its ready line on stdout (exec,
dynamic loading, Qt's platform, the windows, the embedded server and the link's connect and
map detection included). -r runs of each, interleaved in a shuffled order per round; each is
stopped once ready. Memory = VmRSS / VmHWM from /proc/PID/status when ready, then, in
--hold-runs separate rounds where the three run side by side, again after --hold seconds of
the GUI idling with its link polling at 20 Hz; with the CPU time (utime + stime) used over
that minute. Only the standard library.
"""

import argparse
import json
import os
import random
import re
import select
import signal
import statistics
import subprocess
import sys
import tempfile
import time

CLK_TCK = os.sysconf("SC_CLK_TCK")


def proc_status(pid):
    """{"rss": kB, "hwm": kB} of a live process."""
    out = {}
    with open(f"/proc/{pid}/status", encoding="ascii") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                out["rss"] = int(line.split()[1])
            elif line.startswith("VmHWM:"):
                out["hwm"] = int(line.split()[1])
    return out


def proc_cpu_s(pid):
    """utime + stime of a live process [s] (all its threads)."""
    with open(f"/proc/{pid}/stat", encoding="ascii") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / CLK_TCK


def wait_line(proc, pattern, timeout_s):
    """Reads proc's stdout until a line matches; returns the match or None."""
    deadline = time.monotonic() + timeout_s
    buf = b""
    fd = proc.stdout.fileno()
    while True:
        left = deadline - time.monotonic()
        if left <= 0:
            return None
        ready, _, _ = select.select([fd], [], [], left)
        if not ready:
            return None
        chunk = os.read(fd, 4096)
        if not chunk:
            return None
        buf += chunk
        while b"\n" in buf:
            line, buf = buf.split(b"\n", 1)
            m = re.search(pattern, line.decode(errors="replace"))
            if m:
                return m


class Runner:
    def __init__(self, build, platform):
        self.build = build
        self.env = dict(os.environ)
        self.env["QT_QPA_PLATFORM"] = platform
        self.tmp = tempfile.TemporaryDirectory(prefix="deltalab-startup-")
        self.sim = None
        self.sim_port = 0

    def start_sim(self):
        deltasim = os.path.join(self.build, "src", "sim", "deltasim")
        self.sim = subprocess.Popen([deltasim, "--port", "0"], stdout=subprocess.PIPE,
                                    stderr=subprocess.DEVNULL, env=self.env)
        m = wait_line(self.sim, r"listening on [^:\s]+:(\d+)", 10)
        if not m:
            raise SystemExit("bench_startup: deltasim did not start listening")
        self.sim_port = int(m.group(1))

    def command(self, variant):
        deltalab = os.path.join(self.build, "src", "app", "deltalab")
        if variant == "baseline":
            return [os.path.join(self.build, "bench", "startup", "deltalab_startup_baseline")]
        if variant == "external":
            return [deltalab, "--print-ready", "--host", "127.0.0.1", "--port", str(self.sim_port)]
        return [deltalab, "--print-ready"]

    def spawn(self, variant, run):
        """Starts one fresh instance; returns (proc, t0)."""
        env = dict(self.env)
        # A first start each time: no saved layout, nothing from earlier runs.
        home = os.path.join(self.tmp.name, f"{variant}-{run}")
        os.makedirs(home, exist_ok=True)
        env["XDG_CONFIG_HOME"] = home
        log = open(os.path.join(home, "stderr.txt"), "wb")
        t0 = time.monotonic()
        proc = subprocess.Popen(self.command(variant), stdout=subprocess.PIPE, stderr=log, env=env)
        log.close()
        return proc, t0

    def ready(self, proc, t0, variant):
        if not wait_line(proc, r"\bready\b", 30):
            stop(proc)
            raise SystemExit(f"bench_startup: {variant} did not report ready: {proc.args}")
        return (time.monotonic() - t0) * 1e3

    def close(self):
        if self.sim:
            stop(self.sim)
        self.tmp.cleanup()


def stop(proc):
    if proc.poll() is None:
        proc.send_signal(signal.SIGTERM)
        try:
            proc.wait(5)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


VARIANTS = ["baseline", "external", "embedded"]


def measure(args):
    runner = Runner(args.build, args.platform)
    result = {"startup_ms": {v: [] for v in VARIANTS}, "ready_mem": {v: [] for v in VARIANTS},
              "hold": {v: [] for v in VARIANTS}, "hold_s": args.hold,
              "loadavg_start": os.getloadavg()}
    try:
        runner.start_sim()
        rng = random.Random(args.seed)
        for r in range(args.runs):
            order = VARIANTS[:]
            rng.shuffle(order)
            for v in order:
                proc, t0 = runner.spawn(v, f"s{r}")
                ms = runner.ready(proc, t0, v)
                mem = proc_status(proc.pid)
                stop(proc)
                result["startup_ms"][v].append(ms)
                result["ready_mem"][v].append(mem)
                time.sleep(0.2)
        for r in range(args.hold_runs):
            procs = {}
            for v in VARIANTS:
                proc, t0 = runner.spawn(v, f"h{r}")
                runner.ready(proc, t0, v)
                procs[v] = (proc, proc_status(proc.pid), proc_cpu_s(proc.pid))
            time.sleep(args.hold)
            for v, (proc, at_ready, cpu0) in procs.items():
                after = proc_status(proc.pid)
                cpu = proc_cpu_s(proc.pid) - cpu0
                result["hold"][v].append({"ready": at_ready, "after": after,
                                          "cpu_percent": 100 * cpu / args.hold})
                stop(proc)
        result["deltasim_mem"] = proc_status(runner.sim.pid)
    finally:
        runner.close()
    result["loadavg_end"] = os.getloadavg()
    return result


def mib(kb):
    return kb / 1024


def summarize(res, markdown):
    med = statistics.median
    base_ms = res["startup_ms"]["baseline"]
    lines = []

    def row(cells):
        lines.append(("| " + " | ".join(cells) + " |") if markdown else "  ".join(
            f"{c:>14}" if i else f"{c:<10}" for i, c in enumerate(cells)))

    row(["program", "start-up median [ms]", "min [ms]", "max [ms]", "median / baseline",
         "min / baseline"])
    if markdown:
        lines.append("|---|---:|---:|---:|---:|---:|")
    for v in VARIANTS:
        ms = res["startup_ms"][v]
        row([v, f"{med(ms):.0f}", f"{min(ms):.0f}", f"{max(ms):.0f}",
             f"{med(ms) / med(base_ms):.2f}", f"{min(ms) / min(base_ms):.2f}"])
    lines.append("")

    hold = res["hold"]
    base_ready = med([m["rss"] for m in res["ready_mem"]["baseline"]])
    base_after = med([h["after"]["rss"] for h in hold["baseline"]]) if hold["baseline"] else None
    row(["program", "RSS ready [MiB]", "RSS ready / baseline",
         f"RSS after {res['hold_s']:.0f} s [MiB]", f"HWM after {res['hold_s']:.0f} s [MiB]",
         "RSS after / baseline", "CPU [% of a core]"])
    if markdown:
        lines.append("|---|---:|---:|---:|---:|---:|---:|")
    for v in VARIANTS:
        ready = med([m["rss"] for m in res["ready_mem"][v]])
        if hold[v]:
            after = med([h["after"]["rss"] for h in hold[v]])
            hwm = med([h["after"]["hwm"] for h in hold[v]])
            cpu = med([h["cpu_percent"] for h in hold[v]])
            cells = [f"{mib(after):.1f}", f"{mib(hwm):.1f}", f"{after / base_after:.2f}",
                     f"{cpu:.1f}"]
        else:
            cells = ["–"] * 4
        row([v, f"{mib(ready):.1f}", f"{ready / base_ready:.2f}"] + cells)
    lines.append("")
    if "deltasim_mem" in res:
        lines.append(f"deltasim process (external's robot) at the end: RSS "
                     f"{mib(res['deltasim_mem']['rss']):.1f} MiB, HWM "
                     f"{mib(res['deltasim_mem']['hwm']):.1f} MiB")
    la0, la1 = res["loadavg_start"], res["loadavg_end"]
    lines.append(f"load average at the start {la0[0]:.2f} {la0[1]:.2f} {la0[2]:.2f}, "
                 f"at the end {la1[0]:.2f} {la1[1]:.2f} {la1[2]:.2f}; "
                 f"{len(base_ms)} start-ups of each, {len(hold['baseline'])} hold runs")
    print("\n".join(lines))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", help="build directory with deltalab, deltasim and "
                        "deltalab_startup_baseline")
    parser.add_argument("-r", "--runs", type=int, default=10, help="start-ups of each (10)")
    parser.add_argument("--hold", type=float, default=60, help="seconds of polling (60)")
    parser.add_argument("--hold-runs", type=int, default=3, help="rounds of the hold (3)")
    parser.add_argument("--platform", default=os.environ.get("QT_QPA_PLATFORM", "offscreen"))
    parser.add_argument("--seed", type=int, default=1, help="shuffle seed")
    parser.add_argument("--json", help="write the raw measurements here")
    parser.add_argument("--from-json", help="only summarize a saved --json file")
    parser.add_argument("--markdown", action="store_true", help="print Markdown tables")
    args = parser.parse_args()
    if args.from_json:
        with open(args.from_json, encoding="utf-8") as f:
            res = json.load(f)
    else:
        if not args.build:
            parser.error("--build is required")
        res = measure(args)
        if args.json:
            with open(args.json, "w", encoding="utf-8") as f:
                json.dump(res, f, indent=1)
    summarize(res, args.markdown)
    return 0


if __name__ == "__main__":
    sys.exit(main())
