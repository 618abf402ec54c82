#!/usr/bin/env bash
# Holds the Q key in the pendant's Control window on a private Xvfb display (openbox as window
# manager, X's own key auto-repeat on, xdotool keydown … keyup) and counts the jog steps the
# robot received: the target it holds at the end, read with mbpoll from a `deltasim --instant`
# the pendant drives, divided by the jog step. docs/benchmarks.md, "Keyboard jog under X".
#
# usage: scripts/bench_jog_hold.sh [-B BUILD_DIR] [--hold S] [--step DEG] [--runs N]
#   defaults: build/, 6 s, 0.1° (so that 20 steps/s stay inside joint 1's 89° for the hold)
# Needs Xvfb, openbox, xdotool and mbpoll. Expected: 1 + hold / 50 ms steps (a step at the
# press, one per period of the window's jog timer), plus the few ms xdotool takes.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="$ROOT/build"
HOLD=6
STEP=0.1
RUNS=1
while [ $# -gt 0 ]; do
  case "$1" in
    -B) BUILD_DIR="$2"; shift 2 ;;
    --hold) HOLD="$2"; shift 2 ;;
    --step) STEP="$2"; shift 2 ;;
    --runs) RUNS="$2"; shift 2 ;;
    -h|--help) sed -n '2,10p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "bench_jog_hold: unknown option $1" >&2; exit 2 ;;
  esac
done

PIDS=()
TMP="$(mktemp -d)"
cleanup() {
  for p in "${PIDS[@]}"; do kill "$p" 2>/dev/null || true; done
  rm -rf "$TMP"
}
trap cleanup EXIT

DISPLAY_NUMBER=$(( 90 + RANDOM % 400 ))
while [ -e "/tmp/.X11-unix/X$DISPLAY_NUMBER" ]; do DISPLAY_NUMBER=$(( DISPLAY_NUMBER + 1 )); done
export DISPLAY=":$DISPLAY_NUMBER"
Xvfb "$DISPLAY" -screen 0 1400x900x24 -nolisten tcp >/dev/null 2>&1 &
PIDS+=($!)
for _ in $(seq 50); do [ -e "/tmp/.X11-unix/X$DISPLAY_NUMBER" ] && break; sleep 0.1; done
openbox >/dev/null 2>&1 &
PIDS+=($!)

for run in $(seq "$RUNS"); do
  "$BUILD_DIR/src/sim/deltasim" --port 0 --instant >"$TMP/sim.out" 2>&1 &
  SIM=$!
  for _ in $(seq 50); do grep -q listening "$TMP/sim.out" && break; sleep 0.1; done
  PORT=$(sed -n 's/.*listening on [^:]*:\([0-9]*\).*/\1/p' "$TMP/sim.out" | head -1)
  HOME_DIR="$TMP/home$run"
  mkdir -p "$HOME_DIR/DeltaLab"
  printf '[control]\njogStepDeg=%s\n' "$STEP" >"$HOME_DIR/DeltaLab/DeltaLab.conf"
  XDG_CONFIG_HOME="$HOME_DIR" QT_QPA_PLATFORM=xcb "$BUILD_DIR/src/app/deltalab" --print-ready \
    --host 127.0.0.1 --port "$PORT" >"$TMP/gui.out" 2>"$TMP/gui.err" &
  GUI=$!
  for _ in $(seq 100); do grep -q ready "$TMP/gui.out" && break; sleep 0.2; done
  sleep 1
  WID=$(xdotool search --name DeltaLab | head -1)
  xdotool windowactivate --sync "$WID" >/dev/null 2>&1 || true
  eval "$(xdotool getwindowgeometry --shell "$WID")"
  # A click on the Control window (top left of the default layout) gives it the focus.
  xdotool mousemove $((X + 150)) $((Y + 330)) click 1
  sleep 0.5
  xdotool keydown q
  sleep "$HOLD"
  xdotool keyup q
  sleep 0.5
  DEG=$(mbpoll -m tcp -p "$PORT" -a 1 -r 0 -0 -c 1 -t 4:float -B -1 127.0.0.1 |
    sed -n 's/^\[0\]:[[:space:]]*//p')
  kill "$GUI" "$SIM"
  wait "$GUI" "$SIM" 2>/dev/null || true
  python3 -c 'import sys
d, s, h = map(float, sys.argv[1:4])
print(f"run {sys.argv[4]}: held {h:g} s, robot at {d:g} deg = {round(d / s)} steps of {s:g} deg;"
      f" expected {1 + round(h * 1000 / 50)}")' "$DEG" "$STEP" "$HOLD" "$run"
done
