"""The default body mesh: skinning weights, normals, rest pose."""

from __future__ import annotations

import numpy as np
import pytest

import trimesh  # noqa: F401 - a required dependency: a missing one fails, never skips

from motiongen.core import Skeleton, global_transforms  # noqa: E402
from motiongen.core import rotations as R  # noqa: E402
from motiongen.errors import ValidationError  # noqa: E402
from motiongen.exporters.mesh import BodyMesh, body_mesh, skinned_vertices  # noqa: E402


@pytest.mark.parametrize("name", ["small", "export23", "cmu31"])
def test_weights_and_normals(skeletons, name):
    sk = skeletons[name]
    body = body_mesh(sk)
    V = body.num_vertices
    assert body.vertices.shape == (V, 3) and body.vertices.dtype == np.float32
    assert body.joint_indices.shape == (V, 4) and body.joint_weights.shape == (V, 4)
    assert ((body.joint_weights > 0).sum(axis=1) <= 4).all()
    assert (body.joint_weights >= 0).all()
    np.testing.assert_allclose(body.joint_weights.sum(axis=1), 1.0, atol=1e-6)
    np.testing.assert_allclose(np.linalg.norm(body.normals, axis=1), 1.0, atol=1e-5)
    assert body.joint_indices.max() < sk.num_joints
    assert body.faces.max() < V and body.faces.shape[1] == 3
    # every influence of a vertex is a distinct joint
    for k in range(1, 4):
        used = body.joint_weights[:, k] > 0
        assert not (body.joint_indices[used, k] == body.joint_indices[used, 0]).any()


def test_mesh_surrounds_the_rest_pose(skeletons):
    sk = skeletons["export23"]
    body = body_mesh(sk)
    rest = sk.rest_positions()
    lo, hi = body.extent()
    assert (lo <= rest.min(axis=0)).all() and (hi >= rest.max(axis=0)).all()
    # the head sphere sits above the Head joint
    assert hi[1] > rest[sk.index("Head"), 1] + 0.1


def test_outward_normals(skeletons):
    """Normals point away from the bone they belong to (faces wound counter-clockwise outside)."""
    body = body_mesh(skeletons["small"])
    tri = body.vertices[body.faces].astype(np.float64)
    face_n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    vert_n = body.normals[body.faces].mean(axis=1)
    agree = np.sum(face_n * vert_n, axis=1)
    assert (agree[np.linalg.norm(face_n, axis=1) > 1e-12] > 0).mean() > 0.99


def test_joint_blend_is_smooth(skeletons):
    """Vertices near a joint are shared between the bone's joint and its neighbour."""
    sk = skeletons["export23"]
    body = body_mesh(sk)
    knee = sk.index("LeftLeg")
    k = sk.rest_positions()[knee]
    near = (np.abs(body.vertices[:, 1] - k[1]) < 0.03) & (np.linalg.norm(body.vertices[:, [0, 2]] - k[[0, 2]], axis=1) < 0.15)
    assert near.sum() > 4
    influences = set(body.joint_indices[near][body.joint_weights[near] > 0].tolist())
    assert {sk.index("LeftUpLeg"), knee} <= influences


def test_rest_pose_skinning_is_identity(skeletons):
    sk = skeletons["cmu31"]
    body = body_mesh(sk)
    q = R.identity((sk.num_joints,))
    from motiongen.core import forward_skeleton

    g_rot, g_pos = forward_skeleton(sk, q, sk.offsets[0])
    np.testing.assert_allclose(skinned_vertices(body, sk, g_rot, g_pos), body.vertices, atol=1e-6)


def test_skinning_moves_vertices_with_their_bone(skeletons, motion):
    body = body_mesh(motion.skeleton)
    g_rot, g_pos = global_transforms(motion)
    posed = skinned_vertices(body, motion.skeleton, g_rot, g_pos)
    assert posed.shape == (motion.num_frames, body.num_vertices, 3)
    rigid = body.joint_weights[:, 0] == 1.0
    j = body.joint_indices[rigid, 0]
    # a fully weighted vertex keeps its distance to its joint
    d_rest = np.linalg.norm(body.vertices[rigid] - motion.skeleton.rest_positions()[j], axis=1)
    d_posed = np.linalg.norm(posed[2, rigid] - g_pos[2, j], axis=1)
    np.testing.assert_allclose(d_posed, d_rest, atol=1e-5)


def test_lone_joint_and_degenerate_skeletons():
    one = Skeleton(("root",), np.array([-1]), np.zeros((1, 3)))
    body = body_mesh(one)
    assert body.num_vertices > 0 and (body.joint_indices == 0).all()
    flat = Skeleton(("a", "b"), np.array([-1, 0]), np.zeros((2, 3)))  # coincident joints
    assert body_mesh(flat).num_vertices > 0


def test_body_mesh_is_cached_and_read_only(skeletons):
    a = body_mesh(skeletons["small"])
    assert body_mesh(skeletons["small"]) is a
    with pytest.raises(ValueError):
        a.vertices[0, 0] = 1.0


def test_bodymesh_validates_input():
    v = np.zeros((3, 3))
    n = np.tile([0.0, 0.0, 1.0], (3, 1))
    f = np.array([[0, 1, 2]])
    idx = np.zeros((3, 4), int)
    w = np.tile([1.0, 0, 0, 0], (3, 1))
    BodyMesh(v, n, f, idx, w)
    with pytest.raises(ValidationError, match="sum to 1"):
        BodyMesh(v, n, f, idx, w * 0.5)
    with pytest.raises(ValidationError, match="unit"):
        BodyMesh(v, n * 2, f, idx, w)
    with pytest.raises(ValidationError, match="faces"):
        BodyMesh(v, n, f + 5, idx, w)
    with pytest.raises(ValidationError, match="joint_weights"):
        BodyMesh(v, n, f, idx, w[:, :3])
