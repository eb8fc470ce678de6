"""A root path on the floor: the polyline a clip is asked to follow (issue 24), and its rounded curve.

Conventions (docs/architecture.md §2): +Y up, so a path is points ``(x, z)`` in metres on the floor; a
heading θ faces ``(sin θ, cos θ)`` in (x, z) (θ = 0 faces +Z, θ grows turning left, towards +X), the
same angle :func:`motiongen.represent.features.heading_angles` measures of a body.

:class:`RootPath` is what a user gave (read by :mod:`motiongen.clips.paths`); :meth:`RootPath.curve`
is the path a clip follows: the polyline with each corner replaced by a circular arc that starts at
most :data:`CORNER_ROUNDING_M` before the corner (and at most half of either side), sampled densely.
numpy only.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

#: a corner's arc starts at most this far before it (and ends as far after): "corners rounded by at most 0.5 m"
CORNER_ROUNDING_M = 0.5
#: spacing of the rounded curve's samples (m)
CURVE_STEP_M = 0.02


def heading_of(direction: np.ndarray) -> np.ndarray:
    """Heading angles (...,) of floor directions (..., 2) in (x, z): θ = atan2(x, z)."""
    d = np.asarray(direction, dtype=np.float64)
    return np.arctan2(d[..., 0], d[..., 1])


def wrap_angle(a):
    """Angles wrapped to [-pi, pi)."""
    return (np.asarray(a) + np.pi) % (2 * np.pi) - np.pi


@dataclass(frozen=True)
class RootPath:
    """A path the root is to follow: ``points`` (K, 2) float64 (x, z) metres on the floor, K >= 2, no
    segment of zero length; ``speed`` m/s or None (the kind's natural pace); ``source`` says where it came
    from (a file, a USD prim) for messages and the manifest."""

    points: np.ndarray
    speed: float | None = None
    source: str = ""
    _curve: list = field(default_factory=list, compare=False, repr=False)

    def __post_init__(self):
        p = np.asarray(self.points, dtype=np.float64)
        if p.ndim != 2 or p.shape[0] < 2 or p.shape[1] != 2:
            raise ValueError(f"a path needs at least 2 points (x, z), got shape {p.shape}")
        if not np.all(np.isfinite(p)):
            raise ValueError("path points must be finite")
        if np.any(np.linalg.norm(np.diff(p, axis=0), axis=1) < 1e-6):
            raise ValueError("path points must not repeat (a segment of zero length)")
        if self.speed is not None and not (np.isfinite(self.speed) and self.speed > 0):
            raise ValueError(f"speed must be a positive number of m/s, got {self.speed!r}")
        p.setflags(write=False)
        object.__setattr__(self, "points", p)

    @property
    def polyline_length(self) -> float:
        return float(np.linalg.norm(np.diff(self.points, axis=0), axis=1).sum())

    def curve(self) -> "PathCurve":
        """The rounded curve (built once)."""
        if not self._curve:
            self._curve.append(PathCurve.rounded(self.points))
        return self._curve[0]

    def to_dict(self) -> dict:
        """What the manifest and the recipe record of the path."""
        # to the micrometre (a USD prim's transform leaves 1e-16s), and no negative zeros
        return {"source": self.source, "points": [[round(float(x), 6) + 0.0, round(float(z), 6) + 0.0] for x, z in self.points],
                "speed_mps": None if self.speed is None else float(self.speed),
                "length_m": round(self.curve().length, 6), "corner_rounding_m": CORNER_ROUNDING_M}


@dataclass(frozen=True)
class PathCurve:
    """A densely sampled floor curve: ``samples`` (M, 2) (x, z), ``s`` (M,) arc length from the start (m)."""

    samples: np.ndarray
    s: np.ndarray

    @property
    def length(self) -> float:
        return float(self.s[-1])

    @classmethod
    def rounded(cls, points: np.ndarray, rounding: float = CORNER_ROUNDING_M, step: float = CURVE_STEP_M) -> "PathCurve":
        """The polyline ``points`` (K, 2) with every corner a circular arc tangent to both sides, starting
        ``min(rounding, half of each side)`` before the corner; a straight-through vertex stays a point."""
        P = np.asarray(points, dtype=np.float64)
        seg = np.diff(P, axis=0)
        seglen = np.linalg.norm(seg, axis=1)
        unit = seg / seglen[:, None]
        pieces = [P[:1]]
        cursor = P[0]
        for k in range(1, len(P) - 1):
            u, w = unit[k - 1], unit[k]
            turn = float(np.arctan2(u[0] * w[1] - u[1] * w[0], float(np.dot(u, w))))   # signed angle u -> w
            cut = min(rounding, 0.5 * seglen[k - 1], 0.5 * seglen[k])
            if abs(turn) < 1e-6 or cut <= 1e-9:
                pieces.append(_line(cursor, P[k], step))
                cursor = P[k]
                continue
            a, b = P[k] - u * cut, P[k] + w * cut             # where the arc leaves and rejoins the sides
            pieces.append(_line(cursor, a, step))
            # the arc's radius follows from its tangent length: cut = r tan(|turn| / 2)
            radius = cut / np.tan(abs(turn) / 2.0)
            normal = np.array([-u[1], u[0]]) * np.sign(turn)  # towards the centre
            centre = a + normal * radius
            start = np.arctan2(a[1] - centre[1], a[0] - centre[0])
            n = max(2, int(np.ceil(radius * abs(turn) / step)) + 1)
            ang = start + np.linspace(0.0, turn, n)
            pieces.append(np.stack([centre[0] + radius * np.cos(ang), centre[1] + radius * np.sin(ang)], axis=1)[1:])
            cursor = b
        pieces.append(_line(cursor, P[-1], step))
        samples = np.concatenate(pieces)
        keep = np.r_[True, np.linalg.norm(np.diff(samples, axis=0), axis=1) > 1e-9]
        samples = samples[keep]
        s = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(samples, axis=0), axis=1))]
        return cls(samples, s)

    def point_at(self, s) -> np.ndarray:
        """Points (..., 2) at arc lengths ``s`` (...) (clamped to the curve)."""
        s = np.clip(np.asarray(s, dtype=np.float64), 0.0, self.length)
        return np.stack([np.interp(s, self.s, self.samples[:, 0]), np.interp(s, self.s, self.samples[:, 1])], axis=-1)

    def heading_at(self, s, window: float = 0.0) -> np.ndarray:
        """The tangent's heading (...) at arc lengths ``s``: the direction from ``s - window`` to
        ``s + window`` (at least one sample step either side)."""
        s = np.asarray(s, dtype=np.float64)
        h = max(window, CURVE_STEP_M)
        a = np.clip(s - h, 0.0, self.length - 2 * h)
        return heading_of(self.point_at(a + 2 * h) - self.point_at(a))

    def curvature_at(self, s, window: float = 0.3) -> np.ndarray:
        """Signed curvature (...) 1/m (positive turning left: heading growing), the heading change over
        ±``window`` m divided by the arc between."""
        s = np.asarray(s, dtype=np.float64)
        lo, hi = np.clip(s - window, 0.0, self.length), np.clip(s + window, 0.0, self.length)
        dh = wrap_angle(self.heading_at(hi) - self.heading_at(lo))
        return np.where(hi - lo > 1e-9, dh / np.maximum(hi - lo, 1e-9), 0.0)

    def project(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(arc length (N,), distance (N,)) of the curve's nearest point to each of ``points`` (N, 2),
        over the curve's segments (exact, not only its samples)."""
        q = np.asarray(points, dtype=np.float64).reshape(-1, 2)
        a, b = self.samples[:-1], self.samples[1:]
        ab = b - a
        ll = np.maximum((ab ** 2).sum(axis=1), 1e-18)
        s_out, d_out = np.empty(len(q)), np.empty(len(q))
        for i0 in range(0, len(q), 256):   # (chunk, segments) at a time
            qq = q[i0:i0 + 256]
            t = np.clip((((qq[:, None] - a[None]) * ab[None]).sum(-1)) / ll[None], 0.0, 1.0)
            near = a[None] + t[..., None] * ab[None]
            d = np.linalg.norm(qq[:, None] - near, axis=-1)
            j = np.argmin(d, axis=1)
            r = np.arange(len(qq))
            s_out[i0:i0 + 256] = self.s[j] + t[r, j] * np.sqrt(ll[j])
            d_out[i0:i0 + 256] = d[r, j]
        return s_out, d_out


#: a clip that follows a path slows to a stop over this long before it arrives (s)
STOP_SECONDS = 1.0


@dataclass(frozen=True)
class PathPlan:
    """How a request's clips follow a path: ``path`` (:class:`RootPath`), ``pace`` m/s (the kind's natural
    pace, the path's ``speed`` or what ``--seconds`` needs) and ``arrive_s``, when the clip reaches the
    end: it moves at ``pace`` and slows linearly to a stop over the last :data:`STOP_SECONDS`, so it covers
    exactly the path's length by ``arrive_s`` (``pace * (arrive_s - STOP_SECONDS / 2) = length``)."""

    path: RootPath
    pace: float
    arrive_s: float

    @classmethod
    def at_pace(cls, path: RootPath, pace: float) -> "PathPlan":
        return cls(path, float(pace), path.curve().length / float(pace) + STOP_SECONDS / 2.0)

    @staticmethod
    def pace_to_arrive(path: RootPath, seconds: float) -> float:
        """The pace (m/s) that arrives at the end ``seconds`` after the start."""
        return path.curve().length / max(float(seconds) - STOP_SECONDS / 2.0, 1e-9)

    def speed(self, t) -> np.ndarray:
        """The planned forward speed (m/s) at times ``t`` (s)."""
        t = np.asarray(t, dtype=np.float64)
        slow = np.clip((self.arrive_s - t) / STOP_SECONDS, 0.0, 1.0)
        return self.pace * slow

    def distance(self, t) -> np.ndarray:
        """The planned distance along the curve (m) by times ``t`` (s): the integral of :meth:`speed`."""
        t = np.clip(np.asarray(t, dtype=np.float64), 0.0, self.arrive_s)
        moving = np.minimum(t, self.arrive_s - STOP_SECONDS)
        into_stop = np.clip(t - (self.arrive_s - STOP_SECONDS), 0.0, STOP_SECONDS)
        return self.pace * (moving + into_stop - into_stop ** 2 / (2.0 * STOP_SECONDS))

    def to_dict(self) -> dict:
        return {**self.path.to_dict(), "pace_mps": round(self.pace, 6), "arrive_s": round(self.arrive_s, 6)}


def _line(a: np.ndarray, b: np.ndarray, step: float) -> np.ndarray:
    """Samples from a (excluded) to b (included), about ``step`` apart."""
    n = max(1, int(np.ceil(np.linalg.norm(b - a) / step)))
    t = np.linspace(0.0, 1.0, n + 1)[1:, None]
    return a[None] + t * (b - a)[None]


def path_figures(root_xz: np.ndarray, heading: np.ndarray, curve: PathCurve, fps: float) -> dict:
    """How a clip followed a curve: its root over the floor ``root_xz`` (T, 2) and pelvis heading (T,) at
    ``fps`` -> {mean_distance_m, max_distance_m, end_distance_m (last frame to the curve's end),
    max_backtrack_m (most the progress along the curve ever fell back from its best so far),
    facing_error_median_deg (pelvis heading vs the tangent at the nearest point, frames while moving
    faster than 0.3 m/s), pace_mps (the median speed of those frames, over a centred 9-frame difference:
    about half a run stride, so a gait's sway averages out), arrival_s (the first frame within 0.25 m of
    the end, or the clip's length)}."""
    root_xz = np.asarray(root_xz, dtype=np.float64)
    s, d = curve.project(root_xz)
    best = np.maximum.accumulate(s)
    end = np.linalg.norm(root_xz - curve.samples[-1], axis=1)
    span = min(9, len(root_xz))
    h = (span - 1) // 2
    speed = np.zeros(len(root_xz))
    speed[h:h + len(root_xz) - span + 1] = np.linalg.norm(root_xz[span - 1:] - root_xz[:len(root_xz) - span + 1], axis=1) * fps / max(span - 1, 1)
    moving = speed > 0.3
    facing = np.abs(np.degrees(wrap_angle(np.asarray(heading) - curve.heading_at(s, window=0.1))))
    near_end = np.nonzero(end <= 0.25)[0]
    arrival = (near_end[0] if near_end.size else len(root_xz) - 1) / fps
    return {"mean_distance_m": float(d.mean()), "max_distance_m": float(d.max()), "end_distance_m": float(end[-1]),
            "max_backtrack_m": float((best - s).max()),
            "facing_error_median_deg": float(np.median(facing[moving])) if moving.any() else float(np.median(facing)),
            "pace_mps": float(np.median(speed[moving])) if moving.any() else 0.0, "arrival_s": float(arrival)}


__all__ = ["RootPath", "PathCurve", "PathPlan", "STOP_SECONDS", "path_figures", "heading_of", "wrap_angle", "CORNER_ROUNDING_M"]
