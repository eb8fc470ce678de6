"""Seamless loops through IK: a cyclic clip is solved as a ring, not as a strip with two ends.

A loop of T frames is a cycle: frame T would be frame 0 moved by the root's travel per cycle. The
targets are extended by ``margin`` frames on both sides with the other end of the cycle (moved by
-travel before the start, +travel after the end), solved whole — the foot cleanup sees a contact that
crosses the seam as one contact, the hinge and quaternion-sign continuity run across it — and the T
frames of the cycle are cut out. So the seam is solved like every other frame.

:func:`in_place` then removes the travel from a solved loop (a treadmill cycle for engines that move
the character themselves): the root's horizontal path loses ``travel · t / T``.
"""

from __future__ import annotations

import numpy as np

from motiongen.core.motion import Motion
from motiongen.errors import IKError

#: frames solved on each side of the cycle (0.5 s at 30 fps: more than the cleanup's blends reach)
LOOP_MARGIN = 15


def cycle_extend(x: np.ndarray, margin: int, offset=None) -> np.ndarray:
    """(T, ...) cyclic -> (T + 2m, ...): the last m frames before (minus ``offset``), the first m after (plus it)."""
    T = x.shape[0]
    m = min(int(margin), T)
    off = 0.0 if offset is None else np.asarray(offset, dtype=np.float64)
    return np.concatenate([x[T - m:] - off, x, x[:m] + off])


def ring_margin(contacts: np.ndarray, margin: int = LOOP_MARGIN) -> int:
    """The frames to extend a loop of contacts (T, K) bool by on each side: at least ``margin``, and more until
    the extended strip starts and ends on a frame where no foot is down (a foot down for the whole cycle
    aside). Then no contact is cut by the strip's ends: the one that crosses the seam is there twice, whole,
    and the foot cleanup pins both copies at one place (its mean over the same frames; a contact cut short
    at one end would be pinned elsewhere there, and the foot would step at the seam)."""
    c = np.asarray(contacts, dtype=bool)
    T = c.shape[0]
    c = c[:, ~c.all(axis=0)]
    m = min(int(margin), T)
    if c.size == 0:
        return m
    for k in range(m, T + 1):
        if not c[(T - k) % T].any() and not c[(k - 1) % T].any():
            return k
    return T


def solve_loop(targets, skeleton, fps: float, config=None, *, travel, contacts=None, margin: int = LOOP_MARGIN):
    """:func:`motiongen.ik.solve` for a loop: targets (T, 19, 3) m world, ``travel`` (3,) m the root's
    move per cycle, ``contacts`` (T, 4) bool or None. Returns the IKResult of the T frames."""
    from motiongen.ik.solver import IKResult, solve

    P = np.asarray(targets, dtype=np.float64)
    travel = np.asarray(travel, dtype=np.float64).reshape(3)
    if P.ndim != 3 or P.shape[0] < 2:
        raise IKError(f"a loop needs targets (T >= 2, 19, 3), got shape {P.shape}")
    T = P.shape[0]
    m = min(int(margin), T) if contacts is None else ring_margin(np.asarray(contacts, dtype=bool), margin)
    ext = cycle_extend(P, m, travel)
    c_ext = None if contacts is None else cycle_extend(np.asarray(contacts, dtype=bool), m)
    r = solve(ext, skeleton, fps, config, contacts=c_ext)
    motion, err = close_ring(r.motion, r.position_error_m, T, m, travel)
    return IKResult(motion, err, r.bone_length_error_m, {**r.stats, "loop_margin_frames": m})


def close_ring(strip: Motion, error: np.ndarray, T: int, m: int, travel) -> tuple[Motion, np.ndarray]:
    """The T frames of a cycle out of a solved strip (T + 2m frames: the cycle extended by m on each side),
    closed: the last frames of the cycle are there twice (strip frames m + t and, one cycle earlier, t - T + m),
    and the earlier copy runs on into the cycle's frame 0 as every frame runs into the next. Where the two copies
    differ (the foot cleanup pins a contact it sees twice, or a drifting one it splits in different places), the
    cycle's last ``w`` frames cross-fade from the main copy to the earlier one (local rotations slerped, the root
    lerped, a cosine ramp), so the seam is an ordinary step and the difference is spread over ``w`` frames
    instead of landing on one. ``error`` (T + 2m,) m per frame; the cycle's is the larger of both copies'."""
    from motiongen.core import rotations as R

    travel = np.asarray(travel, dtype=np.float64).reshape(3)
    rot = np.array(strip.rotations[m:m + T])
    root = np.array(strip.root_positions[m:m + T])
    err = np.array(error[m:m + T])
    w = min(m, LOOP_MARGIN, T // 3)
    if w >= 1:
        t = np.arange(T - w, T)
        early = t - T + m                                   # the same cycle frames, one cycle earlier in the strip
        a = 0.5 - 0.5 * np.cos(np.pi * np.arange(1, w + 1) / w)   # -> 1 at the cycle's last frame
        q0, q1 = rot[t], np.array(strip.rotations[early])
        q1 = np.where(np.sum(q0 * q1, axis=-1, keepdims=True) < 0, -q1, q1)
        rot[t] = R.slerp(q0, q1, np.broadcast_to(a[:, None], q0.shape[:-1]))
        root[t] = (1 - a[:, None]) * root[t] + a[:, None] * (np.asarray(strip.root_positions[early]) + travel)
        err[t] = np.maximum(err[t], error[early])
    rot = R.make_continuous(rot / np.linalg.norm(rot, axis=-1, keepdims=True), axis=0)
    tr = None if strip.joint_translations is None else strip.joint_translations[m:m + T]
    return Motion(strip.skeleton, strip.fps, rot, root, strip.name, strip.meta, tr), err


def in_place(motion: Motion, travel) -> Motion:
    """A solved loop with its horizontal travel per cycle removed (linearly over the T frames)."""
    travel = np.asarray(travel, dtype=np.float64).reshape(3) * np.array([1.0, 0.0, 1.0])
    T = motion.num_frames
    root = np.array(motion.root_positions) - np.arange(T)[:, None] / T * travel[None, :]
    return motion.replace(root_positions=root)
