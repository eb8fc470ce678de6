"""End-to-end export throughput: sample -> IK -> write, for glb and usd at 4-second clips.

Prints, for each format and --workers 1 / 2:
* clips/s with the process start included (`motiongen export ...` run as a subprocess, timed whole);
* steady-state clips/s (the same command with twice the clips, from its files' times after the first
  chunk: ``benchmarks/_common.py:steady_rate``; the difference of the two wall times was tried and is
  too noisy with 2 workers, where it can come out negative);
* peak RSS (of the whole process tree) for a large batch (default 2,000 clips), to show memory stays
  bounded by the chunk size.

Run: .venv/bin/python benchmarks/export_e2e.py [--model vrnn] [--count 200] [--big 2000]
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks._common import ROOT, machine, steady_rate  # noqa: E402
from motiongen.schemas.job import FORMAT_EXTENSIONS  # noqa: E402


def run(args: list[str]) -> tuple[float, float]:
    """Run `motiongen export ARGS` in a subprocess; return (wall seconds, peak RSS of children, MiB)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    t0 = time.perf_counter()
    res = subprocess.run([sys.executable, "-m", "motiongen.cli", "export", "--quiet", *args], cwd=ROOT,
                         capture_output=True, text=True, env=dict(os.environ, PYTHONPATH=str(ROOT)))
    wall = time.perf_counter() - t0
    if res.returncode != 0:
        raise SystemExit(f"motiongen export failed: {res.stderr[-2000:]}")
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    return wall, max(peak, before) / 1024


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--model", default="default")
    ap.add_argument("--count", type=int, default=200, help="clips in the base run (steady state uses 2x)")
    ap.add_argument("--big", type=int, default=2000, help="clips of the memory run (0 to skip)")
    ap.add_argument("--formats", default="glb,usd")
    args = ap.parse_args()
    print(f"machine: {machine()}; model {args.model}; 4-s clips at 30 fps (120 frames), 23 joints, body mesh, foot cleanup on")
    tmp = Path(tempfile.mkdtemp(prefix="motiongen-bench-"))
    try:
        print(f"{'format':6s} {'workers':>7s} {'clips':>6s} {'wall s':>8s} {'clips/s (with start)':>21s} {'steady clips/s':>15s} {'per core':>9s}")
        for fmt in args.formats.split(","):
            for workers in (1, 2):
                common = ["--format", fmt, "--model", args.model, "--seconds", "4", "--workers", str(workers)]
                w1, _ = run(common + ["--count", str(args.count), "--out", str(tmp / f"{fmt}{workers}a")])
                run(common + ["--count", str(2 * args.count), "--out", str(tmp / f"{fmt}{workers}b")])
                steady = steady_rate(tmp / f"{fmt}{workers}b", f"*{FORMAT_EXTENSIONS[fmt]}")
                print(f"{fmt:6s} {workers:7d} {args.count:6d} {w1:8.2f} {args.count / w1:21.1f} {steady:15.1f} {steady / workers:9.1f}")
                shutil.rmtree(tmp / f"{fmt}{workers}a")
                shutil.rmtree(tmp / f"{fmt}{workers}b")
        if args.big:
            wall, peak = run(["--format", "glb", "--model", args.model, "--seconds", "4", "--count", str(args.big), "--out", str(tmp / "big")])
            print(f"memory: {args.big} glb clips in {wall:.1f} s, peak RSS {peak:.0f} MiB (one process, chunks of 16 clips)")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
