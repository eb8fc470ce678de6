"""The feet of feature positions: which joints they are, and foot skating (one definition, used by
the IK's foot cleanup, the eval and the benchmarks)."""

from __future__ import annotations

import numpy as np

from motiongen.mocap.canonical import FEATURE_JOINTS, FOOT_JOINTS, TOE_JOINTS

FOOT_INDEX = np.array([FEATURE_JOINTS.index(n) for n in FOOT_JOINTS])  # in the 19 feature joints
TOE_INDEX = np.array([FEATURE_JOINTS.index(n) for n in TOE_JOINTS])
SKATE_HEIGHT_M = 0.05
SKATE_SPEED_MPS = 0.5


def skating_ratio(feet: np.ndarray, fps: float, *, height_m: float = SKATE_HEIGHT_M, speed_mps: float = SKATE_SPEED_MPS) -> float:
    """Foot skating of foot-joint world positions ``feet`` (..., T, K, 3), meters, +Y up, at ``fps``.

    The share of (foot joint, frame pair) below ``height_m`` in both frames that move faster than
    ``speed_mps`` horizontally; 0 when no foot is ever that low. A foot sliding along the floor for the
    whole clip gives 1; real walking about 0.01 (EVALUATION.md).
    """
    f = np.asarray(feet, dtype=np.float64)
    if f.shape[-3] < 2:
        return 0.0
    speed = np.linalg.norm(np.diff(f[..., [0, 2]], axis=-3), axis=-1) * fps       # (..., T-1, K)
    low = (f[..., 1:, :, 1] < height_m) & (f[..., :-1, :, 1] < height_m)
    n = int(low.sum())
    return float(((speed > speed_mps) & low).sum() / n) if n else 0.0
