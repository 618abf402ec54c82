#!/usr/bin/env bash
# Builds deltalab and the minimal Qt baseline window, then measures the pendant's idle CPU and
# memory over a session (scripts/bench_idle.py; docs/benchmarks.md, "Idle over a lab session").
#
# usage: scripts/bench_idle.sh [-B BUILD_DIR] [--xvfb] [ARGS...]
#   -B DIR   build directory (configured as Release with Ninja if it has no CMakeCache.txt);
#            default: build/ via `cmake --preset default`, reused if already configured
#   --xvfb   run on a private Xvfb display with openbox as window manager (QT_QPA_PLATFORM=xcb)
#            instead of the offscreen platform
#   ARGS     passed to bench_idle.py, e.g. --marks 0,60,600 --window 30 --markdown -v
#
# Results go to BUILD_DIR/bench-results/idle.json (idle-traffic-log.json with --traffic-log).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR=""
XVFB=0
while [ $# -gt 0 ]; do
  case "$1" in
    -B) BUILD_DIR="$2"; shift 2 ;;
    --xvfb) XVFB=1; shift ;;
    -h|--help) sed -n '2,13p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) break ;;
  esac
done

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
cmake --build "$BUILD_DIR" -j2 --target deltalab deltalab_startup_baseline

NAME=idle
for a in "$@"; do
  if [ "$a" = --traffic-log ]; then NAME=idle-traffic-log; fi
done

PIDS=()
cleanup() {
  for p in "${PIDS[@]}"; do kill "$p" 2>/dev/null || true; done
}
trap cleanup EXIT
if [ "$XVFB" = 1 ]; then
  DISPLAY_NUMBER=$(( 90 + RANDOM % 400 ))
  while [ -e "/tmp/.X11-unix/X$DISPLAY_NUMBER" ]; do DISPLAY_NUMBER=$(( DISPLAY_NUMBER + 1 )); done
  Xvfb ":$DISPLAY_NUMBER" -screen 0 1400x900x24 -nolisten tcp >/dev/null 2>&1 &
  PIDS+=($!)
  export DISPLAY=":$DISPLAY_NUMBER"
  for _ in $(seq 50); do [ -e "/tmp/.X11-unix/X$DISPLAY_NUMBER" ] && break; sleep 0.1; done
  if command -v openbox >/dev/null; then
    openbox >/dev/null 2>&1 &
    PIDS+=($!)
  fi
  export QT_QPA_PLATFORM=xcb
  NAME="$NAME-xvfb"
fi

python3 "$ROOT/scripts/bench_idle.py" --build "$BUILD_DIR" \
  --json "$BUILD_DIR/bench-results/$NAME.json" "$@"
