"""Plausibility figures of sampled clips, computed the same way for real windows (MODELS.md).

All positions are (N, T, J, 3) meters on the 19 feature joints at ``fps``; the floor is y = 0.

* ``bone_length_std``: per clip and bone (joint -> parent), the standard deviation of its length
  over frames, averaged over bones and clips (m). Real data is not 0: the 19-joint "bones" across
  the dropped in-between joints (Hips-Spine, Spine1-Arm, ...) flex.
* ``foot_skating_ratio``: over toe joints (LeftToeBase, RightToeBase) and frame pairs where the
  toe is below 5 cm at both frames (in contact), the fraction moving faster than 0.5 m/s horizontally.
* ``mean_joint_speed``: mean over joints and frames of |p_{t+1} - p_t| * fps (m/s).
* ``nearest_distances``: per clip, the RMS per-joint distance (m) to the nearest reference clip of
  the same length (both starting at the origin facing +Z); a copy of training data gives ~0.
"""

from __future__ import annotations

import numpy as np

from motiongen.mocap.canonical import FEATURE_JOINTS

TOES = ("LeftToeBase", "RightToeBase")


def bone_length_std(positions: np.ndarray, parents) -> float:
    P = np.asarray(positions, dtype=np.float64)
    par = np.asarray(parents)
    j = np.arange(1, P.shape[2])
    lengths = np.linalg.norm(P[:, :, j] - P[:, :, par[j]], axis=-1)     # (N, T, B)
    return float(lengths.std(axis=1).mean())


def foot_skating_ratio(positions: np.ndarray, fps: float, *, height_m: float = 0.05, speed_ms: float = 0.5,
                       joints=TOES) -> float:
    P = np.asarray(positions, dtype=np.float64)[:, :, [FEATURE_JOINTS.index(n) for n in joints]]  # (N, T, F, 3)
    low = (P[:, 1:, :, 1] < height_m) & (P[:, :-1, :, 1] < height_m)
    speed = np.linalg.norm(P[:, 1:, :, [0, 2]] - P[:, :-1, :, [0, 2]], axis=-1) * fps
    n_low = int(low.sum())
    return float(((speed > speed_ms) & low).sum() / n_low) if n_low else float("nan")


def contact_fraction(positions: np.ndarray, *, height_m: float = 0.05, joints=TOES) -> float:
    P = np.asarray(positions)[:, :, [FEATURE_JOINTS.index(n) for n in joints]]
    return float((P[..., 1] < height_m).mean())


def mean_joint_speed(positions: np.ndarray, fps: float) -> float:
    P = np.asarray(positions, dtype=np.float64)
    return float((np.linalg.norm(np.diff(P, axis=1), axis=-1) * fps).mean())


def nearest_distances(samples: np.ndarray, reference: np.ndarray, *, chunk: int = 256) -> tuple[np.ndarray, np.ndarray]:
    """(distances (N,), index of the nearest reference clip (N,)); RMS per-joint distance in meters."""
    S = np.asarray(samples, dtype=np.float32)
    R = np.asarray(reference, dtype=np.float32)
    if S.shape[1:] != R.shape[1:]:
        raise ValueError(f"samples {S.shape[1:]} and reference {R.shape[1:]} clips differ in shape")
    frames_joints = S.shape[1] * S.shape[2]
    Rf = R.reshape(R.shape[0], -1)
    r2 = (Rf.astype(np.float64) ** 2).sum(1)
    dist, idx = np.empty(S.shape[0]), np.empty(S.shape[0], dtype=np.int64)
    for i in range(0, S.shape[0], chunk):
        Sf = S[i:i + chunk].reshape(-1, Rf.shape[1])
        d2 = (Sf.astype(np.float64) ** 2).sum(1)[:, None] + r2[None] - 2.0 * (Sf @ Rf.T).astype(np.float64)
        k = d2.argmin(1)
        # exact distance of the chosen one (the expansion loses precision near 0)
        exact = ((S[i:i + chunk].astype(np.float64) - R[k].astype(np.float64)) ** 2).sum(axis=(1, 2, 3))
        dist[i:i + chunk] = np.sqrt(exact / frames_joints)
        idx[i:i + chunk] = k
    return dist, idx


def summary(positions: np.ndarray, fps: float, parents) -> dict:
    P = np.asarray(positions)
    return {"clips": int(P.shape[0]), "finite": bool(np.all(np.isfinite(P))),
            "bone_length_std_m": bone_length_std(P, parents), "foot_skating_ratio": foot_skating_ratio(P, fps),
            "toe_contact_fraction": contact_fraction(P), "mean_joint_speed_ms": mean_joint_speed(P, fps)}
