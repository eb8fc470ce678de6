"""Acceptance figures of the shipped (or given) models against real CMU windows (MODELS.md).

    .venv/bin/python benchmarks/sample_quality.py [--data data/cmu30.npz] [--n 1000] [--models wgan-gp vrnn]

Samples N clips of 4 s (seed 0..N-1) from each model and prints, next to the real test windows:
NaN check, bone-length std, foot-skating ratio, toe contact fraction, mean joint speed and the
distance of each clip to its nearest training window (all 120-frame windows of the training trials
at stride 5, decoded from the origin like the samples; a copy would be ~0 m); then the VRNN's
reconstruction error on the test split (w128 windows, teacher-forced). ``--json`` writes the numbers.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from motiongen.models import load  # noqa: E402
from motiongen.eval import metrics as M  # noqa: E402


def summary(positions, fps, parents) -> dict:
    """The plausibility figures of a set of clips, with the eval's definitions."""
    P = np.asarray(positions)
    return {"clips": int(P.shape[0]), "finite": bool(np.all(np.isfinite(P))), "bone_length_std_m": M.bone_length_std_m(P, parents),
            "foot_skating_ratio": M.foot_skating_ratio(P, fps), "toe_contact_fraction": M.toe_contact_share(P),
            "mean_joint_speed_ms": M.mean_joint_speed_ms(P, fps)}


def nearest_distances(samples, reference, chunk: int = 256):
    """(distances (N,), index (N,)): RMS per-joint distance (m) of each clip to the nearest reference clip."""
    S = np.asarray(samples, dtype=np.float32)
    R = np.asarray(reference, dtype=np.float32)
    Rf = R.reshape(R.shape[0], -1)
    r2 = (Rf.astype(np.float64) ** 2).sum(1)
    dist, idx = np.empty(S.shape[0]), np.empty(S.shape[0], dtype=np.int64)
    for i in range(0, S.shape[0], chunk):
        Sf = S[i:i + chunk].reshape(-1, Rf.shape[1])
        k = ((Sf.astype(np.float64) ** 2).sum(1)[:, None] + r2[None] - 2.0 * (Sf @ Rf.T).astype(np.float64)).argmin(1)
        exact = ((S[i:i + chunk].astype(np.float64) - R[k].astype(np.float64)) ** 2).sum(axis=(1, 2, 3))
        dist[i:i + chunk] = np.sqrt(exact / (S.shape[1] * S.shape[2]))
        idx[i:i + chunk] = k
    return dist, idx
from motiongen.represent.dataset import Dataset  # noqa: E402
from motiongen.represent.features import SEED_LAYOUT, decode  # noqa: E402


def train_reference(ds: Dataset, length: int, stride: int) -> np.ndarray:
    feats, offs, splits = ds["features"], ds["trial_frame_offsets"], ds["trial_splits"]
    mirrored = ds["trial_mirrored"] if "trial_mirrored" in ds else np.zeros(len(splits), bool)
    wins = []
    for k in np.flatnonzero((splits == 0) & ~mirrored):
        f = feats[offs[k]:offs[k + 1]]
        for s in range(0, f.shape[0] - length + 1, stride):
            wins.append(f[s:s + length])
    return decode(np.stack(wins), ds.fps).astype(np.float32)


def vrnn_reconstruction(gen, ds: Dataset) -> dict:
    """Teacher-forced reconstruction of the test windows: world error (both decoded from the origin,
    so root drift counts), pose error in the heading frame (local_positions block), z-score MSE."""
    import torch

    from motiongen.represent.features import _KEPT

    x = ds.windows("w128", "test").astype(np.float64)                      # (N, 128, 58) raw
    with torch.no_grad():
        xn = gen.normalize(torch.as_tensor(x, dtype=torch.float32))
        xh_n = gen.net(xn, use_mean=True)["x_hat"]
    xh = gen.denormalize(xh_n)
    world = np.linalg.norm(decode(xh, gen.fps) - decode(x, gen.fps), axis=-1).mean()
    sl = SEED_LAYOUT.slice("local_positions")
    loc, loc_h = np.zeros(x.shape[:2] + (57,)), np.zeros(x.shape[:2] + (57,))
    loc[..., _KEPT], loc_h[..., _KEPT] = x[..., sl], xh[..., sl]
    local = np.linalg.norm((loc - loc_h).reshape(x.shape[:2] + (19, 3)), axis=-1).mean()
    return {"windows": int(x.shape[0]), "world_m_per_joint": float(world), "local_pose_m_per_joint": float(local),
            "zscore_mse": float(((xn - xh_n) ** 2).mean())}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--data", default="data/cmu30.npz")
    ap.add_argument("--n", type=int, default=1000)
    ap.add_argument("--seconds", type=float, default=4.0)
    ap.add_argument("--models", nargs="+", default=["wgan-gp", "vrnn"])
    ap.add_argument("--stride", type=int, default=5, help="stride of the training reference windows")
    ap.add_argument("--json", default=None)
    args = ap.parse_args(argv)
    ds = Dataset(args.data)
    frames = int(round(args.seconds * ds.fps))
    ref = train_reference(ds, frames, args.stride)
    test = decode(ds.windows("w120", "test")[:, :frames], ds.fps)
    from motiongen.mocap.canonical import default_feature_skeleton

    parents = default_feature_skeleton().parents
    rows = {}
    d, _ = nearest_distances(test, ref)
    rows["real test windows"] = {**summary(test, ds.fps, parents), "nn_dist_min_m": float(d.min()),
                                 "nn_dist_median_m": float(np.median(d)), "sample_s": 0.0}
    gens = {}
    for m in args.models:
        gen = gens[m] = load(m)
        t0 = time.perf_counter()
        b = gen.sample(args.n, args.seconds, seed=0)
        dt = time.perf_counter() - t0
        d, _ = nearest_distances(b.positions, ref)
        rows[m] = {**summary(b.positions, b.fps, parents), "nn_dist_min_m": float(d.min()),
                   "nn_dist_median_m": float(np.median(d)), "frac_nn_below_5cm": float((d < 0.05).mean()),
                   "sample_s": dt, "checkpoint_sha256": gen.sha256}
    cols = ["clips", "finite", "bone_length_std_m", "foot_skating_ratio", "toe_contact_fraction", "mean_joint_speed_ms",
            "nn_dist_min_m", "nn_dist_median_m", "sample_s"]
    print(f"reference: {ref.shape[0]} training windows of {frames} frames (stride {args.stride})")
    print("| source | " + " | ".join(cols) + " |")
    print("|---" * (len(cols) + 1) + "|")
    for k, r in rows.items():
        print(f"| {k} | " + " | ".join(f"{r[c]:.4g}" if isinstance(r[c], float) else str(r[c]) for c in cols) + " |")
    out = {"samples": rows}
    if "vrnn" in gens:
        out["vrnn_reconstruction_test"] = vrnn_reconstruction(gens["vrnn"], ds)
        print("vrnn reconstruction on the test split:", json.dumps(out["vrnn_reconstruction_test"]))
    if args.json:
        Path(args.json).write_text(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
