"""Core types and math (numpy only; no torch, no pxr).

Conventions (docs/architecture.md §2), stated once here and in :mod:`motiongen.core.rotations`:

* axes: right-handed, +Y up, the character faces +Z at rest, +X is its left (glTF's convention);
* units: meters, seconds, radians; inches/degrees only inside readers and writers;
* quaternions: xyzw, unit, sign-continuous over time;
* matrices: column vectors (``x' = R @ x``) in row-major numpy arrays;
* joint order: parents before children, root at index 0;
* rest pose: joint frames aligned with the world axes, offsets carry the geometry;
* time: frame i is at ``t = i / fps``, duration ``num_frames / fps``; the models work at
  :data:`TRAIN_FPS` (30), the rate of the prepared data.
"""

#: The frame rate of the prepared training data and of every generator's output (frames per second).
TRAIN_FPS = 30.0

from motiongen.core import rotations
from motiongen.core.kinematics import forward, forward_skeleton, global_transforms, positions
from motiongen.core.motion import Motion, PositionBatch
from motiongen.core.skeleton import Skeleton

__all__ = ["TRAIN_FPS", "Skeleton", "Motion", "PositionBatch", "rotations", "forward", "forward_skeleton", "global_transforms", "positions"]
