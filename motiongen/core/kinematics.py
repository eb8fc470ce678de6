"""Forward kinematics, batched over any leading dimensions."""

from __future__ import annotations

import functools

import numpy as np

from motiongen.core import rotations as R
from motiongen.core.motion import Motion
from motiongen.core.skeleton import Skeleton


def forward(parents, local_rotations, local_translations) -> tuple[np.ndarray, np.ndarray]:
    """Global rotations and positions from local ones.

    Args:
        parents: (J,) parent indices, parents before children, ``parents[0] == -1``.
        local_rotations: (..., J, 4) xyzw, each joint in its parent's frame (root: world).
        local_translations: (..., J, 3) meters (or broadcastable, e.g. (J, 3) offsets); row 0 is the
            root's world position.
    Returns:
        (global_rotations (..., J, 4), global_positions (..., J, 3)).
    """
    parents = np.asarray(parents)
    local_rotations = np.asarray(local_rotations, dtype=np.float64)
    shape = local_rotations.shape[:-1]
    local_translations = np.broadcast_to(np.asarray(local_translations, dtype=np.float64), shape + (3,))
    J = parents.shape[0]
    g_rot = np.empty(shape + (4,))
    g_pos = np.empty(shape + (3,))
    g_rot[..., 0, :] = local_rotations[..., 0, :]
    g_pos[..., 0, :] = local_translations[..., 0, :]
    # joints of one depth at once (their parents are done): the same elementwise arithmetic as joint by
    # joint, in a few calls instead of one per joint
    for level in _depth_levels(tuple(int(p) for p in parents))[1:]:
        p = parents[level]
        g_rot[..., level, :] = R.multiply(g_rot[..., p, :], local_rotations[..., level, :])
        g_pos[..., level, :] = g_pos[..., p, :] + R.apply(g_rot[..., p, :], local_translations[..., level, :])
    return g_rot, g_pos


@functools.lru_cache(maxsize=64)
def _depth_levels(parents: tuple[int, ...]) -> list[np.ndarray]:
    """Joint indices by depth (the root's level first)."""
    depth = []
    for j, p in enumerate(parents):
        depth.append(0 if p < 0 else depth[p] + 1)
    depth = np.array(depth)
    return [np.nonzero(depth == d)[0] for d in range(int(depth.max()) + 1)]


def forward_skeleton(skeleton: Skeleton, local_rotations, root_positions) -> tuple[np.ndarray, np.ndarray]:
    """FK on a skeleton's rest offsets: rotations (..., J, 4), root_positions (..., 3)."""
    local_rotations = np.asarray(local_rotations, dtype=np.float64)
    tr = np.broadcast_to(skeleton.offsets, local_rotations.shape[:-1] + (3,)).copy()
    tr[..., 0, :] = root_positions
    return forward(skeleton.parents, local_rotations, tr)


def global_transforms(motion: Motion) -> tuple[np.ndarray, np.ndarray]:
    """(global rotations (T, J, 4), global positions (T, J, 3)) of a Motion."""
    return forward(motion.skeleton.parents, motion.rotations, motion.local_translations())


def positions(motion: Motion) -> np.ndarray:
    """(T, J, 3) world joint positions of a Motion, meters."""
    return global_transforms(motion)[1]
