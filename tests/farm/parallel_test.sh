#!/usr/bin/env bash
# GNU parallel over --shard I/N, and a Kubernetes Indexed Job simulated by JOB_COMPLETION_INDEX
# (five tasks each, 24 frames not a multiple of 5), against one unsharded capture: byte-identical unions.
#   bash tests/farm/parallel_test.sh /path/to/lambert
set -euo pipefail
lambert=$1
here=$(cd "$(dirname "$0")" && pwd)
source "$here/common.sh"
command -v parallel >/dev/null || fail "GNU parallel is not installed (Debian: parallel; cmake/install-deps.sh installs it)"
work=$(mktemp -d "${TMPDIR:-/tmp}/lambert-farm-parallel.XXXXXX")
trap 'rm -rf "$work"' EXIT
capture=(render --frames 24 --size 64x36)

# The tasks' summaries list every frame exactly once: no two tasks render the same frame.
each_frame_once() {
  python3 - "$work/summaries" "$1" <<'PY'
import json, sys
from pathlib import Path
frames = [f["frame"] for p in sorted(Path(sys.argv[1]).glob(sys.argv[2] + "-*.json"))
          for f in json.loads(p.read_text())["frames"] if f["status"] == "written"]
if sorted(frames) != list(range(24)):
    sys.exit(f"FAIL: {sys.argv[2]}: the tasks wrote frames {sorted(frames)}, not each of 0-23 once")
PY
}

mkdir "$work"/{reference,parallel,indexed,summaries}
"$lambert" "${capture[@]}" -o "$work/reference/t-{frame:04}.png"

# {} is parallel's argument. The output template reaches lambert through a variable, expanded by
# the shell parallel starts, so parallel's own replacement strings never meet its braces.
export LAMBERT="$lambert" OUT="$work/parallel/t-{frame:04}.png" SUMMARIES="$work/summaries"
parallel --will-cite --halt now,fail=1 -j 2 \
  '"$LAMBERT" render --frames 24 --size 64x36 --shard {}/5 -o "$OUT" --summary "$SUMMARIES/parallel-{}.json"' ::: 0 1 2 3 4
same_frames "$work/reference" "$work/parallel"
each_frame_once parallel
echo "GNU parallel, --shard I/5 (5, 5, 5, 5 and 4 frames): 24 frames byte-identical to one unsharded run"

export OUT="$work/indexed/t-{frame:04}.png"
parallel --will-cite --halt now,fail=1 -j 5 \
  'env -u SLURM_ARRAY_TASK_ID JOB_COMPLETION_INDEX={} "$LAMBERT" render --frames 24 --size 64x36 --shard env --shard-count 5 -o "$OUT" --summary "$SUMMARIES/indexed-{}.json"' \
  ::: 0 1 2 3 4
same_frames "$work/reference" "$work/indexed"
each_frame_once indexed
echo "Indexed Job (JOB_COMPLETION_INDEX 0-4, --shard-count 5): 24 frames byte-identical to one unsharded run"
