"""Long clips of every kind: do they keep varying, and stay in poses the data has?

For each kind (and any motion), one clip of SECONDS (default 120; the limit is 600) from genmm:

* synthesis time;
* takes used (how many different training takes the patches come from) and the longest verbatim run;
* **freezing**: the longest stretch (s) whose mean joint speed stays under 0.1 m/s, against the same
  figure for the kind's real takes (standing still is real motion too);
* **drift**: for every frame, the distance of its pose (the 58-D frame's root-relative, heading-aligned
  joint positions; RMS over the joints, m) to the nearest pose of the bank, as the median and the 99th
  percentile over the clip, next to the same for the real held-out test frames (a pose the data lacks
  sits farther from the bank than real new motion does).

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

    import torch

    from motiongen.eval import metrics as M
    from motiongen.mocap.kinds import kinds_of
    from motiongen.models import load

    gen = load("genmm")
    tags = gen.meta["trial_tags"]
    bank = gen.bank_positions()
    bank_poses = torch.from_numpy(np.concatenate([M.local_poses(p[None], gen.fps)[0] for p in bank]).astype(np.float32))

    def drift(positions: np.ndarray) -> np.ndarray:
        """(T,) RMS joint distance (m) of each frame's pose to the nearest bank pose."""
        q = torch.from_numpy(M.local_poses(positions[None], gen.fps)[0].astype(np.float32))
        d = torch.cat([torch.cdist(q[s:s + 1024], bank_poses).min(dim=1).values for s in range(0, len(q), 1024)])
        return d.numpy() / np.sqrt(bank_poses.shape[1] / 3)

    ref = "–"
    if os.path.exists(args.data):
        from motiongen.eval.evaluate import trial_positions
        from motiongen.represent.dataset import Dataset

        held = np.concatenate([drift(p) for _, p in trial_positions(Dataset(args.data), 2)])
        ref = f"median {np.median(held):.3f}, 99th percentile {np.percentile(held, 99):.3f}"
    print(f"machine: {os.cpu_count()} CPUs; {args.seconds:g}-s clips; real held-out test frames' pose distance to the bank (m): {ref}")
    print(f"{'kind':8s} {'synth s':>8s} {'takes':>6s} {'verbatim s':>10s} {'still s (real)':>15s} {'drift median/p99 m':>19s}")
    for kind in (None, "walk", "run", "jump", "dance", "boxing"):
        t0 = time.perf_counter()
        b = gen.sample(1, args.seconds, args.seed, kinds=[kind] if kind else None)
        wall = time.perf_counter() - t0
        P = b.positions[0]
        takes = len(b.meta["sources"][0])
        verbatim = b.meta["longest_source_run"][0] * args.seconds
        d = drift(P)
        real_still = max(longest_still(p, gen.fps) for p, t in zip(bank, tags) if (kind is None or kind in kinds_of(t)) and len(p) > 2)
        print(f"{kind or 'any':8s} {wall:8.1f} {takes:6d} {verbatim:10.2f} {longest_still(P, gen.fps):6.1f} ({real_still:5.1f})"
              f" {np.median(d):9.3f} / {np.percentile(d, 99):.3f}")


if __name__ == "__main__":
    main()
