#!/usr/bin/env python3
"""Mutation testing for lambert: break the code on purpose, one change at a time, and check that
a test notices.

Each mutation (tests/mutation/mutations.py) names a file, an exact piece of its text, the text to
put there instead and the tests that should fail. The runner copies the working tree (tracked and
untracked-but-not-ignored files) into a scratch tree, builds it once, runs every mutation's tests
on the unchanged tree (they must pass, or a "kill" would mean nothing), then for each mutation:
writes the change into the scratch tree, rebuilds only `lambert` and the test binaries it names,
runs them with a timeout and restores the file. The working tree itself is never written.

    python3 tests/mutation/run.py            # every mutation
    python3 tests/mutation/run.py --ci       # the bounded subset that CI runs
    python3 tests/mutation/run.py --only ambient-shader,png-filter
    python3 tests/mutation/run.py --list

Result per mutation: killed (a named test failed or timed out), survived (all passed: a test is
missing), build failed (the mutation does not compile: fix the mutation) or stale (its original
text is not in the file exactly once any more). Exit status 0 only when every mutation was killed.
The scratch tree and its build folder are kept (default build-mutation/tree and its build/, ignored
by git) so that a second run rebuilds only what changed; ccache, when installed, makes restoring a
file cheap and lets the first build reuse the objects of the usual build.
"""
import argparse
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from mutations import MUTATIONS  # noqa: E402

REPO = Path(__file__).resolve().parents[2]


def log(msg):
    print(msg, flush=True)


def tree_files(repo):
    out = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"], cwd=repo,
                         check=True, capture_output=True).stdout
    return [f for f in out.decode().split("\0") if f]


def sync_tree(repo, tree):
    """Copies the working tree into `tree`, writing only files whose bytes differ (so that the
    scratch build stays incremental), and removes files that are no longer there."""
    files = tree_files(repo)
    wanted = set(files)
    changed = 0
    for rel in files:
        src, dst = repo / rel, tree / rel
        if src.is_symlink() or not src.is_file():
            continue
        data = src.read_bytes()
        if dst.is_file() and dst.read_bytes() == data:
            continue
        dst.parent.mkdir(parents=True, exist_ok=True)
        dst.write_bytes(data)
        shutil.copymode(src, dst)
        changed += 1
    for path in tree.rglob("*"):
        rel = path.relative_to(tree).as_posix()
        if path.is_file() and rel not in wanted and not rel.startswith("build/"):
            path.unlink()
    return changed


def build_env():
    # ccache stores paths under the base folder relative to the build folder: with the scratch
    # build at tree/build, as the usual build is at build/, objects compiled for the working tree
    # are reused for the copy (those with the source path in a define are not).
    env = dict(os.environ)
    env.setdefault("CCACHE_BASEDIR", str(REPO.parent))
    return env


def configure(tree, build, env):
    if (build / "build.ninja").exists():
        return
    # The README's configuration (warnings are errors: a mutation must be a clean program).
    cmd = ["cmake", "-S", str(tree), "-B", str(build), "-G", "Ninja", "-DLAMBERT_WERROR=ON"]
    if shutil.which("ccache"):
        cmd.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
    subprocess.run(cmd, check=True, env=env, stdout=subprocess.DEVNULL)


def build(build_dir, targets, env, quiet=True):
    r = subprocess.run(["cmake", "--build", str(build_dir), "--target", *targets], env=env,
                       capture_output=quiet, text=True)
    return r.returncode == 0, (r.stdout or "")[-3000:] if quiet else ""


def run_tests(build_dir, tests, timeout, every=False):
    """Runs each `binary[:gtest_filter]` in order; returns the first one that failed (with
    `every`: all that failed, joined by ", "), or None."""
    failed = []
    for spec in tests:
        binary, _, flt = spec.partition(":")
        cmd = [str(build_dir / "tests" / binary)]
        if flt:
            cmd.append("--gtest_filter=" + flt)
        try:
            r = subprocess.run(cmd, cwd=build_dir / "tests", stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               timeout=timeout)
        except subprocess.TimeoutExpired:
            failed.append(spec + " (timeout)")
            if not every:
                break
            continue
        if r.returncode != 0:
            failed.append(spec)
            if not every:
                return spec, r.stdout.decode(errors="replace")[-2000:]
    return (", ".join(failed) if failed else None), ""


def check_mutations(mutations):
    """0 when every mutation can run: its `find` text occurs exactly once in its file and each test
    binary it names has a tests/<binary>.cpp; otherwise 1, naming each problem."""
    problems = []
    for m in mutations:
        path = REPO / m["file"]
        count = path.read_text().count(m["find"]) if path.is_file() else -1
        if count != 1:
            problems.append(f"{m['id']}: its text occurs {count} times in {m['file']}" if count >= 0
                            else f"{m['id']}: {m['file']} does not exist")
        for t in m["tests"]:
            binary = t.partition(":")[0]
            if not (REPO / "tests" / f"{binary}.cpp").is_file():
                problems.append(f"{m['id']}: no test source tests/{binary}.cpp")
    for p in problems:
        log("mutation: " + p)
    log(f"mutation: {len(mutations)} mutations checked, {len(problems)} problems")
    return 1 if problems else 0


def targets_of(m):
    return ["lambert"] + sorted({t.partition(":")[0] for t in m["tests"]})


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--ci", action="store_true", help="only the mutations marked for CI")
    ap.add_argument("--only", help="comma-separated mutation ids")
    ap.add_argument("--list", action="store_true", help="list the mutations and exit")
    ap.add_argument("--check", action="store_true",
                    help="check, without building, that every mutation's text occurs exactly once in its file "
                         "and that its tests name test sources that exist; exit 1 naming those that do not")
    ap.add_argument("--work", default=str(REPO / "build-mutation"), help="scratch folder (tree/ and build/)")
    ap.add_argument("--timeout", type=int, default=300, help="seconds per test binary")
    ap.add_argument("--markdown", help="also write the table to this file")
    ap.add_argument("--tests", help="comma-separated test specs to run instead of each mutation's own "
                    "(to find out which tests notice a mutation; use with --only and --every)")
    ap.add_argument("--every", action="store_true",
                    help="run all of a mutation's tests, not only up to the first that fails, and name each that did")
    args = ap.parse_args()

    chosen = MUTATIONS
    if args.ci:
        chosen = [m for m in chosen if m.get("ci")]
    if args.only:
        ids = args.only.split(",")
        unknown = set(ids) - {m["id"] for m in MUTATIONS}
        if unknown:
            sys.exit("unknown mutation ids: " + ", ".join(sorted(unknown)))
        chosen = [m for m in MUTATIONS if m["id"] in ids]
    if args.tests:
        chosen = [dict(m, tests=args.tests.split(",")) for m in chosen]
    ids = [m["id"] for m in MUTATIONS]
    if len(ids) != len(set(ids)):
        sys.exit("duplicate mutation ids")
    if args.check:
        return check_mutations(MUTATIONS)
    if args.list:
        for m in chosen:
            log(f"{m['id']:<24} {'ci' if m.get('ci') else '  '} {m['file']}  ->  {' '.join(m['tests'])}")
        return 0

    start = time.monotonic()
    work = Path(args.work).resolve()
    tree = work / "tree"
    build_dir = tree / "build"  # the usual layout, so that ccache's relative paths match
    tree.mkdir(parents=True, exist_ok=True)
    env = build_env()
    shared = REPO.parent / "shared"  # LAMBERT_SHARED_DIR is the source tree's ../shared
    if shared.is_dir() and not (work / "shared").exists():
        (work / "shared").symlink_to(shared)
    log(f"mutation: {len(chosen)} mutations, scratch tree {tree} ({sync_tree(REPO, tree)} files updated)")
    configure(tree, build_dir, env)

    all_targets = sorted({t for m in chosen for t in targets_of(m)})
    t0 = time.monotonic()
    ok, out = build(build_dir, all_targets, env)
    if not ok:
        log(out)
        sys.exit("mutation: the unchanged scratch tree does not build")
    log(f"mutation: baseline build of {len(all_targets)} targets in {time.monotonic() - t0:.0f} s")

    # The tests must pass on the unchanged code, or a failure under a mutation proves nothing.
    t0 = time.monotonic()
    for spec in sorted({t for m in chosen for t in m["tests"]}):
        failed, out = run_tests(build_dir, [spec], args.timeout)
        if failed:
            log(out)
            sys.exit(f"mutation: {failed} fails on the unchanged code")
    log(f"mutation: baseline tests pass ({time.monotonic() - t0:.0f} s)")

    rows = []
    for m in chosen:
        path = tree / m["file"]
        original = path.read_text()
        t0 = time.monotonic()
        count = original.count(m["find"])
        if count != 1:
            rows.append((m, f"stale ({count} matches)", "", 0.0))
            log(f"  {m['id']}: stale, its text occurs {count} times in {m['file']}")
            continue
        try:
            path.write_text(original.replace(m["find"], m["replace"]))
            ok, out = build(build_dir, targets_of(m), env)
            if not ok:
                result, by = "build failed", out.strip().splitlines()[-1] if out.strip() else ""
            else:
                failed, _ = run_tests(build_dir, m["tests"], args.timeout, args.every)
                result, by = ("killed", failed) if failed else ("SURVIVED", "")
        finally:
            path.write_text(original)
        secs = time.monotonic() - t0
        rows.append((m, result, by, secs))
        log(f"  {m['id']}: {result} {by} ({secs:.0f} s)")

    # Leave the scratch build matching the unchanged tree (the next run starts from it).
    build(build_dir, all_targets, env)

    lines = ["| mutation | file | change | result | killed by | s |", "|---|---|---|---|---|---|"]
    for m, result, by, secs in rows:
        lines.append(f"| `{m['id']}` | `{m['file']}` | {m['what']} | {result} | {f'`{by}`' if by else ''} | {secs:.0f} |")
    killed = sum(1 for r in rows if r[1] == "killed")
    lines.append("")
    lines.append(f"{killed} of {len(rows)} killed in {time.monotonic() - start:.0f} s")
    table = "\n".join(lines)
    log("\n" + table)
    if args.markdown:
        Path(args.markdown).write_text(table + "\n")
    if any(r[1] == "SURVIVED" for r in rows):
        return 1
    return 0 if killed == len(rows) else 2


if __name__ == "__main__":
    sys.exit(main())
