"""Long clips of every kind: do they keep varying, and stay in poses the data has?

For each kind (and any motion), one clip of SECONDS (default 120; the limit is 600) from genmm:

* synthesis time;
* takes used (how many different training takes the patches come from) and the longest verbatim run;
* **freezing**: the longest stretch (s) whose mean joint speed stays under 0.1 m/s, against the same
  figure for the kind's real takes (standing still is real motion too);
* **drift**: for every 4-s window of the clip, the distance to the nearest 4-s window of the bank's
  training motion (root-relative poses, the novelty index of the near-copy guard), as the median and
  the max over the clip, next to the same distance for real held-out windows (their 95th percentile:
  how far real new motion sits from the bank).

    python benchmarks/long_clips.py --seconds 120
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np

FREEZE_MPS = 0.1


def longest_still(positions: np.ndarray, fps: float) -> float:
    speed = np.linalg.norm(np.diff(positions, axis=0), axis=-1).mean(axis=1) * fps
    still = speed < FREEZE_MPS
    best = run = 0
    for s in still:
        run = run + 1 if s else 0
        best = max(best, run)
    return best / fps


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seconds", type=float, default=120.0)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--data", default="data/cmu30.npz", help="prepared dataset (held-out windows for the drift reference)")
    args = ap.parse_args()

    from motiongen.mocap.kinds import kinds_of
    from motiongen.models import load

    gen = load("genmm")
    index = gen.novelty_index()
    tags = gen.meta["trial_tags"]
    bank = gen.bank_positions()
    ref = None
    if os.path.exists(args.data):
        from motiongen.eval.evaluate import real_windows

        from motiongen.represent.dataset import Dataset

        held = real_windows(Dataset(args.data), 2, hop=30)
        ref = float(np.percentile(index.nearest(held, np.inf), 95))
    print(f"machine: {os.cpu_count()} CPUs; {args.seconds:g}-s clips; real held-out windows' distance to the bank, "
          f"95th percentile: {ref if ref is None else round(ref, 2)} m")
    print(f"{'kind':8s} {'synth s':>8s} {'takes':>6s} {'verbatim s':>10s} {'still s (real)':>15s} {'drift median/max m':>19s}")
    for kind in (None, "walk", "run", "jump", "dance", "boxing"):
        t0 = time.perf_counter()
        b = gen.sample(1, args.seconds, args.seed, kinds=[kind] if kind else None)
        wall = time.perf_counter() - t0
        P = b.positions[0]
        takes = len(b.meta["sources"][0])
        verbatim = b.meta["longest_source_run"][0] * args.seconds
        W = int(4 * gen.fps)
        windows = np.stack([P[s:s + W] for s in range(0, len(P) - W + 1, W // 2)])
        d = index.nearest(windows, np.inf)
        real_still = max(longest_still(p, gen.fps) for p, t in zip(bank, tags) if (kind is None or kind in kinds_of(t)) and len(p) > 2)
        print(f"{kind or 'any':8s} {wall:8.1f} {takes:6d} {verbatim:10.2f} {longest_still(P, gen.fps):6.1f} ({real_still:5.1f})"
              f" {np.median(d):9.2f} / {d.max():.2f}")


if __name__ == "__main__":
    main()
