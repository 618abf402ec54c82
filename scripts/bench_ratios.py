#!/usr/bin/env python3
"""Summarise Google Benchmark JSON output: medians over repetitions, and ratios between runs.

usage: bench_ratios.py [--markdown] [--check] [--ratio NUM:DEN ...] RESULT.json [...]

Times are per call, or per point when a run has a "points" counter (batch and loop runs).
Ratios pair runs whose names differ in one "/"-separated part: with the default pairs
(core:baseline, batch:loop, deltasim:libmodbus_server, link:libmodbus, link_caller:libmodbus,
deltactl:libmodbus, typical:floor, envelope:floor), "fk/single/core" is divided by
"fk/single/baseline", "fk/batch/core/1024" by "fk/loop/core/1024" and "replay/poll5/link" by
"replay/poll5/libmodbus". Below 1 means the numerator is faster.
--check exits with status 1 if any ratio is 1 or more, among the --ratio pairs or by default the
kinematics' core:baseline and batch:loop (the others are expected above 1: a floor is a floor).

Only the standard library, so it runs wherever python3 does.
"""

import argparse
import json
import re
import sys

# Ours : the baseline measured in the same run (docs/benchmarks.md).
DEFAULT_PAIRS = [
    ("core", "baseline"),             # kinematics
    ("batch", "loop"),                # kinematics
    ("deltasim", "libmodbus_server"), # sim
    ("link", "libmodbus"),            # link, replay
    ("link_caller", "libmodbus"),     # link
    ("deltactl", "libmodbus"),        # replay
    ("typical", "floor"),             # robot_view
    ("envelope", "floor"),            # robot_view
]
TO_NS = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


def display_name(run_name):
    """The run's own name, without the harness's "/iterations:1", "/manual_time"… suffixes."""
    return re.sub(r"(/(iterations:\d+|min_time:[\d.]+|real_time|manual_time))+$", "", run_name)


def load(path):
    """{name: {"median": ns, "min": ns, "cv": fraction, "per": "call"|"point"}}, in file order."""
    with open(path, encoding="utf-8") as f:
        data = json.load(f)
    runs = {}
    for row in data.get("benchmarks", []):
        name = display_name(row.get("run_name", row["name"]))
        entry = runs.setdefault(name, {"per": "call"})
        points = row.get("points")
        if points:
            entry["per"] = "point"
        if row.get("run_type") == "aggregate":
            stat = row.get("aggregate_name")
            if stat == "cv":
                # cv is a fraction of the mean, stored in the time fields.
                entry["cv"] = row["real_time"]
                continue
            value = row["real_time"] * TO_NS[row.get("time_unit", "ns")]
            entry[stat] = value / points if points else value
        else:
            # A single run without repetitions: use it as its own median.
            value = row["real_time"] * TO_NS[row.get("time_unit", "ns")]
            entry.setdefault("runs", []).append(value / points if points else value)
    for entry in runs.values():
        values = sorted(entry.get("runs", []))
        if "median" not in entry and values:
            entry["median"] = values[len(values) // 2]
        if "min" not in entry and values:
            # No "min" statistic registered by the binary: the fastest repetition in the file.
            entry["min"] = values[0]
    # Interleaved repetitions come out shuffled: list by name, numbers as numbers.
    def key(name):
        return [(0, int(p), "") if p.isdigit() else (1, 0, p) for p in name.split("/")]

    ordered = sorted((k for k, v in runs.items() if "median" in v), key=key)
    return data.get("context", {}), {k: runs[k] for k in ordered}


def ratios(runs, pairs):
    """[(numerator, denominator, num part, den part, ratio of medians, ratio of mins or None)]."""
    found = []
    for name in runs:
        parts = name.split("/")
        for num, den in pairs:
            for i, part in enumerate(parts):
                if part != num:
                    continue
                other = "/".join(parts[:i] + [den] + parts[i + 1 :])
                if other in runs:
                    a, b = runs[name], runs[other]
                    fastest = a["min"] / b["min"] if "min" in a and "min" in b else None
                    found.append((name, other, num, den, a["median"] / b["median"], fastest))
    return found


def fmt_ns(value):
    return f"{value:.1f}" if value < 1000 else f"{value:.0f}"


def print_plain(context, runs, found):
    print(f"{context.get('executable', '')}  ({context.get('num_cpus', '?')} CPUs, "
          f"{context.get('mhz_per_cpu', '?')} MHz, library {context.get('library_build_type', '?')})")
    width = max(len(n) for n in runs) if runs else 10
    print(f"{'benchmark':<{width}}  {'median ns':>10}  {'min ns':>10}  {'cv':>6}  per")
    for name, e in runs.items():
        cv = f"{100 * e['cv']:.1f}%" if "cv" in e else "-"
        mn = fmt_ns(e["min"]) if "min" in e else "-"
        print(f"{name:<{width}}  {fmt_ns(e['median']):>10}  {mn:>10}  {cv:>6}  {e['per']}")
    if found:
        print()
        print("ratios (< 1: the first is faster)      of medians  of mins")
        for name, other, num, den, r, rmin in found:
            mins = f"{rmin:.3f}" if rmin is not None else "-"
            print(f"  {name:<{width}} / {other:<{width}}  {num}/{den} = {r:.3f}  {mins}")


def print_markdown(runs, found):
    print("| benchmark | median [ns] | min [ns] | cv | per |")
    print("|---|---:|---:|---:|---|")
    for name, e in runs.items():
        cv = f"{100 * e['cv']:.1f} %" if "cv" in e else "–"
        mn = fmt_ns(e["min"]) if "min" in e else "–"
        print(f"| `{name}` | {fmt_ns(e['median'])} | {mn} | {cv} | {e['per']} |")
    if found:
        print()
        print("| ratio | of medians | of mins |")
        print("|---|---:|---:|")
        for name, other, num, den, r, rmin in found:
            mins = f"{rmin:.3f}" if rmin is not None else "–"
            print(f"| `{name}` / `{other}` ({num}/{den}) | {r:.3f} | {mins} |")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", nargs="+", help="Google Benchmark --benchmark_out JSON files")
    parser.add_argument("--ratio", action="append", metavar="NUM:DEN",
                        help="name parts to pair (default: the pairs listed above)")
    parser.add_argument("--markdown", action="store_true", help="print Markdown tables")
    parser.add_argument("--check", action="store_true",
                        help="exit 1 if any checked ratio is >= 1 (see above)")
    args = parser.parse_args()
    pairs = [tuple(r.split(":", 1)) for r in args.ratio] if args.ratio else DEFAULT_PAIRS
    checked = pairs if args.ratio else DEFAULT_PAIRS[:2]

    slower = []
    for path in args.results:
        context, runs = load(path)
        found = ratios(runs, pairs)
        if args.markdown:
            print_markdown(runs, found)
        else:
            print_plain(context, runs, found)
        slower += [f"{n} / {o} = {r:.3f}" for n, o, a, b, r, _ in found
                   if r >= 1.0 and (a, b) in checked]
        print()
    if args.check and slower:
        print("slower than the reference: " + "; ".join(slower), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
