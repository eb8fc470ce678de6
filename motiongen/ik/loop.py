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


def solve_loop(targets, skeleton, fps: float, config=None, *, travel, contacts=None, margin: int = LOOP_MARGIN):
    """:func:`motiongen.ik.solve` for a loop: targets (T, 19, 3) m world, ``travel`` (3,) m the root's
    move per cycle, ``contacts`` (T, 4) bool or None. Returns the IKResult of the T frames."""
    from motiongen.ik.solver import IKResult, solve

    P = np.asarray(targets, dtype=np.float64)
    travel = np.asarray(travel, dtype=np.float64).reshape(3)
    if P.ndim != 3 or P.shape[0] < 2:
        raise IKError(f"a loop needs targets (T >= 2, 19, 3), got shape {P.shape}")
    T = P.shape[0]
    m = min(int(margin), T)
    ext = cycle_extend(P, m, travel)
    c_ext = None if contacts is None else cycle_extend(np.asarray(contacts, dtype=bool), m)
    r = solve(ext, skeleton, fps, config, contacts=c_ext)
    motion = r.motion.slice(m, m + T)   # signs stay continuous: a slice of a continuous solve
    return IKResult(motion, r.position_error_m[m:m + T], r.bone_length_error_m, {**r.stats, "loop_margin_frames": m})


def in_place(motion: Motion, travel) -> Motion:
    """A solved loop with its horizontal travel per cycle removed (linearly over the T frames)."""
    travel = np.asarray(travel, dtype=np.float64).reshape(3) * np.array([1.0, 0.0, 1.0])
    T = motion.num_frames
    root = np.array(motion.root_positions) - np.arange(T)[:, None] / T * travel[None, :]
    return motion.replace(root_positions=root)
