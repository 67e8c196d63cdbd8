#!/usr/bin/env bash
# lambert as a Slurm job array on a real single-node Slurm (Debian slurm-wlm + munge, started
# here in a private folder and stopped by pid at the end, also on failure):
#  1. sbatch --array=0-3 --wait of a 24-frame capture with --shard env --skip-existing: the union
#     of the four tasks' frames is byte-identical to one unsharded run.
#  2. scancel of one array element in the middle of its frames: it ends with exit 143 leaving only
#     whole frames; requeued (scontrol requeue, same array index), it completes the set and
#     leaves the frames it had finished untouched (same inode and mtime).
# A daemon that cannot start fails the test with its log. Needs root (the daemons run as root).
#   bash tests/farm/slurm_test.sh /path/to/lambert
set -euo pipefail
lambert=$(readlink -f "$1")
here=$(cd "$(dirname "$0")" && pwd)
source "$here/common.sh"
source "$here/slurm_cluster.sh"
[[ $(id -u) -eq 0 ]] || fail "the Slurm test starts slurmctld and slurmd and needs root (CI runs as root)"
for tool in munged mungekey slurmctld slurmd sbatch scontrol squeue scancel; do
  command -v "$tool" >/dev/null || fail "$tool is missing (Debian: slurm-wlm and munge; cmake/install-deps.sh installs them)"
done

work=$(mktemp -d "${TMPDIR:-/tmp}/lambert-farm-slurm.XXXXXX")
chmod 755 "$work"
cleanup() {
  local rc=$?
  slurm_stop
  if [[ $rc -ne 0 ]]; then
    echo "---- job outputs ----" >&2
    tail -n 20 "$work"/jobs/*.out >&2 2>/dev/null || true
    slurm_logs >&2 || true
  fi
  rm -rf "$work"
  exit $rc
}
trap cleanup EXIT
slurm_start "$work/slurm" || fail "the Slurm daemons did not come up (logs above)"
echo "slurm: munged, slurmctld and slurmd up (pids ${slurm_pids[*]}) in ${SECONDS} s"

mkdir -p "$work"/{reference,array,jobs,summaries,cancel,cancel-ref}
# The job script: one task of the array, its shard from SLURM_ARRAY_TASK_ID/COUNT/MIN.
cat >"$work/job.sh" <<'JOB'
#!/bin/bash
exec "$LAMBERT" render --frames "$FRAMES" --size "$SIZE" --shard env --skip-existing \
  -o "$OUT/t-{frame:04}.png" --summary "$SUMMARIES/task-$SLURM_ARRAY_TASK_ID-run-${SLURM_RESTART_COUNT:-0}.json"
JOB
chmod +x "$work/job.sh"
export LAMBERT="$lambert" SUMMARIES="$work/summaries"

# ---- 1. the array against one unsharded run ----
"$lambert" render --frames 24 --size 64x36 -o "$work/reference/t-{frame:04}.png"
start=$SECONDS
FRAMES=24 SIZE=64x36 OUT="$work/array" sbatch --array=0-3 --wait --quiet \
  --output="$work/jobs/array-%a.out" "$work/job.sh" || fail "sbatch --array=0-3 --wait failed"
same_frames "$work/reference" "$work/array"
for task in 0 1 2 3; do
  s="$work/summaries/task-$task-run-0.json"
  [[ $(summary_field "$s" frames_written) == 6 ]] || fail "task $task wrote $(summary_field "$s" frames_written) frames, not 6"
done
echo "slurm: sbatch --array=0-3 --wait: 4 tasks x 6 frames, byte-identical to one unsharded run ($((SECONDS - start)) s)"

# ---- 2. scancel of one element in the middle, then its requeue ----
# 160 frames at 1280x720: 40 a task, long enough (about 0.1 s a frame) to cancel task 1 between
# its first frames and its last. Task 1's frames are 40-79.
export FRAMES=160 SIZE=1280x720 OUT="$work/cancel"
rm -f "$work"/summaries/*
job=$(sbatch --parsable --array=0-3 --output="$work/jobs/cancel-%a.out" --open-mode=append "$work/job.sh")
until [[ -f "$work/cancel/t-0042.png" ]]; do  # task 1 has written three frames
  state=$(squeue -h -j "${job}_1" -o %T 2>/dev/null || true)
  [[ -z $state || $state == PENDING || $state == RUNNING || $state == CONFIGURING ]] ||
    fail "task 1 is $state before its third frame"
  ((SECONDS - start < 240)) || fail "task 1 wrote no third frame in time"
  sleep 0.02
done
scancel "${job}_1"
until scontrol show job "${job}_1" | grep -q 'JobState=CANCELLED'; do
  scontrol show job "${job}_1" | grep -qE 'JobState=(COMPLETED|FAILED)' && fail "task 1 ended before the cancel reached it"
  ((SECONDS - start < 240)) || fail "task 1 was not cancelled in time"
  sleep 0.1
done
s1="$work/summaries/task-1-run-0.json"
until [[ -f $s1 ]]; do ((SECONDS - start < 240)) || fail "task 1 left no summary"; sleep 0.1; done
[[ $(summary_field "$s1" exit_status) == 143 ]] || fail "task 1 ended with $(summary_field "$s1" exit_status), not 143 (SIGTERM)"
written=$(summary_field "$s1" frames_written)
((written >= 3 && written < 40)) || fail "task 1 wrote $written of its 40 frames: not stopped in the middle"
task1_frames() { (cd "$work/cancel" && ls -1 t-00[4-7][0-9].png | sort); }
[[ $(task1_frames | wc -l) == "$written" ]] || fail "task 1 left $(task1_frames | wc -l) files but its summary counts $written"
(cd "$work/cancel" && ls -1a | grep -vE '^\.\.?$' | grep -vE '^t-[0-9]{4}\.png$') && fail "a file other than a whole frame was left"
before=$(cd "$work/cancel" && stat -c '%n %i %.9Y' $(task1_frames))
echo "slurm: scancel ${job}_1 after its third frame: exit 143, $written of its 40 frames written, nothing partial"

# The same element again (same SLURM_ARRAY_TASK_ID and COUNT); Slurm delays a requeued job's
# start, StartTime=now lifts that.
scontrol requeue "${job}_1"
scontrol update JobId="${job}_1" StartTime=now
until [[ $(squeue -h -j "$job" 2>/dev/null | wc -l) == 0 ]]; do
  ((SECONDS - start < 300)) || fail "the array did not finish in time"
  sleep 0.2
done
s2="$work/summaries/task-1-run-1.json"
[[ -f $s2 ]] || fail "the requeued task 1 left no summary (was it run again?)"
[[ $(summary_field "$s2" exit_status) == 0 ]] || fail "the requeued task 1 ended with $(summary_field "$s2" exit_status)"
[[ $(summary_field "$s2" frames_skipped) == "$written" ]] || fail "the requeued task skipped $(summary_field "$s2" frames_skipped), not $written"
[[ $(summary_field "$s2" frames_written) == $((40 - written)) ]] || fail "the requeued task wrote $(summary_field "$s2" frames_written), not $((40 - written))"
after=$(cd "$work/cancel" && stat -c '%n %i %.9Y' $(echo "$before" | cut -d' ' -f1))
[[ "$before" == "$after" ]] || fail "finished frames were rewritten: $(diff <(echo "$before") <(echo "$after") | head -4 | tr '\n' ' ')"
[[ $(frame_names "$work/cancel" | wc -l) == 160 ]] || fail "the set is not complete: $(frame_names "$work/cancel" | wc -l) of 160 frames"
"$lambert" render --frames 160 --size 1280x720 --frame-range 40-79 -o "$work/cancel-ref/t-{frame:04}.png"
for f in $(cd "$work/cancel-ref" && ls); do
  cmp -s "$work/cancel-ref/$f" "$work/cancel/$f" ||
    fail "task 1's $f differs from a single run of those frames ($(frame_difference "$work/cancel-ref/$f" "$work/cancel/$f"))"
done
echo "slurm: requeued ${job}_1 skipped its $written finished frames (same inode and mtime), wrote $((40 - written)); set complete, task 1's frames byte-identical"
echo "slurm: passed in ${SECONDS} s"
