#!/usr/bin/env bash
# Runs each libFuzzer target for a bounded time, seeded with the repository's inputs, and fails on
# any finding (crash, sanitizer report, leak, a unit over 2 s, more than 2 GiB of memory).
#
#   fuzz/run.sh [BUILD_DIR] [SECONDS_PER_TARGET] [TARGET...]     (defaults: build-fuzz 60 scene obj gltf image)
#
# With LAMBERT_FUZZ_RUNS=N (and LAMBERT_FUZZ_SEED, default 1) each target instead runs exactly N
# inputs from a fixed seed: the same commit then explores the same inputs on every machine, so a
# finding reproduces and CI cannot fail at random on an old bug that a lucky run happens to hit.
# SECONDS_PER_TARGET then only bounds the time. .ci/run uses this; exploratory runs use time.
#
# Seeds: assets/ and tests/data/ (bad models, bad scenes, earlier findings) plus fuzz/seeds/, by
# extension; fuzz/<target>.dict holds the format's keywords. The working corpus and any findings go to BUILD_DIR/fuzz-work/<target>/; a finding
# is left as BUILD_DIR/fuzz-work/<target>/finding-* and the script prints how to keep it as a
# regression input (tests/data/fuzz-regressions/<target>/). Prints executions per target.
set -euo pipefail
cd "$(dirname "$0")/.."

build=${1:-build-fuzz}
seconds=${2:-60}
shift $(( $# < 2 ? $# : 2 ))
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] || targets=(scene obj gltf image)

# The seed files of each target, as find(1) name tests.
seed_names() {
  case $1 in
    scene) echo "-name *.json" ;;
    obj) echo "-iname *.obj" ;;
    gltf) echo "-name *.gltf -o -name *.glb" ;;
    image) echo "-iname *.png -o -iname *.exr" ;;
  esac
}

status=0
summary=""
for t in "${targets[@]}"; do
  bin="$build/fuzz/fuzz_$t"
  [[ -x "$bin" ]] || { echo "fuzz/run.sh: $bin is missing: build with -DLAMBERT_FUZZ=ON" >&2; exit 2; }
  work="$build/fuzz-work/$t"
  mkdir -p "$work/corpus"
  set -f  # the name patterns are for find, not for the shell
  # shellcheck disable=SC2046
  { find assets tests/data "fuzz/seeds/$t" -type f \( $(seed_names "$t") \) -print0 2>/dev/null || true
    find "tests/data/fuzz-regressions/$t" -type f ! -name README.md -print0 2>/dev/null || true
  } | while IFS= read -r -d '' f; do cp -n "$f" "$work/corpus/${f//\//_}"; done
  set +f

  echo "-- fuzz_$t: ${LAMBERT_FUZZ_RUNS:+${LAMBERT_FUZZ_RUNS} runs from seed ${LAMBERT_FUZZ_SEED:-1}, at most }${seconds} s, $(find "$work/corpus" -type f | wc -l) corpus files"
  set +e
  budget=(-max_total_time="$seconds")
  [[ -n ${LAMBERT_FUZZ_RUNS:-} ]] && budget+=(-runs="$LAMBERT_FUZZ_RUNS" -seed="${LAMBERT_FUZZ_SEED:-1}")
  "$bin" "${budget[@]}" -max_len=65536 -rss_limit_mb=2048 -timeout=2 -print_final_stats=1 \
    -dict="fuzz/$t.dict" -artifact_prefix="$work/finding-" "$work/corpus" > "$work/log" 2>&1
  rc=$?
  set -e
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/log")
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$work/log")
  if [[ $rc -ne 0 ]]; then
    status=1
    tail -n 60 "$work/log"
    echo "fuzz_$t: FINDING (exit $rc): $(ls "$work"/finding-* 2>/dev/null | tr '\n' ' ')"
    echo "  reproduce: $bin <file>; keep it: cp <file> tests/data/fuzz-regressions/$t/<name> and fix the loader"
    summary+="fuzz_$t: finding after ${runs:-?} executions"$'\n'
  else
    summary+="fuzz_$t: ${runs} executions (${rate}/s), no findings"$'\n'
  fi
done
printf '%s' "$summary"
exit $status
