#!/usr/bin/env bash
# Builds DeltaLab's Debian package and checks it with lintian (errors fail the script).
#   ./scripts/package.sh              a clean Release build in build-package/ for the prefix /usr
#                                     with Debian's hardening flags, then
#                                     build-package/deltalab_<version>_<arch>.deb
#   ./scripts/package.sh -B DIR       package an already built tree instead (CI: the tree the
#                                     suite just ran in; it is reconfigured for the prefix /usr,
#                                     which rebuilds only the man pages)
set -euo pipefail
cd "$(dirname "$0")/.."

build=""
while [ $# -gt 0 ]; do
  case "$1" in
    -B) build="$2"; shift ;;
    *) echo "usage: $0 [-B BUILD_DIR]" >&2; exit 2 ;;
  esac
  shift
done

./scripts/deps.sh --package

# Dates in the man pages and the archive from the last commit, so that a rebuild of the same
# commit gives the same package.
SOURCE_DATE_EPOCH=${SOURCE_DATE_EPOCH:-$(git log -1 --format=%ct 2>/dev/null || date +%s)}
export SOURCE_DATE_EPOCH

if [ -z "$build" ]; then
  build=build-package
  # Debian's compiler and linker flags (fortify, stack protector, relro, bindnow, PIE).
  export DEB_BUILD_MAINT_OPTIONS=hardening=+all
  eval "$(dpkg-buildflags --export=sh)"
  export CXXFLAGS="$CXXFLAGS $CPPFLAGS" # CMake does not read CPPFLAGS
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=/usr \
    -DDELTALAB_BUILD_TESTS=OFF -DDELTALAB_BUILD_BENCH=OFF -DDELTALAB_WARNINGS_AS_ERRORS=OFF
else
  cmake "$build" -DCMAKE_INSTALL_PREFIX=/usr >/dev/null
fi
cmake --build "$build" -j2

arch=$(dpkg --print-architecture)
rm -f "$build"/deltalab_*_"$arch".deb
(cd "$build" && cpack -G DEB >/dev/null)
deb=$(ls "$build"/deltalab_*_"$arch".deb)
echo "package: $deb"
dpkg-deb --field "$deb" Package Version Architecture Section Depends Recommends

# lintian prints every tag it finds; only errors fail the package.
lintian --fail-on error "$deb"
echo "lintian: no errors in $deb"
