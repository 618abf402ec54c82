#!/usr/bin/env bash
# Regenerates docs/screenshots/*.png.
#   scripts/screenshots.sh            the subwindows and the main window, drawn by the pendant
#                                     itself under Xvfb (tools/screenshots.cpp), in the state of
#                                     the user guide's first lab
#   scripts/screenshots.sh --openbox  the real pendant as a student sees it: Xvfb with the
#                                     openbox window manager at 1280x800 and 1600x1000, the
#                                     whole screen captured (pendant-WxH.png), with the example
#                                     point list reopened as the last session's file
#   scripts/screenshots.sh --classroom
#                                     the Classroom dashboard over a deltasim of 30 robots, a
#                                     few of them moving, faulted, held and collided: the pendant's
#                                     first-start window on a 1600x1000 Xvfb screen with openbox
#                                     (classroom-30.png)
# All need Xvfb; --openbox and --classroom also openbox, xdotool and ImageMagick's import;
# --classroom also python3-pymodbus (the instructor's writes).
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-widgets}
./scripts/deps.sh
cmake --preset default >/dev/null
if [[ $mode != --openbox && $mode != --classroom ]]; then
    cmake --build --preset default -j2 --target deltalab_screenshots
    xvfb-run -a -s "-screen 0 1400x900x24" ./build/tools/deltalab_screenshots docs/screenshots
    exit 0
fi

work=$(mktemp -d)
pids=()
cleanup() {
    for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
    rm -rf "$work"
}
trap cleanup EXIT
# startX WxH: an Xvfb screen of that size on a display number nobody else uses, with openbox;
# sets $display.
display=55
startX() {
    while [[ -e /tmp/.X11-unix/X$display || -e /tmp/.X$display-lock ]]; do display=$((display + 1)); done
    Xvfb ":$display" -screen 0 "$1x24" -nolisten tcp &
    pids+=($!)
    for _ in $(seq 50); do [[ -e /tmp/.X11-unix/X$display ]] && break; sleep 0.1; done
    DISPLAY=":$display" openbox &
    pids+=($!)
}
if [[ $mode == --classroom ]]; then
    # The Classroom dashboard over a lab of 30 robots: two of them moving, one with a jammed
    # joint that its student's move makes lag (FAULT), one held from the instructor's desk.
    cmake --build --preset default -j2 --target deltalab deltasim deltactl
    # instructorWrite PORT CALL: one pymodbus write (CALL on the client c) to an instructor port.
    instructorWrite() {
        /usr/bin/python3 - "$1" "$2" <<'PY'
import sys
from pymodbus.client import ModbusTcpClient
c = ModbusTcpClient("127.0.0.1", port=int(sys.argv[1]), timeout=3)
c.connect(); eval(sys.argv[2]); c.close()
PY
    }
    ./build/src/sim/deltasim --port 0 --observer-port 0 --instructor-port 0 --robots 30 --scene table \
        >"$work/lab.txt" 2>&1 &
    pids+=($!)
    for _ in $(seq 100); do [[ $(grep -c '^deltasim instructor' "$work/lab.txt") == 30 ]] && break; sleep 0.1; done
    ports() { sed -n "s/^deltasim $1 on 127.0.0.1:\([0-9]*\)$/\1/p" "$work/lab.txt"; }
    mapfile -t robot < <(ports listening)
    mapfile -t observer < <(ports observer)
    mapfile -t instructor < <(ports instructor)
    names=(Ada Ben Chloé David Emma Finn Grace Hugo Ines Jonas Kim Lea Max Nora Omar Paula Quentin
           Rosa Sam Tara Uwe Vera Will Xenia Yusuf Zoe Anton Bea Carl Dana)
    {
        echo "name,host,port,instructor"
        for i in $(seq 0 29); do
            echo "${names[$i]},127.0.0.1,${observer[$i]},${instructor[$i]}"
        done
    } >"$work/class.csv"
    startX 1600x1000
    mkdir -p "$work/config"
    XDG_CONFIG_HOME=$work/config DISPLAY=":$display" QT_QPA_PLATFORM=xcb \
        ./build/src/app/deltalab --embedded --classroom "$work/class.csv" --print-ready \
        >"$work/out.txt" 2>"$work/err.txt" &
    pids+=($!)
    for _ in $(seq 300); do grep -q '^deltalab ready' "$work/out.txt" && break; sleep 0.1; done
    grep -q '^deltalab ready' "$work/out.txt" || { cat "$work/err.txt"; exit 1; }
    # The instructor's desk: joint 1 of Finn's robot jammed, then Kim's robot held mid-move.
    instructorWrite "${instructor[5]}" "c.write_register(194, 1, slave=1)" # stall motor 1
    ./build/src/cli/deltactl move 60 20 20 --host 127.0.0.1 --port "${robot[5]}" --timeout 1 \
        >/dev/null 2>&1 || true
    ./build/src/cli/deltactl move 30 30 30 --host 127.0.0.1 --port "${robot[2]}" >/dev/null
    # Hugo's effector into the table (θ 73.951° is 10 mm below its top): a collision.
    ./build/src/cli/deltactl move 73.951 73.951 73.951 --host 127.0.0.1 --port "${robot[7]}" \
        --timeout 2 >/dev/null 2>&1 || true
    sleep 4 # the counters are read on every fifth poll: Hugo's tile counts the hit
    ./build/src/cli/deltactl move 80 80 80 --host 127.0.0.1 --port "${robot[10]}" --timeout 1 \
        >/dev/null 2>&1 &
    pids+=($!)
    sleep 0.5
    instructorWrite "${instructor[10]}" "c.write_coil(10, True, slave=1)" # HOLD
    ./build/src/cli/deltactl move 10 50 25 --host 127.0.0.1 --port "${robot[20]}" >/dev/null &
    pids+=($!)
    sleep 1.2
    DISPLAY=":$display" import -window root docs/screenshots/classroom-30.png
    echo "wrote docs/screenshots/classroom-30.png"
    exit 0
fi
cmake --build --preset default -j2 --target deltalab
for size in 1280x800 1600x1000; do
    home=$work/$size
    mkdir -p "$home/config/DeltaLab"
    # The settings of a student who opened the example list last time (and a first layout).
    mkdir -p "$home/Documents"
    cp resources/programs/thesis_points.csv "$home/Documents/lab1.csv"
    printf '[position]\nlastFile=%s\n' "$home/Documents/lab1.csv" \
        >"$home/config/DeltaLab/DeltaLab.conf"
    startX "$size"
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
    sleep 1
done
