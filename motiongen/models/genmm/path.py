"""Root-path control for genmm (issue 24): steer the patch matching by a path, then walk the root onto it.

Three steps, each kept apart from the rest of the synthesis:

1. **Steering** (:class:`Steering`, the coarse levels of :meth:`Synthesizer.run`). A matching patch is
   ``p`` frames, at the coarsest level about a second of the clip, and its root channels (yaw rate and
   forward speed, in the body's own heading frame) describe the trajectory of the frames ahead relative
   to the patch's first frame, as motion matching's trajectory features do. Before every match at a
   steered level those channels of the clip are set to what the path asks at that time (the planned
   speed, :meth:`~motiongen.core.path.PathPlan.speed`, and the yaw rate ``curvature x speed``), the
   candidate pool is widened (:data:`STEER_POOL`) and the exact choice weighs them :data:`STEER_WEIGHT`
   times more (:func:`steered_choice`): patches that turn and move as the path does win. Finer levels
   keep the chosen structure and refine the detail as without a path.
2. **Pace** (:func:`warp_raw`). Clips are synthesised :data:`WARP_LIMIT` longer than asked; each is
   then played at one constant rate in ``[1 - WARP_LIMIT, 1 + WARP_LIMIT]`` (the one whose travel best
   tracks the planned distance), so it arrives when planned. A time warp moves no planted foot.
3. **Onto the path** (:func:`follow_path`, after the root lock of decoding). The root is integrated
   again, frame by frame, from the clip's own steps and turns, with a heading correction that steers
   towards a point :data:`LOOKAHEAD_S` ahead on the curve (pure pursuit, at most
   :data:`MAX_CORRECTION` rad/s). Where a foot is planted the root's step is the one that keeps that
   foot where it is under the corrected heading, so a correction turns the body about the planted
   foot, as a person turns, and never slides it.

A clip's result depends only on its seed and the request (per-clip arithmetic, exact choices), so the
bytes are the same in any batch, shard or worker.
"""

from __future__ import annotations

import numpy as np

from motiongen.core.path import PathPlan, heading_of, wrap_angle
from motiongen.errors import ValidationError

#: the levels of the pyramid that are steered (0 = coarsest): the ones that set the clip's structure
STEER_LEVELS = 3
#: how much more the steered root channels weigh in the exact choice than in plain matching
STEER_WEIGHT = 6.0
#: candidates fetched by the coarse code search per query while steering (plain matching re-ranks 16)
STEER_POOL = 64
#: the heading of the path's tangent is read over this arc either side when it sets the yaw rate (m):
#: a body turns over a step or two, not at a point
TURN_SPREAD_M = 0.4
#: a clip is played at one rate within 1 +- this (and synthesised this much longer)
WARP_LIMIT = 0.12
#: pure pursuit: the point steered at lies this many seconds of the planned pace ahead (at least 0.4 m)
LOOKAHEAD_S = 0.45
#: the heading correction's gain per frame and its limit (rad/s)
CORRECTION_GAIN = 0.2
MAX_CORRECTION = 2.0


def pace_range(speeds: np.ndarray, low: float = 10.0, high: float = 90.0) -> tuple[float, float, float]:
    """(natural pace, low, high) m/s of a kind from its takes' median travelling speeds ``speeds`` (K,):
    the median, and the ``low``/``high`` percentiles (the kind's real speed range)."""
    s = np.asarray(speeds, dtype=np.float64)
    return float(np.median(s)), float(np.percentile(s, low)), float(np.percentile(s, high))


def synthesis_frames(frames: int) -> int:
    """Frames to synthesise for a path clip of ``frames``: enough for the fastest warp."""
    return int(np.ceil((frames - 1) * (1.0 + WARP_LIMIT))) + 1


def planned_root(plan: PathPlan, frames: int, fps: float) -> tuple[np.ndarray, np.ndarray]:
    """(forward speed (frames,) m/s, yaw rate (frames,) rad/s) the plan asks of each frame."""
    t = np.arange(frames) / fps
    speed = plan.speed(t)
    curve = plan.path.curve()
    yaw = curve.curvature_at(plan.distance(t), window=TURN_SPREAD_M) * speed
    return speed, yaw


class Steering:
    """The path's targets for the root channels of the matching space, and the steered exact choice.

    ``targets`` (T, 2): the matching-space values of (yaw rate, forward speed) per synthesised frame;
    ``cols`` (2,) their columns."""

    def __init__(self, targets: np.ndarray, cols: np.ndarray, levels: int = STEER_LEVELS):
        self.targets = np.asarray(targets, dtype=np.float64)
        self.cols = np.asarray(cols, dtype=np.int64)
        self.levels = int(levels)

    @classmethod
    def for_plan(cls, plan: PathPlan, frames: int, fps: float, layout, normalizer, weights: np.ndarray) -> "Steering":
        """The steering of ``frames`` synthesised frames at ``fps`` (z-scored as the bank, times the block weights)."""
        speed, yaw = planned_root(plan, frames, fps)
        yaw_col = layout.slice("root_yaw_rate").start
        fwd_col = layout.slice("root_velocity_xz").start + 1   # (x: to the left, z: forward)
        cols = np.array([yaw_col, fwd_col])
        mean, std = np.asarray(normalizer.mean, dtype=np.float64), np.asarray(normalizer.std, dtype=np.float64)
        raw = np.stack([yaw, speed], axis=1)
        return cls((raw - mean[cols]) / std[cols] * np.asarray(weights, dtype=np.float64)[cols], cols)

    def active(self, level: int) -> bool:
        return level < self.levels

    def apply(self, X: np.ndarray) -> np.ndarray:
        """Clips (N, L, F) of a level with their steered channels set to the targets (resampled to L)."""
        from motiongen.models.genmm.synthesis import resample_linear

        out = np.array(X, copy=True)
        out[..., self.cols] = resample_linear(self.targets, X.shape[1])[None]
        return out

    def pool(self, rerank: int) -> int:
        """Candidates the coarse code search fetches per query while steering."""
        return max(int(rerank), STEER_POOL)

    def choice(self, level, queries: np.ndarray, candidates: np.ndarray) -> np.ndarray:
        """:func:`steered_choice` with this steering's columns and weight."""
        return steered_choice(level, queries, candidates, self.cols, STEER_WEIGHT)


def steered_choice(level, queries: np.ndarray, candidates: np.ndarray, cols: np.ndarray, weight: float) -> np.ndarray:
    """For queries (M, p, F) and candidate patch indices (M, C) (-1 = none), the candidate (M,) nearest by
    squared distance with the columns ``cols`` counted ``1 + weight`` times; ties go to the lowest patch
    index. Per-pair elementwise sums, as :func:`~motiongen.models.genmm.synthesis.exact_choice`, so a
    choice never depends on how many queries are solved together."""
    M, C = candidates.shape
    order = np.sort(candidates, axis=1)
    keep = order >= 0
    keep[:, 1:] &= order[:, 1:] != order[:, :-1]
    rows, cand_cols = np.nonzero(keep)
    if rows.size == 0:
        raise ValidationError("no valid candidate patch for some query")
    cand = order[rows, cand_cols]
    diff = level.gather(cand)
    diff -= queries.astype(np.float32)[rows]
    np.square(diff, out=diff)
    d = diff.sum(axis=(-2, -1)) + np.float32(weight) * diff[..., cols].sum(axis=(-2, -1))
    # per query: smallest distance, then smallest index (rows ascend, cand ascends within a row)
    starts = np.flatnonzero(np.r_[True, rows[1:] != rows[:-1]])
    at_min = np.flatnonzero(d == np.repeat(np.fmin.reduceat(d, starts), np.diff(np.r_[starts, d.size])))
    first = at_min[np.r_[True, rows[at_min][1:] != rows[at_min][:-1]]]
    out = np.full(M, -1, dtype=np.int64)
    out[rows[first]] = cand[first]
    if np.any(out < 0):
        raise ValidationError("no valid candidate patch for some query")
    return out


def with_stop(schedule, plan: PathPlan, frames: int, fps: float):
    """The synthesis :class:`~motiongen.models.genmm.synthesis.Schedule` of a path clip of ``frames``
    synthesised frames: the request's segments over the frames until half-way into the stop, then one
    more of any take of the bank (a kind's takes are mostly trimmed mid-stride: 3 % of the walks' frames
    are slower than 0.2 m/s), where the planned speed of zero finds a real stop. Unchanged when the stop
    lies beyond the clip."""
    from dataclasses import replace

    from motiongen.core.path import STOP_SECONDS

    cut = (plan.arrive_s - 0.5 * STOP_SECONDS) * fps / frames
    if not 0.0 < cut < 0.95:
        return schedule
    ends = tuple(float(e) * cut for e in schedule.ends) + (1.0,)
    return replace(schedule, ends=ends, trials=tuple(schedule.trials) + (None,))


def clip_travel(positions: np.ndarray) -> np.ndarray:
    """(N, T) distance the root has travelled over the floor by each frame (m), of positions (N, T, 19, 3)."""
    steps = np.linalg.norm(np.diff(positions[:, :, 0][..., [0, 2]], axis=1), axis=-1)
    return np.concatenate([np.zeros((positions.shape[0], 1)), np.cumsum(steps, axis=1)], axis=1)


def warp_raw(raw: np.ndarray, travel: np.ndarray, plan: PathPlan, frames: int, fps: float, layout) -> np.ndarray:
    """Raw clips (N, T_syn, F) and their decoded root travel (N, T_syn) m -> (N, frames, F), each played at
    the constant rate a in 1 +- WARP_LIMIT (frame t samples the clip at a t, linearly; the rates, yaw and
    velocity, times a) whose travel best tracks the plan's distance over time (least squares over the
    frames, a on a grid of 0.005)."""
    yaw, vel = layout.slice("root_yaw_rate"), layout.slice("root_velocity_xz")
    t = np.arange(frames)
    planned = plan.distance(t / fps)
    rates = np.round(np.arange(1.0 - WARP_LIMIT, 1.0 + WARP_LIMIT + 1e-9, 0.005), 6)
    out = np.empty((raw.shape[0], frames, raw.shape[2]))
    for n, clip in enumerate(raw):
        travel_n = travel[n]
        cost = [float(((np.interp(a * t, np.arange(len(travel_n)), travel_n) - planned) ** 2).sum()) for a in rates]
        a = float(rates[int(np.argmin(cost))])
        u = np.minimum(a * t, len(clip) - 1.0)
        i0 = np.minimum(np.floor(u).astype(np.int64), len(clip) - 2)
        w = (u - i0)[:, None]
        warped = (1.0 - w) * clip[i0] + w * clip[i0 + 1]
        warped[:, yaw] *= a
        warped[:, vel] *= a
        out[n] = warped
    return out


def follow_path(positions: np.ndarray, contacts: np.ndarray, plan: PathPlan, fps: float) -> np.ndarray:
    """Feature positions (N, T, 19, 3) of clips that start at the origin facing +Z, and their contacts
    (N, T, 4) -> the clips walked along the plan's curve from its first point, facing along it (see the
    module doc, step 3). Heights and each frame's pose about the root are kept."""
    from motiongen.models.genmm.bank import FOOT_FEATURE_INDEX
    from motiongen.represent.features import _rotate_y, heading_angles

    P = np.asarray(positions, dtype=np.float64)
    N, T = P.shape[:2]
    curve = plan.path.curve()
    lookahead = max(0.4, LOOKAHEAD_S * plan.pace)
    limit = MAX_CORRECTION / fps
    out = np.empty_like(P)
    for n in range(N):
        clip = P[n]
        theta = np.unwrap(heading_angles(clip))
        root = clip[:, 0] * np.array([1.0, 0.0, 1.0])
        local = _rotate_y(clip - root[:, None], -theta[:, None])               # the pose about the root, heading frame
        own_step = _rotate_y(root[1:] - root[:-1], -theta[:-1])[:, [0, 2]]   # (T-1, 2) the clip's step, heading frame
        turn = np.diff(theta)
        feet = local[:, FOOT_FEATURE_INDEX][..., [0, 2]]                        # (T, 4, 2)
        planted = contacts[n, :-1] & contacts[n, 1:]
        p = np.empty((T, 2))
        h = np.empty(T)
        p[0] = curve.samples[0]
        h[0] = curve.heading_at(0.0, window=0.1)
        s = 0.0
        for t in range(T - 1):
            s = _progress(curve, p[t], s)
            ahead = curve.point_at(s + lookahead)
            natural = h[t] + turn[t]
            correction = 0.0
            if curve.length - s > 0.3 and np.linalg.norm(ahead - p[t]) > 1e-6:
                correction = float(np.clip(CORRECTION_GAIN * wrap_angle(heading_of(ahead - p[t]) - natural), -limit, limit))
            h[t + 1] = natural + correction
            step = _rot(own_step[t], h[t])
            if planted[t].any() and correction != 0.0:
                # the planted feet stay where they are: the step that keeps them under the corrected heading,
                # less the one that kept them under the natural heading (the clip's own step already holds that)
                k = planted[t]
                kept_new = _rot(feet[t + 1, k], h[t + 1])
                kept_natural = _rot(feet[t + 1, k], natural)
                step = step + (kept_natural - kept_new).mean(axis=0)
            p[t + 1] = p[t] + step
        moved = _rotate_y(local, h[:, None])
        moved[..., 0] += p[:, None, 0]
        moved[..., 2] += p[:, None, 1]
        out[n] = moved
    return out


def _rot(v: np.ndarray, angle: float) -> np.ndarray:
    """Floor vectors (..., 2) in (x, z) turned by a heading angle (about +Y, as _rotate_y)."""
    c, s = np.cos(angle), np.sin(angle)
    v = np.asarray(v, dtype=np.float64)
    return np.stack([c * v[..., 0] + s * v[..., 1], -s * v[..., 0] + c * v[..., 1]], axis=-1)


def _progress(curve, point: np.ndarray, last: float, back: float = 0.2, ahead: float = 1.0) -> float:
    """Arc length of the curve's sample nearest ``point`` within [last - back, last + ahead] (a path that
    crosses itself is followed in order)."""
    lo = np.searchsorted(curve.s, last - back)
    hi = max(lo + 1, np.searchsorted(curve.s, last + ahead, side="right"))
    d = ((curve.samples[lo:hi] - point) ** 2).sum(axis=1)
    return float(curve.s[lo + int(np.argmin(d))])


__all__ = ["with_stop", "clip_travel", "Steering", "steered_choice", "warp_raw", "follow_path", "planned_root", "pace_range", "synthesis_frames"]
