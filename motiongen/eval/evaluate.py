"""``motiongen eval``: one table comparing real motion and each model on the same metrics.

Rows: **Real** (real training windows against the real test windows: the floor any model is
measured against) and one per model (generated clips against the same real test windows). Each
metric is the mean ± 95 % interval (1.96 standard errors) over ``repeats`` draws: for a model, a new
set of ``n`` clips per repeat (seeds ``repeat * n + i``); for Real, a random subset of ``n`` training
windows per repeat. The real test reference is every 120-frame window of the test trials at hop 15
(more, overlapping windows than the hop-60 training cut, for steadier statistics).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from motiongen.errors import ValidationError
from motiongen.eval import metrics as M

WINDOW = 120
FPS = 30.0
METRICS = [
    ("fid", "FID ↓", "{:.2f}"), ("kid", "KID ↓", "{:.3f}"), ("precision", "precision ↑", "{:.2f}"), ("recall", "recall ↑", "{:.2f}"),
    ("diversity", "diversity", "{:.2f}"), ("apd", "APD (m)", "{:.3f}"), ("skating", "foot skating ↓", "{:.3f}"),
    ("penetration", "penetration (mm) ↓", "{:.1f}"), ("floating", "floating (mm)", "{:.1f}"),
    ("bone_std", "bone-length std (mm) ↓", "{:.2f}"), ("ik_residual", "IK residual (mm) ↓", "{:.3f}"),
    ("nn_dist", "NN dist. to train (m)", "{:.2f}"), ("fid_hand", "FID hand-crafted ↓", "{:.2f}"),
]
SCALE = {"penetration": 1000.0, "floating": 1000.0, "bone_std": 1000.0, "ik_residual": 1000.0}


@dataclass
class RowResult:
    name: str
    values: dict[str, list[float]] = field(default_factory=dict)
    seconds: float = 0.0

    def add(self, key, value):
        self.values.setdefault(key, []).append(float(value))

    def cell(self, key, fmt) -> str:
        v = np.array(self.values.get(key, []), dtype=np.float64) * SCALE.get(key, 1.0)
        if v.size == 0:
            return "–"
        mean = v.mean()
        half = 1.96 * v.std(ddof=1) / np.sqrt(v.size) if v.size > 1 else 0.0
        return f"{fmt.format(mean)} ± {fmt.format(half)}"


def _floored_std(x: np.ndarray) -> np.ndarray:
    """Per-dimension std, floored at 1 % of the largest: a ReLU unit that is never active on real
    windows (std 0) must not turn a generated clip's small activation into a huge z-score."""
    std = x.std(axis=0)
    return np.maximum(std, 0.01 * float(std.max()) + 1e-12)


def real_windows(dataset, split: int, hop: int) -> np.ndarray:
    """Feature positions (N, 120, 19, 3) of every window of a split's (non-mirrored) trials at ``hop``."""
    pos = dataset["positions"]
    offs = dataset["trial_frame_offsets"]
    out = []
    for k, s in enumerate(dataset["trial_splits"]):
        if s != split or bool(dataset["trial_mirrored"][k]):
            continue
        a, b = int(offs[k]), int(offs[k + 1])
        for st in range(a, b - WINDOW + 1, hop):
            out.append(pos[st:st + WINDOW])
    if not out:
        raise ValidationError(f"the dataset has no {WINDOW}-frame windows in split {split}")
    return np.stack(out).astype(np.float64)


def windows_to_features(positions: np.ndarray) -> np.ndarray:
    from motiongen.represent.features import encode

    return np.stack([encode(p, FPS) for p in positions])


def ik_residual_m(positions: np.ndarray, max_clips: int = 200) -> float:
    from motiongen.ik import IKConfig, solve
    from motiongen.mocap.canonical import default_export_skeleton

    skel = default_export_skeleton()
    errs = [float(np.mean(solve(p, skel, FPS, IKConfig(clean_feet=False)).position_error_m)) for p in positions[:max_clips]]
    return float(np.mean(errs))


def evaluate(models: list[str], data: str | Path, *, n: int = 1000, repeats: int = 10, seed: int = 0, progress: bool = True) -> tuple[list[RowResult], dict]:
    from motiongen.eval.extractor import load_extractor
    from motiongen.represent.dataset import Dataset

    ds = Dataset(data)
    extractor = load_extractor()
    test_pos = real_windows(ds, 2, hop=15)
    train_pos = real_windows(ds, 0, hop=60)
    # Extractor features are z-scored with the real training windows' statistics, so every feature
    # dimension counts alike in FID/KID/precision-recall and the numbers have a readable scale.
    raw_train = extractor.features(windows_to_features(train_pos))
    f_mean, f_std = raw_train.mean(axis=0), _floored_std(raw_train)

    def features_of(pos):
        return (extractor.features(windows_to_features(pos)) - f_mean) / f_std

    test_feat = features_of(test_pos)
    hand_train = M.kinetic_geometric_features(train_pos, FPS)
    h_mean, h_std = hand_train.mean(axis=0), _floored_std(hand_train)

    def hand_of(pos):
        return (M.kinetic_geometric_features(pos, FPS) - h_mean) / h_std

    test_hand = hand_of(test_pos)
    train_vec = M.pose_sequence_vectors(train_pos)
    info = {"test_windows": len(test_pos), "train_windows": len(train_pos), "extractor_sha256": extractor.sha256, "n": n, "repeats": repeats}
    rng = np.random.default_rng(seed)
    rows = []

    def score(row: RowResult, pos: np.ndarray, *, is_real: bool):
        """Every metric of one set of clips; the real row's memorisation figure is set once below."""
        feat = features_of(pos)
        row.add("fid", M.fid(feat, test_feat))
        row.add("kid", M.kid(feat, test_feat, seed=seed))
        p, r = M.precision_recall(test_feat, feat)
        row.add("precision", p)
        row.add("recall", r)
        row.add("diversity", M.diversity(feat, seed=seed))
        row.add("apd", M.apd_m(pos, seed=seed))
        row.add("skating", M.foot_skating_ratio(pos, FPS))
        row.add("penetration", M.foot_penetration_m(pos))
        row.add("floating", M.foot_floating_m(pos))
        row.add("bone_std", M.bone_length_std_m(pos))
        row.add("ik_residual", ik_residual_m(pos))
        if not is_real:
            row.add("nn_dist", float(np.median(M.nearest_distances(M.pose_sequence_vectors(pos), train_vec))))
        row.add("fid_hand", M.fid(hand_of(pos), test_hand))

    from tqdm import tqdm

    real = RowResult("Real (train vs test)")
    t0 = time.perf_counter()
    m = min(n, len(train_pos))
    for r in tqdm(range(repeats), desc="Real", disable=not progress):
        idx = rng.choice(len(train_pos), m, replace=False)
        score(real, train_pos[idx], is_real=True)
    real.seconds = time.perf_counter() - t0
    # The memorisation reference for real data: test windows to their nearest training window.
    real.add("nn_dist", float(np.median(M.nearest_distances(M.pose_sequence_vectors(test_pos), train_vec))))
    rows.append(real)
    from motiongen.models import load as load_model

    for name in models:
        gen = load_model(name)
        row = RowResult(name)
        t0 = time.perf_counter()
        for r in tqdm(range(repeats), desc=name, disable=not progress):
            batch = gen.sample(n, WINDOW / FPS, seed=seed + r * n)
            pos = np.asarray(batch.positions, dtype=np.float64)
            if not np.all(np.isfinite(pos)):
                raise ValidationError(f"model {name} produced NaN positions")
            score(row, pos, is_real=False)
        row.seconds = time.perf_counter() - t0
        rows.append(row)
    return rows, info


def table_markdown(rows: list[RowResult]) -> str:
    head = "| | " + " | ".join(label for _, label, _ in METRICS) + " |"
    sep = "|---" * (len(METRICS) + 1) + "|"
    lines = [head, sep]
    for row in rows:
        lines.append(f"| **{row.name}** | " + " | ".join(row.cell(k, fmt) for k, _, fmt in METRICS) + " |")
    return "\n".join(lines)
