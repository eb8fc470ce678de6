"""How alike two clips are as whole motions: the pose-sequence vector both the eval's copy test and
genmm's novelty filter use (one definition)."""

from __future__ import annotations

import numpy as np


def pose_sequence_vectors(positions: np.ndarray, *, stride: int = 4) -> np.ndarray:
    """(N, ceil(T/stride) · 19 · 3) flattened clips, each relative to its first frame's floor-projected
    root and heading: two clips of the same motion anywhere on the floor, facing anywhere, give the
    same vector. ``positions`` (N, T, 19, 3) meters; every ``stride``-th frame is kept."""
    from motiongen.represent.features import heading_angles

    p = np.asarray(positions, dtype=np.float64)
    th = heading_angles(p[:, 0])                      # (N,) heading of each clip's first frame
    c, s = np.cos(th)[:, None, None], np.sin(th)[:, None, None]
    rel = p[:, ::stride] - p[:, :1, :1] * np.array([1.0, 0.0, 1.0])
    x, y, z = rel[..., 0], rel[..., 1], rel[..., 2]
    # rotate by -heading about +Y (the inverse of features._rotate_y)
    out = np.stack([c * x - s * z, y, s * x + c * z], axis=-1)
    return out.reshape(len(p), -1)
