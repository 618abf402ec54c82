#!/usr/bin/env bash
# Installs the Debian packages DeltaLab needs to build, run and test, when they are missing.
# Run by run.sh, test.sh and package.sh; safe to run again (it installs nothing that is already
# there). --package adds what building and checking the .deb needs (scripts/package.sh).
set -euo pipefail

DELTALAB_PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev
  qt6-base-dev qt6-base-dev-tools qt6-serialbus-dev qt6-charts-dev libqt6opengl6-dev qt6-svg-dev
  qt6-qpa-plugins libgl-dev
  libgtest-dev libgmock-dev libbenchmark-dev clang libclang-rt-14-dev
  libmodbus-dev mbpoll python3 python3-pymodbus python3-serial python3-serial-asyncio
  xvfb xauth
  # translations (Qt6LinguistTools), man pages, and the validators of the installed files
  qt6-tools-dev qt6-l10n-tools help2man gzip desktop-file-utils appstream systemd man-db
)
if [ "${1:-}" = "--package" ]; then
  DELTALAB_PACKAGES+=(dpkg-dev file lintian)
fi

missing=()
for pkg in "${DELTALAB_PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$pkg")
  fi
done

if [ "${#missing[@]}" -gt 0 ]; then
  echo "deltalab: installing missing packages: ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
