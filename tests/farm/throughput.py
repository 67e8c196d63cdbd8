#!/usr/bin/env python3
"""The farm measurements of docs/farm.md (a benchmark, not a test: nothing is asserted).

    python3 tests/farm/throughput.py build/lambert [--rounds 3] [--frames 120] [--size 1920x1080]

Rounds are interleaved (one process, 2 shards, the Slurm array of 4, then again), so the
machine's noise falls on every configuration alike; each row gives the median and the range.
Every task writes --summary; CPU seconds are the sum of the tasks' cpu_seconds (all threads),
start-up is a task's startup_seconds (from its start to its first frame: scene, instance, device,
pipelines). The Slurm array runs on a private single-node Slurm (tests/farm/slurm_cluster.sh).
Then the CPU budget: the same capture under `taskset -c 0` and in a cgroup with a one-CPU quota,
with lambert's LP_NUM_THREADS against LP_NUM_THREADS=2 (what lavapipe picks when it cannot see
the limit). Needs root for Slurm and the cgroup.
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent


def summaries(folder):
    return [json.loads(p.read_text()) for p in sorted(Path(folder).glob("*.json"))]


def capture_args(a, out):
    return ["render", "--frames", str(a.frames), "--size", a.size, "-o", str(out / "t-{frame:04}.png")]


def tasks(lambert, a, work, shards, env_extra=None, prefix=()):
    """Runs `shards` concurrent processes (1: unsharded); returns wall seconds and summaries."""
    out, sums = work / "frames", work / "summaries"
    for d in (out, sums):
        shutil.rmtree(d, ignore_errors=True)
        d.mkdir(parents=True)
    env = dict(os.environ, **(env_extra or {}))
    start = time.monotonic()
    procs = []
    for i in range(shards):
        args = capture_args(a, out) + ["--summary", str(sums / f"task-{i}.json")]
        if shards > 1:
            args += ["--shard", f"{i}/{shards}"]
        procs.append(subprocess.Popen(list(prefix) + [lambert] + args, env=env))
    for p in procs:
        if p.wait() != 0:
            sys.exit(f"a task failed with {p.returncode}")
    return time.monotonic() - start, summaries(sums)


JOB = """#!/bin/bash
exec "$LAMBERT" render --frames "$FRAMES" --size "$SIZE" --shard env --skip-existing \\
  -o "$OUT/t-{frame:04}.png" --summary "$SUMMARIES/task-$SLURM_ARRAY_TASK_ID.json"
"""


def slurm_array(lambert, a, work, count):
    out, sums = work / "frames", work / "summaries"
    for d in (out, sums):
        shutil.rmtree(d, ignore_errors=True)
        d.mkdir(parents=True)
    job = work / "job.sh"
    job.write_text(JOB)
    job.chmod(0o755)
    env = dict(os.environ, LAMBERT=lambert, FRAMES=str(a.frames), SIZE=a.size, OUT=str(out), SUMMARIES=str(sums))
    submitted = time.time()
    start = time.monotonic()
    subprocess.run(["sbatch", f"--array=0-{count - 1}", "--wait", "--quiet", "--output=/dev/null", str(job)],
                   env=env, check=True)
    wall_wait = time.monotonic() - start
    s = summaries(sums)
    first_start = min(x["started_unix"] for x in s)
    last_end = max(x["finished_unix"] for x in s)
    return wall_wait, s, last_end - submitted, first_start - submitted


def rng(values, fmt="{:.2f}"):
    return f"{fmt.format(statistics.median(values))} ({fmt.format(min(values))}-{fmt.format(max(values))})"


def table(rows, frames):
    print("| configuration | wall s | frames/s | CPU s (all tasks) | start-up s a task | note |")
    print("|---|---|---|---|---|---|")
    for name, r in rows.items():
        fps = [frames / w for w in r["wall"]]
        print(f"| {name} | {rng(r['wall'])} | {rng(fps)} | {rng(r['cpu'])} | {rng(r['startup'], '{:.3f}')} | {r.get('note', '')} |")


def cgroup_with_one_cpu():
    """A v1 or v2 cgroup limited to one CPU, as tests/farm/cpu_quota_test.sh makes it; or None."""
    mounts = []
    for line in Path("/proc/self/mountinfo").read_text().splitlines():
        head, _, tail = line.partition(" - ")
        t = tail.split()
        mounts.append((t[0], t[2], head.split()[4]))
    for kind, opts, point in mounts:
        if kind == "cgroup2" and "cpu" in Path(point, "cgroup.controllers").read_text().split():
            cg = Path(point, f"lambert-throughput-{os.getpid()}")
            cg.mkdir()
            (cg / "cpu.max").write_text("100000 100000\n")
            return cg
    for kind, opts, point in mounts:
        if kind == "cgroup" and "cpu" in opts.split(","):
            cg = Path(point, f"lambert-throughput-{os.getpid()}")
            cg.mkdir()
            (cg / "cpu.cfs_quota_us").write_text("100000\n")
            return cg
    return None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("lambert")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--frames", type=int, default=120)
    ap.add_argument("--size", default="1920x1080")
    ap.add_argument("--budget-frames", type=int, default=48, help="frames of the CPU-budget rows")
    ap.add_argument("--no-slurm", action="store_true")
    ap.add_argument("--budget-only", action="store_true", help="only the CPU-budget rows")
    a = ap.parse_args()
    lambert = str(Path(a.lambert).resolve())
    work = Path(tempfile.mkdtemp(prefix="lambert-throughput-"))
    slurm = None
    try:
        if not a.no_slurm and not a.budget_only:
            slurm = subprocess.Popen(["bash", "-c", f'source "{HERE}/slurm_cluster.sh"; trap slurm_stop EXIT; '
                                      f'slurm_start "{work}/slurm" || exit 1; echo "$SLURM_CONF"; read -r _'],
                                     stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
            conf = slurm.stdout.readline().strip()
            if not conf:
                sys.exit("Slurm did not start")
            os.environ["SLURM_CONF"] = conf
        rows = {}
        def add(name, wall, s, note=""):
            add_to(rows, name, wall, s, note)
        latency, since_submit = [], []
        for rnd in range(0 if a.budget_only else a.rounds):
            wall, s = tasks(lambert, a, work, 1)
            add("one process", wall, s)
            wall, s = tasks(lambert, a, work, 2)
            add("2 shards (2 processes at once)", wall, s)
            if slurm:
                wall, s, span, lat = slurm_array(lambert, a, work, 4)
                add("Slurm array of 4 (sbatch --wait)", wall, s, "includes sbatch's 2 s polling")
                rows["Slurm array of 4 (sbatch --wait)"].setdefault("span", []).append(span)
                latency.append(lat)
                since_submit.append(span)
            print(f"round {rnd + 1} done", file=sys.stderr)
        if not a.budget_only:
            report_throughput(rows, a, work, lambert, latency, since_submit)
        # ---- CPU budget ----
        b = argparse.Namespace(**vars(a))
        b.frames = a.budget_frames
        print(f"\nCPU budget, {b.frames} frames at {b.size}, {a.rounds} rounds:\n")
        brows = {}
        cg = cgroup_with_one_cpu()
        for _ in range(a.rounds):
            for name, env, prefix in [
                ("2 CPUs, lambert's LP_NUM_THREADS (2)", {}, ()),
                ("taskset -c 0, lambert's LP_NUM_THREADS (1)", {}, ("taskset", "-c", "0")),
                ("taskset -c 0, LP_NUM_THREADS=0 (lavapipe's own choice)", {"LP_NUM_THREADS": "0"}, ("taskset", "-c", "0")),
                ("taskset -c 0, LP_NUM_THREADS=2", {"LP_NUM_THREADS": "2"}, ("taskset", "-c", "0")),
            ]:
                os.environ.pop("LP_NUM_THREADS", None)
                add_to(brows, name, *tasks(lambert, b, work, 1, env, prefix))
            if cg:
                for name, env in [("cgroup quota 1 CPU, lambert's LP_NUM_THREADS (1)", {}),
                                  ("cgroup quota 1 CPU, LP_NUM_THREADS=2 (lavapipe's own choice)", {"LP_NUM_THREADS": "2"})]:
                    add_to(brows, name, *tasks_in_cgroup(lambert, b, work, cg, env))
        table(brows, b.frames)
        if cg:
            cg.rmdir()
    finally:
        if slurm:
            slurm.stdin.close()
            slurm.wait()
        shutil.rmtree(work, ignore_errors=True)


def add_to(rows, name, wall, s, note=""):
    r = rows.setdefault(name, {"wall": [], "cpu": [], "startup": [], "note": note})
    r["wall"].append(wall)
    r["cpu"].append(sum(x["cpu_seconds"] for x in s))
    r["startup"].extend(x["startup_seconds"] for x in s)


def report_throughput(rows, a, work, lambert, latency, since_submit):
    print(f"\n{a.frames} frames at {a.size}, {a.rounds} rounds, {os.cpu_count()} CPUs\n")
    table(rows, a.frames)
    if latency:
        print(f"\nSlurm: submission to the first task's start {rng(latency)} s; submission to the last task's end "
              f"{rng(since_submit)} s ({rng([a.frames / x for x in since_submit])} frames/s)")
    sizes = [p.stat().st_size for p in (work / "frames").glob("*.png")]
    print(f"PNG size: median {statistics.median(sizes) / 1024:.0f} KiB")
    # An empty task: every frame exists, so no device is opened (the floor of a task).
    empty = []
    for _ in range(5):
        t = time.monotonic()
        subprocess.run([lambert] + capture_args(a, work / "frames") + ["--skip-existing"], check=True)
        empty.append(time.monotonic() - t)
    print(f"empty task (all frames exist, no device): {rng(empty, '{:.3f}')} s")



def tasks_in_cgroup(lambert, a, work, cg, env_extra):
    out, sums = work / "frames", work / "summaries"
    for d in (out, sums):
        shutil.rmtree(d, ignore_errors=True)
        d.mkdir(parents=True)
    env = dict(os.environ, **env_extra)
    if "LP_NUM_THREADS" not in env_extra:
        env.pop("LP_NUM_THREADS", None)
    args = capture_args(a, out) + ["--summary", str(sums / "task-0.json")]
    start = time.monotonic()
    subprocess.run(["bash", "-c", 'echo $$ > "$0/cgroup.procs" && exec "$@"', str(cg), lambert] + args, env=env, check=True)
    return time.monotonic() - start, summaries(sums)


if __name__ == "__main__":
    main()
