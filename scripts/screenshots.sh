#!/usr/bin/env bash
# Regenerates docs/screenshots/*.png.
#   scripts/screenshots.sh            the subwindows and the main window, drawn by the pendant
#                                     itself under Xvfb (tools/screenshots.cpp), in the state of
#                                     the user guide's first lab
#   scripts/screenshots.sh --openbox  the real pendant as a student sees it: Xvfb with the
#                                     openbox window manager at 1280x800 and 1600x1000, the
#                                     whole screen captured (pendant-WxH.png), with the example
#                                     point list reopened as the last session's file
# Both need Xvfb; --openbox also openbox, xdotool and ImageMagick's import.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-widgets}
./scripts/deps.sh
cmake --preset default >/dev/null
if [[ $mode != --openbox ]]; then
    cmake --build --preset default -j2 --target deltalab_screenshots
    xvfb-run -a -s "-screen 0 1400x900x24" ./build/tools/deltalab_screenshots docs/screenshots
    exit 0
fi

cmake --build --preset default -j2 --target deltalab
work=$(mktemp -d)
pids=()
cleanup() {
    for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
    rm -rf "$work"
}
trap cleanup EXIT

# One X server at a time, on a display number nobody else uses.
display=55
while [[ -e /tmp/.X11-unix/X$display || -e /tmp/.X$display-lock ]]; do display=$((display + 1)); done
for size in 1280x800 1600x1000; do
    home=$work/$size
    mkdir -p "$home/config/DeltaLab"
    # The settings of a student who opened the example list last time (and a first layout).
    mkdir -p "$home/Documents"
    cp resources/programs/thesis_points.csv "$home/Documents/lab1.csv"
    printf '[position]\nlastFile=%s\n' "$home/Documents/lab1.csv" \
        >"$home/config/DeltaLab/DeltaLab.conf"
    Xvfb ":$display" -screen 0 "${size}x24" -nolisten tcp &
    pids+=($!)
    for _ in $(seq 50); do [[ -e /tmp/.X11-unix/X$display ]] && break; sleep 0.1; done
    DISPLAY=":$display" openbox &
    pids+=($!)
    sleep 1
    HOME=$home XDG_CONFIG_HOME=$home/config DISPLAY=":$display" QT_QPA_PLATFORM=xcb \
        ./build/src/app/deltalab --print-ready >"$work/out-$size.txt" 2>"$work/err-$size.txt" &
    pendant=$!
    pids+=($pendant)
    for _ in $(seq 300); do grep -q '^deltalab ready' "$work/out-$size.txt" && break; sleep 0.1; done
    grep -q '^deltalab ready' "$work/out-$size.txt" || { cat "$work/err-$size.txt"; exit 1; }
    # The window manager places and maximises nothing by itself: what a first start looks like.
    sleep 2
    DISPLAY=":$display" import -window root "docs/screenshots/pendant-$size.png"
    echo "wrote docs/screenshots/pendant-$size.png"
    DISPLAY=":$display" xdotool search --name '^DeltaLab' getwindowgeometry || true
    kill "$pendant"
    for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
    pids=()
    display=$((display + 1))
    sleep 1
done
