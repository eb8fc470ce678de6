"""Root-path control for genmm (issue 24): steer the patch matching by a path, then walk the root onto it.

Three steps, each kept apart from the rest of the synthesis:

1. **Steering** (:class:`Steering`, the coarse levels of :meth:`Synthesizer.run`). A matching patch is
   ``p`` frames, at the coarsest level about a second of the clip, and its root channels (yaw rate and
   forward and sideways speed, in the body's own heading frame) describe the trajectory of the frames ahead
   relative to the patch's first frame, as motion matching's trajectory features do. Before every match at
   a steered level those channels of the clip are set to what the path asks where the clip has got to
   (closed loop on its own progress: the plan's pace, slowing to zero at the end of the path, the yaw rate
   ``curvature x speed`` there, and no sideways travel: the body goes the way it faces), and the exact
   choice weighs them more (:data:`STEER_WEIGHT`, :data:`YAW_WEIGHT`, :data:`LATERAL_WEIGHT`;
   :func:`steered_choice`): patches that move and turn as the path does win. At the coarsest level the
   first :data:`STEER_FULL_PASSES` passes search the whole bank with a wider pool (:data:`STEER_POOL`,
   narrowed to :data:`STEER_SHORTLIST` by code distance plus the steered term, :func:`steered_shortlist`),
   the last refines the sources they chose; finer levels keep the chosen structure and refine the detail
   as without a path. A path clip is made of its kinds' takes that name no other kind
   (:meth:`GenMMGenerator.path_trials`: no run-and-duck or dive-roll takes in a run along a path).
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

import bisect
import math

import numpy as np

from motiongen.core.path import PathPlan
from motiongen.models.genmm.synthesis import distinct_candidates, exact_choice

#: the levels of the pyramid that are steered (0 = coarsest): the ones that set the clip's structure
STEER_LEVELS = 3
#: how much more the steered root channels weigh in the exact choice than in plain matching
STEER_WEIGHT = 6.0
# (weighing the stop's zero speed more, 10 to 100 times, slowed walks to 0.2-0.3 m/s but blended standing
# patches into walking ones: foot skating 0.0006 -> 0.018 of low foot frames; so the stop is not forced)
#: the yaw rate's extra weight: less (a kind has few turning takes, and blends of mismatched turns skated: runs on
#: an L-turn 0.145 of low foot frames at 6, 0.046 at 1; the path follower does the rest of the turning)
YAW_WEIGHT = 1.0
#: the sideways speed's extra weight (its target is zero: the path asks the body to travel the way it faces; a run
#: take that opens facing 53 deg off its travel won the opening without it, and the follower, told to face the
#: tangent, ran 0.6 m off the S-curve)
LATERAL_WEIGHT = 6.0
#: candidates fetched by the coarse code search per query while steering (plain matching re-ranks 16)
STEER_POOL = 64
#: the passes at the coarsest level that search the whole bank; the others refine their sources (the full
#: steered search is the larger part of a path clip's extra time)
STEER_FULL_PASSES = 2
#: of those, the ones the exact steered choice compares: the nearest by the integer code distance plus the
#: exact steered-column term (:func:`steered_shortlist`; the exact distances over every channel of 72 patches
#: were a third of a path clip's time)
STEER_SHORTLIST = 8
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
    at the end of the path, instead of short of it. ``cols`` (3,): the (yaw rate, forward speed, sideways speed) columns;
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
        side_col = layout.slice("root_velocity_xz").start      # (x: to the left, z: forward)
        cols = np.array([yaw_col, side_col + 1, side_col])
        mean, std = np.asarray(normalizer.mean, dtype=np.float64), np.asarray(normalizer.std, dtype=np.float64)
        return cls(plan, frames, fps, cols, mean[cols], std[cols] / np.asarray(weights, dtype=np.float64)[cols],
                   travel_of=travel_of)

    def active(self, level: int) -> bool:
        return level < self.levels

    def level_fps(self, frames: int) -> float:
        """The frame rate of a level of ``frames`` (every level spans the clip's duration)."""
        return self.fps * (frames - 1) / max(self.frames - 1, 1)

    def targets(self, covered: np.ndarray) -> np.ndarray:
        """(N, L, 3) raw (yaw rate rad/s, forward speed m/s, sideways speed m/s: 0) targets of clips at a level of L frames that have
        covered ``covered`` (N, L) m by each frame (see the class doc)."""
        from motiongen.core.path import STOP_SECONDS

        curve = self.plan.path.curve()
        stopping = self.plan.pace * STOP_SECONDS / 2.0
        remaining = np.maximum(curve.length - covered, 0.0)
        speed = self.plan.pace * np.sqrt(np.clip(remaining / stopping, 0.0, 1.0))
        yaw = curve.curvature_at(covered, window=TURN_SPREAD_M) * speed
        return np.stack([yaw, speed, np.zeros_like(speed)], axis=-1)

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

    def full_search(self, step: int) -> bool:
        """Whether pass ``step`` at the coarsest level searches the whole bank (else it refines the sources the
        previous pass chose, as the finer levels do)."""
        return step < STEER_FULL_PASSES

    def pool(self, rerank: int) -> int:
        """Candidates the coarse code search fetches per query while steering."""
        return max(int(rerank), STEER_POOL)

    def choice(self, level, queries: np.ndarray, candidates: np.ndarray, index=None) -> np.ndarray:
        """:func:`steered_choice` with this steering's columns and weight; given the level's code ``index``
        (the coarsest level's wide pool), among the :data:`STEER_SHORTLIST` of :func:`steered_shortlist`."""
        weight = np.array([YAW_WEIGHT, STEER_WEIGHT, LATERAL_WEIGHT])
        if index is not None and candidates.shape[1] > STEER_SHORTLIST:
            candidates = steered_shortlist(level, index, queries, candidates, self.cols, weight, STEER_SHORTLIST)
        return steered_choice(level, queries, candidates, self.cols, weight)


def steered_shortlist(level, index, queries: np.ndarray, candidates: np.ndarray, cols: np.ndarray, weight,
                      keep: int) -> np.ndarray:
    """Candidate patch indices (M, C) (-1 = none) of queries (M, p, F) -> (M, keep), -1 filled: per query the
    ``keep`` distinct candidates nearest by the squared distance of their integer codes (``index``, a
    :class:`~motiongen.models.genmm.synthesis.CodeIndex`: the distance plain matching ranks its pool by, in
    matching-space units) plus the steered columns' exact extra term (``cols`` counted ``weight`` more, as
    :func:`steered_choice` counts them); ties to the lower patch index. Per-pair arithmetic (the codes' dot
    products are exact integers), so a query's shortlist never depends on the others solved with it."""
    M = candidates.shape[0]
    order, valid = distinct_candidates(candidates)
    safe = np.where(valid, order, 0)
    # code distance |q - b|^2 = |q|^2 - (2 q.b - |b|^2): the bank's augmented codes hold (b, -|b|^2), and every
    # partial sum is an integer below 2^24, exact in float32 in any order (as code_search's score)
    q = index.encode(queries.reshape(M, -1).astype(np.float64))                          # (M, D) integers
    qa = np.concatenate([2.0 * q, np.ones((M, 1))], axis=1).astype(np.float32)
    score = np.einsum("mcd,md->mc", index.augmented[safe], qa)
    code_d = ((q * q).sum(axis=1)[:, None] - score.astype(np.float64)) / index.scale ** 2
    root = _root_frames(level, cols)[level.patch_start_frame(safe)[..., None] + np.arange(level.patch)]   # (M, C, p, c)
    root -= queries[:, None, :, cols].astype(np.float32)
    np.square(root, out=root)
    extra = root.sum(axis=-2).astype(np.float64)                                          # (M, C, c)
    key = np.where(valid, code_d + (extra * np.asarray(weight, dtype=np.float64)).sum(axis=-1), np.inf)
    pick = np.argsort(key, axis=1, kind="stable")[:, :keep]                              # order ascends: ties -> lower index
    out = np.take_along_axis(order, pick, axis=1)
    out[~np.isfinite(np.take_along_axis(key, pick, axis=1))] = -1
    return out


def steered_choice(level, queries: np.ndarray, candidates: np.ndarray, cols: np.ndarray, weight) -> np.ndarray:
    """For queries (M, p, F) and candidate patch indices (M, C) (-1 = none), the candidate (M,) nearest by
    squared distance with the columns ``cols`` counted ``1 + weight`` times (``weight`` one per column):
    :func:`~motiongen.models.genmm.synthesis.exact_choice` with those columns weighed (ties to the lowest patch
    index, per-pair sums: a choice never depends on how many queries are solved together)."""
    return exact_choice(level, queries, candidates, cols, weight)


def _root_frames(level, cols: np.ndarray) -> np.ndarray:
    """(Nf, len(cols)) float32: the level's frames' steered columns, contiguous (kept on the level: one copy)."""
    key = tuple(int(c) for c in cols)
    cache = level.__dict__.setdefault("_steer_columns", {})
    if key not in cache:
        cache[key] = np.ascontiguousarray(level.frames[:, list(key)])
    return cache[key]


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
        # the walk itself in plain floats (math, not numpy: a path clip spent a sixth of its time in the call
        # overheads of this loop); per clip, so a clip's bits never depend on the batch
        walk = _Walker(curve)
        px, pz = float(p[0, 0]), float(p[0, 1])
        s = 0.0
        any_planted = planted.any(axis=1).tolist()
        steps, turns = own_step.tolist(), turn.tolist()
        for t in range(T - 1):
            s = walk.progress(px, pz, s)
            ax, az = walk.point_at(s + lookahead)
            natural = float(h[t]) + turns[t]
            correction = 0.0
            if walk.length - s > 0.3 and math.hypot(ax - px, az - pz) > 1e-6:
                limit = (MAX_PLANTED_CORRECTION if any_planted[t] else MAX_CORRECTION) / fps
                correction = min(max(CORRECTION_GAIN * _wrap(math.atan2(ax - px, az - pz) - natural), -limit), limit)
            h[t + 1] = natural + correction
            sx, sz = _rot2(steps[t][0], steps[t][1], float(h[t]))
            if any_planted[t] and correction != 0.0:
                # the planted feet stay where they are: the step that keeps them under the corrected heading,
                # less the one that kept them under the natural heading (the clip's own step already holds that)
                kept = [f for f, down in zip(feet[t + 1].tolist(), planted[t].tolist()) if down]
                dx = dz = 0.0
                for fx, fz in kept:
                    nx, nz = _rot2(fx, fz, natural)
                    cx, cz = _rot2(fx, fz, float(h[t + 1]))
                    dx += nx - cx
                    dz += nz - cz
                sx += dx / len(kept)
                sz += dz / len(kept)
            px += sx
            pz += sz
            p[t + 1] = (px, pz)
        moved = _rotate_y(local, h[:, None])
        moved[..., 0] += p[:, None, 0]
        moved[..., 2] += p[:, None, 1]
        out[n] = moved
    return out


def _rot2(x: float, z: float, angle: float) -> tuple[float, float]:
    """The floor vector (x, z) turned by a heading angle (about +Y, as _rotate_y), in plain floats."""
    c, s = math.cos(angle), math.sin(angle)
    return c * x + s * z, -s * x + c * z


def _wrap(a: float) -> float:
    """An angle wrapped to [-pi, pi) (as core.path.wrap_angle), in plain floats."""
    return (a + math.pi) % (2 * math.pi) - math.pi


class _Walker:
    """A :class:`~motiongen.core.path.PathCurve` read point by point in plain floats (:func:`follow_path`)."""

    def __init__(self, curve):
        self.curve = curve
        self.s = curve.s.tolist()
        self.x, self.z = curve.samples[:, 0].tolist(), curve.samples[:, 1].tolist()
        self.length = float(curve.length)

    def point_at(self, s: float) -> tuple[float, float]:
        """The point at arc length ``s`` (clamped), linear between samples (as PathCurve.point_at)."""
        S = self.s
        if s <= 0.0:
            return self.x[0], self.z[0]
        if s >= S[-1]:
            return self.x[-1], self.z[-1]
        i = bisect.bisect_right(S, s) - 1
        w = (s - S[i]) / (S[i + 1] - S[i])
        return self.x[i] + w * (self.x[i + 1] - self.x[i]), self.z[i] + w * (self.z[i + 1] - self.z[i])

    def progress(self, x: float, z: float, last: float, back: float = 0.2, ahead: float = 1.0) -> float:
        """Arc length of the curve's sample nearest (x, z) within [last - back, last + ahead] (a path that
        crosses itself is followed in order)."""
        lo = bisect.bisect_left(self.s, last - back)
        hi = max(lo + 1, bisect.bisect_right(self.s, last + ahead))
        d = (self.curve.samples[lo:hi, 0] - x) ** 2 + (self.curve.samples[lo:hi, 1] - z) ** 2
        return self.s[lo + int(np.argmin(d))]


__all__ = ["clip_travel", "Steering", "steered_choice", "steered_shortlist", "warp_raw", "follow_path", "pace_range", "synthesis_frames"]
