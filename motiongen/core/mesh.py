"""A triangle mesh skinned to a skeleton (numpy only): what the writers store as an asset's body and what a rig's
own skinned meshes become when they cross formats (:mod:`motiongen.retarget.body`)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from motiongen.core.skeleton import Skeleton
from motiongen.errors import ValidationError


def _ro(a, dtype) -> np.ndarray:
    arr = np.ascontiguousarray(a, dtype=dtype)
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True, eq=False)
class BodyMesh:
    """A triangle mesh skinned to a skeleton.

    Attributes:
        vertices: (V, 3) float32 meters, world frame, rest pose.
        normals: (V, 3) float32 unit vertex normals.
        faces: (F, 3) int64 vertex indices, counter-clockwise seen from outside.
        joint_indices: (V, 4) int64 joint indices (into the skeleton's joint order); unused slots 0.
        joint_weights: (V, 4) float32, non-negative, each row sums to 1; unused slots 0.
    """

    vertices: np.ndarray
    normals: np.ndarray
    faces: np.ndarray
    joint_indices: np.ndarray
    joint_weights: np.ndarray

    def __post_init__(self):
        v = _ro(self.vertices, np.float32)
        n = _ro(self.normals, np.float32)
        f = _ro(self.faces, np.int64)
        ji = _ro(self.joint_indices, np.int64)
        jw = _ro(self.joint_weights, np.float32)
        V = v.shape[0] if v.ndim == 2 else -1
        if v.ndim != 2 or v.shape[1] != 3 or V == 0:
            raise ValidationError(f"vertices must have shape (V, 3) with V > 0, got {v.shape}")
        for name, arr, width in (("normals", n, 3), ("joint_indices", ji, 4), ("joint_weights", jw, 4)):
            if arr.shape != (V, width):
                raise ValidationError(f"{name} must have shape ({V}, {width}), got {arr.shape}")
        if f.ndim != 2 or f.shape[1] != 3 or f.shape[0] == 0:
            raise ValidationError(f"faces must have shape (F, 3) with F > 0, got {f.shape}")
        if f.min() < 0 or f.max() >= V:
            raise ValidationError(f"faces index vertices outside 0..{V - 1}")
        if not (np.all(np.isfinite(v)) and np.all(np.isfinite(n)) and np.all(np.isfinite(jw))):
            raise ValidationError("a BodyMesh must not contain NaN or inf")
        if np.max(np.abs(np.linalg.norm(n, axis=1) - 1.0)) > 1e-3:
            raise ValidationError("normals must be unit length")
        if ji.min() < 0:
            raise ValidationError("joint_indices must be non-negative")
        if jw.min() < 0 or np.max(np.abs(jw.sum(axis=1) - 1.0)) > 1e-5:
            raise ValidationError("joint_weights must be non-negative and sum to 1 per vertex")
        for name, arr in (("vertices", v), ("normals", n), ("faces", f), ("joint_indices", ji), ("joint_weights", jw)):
            object.__setattr__(self, name, arr)

    @property
    def num_vertices(self) -> int:
        return self.vertices.shape[0]

    def check_skeleton(self, skeleton: Skeleton) -> None:
        """Raise ValidationError if a used joint index is outside ``skeleton``'s joints."""
        used = self.joint_indices[self.joint_weights > 0]
        if used.size and used.max() >= skeleton.num_joints:
            raise ValidationError(
                f"the mesh is skinned to joint {int(used.max())}, but the skeleton has {skeleton.num_joints} joints"
            )

    def extent(self) -> np.ndarray:
        """(2, 3) float32 min and max corner of the vertices."""
        return np.stack([self.vertices.min(axis=0), self.vertices.max(axis=0)])
