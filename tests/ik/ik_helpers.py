"""Shared helpers for the IK tests: excerpt loading, synthetic poses on the export skeleton."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from motiongen.core import rotations as R
from motiongen.core.kinematics import global_transforms, positions
from motiongen.core.motion import Motion
from motiongen.ik.limbs import JOINT as _J, _rest_hinge
from motiongen.mocap.asfamc import read_amc, read_asf
from motiongen.mocap.canonical import EXPORT_JOINTS, FEATURE_IN_EXPORT, export_skeleton_from, feature_positions
from motiongen.mocap.resample import resample

DATA = Path(__file__).resolve().parents[1] / "data" / "cmu" / "asfamc"
CMU_ZIP = Path(__file__).resolve().parents[2].parent / "shared/data/cmu/cmu-mocap.zip"
EXCERPTS = (("02", "02_03"), ("49", "49_05"))
LEAVES = ("LeftToeBase", "RightToeBase", "Head", "LeftHand", "RightHand")
IN_BETWEEN = ("LowerBack", "Neck", "LeftShoulder", "RightShoulder")


def excerpt(subject: str, trial: str, fps: float | None = None) -> Motion:
    """A committed CMU excerpt (120 fps, 60 frames) as a full 31-joint Motion, optionally resampled."""
    asf = read_asf(DATA / subject / f"{subject}.asf")
    m = read_amc(DATA / subject / f"{trial}.amc", asf)
    return m if fps is None else resample(m, fps)


def subject_skeleton(subject: str = "02"):
    return export_skeleton_from(read_asf(DATA / subject / f"{subject}.asf").skeleton)


def features(motion: Motion) -> np.ndarray:
    """(T, 19, 3) feature positions of an export-skeleton motion."""
    return positions(motion)[:, FEATURE_IN_EXPORT]


def _smooth_vectors(T, n, amp, rng, freq=(0.3, 1.5), fps=30.0):
    """(T, n, 3) smooth random rotation vectors with components within +-amp."""
    t = np.arange(T)[:, None, None] / fps
    f = rng.uniform(*freq, size=(1, n, 3))
    ph = rng.uniform(0, 2 * np.pi, size=(1, n, 3))
    a = rng.uniform(0.3, 1.0, size=(1, n, 3)) * amp
    return a * np.sin(2 * np.pi * f * t + ph)


def _swing_only(rest_dir, rotvec):
    """Minimal-twist rotations that take ``rest_dir`` where ``rotvec`` would."""
    q = R.from_rotation_vector(rotvec)
    return R.between_vectors(np.broadcast_to(rest_dir, q.shape[:-1] + (3,)), R.apply(q, rest_dir))


def random_motion(skeleton, T: int, rng, *, canonical: bool = False, min_bend: float = 0.0, fps: float = 30.0,
                  max_bend: float = 2.0) -> Motion:
    """Smooth random motion with realistic joint ranges on an export skeleton.

    ``canonical=True`` leaves every unobservable DOF at the solver's minimal choice, so all rotations
    should be recovered: in-between joints at rest, leaves identity, feet and Neck1 pure swings, back
    joints without twist about the spine, knees/elbows bent at least ``min_bend`` radians.
    """
    o = skeleton.offsets
    rot = R.identity((T, len(EXPORT_JOINTS)))
    amps = {"LowerBack": 0.25, "Spine": 0.25, "Spine1": 0.25, "Neck": 0.3, "Neck1": 0.3, "Head": 0.3,
            "LeftShoulder": 0.15, "RightShoulder": 0.15, "LeftUpLeg": 0.8, "RightUpLeg": 0.8,
            "LeftFoot": 0.4, "RightFoot": 0.4, "LeftToeBase": 0.3, "RightToeBase": 0.3,
            "LeftArm": 1.0, "RightArm": 1.0, "LeftHand": 0.4, "RightHand": 0.4}
    for name, amp in amps.items():
        k = _J[name]
        v = _smooth_vectors(T, 1, amp, rng, fps=fps)[:, 0]
        if canonical:
            if name in LEAVES or name in ("LeftShoulder", "RightShoulder", "Neck"):
                continue
            if name in ("LeftFoot", "RightFoot", "Neck1", "LowerBack", "Spine"):
                child = {"LeftFoot": "LeftToeBase", "RightFoot": "RightToeBase", "Neck1": "Head",
                         "LowerBack": "Spine", "Spine": "Spine1"}[name]
                rot[:, k] = _swing_only(o[_J[child]] / np.linalg.norm(o[_J[child]]), v)
                continue
        rot[:, k] = R.from_rotation_vector(v)
    from motiongen.ik.solver import IKConfig

    cfg = IKConfig()
    for upper, lower, end, flex, lo in (("LeftUpLeg", "LeftLeg", "LeftFoot", cfg.knee_flexion, 0.0),
                                        ("RightUpLeg", "RightLeg", "RightFoot", cfg.knee_flexion, 0.0),
                                        ("LeftArm", "LeftForeArm", "LeftHand", cfg.elbow_flexion, 0.0),
                                        ("RightArm", "RightForeArm", "RightHand", cfg.elbow_flexion, 0.0)):
        _, _, h, theta0 = _rest_hinge(o[_J[lower]], o[_J[end]], flex)
        s = 0.5 + 0.5 * np.sin(2 * np.pi * rng.uniform(0.3, 1.2) * np.arange(T) / fps + rng.uniform(0, 6.3))
        bend = max(lo, min_bend) + (max_bend - max(lo, min_bend)) * s
        rot[:, _J[lower]] = R.from_axis_angle(h, bend)
    heading = rng.uniform(-np.pi, np.pi) + np.cumsum(rng.normal(scale=0.02, size=T))
    tilt = _smooth_vectors(T, 1, 0.3, rng, fps=fps)[:, 0]
    rot[:, 0] = R.multiply(R.from_axis_angle(np.array([0.0, 1.0, 0.0]), heading), R.from_rotation_vector(tilt))
    root = np.cumsum(rng.normal(scale=0.02, size=(T, 3)), axis=0) + np.array([0.0, 0.95, 0.0])
    return Motion(skeleton, fps, R.make_continuous(rot, axis=0), root)


def global_angles(a: Motion, b: Motion) -> np.ndarray:
    """(T, J) geodesic angle (rad) between the global rotations of two motions on one skeleton."""
    return R.angle_between(global_transforms(a)[0], global_transforms(b)[0])


def bend_angles(motion: Motion, lower: str) -> np.ndarray:
    """(T,) angle (rad) of a knee/elbow local rotation."""
    return R.to_axis_angle(motion.rotations[:, _J[lower]])[1]


def rot_y(deg: float) -> np.ndarray:
    return R.to_matrix(R.from_axis_angle(np.array([0.0, 1.0, 0.0]), np.radians(deg)))


__all__ = ["excerpt", "subject_skeleton", "features", "random_motion", "global_angles", "bend_angles", "rot_y",
           "EXCERPTS", "CMU_ZIP", "LEAVES", "IN_BETWEEN", "feature_positions"]
