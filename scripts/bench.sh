#!/usr/bin/env bash
# Builds and runs DeltaLab's Google Benchmark binaries, then prints the medians over repetitions
# and the ratios between paired runs (scripts/bench_ratios.py).
#
# usage: scripts/bench.sh [-B BUILD_DIR] [-r REPETITIONS] [-o OUT_DIR] [NAME...] [-- ARGS...]
#   NAME        a bench/<NAME> folder, i.e. the binary deltalab_bench_<NAME>: kinematics, sim,
#               link, replay, robot_view; "all" for every one; default: kinematics
#   -B DIR      build directory (configured as Release with Ninja if it has no CMakeCache.txt);
#               default: build/ via `cmake --preset default`, reused if already configured
#   -r N        repetitions per benchmark, default 10 (medians need a few on a shared machine)
#   -o DIR      where the JSON results go, default BUILD_DIR/bench-results
#   ARGS        passed to every binary, e.g. --benchmark_filter=single --benchmark_min_time=0.2
#
# Repetitions are randomly interleaved so that a burst of load elsewhere on the machine hits
# every benchmark alike; compare numbers only within one run.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR=""
REPETITIONS=10
OUT_DIR=""
NAMES=()
EXTRA=()

usage() { sed -n '2,16p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }

while [ $# -gt 0 ]; do
  case "$1" in
    -B) BUILD_DIR="$2"; shift 2 ;;
    -r) REPETITIONS="$2"; shift 2 ;;
    -o) OUT_DIR="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    --) shift; EXTRA=("$@"); break ;;
    -*) echo "bench.sh: unknown option $1" >&2; usage >&2; exit 2 ;;
    *) NAMES+=("$1"); shift ;;
  esac
done

if [ "${#NAMES[@]}" -eq 0 ]; then
  NAMES=(kinematics)
elif [ "${NAMES[0]}" = all ]; then
  NAMES=()
  for dir in "$ROOT"/bench/*/; do
    name="$(basename "$dir")"
    # Only Google Benchmark binaries (bench/startup is measured by scripts/bench_startup.sh).
    if grep -q "add_executable(deltalab_bench_$name\b" "$dir/CMakeLists.txt" 2>/dev/null; then
      NAMES+=("$name")
    fi
  done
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
OUT_DIR="${OUT_DIR:-$BUILD_DIR/bench-results}"
mkdir -p "$OUT_DIR"

BUILD_TYPE="$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$BUILD_DIR/CMakeCache.txt")"
case "$BUILD_TYPE" in
  Release|RelWithDebInfo) ;;
  *) echo "bench.sh: warning: $BUILD_DIR is a '${BUILD_TYPE:-no type}' build; timings mean little" >&2 ;;
esac

TARGETS=()
for name in "${NAMES[@]}"; do TARGETS+=("deltalab_bench_$name"); done
cmake --build "$BUILD_DIR" -j"$(nproc)" --target "${TARGETS[@]}"

RESULTS=()
for name in "${NAMES[@]}"; do
  bin="$BUILD_DIR/bench/$name/deltalab_bench_$name"
  json="$OUT_DIR/$name.json"
  echo "== $name: $REPETITIONS repetitions ($BUILD_TYPE build in $BUILD_DIR)"
  "$bin" --benchmark_repetitions="$REPETITIONS" \
    --benchmark_enable_random_interleaving=true \
    --benchmark_display_aggregates_only=true \
    --benchmark_out="$json" --benchmark_out_format=json \
    ${EXTRA[@]+"${EXTRA[@]}"}
  RESULTS+=("$json")
done

echo
python3 "$ROOT/scripts/bench_ratios.py" "${RESULTS[@]}"
