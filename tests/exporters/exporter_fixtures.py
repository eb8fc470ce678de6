"""Skeletons and Motions built in code for the exporter tests (no mocap files needed)."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np

from motiongen.core import Motion, Skeleton
from motiongen.core import rotations as R

# The 23-joint export skeleton (docs/architecture.md §4), rough CMU-subject geometry in meters.
EXPORT_23 = [
    ("Hips", None, (0.0, 0.0, 0.0)),
    ("LeftUpLeg", "Hips", (0.09, -0.06, 0.0)),
    ("LeftLeg", "LeftUpLeg", (0.0, -0.42, 0.0)),
    ("LeftFoot", "LeftLeg", (0.0, -0.41, 0.0)),
    ("LeftToeBase", "LeftFoot", (0.0, -0.05, 0.13)),
    ("RightUpLeg", "Hips", (-0.09, -0.06, 0.0)),
    ("RightLeg", "RightUpLeg", (0.0, -0.42, 0.0)),
    ("RightFoot", "RightLeg", (0.0, -0.41, 0.0)),
    ("RightToeBase", "RightFoot", (0.0, -0.05, 0.13)),
    ("LowerBack", "Hips", (0.0, 0.0, 0.0)),
    ("Spine", "LowerBack", (0.0, 0.12, -0.01)),
    ("Spine1", "Spine", (0.0, 0.13, 0.0)),
    ("Neck", "Spine1", (0.0, 0.12, 0.0)),
    ("Neck1", "Neck", (0.0, 0.05, 0.01)),
    ("Head", "Neck1", (0.0, 0.06, 0.0)),
    ("LeftShoulder", "Spine1", (0.02, 0.09, 0.0)),
    ("LeftArm", "LeftShoulder", (0.17, 0.0, 0.0)),
    ("LeftForeArm", "LeftArm", (0.28, 0.0, 0.0)),
    ("LeftHand", "LeftForeArm", (0.25, 0.0, 0.0)),
    ("RightShoulder", "Spine1", (-0.02, 0.09, 0.0)),
    ("RightArm", "RightShoulder", (-0.17, 0.0, 0.0)),
    ("RightForeArm", "RightArm", (-0.28, 0.0, 0.0)),
    ("RightHand", "RightForeArm", (-0.25, 0.0, 0.0)),
]

# A 31-joint skeleton with the CMU BVH conversion's names (finger/thumb leaves included).
CMU_31 = [
    ("Hips", None, (0.0, 0.0, 0.0)),
    ("LHipJoint", "Hips", (0.0, 0.0, 0.0)),
    ("LeftUpLeg", "LHipJoint", (0.09, -0.06, 0.02)),
    ("LeftLeg", "LeftUpLeg", (0.14, -0.39, 0.0)),
    ("LeftFoot", "LeftLeg", (0.14, -0.38, 0.0)),
    ("LeftToeBase", "LeftFoot", (0.0, -0.03, 0.12)),
    ("RHipJoint", "Hips", (0.0, 0.0, 0.0)),
    ("RightUpLeg", "RHipJoint", (-0.09, -0.06, 0.02)),
    ("RightLeg", "RightUpLeg", (-0.14, -0.39, 0.0)),
    ("RightFoot", "RightLeg", (-0.14, -0.38, 0.0)),
    ("RightToeBase", "RightFoot", (0.0, -0.03, 0.12)),
    ("LowerBack", "Hips", (0.0, 0.0, 0.0)),
    ("Spine", "LowerBack", (0.0, 0.12, -0.01)),
    ("Spine1", "Spine", (0.0, 0.12, 0.0)),
    ("Neck", "Spine1", (0.0, 0.0, 0.0)),
    ("Neck1", "Neck", (0.0, 0.09, 0.01)),
    ("Head", "Neck1", (0.0, 0.09, 0.0)),
    ("LeftShoulder", "Spine1", (0.0, 0.0, 0.0)),
    ("LeftArm", "LeftShoulder", (0.19, 0.04, 0.0)),
    ("LeftForeArm", "LeftArm", (0.29, 0.0, 0.0)),
    ("LeftHand", "LeftForeArm", (0.24, 0.0, 0.0)),
    ("LeftFingerBase", "LeftHand", (0.04, 0.0, 0.0)),
    ("LeftHandIndex1", "LeftFingerBase", (0.04, 0.0, 0.0)),
    ("LThumb", "LeftHand", (0.03, 0.0, 0.03)),
    ("RightShoulder", "Spine1", (0.0, 0.0, 0.0)),
    ("RightArm", "RightShoulder", (-0.19, 0.04, 0.0)),
    ("RightForeArm", "RightArm", (-0.29, 0.0, 0.0)),
    ("RightHand", "RightForeArm", (-0.24, 0.0, 0.0)),
    ("RightFingerBase", "RightHand", (-0.04, 0.0, 0.0)),
    ("RightHandIndex1", "RightFingerBase", (-0.04, 0.0, 0.0)),
    ("RThumb", "RightHand", (-0.03, 0.0, 0.03)),
]

# A small chain with awkward names (spaces, dots, leading digit) and a non-zero root rest offset.
SMALL = [
    ("root", None, (0.1, 0.9, -0.2)),
    ("spine 1", "root", (0.0, 0.3, 0.0)),
    ("1head", "spine 1", (0.0, 0.25, 0.05)),
    ("arm.L", "spine 1", (0.2, 0.1, 0.0)),
    ("hand.L", "arm.L", (0.3, 0.0, 0.0)),
]


def make_skeleton(table) -> Skeleton:
    names = [n for n, _, _ in table]
    parents = [-1 if p is None else names.index(p) for _, p, _ in table]
    return Skeleton(tuple(names), np.array(parents), np.array([o for _, _, o in table], dtype=np.float64))


def random_motion(skeleton: Skeleton, frames: int = 12, fps: float = 30.0, seed: int = 0, *,
                  translations: bool = False, large: bool = True, name: str = "clip") -> Motion:
    """A random, sign-continuous Motion. ``large`` gives rotations of any size (stress test for
    quaternion order and Euler wraps); otherwise a smooth walk-like jitter around rest."""
    rng = np.random.default_rng(seed)
    J = skeleton.num_joints
    if large:
        # smooth random rotation vectors drifting over time, big enough to cross ±180° in Euler angles
        v = np.cumsum(rng.normal(scale=0.5, size=(frames, J, 3)), axis=0)
        q = R.from_rotation_vector(v)
    else:
        q = R.from_rotation_vector(rng.normal(scale=0.3, size=(frames, J, 3)))
    q = R.make_continuous(q, axis=0)
    root = np.array([0.0, 0.95, 0.0]) + np.cumsum(rng.normal(scale=0.02, size=(frames, 3)), axis=0)
    tr = None
    if translations:
        tr = skeleton.offsets[None] + rng.normal(scale=0.03, size=(frames, J, 3))
    return Motion(skeleton, fps, q, root, name=name, meta={"seed": seed, "source_units": "meters"},
                  joint_translations=tr)


REPO = Path(__file__).resolve().parents[2]
GLTF_VALIDATOR = REPO / "node_modules" / "gltf-validator"


# --------------------------------------------------------------------------------------------------
# Khronos glTF-Validator (node) and the OpenUSD validation framework: the package's own runners

from motiongen.pipeline.validate import validate_gltf as _validate_gltf  # noqa: E402
from motiongen.pipeline.validate import validate_usd  # noqa: E402,F401


def gltf_validator_missing() -> str | None:
    if shutil.which("node") is None:
        return "node is not installed (needed for the Khronos glTF-Validator)"
    if not (GLTF_VALIDATOR / "package.json").exists():
        return f"the Khronos glTF-Validator is not installed at {GLTF_VALIDATOR} (run `npm install`)"
    return None


def validate_gltf(paths: list[Path]) -> dict[str, dict]:
    """Khronos validator reports {path: {errors, warnings, messages}} for the files (one node run)."""
    return _validate_gltf(paths, GLTF_VALIDATOR)
