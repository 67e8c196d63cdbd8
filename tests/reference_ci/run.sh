#!/usr/bin/env bash
# run.sh LAMBERT WORK -- configures the project beside this script (a project using lambert in its
# CI) against the lambert binary LAMBERT, in WORK, runs its tests, and checks that they pass.
set -euo pipefail
lambert=$1 work=$2
rm -rf "$work"
cmake -S "$(dirname "$0")" -B "$work" -DLAMBERT="$lambert" > /dev/null
ctest --test-dir "$work" --output-on-failure
