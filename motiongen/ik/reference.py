"""Ground truth for IK checks: a full CMU motion's rotations mapped onto the 23-joint export skeleton.

Every joint frame is aligned with the world at rest (docs/architecture.md §2), so a joint's *global* rotation means
the same on the 31-joint CMU skeleton and on the export skeleton; an export joint's local rotation is
its global rotation seen from its export parent (``inverse(G_parent) * G_joint``). FK of the result on
:func:`motiongen.mocap.canonical.export_skeleton_from` reproduces the 19 feature positions exactly
(every dropped joint — lhipjoint, fingers, thumbs — is either DOF-free or below a leaf).
"""

from __future__ import annotations

import numpy as np

from motiongen.core import rotations as R
from motiongen.core.kinematics import global_transforms
from motiongen.core.motion import Motion
from motiongen.mocap.canonical import ASF_TO_BVH, EXPORT_HIERARCHY, EXPORT_JOINTS, export_skeleton_from


def export_motion(motion: Motion) -> Motion:
    """The motion of a full CMU skeleton (ASF or BVH names) on its own 23-joint export skeleton."""
    skeleton = export_skeleton_from(motion.skeleton)
    names = [ASF_TO_BVH.get(n, n) for n in motion.skeleton.names]
    g_rot, g_pos = global_transforms(motion)
    full = np.array([names.index(n) for n in EXPORT_JOINTS])
    g = g_rot[:, full]
    parents = [None if p is None else EXPORT_JOINTS.index(p) for _, p in EXPORT_HIERARCHY]
    local = np.empty_like(g)
    local[:, 0] = g[:, 0]
    for j in range(1, len(EXPORT_JOINTS)):
        local[:, j] = R.multiply(R.inverse(g[:, parents[j]]), g[:, j])
    local = R.make_continuous(local / np.linalg.norm(local, axis=-1, keepdims=True), axis=0)
    return Motion(skeleton, motion.fps, local, g_pos[:, full[0]], motion.name, dict(motion.meta))
