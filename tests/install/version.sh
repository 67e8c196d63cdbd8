#!/usr/bin/env bash
# version.sh LAMBERT SOURCE VERSION WORK -- `lambert --version` is "lambert VERSION", followed by
# " (git DESCRIBE)" when SOURCE is a git checkout; and cmake/GitDescribe.cmake, which the build
# runs, gives "" for a tree without .git (a tarball), even one unpacked inside a checkout
# (WORK lies in the build folder, often inside SOURCE).
set -euo pipefail
lambert=$1 source=$2 version=$3 work=$4
fail() { echo "install.version: $*" >&2; exit 1; }

text=$("$lambert" --version)
echo "$text"
if [[ -e $source/.git ]] && command -v git >/dev/null && git -C "$source" describe --tags --always >/dev/null 2>&1; then
  [[ $text =~ ^lambert\ ${version//./\\.}\ \(git\ [A-Za-z0-9._+/-]+\)$ ]] || fail "expected 'lambert $version (git ...)'"
else
  [[ $text == "lambert $version" ]] || fail "expected 'lambert $version'"
fi

rm -rf "$work"
mkdir -p "$work/tarball"
cmake -DSOURCE_DIR="$work/tarball" -DOUTPUT="$work/describe.cpp" -DGIT="$(command -v git || true)" \
      -P "$source/cmake/GitDescribe.cmake"
grep -q 'git_describe() { return ""; }' "$work/describe.cpp" || fail "a tree without .git was described: $(cat "$work/describe.cpp")"
rm -rf "$work"
