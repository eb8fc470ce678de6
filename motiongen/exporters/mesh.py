"""A simple skinned humanoid body for any skeleton, so every asset is visible in any viewer.

:func:`body_mesh` puts a capsule along every bone of the rest pose and a sphere on a head joint,
built with trimesh, and smooth-skins it: a bone's vertices follow the bone's joint (the parent end,
whose rotation moves the bone), blended with that joint's parent near the proximal end and with the
bone's child near the distal end, so joints bend smoothly. At most two influences are non-zero per
vertex (four slots are stored, the glTF/UsdSkel convention); weights sum to 1.

The mesh is in the rest pose, world frame, meters (the skeleton's ``rest_positions()``, root at
``offsets[0]``), faces counter-clockwise seen from outside, vertex normals unit length. It is the
"bind pose" both writers store: USD ``geomBindTransform`` is the identity, glTF vertex positions are
these.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from motiongen.core import rotations as R
from motiongen.core.skeleton import Skeleton
from motiongen.errors import ValidationError

#: fraction of a bone's length, at each end, over which weights blend into the neighbouring bone.
BLEND_ZONE = 0.25
#: capsule radii of the torso and neck bones, as fractions of the body size.
TORSO_RADIUS = 0.075
NECK_RADIUS = 0.025


from motiongen.core.mesh import BodyMesh  # noqa: E402,F401 - the type lives in core (retargeting builds them too)


def body_mesh(skeleton: Skeleton, *, segments: int = 8) -> BodyMesh:
    """The default humanoid body of ``skeleton`` (cached per skeleton and ``segments``).

    Each bone (parent joint -> joint, skipped when shorter than 0.1% of the body size) is a capsule
    of radius ``clip(0.2 * length, 0.015 * size, 0.05 * size)``, where ``size`` is the largest
    extent of the rest pose; bones on the body's midline (|x - root x| < 3% of size) are the torso
    (radius ``0.075 * size``) below the highest branching midline joint and the neck (``0.025 *
    size``) above it; a leaf joint whose name contains "head" gets a sphere of radius
    ``0.06 * size`` centred one radius beyond it along its bone. ``segments`` sets the capsules'
    resolution (around and along). A skeleton without bones gets one sphere at the root.
    """
    if int(segments) < 3:
        raise ValidationError(f"segments must be at least 3, got {segments}")
    return _body_mesh_cached(skeleton, int(segments))


@functools.lru_cache(maxsize=32)
def _body_mesh_cached(skeleton: Skeleton, segments: int) -> BodyMesh:
    import trimesh  # a required dependency, imported when the default mesh is first built

    rest = skeleton.rest_positions()
    parents = skeleton.parents
    size = float(np.max(np.ptp(rest, axis=0))) if skeleton.num_joints > 1 else 0.0
    if size < 1e-6:
        size = 1.7  # a lone joint (or coincident joints): a human-sized marker
    lengths = skeleton.bone_lengths()

    parts: list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]] = []
    torso, neck = _midline_bones(skeleton, rest, size)

    for j in range(1, skeleton.num_joints):
        p = int(parents[j])
        length = float(lengths[j])
        if length < 1e-3 * size:
            continue
        if j in torso:
            radius = TORSO_RADIUS * size
        elif j in neck:
            radius = NECK_RADIUS * size
        else:
            radius = float(np.clip(0.2 * length, 0.015 * size, 0.05 * size))
        direction = skeleton.offsets[j] / length
        part = trimesh.creation.capsule(height=length, radius=radius, count=[segments, segments])
        _place(part, direction, (rest[p] + rest[j]) / 2.0)
        verts = np.asarray(part.vertices)
        t = np.clip((verts - rest[p]) @ direction / length, 0.0, 1.0)
        grand = int(parents[p])
        w_prox = 0.5 * np.clip(1.0 - t / BLEND_ZONE, 0.0, 1.0) if grand >= 0 else np.zeros_like(t)
        w_dist = 0.5 * np.clip((t - (1.0 - BLEND_ZONE)) / BLEND_ZONE, 0.0, 1.0)
        idx = np.zeros((len(verts), 4), np.int64)
        w = np.zeros((len(verts), 4), np.float64)
        idx[:, 0] = p
        # the second slot holds whichever neighbour blends in (they never overlap: BLEND_ZONE <= 0.5)
        idx[:, 1] = np.where(w_prox > 0, max(grand, 0), np.where(w_dist > 0, j, 0))
        w[:, 1] = w_prox + w_dist
        w[:, 0] = 1.0 - w[:, 1]
        parts.append(_part_arrays(part, idx, w))

    for j in range(skeleton.num_joints):
        if "head" in skeleton.names[j].lower() and not skeleton.children(j):
            radius = 0.06 * size
            up = skeleton.offsets[j] / lengths[j] if j > 0 and lengths[j] > 1e-9 else np.array([0.0, 1.0, 0.0])
            part = trimesh.creation.icosphere(subdivisions=2, radius=radius)
            part.apply_translation(rest[j] + up * radius)
            parts.append(_rigid(part, j))

    if not parts:
        part = trimesh.creation.icosphere(subdivisions=2, radius=0.05 * size)
        part.apply_translation(rest[0])
        parts.append(_rigid(part, 0))

    vertices, normals, faces, idx, w = [], [], [], [], []
    base = 0
    for v, n, f, i, ww in parts:
        vertices.append(v)
        normals.append(n)
        faces.append(f + base)
        idx.append(i)
        w.append(ww)
        base += len(v)
    w_all = np.concatenate(w).astype(np.float32)
    w_all /= w_all.sum(axis=1, keepdims=True)
    n_all = np.concatenate(normals)
    n_all /= np.linalg.norm(n_all, axis=1, keepdims=True)
    return BodyMesh(np.concatenate(vertices), n_all, np.concatenate(faces), np.concatenate(idx), w_all)


def _midline_bones(skeleton: Skeleton, rest: np.ndarray, size: float) -> tuple[set[int], set[int]]:
    """Bones (by child joint) of the body's midline: the torso below the highest branching midline
    joint (the shoulder junction) and the neck/head chain above it."""
    mid = np.abs(rest[:, 0] - rest[0, 0]) < 0.03 * size
    branching = [j for j in range(skeleton.num_joints) if mid[j] and len(skeleton.children(j)) >= 2]
    if not branching:
        return set(), set()
    junction = max(branching, key=lambda j: rest[j, 1])
    above = set()
    for j in range(1, skeleton.num_joints):  # parents come first: one pass finds all descendants
        if int(skeleton.parents[j]) == junction or int(skeleton.parents[j]) in above:
            above.add(j)
    torso, neck = set(), set()
    for j in range(1, skeleton.num_joints):
        if mid[j] and mid[skeleton.parents[j]]:
            (neck if j in above else torso).add(j)
    return torso, neck


def _place(part, direction: np.ndarray, center: np.ndarray) -> None:
    """Rotate a +Z-aligned trimesh primitive onto ``direction`` and move its centre to ``center``."""
    m = np.eye(4)
    m[:3, :3] = R.to_matrix(R.between_vectors(np.array([0.0, 0.0, 1.0]), direction))
    m[:3, 3] = center
    part.apply_transform(m)


def _part_arrays(part, idx, w):
    normals = np.asarray(part.vertex_normals, dtype=np.float64)
    return (np.asarray(part.vertices, np.float64), normals, np.asarray(part.faces, np.int64), idx, w)


def _rigid(part, joint: int):
    V = len(part.vertices)
    idx = np.zeros((V, 4), np.int64)
    idx[:, 0] = joint
    w = np.zeros((V, 4))
    w[:, 0] = 1.0
    return _part_arrays(part, idx, w)


def skinned_vertices(body: BodyMesh, skeleton: Skeleton, global_rotations, global_positions) -> np.ndarray:
    """Linear blend skinning of ``body`` by joint world transforms: (..., V, 3) meters, float64.

    Args:
        body: the mesh, in the rest pose of ``skeleton`` (joint frames aligned with the world).
        skeleton: its skeleton (for the rest positions, i.e. the bind transforms).
        global_rotations: (..., J, 4) xyzw world rotations of the joints.
        global_positions: (..., J, 3) world positions of the joints, meters.

    A vertex ``v`` follows each influencing joint ``j`` as ``R_j (v - rest_j) + p_j``, blended by
    its weights: the meaning of the skinning both writers store, used by the tests and previews.
    """
    rest = skeleton.rest_positions()
    rot = R.to_matrix(np.asarray(global_rotations, np.float64))  # (..., J, 3, 3)
    pos = np.asarray(global_positions, np.float64)
    v = body.vertices.astype(np.float64)
    out = np.zeros(pos.shape[:-2] + v.shape)
    for k in range(4):
        j = body.joint_indices[:, k]
        w = body.joint_weights[:, k].astype(np.float64)[:, None]
        if not np.any(w):
            continue
        local = v - rest[j]  # (V, 3)
        out += w * (np.einsum("...vab,vb->...va", rot[..., j, :, :], local) + pos[..., j, :])
    return out
