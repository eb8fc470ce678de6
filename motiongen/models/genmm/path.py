"""Root-path control for genmm (issue 24): steer the patch matching by a path, then walk the root onto it.

Three steps, each kept apart from the rest of the synthesis:

1. **Steering** (:class:`Steering`, the coarse levels of :meth:`Synthesizer.run`). A matching patch is
   ``p`` frames, at the coarsest level about a second of the clip, and its root channels (yaw rate and
   forward speed, in the body's own heading frame) describe the trajectory of the frames ahead relative
   to the patch's first frame, as motion matching's trajectory features do. Before every match at a
   steered level those channels of the clip are set to what the path asks where the clip has got to
   (closed loop on its own progress: the plan's pace, slowing to zero at the end of the path, and the
   yaw rate ``curvature x speed`` there), the candidate pool is widened (:data:`STEER_POOL`) and the
   exact choice weighs them more (:data:`STEER_WEIGHT`, :data:`YAW_WEIGHT`; :func:`steered_choice`):
   patches that move and turn as the path does win. Finer levels keep the chosen structure and refine
   the detail as without a path.
2. **Pace** (:func:`warp_raw`). Clips are synthesised :data:`WARP_LIMIT` longer than asked; each is
   then played at one constant rate in ``[1 - WARP_LIMIT, 1 + WARP_LIMIT]``, the one that ends it at the
   end of the path, so it arrives when planned. A time warp moves no planted foot.
3. **Onto the path** (:func:`follow_path`, after the root lock of decoding). The root is integrated
   again, frame by frame, from the clip's own steps and turns, with a heading correction that steers
   towards a point :data:`LOOKAHEAD_S` ahead on the curve (pure pursuit, at most
   :data:`MAX_CORRECTION` rad/s). Where a foot is planted the root's step is the one that keeps that
   foot where it is under the corrected heading, so a correction turns the body about the planted
   foot (its toe when that is down: the ball of the foot, as people pivot), and never slides it.

A clip's result depends only on its seed and the request (per-clip arithmetic, exact choices), so the
bytes are the same in any batch, shard or worker.
"""

from __future__ import annotations

import numpy as np

from motiongen.core.path import PathPlan, heading_of, wrap_angle
from motiongen.errors import ValidationError
from motiongen.models.genmm.synthesis import nearest_per_query

#: the levels of the pyramid that are steered (0 = coarsest): the ones that set the clip's structure
STEER_LEVELS = 3
#: how much more the steered root channels weigh in the exact choice than in plain matching
STEER_WEIGHT = 6.0
# (weighing the stop's zero speed more, 10 to 100 times, slowed walks to 0.2-0.3 m/s but blended standing
# patches into walking ones: foot skating 0.0006 -> 0.018 of low foot frames; so the stop is not forced)
#: the yaw rate's extra weight: less (a kind has few turning takes, and blends of mismatched turns skated: runs on
#: an L-turn 0.145 of low foot frames at 6, 0.046 at 1; the path follower does the rest of the turning)
YAW_WEIGHT = 1.0
#: candidates fetched by the coarse code search per query while steering (plain matching re-ranks 16)
STEER_POOL = 64
#: the heading of the path's tangent is read over this arc either side when it sets the yaw rate (m):
#: a body turns over a step or two, not at a point
TURN_SPREAD_M = 0.4
#: a clip is played at one rate within 1 +- this (and synthesised this much longer)
WARP_LIMIT = 0.2
#: pure pursuit: the point steered at lies this many seconds of the planned pace ahead, at least LOOKAHEAD_M
#: (a run's shorter lookahead measured worse: the limited correction overshoots the turns)
LOOKAHEAD_S = 0.45
LOOKAHEAD_M = 0.4
LOOKAHEAD_MAX_M = 1.0
#: the heading correction's gain per frame and its limit (rad/s): in the air (no foot planted: a run's flight)
#: a turn moves no foot, so it may be fast; on a planted foot the body pivots about it, which sweeps the
#: rest of the foot over the floor, so it is kept slower (a run's 0.5-m-radius corner needs the fast turns:
#: a 2 rad/s limit left runs on the S-curve 0.19 m off the path on average; 1.5 on a planted foot left
#: the worst of 20 walks 0.53 m off, 2.5 0.30 m, with the same skating)
CORRECTION_GAIN = 0.2
#: the frames whose travel sets off along the path, and the most the start's heading may differ from the tangent
OPENING_FRAMES = 10
START_OFFSET = np.radians(30.0)
MAX_CORRECTION = 6.0
MAX_PLANTED_CORRECTION = 2.5


def pace_range(speeds: np.ndarray, low: float = 10.0, high: float = 90.0) -> tuple[float, float, float]:
    """(natural pace, low, high) m/s of a kind from its takes' median travelling speeds ``speeds`` (K,):
    the median, and the ``low``/``high`` percentiles (the kind's real speed range)."""
    s = np.asarray(speeds, dtype=np.float64)
    return float(np.median(s)), float(np.percentile(s, low)), float(np.percentile(s, high))


def synthesis_frames(frames: int) -> int:
    """Frames to synthesise for a path clip of ``frames``: enough for the fastest warp."""
    return int(np.ceil((frames - 1) * (1.0 + WARP_LIMIT))) + 1


class Steering:
    """The path's targets for the root channels of the matching space, and the steered exact choice.

    The targets follow the clip's own progress (closed loop, like motion matching's trajectory features):
    before each steered match the distance each clip has covered by each frame is read off its current
    forward-speed channel, and a frame is asked for the plan's pace until the clip is within the stopping
    distance of the end (``pace * STOP_SECONDS / 2``), then for the speed of an even deceleration to zero
    at the end (``pace * sqrt(remaining / stopping distance)``), and for the yaw rate ``curvature x speed``
    at the point of the path it has reached. So a clip that matched slower walks than planned stops later,
    at the end of the path, instead of short of it. ``cols`` (2,): the (yaw rate, forward speed) columns;
    ``frames``: the clip's synthesised length at ``fps``. ``travel_of(X, fps) -> (N, L)``: the distance
    clips of a level have covered by each frame as decoding will integrate it (the root from the planted
    feet: a run's blended speed channel overstates that by about 9 %, and clips stopped 0.7 m short); None
    reads it off the speed channel."""

    def __init__(self, plan: PathPlan, frames: int, fps: float, cols: np.ndarray, offset: np.ndarray, scale: np.ndarray,
                 levels: int = STEER_LEVELS, travel_of=None):
        self.plan, self.frames, self.fps = plan, int(frames), float(fps)
        self.travel_of = travel_of
        self.cols = np.asarray(cols, dtype=np.int64)
        # matching space <-> m/s and rad/s of the two columns: raw = z * scale + offset
        self.offset, self.scale = np.asarray(offset, dtype=np.float64), np.asarray(scale, dtype=np.float64)
        self.levels = int(levels)

    @classmethod
    def for_plan(cls, plan: PathPlan, frames: int, fps: float, layout, normalizer, weights: np.ndarray,
                 travel_of=None) -> "Steering":
        """The steering of clips of ``frames`` synthesised frames at ``fps``, in the bank's matching space
        (z-scored by ``normalizer``, times the block ``weights``)."""
        yaw_col = layout.slice("root_yaw_rate").start
        fwd_col = layout.slice("root_velocity_xz").start + 1   # (x: to the left, z: forward)
        cols = np.array([yaw_col, fwd_col])
        mean, std = np.asarray(normalizer.mean, dtype=np.float64), np.asarray(normalizer.std, dtype=np.float64)
        return cls(plan, frames, fps, cols, mean[cols], std[cols] / np.asarray(weights, dtype=np.float64)[cols],
                   travel_of=travel_of)

    def active(self, level: int) -> bool:
        return level < self.levels

    def level_fps(self, frames: int) -> float:
        """The frame rate of a level of ``frames`` (every level spans the clip's duration)."""
        return self.fps * (frames - 1) / max(self.frames - 1, 1)

    def targets(self, covered: np.ndarray) -> np.ndarray:
        """(N, L, 2) raw (yaw rate rad/s, forward speed m/s) targets of clips at a level of L frames that have
        covered ``covered`` (N, L) m by each frame (see the class doc)."""
        from motiongen.core.path import STOP_SECONDS

        curve = self.plan.path.curve()
        stopping = self.plan.pace * STOP_SECONDS / 2.0
        remaining = np.maximum(curve.length - covered, 0.0)
        speed = self.plan.pace * np.sqrt(np.clip(remaining / stopping, 0.0, 1.0))
        yaw = curve.curvature_at(covered, window=TURN_SPREAD_M) * speed
        return np.stack([yaw, speed], axis=-1)

    def apply(self, X: np.ndarray) -> np.ndarray:
        """Clips (N, L, F) of a level with their steered channels set to the targets of their progress."""
        N, L = X.shape[:2]
        fps = self.level_fps(L)
        if self.travel_of is not None:
            covered = self.travel_of(X, fps)
        else:
            speed_now = X[..., self.cols[1]] * self.scale[1] + self.offset[1]
            covered = np.concatenate([np.zeros((N, 1)), np.cumsum(np.maximum(speed_now[:, :-1], 0.0), axis=1) / fps], axis=1)
        out = np.array(X, copy=True)
        out[..., self.cols] = (self.targets(covered) - self.offset) / self.scale
        return out

    def pool(self, rerank: int) -> int:
        """Candidates the coarse code search fetches per query while steering."""
        return max(int(rerank), STEER_POOL)

    def choice(self, level, queries: np.ndarray, candidates: np.ndarray) -> np.ndarray:
        """:func:`steered_choice` with this steering's columns and weight."""
        return steered_choice(level, queries, candidates, self.cols, np.array([YAW_WEIGHT, STEER_WEIGHT]))


def steered_choice(level, queries: np.ndarray, candidates: np.ndarray, cols: np.ndarray, weight) -> np.ndarray:
    """For queries (M, p, F) and candidate patch indices (M, C) (-1 = none), the candidate (M,) nearest by
    squared distance with the columns ``cols`` counted ``1 + weight`` times (``weight`` one per column);
    ties go to the lowest patch index. Per-pair elementwise sums, as :func:`~motiongen.models.genmm.synthesis.exact_choice`, so a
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
    d = diff.sum(axis=(-2, -1)) + (diff[..., cols].sum(axis=-2) * np.asarray(weight, dtype=np.float32)).sum(axis=-1)
    return nearest_per_query(M, rows, cand, d)


def clip_travel(positions: np.ndarray) -> np.ndarray:
    """(N, T) distance the root has travelled over the floor by each frame (m), of positions (N, T, 19, 3)."""
    steps = np.linalg.norm(np.diff(positions[:, :, 0][..., [0, 2]], axis=1), axis=-1)
    return np.concatenate([np.zeros((positions.shape[0], 1)), np.cumsum(steps, axis=1)], axis=1)


def warp_raw(raw: np.ndarray, travel: np.ndarray, plan: PathPlan, frames: int, fps: float, layout) -> np.ndarray:
    """Raw clips (N, T_syn, F) and their decoded root travel (N, T_syn) m -> (N, frames, F), each played at
    the constant rate a in 1 +- WARP_LIMIT (frame t samples the clip at a t, linearly; the rates, yaw and
    velocity, times a) whose travel by the last frame is nearest the plan's (the path's length: the end
    error is what a path clip is judged by), the plan's distance over time (least squares) breaking near
    ties; a on a grid of 0.005. (Tracking the whole plan instead left walks that did not stop 0.5 m past
    the end, median of 8.)"""
    yaw, vel = layout.slice("root_yaw_rate"), layout.slice("root_velocity_xz")
    t = np.arange(frames)
    # the follower cuts the corners (it steers at a point ahead), so the root travels the route, a little
    # less than the path (runs on the S-curve ran 0.3-0.6 m past the end before this)
    planned = plan.distance(t / fps) * route_length(plan) / plan.path.curve().length
    rates = np.round(np.arange(1.0 - WARP_LIMIT, 1.0 + WARP_LIMIT + 1e-9, 0.005), 6)
    out = np.empty((raw.shape[0], frames, raw.shape[2]))
    for n, clip in enumerate(raw):
        travel_n = travel[n]
        frame = np.arange(len(travel_n))
        cost = []
        for a in rates:
            along = np.interp(a * t, frame, travel_n)
            cost.append(float((along[-1] - planned[-1]) ** 2 + 0.01 * np.mean((along - planned) ** 2)))
        a = float(rates[int(np.argmin(cost))])
        u = np.minimum(a * t, len(clip) - 1.0)
        i0 = np.minimum(np.floor(u).astype(np.int64), len(clip) - 2)
        w = (u - i0)[:, None]
        warped = (1.0 - w) * clip[i0] + w * clip[i0 + 1]
        warped[:, yaw] *= a
        warped[:, vel] *= a
        out[n] = warped
    return out


def lookahead_m(plan: PathPlan) -> float:
    """How far ahead on the curve :func:`follow_path` steers at (m)."""
    return float(np.clip(LOOKAHEAD_S * plan.pace, LOOKAHEAD_M, LOOKAHEAD_MAX_M))


def route_length(plan: PathPlan) -> float:
    """About how far the root travels following the plan's curve (m): the length of the curve averaged
    over the lookahead either side (the corners cut as the pursuit cuts them; half that window left runs
    on the S-curve 0.54 m past the end at worst, this 0.29 m)."""
    from motiongen.core.path import CURVE_STEP_M

    curve = plan.path.curve()
    half = max(1, int(round(lookahead_m(plan) / CURVE_STEP_M)))
    # extended straight on past both ends, so the ends are not pulled in (a straight path keeps its length)
    steps = np.arange(half, 0, -1)[:, None] * CURVE_STEP_M
    first = curve.samples[0] - steps * _unit(curve.samples[1] - curve.samples[0])
    last = curve.samples[-1] + steps[::-1] * _unit(curve.samples[-1] - curve.samples[-2])
    padded = np.concatenate([first, curve.samples, last])
    c = np.concatenate([np.zeros((1, 2)), np.cumsum(padded, axis=0)])
    smooth = (c[2 * half + 1:] - c[:-2 * half - 1]) / (2 * half + 1)
    return float(np.linalg.norm(np.diff(smooth, axis=0), axis=1).sum())


def _unit(v: np.ndarray) -> np.ndarray:
    return v / max(float(np.linalg.norm(v)), 1e-12)


def follow_path(positions: np.ndarray, contacts: np.ndarray, plan: PathPlan, fps: float) -> np.ndarray:
    """Feature positions (N, T, 19, 3) of clips that start at the origin facing +Z, and their contacts
    (N, T, 4) -> the clips walked along the plan's curve from its first point, facing along it (see the
    module doc, step 3). Heights and each frame's pose about the root are kept."""
    from motiongen.models.genmm.bank import FOOT_FEATURE_INDEX
    from motiongen.represent.features import _rotate_y, heading_angles

    P = np.asarray(positions, dtype=np.float64)
    N, T = P.shape[:2]
    curve = plan.path.curve()
    lookahead = lookahead_m(plan)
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
        # a foot whose toe is down turns on its toe (the ball of the foot), as people pivot; else on its ankle
        planted[:, [0, 2]] &= ~planted[:, [1, 3]]
        p = np.empty((T, 2))
        h = np.empty(T)
        p[0] = curve.samples[0]
        # it sets off along the path: its heading at the start is the tangent's, less the angle its own first
        # third of a second travels off its heading (a take that opens drifting sideways: a run that did drifted
        # 0.7 m off before the correction caught it), at most START_OFFSET
        early = min(OPENING_FRAMES, T - 1)
        drift = own_step[:early].sum(axis=0)
        offset = float(np.arctan2(drift[0], drift[1])) if np.linalg.norm(drift) > 0.05 else 0.0
        h[0] = curve.heading_at(0.0, window=0.1) - float(np.clip(offset, -START_OFFSET, START_OFFSET))
        s = 0.0
        for t in range(T - 1):
            s = _progress(curve, p[t], s)
            ahead = curve.point_at(s + lookahead)
            natural = h[t] + turn[t]
            correction = 0.0
            if curve.length - s > 0.3 and np.linalg.norm(ahead - p[t]) > 1e-6:
                limit = (MAX_PLANTED_CORRECTION if planted[t].any() else MAX_CORRECTION) / fps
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


__all__ = ["clip_travel", "Steering", "steered_choice", "warp_raw", "follow_path", "pace_range", "synthesis_frames"]
