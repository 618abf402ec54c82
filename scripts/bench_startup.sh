#!/usr/bin/env bash
# Builds deltalab, deltasim and the minimal Qt baseline window, then measures the GUI's start-up
# time and memory against the baseline in one run (scripts/bench_startup.py; docs/benchmarks.md,
# "GUI start-up and memory").
#
# usage: scripts/bench_startup.sh [-B BUILD_DIR] [ARGS...]
#   -B DIR   build directory (configured as Release with Ninja if it has no CMakeCache.txt);
#            default: build/ via `cmake --preset default`, reused if already configured
#   ARGS     passed to bench_startup.py, e.g. -r 10 --hold 60 --hold-runs 3 --markdown
#
# Runs on the offscreen platform unless QT_QPA_PLATFORM says otherwise (xvfb-run works too).
# Results go to BUILD_DIR/bench-results/startup.json.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR=""
if [ "${1:-}" = -B ]; then
  BUILD_DIR="$2"
  shift 2
elif [ "${1:-}" = -h ] || [ "${1:-}" = --help ]; then
  sed -n '2,12p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
  exit 0
fi

if [ -z "$BUILD_DIR" ]; then
  BUILD_DIR="$ROOT/build"
  if [ ! -f "$BUILD_DIR/CMakeCache.txt" ]; then
    (cd "$ROOT" && cmake --preset default)
  fi
elif [ ! -f "$BUILD_DIR/CMakeCache.txt" ]; then
  cmake -S "$ROOT" -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DDELTALAB_BUILD_BENCH=ON
fi
BUILD_DIR="$(cd "$BUILD_DIR" && pwd)"
mkdir -p "$BUILD_DIR/bench-results"

cmake --build "$BUILD_DIR" -j"$(nproc)" --target deltalab deltasim deltalab_startup_baseline
python3 "$ROOT/scripts/bench_startup.py" --build "$BUILD_DIR" \
  --json "$BUILD_DIR/bench-results/startup.json" "$@"
