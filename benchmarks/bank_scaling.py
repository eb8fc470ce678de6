"""How synthesis scales with the bank (issue 23, Deliver 6): seconds per 4-s clip for banks of 1x, 4x and
16x the shipped size, and end-to-end clips/s on 2 cores at 16x.

The large banks are for timing only: copies of the shipped bank's own trials (the feature positions it
holds, already on the export skeleton), mirrored (left and right swapped) and time-warped (played
0.80x to 1.20x as fast, linear resampling), written as a prepared dataset and built into a checkpoint by
the model's registered training module (``build_checkpoint(data=, out=, overrides=)``, the shipped
checkpoint's own config with ``retarget=false``: the copies are on the export skeleton already), so the
bank is built exactly as the code being measured builds one. Copies of one take lie close together, so
their leave-one-trial-out near-copy distance is near 0; each big bank gets the shipped bank's novelty
threshold back, so its clips are screened as the shipped bank's are (the timing of its filter stays
realistic).

Printed per bank: trials, frames (and the ratio to the shipped bank), build seconds, first use (building
the synthesizer and the novelty index), first use from the stored index (a bank searched by lists:
``model.index.npz``, which ``motiongen train`` writes beside the checkpoint; genmm/stored_index.py) and whether
4 clips made from it equal those of the built index bit for bit, and seconds per 4-s clip (COUNT clips, sampled in the generator's
own chunks, one process, BLAS on one thread as the clip engine runs it), also with one attempt and no
novelty screen (the search alone: the copies make clips that are remade more often); then ``motiongen export --format
glb --seconds 4 --workers 2`` of E2E clips with the 1x and the 16x checkpoint: clips/s with the process
start, and steady (from the files' times after the first chunk: benchmarks/_common.py:steady_rate).

    .venv/bin/python benchmarks/bank_scaling.py [--count 32] [--e2e 200] [--scales 1,4,16] [--keep DIR]
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks._common import ROOT, machine, steady_rate  # noqa: E402

#: time-warp factors (speed) of the copies: each is used plain and mirrored, so a scale k has k/2 factors
WARPS = {1: (1.0,), 4: (0.92, 1.08), 16: (0.80, 0.86, 0.92, 0.97, 1.03, 1.08, 1.14, 1.20)}


def time_warp(P: np.ndarray, speed: float) -> np.ndarray:
    """(T, J, 3) played ``speed`` times as fast: round(T / speed) frames, linear in time (ends kept)."""
    T = len(P)
    n = max(2, int(round(T / speed)))
    if n == T:
        return P.copy()
    t = np.linspace(0.0, T - 1.0, n)
    i0 = np.minimum(np.floor(t).astype(np.int64), T - 2)
    w = (t - i0)[:, None, None]
    return (1.0 - w) * P[i0] + w * P[i0 + 1]


def write_dataset(path: Path, trials: list[np.ndarray], ids, subjects, tags, descriptions, fps: float, scale: int) -> int:
    """A prepared dataset (training split only) of the trials' copies at ``scale``; returns its frames."""
    from motiongen.mocap.canonical import mirror_feature_positions
    from motiongen.represent.dataset import DATASET_VERSION
    from motiongen.represent.features import SEED_LAYOUT, encode
    from motiongen.represent.normalize import Normalizer

    rows = []
    for mirrored in (False, True) if scale > 1 else (False,):
        for speed in WARPS[scale]:
            tag = ("m" if mirrored else "") + (f"w{speed:.2f}" if scale > 1 else "")
            for P, i, s, g, d in zip(trials, ids, subjects, tags, descriptions):
                Q = time_warp(mirror_feature_positions(P) if mirrored else P, speed)
                rows.append((f"{i}_{tag}" if tag else i, s, g, d, Q))
    positions = [r[4] for r in rows]
    features = np.concatenate([encode(P, fps) for P in positions]).astype(np.float32)
    norm = Normalizer.fit(features)
    offsets = np.concatenate([[0], np.cumsum([len(P) for P in positions])]).astype(np.int64)
    arrays = {
        "version": np.array(DATASET_VERSION), "fps": np.array(fps), "layout": np.array(json.dumps(SEED_LAYOUT.to_dict())),
        "source": np.array(f"bank_scaling x{scale}"), "split_seed": np.array(0), "split_by": np.array("trial"),
        "trial_ids": np.array([r[0] for r in rows]), "trial_subjects": np.array([r[1] for r in rows]),
        "trial_splits": np.zeros(len(rows), dtype=np.int8), "trial_descriptions": np.array([r[3] for r in rows]),
        "trial_tags": np.array([r[2] for r in rows]), "trial_mirrored": np.zeros(len(rows), dtype=bool),
        "trial_frame_offsets": offsets, "features": features, "positions": np.concatenate(positions).astype(np.float32),
        "mean": norm.mean, "std": norm.std,
    }
    np.savez(path, **arrays)
    return int(offsets[-1])


def overrides_of(gen) -> list[str]:
    """The generator's config as ``key=value`` overrides, with ``retarget=false`` where it has that field."""
    cfg = gen.config.to_dict()
    out = [f"{k}={json.dumps(v)}" for k, v in cfg.items()]
    if "retarget" in cfg:
        out = [x for x in out if not x.startswith("retarget=")] + ["retarget=false"]
    return out


def per_clip(gen, n: int, seed: int = 1000) -> float:
    from threadpoolctl import threadpool_limits

    with threadpool_limits(limits=1, user_api="blas"):
        t0 = time.perf_counter()
        gen.sample(n, 4.0, seed=seed)
        return (time.perf_counter() - t0) / n


def per_clip_unscreened(gen, n: int, seed: int = 1000) -> float | None:
    """Seconds per 4-s clip with one attempt and no novelty screen (the search alone: copies of one take
    make a big bank's clips near copies more often, and a remade clip costs a whole synthesis again);
    None where the generator has no such settings."""
    syn = getattr(gen, "synthesizer", None)
    if syn is None or not hasattr(syn, "attempts") or "novelty_threshold_m" not in gen.meta:
        return None
    attempts, threshold = syn.attempts, gen.meta["novelty_threshold_m"]
    syn.attempts, gen.meta["novelty_threshold_m"] = 1, None
    try:
        return per_clip(gen, n, seed)
    finally:
        syn.attempts, gen.meta["novelty_threshold_m"] = attempts, threshold


def first_use(gen) -> float:
    t0 = time.perf_counter()
    if hasattr(gen, "synthesizer"):
        _ = gen.synthesizer
    if hasattr(gen, "novelty_index"):
        gen.novelty_index()
    return time.perf_counter() - t0


def e2e(model: str, count: int, out: Path) -> tuple[float, float]:
    """(clips/s with the process start, steady clips/s) of `motiongen export --format glb` with 2 workers."""
    cmd = [sys.executable, "-m", "motiongen.cli", "export", "--quiet", "--format", "glb", "--model", model, "--seconds", "4",
           "--workers", "2", "--count", str(count), "--out", str(out)]
    t0 = time.perf_counter()
    res = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, env=dict(os.environ, PYTHONPATH=str(ROOT)))
    wall = time.perf_counter() - t0
    if res.returncode != 0:
        raise SystemExit(f"motiongen export failed: {res.stderr[-2000:]}")
    return count / wall, steady_rate(out, "*.glb")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--model", default="default", help="the generator whose bank is scaled (registry name or checkpoint)")
    ap.add_argument("--count", type=int, default=32, help="4-s clips timed per bank")
    ap.add_argument("--scales", default="1,4,16")
    ap.add_argument("--e2e", type=int, default=200, help="clips of the end-to-end export runs (0: skip them)")
    ap.add_argument("--keep", type=Path, default=None, help="keep the built banks here (reused when present)")
    args = ap.parse_args(argv)
    from motiongen.clips.request import generator_for
    from motiongen.models import load, training_module

    shipped = generator_for(args.model)
    if not hasattr(shipped, "bank_positions"):
        print(f"skipped: {args.model} ({shipped.name}) is not an example-based generator with a bank")
        return 0
    scales = [int(s) for s in args.scales.split(",")]
    if any(s not in WARPS for s in scales):
        raise SystemExit(f"--scales: choose among {sorted(WARPS)}")
    meta = shipped.meta
    trials = shipped.bank_positions()
    ids = [str(x) for x in meta["trial_ids"]]
    subjects = [str(x) for x in meta.get("trial_subjects") or [""] * len(ids)]
    tags = [str(x) for x in meta.get("trial_tags") or [""] * len(ids)]
    descriptions = [str(x) for x in meta.get("trial_descriptions") or [""] * len(ids)]
    if len(trials) != len(ids):      # bank_positions leaves out trials under 2 frames
        raise SystemExit("the bank's trials and its recorded trial ids differ in number")
    base_frames = int(sum(len(p) for p in trials))
    threshold = meta.get("novelty_threshold_m")
    work = args.keep or Path(tempfile.mkdtemp(prefix="motiongen-bank-scaling-"))
    work.mkdir(parents=True, exist_ok=True)
    print(f"machine: {machine()}; model {args.model} ({shipped.name}); shipped bank {len(ids)} trials, {base_frames:,} frames "
          f"({base_frames / shipped.fps / 60:.1f} min); {args.count} 4-s clips timed per bank, one process, BLAS on one thread")
    fu = first_use(shipped)
    un = per_clip_unscreened(shipped, args.count)
    print(f"shipped bank as loaded: first use {fu:.2f} s, {per_clip(shipped, args.count):.3f} s per 4-s clip"
          + (f" ({un:.3f} with one attempt, no novelty screen)" if un is not None else ""))
    print(f"{'bank':>5s} {'trials':>7s} {'frames':>10s} {'x shipped':>9s} {'minutes':>8s} {'build s':>8s} {'first use s':>11s} "
          f"{'stored index':>13s} {'same clips':>13s} {'s per 4-s clip':>14s} {'clips/s (1 core)':>16s} {'s/clip, 1 attempt, no screen':>28s}")
    ckpts = {}
    try:
        for scale in scales:
            folder = work / f"x{scale}"
            ckpt = folder / "model.pt"
            t0 = time.perf_counter()
            if not ckpt.is_file():
                folder.mkdir(parents=True, exist_ok=True)
                data = folder / "data.npz"
                write_dataset(data, trials, ids, subjects, tags, descriptions, shipped.fps, scale)
                training_module(shipped.name).build_checkpoint(data=data, out=folder, overrides=tuple(overrides_of(shipped)),
                                                               progress=False, log=lambda *_: None)
                data.unlink()
            build = time.perf_counter() - t0
            gen = load(str(ckpt))
            if threshold is not None and "novelty_threshold_m" in gen.meta:
                gen.meta["novelty_threshold_m"] = threshold     # screened as the shipped bank's clips are
            frames = int(gen.net.features.shape[0]) if hasattr(gen, "net") else 0
            ntrials = len(gen.meta.get("trial_ids") or [])
            if hasattr(gen, "use_stored_index"):
                gen.use_stored_index = False         # first use as built (the stored index's gain is the next column)
            fu = first_use(gen)
            stored_fu, same = "-", "-"
            if hasattr(gen, "write_index") and gen.synthesizer.index.lists is not None:
                gen.write_index()                    # what `motiongen train` writes for a bank searched by lists
                ref = gen.sample(4, 4.0, seed=77)
                again = load(str(ckpt))
                if threshold is not None and "novelty_threshold_m" in again.meta:
                    again.meta["novelty_threshold_m"] = threshold
                stored_fu = f"{first_use(again):.2f}"
                mine = again.sample(4, 4.0, seed=77)
                same = "yes" if (np.array_equal(ref.positions, mine.positions) and np.array_equal(ref.contacts, mine.contacts)) else "NO"
                del again
            s = per_clip(gen, args.count)
            un = per_clip_unscreened(gen, args.count)
            ckpts[scale] = ckpt
            print(f"{scale:4d}x {ntrials:7d} {frames:10,d} {frames / base_frames:9.2f} {frames / gen.fps / 60:8.1f} {build:8.1f} {fu:11.2f} "
                  f"{stored_fu:>13s} {same:>13s} {s:14.3f} {1 / s:16.1f} {('%.3f' % un) if un is not None else '-':>28s}", flush=True)
            del gen
        if args.e2e > 0:
            print(f"\nend to end: motiongen export --format glb --seconds 4 --workers 2 --count {args.e2e} (2 cores, body mesh, "
                  "foot cleanup; with the process start, and steady after the first chunk)")
            for scale in [s for s in (1, 16) if s in ckpts]:
                out = work / f"e2e{scale}"
                shutil.rmtree(out, ignore_errors=True)
                with_start, steady = e2e(str(ckpts[scale]), args.e2e, out)
                verdict = "" if scale != 16 else f"  (target >= 10 clips/s: {'met' if with_start >= 10 else 'NOT met'})"
                print(f"  {scale:2d}x bank: {with_start:6.1f} clips/s with the start, {steady:6.1f} steady{verdict}", flush=True)
                shutil.rmtree(out, ignore_errors=True)
    finally:
        if args.keep is None:
            shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
