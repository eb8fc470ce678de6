"""Issue 23 item 2: where genmm's kinetic gap comes from, by measurement (one factor changed at a time).

Against the held-out windows of a prepared dataset (the trial split: the shipped bank is its training
takes), each row is a set of N 4-s clips (or real windows) and its kinetic FID (motiongen/eval/metrics.py:
kinetic_features, z-scored with the training windows) over the floor (real training windows vs the held-out
ones, same N), foot skating and jitter against the real held-out windows, and the mean joint speed:

* real training windows; the bank's own trials (retargeted to the mean skeleton, leg-length scaled), cut
  into windows: what the retargeting alone costs;
* genmm as exported (IK + foot cleanup), its raw positions (before IK), exported without the foot cleanup;
* genmm with longer/shorter collage pieces (transition density: ``segment_frames``);
* genmm with kinds drawn as the held-out windows' kinds are (the mixture of kinds against real);
* genmm without its openings filter, rigid limbs or root lock (``levers``).

    .venv/bin/python benchmarks/kinetic_causes.py [--data data/cmu30.npz] [--n 300] [--only a,b]
"""

from __future__ import annotations

import argparse
import sys
import time
from collections import Counter
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks._common import ROOT, machine  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", type=Path, default=ROOT / "data" / "cmu30.npz")
    ap.add_argument("--n", type=int, default=300)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--only", default="")
    args = ap.parse_args(argv)
    from motiongen.eval import metrics as M
    from motiongen.eval.evaluate import FPS, WINDOW, Scorer, cut_windows, exported
    from motiongen.ik import IKConfig
    from motiongen.mocap.kinds import kinds_of
    from motiongen.models import load

    t0 = time.perf_counter()
    sc = Scorer(args.data, seed=args.seed)
    ds = sc.dataset
    print(f"machine: {machine()}; {args.data.name}: {len(sc.test_pos)} held-out windows, {len(sc.train_pos)} training windows; "
          f"N = {args.n} per row ({time.perf_counter() - t0:.0f} s to set up)")
    rng = np.random.default_rng(args.seed)
    skate_real = M.foot_skating_ratio(sc.test_pos, FPS)

    def kin_fid(pos):
        return M.fid(sc.kinetic_of(pos), sc.test_kin)

    floor = kin_fid(sc.train_pos[rng.choice(len(sc.train_pos), min(args.n, len(sc.train_pos)), replace=False)])
    print(f"{'row':58s} {'kin. FID':>8s} {'/ floor':>7s} {'skating/real':>12s} {'jitter':>6s} {'joint m/s':>9s}")

    def row(name, pos):
        pos = np.asarray(pos)
        f = kin_fid(pos)
        print(f"{name:58s} {f:8.2f} {f / floor:7.2f} {M.foot_skating_ratio(pos, FPS) / skate_real:12.2f} "
              f"{M.mean_joint_acceleration(pos, FPS) / sc.accel_real:6.2f} {M.mean_joint_speed_ms(pos, FPS):9.3f}", flush=True)

    want = {x for x in args.only.split(",") if x}
    row("real training windows (the floor)", sc.train_pos[rng.choice(len(sc.train_pos), min(args.n, len(sc.train_pos)), replace=False)])
    print(f"{'real held-out windows: mean joint speed':58s} {'':8s} {'':7s} {'':12s} {'':6s} {M.mean_joint_speed_ms(sc.test_pos, FPS):9.3f}")
    gen = load("genmm")
    if not want or "bank" in want:
        bank = cut_windows(gen.bank_positions(), 60)
        row("the bank's trials (retargeted, leg-length scaled)", bank[rng.choice(len(bank), min(args.n, len(bank)), replace=False)])
    seconds = WINDOW / FPS
    if not want or "ik" in want:
        b = gen.sample(args.n, seconds, seed=args.seed)
        row("genmm, raw positions (before IK)", b.positions)
        row("genmm, exported (IK + foot cleanup)", exported(b.positions, b.contacts).positions)
        row("genmm, exported without the foot cleanup", exported(b.positions, b.contacts, IKConfig(clean_feet=False)).positions)
    if not want or "segments" in want:
        syn = gen.synthesizer
        keep = syn.segment_frames
        for f in (0.5, 2.0):
            syn.segment_frames = keep * f
            b = gen.sample(args.n, seconds, seed=args.seed)
            row(f"genmm raw, collage pieces x{f:g} ({keep * f / FPS:.2f} s)", b.positions)
        syn.segment_frames = keep
    if not want or "levers" in want:
        import dataclasses

        syn = gen.synthesizer
        opened = syn.open_patches.copy()
        syn.open_patches[:] = True
        row("genmm raw, clips open anywhere (no openings filter)", gen.sample(args.n, seconds, seed=args.seed).positions)
        syn.open_patches[:] = opened
        cfg = gen.config
        for field in ("rigid_limbs", "lock_root"):
            gen.config = dataclasses.replace(cfg, **{field: False})
            row(f"genmm raw, {field}=False", gen.sample(args.n, seconds, seed=args.seed).positions)
        gen.config = cfg
    if not want or "mix" in want:
        # the held-out windows' kinds (their takes' tags; the first kind where several)
        tags = [str(t) for t in ds["trial_tags"]]
        ids = [str(t) for t in ds["trial_ids"]]
        kinds = []
        for name, P in sc.held_out.takes:
            k = sorted(kinds_of(tags[ids.index(name)])) if name in ids else []
            n_w = len(cut_windows([P], 15)) if len(P) >= WINDOW else 0
            kinds += [k[0] if k else None] * n_w
        mix = Counter(kinds)
        print("  held-out windows by kind:", dict(mix.most_common()))
        b0 = gen.sample(args.n, seconds, seed=args.seed)
        made = Counter()
        for src in b0.meta["sources"]:
            k = sorted(kinds_of(src[0]["tags"])) if src else []
            made[k[0] if k else None] += 1
        print("  genmm clips by the kind of their largest source:", dict(made.most_common()))
        parts = []
        s = args.seed
        for k, c in mix.most_common():
            m = int(round(args.n * c / len(kinds)))
            if m == 0:
                continue
            try:
                parts.append(gen.sample(m, seconds, seed=s, kinds=[k]).positions if k else gen.sample(m, seconds, seed=s).positions)
            except Exception as e:  # noqa: BLE001 - a kind the bank cannot make alone (too little of it)
                print(f"  ({k}: {e}; any motion instead)")
                parts.append(gen.sample(m, seconds, seed=s).positions)
            s += m
        row("genmm raw, kinds drawn as the held-out windows' kinds", np.concatenate(parts))
    print(f"({time.perf_counter() - t0:.0f} s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
