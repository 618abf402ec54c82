#!/usr/bin/env bash
# Renders deltalab.svg to the PNG sizes installed under share/icons/hicolor (rsvg-convert, from
# Debian's librsvg2-bin). Run after editing the SVG; the PNGs are committed.
set -euo pipefail
cd "$(dirname "$0")"
for size in 16 22 24 32 48 64 128 256 512; do
  rsvg-convert -w "$size" -h "$size" deltalab.svg -o "deltalab-$size.png"
done
