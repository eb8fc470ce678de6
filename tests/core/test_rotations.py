"""Property tests for the quaternion algebra (hypothesis) and single/batched agreement."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from motiongen.core import rotations as R

finite = st.floats(-1.0, 1.0, allow_nan=False, width=64)
quat_arrays = arrays(np.float64, (4,), elements=finite).filter(lambda q: np.linalg.norm(q) > 0.1).map(lambda q: q / np.linalg.norm(q))
vec_arrays = arrays(np.float64, (3,), elements=st.floats(-10, 10, allow_nan=False))
angle_arrays = arrays(np.float64, (3,), elements=st.floats(-np.pi, np.pi, allow_nan=False))
orders = st.sampled_from(["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"])


def _same_rotation(a, b, tol=1e-9):
    return abs(abs(float(np.dot(a, b))) - 1.0) < tol


@given(quat_arrays, quat_arrays, vec_arrays)
def test_multiply_composes_apply(a, b, v):
    np.testing.assert_allclose(R.apply(R.multiply(a, b), v), R.apply(a, R.apply(b, v)), atol=1e-9)


@given(quat_arrays, vec_arrays)
def test_inverse_undoes_apply(q, v):
    np.testing.assert_allclose(R.apply(R.inverse(q), R.apply(q, v)), v, atol=1e-9)
    assert _same_rotation(R.multiply(q, R.inverse(q)), R.identity())


@given(quat_arrays, vec_arrays)
def test_matrix_round_trip(q, v):
    m = R.to_matrix(q)
    np.testing.assert_allclose(m @ v, R.apply(q, v), atol=1e-9)
    np.testing.assert_allclose(m @ m.T, np.eye(3), atol=1e-9)
    assert _same_rotation(R.from_matrix(m), q)


@given(angle_arrays, orders, st.booleans())
def test_euler_round_trip(angles, order, intrinsic):
    q = R.from_euler(angles, order, intrinsic=intrinsic)
    back = R.matrix_to_euler(R.to_matrix(q), order, intrinsic=intrinsic)
    assert _same_rotation(R.from_euler(back, order, intrinsic=intrinsic), q, tol=1e-8)


def test_euler_gimbal_lock():
    q = R.from_euler([0.3, np.pi / 2, -0.2], "XYZ")
    back = R.matrix_to_euler(R.to_matrix(q), "XYZ")
    assert _same_rotation(R.from_euler(back, "XYZ"), q, tol=1e-8)


def test_from_euler_matches_elementary_matrices():
    a, b, c = 0.3, -0.7, 1.1
    rx = np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])
    ry = np.array([[np.cos(b), 0, np.sin(b)], [0, 1, 0], [-np.sin(b), 0, np.cos(b)]])
    rz = np.array([[np.cos(c), -np.sin(c), 0], [np.sin(c), np.cos(c), 0], [0, 0, 1]])
    np.testing.assert_allclose(R.to_matrix(R.from_euler([c, b, a], "ZYX")), rz @ ry @ rx, atol=1e-12)
    np.testing.assert_allclose(R.to_matrix(R.from_euler([a, b, c], "XYZ", intrinsic=False)), rz @ ry @ rx, atol=1e-12)
    np.testing.assert_allclose(R.to_matrix(R.from_euler([b], "Y")), ry, atol=1e-12)


@given(vec_arrays.filter(lambda v: np.linalg.norm(v) > 1e-3), vec_arrays.filter(lambda v: np.linalg.norm(v) > 1e-3))
def test_between_vectors(a, b):
    q = R.between_vectors(a, b)
    np.testing.assert_allclose(R.apply(q, a / np.linalg.norm(a)), b / np.linalg.norm(b), atol=1e-7)


def test_between_opposite_vectors():
    q = R.between_vectors([0.0, 0.0, 1.0], [0.0, 0.0, -1.0])
    np.testing.assert_allclose(R.apply(q, [0, 0, 1.0]), [0, 0, -1.0], atol=1e-12)


@given(quat_arrays, quat_arrays, st.floats(0, 1))
def test_slerp_endpoints_and_constant_speed(a, b, t):
    assert _same_rotation(R.slerp(a, b, 0.0), a)
    assert _same_rotation(R.slerp(a, b, 1.0), b)
    mid = R.slerp(a, b, t)
    total = R.angle_between(a, b)
    np.testing.assert_allclose(R.angle_between(a, mid), t * total, atol=1e-6)


@given(quat_arrays)
def test_rotation_vector_round_trip(q):
    assert _same_rotation(R.from_rotation_vector(R.to_rotation_vector(q)), q)


def test_make_continuous_removes_sign_flips():
    rng = np.random.default_rng(0)
    q = R.slerp(R.random((), rng), R.random((), rng), np.linspace(0, 1, 50))
    flipped = q * np.where(rng.random(50) < 0.5, -1.0, 1.0)[:, None]
    fixed = R.make_continuous(flipped)
    assert np.all(np.sum(fixed[1:] * fixed[:-1], axis=-1) >= 0)
    assert np.all(np.abs(np.sum(fixed * q, axis=-1)) > 1 - 1e-12)


def test_single_and_batched_agree():
    rng = np.random.default_rng(1)
    qa, qb = R.random((7, 5), rng), R.random((7, 5), rng)
    v = rng.normal(size=(7, 5, 3))
    batched = [R.multiply(qa, qb), R.apply(qa, v), R.to_matrix(qa), R.from_matrix(R.to_matrix(qa)), R.slerp(qa, qb, 0.3)]
    for i in range(7):
        for j in range(5):
            single = [R.multiply(qa[i, j], qb[i, j]), R.apply(qa[i, j], v[i, j]), R.to_matrix(qa[i, j]),
                      R.from_matrix(R.to_matrix(qa[i, j])), R.slerp(qa[i, j], qb[i, j], 0.3)]
            for b, s in zip(batched, single):
                np.testing.assert_allclose(b[i, j], s, atol=1e-12)


def test_unwrap_euler_is_continuous():
    t = np.linspace(0, 4 * np.pi, 400)
    angles = np.stack([t, 0.2 * np.sin(t), -t], -1)
    q = R.from_euler(angles, "ZYX")
    back = R.unwrap_euler(R.matrix_to_euler(R.to_matrix(q), "ZYX"))
    assert np.max(np.abs(np.diff(back, axis=0))) < 0.1
    np.testing.assert_allclose(np.abs(np.sum(R.from_euler(back, "ZYX") * q, -1)), 1.0, atol=1e-9)


def test_zero_vector_rejected():
    with pytest.raises(Exception):
        R.between_vectors([0, 0, 0], [1, 0, 0])


def test_between_nearly_opposite_vectors_is_exact():
    a = np.array([0.0, 1.0, 1.0])
    b = np.array([6.10351562e-05, -1.0, -1.0])  # found by hypothesis: 1 + cos = 9e-10
    q = R.between_vectors(a, b)
    np.testing.assert_allclose(R.apply(q, a / np.linalg.norm(a)), b / np.linalg.norm(b), atol=1e-12)
