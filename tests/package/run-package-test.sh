#!/usr/bin/env bash
# Builds the Debian package of a build tree, checks its control data, extracts it into a scratch
# root and runs the installed musb on the installed default home.
#   tests/package/run-package-test.sh BUILD_DIR INSTALL_PREFIX
set -euo pipefail
build=$1
prefix=$2
scratch=$(mktemp -d "${TMPDIR:-/tmp}/musb-package.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
export QT_QPA_PLATFORM=offscreen XDG_RUNTIME_DIR=$scratch

(cd "$scratch" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$scratch/out" >"$scratch/cpack.log" 2>&1) \
  || { cat "$scratch/cpack.log"; exit 1; }
deb=$(ls "$scratch"/out/*.deb)
echo "package: $(basename "$deb")"
dpkg-deb -I "$deb" | tee "$scratch/info"
fail() { echo "FAIL: $*" >&2; exit 1; }
grep -q '^ Package: musb-studio$' "$scratch/info" || fail "the package is not called musb-studio"
for dep in libqt6core6 libqt6gui6 libqt6widgets6 libqt6svg6 libqt6sql6-sqlite libqt6websockets6; do
  grep -q "^ Depends:.*\b$dep\b" "$scratch/info" || fail "Depends lacks $dep"
done
# Every dependency must be a package Debian knows, where dpkg can tell (installed ones).
for dep in $(sed -n 's/^ Depends: //p' "$scratch/info" | tr ',' '\n' | sed 's/(.*//; s/ //g'); do
  dpkg-query -W "$dep" >/dev/null 2>&1 || echo "note: $dep is not installed here"
done

root=$scratch/root
dpkg -x "$deb" "$root"
installed=$root$prefix
for f in bin/musb bin/musb-studio bin/musb-generate share/musb-studio/floorplans/default-home.json \
         share/applications/musb-studio.desktop share/icons/hicolor/scalable/apps/musb-studio.svg; do
  [ -e "$installed/$f" ] || fail "the package lacks $prefix/$f"
  echo "installed: $prefix/$f"
done
home=$installed/share/musb-studio/floorplans/default-home.json
"$installed/bin/musb" validate "$home"
"$installed/bin/musb" plan "$home" --find r01,r05,r09 --at 13:30 --deadline 14:30 --json >"$scratch/plan.json"
grep -q '"steps": 360' "$scratch/plan.json" || fail "the installed musb plan did not give 360 steps"
"$installed/bin/musb" --version
echo "the package installs and runs"
