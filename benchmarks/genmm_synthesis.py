"""How genmm's synthesis time grows: per clip against clip length, and against bank size.

Prints, on the shipped bank (``motiongen/weights/genmm.pt``, no data needed):

* first use: building the synthesizer's pyramid and the novelty index (once per process);
* seconds per clip for 4, 16 and 64-s clips (chunks of 16 clips; novelty filter on where it applies,
  i.e. up to 16 s);
* seconds per 4-s clip with banks of 25 %, 50 % and 100 % of the trials (the coarse full search is
  linear in the bank; the finer levels' neighbourhood search does not depend on it).

Run: .venv/bin/python benchmarks/genmm_synthesis.py [--clips 32]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
import torch

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks._common import machine  # noqa: E402


def per_clip(gen, n: int, seconds: float, seed: int = 0) -> float:
    t0 = time.perf_counter()
    gen.sample(n, seconds, seed=seed)
    return (time.perf_counter() - t0) / n


def subset_bank(gen, share: float):
    """A copy of the generator whose bank keeps every k-th trial (share of the trials)."""
    from motiongen.models.genmm.generator import BankModule, GenMMGenerator

    feats = gen.net.features.numpy()
    offs = gen.net.offsets.numpy()
    keep = np.arange(0, len(offs) - 1, max(1, int(round(1 / share))))
    parts = [feats[offs[k]:offs[k + 1]] for k in keep]
    new_offs = np.concatenate([[0], np.cumsum([len(p) for p in parts])])
    net = BankModule(torch.from_numpy(np.concatenate(parts)), torch.from_numpy(new_offs), gen.net.coarse_mean, gen.net.coarse_basis,
                     gen.net.novelty_mean, gen.net.novelty_basis)
    sub = GenMMGenerator(gen.config, net, normalizer=gen.normalizer, layout=gen.layout, skeleton=gen.skeleton, meta=gen.meta,
                         fps=gen.fps)
    return sub, int(new_offs[-1]), len(keep)


def coarse_product(gen, queries: int = 512, repeats: int = 10) -> None:
    """The coarse search's score product, (queries, 33) x (33, bank patches) of integer codes, through
    numpy's BLAS (what the synthesis uses) and through torch, one thread each: milliseconds per product."""
    from threadpoolctl import threadpool_limits

    A = gen.synthesizer.index.augmented
    q = np.random.default_rng(0).integers(-255, 256, (queries, A.shape[1])).astype(np.float32)
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        with threadpool_limits(limits=1, user_api="blas"):
            times = {}
            for name, f in (("numpy", lambda: q @ A.T), ("torch", lambda: torch.from_numpy(q) @ torch.from_numpy(A).T)):
                f()
                t0 = time.perf_counter()
                for _ in range(repeats):
                    f()
                times[name] = (time.perf_counter() - t0) / repeats * 1000
    finally:
        torch.set_num_threads(threads)
    print(f"coarse search product ({queries} x {A.shape[1]}) x ({A.shape[1]} x {A.shape[0]:,}), one thread: numpy "
          f"{times['numpy']:.1f} ms, torch {times['torch']:.1f} ms (ratio {times['torch'] / times['numpy']:.1f})")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--clips", type=int, default=32, help="clips per measurement (4-s); fewer for the long ones")
    args = ap.parse_args()
    from motiongen.models import load

    print(f"machine: {machine()}; torch threads {torch.get_num_threads()}")
    gen = load("genmm")
    t0 = time.perf_counter()
    _ = gen.synthesizer
    t1 = time.perf_counter()
    gen.novelty_index()
    t2 = time.perf_counter()
    print(f"first use: synthesizer {t1 - t0:.2f} s, novelty index {t2 - t1:.2f} s "
          f"({gen.net.features.shape[0]:,} bank frames, {gen.net.offsets.shape[0] - 1} trials)")
    coarse_product(gen)
    print(f"{'clip length':>12s} {'clips':>6s} {'s per clip':>11s} {'s per clip-second':>18s}")
    for seconds, n in ((4.0, args.clips), (16.0, max(4, args.clips // 4)), (64.0, max(2, args.clips // 16))):
        s = per_clip(gen, n, seconds)
        print(f"{seconds:11.0f}s {n:6d} {s:11.3f} {s / seconds:18.4f}")
    print(f"{'bank trials':>12s} {'frames':>8s} {'s per 4-s clip':>15s}")
    for share in (0.25, 0.5, 1.0):
        sub, frames, trials = subset_bank(gen, share) if share < 1 else (gen, int(gen.net.features.shape[0]), gen.net.offsets.shape[0] - 1)
        _ = sub.synthesizer
        sub.novelty_index()
        print(f"{trials:12d} {frames:8,d} {per_clip(sub, args.clips, 4.0, seed=1000):15.3f}")


if __name__ == "__main__":
    main()
