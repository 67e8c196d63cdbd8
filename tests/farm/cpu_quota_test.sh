#!/usr/bin/env bash
# lavapipe's thread count follows a cgroup CPU quota: in a cgroup limited to one CPU (cgroup v2
# cpu.max, or v1 cpu.cfs_quota_us where the cpu controller is on v1), lambert gives lavapipe one
# rasterizer thread; with LP_NUM_THREADS=2 set by the user the process has two, and outside the
# cgroup one per CPU of the machine. Counted from /proc/PID/task while the frames render.
# Needs root and a writable cgroup file system (CI's fresh machine; this container's v1 cpu).
#   bash tests/farm/cpu_quota_test.sh /path/to/lambert
set -euo pipefail
lambert=$(readlink -f "$1")
here=$(cd "$(dirname "$0")" && pwd)
source "$here/common.sh"
[[ $(id -u) -eq 0 ]] || fail "the CPU quota test creates a cgroup and needs root (CI runs as root)"
work=$(mktemp -d "${TMPDIR:-/tmp}/lambert-farm-quota.XXXXXX")
cg=""
cleanup() {
  local rc=$?
  [[ -n $cg && -d $cg ]] && rmdir "$cg" 2>/dev/null || true
  rm -rf "$work"
  exit $rc
}
trap cleanup EXIT

# A cgroup with a quota of one CPU: v2 where the cpu controller is there, else v1's cpu hierarchy.
# mountinfo: the mount point is field 5; after the "-" come the type, the source, the options.
mounts() { awk '{ for (i = 7; $i != "-"; i++); print $(i + 1), $(i + 3), $5 }' /proc/self/mountinfo; }
v2=$(mounts | awk '$1 == "cgroup2" { print $3; exit }')
v1=$(mounts | awk '$1 == "cgroup" && $2 ~ /(^|,)cpu(,|$)/ { print $3; exit }')
if [[ -n $v2 ]] && grep -qw cpu "$v2/cgroup.controllers" 2>/dev/null; then
  grep -qw cpu "$v2/cgroup.subtree_control" || echo +cpu >"$v2/cgroup.subtree_control" ||
    fail "cannot enable the cpu controller in $v2/cgroup.subtree_control"
  cg="$v2/lambert-quota-test-$$"
  mkdir "$cg" || fail "cannot create the cgroup $cg"
  echo "100000 100000" >"$cg/cpu.max" || fail "cannot write $cg/cpu.max"
elif [[ -n $v1 ]]; then
  cg="$v1/lambert-quota-test-$$"
  mkdir "$cg" || fail "cannot create the cgroup $cg"
  echo 100000 >"$cg/cpu.cfs_period_us" && echo 100000 >"$cg/cpu.cfs_quota_us" || fail "cannot write the quota in $cg"
else
  fail "no cgroup file system with the cpu controller (cgroup v2 or v1) is mounted"
fi

# Runs lambert (in the cgroup when $1 is "in") and prints how many llvmpipe threads it has once
# its first frame is written.
threads_of() {
  local where=$1 dir="$work/$2"
  shift 2
  mkdir -p "$dir"
  if [[ $where == in ]]; then
    env "$@" bash -c 'echo $$ >"$0/cgroup.procs" && exec "$1" render --frames 400 --size 640x360 -o "$2/f-{frame:04}.png"' \
      "$cg" "$lambert" "$dir" 2>"$dir.log" &
  else
    env "$@" "$lambert" render --frames 400 --size 640x360 -o "$dir/f-{frame:04}.png" 2>"$dir.log" &
  fi
  local pid=$! start=$SECONDS
  until [[ -f "$dir/f-0001.png" ]]; do
    kill -0 "$pid" 2>/dev/null || fail "lambert ended before its second frame: $(cat "$dir.log")"
    ((SECONDS - start < 120)) || fail "no frame in 120 s"
    sleep 0.01
  done
  grep -l '^llvmpipe-' /proc/"$pid"/task/*/comm 2>/dev/null | wc -l
  kill -TERM "$pid"
  wait "$pid" || true
}

cpus=$(nproc)
n=$(threads_of in quota -u LP_NUM_THREADS)
[[ $n == 1 ]] || fail "in a cgroup of one CPU ($cg) lavapipe ran $n rasterizer threads, not 1"
n=$(threads_of in quota-user LP_NUM_THREADS=2)
[[ $n == 2 ]] || fail "with LP_NUM_THREADS=2 set by the user lavapipe ran $n threads, not 2"
n=$(threads_of out free -u LP_NUM_THREADS)
expected=$cpus
[[ $n == "$expected" ]] || fail "outside the cgroup lavapipe ran $n threads, not $expected for $cpus CPUs"
echo "cpu quota: 1 CPU in $cg: 1 lavapipe thread; LP_NUM_THREADS=2: 2; no quota: $expected ($cpus CPUs)"
