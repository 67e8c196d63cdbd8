#!/usr/bin/env bash
# cli_elsewhere.sh WORK -- the installed program from a copy of WORK/prefix (so nothing can
# depend on where it was installed), run from an empty folder: --version, render,
# check-shaders (which must read the copy's share/lambert/shaders), and bench perf --quick
# (which must find the copy's Box.glb: no row skipped for a missing model).
set -euo pipefail
work=$1
rm -rf "$work/moved" "$work/elsewhere"
cp -a "$work/prefix" "$work/moved"
mkdir "$work/elsewhere"
cd "$work/elsewhere"
lambert=$work/moved/bin/lambert
fail() { echo "install.cli_elsewhere: $*" >&2; exit 1; }

"$lambert" --version | tee version.txt
grep -Eq '^lambert [0-9]+\.[0-9]+\.[0-9]+' version.txt || fail "--version: unexpected output"

"$lambert" render --size 64x36 -o render.png
[[ -s render.png ]] || fail "render wrote no render.png"

"$lambert" check-shaders | tee check.txt || fail "check-shaders failed"
grep -q "^$work/moved/share/lambert/shaders/lit.vert \[full_vert\]: ok$" check.txt ||
  fail "check-shaders did not check the installed copy's shaders/lit.vert as full_vert"
grep -Eq '^[1-9][0-9]* ok, 0 failed$' check.txt || fail "check-shaders: no summary line"

"$lambert" bench perf --quick --size 32x18 --out bench | tee bench.txt || fail "bench perf --quick failed"
if grep -E '^skipped: .*(not found|no model)' bench.txt; then fail "bench perf skipped a row for a missing file"; fi
grep -q '^load,' bench/perf.csv || fail "bench perf: no load row"
grep -q 'one-shot Box.glb at ' bench/perf.csv || fail "bench perf: no one-shot Box.glb row"
