#!/usr/bin/env python3
"""The tradeoff example's uniform-tile table, old loop against new, side by side.

Issue 12 item 1 asks for "no regression beyond noise in the tradeoff table". This builds
`examples/tradeoff.rs` at an old commit (default 41faab3, the batch loop before issues 11-12)
and in this tree, runs the two binaries alternately (old, new, old, new, ...) with
`--batch-only --no-stream` (21 interleaved rounds inside each run, against the same C peer;
`--quick`, 7 rounds, with --quick), and prints one Markdown table: per case, the median ns/sample of each binary over
the runs with its min-max, the median of the per-pair ratios new/old (pair k = the k-th old
run and the k-th new run, a minute apart at most), and each binary's speed-up over the C peer
(measured inside each run, so it cancels most of the machine's load), and the ratio of
the two binaries' fastest runs. On a loaded machine the fastest run is the one to read: a
timing window that the scheduler interrupts gains a whole time slice (several ms, so the
cheap cases jump from ≈ 1 to ≈ 6 ns per sample), which only ever adds time.

    python3 benches/tradeoff_old_new.py                    # builds both, 7 pairs
    python3 benches/tradeoff_old_new.py --pairs 7 --old-bin /path/to/old/tradeoff

The old tree is exported with `git archive <commit>` into target/old-tradeoff/src and built
there with `cargo build --release --example tradeoff` into target/old-tradeoff/target (the
first build compiles every dependency: a few minutes). Every run writes its CSVs into a
scratch directory, not into docs/img. Cases are matched by name; rows only one binary has
are listed with a dash for the other.
"""

import argparse
import os
import pathlib
import re
import statistics
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent


def build_old(commit: str) -> pathlib.Path:
    base = ROOT / "target" / "old-tradeoff"
    src = base / "src"
    stamp = base / "commit"
    if not (stamp.exists() and stamp.read_text().strip() == commit):
        subprocess.run(["rm", "-rf", str(src)], check=True)
        src.mkdir(parents=True)
        archive = subprocess.run(["git", "-C", str(ROOT), "archive", commit], check=True, capture_output=True).stdout
        subprocess.run(["tar", "-x", "-C", str(src)], input=archive, check=True)
        # git archive stamps files with the commit's time, which may be older than an earlier
        # build in the same target dir: stamp them now so cargo rebuilds the crate.
        for f in src.rglob("*"):
            os.utime(f)
        stamp.write_text(commit + "\n")
    env = dict(os.environ, CARGO_TARGET_DIR=str(base / "target"))
    subprocess.run(["cargo", "build", "--release", "--example", "tradeoff"], cwd=src, env=env, check=True)
    return base / "target" / "release" / "examples" / "tradeoff"


def build_new() -> pathlib.Path:
    subprocess.run(["cargo", "build", "--release", "--example", "tradeoff"], cwd=ROOT, check=True)
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    return target / "release" / "examples" / "tradeoff"


ROW = re.compile(r"^\| (.+?) \| ([0-9.]+) \| ([0-9.naN]+) \| ([0-9.naN]+) \|")


def run(binary: pathlib.Path, extra: list, scratch: pathlib.Path) -> dict:
    """One run of `binary`: {case: (ns, × C peer)} from its "tile" table."""
    env = dict(os.environ, CARGO_TARGET_DIR=str(scratch))
    out = subprocess.run(
        [str(binary), "--batch-only", "--no-stream", *extra],
        cwd=scratch,
        env=env,
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    rows, in_tile = {}, False
    for line in out.splitlines():
        if line.startswith("tile:"):
            in_tile = True
        elif in_tile and not line.startswith("|"):
            if rows:
                break
        elif in_tile:
            m = ROW.match(line)
            if m:
                rows[m.group(1)] = (float(m.group(2)), float(m.group(4)))
    if not rows:
        sys.exit(f"no tile table in the output of {binary}:\n{out}")
    return rows


def spread(v: list) -> str:
    return f"{statistics.median(v):.3f} ({min(v):.3f}–{max(v):.3f})"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--old", default="41faab3", help="old commit (default 41faab3)")
    ap.add_argument("--old-bin", help="an already built old tradeoff binary (skips the old build)")
    ap.add_argument("--new-bin", help="an already built new tradeoff binary (skips the new build)")
    ap.add_argument("--pairs", type=int, default=7, help="old/new run pairs (default 7)")
    ap.add_argument("--quick", action="store_true", help="7 rounds per run instead of 21")
    args = ap.parse_args()
    old = pathlib.Path(args.old_bin).resolve() if args.old_bin else build_old(args.old)
    new = pathlib.Path(args.new_bin).resolve() if args.new_bin else build_new()
    cpu = next(
        (l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "unknown CPU"
    )
    flags = open("/proc/cpuinfo").read()
    isa = "AVX-512" if " avx512f" in flags else "AVX2" if " avx2" in flags else "SSE2"
    head = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"], capture_output=True, text=True)
    loads = []
    results = {"old": [], "new": []}
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(args.pairs):
            for which, binary, extra in [("old", old, []), ("new", new, ["--no-local"])]:
                scratch = pathlib.Path(tmp) / which
                scratch.mkdir(exist_ok=True)
                loads.append(os.getloadavg()[0])
                results[which].append(run(binary, extra + (["--quick"] if args.quick else []), scratch))
            print(f"pair {k + 1}/{args.pairs} done", file=sys.stderr)
    cases = list(results["old"][0])
    cases += [c for c in results["new"][0] if c not in cases]
    print(
        f"{cpu} ({isa}), {args.pairs} alternating pairs of `tradeoff{' --quick' if args.quick else ''} "
        f"--batch-only --no-stream` ({7 if args.quick else 21} interleaved rounds each); old = {args.old}, new = {head.stdout.strip()} (+ working tree); "
        f"load average {min(loads):.1f}–{max(loads):.1f}\n"
    )
    print(
        "| case | old ns/sample, median (min–max) | new ns/sample | new / old, median of pairs (min–max) "
        "| new / old, fastest runs | × C peer, old | × C peer, new |\n|---|---:|---:|---:|---:|---:|---:|"
    )
    for c in cases:
        o = [r[c] for r in results["old"] if c in r]
        n = [r[c] for r in results["new"] if c in r]
        if o and n:
            ratios = [b[0] / a[0] for a, b in zip(o, n)]
            ratio = f"{statistics.median(ratios):.2f} ({min(ratios):.2f}–{max(ratios):.2f})"
            fastest = f"{min(x[0] for x in n) / min(x[0] for x in o):.2f}"
        else:
            ratio, fastest = "—", "—"
        cell = lambda v, i: spread([x[i] for x in v]) if v else "—"
        peer = lambda v: f"{statistics.median([x[1] for x in v]):.2f}" if v else "—"
        print(f"| {c} | {cell(o, 0)} | {cell(n, 0)} | {ratio} | {fastest} | {peer(o)} | {peer(n)} |")


if __name__ == "__main__":
    main()
