"""Helpers of the model tests: a small synthetic dataset in the prepared format, tiny model configs."""

from __future__ import annotations

import json

import numpy as np

from motiongen.mocap.canonical import default_feature_skeleton
from motiongen.represent.dataset import DATASET_VERSION
from motiongen.represent.features import SEED_LAYOUT, encode
from motiongen.represent.normalize import Normalizer, cut_windows

# Tiny configs (config overrides as the CLI takes them).
WGAN_TINY = {"window": 24, "latent_dim": 16, "kernel": 5, "critic_channels": [8, 16], "gen_channels": [16, 8],
             "batch_size": 8, "n_critic": 2, "chain_overlap": 6, "chain_candidates": 8, "encode_steps": 30,
             "encode_candidates": 32, "encode_lr": 0.1}
VRNN_TINY = {"window": 16, "batch_size": 8}


def overrides(cfg: dict) -> tuple[str, ...]:
    return tuple(f"{k}={json.dumps(v)}" for k, v in cfg.items())


def synthetic_trial(rng: np.random.Generator, frames: int, fps: float = 30.0) -> np.ndarray:
    """Feature-joint positions (T, 19, 3): the rest pose swaying, walking forward and turning slowly."""
    rest = default_feature_skeleton().rest_positions()
    rest = rest - rest[:, 1].min() * np.array([0, 1, 0])  # feet on the floor
    t = np.arange(frames) / fps
    f = rng.uniform(0.6, 1.4)
    sway = 0.04 * np.sin(2 * np.pi * f * t[:, None, None] + rng.uniform(0, 2 * np.pi, (1, 19, 3)))
    heading = rng.uniform(-0.3, 0.3) * t
    speed = rng.uniform(0.0, 1.2)
    c, s = np.cos(heading), np.sin(heading)
    local = rest[None] + sway
    world = np.stack([c[:, None] * local[..., 0] + s[:, None] * local[..., 2], local[..., 1],
                      -s[:, None] * local[..., 0] + c[:, None] * local[..., 2]], axis=-1)
    root = np.cumsum(np.stack([speed * s, 0 * s, speed * c], axis=-1) / fps, axis=0)
    return world + root[:, None, :]


def write_dataset(path, trials=(6, 2, 2), frames=300, seed=0):
    rng = np.random.default_rng(seed)
    feats, splits, positions = [], [], []
    for split, k in enumerate(trials):
        for _ in range(k):
            positions.append(synthetic_trial(rng, frames))
            feats.append(encode(positions[-1], 30.0).astype(np.float32))
            splits.append(split)
    norm = Normalizer.fit(np.concatenate([f for f, s in zip(feats, splits) if s == 0]))
    arrays = {"version": np.array(DATASET_VERSION), "fps": np.array(30.0), "layout": np.array(json.dumps(SEED_LAYOUT.to_dict())),
              "mean": norm.mean, "std": norm.std,
              # per trial and per frame, as `data prepare` writes them (the genmm bank reads these)
              "trial_ids": np.array([f"t{i:02d}" for i in range(len(feats))]), "trial_subjects": np.array(["00"] * len(feats)),
              "trial_splits": np.array(splits, dtype=np.int8), "trial_mirrored": np.zeros(len(feats), dtype=bool),
              "trial_tags": np.array(["walk"] * len(feats)), "trial_descriptions": np.array(["synthetic sway"] * len(feats)),
              "trial_frame_offsets": np.concatenate([[0], np.cumsum([len(f) for f in feats])]),
              "features": np.concatenate(feats), "positions": np.concatenate(positions).astype(np.float32)}
    for name, (L, hop) in {"w120": (120, 60), "w128": (128, 64)}.items():
        ws, sp = [], []
        for f, s in zip(feats, splits):
            w = cut_windows(f, L, hop)
            ws.append(w)
            sp += [s] * len(w)
        arrays[f"{name}_windows"] = np.concatenate(ws)
        arrays[f"{name}_split"] = np.array(sp, dtype=np.int8)
    np.savez(path, **arrays)
    return path
