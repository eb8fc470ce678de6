"""``motiongen eval``: real motion and every model, as exported, on the same tables.

Rows:

* **Real (train vs test)**: real training windows against the real test windows — the floor any
  model is measured against.
* **Real, as exported**: the same training windows after the export path (IK onto the mean export
  skeleton, foot cleanup): what the pipeline itself changes.
* one row per model and projection setting: ``n`` generated 4-s clips per repeat (seeds
  ``seed + repeat·n + i``), **as exported** (IK onto the mean export skeleton with the foot cleanup
  and grounding that ``motiongen export`` applies, then forward kinematics back to the 19 feature
  joints), against the same real test windows. Seed models (wgan-gp, vrnn) get a row without and
  one with projection onto the genmm bank (``→ genmm``).

Each cell is the mean ± a 95 % interval (1.96 standard errors) over ``repeats``. Copying figures
compare with the training trials retargeted onto the mean skeleton (the space exported clips live
in); see :func:`copy_reference` and the columns' notes in EVALUATION.md.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from motiongen.errors import ValidationError
from motiongen.eval import metrics as M

WINDOW = 120
from motiongen.core import TRAIN_FPS as FPS  # noqa: E402 - the one 30-fps constant
COPY_HOP = 3          # reference windows for the near-copy test: every 3rd frame of the training trials
VERBATIM_CLIPS = 200  # clips per row (first repeat) for the per-frame verbatim-run search

TABLES = {
    "Distribution (learned and hand-crafted features)": [
        ("fid", "FID ↓", "{:.2f}"), ("kid", "KID ↓", "{:.3f}"), ("precision", "precision ↑", "{:.2f}"),
        ("recall", "recall ↑", "{:.2f}"), ("diversity", "diversity", "{:.2f}"), ("apd", "APD (m)", "{:.3f}"),
        ("fid_hand", "FID hand-crafted ↓", "{:.2f}"),
    ],
    "Motion and feet": [
        ("jitter", "jitter (accel. / real)", "{:.2f}"), ("jerk", "jerk / real", "{:.2f}"),
        ("skating", "foot skating ↓", "{:.3f}"), ("toe_contact", "toe contact share", "{:.2f}"),
        ("penetration", "penetration (mm) ↓", "{:.1f}"), ("floating", "floating (mm)", "{:.1f}"),
        ("bone_std_raw", "bone-length std before IK (mm)", "{:.2f}"), ("bone_std", "bone-length std as exported (mm)", "{:.2f}"),
        ("ik_residual", "IK residual (mm) ↓", "{:.2f}"),
    ],
    "Copying (against the retargeted training trials)": [
        ("nn_dist", "NN dist. to train (m)", "{:.2f}"), ("near_copies", "near copies ↓", "{:.3f}"),
        ("verbatim_median", "longest verbatim run, median (s)", "{:.2f}"),
        ("verbatim_max", "longest verbatim run, max (s)", "{:.2f}"),
    ],
}
METRICS = [m for cols in TABLES.values() for m in cols]
SCALE = {"penetration": 1000.0, "floating": 1000.0, "bone_std": 1000.0, "bone_std_raw": 1000.0, "ik_residual": 1000.0}


@dataclass
class RowResult:
    name: str
    values: dict[str, list[float]] = field(default_factory=dict)
    seconds: float = 0.0

    def add(self, key, value):
        self.values.setdefault(key, []).append(float(value))

    def mean(self, key) -> float:
        return float(np.mean(self.values[key])) if self.values.get(key) else float("nan")

    def cell(self, key, fmt) -> str:
        v = np.array(self.values.get(key, []), dtype=np.float64) * SCALE.get(key, 1.0)
        if v.size == 0:
            return "–"
        mean = v.mean()
        if v.size == 1:
            return fmt.format(mean)
        half = 1.96 * v.std(ddof=1) / np.sqrt(v.size)
        return f"{fmt.format(mean)} ± {fmt.format(half)}"


def _floored_std(x: np.ndarray) -> np.ndarray:
    """Per-dimension std, floored at 1 % of the largest: a ReLU unit that is never active on real
    windows (std 0) must not turn a generated clip's small activation into a huge z-score."""
    std = x.std(axis=0)
    return np.maximum(std, 0.01 * float(std.max()) + 1e-12)


def trial_positions(dataset, split: int) -> list[tuple[int, np.ndarray]]:
    """(trial index, positions (T, 19, 3)) of a split's non-mirrored trials."""
    pos = dataset["positions"]
    offs = dataset["trial_frame_offsets"]
    return [(k, pos[offs[k]:offs[k + 1]].astype(np.float64)) for k, s in enumerate(dataset["trial_splits"])
            if s == split and not bool(dataset["trial_mirrored"][k])]


def cut_windows(trials: list[np.ndarray], hop: int, length: int = WINDOW) -> np.ndarray:
    out = [t[s:s + length] for t in trials for s in range(0, len(t) - length + 1, hop)]
    if not out:
        raise ValidationError(f"no {length}-frame windows in these trials")
    return np.stack(out)


def real_windows(dataset, split: int, hop: int) -> np.ndarray:
    """Feature positions (N, 120, 19, 3) of every window of a split's (non-mirrored) trials at ``hop``."""
    return cut_windows([p for _, p in trial_positions(dataset, split)], hop)


def windows_to_features(positions: np.ndarray) -> np.ndarray:
    from motiongen.represent.features import encode

    return np.stack([encode(p, FPS) for p in positions])


@dataclass
class Exported:
    """Clips as ``motiongen export`` writes them: feature positions (N, T, 19, 3), each clip's mean IK
    residual (N,) m, and the bone-length std of the written 23-joint skeleton (m; 0 = rigid)."""

    positions: np.ndarray
    residual_m: np.ndarray
    bone_std_m: float


def exported(positions: np.ndarray, contacts: np.ndarray | None = None, config=None) -> Exported:
    """What ``motiongen export`` writes, back as feature positions (see :class:`Exported`).

    IK onto the shipped mean export skeleton with the default foot cleanup (contacts as the
    generator gave them, else detected) and grounding, then forward kinematics.
    """
    from motiongen.core.kinematics import positions as fk
    from motiongen.ik import IKConfig, solve
    from motiongen.mocap.canonical import FEATURE_IN_EXPORT, default_export_skeleton

    skel = default_export_skeleton()
    cfg = IKConfig(clean_feet=True) if config is None else config
    out, res, bones = [], [], []
    child = np.arange(1, skel.num_joints)
    for k, p in enumerate(positions):
        r = solve(p, skel, FPS, cfg, contacts=None if contacts is None else contacts[k])
        X = fk(r.motion)
        out.append(X[:, FEATURE_IN_EXPORT])
        res.append(float(np.mean(r.position_error_m)))
        bones.append(float(np.linalg.norm(X[:, child] - X[:, skel.parents[child]], axis=-1).std(axis=0).mean()))
    return Exported(np.stack(out), np.array(res), float(np.mean(bones)))


@dataclass
class CopyReference:
    """The training trials retargeted onto the mean export skeleton, as windows and as frames."""

    window_vectors: np.ndarray     # (W, D) pose_sequence_vectors of every COPY_HOP-th window
    frame_poses: np.ndarray        # (R, 55) local poses of every training frame
    frame_trial: np.ndarray        # (R,)
    frame_index: np.ndarray        # (R,)
    threshold_m: float             # 5th percentile of the retargeted test windows' NN distance
    test_windows: np.ndarray       # retargeted test windows (hop 15), for the Real rows


def copy_reference(dataset) -> CopyReference:
    from motiongen.mocap.canonical import default_export_skeleton
    from motiongen.models.genmm.bank import retarget

    skel = default_export_skeleton()
    train = [retarget(p, skel, FPS)[0] for _, p in trial_positions(dataset, 0)]
    test = [retarget(p, skel, FPS)[0] for _, p in trial_positions(dataset, 2)]
    vec = M.pose_sequence_vectors(cut_windows(train, COPY_HOP))
    poses = np.concatenate([M.local_poses(t[None], FPS)[0] for t in train])
    trial = np.concatenate([np.full(len(t), i) for i, t in enumerate(train)])
    index = np.concatenate([np.arange(len(t)) for t in train])
    test_w = cut_windows(test, 15)
    d = M.nearest_distances(M.pose_sequence_vectors(test_w), vec)
    return CopyReference(vec, poses, trial, index, float(np.percentile(d, 5)), test_w)


class Scorer:
    """The real references of a dataset, and :meth:`score` for one set of clips (every table column)."""

    def __init__(self, data: str | Path, *, seed: int = 0):
        from motiongen.eval.extractor import load_extractor
        from motiongen.represent.dataset import Dataset

        self.dataset = ds = Dataset(data)
        self.seed = seed
        self.extractor = load_extractor()
        self.test_pos = real_windows(ds, 2, hop=15)
        self.train_pos = real_windows(ds, 0, hop=60)
        # Extractor features are z-scored with the real training windows' statistics, so every feature
        # dimension counts alike in FID/KID/precision-recall and the numbers have a readable scale.
        raw_train = self.extractor.features(windows_to_features(self.train_pos))
        self.f_mean, self.f_std = raw_train.mean(axis=0), _floored_std(raw_train)
        self.test_feat = self.features_of(self.test_pos)
        hand_train = M.kinetic_geometric_features(self.train_pos, FPS)
        self.h_mean, self.h_std = hand_train.mean(axis=0), _floored_std(hand_train)
        self.test_hand = self.hand_of(self.test_pos)
        self.accel_real = M.mean_joint_acceleration(self.test_pos, FPS)
        self.jerk_real = M.mean_joint_jerk(self.test_pos, FPS)
        self.ref = copy_reference(ds)

    def features_of(self, pos):
        return (self.extractor.features(windows_to_features(pos)) - self.f_mean) / self.f_std

    def hand_of(self, pos):
        return (M.kinetic_geometric_features(pos, FPS) - self.h_mean) / self.h_std

    def verbatim_runs_s(self, pos: np.ndarray) -> np.ndarray:
        ref = self.ref
        return M.longest_verbatim_runs(M.local_poses(pos, FPS), ref.frame_poses, ref.frame_trial, ref.frame_index) / FPS

    def score(self, row: RowResult, clips, *, raw=None, verbatim: bool = False):
        """Add every metric of ``clips`` to ``row``: an :class:`Exported` (clips as written) or positions
        (N, 120, 19, 3); ``raw``: the clips before IK."""
        seed = self.seed
        pos = clips.positions if isinstance(clips, Exported) else clips
        feat = self.features_of(pos)
        row.add("fid", M.fid(feat, self.test_feat))
        row.add("kid", M.kid(feat, self.test_feat, seed=seed))
        p, r = M.precision_recall(self.test_feat, feat)
        row.add("precision", p)
        row.add("recall", r)
        row.add("diversity", M.diversity(feat, seed=seed))
        row.add("apd", M.apd_m(pos, seed=seed))
        row.add("fid_hand", M.fid(self.hand_of(pos), self.test_hand))
        row.add("jitter", M.mean_joint_acceleration(pos, FPS) / self.accel_real)
        row.add("jerk", M.mean_joint_jerk(pos, FPS) / self.jerk_real)
        row.add("skating", M.foot_skating_ratio(pos, FPS))
        row.add("toe_contact", M.toe_contact_share(pos))
        row.add("penetration", M.foot_penetration_m(pos))
        row.add("floating", M.foot_floating_m(pos))
        if isinstance(clips, Exported):  # the bones of the written 23-joint skeleton, and the IK residual
            row.add("bone_std", clips.bone_std_m)
            row.add("ik_residual", float(np.mean(clips.residual_m)))
        if raw is not None:
            row.add("bone_std_raw", M.bone_length_std_m(raw))
        dist = M.nearest_distances(M.pose_sequence_vectors(pos), self.ref.window_vectors)
        row.add("nn_dist", float(np.median(dist)))
        row.add("near_copies", float(np.mean(dist < self.ref.threshold_m)))
        if verbatim:
            runs = self.verbatim_runs_s(pos[:VERBATIM_CLIPS])
            row.add("verbatim_median", float(np.median(runs)))
            row.add("verbatim_max", float(np.max(runs)))

    def real_rows(self, n: int, repeats: int, progress: bool = False) -> list[RowResult]:
        """The two Real rows (see the module doc)."""
        from tqdm import tqdm

        rng = np.random.default_rng(self.seed)
        real = RowResult("Real (train vs test)")
        t0 = time.perf_counter()
        m = min(n, len(self.train_pos))
        for _ in tqdm(range(repeats), desc="Real", disable=not progress):
            idx = rng.choice(len(self.train_pos), m, replace=False)
            self.score(real, self.train_pos[idx], raw=self.train_pos[idx])
        # Copying of real motion: the held-out test windows (retargeted like the reference) against the training trials.
        for key in ("nn_dist", "near_copies"):
            real.values.pop(key, None)
        d = M.nearest_distances(M.pose_sequence_vectors(self.ref.test_windows), self.ref.window_vectors)
        real.add("nn_dist", float(np.median(d)))
        real.add("near_copies", float(np.mean(d < self.ref.threshold_m)))
        runs = self.verbatim_runs_s(self.ref.test_windows)
        real.add("verbatim_median", float(np.median(runs)))
        real.add("verbatim_max", float(np.max(runs)))
        real.seconds = time.perf_counter() - t0
        t0 = time.perf_counter()
        real_x = RowResult("Real, as exported")
        self.score(real_x, exported(self.train_pos), raw=self.train_pos, verbatim=True)
        real_x.seconds = time.perf_counter() - t0
        return [real, real_x]


def evaluate(models: list[str], data: str | Path, *, n: int = 1000, repeats: int = 10, seed: int = 0,
             projection: tuple[bool, ...] = (False, True), progress: bool = True) -> tuple[list[RowResult], dict]:
    """The evaluation rows (see the module doc) and an info dict for the caption."""
    from tqdm import tqdm

    from motiongen.models import load as load_model

    scorer = Scorer(data, seed=seed)
    ref = scorer.ref
    info = {"test_windows": len(scorer.test_pos), "train_windows": len(scorer.train_pos),
            "extractor_sha256": scorer.extractor.sha256, "n": n, "repeats": repeats,
            "copy_threshold_m": ref.threshold_m, "copy_windows": len(ref.window_vectors)}
    rows = scorer.real_rows(n, repeats, progress)
    from motiongen.clips.request import PROJECTOR_MODEL

    projector = None
    for name in models:
        gen = load_model(name)
        settings = (False,) if gen.example_based else projection
        for project in settings:
            if project and projector is None:
                projector = load_model(PROJECTOR_MODEL)
            row = RowResult(f"{name} → {PROJECTOR_MODEL}" if project else name)
            t0 = time.perf_counter()
            for r in tqdm(range(repeats), desc=row.name, disable=not progress):
                batch = gen.sample(n, WINDOW / FPS, seed=seed + r * n)
                if project:
                    batch = projector.project(batch)
                if not np.all(np.isfinite(batch.positions)):
                    raise ValidationError(f"model {name} produced NaN positions")
                scorer.score(row, exported(batch.positions, batch.contacts), raw=batch.positions, verbatim=(r == 0))
            row.seconds = time.perf_counter() - t0
            rows.append(row)
    return rows, info


def table_markdown(rows: list[RowResult]) -> str:
    parts = []
    for title, cols in TABLES.items():
        head = "| | " + " | ".join(label for _, label, _ in cols) + " |"
        sep = "|---" * (len(cols) + 1) + "|"
        lines = [f"**{title}**", "", head, sep]
        for row in rows:
            lines.append(f"| **{row.name}** | " + " | ".join(row.cell(k, fmt) for k, _, fmt in cols) + " |")
        parts.append("\n".join(lines))
    return "\n\n".join(parts)
