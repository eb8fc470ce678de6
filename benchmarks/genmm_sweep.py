"""The design choices of genmm, measured: each variant of the shipped config against the real test windows.

For every variant (one config change at a time, or the IK's contact split), ``--n`` 4-s clips
(seeds from ``--seed``, not the eval's) are sampled, exported (IK + foot cleanup, as ``motiongen
export``) and scored with the eval's Scorer. Printed per variant: learned FID, recall, hand-crafted
FID, jitter (acceleration / real), foot skating, toe contact share, near copies, longest verbatim
run (median / max, s), and ms per clip. MODELS.md records the table of the shipped bank.

Needs the prepared dataset (``data/cmu30.npz``; skips without it). Run:
.venv/bin/python benchmarks/genmm_sweep.py [--n 500] [--only coarse_ratio=0.25 ...]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
import torch

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks._common import ROOT, machine  # noqa: E402

VARIANTS = [
    "",                                   # the shipped config
    "coarse_ratio=0.25", "coarse_ratio=0.5",
    "patch_size=9", "patch_size=15",
    "segment_seconds=1.0", "segment_seconds=2.0",
    "steps_per_level=2",
    "transition_candidates=4", "transition_candidates=16",
    "contact_weight=2.0", "root_weight=2.0",
    "propagate_radius=3",
    "max_run=1.0,novelty_filter=false",   # both novelty guards off
    "lock_root=false",
    "ik:contact_max_drift_m=0.05",        # the IK's former contact split
]


def with_config(gen, overrides: list[str]):
    """The shipped bank with config overrides (the coarse PCA refitted when the levels or weights change)."""
    from motiongen.models.genmm.bank import matching_weights
    from motiongen.models.genmm.generator import BankModule, GenMMGenerator
    from motiongen.models.genmm.synthesis import build_level, fit_basis, level_factors

    cfg = gen.config.with_overrides(overrides)
    w = matching_weights(cfg, gen.layout)
    raw = gen.net.features.numpy().astype(np.float64)
    z = gen.normalizer.normalize(raw) * w
    offs = gen.net.offsets.numpy()
    trials = [z[a:b] for a, b in zip(offs[:-1], offs[1:])]
    mean, basis = fit_basis(build_level(trials, level_factors(cfg.coarse_ratio, cfg.pyramid_factor)[0], cfg.patch_size), cfg.code_dims)
    net = BankModule(gen.net.features, gen.net.offsets, torch.from_numpy(mean), torch.from_numpy(np.ascontiguousarray(basis)),
                     gen.net.novelty_mean, gen.net.novelty_basis)
    return GenMMGenerator(cfg, net, normalizer=gen.normalizer, layout=gen.layout, skeleton=gen.skeleton, meta=gen.meta, fps=gen.fps)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--data", type=Path, default=ROOT / "data" / "cmu30.npz")
    ap.add_argument("--n", type=int, default=500)
    ap.add_argument("--seed", type=int, default=50_000)
    ap.add_argument("--only", nargs="*", default=None, help="variants to run (default: all)")
    args = ap.parse_args()
    if not args.data.is_file():
        print(f"skipped: needs the prepared dataset {args.data} (motiongen data prepare)")
        return
    from motiongen.eval.evaluate import RowResult, Scorer, exported
    from motiongen.ik import IKConfig
    from motiongen.models import load

    print(f"machine: {machine()}; {args.n} clips of 4 s per variant, seeds {args.seed}..")
    scorer = Scorer(args.data)
    base = load("genmm")
    head = ("variant", "FID", "recall", "hand FID", "jitter", "skating", "toe", "copies", "verbatim med/max s", "ms/clip")
    print("| " + " | ".join(head) + " |\n|" + "---|" * len(head))
    for variant in (VARIANTS if args.only is None else args.only):
        parts = [p for p in variant.split(",") if p]
        ik_over = {p.split("=")[0][3:]: float(p.split("=")[1]) for p in parts if p.startswith("ik:")}
        gen = with_config(base, [p for p in parts if not p.startswith("ik:")])
        t0 = time.perf_counter()
        batch = gen.sample(args.n, 4.0, seed=args.seed)
        ms = (time.perf_counter() - t0) / args.n * 1000
        clips = exported(batch.positions, batch.contacts, IKConfig(clean_feet=True, **ik_over))
        row = RowResult(variant or "shipped")
        scorer.score(row, clips, raw=batch.positions, verbatim=True)
        v = {k: row.mean(k) for k in row.values}
        print(f"| {variant or '**shipped**'} | {v['fid']:.2f} | {v['recall']:.2f} | {v['fid_hand']:.2f} | {v['jitter']:.2f} | "
              f"{v['skating']:.4f} | {v['toe_contact']:.2f} | {v['near_copies']:.3f} | {v['verbatim_median']:.2f} / "
              f"{v['verbatim_max']:.2f} | {ms:.0f} |", flush=True)


if __name__ == "__main__":
    main()
