"""The seed's 58-number frame (docs/architecture.md §4) with an exact inverse.

Per frame t, with the root r_t = floor projection of Hips (x, 0, z) and the heading angle θ_t (the
body's forward direction (sin θ, 0, cos θ), from the hips' and shoulders' across-vector):

* ``local_positions`` (55): the 19 feature joints minus r_t, rotated by -θ_t about +Y into the body's
  heading frame (right-handed: x to the character's left, y up, z forward), Hips' x and z dropped
  (always 0);
* ``root_yaw_rate`` (1): wrap(θ_{t+1} - θ_t) * fps, rad/s;
* ``root_velocity_xz`` (2): (r_{t+1} - r_t) * fps in the heading frame of t, m/s.

The rates of the last frame repeat those of the one before (they are not used by ``decode``).
``decode`` integrates θ and r from ``origin`` (default: (0, 0) facing +Z), so
``decode(encode(P), fps, origin=initial_root(P))`` reproduces P exactly (to float rounding).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from motiongen.errors import ValidationError
from motiongen.mocap.canonical import FEATURE_JOINTS

NUM_JOINTS = len(FEATURE_JOINTS)
_HIPS = FEATURE_JOINTS.index("Hips")
_ACROSS = ((FEATURE_JOINTS.index("LeftUpLeg"), FEATURE_JOINTS.index("RightUpLeg")),
           (FEATURE_JOINTS.index("LeftArm"), FEATURE_JOINTS.index("RightArm")))


@dataclass(frozen=True)
class FeatureLayout:
    """Named blocks of the feature vector; the only place that knows the index arithmetic.

    ``blocks``: (name, width) in order. The seed layout is local_positions (55), root_yaw_rate (1),
    root_velocity_xz (2) = 58; optional blocks are appended by name.
    """

    blocks: tuple[tuple[str, int], ...] = (("local_positions", 3 * NUM_JOINTS - 2), ("root_yaw_rate", 1), ("root_velocity_xz", 2))

    @property
    def width(self) -> int:
        return sum(w for _, w in self.blocks)

    def slice(self, name: str) -> slice:
        start = 0
        for n, w in self.blocks:
            if n == name:
                return slice(start, start + w)
            start += w
        raise ValidationError(f"unknown feature block {name!r}; layout has {[n for n, _ in self.blocks]}")

    def names(self) -> list[str]:
        return [n for n, _ in self.blocks]

    def to_dict(self) -> dict:
        return {"blocks": [[n, w] for n, w in self.blocks]}

    @classmethod
    def from_dict(cls, d: dict) -> "FeatureLayout":
        return cls(tuple((str(n), int(w)) for n, w in d["blocks"]))


SEED_LAYOUT = FeatureLayout()
# Positions of the 57 joint coordinates kept in local_positions (Hips x and z dropped).
_KEPT = np.array([k for k in range(3 * NUM_JOINTS) if k not in (3 * _HIPS + 0, 3 * _HIPS + 2)])


def _rotate_y(v: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """Rotate vectors (..., 3) about +Y by ``angle`` (...), radians (right-handed)."""
    c, s = np.cos(angle)[..., None], np.sin(angle)[..., None]
    x, y, z = v[..., 0:1], v[..., 1:2], v[..., 2:3]
    return np.concatenate([c * x + s * z, y, -s * x + c * z], axis=-1)


def heading_angles(positions: np.ndarray) -> np.ndarray:
    """(T,) heading θ_t (rad) of feature positions (T, 19, 3): forward = across × up, θ = atan2(f_x, f_z)."""
    across = (positions[:, _ACROSS[0][0]] - positions[:, _ACROSS[0][1]]) + (positions[:, _ACROSS[1][0]] - positions[:, _ACROSS[1][1]])
    # forward = across × up = (-a_z, 0, a_x): at rest across = +X (left) gives forward +Z.
    fx = -across[:, 2]
    fz = across[:, 0]
    if np.any(np.hypot(fx, fz) < 1e-9):
        raise ValidationError("heading is undefined: the hips' and shoulders' across-vector is vertical or zero")
    return np.arctan2(fx, fz)


def _wrap(a: np.ndarray) -> np.ndarray:
    return (a + np.pi) % (2 * np.pi) - np.pi


def initial_root(positions: np.ndarray) -> tuple[float, float, float]:
    """(x, z, θ) of frame 0: where ``decode`` must start to reproduce ``positions`` exactly."""
    positions = np.asarray(positions, dtype=np.float64)
    th = heading_angles(positions[:1])[0]
    return float(positions[0, _HIPS, 0]), float(positions[0, _HIPS, 2]), float(th)


def encode(positions, fps: float, layout: FeatureLayout = SEED_LAYOUT) -> np.ndarray:
    """Feature positions (T, 19, 3) meters world -> features (T, 58) float64."""
    P = np.asarray(positions, dtype=np.float64)
    if P.ndim != 3 or P.shape[1:] != (NUM_JOINTS, 3):
        raise ValidationError(f"positions must have shape (T, {NUM_JOINTS}, 3), got {P.shape}")
    if P.shape[0] < 2:
        raise ValidationError("encode needs at least 2 frames (rates are frame differences)")
    if not np.all(np.isfinite(P)):
        raise ValidationError("positions contain NaN or inf")
    if layout != SEED_LAYOUT:
        raise ValidationError("encode writes the seed layout; optional blocks are added by their own functions")
    T = P.shape[0]
    theta = heading_angles(P)
    root = P[:, _HIPS].copy()
    root[:, 1] = 0.0
    local = _rotate_y(P - root[:, None, :], -theta[:, None])
    out = np.empty((T, layout.width))
    out[:, layout.slice("local_positions")] = local.reshape(T, -1)[:, _KEPT]
    yaw = np.empty(T)
    yaw[:-1] = _wrap(np.diff(theta)) * fps
    yaw[-1] = yaw[-2]
    vel = np.empty((T, 3))
    vel[:-1] = _rotate_y((root[1:] - root[:-1]) * fps, -theta[:-1])
    vel[-1] = vel[-2]
    out[:, layout.slice("root_yaw_rate")] = yaw[:, None]
    out[:, layout.slice("root_velocity_xz")] = vel[:, [0, 2]]
    return out


def decode(features, fps: float, layout: FeatureLayout = SEED_LAYOUT, origin: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> np.ndarray:
    """Features (..., T, 58) -> feature positions (..., T, 19, 3) meters world.

    Integrates the root from ``origin = (x, z, θ)`` (default: the origin, facing +Z). Batched over
    leading dimensions.
    """
    F = np.asarray(features, dtype=np.float64)
    if F.shape[-1] != layout.width:
        raise ValidationError(f"features must have {layout.width} columns, got shape {F.shape}")
    lead = F.shape[:-2]
    T = F.shape[-2]
    local_kept = F[..., layout.slice("local_positions")]
    local = np.zeros(lead + (T, 3 * NUM_JOINTS))
    local[..., _KEPT] = local_kept
    local = local.reshape(lead + (T, NUM_JOINTS, 3))
    yaw = F[..., layout.slice("root_yaw_rate")][..., 0]
    vel = F[..., layout.slice("root_velocity_xz")]
    x0, z0, th0 = origin
    theta = np.empty(lead + (T,))
    theta[..., 0] = th0
    theta[..., 1:] = th0 + np.cumsum(yaw[..., :-1] / fps, axis=-1)
    step = np.zeros(lead + (T, 3))
    step[..., 0] = vel[..., 0] / fps
    step[..., 2] = vel[..., 1] / fps
    world_step = _rotate_y(step, theta)
    root = np.zeros(lead + (T, 3))
    root[..., 0, 0] = x0
    root[..., 0, 2] = z0
    root[..., 1:, :] = root[..., :1, :] + np.cumsum(world_step[..., :-1, :], axis=-2)
    return _rotate_y(local, theta[..., None]) + root[..., None, :]
