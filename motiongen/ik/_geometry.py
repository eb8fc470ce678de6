"""Batched 3-D geometry for the IK solver, numpy only, in *component-major* layout.

Speed matters here (the closed form runs at >100k frames/s), so batches are stored component-first:
a vector batch is ``(3, T)`` (``v[0]`` is the contiguous x of every frame), a matrix batch ``(3, 3, T)``
(``m[i, j]`` is entry (i, j) of every frame), a quaternion batch ``(4, T)`` (x, y, z, w). Every
operation is a handful of contiguous elementwise numpy calls instead of many tiny (3, 3) products.
A constant rest vector is a plain ``(3,)`` array and broadcasts against ``(3, T)`` batches.

Matrices act on column vectors (``x' = R x``, docs/architecture.md §2).
"""

from __future__ import annotations

import numpy as np

EYE = np.eye(3)
Y = np.array([0.0, 1.0, 0.0])


def soa(v: np.ndarray) -> np.ndarray:
    """(T, ...) array -> (..., T) contiguous: (T, 3) -> (3, T), (T, 3, 3) -> (3, 3, T), (T, J, 3) -> (J, 3, T)."""
    return np.ascontiguousarray(np.moveaxis(np.asarray(v, dtype=np.float64), 0, -1))


def aos(v: np.ndarray) -> np.ndarray:
    """(..., T) -> (T, ...), the inverse of :func:`soa`."""
    return np.moveaxis(v, -1, 0)


def eye(T: int) -> np.ndarray:
    m = np.zeros((3, 3, T))
    m[0, 0] = m[1, 1] = m[2, 2] = 1.0
    return m


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b) -> np.ndarray:
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def norm(v):
    return np.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])


def unit(v, eps: float = 1e-9):
    """(unit vectors, valid mask): vectors not longer than ``eps`` give +Y and ``valid=False``."""
    n = norm(v)
    valid = n > eps
    if valid.all():
        return v / n, valid
    u = np.where(valid, v / np.where(valid, n, 1.0), Y.reshape((3,) + (1,) * np.ndim(n)))
    return u, valid


def scale(v, s):
    """Vector batch times a per-frame scalar."""
    return v * s


# Products go through einsum: several times faster than per-entry numpy arithmetic on (T,) rows.


def matvec(m, v) -> np.ndarray:
    """``m @ v`` per frame; either may be a constant ((3, 3) / (3,))."""
    m = np.asarray(m)
    v = np.asarray(v)
    return np.einsum("ik...,k...->i..." if m.ndim > 2 or v.ndim > 1 else "ik,k->i", m, v)


def tmatvec(m, v) -> np.ndarray:
    """``m.T @ v`` per frame (the inverse rotation)."""
    m = np.asarray(m)
    v = np.asarray(v)
    return np.einsum("ki...,k...->i..." if m.ndim > 2 or v.ndim > 1 else "ki,k->i", m, v)


def matmul(a, b) -> np.ndarray:
    """``a @ b`` per frame; either may be a constant (3, 3)."""
    a = np.asarray(a)
    b = np.asarray(b)
    return np.einsum("ik...,kj...->ij...", a, b)


def tmatmul(a, b) -> np.ndarray:
    """``a.T @ b`` per frame."""
    return np.einsum("ki...,kj...->ij...", np.asarray(a), np.asarray(b))


def perpendicular(a) -> np.ndarray:
    """A unit vector perpendicular to unit ``a`` (cross with the least aligned of x, y)."""
    a = np.asarray(a, dtype=np.float64)
    use_x = np.abs(a[0]) < 0.9
    p = np.where(use_x, cross(a, np.array([1.0, 0.0, 0.0])), cross(a, Y))
    return p / norm(p)


def axis_angle(axis, angle) -> np.ndarray:
    """Rotation matrices about unit ``axis`` by ``angle`` (Rodrigues); axis (3,) or (3, T)."""
    c = np.cos(angle)
    s = np.sin(angle)
    x, y, z = axis[0], axis[1], axis[2]
    C = 1.0 - c
    return np.array([
        [c + x * x * C, x * y * C - z * s, x * z * C + y * s],
        [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
        [z * x * C - y * s, z * y * C + x * s, c + z * z * C],
    ])


def swing(a, b) -> np.ndarray:
    """Shortest-arc rotations taking unit ``a`` onto unit ``b`` (minimal twist).

    ``R = c I + [k]x + k k^T / (1 + c)`` with ``k = a x b``, ``c = a . b``. For (nearly) opposite vectors
    it is the rotation by pi about :func:`perpendicular` of ``a``: deterministic for a constant ``a``.
    """
    k = cross(a, b)
    c = dot(a, b)
    c = np.asarray(c, dtype=np.float64)
    opposite = c < -1.0 + 1e-9
    inv = 1.0 / np.where(opposite, 1.0, 1.0 + c)
    x, y, z = k[0], k[1], k[2]
    m = np.array([
        [c + x * x * inv, x * y * inv - z, x * z * inv + y],
        [y * x * inv + z, c + y * y * inv, y * z * inv - x],
        [z * x * inv - y, z * y * inv + x, c + z * z * inv],
    ])
    if np.any(opposite):
        a = np.asarray(a, dtype=np.float64)
        if k.ndim == 1:
            p = perpendicular(a)
            return 2.0 * np.outer(p, p) - EYE
        aa = np.broadcast_to(a.reshape((3,) + (1,) * (k.ndim - 1)) if a.ndim == 1 else a, k.shape)
        p = perpendicular(aa[:, opposite])
        m[:, :, opposite] = 2.0 * p[:, None] * p[None, :] - EYE[:, :, None]
    return m


def swing_apply(a, b, v) -> np.ndarray:
    """``swing(a, b) @ v`` without forming the matrix: ``c v + k x v + k (k.v) / (1 + c)``."""
    k = cross(a, b)
    c = np.asarray(dot(a, b), dtype=np.float64)
    opposite = c < -1.0 + 1e-9
    v = np.asarray(v, dtype=np.float64)
    if v.ndim == 1 and c.ndim:
        v = v.reshape((3,) + (1,) * c.ndim)
    out = v * c + cross(k, v) + k * (dot(k, v) / np.where(opposite, 1.0, 1.0 + c))
    if np.any(opposite):
        return np.where(opposite, matvec(swing(a, b), v), out)
    return out


def frame(d, h) -> np.ndarray:
    """Rotation matrices with columns ``d, h, d x h`` (``h`` perpendicular to ``d``, both unit)."""
    return np.stack([d, h, cross(d, h)], axis=1)


def signed_angle(a, b, axis):
    """Angle in (-pi, pi] turning ``a`` towards ``b`` about unit ``axis`` (components along it ignored)."""
    return np.arctan2(dot(cross(a, b), axis), dot(a, b) - dot(a, axis) * dot(b, axis))


def rotate_about(v, axis, angle):
    """``v`` (perpendicular to unit ``axis``) turned about it by ``angle``."""
    return v * np.cos(angle) + cross(axis, v) * np.sin(angle)


def best_angle_about(axis, ps, us, weights):
    """Angle of the rotation about unit ``axis`` best mapping vectors ``ps`` onto ``us`` (weighted LSQ):
    ``atan2(sum w a.(p x u), sum w (p.u - (p.a)(u.a)))``."""
    s = 0.0
    c = 0.0
    for p, u, w in zip(ps, us, weights):
        s = s + w * dot(axis, cross(p, u))
        c = c + w * (dot(p, u) - dot(p, axis) * dot(u, axis))
    return np.arctan2(s, c)


def fit_two(v1, v2, u1, u2, w1: float = 1.0, w2: float = 1.0, eps: float = 1e-9):
    """Optimal rotations taking constant rest vectors ``v1, v2`` (3,) onto ``u1, u2`` (3, T).

    The two-observation Wahba problem in closed form: the optimum maps the rest plane normal
    ``v1 x v2`` onto ``u1 x u2`` and then turns about it by the best in-plane angle. Returns
    (rotations (3, 3, T), valid mask); frames with (nearly) parallel or zero target vectors are invalid.
    """
    v1 = np.asarray(v1, float)
    v2 = np.asarray(v2, float)
    nv = cross(v1, v2)
    nv = nv / np.linalg.norm(nv)
    nu, ok = unit(cross(u1, u2), eps * eps)
    align = swing(nv, nu)
    p1 = matvec(align, v1)
    p2 = matvec(align, v2)
    phi = best_angle_about(nu, [p1, p2], [u1, u2], [w1, w2])
    return matmul(axis_angle(nu, phi), align), ok


def kabsch(vs, us, weights) -> np.ndarray:
    """Optimal rotations (3, 3, T) taking rest vectors ``vs`` (K, 3) onto ``us`` (K, 3, T), by SVD."""
    vs = np.asarray(vs, float)
    H = np.einsum("k,ki,kjt->tij", np.asarray(weights, float), vs, us)
    U, _, Vt = np.linalg.svd(H)
    V = np.swapaxes(Vt, -1, -2)
    d = np.sign(np.linalg.det(V @ np.swapaxes(U, -1, -2)))
    V[..., :, 2] *= np.where(d == 0, 1.0, d)[..., None]
    Rm = V @ np.swapaxes(U, -1, -2)
    return np.ascontiguousarray(Rm.transpose(1, 2, 0))


def solve3(A, b) -> np.ndarray:
    """Solve 3x3 systems ``A x = b`` per frame by cofactors (A (3, 3, T), b (3, T))."""
    a, bb, c = A[0, 0], A[0, 1], A[0, 2]
    d, e, f = A[1, 0], A[1, 1], A[1, 2]
    gg, h, i = A[2, 0], A[2, 1], A[2, 2]
    co00 = e * i - f * h
    co01 = f * gg - d * i
    co02 = d * h - e * gg
    inv_det = 1.0 / (a * co00 + bb * co01 + c * co02)
    inv = np.array([
        [co00, c * h - bb * i, bb * f - c * e],
        [co01, a * i - c * gg, c * d - a * f],
        [co02, bb * gg - a * h, a * e - bb * d],
    ])
    return matvec(inv, b) * inv_det


def fill_invalid(values: np.ndarray, valid: np.ndarray, default) -> np.ndarray:
    """Replace invalid frames (last axis) by the last valid frame before them (else the first after).

    With no valid frame at all every frame becomes ``default`` (broadcast over the last axis).
    Vectorised: no loop over frames.
    """
    if valid.all():
        return values
    T = valid.shape[0]
    if not valid.any():
        d = np.asarray(default, dtype=values.dtype)
        return np.broadcast_to(d.reshape(d.shape + (1,) * (values.ndim - d.ndim)), values.shape).copy()
    idx = np.where(valid, np.arange(T), -1)
    idx = np.maximum.accumulate(idx)
    idx[idx < 0] = int(np.argmax(valid))
    return values[..., idx]


def to_quat(m) -> np.ndarray:
    """Rotation matrices (3, 3, ...) -> unit quaternions (4, ...) xyzw with w >= 0.

    Trace branch where it is well conditioned (w >= 0.35); Shepperd's largest-component branch for the
    rest (rotations beyond ~120 degrees), so any rotation converts accurately.
    """
    tr = m[0, 0] + m[1, 1] + m[2, 2]
    w4 = 2.0 * np.sqrt(np.maximum(1.0 + tr, 1e-300))  # 4 w
    r = 1.0 / w4
    q = np.array([(m[2, 1] - m[1, 2]) * r, (m[0, 2] - m[2, 0]) * r, (m[1, 0] - m[0, 1]) * r, 0.25 * w4])
    bad = tr < -0.5
    if np.any(bad):
        mb = m[:, :, bad]
        a00, a11, a22 = mb[0, 0], mb[1, 1], mb[2, 2]
        cand = np.array([1 + a00 - a11 - a22, 1 - a00 + a11 - a22, 1 - a00 - a11 + a22])
        k = np.argmax(cand, axis=0)
        s = 2.0 * np.sqrt(np.maximum(np.take_along_axis(cand, k[None], 0)[0], 1e-300))  # 4 |component k|
        sxy, sxz, syz = (mb[0, 1] + mb[1, 0]) / s, (mb[0, 2] + mb[2, 0]) / s, (mb[1, 2] + mb[2, 1]) / s
        dx, dy, dz = (mb[2, 1] - mb[1, 2]) / s, (mb[0, 2] - mb[2, 0]) / s, (mb[1, 0] - mb[0, 1]) / s
        qk = 0.25 * s
        qb = np.where(k == 0, np.array([qk, sxy, sxz, dx]),
                      np.where(k == 1, np.array([sxy, qk, syz, dy]), np.array([sxz, syz, qk, dz])))
        qb = np.where(qb[3] < 0, -qb, qb)
        q[:, bad] = qb / np.sqrt((qb * qb).sum(axis=0))
    return q


def quat_to_matrix(q) -> np.ndarray:
    """Unit quaternions (4, ...) xyzw -> rotation matrices (3, 3, ...)."""
    x, y, z, w = q[0], q[1], q[2], q[3]
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def continuous(q: np.ndarray) -> np.ndarray:
    """Flip quaternion signs (4, ..., T) along the last axis so consecutive frames have dot >= 0."""
    if q.shape[-1] < 2:
        return q
    d = q[0, ..., 1:] * q[0, ..., :-1] + q[1, ..., 1:] * q[1, ..., :-1] + q[2, ..., 1:] * q[2, ..., :-1] \
        + q[3, ..., 1:] * q[3, ..., :-1]
    neg = d < 0
    if not neg.any():
        return q
    sign = np.ones(q.shape[1:])
    sign[..., 1:] = 1.0 - 2.0 * (np.cumsum(neg, axis=-1) % 2)
    return q * sign
