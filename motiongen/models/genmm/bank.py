"""The exemplar bank of the example-based generator: real training trials, ready to be matched.

Built once from a prepared dataset (``motiongen train genmm --data data/cmu30.npz``, seconds):

1. **Retarget** every training-split trial onto the mean export skeleton that assets are written
   on: scale the trial's positions by (mean leg length / the trial's leg length), so hips height,
   stride and floor contact match that skeleton, then closed-form IK onto it and forward kinematics
   back to the 19 feature joints. Every bank frame then has rigid, identical bones, and a generated
   clip needs no proportion change at export (its IK residual is the blending's alone).
2. **Encode** the 58-D frame (docs/architecture.md §4) and **label foot contacts** (LeftFoot, LeftToeBase,
   RightFoot, RightToeBase: low and slow, with hysteresis; :func:`motiongen.ik.feet.detect_contacts`)
   as four 0/1 channels appended as the layout block ``foot_contacts``.
3. Fit the z-score normalizer on the bank frames (62 features) and the PCA basis of the coarsest
   level's patches (for the full search).

The bank is stored as tensors in the usual checkpoint format (docs/architecture.md §5): raw features (float32),
contacts and trial offsets; trial ids, subjects, tags and descriptions go in ``meta``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from motiongen.errors import ValidationError
from motiongen.mocap.canonical import FEATURE_IN_EXPORT, FEATURE_JOINTS, FOOT_JOINTS as FOOT_JOINT_NAMES
from motiongen.represent.feet import FOOT_INDEX
from motiongen.represent.features import SEED_LAYOUT, FeatureLayout, encode
from motiongen.represent.normalize import Normalizer

CONTACT_BLOCK = "foot_contacts"
#: each hand's turn relative to its forearm (LeftHand, RightHand local rotations on the export skeleton), 6-D each:
#: carried through synthesis like the contacts (blended with the patches they came in), so a clip's hands turn
#: as the real takes' did — fists, guards, gestures — though the 19 positions end at the wrists
HAND_BLOCK = "hand_turns"
BANK_LAYOUT = FeatureLayout(SEED_LAYOUT.blocks + ((CONTACT_BLOCK, len(FOOT_JOINT_NAMES)), (HAND_BLOCK, 12)))
#: the export skeleton's forearm and hand joints (left, right)
FOREARMS, HANDS = ("LeftForeArm", "RightForeArm"), ("LeftHand", "RightHand")
FOOT_FEATURE_INDEX = FOOT_INDEX
_F = {n: i for i, n in enumerate(FEATURE_JOINTS)}


@dataclass
class BankData:
    """A built bank: per-frame raw features (N, 62) float32 in BANK_LAYOUT, per-trial bookkeeping."""

    features: np.ndarray
    offsets: np.ndarray            # (K+1,) int64
    trial_ids: list[str]
    subjects: list[str]
    tags: list[str]
    descriptions: list[str]
    retarget_scale: np.ndarray     # (K,) the leg-length scale applied to each trial
    retarget_error_m: np.ndarray   # (K,) mean IK residual of the retarget (proportion differences)

    def trials(self) -> list[np.ndarray]:
        return [self.features[a:b] for a, b in zip(self.offsets[:-1], self.offsets[1:])]


def leg_length(positions: np.ndarray) -> float:
    """Mean thigh + shin length (m) of feature positions (T, 19, 3), left and right averaged."""
    P = np.asarray(positions, dtype=np.float64)
    total = 0.0
    for side in ("Left", "Right"):
        hip, knee, ankle = (P[:, _F[side + n]] for n in ("UpLeg", "Leg", "Foot"))
        total += np.linalg.norm(knee - hip, axis=-1).mean() + np.linalg.norm(ankle - knee, axis=-1).mean()
    return total / 2.0


def skeleton_leg_length(export_skeleton) -> float:
    o = export_skeleton.offsets
    return float(np.mean([np.linalg.norm(o[export_skeleton.index(s + "Leg")]) + np.linalg.norm(o[export_skeleton.index(s + "Foot")])
                          for s in ("Left", "Right")]))


def retarget(positions: np.ndarray, export_skeleton, fps: float, hands: np.ndarray | None = None):
    """Feature positions (T, 19, 3) of any CMU subject -> the same motion on ``export_skeleton``.

    Returns (positions (T, 19, 3), scale, mean IK residual m, hand turns (T, 2, 4)). The whole trial is
    scaled about the world origin (the floor stays at y = 0) by the leg-length ratio, then solved onto the
    skeleton; ``hands`` (T, 2, 4), the hands' world rotations, become their turns relative to the solved
    forearms (identity without them).
    """
    from motiongen.core.kinematics import positions as fk
    from motiongen.ik import IKConfig, solve

    from motiongen.core import rotations as R
    from motiongen.core.kinematics import forward

    scale = skeleton_leg_length(export_skeleton) / leg_length(positions)
    result = solve(np.asarray(positions, dtype=np.float64) * scale, export_skeleton, fps, IKConfig())
    m = result.motion
    turns = R.identity((m.num_frames, 2))
    if hands is not None:
        G, _ = forward(m.skeleton.parents, m.rotations, m.local_translations())
        arms = [m.skeleton.index(n) for n in FOREARMS]
        turns = R.make_continuous(R.multiply(R.inverse(G[:, arms]), np.asarray(hands, dtype=np.float64)), axis=0)
    return fk(m)[:, FEATURE_IN_EXPORT], float(scale), float(result.stats["mean_position_error_m"]), turns


def label_contacts(positions: np.ndarray, fps: float, height_m: tuple[float, float], speed_mps: float) -> np.ndarray:
    """(T, 4) bool foot contacts (FOOT_JOINTS order) of feature positions (T, 19, 3)."""
    from motiongen.ik.feet import detect_contacts

    h_ankle, h_toe = height_m
    return detect_contacts(np.asarray(positions)[:, FOOT_FEATURE_INDEX], fps, [h_ankle, h_toe, h_ankle, h_toe], speed_mps,
                           hysteresis=1.25, min_frames=3, smooth_frames=1)


def build_bank(dataset, config, *, progress: bool = False, exclude: tuple[str, ...] = ()) -> BankData:
    """The bank of a :class:`~motiongen.represent.dataset.Dataset`'s training split (mirrored copies
    skipped; ``exclude``: trial ids left out too, e.g. a kind's held-out take in the per-kind eval)."""
    from motiongen.mocap.canonical import default_export_skeleton

    skeleton = default_export_skeleton()
    fps = dataset.fps
    offs = dataset["trial_frame_offsets"]
    keep = [k for k in range(len(dataset["trial_splits"])) if int(dataset["trial_splits"][k]) == 0
            and not bool(dataset["trial_mirrored"][k]) and str(dataset["trial_ids"][k]) not in set(exclude)]
    if not keep:
        raise ValidationError(f"{dataset.path}: the dataset has no training trials")
    try:
        from tqdm import tqdm

        it = tqdm(keep, desc="exemplar bank", unit="trial", disable=not progress)
    except ImportError:  # pragma: no cover
        it = keep
    from motiongen.core import rotations as R

    feats, scales, errors = [], [], []
    has_hands = "hand_rotations" in dataset
    for k in it:
        P = dataset["positions"][offs[k]:offs[k + 1]].astype(np.float64)
        H = dataset["hand_rotations"][offs[k]:offs[k + 1]].astype(np.float64) if has_hands else None
        if P.shape[0] < 2:
            continue
        if config.retarget:
            P, scale, err, turns = retarget(P, skeleton, fps, H)
        else:
            scale, err, turns = 1.0, 0.0, R.identity((P.shape[0], 2))
        contacts = label_contacts(P, fps, config.contact_height_m, config.contact_speed_mps)
        feats.append(np.concatenate([encode(P, fps), contacts.astype(np.float64), R.to_6d(turns).reshape(len(P), 12)], axis=1))
        scales.append(scale)
        errors.append(err)
    lengths = np.array([len(f) for f in feats])
    return BankData(
        features=np.concatenate(feats).astype(np.float32), offsets=np.concatenate([[0], np.cumsum(lengths)]).astype(np.int64),
        trial_ids=[str(dataset["trial_ids"][k]) for k in keep], subjects=[str(dataset["trial_subjects"][k]) for k in keep],
        tags=[str(dataset["trial_tags"][k]) for k in keep], descriptions=[str(dataset["trial_descriptions"][k]) for k in keep],
        retarget_scale=np.array(scales), retarget_error_m=np.array(errors))


def matching_weights(config, layout: FeatureLayout = BANK_LAYOUT) -> np.ndarray:
    """(F,) per-feature weights that turn z-scores into the matching space."""
    w = np.ones(layout.width)
    w[layout.slice("local_positions")] = config.pose_weight
    w[layout.slice("root_yaw_rate")] = config.root_weight
    w[layout.slice("root_velocity_xz")] = config.root_weight
    w[layout.slice(CONTACT_BLOCK)] = config.contact_weight
    if HAND_BLOCK in layout.names():
        w[layout.slice(HAND_BLOCK)] = config.hand_weight
    return w


def fit_normalizer(bank: BankData) -> Normalizer:
    return Normalizer.fit(bank.features)
