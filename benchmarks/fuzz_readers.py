"""Long fuzz run of the ASF, AMC and BVH readers (issue: hardening); prints the totals.

Every mutated input must parse to a valid Motion or raise MotionFormatError with a file (and line
where one applies); anything else is counted and listed as a crash. Also checks that a BVH header
declaring 10^9 frames neither allocates for them nor hangs.

Run: .venv/bin/python benchmarks/fuzz_readers.py [--iterations 3400] [--seed 0]
"""

from __future__ import annotations

import argparse
import resource
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks._common import ROOT, machine  # noqa: E402
from motiongen.errors import MotionFormatError  # noqa: E402
from motiongen.mocap.bvh import read_bvh  # noqa: E402
from benchmarks.baselines.fuzz import fuzz, seed_files  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--iterations", type=int, default=3400, help="mutations per reader")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    seeds, asf = seed_files(ROOT / "tests" / "data" / "cmu")
    print(f"machine: {machine()}")
    t0 = time.perf_counter()
    totals = fuzz(seeds, asf, args.iterations, seed=args.seed)
    dt = time.perf_counter() - t0
    n = sum(totals.tried.values())
    print(f"{n} inputs in {dt:.1f} s: {totals.merge_line()}")
    for c in totals.crashes[:20]:
        print("  CRASH", c)
    # Enormous declared frame count on a small file: must be rejected fast, without allocating.
    text = seeds["bvh"].replace(b"Frames: 61", b"Frames: 1000000000")
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    t0 = time.perf_counter()
    try:
        read_bvh("huge.bvh", data=text)
        outcome = "parsed (unexpected)"
    except MotionFormatError as e:
        outcome = f"MotionFormatError: {e}"
    grew = (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before) / 1024
    print(f"Frames: 10^9 header: {outcome[:120]} in {time.perf_counter() - t0:.3f} s, peak RSS grew {grew:.1f} MiB")
    return 1 if totals.crashes else 0


if __name__ == "__main__":
    sys.exit(main())
