#!/usr/bin/env bash
# Fuzzing with libFuzzer (clang, ASan+UBSan): the CSV reader, the program parser, deltasim's
# config reader and the Modbus frame handling.
#   ./scripts/fuzz.sh                 bounded run of every target (what CI does)
#   ./scripts/fuzz.sh TARGET [SECS]   fuzz one target (e.g. fuzz_modbus_frames) for SECS (600)
# Crashes are written as crash-* files in build-fuzz/fuzz/; turn each into a regression seed
# in fuzz/corpus/<name>/ once fixed.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/deps.sh

CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DDELTALAB_FUZZ=ON -DDELTALAB_BUILD_TESTS=OFF -DDELTALAB_BUILD_BENCH=OFF \
  "-DDELTALAB_MODULES=core;sim" >/dev/null
cmake --build build-fuzz -j2 --target fuzz_point_csv fuzz_tp_program fuzz_modbus_frames fuzz_sim_config

if [ $# -eq 0 ]; then
  ctest --test-dir build-fuzz -j2 --output-on-failure
else
  target=$1; seconds=${2:-600}
  seeds=fuzz/corpus/${target#fuzz_}
  mkdir -p "build-fuzz/fuzz/found-$target"
  dict=fuzz/${target#fuzz_}.dict
  extra=()
  if [ -f "$dict" ]; then extra=(-dict="../../$dict" -max_len=16384); fi
  (cd build-fuzz/fuzz && "./$target" "found-$target" "../../$seeds" "${extra[@]}" -max_total_time="$seconds" -timeout=10)
fi
