#!/usr/bin/env bash
# consumer.sh WORK SOURCE GENERATOR CXX -- configures, builds and runs the project SOURCE
# (tests/consumer) against the package installed in WORK/prefix, in WORK/consumer, with this
# build's generator and compiler: what another project does with find_package(lambert).
set -euo pipefail
work=$1 source=$2 generator=$3 cxx=$4
rm -rf "$work/consumer"
cmake -S "$source" -B "$work/consumer" -G "$generator" -DCMAKE_CXX_COMPILER="$cxx" \
      -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release
cmake --build "$work/consumer"
"$work/consumer/lambert_consumer"
