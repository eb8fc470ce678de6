"""Issue 23: genmm's finest-level blend against the held-out people (kinetic FID, jitter, skating, near copies).

One row per setting of the synthesis (``--set field=value,...`` on :class:`GenMMConfig`, several rows
with several ``--set``), each N 4-s clips with the same seeds, exported (IK + foot cleanup) as
``motiongen eval`` does, scored against the held-out windows of a prepared dataset (default the subject
split: validation and test people). The real references (kinetic statistics, held-out windows, the
near-copy reference) are computed once and cached under ``--work``; the bank is rebuilt from the
dataset's training split once (as the eval does). The floor is the mean kinetic FID of 10 draws of N
real training windows (steadier than the eval's one draw per repeat): compare rows with each other,
and confirm with ``motiongen eval --repeats 3``.

    python benchmarks/blend_sweep.py --data /abs/cmu30_subjects.npz --n 300 --set detail_sigma=0 --set detail_sigma=2
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


def parse_set(text: str) -> dict:
    out = {}
    for part in filter(None, text.split(",")):
        key, value = part.split("=")
        out[key] = type_of(value)
    return out


def type_of(value: str):
    for cast in (int, float):
        try:
            return cast(value)
        except ValueError:
            pass
    return {"true": True, "false": False}.get(value.lower(), value)


def references(data: Path, work: Path, n: int, seed: int) -> dict:
    """Cached arrays: held-out windows' z-scored kinetic features, the z-scoring, the real jitter (held-out
    windows) and skating (training windows, as the eval's Real row), the floor, the near-copy reference, the training windows' z-scored kinetic features (FID->train: how far the clips are
    from what the bank was built from)."""
    cache = work / f"refs3-{data.stem}-{n}.npz"
    if cache.is_file():
        return dict(np.load(cache))
    from motiongen.eval import metrics as M
    from motiongen.eval.evaluate import FPS, Scorer

    sc = Scorer(data, seed=seed)
    rng = np.random.default_rng(seed)
    floors, skates = [], []
    for _ in range(10):   # the eval's Real row: n real training windows against the held-out ones
        real = sc.train_pos[rng.choice(len(sc.train_pos), min(n, len(sc.train_pos)), replace=False)]
        floors.append(M.fid(sc.kinetic_of(real), sc.test_kin))
        skates.append(M.foot_skating_ratio(real, FPS))
    out = dict(test_kin=sc.test_kin, k_mean=sc.k_mean, k_std=sc.k_std, accel_real=sc.accel_real,
               skate_real=np.mean(skates), floor=np.mean(floors), floor_sd=np.std(floors),
               window_vectors=sc.ref.window_vectors, threshold=sc.ref.threshold_m, train_kin=sc.kinetic_of(sc.train_pos))
    np.savez(cache, **out)
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", type=Path, required=True)
    ap.add_argument("--work", type=Path, default=Path("/tmp/blend_sweep"))
    ap.add_argument("--n", type=int, default=300)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--set", action="append", default=[], help="field=value,... on GenMMConfig (one row each; '' = as shipped)")
    args = ap.parse_args(argv)
    from motiongen.eval import metrics as M
    from motiongen.eval.evaluate import FPS, WINDOW, exported, held_out_of, generator_for_split
    from motiongen.represent.dataset import Dataset

    args.work.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    ref = references(args.data, args.work, args.n, args.seed)
    gen, _ = generator_for_split("genmm", args.data, held_out_of(Dataset(args.data)), args.work / args.data.stem, log=print)
    print(f"references and bank: {time.perf_counter() - t0:.0f} s; floor {float(ref['floor']):.2f} +- {float(ref['floor_sd']):.2f}")
    print(f"{'setting':40s} {'kinFID/floor':>12s} {'jitter':>6s} {'skate/real':>10s} {'raw skate':>9s} {'near copy':>9s} {'FID->train':>10s} {'s':>5s}")
    shipped = gen.config
    for text in args.set or [""]:
        gen.config = dataclasses.replace(shipped, **parse_set(text))
        gen._synth = None
        t1 = time.perf_counter()
        b = gen.sample(args.n, WINDOW / FPS, seed=args.seed)
        pos = exported(b.positions, b.contacts).positions
        kin = (M.kinetic_features(pos, FPS) - ref["k_mean"]) / ref["k_std"]
        f = M.fid(kin, ref["test_kin"]) / float(ref["floor"])
        jit = M.mean_joint_acceleration(pos, FPS) / float(ref["accel_real"])
        sk = M.foot_skating_ratio(pos, FPS) / float(ref["skate_real"])
        rsk = M.foot_skating_ratio(b.positions, FPS) / float(ref["skate_real"])
        d = M.nearest_distances(M.pose_sequence_vectors(pos), ref["window_vectors"])
        near = float(np.mean(d < float(ref["threshold"])))
        print(f"{text or 'as shipped':40s} {f:12.2f} {jit:6.2f} {sk:10.2f} {rsk:9.2f} {near:9.1%} {M.fid(kin, ref['train_kin']):10.2f} {time.perf_counter() - t1:5.0f}", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
