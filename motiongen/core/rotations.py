"""Rotations: unit quaternions (xyzw), matrices and Euler angles, for single and batched input.

Glossary — the one place these conventions are stated (docs/architecture.md §2):

* **Quaternion** ``q = (x, y, z, w)``: real part last, unit length. ``q`` and ``-q`` are the same
  rotation; sequences are kept *sign-continuous* (``q_t · q_{t-1} >= 0``) by :func:`make_continuous`.
  USD's ``Gf.Quatf`` is real-first: convert only in the USD writer.
* **Matrix** ``R`` (3x3, row-major numpy): acts on *column* vectors, ``x' = R @ x``.
* **Composition**: ``multiply(a, b)`` is the rotation "first b, then a" (``R(a) @ R(b)``), so a child's
  global rotation is ``multiply(parent_global, child_local)``.
* **Euler angles**: :func:`from_euler` takes angles in radians and an *order* string such as
  ``"ZYX"``. ``intrinsic=True`` (the BVH and Acclaim channel convention) means
  ``R = R_{order[0]}(a0) @ R_{order[1]}(a1) @ R_{order[2]}(a2)``: BVH channels
  ``Zrotation Yrotation Xrotation`` are ``from_euler((rz, ry, rx), "ZYX")``. ``intrinsic=False``
  composes the same axes in the reverse sense (``R_{order[-1]} @ ... @ R_{order[0]}``), i.e. rotations
  about the fixed world axes applied in the order written. Orders of 1 to 3 axes are accepted.
* **Angles** are radians; degrees exist only inside readers and writers.

Every function takes arrays of shape ``(..., 4)`` / ``(..., 3, 3)`` / ``(..., 3)`` and broadcasts over
the leading dimensions: one implementation serves a single rotation and a batch of millions.
"""

from __future__ import annotations

import numpy as np

from motiongen.errors import ValidationError

_AXIS_INDEX = {"X": 0, "Y": 1, "Z": 2}


def _as_float(a) -> np.ndarray:
    arr = np.asarray(a)
    if arr.dtype.kind != "f":
        arr = arr.astype(np.float64)
    return arr


def identity(shape: tuple[int, ...] = ()) -> np.ndarray:
    """Identity quaternions of shape ``shape + (4,)``."""
    q = np.zeros(tuple(shape) + (4,), dtype=np.float64)
    q[..., 3] = 1.0
    return q


def normalize(q) -> np.ndarray:
    """Unit quaternions ``(..., 4)``; raises ValidationError on zero-length input."""
    q = _as_float(q)
    n = np.linalg.norm(q, axis=-1, keepdims=True)
    if np.any(n < 1e-12) or not np.all(np.isfinite(n)):
        raise ValidationError("cannot normalize a zero-length or non-finite quaternion")
    return q / n


def multiply(a, b) -> np.ndarray:
    """Hamilton product ``a * b`` (xyzw): the rotation "first b, then a". Shapes broadcast."""
    a = _as_float(a)
    b = _as_float(b)
    ax, ay, az, aw = a[..., 0], a[..., 1], a[..., 2], a[..., 3]
    bx, by, bz, bw = b[..., 0], b[..., 1], b[..., 2], b[..., 3]
    return np.stack(
        [
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz,
        ],
        axis=-1,
    )


def inverse(q) -> np.ndarray:
    """Inverse of unit quaternions (the conjugate)."""
    q = _as_float(q)
    return np.concatenate([-q[..., :3], q[..., 3:]], axis=-1)


def apply(q, v) -> np.ndarray:
    """Rotate vectors ``v (..., 3)`` by unit quaternions ``q (..., 4)``; shapes broadcast."""
    q = _as_float(q)
    v = _as_float(v)
    qx, qy, qz, qw = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    vx, vy, vz = v[..., 0], v[..., 1], v[..., 2]
    # t = 2 u x v;  v' = v + w t + u x t  (written out: np.cross is slow on small batches)
    tx = 2.0 * (qy * vz - qz * vy)
    ty = 2.0 * (qz * vx - qx * vz)
    tz = 2.0 * (qx * vy - qy * vx)
    return np.stack([vx + qw * tx + (qy * tz - qz * ty),
                     vy + qw * ty + (qz * tx - qx * tz),
                     vz + qw * tz + (qx * ty - qy * tx)], axis=-1)


def to_matrix(q) -> np.ndarray:
    """Unit quaternions ``(..., 4)`` -> rotation matrices ``(..., 3, 3)`` (column-vector convention)."""
    q = _as_float(q)
    x, y, z, w = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    xx, yy, zz = x * x, y * y, z * z
    xy, xz, yz = x * y, x * z, y * z
    wx, wy, wz = w * x, w * y, w * z
    m = np.stack(
        [
            1 - 2 * (yy + zz), 2 * (xy - wz), 2 * (xz + wy),
            2 * (xy + wz), 1 - 2 * (xx + zz), 2 * (yz - wx),
            2 * (xz - wy), 2 * (yz + wx), 1 - 2 * (xx + yy),
        ],
        axis=-1,
    )
    return m.reshape(q.shape[:-1] + (3, 3))


def from_matrix(m) -> np.ndarray:
    """Rotation matrices ``(..., 3, 3)`` -> unit quaternions ``(..., 4)`` with ``w >= 0``.

    Uses the numerically stable branch (Shepperd's method) for every element; a matrix that is only
    approximately orthonormal gives the quaternion of a nearby rotation.
    """
    m = _as_float(m)
    if m.shape[-2:] != (3, 3):
        raise ValidationError(f"expected matrices of shape (..., 3, 3), got {m.shape}")
    batch = m.shape[:-2]
    m = m.reshape(-1, 3, 3)
    m00, m11, m22 = m[:, 0, 0], m[:, 1, 1], m[:, 2, 2]
    trace = m00 + m11 + m22
    # Candidate squared components (times 4), pick the largest for stability.
    cand = np.stack([1 + m00 - m11 - m22, 1 - m00 + m11 - m22, 1 - m00 - m11 + m22, 1 + trace], axis=-1)
    best = np.argmax(cand, axis=-1)
    q = np.empty((m.shape[0], 4), dtype=m.dtype)
    s = np.sqrt(np.maximum(cand[np.arange(m.shape[0]), best], 1e-300)) * 2.0  # s = 4 * |component|
    for k in range(4):
        sel = best == k
        if not np.any(sel):
            continue
        ms = m[sel]
        ss = s[sel]
        if k == 0:
            q[sel] = np.stack([0.25 * ss, (ms[:, 0, 1] + ms[:, 1, 0]) / ss, (ms[:, 0, 2] + ms[:, 2, 0]) / ss, (ms[:, 2, 1] - ms[:, 1, 2]) / ss], -1)
        elif k == 1:
            q[sel] = np.stack([(ms[:, 0, 1] + ms[:, 1, 0]) / ss, 0.25 * ss, (ms[:, 1, 2] + ms[:, 2, 1]) / ss, (ms[:, 0, 2] - ms[:, 2, 0]) / ss], -1)
        elif k == 2:
            q[sel] = np.stack([(ms[:, 0, 2] + ms[:, 2, 0]) / ss, (ms[:, 1, 2] + ms[:, 2, 1]) / ss, 0.25 * ss, (ms[:, 1, 0] - ms[:, 0, 1]) / ss], -1)
        else:
            q[sel] = np.stack([(ms[:, 2, 1] - ms[:, 1, 2]) / ss, (ms[:, 0, 2] - ms[:, 2, 0]) / ss, (ms[:, 1, 0] - ms[:, 0, 1]) / ss, 0.25 * ss], -1)
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    q = np.where(q[:, 3:4] < 0, -q, q)
    return q.reshape(batch + (4,))


def from_axis_angle(axis, angle) -> np.ndarray:
    """Rotation by ``angle`` radians ``(...)`` about unit ``axis (..., 3)``."""
    axis = _as_float(axis)
    angle = _as_float(angle)[..., None]
    n = np.linalg.norm(axis, axis=-1, keepdims=True)
    axis = axis / np.where(n > 0, n, 1.0)
    half = 0.5 * angle
    return np.concatenate([axis * np.sin(half), np.cos(half) * np.ones_like(axis[..., :1])], axis=-1)


def to_axis_angle(q) -> tuple[np.ndarray, np.ndarray]:
    """Unit quaternions -> (axis (..., 3), angle (...) in [0, pi]). The axis is +X for no rotation."""
    q = _as_float(q)
    q = np.where(q[..., 3:4] < 0, -q, q)
    s = np.linalg.norm(q[..., :3], axis=-1)
    angle = 2.0 * np.arctan2(s, q[..., 3])
    axis = np.where(s[..., None] > 1e-12, q[..., :3] / np.where(s > 1e-12, s, 1.0)[..., None], np.array([1.0, 0.0, 0.0]))
    return axis, angle


def to_rotation_vector(q) -> np.ndarray:
    """Unit quaternions -> rotation vectors (axis * angle, radians), angle in [0, pi]."""
    axis, angle = to_axis_angle(q)
    return axis * angle[..., None]


def from_rotation_vector(v) -> np.ndarray:
    """Rotation vectors (axis * angle) ``(..., 3)`` -> unit quaternions."""
    v = _as_float(v)
    angle = np.linalg.norm(v, axis=-1)
    half = 0.5 * angle
    # sin(half)/angle, with its limit 0.5 at angle -> 0.
    k = np.where(angle > 1e-8, np.sin(half) / np.where(angle > 1e-8, angle, 1.0), 0.5 - angle**2 / 48.0)
    return np.concatenate([v * k[..., None], np.cos(half)[..., None]], axis=-1)


def angle_between(a, b) -> np.ndarray:
    """Geodesic angle (radians, in [0, pi]) between rotations ``a`` and ``b``; sign-insensitive."""
    d = np.abs(np.sum(_as_float(a) * _as_float(b), axis=-1))
    return 2.0 * np.arccos(np.clip(d, 0.0, 1.0))


def _check_order(order: str) -> str:
    order = order.upper()
    if not 1 <= len(order) <= 3 or any(c not in _AXIS_INDEX for c in order):
        raise ValidationError(f"Euler order must be 1 to 3 of the letters X, Y, Z, got {order!r}")
    return order


def from_euler(angles, order: str, *, intrinsic: bool = True) -> np.ndarray:
    """Euler angles ``(..., len(order))`` radians -> unit quaternions ``(..., 4)``.

    ``intrinsic=True``: ``R = R_{order[0]}(a[0]) @ R_{order[1]}(a[1]) @ ...`` (BVH channel order).
    ``intrinsic=False``: the same elementary rotations composed in reverse, ``R_{order[-1]} @ ... @
    R_{order[0]}`` (rotations about fixed axes, applied in the order written).
    """
    order = _check_order(order)
    angles = _as_float(angles)
    if angles.shape[-1] != len(order):
        raise ValidationError(f"Euler order {order!r} needs {len(order)} angles per rotation, got shape {angles.shape}")
    result = identity(angles.shape[:-1])
    for i, axis_name in enumerate(order):
        axis = np.zeros(3)
        axis[_AXIS_INDEX[axis_name]] = 1.0
        elementary = from_axis_angle(axis, angles[..., i])
        result = multiply(result, elementary) if intrinsic else multiply(elementary, result)
    return result


def matrix_to_euler(m, order: str, *, intrinsic: bool = True) -> np.ndarray:
    """Rotation matrices ``(..., 3, 3)`` -> Euler angles ``(..., 3)`` radians, the inverse of from_euler.

    ``order`` must name three distinct axes (Tait-Bryan: "ZYX", "XYZ", ...). The middle angle is in
    [-pi/2, pi/2]; at gimbal lock (middle angle ±pi/2) the first angle is set to 0. Use
    :func:`unwrap_euler` to make a sequence continuous.
    """
    order = _check_order(order)
    if len(order) != 3 or len(set(order)) != 3:
        raise ValidationError(f"matrix_to_euler needs three distinct axes, got {order!r}")
    m = _as_float(m)
    if not intrinsic:
        # Extrinsic "abc" equals intrinsic "cba" with the angles reversed.
        return matrix_to_euler(m, order[::-1], intrinsic=True)[..., ::-1]
    i, j, k = (_AXIS_INDEX[c] for c in order)
    # For intrinsic R = Ri(a) Rj(b) Rk(c) with (i,j,k) a cyclic (+1) or anticyclic (-1) permutation:
    # R[i,k] = sign * sin(b).
    sign = 1.0 if (j - i) % 3 == 1 else -1.0
    sb = np.clip(sign * m[..., i, k], -1.0, 1.0)
    b = np.arcsin(sb)
    cb = np.sqrt(np.maximum(0.0, 1.0 - sb * sb))
    locked = cb < 1e-9
    a = np.arctan2(-sign * m[..., j, k], m[..., k, k])
    c = np.arctan2(-sign * m[..., i, j], m[..., i, i])
    # Gimbal lock: only a +/- c is defined; put it all in c.
    c_locked = np.arctan2(sign * m[..., j, i], m[..., j, j])
    a = np.where(locked, 0.0, a)
    c = np.where(locked, c_locked, c)
    return np.stack([a, b, c], axis=-1)


def unwrap_euler(angles) -> np.ndarray:
    """Make Euler-angle sequences ``(T, ..., 3)`` continuous over axis 0 (no ±2π jumps).

    Each frame picks, of the two equivalent triples ``(a, b, c)`` and ``(a+π, π-b, c+π)``, the one
    closest to the previous frame after shifting each angle by multiples of 2π. Works for the
    intrinsic Tait-Bryan orders that :func:`matrix_to_euler` returns.
    """
    angles = _as_float(angles).copy()
    if angles.shape[0] < 2:
        return angles
    for t in range(1, angles.shape[0]):
        prev = angles[t - 1]
        a, b, c = angles[t, ..., 0], angles[t, ..., 1], angles[t, ..., 2]
        cand1 = np.stack([a, b, c], axis=-1)
        cand2 = np.stack([a + np.pi, np.pi - b, c + np.pi], axis=-1)
        best = None
        best_cost = None
        for cand in (cand1, cand2):
            shifted = cand - 2 * np.pi * np.round((cand - prev) / (2 * np.pi))
            cost = np.sum((shifted - prev) ** 2, axis=-1)
            if best is None:
                best, best_cost = shifted, cost
            else:
                pick = cost < best_cost
                best = np.where(pick[..., None], shifted, best)
                best_cost = np.minimum(cost, best_cost)
        angles[t] = best
    return angles


def between_vectors(a, b) -> np.ndarray:
    """Shortest-arc rotation taking direction ``a (..., 3)`` onto direction ``b (..., 3)``.

    For opposite vectors the rotation is by pi about an axis perpendicular to ``a`` (any such axis is
    a valid answer; a fixed, deterministic one is chosen). Zero-length input raises ValidationError.
    """
    a = _as_float(a)
    b = _as_float(b)
    na = np.linalg.norm(a, axis=-1, keepdims=True)
    nb = np.linalg.norm(b, axis=-1, keepdims=True)
    if np.any(na < 1e-12) or np.any(nb < 1e-12):
        raise ValidationError("between_vectors needs non-zero vectors")
    a = a / na
    b = b / nb
    a, b = np.broadcast_arrays(a, b)
    cross = np.cross(a, b)
    dot = np.sum(a * b, axis=-1, keepdims=True)
    q = np.concatenate([cross, 1.0 + dot], axis=-1)
    # Nearly opposite vectors: 1 + dot loses its digits to cancellation. Turn a by pi about an axis
    # perpendicular to it (onto -a), then take the well-conditioned short arc from -a to b.
    opposite = (1.0 + dot[..., 0]) < 1e-6
    if np.any(opposite):
        ao, bo = a[opposite], b[opposite]
        helper = np.where(np.abs(ao[:, :1]) < 0.9, np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0]))
        axis = np.cross(ao, helper)
        axis /= np.linalg.norm(axis, axis=-1, keepdims=True)
        flip = np.concatenate([axis, np.zeros_like(axis[:, :1])], axis=-1)
        short = np.concatenate([np.cross(-ao, bo), 1.0 + np.sum(-ao * bo, axis=-1, keepdims=True)], axis=-1)
        short /= np.linalg.norm(short, axis=-1, keepdims=True)
        q[opposite] = multiply(short, flip)
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def slerp(a, b, t) -> np.ndarray:
    """Spherical interpolation from ``a`` (t=0) to ``b`` (t=1) along the shorter arc; shapes broadcast."""
    a = _as_float(a)
    b = _as_float(b)
    t = _as_float(t)[..., None]
    d = np.sum(a * b, axis=-1, keepdims=True)
    b = np.where(d < 0, -b, b)
    d = np.abs(d)
    theta = np.arccos(np.clip(d, -1.0, 1.0))
    sin_theta = np.sin(theta)
    near = sin_theta < 1e-6
    safe = np.where(near, 1.0, sin_theta)
    wa = np.where(near, 1.0 - t, np.sin((1.0 - t) * theta) / safe)
    wb = np.where(near, t, np.sin(t * theta) / safe)
    out = wa * a + wb * b
    return out / np.linalg.norm(out, axis=-1, keepdims=True)


def to_6d(q) -> np.ndarray:
    """(..., 6): the first two columns of each rotation's matrix (a representation without sign flips, which
    blends linearly: :func:`from_6d` takes a blend back to the nearest rotation)."""
    m = to_matrix(q)
    return np.concatenate([m[..., :, 0], m[..., :, 1]], axis=-1)


def from_6d(r) -> np.ndarray:
    """(..., 4) xyzw from 6-D rotations (..., 6) (Gram-Schmidt on the two columns)."""
    r = _as_float(r)
    a, b = r[..., :3], r[..., 3:6]
    x = a / np.maximum(np.linalg.norm(a, axis=-1, keepdims=True), 1e-12)
    b = b - np.sum(x * b, axis=-1, keepdims=True) * x
    y = b / np.maximum(np.linalg.norm(b, axis=-1, keepdims=True), 1e-12)
    z = np.cross(x, y)
    return normalize(from_matrix(np.stack([x, y, z], axis=-1)))


def make_continuous(q, axis: int = 0) -> np.ndarray:
    """Flip signs along ``axis`` (time) so that consecutive quaternions have a non-negative dot."""
    q = np.moveaxis(_as_float(q).copy(), axis, 0)
    if q.shape[0] > 1:
        dots = np.sum(q[1:] * q[:-1], axis=-1)
        flips = np.cumsum(dots < 0, axis=0) % 2
        q[1:] = np.where(flips[..., None] == 1, -q[1:], q[1:])
    return np.moveaxis(q, 0, axis)


def random(shape: tuple[int, ...], rng: np.random.Generator) -> np.ndarray:
    """Uniformly distributed random unit quaternions of shape ``shape + (4,)``."""
    q = rng.normal(size=tuple(shape) + (4,))
    return q / np.linalg.norm(q, axis=-1, keepdims=True)
