#!/usr/bin/env bash
# install_prefix.sh BUILD WORK -- ctest fixture lambert_installed (tests/install/CMakeLists.txt).
# `cmake --install BUILD --prefix WORK/prefix` into a fresh WORK, then checks the layout of
# docs/install.md: the program, its data, the licences, the header and the CMake package.
set -euo pipefail
build=$1 work=$2
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log"
cd "$work/prefix"
find . -type f | sort

status=0
need() {
  for f in "$@"; do
    [[ -f $f ]] || { echo "install.prefix: missing $f" >&2; status=1; }
  done
}
need bin/lambert share/doc/lambert/LICENSE include/lambert/lambert.hpp
need share/lambert/shaders/lit.vert share/lambert/shaders/lit.frag share/lambert/shaders/lighting.glsl
for m in box/Box.glb metal-rough-spheres-notex/MetalRoughSpheresNoTextures.glb; do
  d=share/lambert/assets/models/$(dirname "$m")
  need "share/lambert/assets/models/$m" "$d/LICENSE.md" "$d/README.md" "$d/SOURCE.txt"
done
[[ -x bin/lambert ]] || { echo "install.prefix: bin/lambert is not executable" >&2; status=1; }
# The library and its package, in whatever lib folder GNUInstallDirs chose.
for f in liblambert_core.a liblambert_shaders.a lambert-config.cmake lambert-config-version.cmake lambert-targets.cmake; do
  [[ -n $(find . -path "./lib*" -name "$f") ]] || { echo "install.prefix: missing lib*/.../$f" >&2; status=1; }
done
# Only the models bench perf uses: no other asset.
extra=$(find share/lambert/assets -name '*.gl*' -o -name '*.obj' | grep -v -e /box/Box.glb -e /MetalRoughSpheresNoTextures.glb || true)
[[ -z $extra ]] || { echo "install.prefix: assets bench perf does not use: $extra" >&2; status=1; }
exit $status
