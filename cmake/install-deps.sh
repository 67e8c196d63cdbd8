#!/usr/bin/env bash
# Installs the Debian 12 packages lambert needs to build, run and test, when any is missing.
# Idempotent and quiet when everything is already there. Needs root (or sudo) only to install.
#
#   bash cmake/install-deps.sh          what the README's commands need
#   bash cmake/install-deps.sh fuzz     also clang and libFuzzer, for the fuzz/ build (.ci/run)
#   bash cmake/install-deps.sh valgrind also valgrind, for the leak check of .ci/run
#   bash cmake/install-deps.sh mutation also ccache, for the scratch builds of tests/mutation/run.py
#   bash cmake/install-deps.sh peers    also glmark2 and f3d, the peers of `lambert bench perf`
set -euo pipefail

packages=(
  # build
  cmake ninja-build g++ pkg-config
  libvulkan-dev glslang-tools glslang-dev spirv-tools
  libglm-dev libpng-dev libjpeg62-turbo-dev libcli11-dev nlohmann-json3-dev libtinygltf-dev libtinyobjloader-dev libmeshoptimizer-dev
  zlib1g-dev libisal-dev libopenexr-dev
  libgtest-dev libglfw3-dev
  # the OpenGL fixed-function reference of the GL comparison tests (Mesa's OSMesa)
  libosmesa6-dev
  # the scene-file schema test (docs/scene.schema.json)
  python3-jsonschema
  # viewer tests: a virtual X display
  xvfb xauth
  # run and test: the lavapipe CPU driver and the Khronos validation layer
  mesa-vulkan-drivers vulkan-validationlayers
  # the farm tests: a real single-node Slurm (with munge) and GNU parallel (docs/farm.md)
  slurm-wlm munge parallel
)
for group in "$@"; do
  case $group in
    fuzz) packages+=(clang-14 libclang-rt-14-dev) ;;  # libFuzzer + ASan/UBSan runtimes for clang
    valgrind) packages+=(valgrind) ;;
    mutation) packages+=(ccache) ;;
    peers) packages+=(glmark2-x11 f3d) ;;
    *) echo "install-deps: unknown group '$group' (known: fuzz, valgrind, mutation, peers)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "install-deps: installing ${missing[*]}" >&2
sudo=""
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
