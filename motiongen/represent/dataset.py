"""Training data: CMU trials -> 30 fps feature sequences -> windows, split by trial, one .npz file.

File layout (``DATASET_VERSION`` 1), all arrays in one uncompressed ``.npz``:

* ``version`` (), ``fps`` (), ``layout`` (JSON str), ``source`` (str), ``split_seed`` ()
* per trial (K): ``trial_ids``, ``trial_subjects``, ``trial_splits`` (0 train, 1 val, 2 test),
  ``trial_descriptions``, ``trial_tags`` (comma-joined), ``trial_mirrored`` (bool),
  ``trial_frame_offsets`` (K+1,) into the frame arrays
* per frame (sum of trial lengths): ``features`` (58, float32), ``positions`` (19, 3, float32 meters)
* per window setting ``w{L}`` (``w120`` hop 60 for WGAN-GP, ``w128`` hop 64 for VRNN):
  ``w120_windows`` (N, L, 58) float32 *raw* features, ``w120_trial`` (N,) trial index,
  ``w120_start`` (N,) start frame, ``w120_split`` (N,)
* ``mean`` / ``std`` (58,): the normalizer fitted on the training split's frames
* ``export_offsets`` (23, 3): the mean export skeleton of the subjects read; ``subject_ids`` and
  ``subject_export_offsets`` (S, 23, 3) per subject (ASF subjects only)
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from motiongen.core.skeleton import Skeleton
from motiongen.errors import MotiongenError, ValidationError
from motiongen.mocap.canonical import (export_skeleton_from, feature_positions, hand_world_rotations, mirror_feature_positions,
                                      mirror_hand_rotations)
from motiongen.mocap.resample import resample
from motiongen.mocap.sources import Source, find_trials, load_trial, read_index
from motiongen.represent.features import SEED_LAYOUT, encode
from motiongen.represent.normalize import Normalizer, window_starts

DATASET_VERSION = 1
from motiongen.core import TRAIN_FPS  # noqa: E402,F401 - the one 30-fps constant (re-exported)
WINDOW_SETTINGS = {"w120": (120, 60), "w128": (128, 64)}
SPLIT_NAMES = ("train", "val", "test")


def split_trials(trial_ids: list[str], fractions=(0.8, 0.1, 0.1), seed: int = 0, frames: dict[str, int] | None = None) -> dict[str, int]:
    """Deterministic split by trial: order trials by SHA-256 of (seed, id), cut by the fractions.

    With ``frames`` (trial id -> frame count) the fractions are of frames rather than of trials.
    """
    if abs(sum(fractions) - 1.0) > 1e-9 or any(f < 0 for f in fractions):
        raise ValidationError(f"split fractions must be non-negative and sum to 1, got {fractions}")
    ordered = sorted(trial_ids, key=lambda t: hashlib.sha256(f"{seed}:{t}".encode()).hexdigest())
    weights = np.ones(len(ordered)) if frames is None else np.array([float(frames[t]) for t in ordered])
    # Each trial goes to the split in which the middle of its share of the (frame-weighted) total falls,
    # so splits get the requested share of frames (and so of windows), not just of trial count.
    mid = (np.cumsum(weights) - 0.5 * weights) / weights.sum()
    edges = np.cumsum(fractions)
    return {t: int(min(np.searchsorted(edges, m, side="right"), 2)) for t, m in zip(ordered, mid)}


@dataclass
class PrepareReport:
    trials_read: int = 0
    frames_30fps: int = 0
    failures: list[tuple[str, str]] = field(default_factory=list)
    by_format: dict[str, int] = field(default_factory=dict)
    windows: dict[str, dict[str, int]] = field(default_factory=dict)

    def summary(self) -> str:
        lines = [f"trials read: {self.trials_read} ({', '.join(f'{k}: {v}' for k, v in sorted(self.by_format.items()))}); "
                 f"failed: {len(self.failures)}; frames at 30 fps: {self.frames_30fps}"]
        for name, err in self.failures:
            lines.append(f"  skipped {name}: {err}")
        for w, counts in self.windows.items():
            lines.append(f"  windows {w}: " + ", ".join(f"{s} {counts.get(s, 0)}" for s in SPLIT_NAMES))
        return "\n".join(lines)


def split_subjects(trials: list[tuple[str, str]], fractions=(0.8, 0.1, 0.1), seed: int = 0,
                   frames: dict[str, int] | None = None) -> dict[str, int]:
    """Deterministic split by subject (``trials``: (trial id, subject) pairs): every trial of a subject goes to
    the subject's split, subjects ordered and cut as :func:`split_trials` orders and cuts trials (by frames),
    so the validation and test splits hold people the training split has never seen."""
    subjects = sorted({s for _, s in trials})
    per_subject = {s: sum((frames or {}).get(t, 1) for t, ss in trials if ss == s) for s in subjects}
    by_subject = split_trials(subjects, fractions, seed, frames=per_subject)
    return {t: by_subject[s] for t, s in trials}


def prepare(source: str | Path, out: str | Path, *, index: str | Path | None = None, mirror: bool = False,
            split_seed: int = 0, fractions=(0.8, 0.1, 0.1), prefer: str = "amc", limit: int | None = None,
            progress: bool = True, split_by: str = "trial") -> PrepareReport:
    """Read every trial of a CMU folder or zip, and write the dataset ``out`` (.npz) atomically.

    ``split_by``: "trial" (trials are dealt to train/val/test) or "subject" (people are: the held-out
    splits hold subjects the training split never saw)."""
    if split_by not in ("trial", "subject"):
        raise ValidationError(f"split_by must be 'trial' or 'subject', got {split_by!r}")
    src = Source(source)
    if index is None:
        for cand in (Path(source).parent / "subset.tsv", Path(source) / "subset.tsv"):
            if cand.is_file():
                index = cand
                break
    idx = read_index(index) if index is not None else None
    trials = find_trials(src, idx)
    if limit is not None:
        trials = trials[:limit]
    if not trials:
        raise ValidationError(f"no .amc or .bvh trials found in {source}")
    report = PrepareReport()
    cache: dict = {}
    seqs: list[tuple[str, str, np.ndarray, np.ndarray, str, str]] = []
    subject_skels: dict[str, Skeleton] = {}
    try:
        from tqdm import tqdm

        it = tqdm(trials, desc="reading trials", unit="trial", disable=not progress)
    except ImportError:  # pragma: no cover
        it = trials
    for t in it:
        try:
            motion = load_trial(src, t, prefer=prefer, asf_cache=cache)
            m30 = resample(motion, TRAIN_FPS)
            P = feature_positions(m30)
            F = encode(P, TRAIN_FPS)
            H = hand_world_rotations(m30)
        except (MotiongenError, ValueError) as e:
            report.failures.append((t.trial_id, str(e)))
            continue
        fmt = motion.meta["format"]
        report.by_format[fmt] = report.by_format.get(fmt, 0) + 1
        if fmt == "amc" and t.subject not in subject_skels:
            subject_skels[t.subject] = export_skeleton_from(motion.skeleton)
        info = t.info
        seqs.append((t.trial_id, t.subject, F, P, info.description if info else "", ",".join(info.tags) if info else "", H))
    src.close()
    if not seqs:
        raise ValidationError(f"no trial in {source} could be read; first error: {report.failures[0][1] if report.failures else '-'}")
    frame_counts = {s[0]: s[2].shape[0] for s in seqs}
    if split_by == "subject":
        splits = split_subjects([(s[0], s[1]) for s in seqs], fractions, split_seed, frames=frame_counts)
    else:
        splits = split_trials([s[0] for s in seqs], fractions, split_seed, frames=frame_counts)
    rows = []
    for tid, subj, F, P, desc, tags, H in seqs:
        rows.append((tid, subj, splits[tid], F, P, desc, tags, False, H))
        if mirror and splits[tid] == 0:
            Pm = mirror_feature_positions(P)
            rows.append((tid + "_mirror", subj, 0, encode(Pm, TRAIN_FPS), Pm, desc, tags, True, mirror_hand_rotations(H)))
    report.trials_read = len(seqs)
    report.frames_30fps = int(sum(r[3].shape[0] for r in rows if not r[7]))
    lengths = np.array([r[3].shape[0] for r in rows])
    offsets = np.concatenate([[0], np.cumsum(lengths)])
    features = np.concatenate([r[3] for r in rows]).astype(np.float32)
    positions = np.concatenate([r[4] for r in rows]).astype(np.float32)
    hands = np.concatenate([r[8] for r in rows]).astype(np.float32)   # (N, 2, 4) the hands' world rotations
    trial_splits = np.array([r[2] for r in rows], dtype=np.int8)
    train_frames = np.concatenate([r[3] for r in rows if r[2] == 0])
    norm = Normalizer.fit(train_frames)
    arrays = {
        "version": np.array(DATASET_VERSION), "fps": np.array(TRAIN_FPS), "layout": np.array(json.dumps(SEED_LAYOUT.to_dict())),
        "source": np.array(str(source)), "split_seed": np.array(split_seed), "split_by": np.array(split_by),
        "trial_ids": np.array([r[0] for r in rows]), "trial_subjects": np.array([r[1] for r in rows]),
        "trial_splits": trial_splits, "trial_descriptions": np.array([r[5] for r in rows]),
        "trial_tags": np.array([r[6] for r in rows]), "trial_mirrored": np.array([r[7] for r in rows]),
        "trial_frame_offsets": offsets, "features": features, "positions": positions, "hand_rotations": hands,
        "mean": norm.mean, "std": norm.std,
    }
    for name, (length, hop) in WINDOW_SETTINGS.items():
        w_trial, w_start = [], []
        for k, L in enumerate(lengths):
            for s in window_starts(int(L), length, hop):
                w_trial.append(k)
                w_start.append(int(s))
        w_trial = np.array(w_trial, dtype=np.int64)
        w_start = np.array(w_start, dtype=np.int64)
        frame_idx = offsets[w_trial][:, None] + w_start[:, None] + np.arange(length)[None, :]
        arrays[f"{name}_windows"] = features[frame_idx] if len(w_trial) else np.zeros((0, length, features.shape[1]), np.float32)
        arrays[f"{name}_trial"] = w_trial
        arrays[f"{name}_start"] = w_start
        arrays[f"{name}_split"] = trial_splits[w_trial] if len(w_trial) else np.zeros(0, np.int8)
        report.windows[name] = {SPLIT_NAMES[s]: int(np.sum(arrays[f"{name}_split"] == s)) for s in range(3)}
    if subject_skels:
        subj = sorted(subject_skels)
        arrays["subject_ids"] = np.array(subj)
        arrays["subject_export_offsets"] = np.stack([subject_skels[s].offsets for s in subj])
        arrays["export_offsets"] = arrays["subject_export_offsets"].mean(axis=0)
    _atomic_savez(out, arrays)
    return report


def _atomic_savez(out: str | Path, arrays: dict):
    from motiongen.fileio import atomic_output

    with atomic_output(out, suffix=".npz") as tmp:
        np.savez(tmp, **arrays)


class Dataset:
    """A prepared dataset file, read with ``allow_pickle=False``."""

    def __init__(self, path: str | Path):
        self.path = Path(path)
        try:
            self._npz = np.load(self.path, allow_pickle=False)
        except (OSError, ValueError) as e:
            raise ValidationError(f"{self.path}: not a motiongen dataset ({e})") from None
        version = int(self._npz["version"]) if "version" in self._npz else None
        if version != DATASET_VERSION:
            raise ValidationError(f"{self.path}: dataset version {version}, expected {DATASET_VERSION}; run `motiongen data prepare` again")
        self.fps = float(self._npz["fps"])
        self.normalizer = Normalizer(self._npz["mean"], self._npz["std"])

    def __getitem__(self, key):
        return self._npz[key]

    def __contains__(self, key):
        return key in self._npz.files

    def windows(self, setting: str, split: str | int) -> np.ndarray:
        """Raw (un-normalized) windows (N, L, 58) float32 of a split ("train", "val", "test")."""
        s = SPLIT_NAMES.index(split) if isinstance(split, str) else int(split)
        if f"{setting}_windows" not in self._npz.files:
            raise ValidationError(f"{self.path}: no window setting {setting!r}; has {sorted(WINDOW_SETTINGS)}")
        sel = self._npz[f"{setting}_split"] == s
        return self._npz[f"{setting}_windows"][sel]

    def window_positions(self, setting: str, split: str | int) -> np.ndarray:
        """Feature positions (N, L, 19, 3) of the windows of a split (world frame, as captured)."""
        s = SPLIT_NAMES.index(split) if isinstance(split, str) else int(split)
        sel = self._npz[f"{setting}_split"] == s
        length = self._npz[f"{setting}_windows"].shape[1]
        offs = self._npz["trial_frame_offsets"]
        idx = offs[self._npz[f"{setting}_trial"][sel]][:, None] + self._npz[f"{setting}_start"][sel][:, None] + np.arange(length)
        return self._npz["positions"][idx]

    def export_skeleton(self) -> Skeleton:
        from motiongen.mocap.canonical import default_export_skeleton

        base = default_export_skeleton()
        if "export_offsets" in self._npz.files:
            return base.with_offsets(self._npz["export_offsets"])
        return base
