"""Batched 3-D geometry for the IK solver: rotation matrices over leading (frame) axes, numpy only.

Every function takes arrays with any leading shape (usually ``(T,)``) and broadcasts a constant
``(3,)`` rest vector against them. Rotations are 3x3 matrices acting on column vectors
(``x' = R @ x``, DESIGN §2); the solver converts to xyzw quaternions once, at the end.
"""

from __future__ import annotations

import numpy as np

EYE = np.eye(3)


def dot(a, b) -> np.ndarray:
    return np.einsum("...i,...i->...", a, b)


def cross(a, b) -> np.ndarray:
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=-1)


def norm(v) -> np.ndarray:
    return np.sqrt(dot(v, v))


def unit(v, eps: float = 1e-9) -> tuple[np.ndarray, np.ndarray]:
    """(unit vectors, valid mask): vectors shorter than ``eps`` give +Y and ``valid=False``."""
    n = norm(v)
    valid = n > eps
    safe = np.where(valid, n, 1.0)[..., None]
    u = np.where(valid[..., None], v / safe, np.array([0.0, 1.0, 0.0]))
    return u, valid


def matvec(m, v) -> np.ndarray:
    """``m @ v`` for matrices (..., 3, 3) and vectors (..., 3) or a constant (3,)."""
    return np.matmul(m, np.asarray(v)[..., None])[..., 0]


def tmatvec(m, v) -> np.ndarray:
    """``m.T @ v`` (the inverse rotation) for matrices (..., 3, 3) and vectors (..., 3)."""
    return np.matmul(np.swapaxes(m, -1, -2), np.asarray(v)[..., None])[..., 0]


def perpendicular(a) -> np.ndarray:
    """A unit vector perpendicular to unit ``a`` (deterministic: cross with the least aligned axis)."""
    a = np.asarray(a, dtype=np.float64)
    helper = np.where(np.abs(a[..., :1]) < 0.9, np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0]))
    p = cross(a, helper)
    return p / norm(p)[..., None]


def axis_angle(axis, angle) -> np.ndarray:
    """Rotation matrices for unit ``axis (..., 3)`` and ``angle (...)`` radians (Rodrigues)."""
    axis = np.asarray(axis, dtype=np.float64)
    angle = np.asarray(angle, dtype=np.float64)
    shape = np.broadcast_shapes(axis.shape[:-1], angle.shape)
    axis = np.broadcast_to(axis, shape + (3,))
    c = np.cos(angle)[..., None, None]
    s = np.sin(angle)[..., None, None]
    x, y, z = axis[..., 0], axis[..., 1], axis[..., 2]
    zero = np.zeros(shape)
    K = np.stack([zero, -z, y, z, zero, -x, -y, x, zero], axis=-1).reshape(shape + (3, 3))
    outer = axis[..., :, None] * axis[..., None, :]
    return c * EYE + s * K + (1.0 - c) * outer


def swing(a, b) -> np.ndarray:
    """The shortest-arc rotation taking unit ``a`` onto unit ``b`` (minimal twist), batched.

    For (nearly) opposite vectors the rotation is by pi about :func:`perpendicular` of ``a``; with a
    constant rest vector ``a`` that axis is the same in every frame, so the choice is deterministic.
    """
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    a, b = np.broadcast_arrays(a, b)
    k = cross(a, b)
    c = dot(a, b)
    opposite = c < -1.0 + 1e-9
    denom = np.where(opposite, 1.0, 1.0 + c)[..., None, None]
    x, y, z = k[..., 0], k[..., 1], k[..., 2]
    zero = np.zeros(c.shape)
    K = np.stack([zero, -z, y, z, zero, -x, -y, x, zero], axis=-1).reshape(c.shape + (3, 3))
    outer = k[..., :, None] * k[..., None, :]
    m = c[..., None, None] * EYE + K + outer / denom
    if np.any(opposite):
        p = perpendicular(a[opposite])
        m[opposite] = 2.0 * p[:, :, None] * p[:, None, :] - EYE
    return m


def frame(d, h) -> np.ndarray:
    """Rotation matrix with columns ``d, h, d x h`` for unit ``d`` and unit ``h`` perpendicular to it."""
    return np.stack([d, h, cross(d, h)], axis=-1)


def signed_angle(a, b, axis) -> np.ndarray:
    """Angle (radians, (-pi, pi]) rotating ``a`` towards ``b`` about ``axis`` (components along it ignored)."""
    return np.arctan2(dot(cross(a, b), axis), dot(a, b) - dot(a, axis) * dot(b, axis))


def best_angle_about(axis, ps, us, weights) -> np.ndarray:
    """Angle of the rotation about unit ``axis`` that best maps the vectors ``ps`` onto ``us``.

    Maximises ``sum_i w_i u_i . R(axis, phi) p_i`` (weighted least squares), in closed form:
    ``phi = atan2(sum w a.(p x u), sum w (p.u - (p.a)(u.a)))``.
    """
    s = 0.0
    c = 0.0
    for p, u, w in zip(ps, us, weights):
        s = s + w * dot(axis, cross(p, u))
        c = c + w * (dot(p, u) - dot(p, axis) * dot(u, axis))
    return np.arctan2(s, c)


def fit_two(v1, v2, u1, u2, w1: float = 1.0, w2: float = 1.0, eps: float = 1e-9):
    """Optimal (weighted least squares) rotation taking rest vectors ``v1, v2`` onto ``u1, u2``.

    The two-observation Wahba problem in closed form: the optimal rotation maps the rest plane normal
    ``v1 x v2`` onto the target normal ``u1 x u2``, then turns about it by the best in-plane angle.
    Returns (rotations (..., 3, 3), valid mask); frames whose target vectors are (nearly) parallel or
    zero are invalid.
    """
    nv, okv = unit(cross(np.asarray(v1, float), np.asarray(v2, float)), eps)
    nu, oku = unit(cross(u1, u2), eps * (norm(u1) * norm(u2) + eps))
    align = swing(nv, nu)
    p1 = matvec(align, v1)
    p2 = matvec(align, v2)
    phi = best_angle_about(nu, [p1, p2], [u1, u2], [w1, w2])
    return np.matmul(axis_angle(nu, phi), align), oku & okv


def kabsch(vs, us, weights) -> np.ndarray:
    """Optimal rotations (..., 3, 3) taking rest vectors ``vs`` (K, 3) onto ``us`` (..., K, 3) (SVD)."""
    vs = np.asarray(vs, float)
    w = np.asarray(weights, float)
    H = np.einsum("k,ki,...kj->...ij", w, vs, us)
    U, _, Vt = np.linalg.svd(H)
    d = np.sign(np.linalg.det(np.matmul(np.swapaxes(Vt, -1, -2), np.swapaxes(U, -1, -2))))
    D = np.broadcast_to(EYE, d.shape + (3, 3)).copy()
    D[..., 2, 2] = np.where(d == 0, 1.0, d)
    return np.swapaxes(Vt, -1, -2) @ D @ np.swapaxes(U, -1, -2)


def solve3(A, b) -> np.ndarray:
    """Solve batched symmetric 3x3 systems ``A x = b`` by cofactors (A (..., 3, 3), b (..., 3))."""
    a, bb, c = A[..., 0, 0], A[..., 0, 1], A[..., 0, 2]
    d, e, f = A[..., 1, 0], A[..., 1, 1], A[..., 1, 2]
    g, h, i = A[..., 2, 0], A[..., 2, 1], A[..., 2, 2]
    co00 = e * i - f * h
    co01 = f * g - d * i
    co02 = d * h - e * g
    det = a * co00 + bb * co01 + c * co02
    inv = np.stack([
        co00, c * h - bb * i, bb * f - c * e,
        co01, a * i - c * g, c * d - a * f,
        co02, bb * g - a * h, a * e - bb * d,
    ], axis=-1).reshape(A.shape) / det[..., None, None]
    return matvec(inv, b)


def fill_invalid(values: np.ndarray, valid: np.ndarray, default) -> np.ndarray:
    """Replace invalid frames (axis 0) by the last valid frame before them (else the first after).

    With no valid frame at all every frame becomes ``default``. Vectorised (no loop over frames).
    """
    if valid.all():
        return values
    T = valid.shape[0]
    if not valid.any():
        return np.broadcast_to(np.asarray(default, dtype=values.dtype), values.shape).copy()
    idx = np.where(valid, np.arange(T), -1)
    idx = np.maximum.accumulate(idx)
    first = int(np.argmax(valid))
    idx[idx < 0] = first
    return values[idx]
