# A single-node Slurm cluster for the farm tests, from Debian's slurm-wlm and munge, in a private
# folder: its own munge key and socket, slurm.conf, state, spool, logs and free TCP ports, so it
# touches nothing of the machine's own configuration and can run beside another one.
#
#   source tests/farm/slurm_cluster.sh
#   slurm_start DIR     writes the configuration, starts munged, slurmctld and slurmd (each by pid,
#                       in the foreground of a background job) and waits until the node is idle;
#                       on failure prints the daemons' logs and returns 1
#   slurm_stop          stops every daemon slurm_start started, by pid (call it from an EXIT trap)
# After slurm_start, SLURM_CONF points at the configuration, so sbatch, squeue, scancel and
# scontrol talk to this cluster. Needs root: slurmd runs jobs as their submitter.

slurm_pids=()

slurm_free_port() {
  python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

slurm_logs() {
  local f
  for f in "$slurm_dir"/munged.log "$slurm_dir"/*.stderr "$slurm_dir"/slurmctld.log "$slurm_dir"/slurmd.log; do
    [[ -f $f ]] || continue
    echo "---- $f (last 60 lines) ----"
    tail -n 60 "$f"
  done
}

# Waits up to $2 seconds for command $1 to succeed; fails at once when a daemon has died.
slurm_wait_for() {
  local what=$1 seconds=$2 pid
  local until=$((SECONDS + seconds))
  while ! eval "$what" >/dev/null 2>&1; do
    for pid in "${slurm_pids[@]}"; do
      if ! kill -0 "$pid" 2>/dev/null; then
        echo "slurm: a daemon (pid $pid) exited while waiting for: $what" >&2
        return 1
      fi
    done
    if ((SECONDS >= until)); then
      echo "slurm: timed out after ${seconds} s waiting for: $what" >&2
      return 1
    fi
    sleep 0.2
  done
}

slurm_start() {
  slurm_dir=$1
  mkdir -p "$slurm_dir"/{state,spool,munge}
  chmod 700 "$slurm_dir"/munge
  local node cpus ctld_port d_port
  node=$(hostname -s)
  cpus=$(nproc)
  ctld_port=$(slurm_free_port)
  d_port=$(slurm_free_port)
  while [[ $d_port == "$ctld_port" ]]; do d_port=$(slurm_free_port); done

  # munge: a fresh key (mungekey writes 1024 random bytes, mode 0600) and a private socket.
  mungekey --create --keyfile="$slurm_dir/munge/munge.key" || return 1
  local socket="$slurm_dir/munge/munge.socket"
  munged --foreground --force --socket="$socket" --key-file="$slurm_dir/munge/munge.key" \
    --pid-file="$slurm_dir/munge/munged.pid" --seed-file="$slurm_dir/munge/munged.seed" \
    --log-file="$slurm_dir/munged.log" >"$slurm_dir/munged.stderr" 2>&1 &
  slurm_pids+=($!)
  if ! slurm_wait_for "munge --socket='$socket' --no-input | unmunge --socket='$socket'" 20; then
    slurm_logs >&2
    return 1
  fi

    # The smallest configuration for one node: no accounting, no cgroups (a container may have
  # none to give), one CPU per task (cons_tres, CR_CPU), the node given back to service at once,
  # pending tasks scheduled within a second, and finished jobs' records kept for 5 minutes (the
  # requeue of a cancelled task needs its record; Slurm's minimum, 2 s, would lose it; sbatch --wait
  # then polls after 2 s and every 8 s).
  cat >"$slurm_dir/slurm.conf" <<CONF
ClusterName=lambert-test
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$d_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$slurm_dir/state
SlurmdSpoolDir=$slurm_dir/spool
SlurmctldPidFile=$slurm_dir/slurmctld.pid
SlurmdPidFile=$slurm_dir/slurmd.pid
SlurmctldLogFile=$slurm_dir/slurmctld.log
SlurmdLogFile=$slurm_dir/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SchedulerType=sched/builtin
SchedulerParameters=batch_sched_delay=0,sched_interval=1
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
JobRequeue=1
KillWait=5
MinJobAge=300
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF="$slurm_dir/slurm.conf"

  slurmctld -D -i -f "$SLURM_CONF" >"$slurm_dir/slurmctld.stderr" 2>&1 &
  slurm_pids+=($!)
  if ! slurm_wait_for "scontrol ping | grep -q UP" 30; then
    slurm_logs >&2
    return 1
  fi
  slurmd -D -f "$SLURM_CONF" -N "$node" >"$slurm_dir/slurmd.stderr" 2>&1 &
  slurm_pids+=($!)
  if ! slurm_wait_for "sinfo -h -N -o %T | grep -qx idle" 60; then
    echo "slurm: node state: $(sinfo -h -N -o '%T %E' 2>&1)" >&2
    slurm_logs >&2
    return 1
  fi
}

slurm_stop() {
  local pid i
  # Jobs first, so that no slurmstepd or task outlives the daemons (a test that fails in the middle
  # of an array leaves tasks running). Every job of this private cluster is the test's own.
  if ((${#slurm_pids[@]} >= 2)) && kill -0 "${slurm_pids[1]}" 2>/dev/null; then
    scancel --quiet --user="$(id -un)" 2>/dev/null || true
    for _ in $(seq 100); do [[ -z $(squeue -h 2>/dev/null) ]] && break; sleep 0.1; done
  fi
  # Newest first: slurmd, slurmctld, munged.
  for ((i = ${#slurm_pids[@]} - 1; i >= 0; i--)); do
    pid=${slurm_pids[i]}
    kill -TERM "$pid" 2>/dev/null || continue
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  done
  slurm_pids=()
}
