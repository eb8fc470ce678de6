"""Resampling a Motion to another frame rate (the seed trains at 30 fps).

Rotations are interpolated with slerp and the root linearly, at the new frame times ``i / fps_new``
(frames past the source's last frame time are not made up: the new clip ends at or before it).

No low-pass step, on purpose: CMU captures at 120 Hz and human motion has almost no energy above
the 15 Hz Nyquist limit of 30 fps (``benchmarks/resample_spectrum.py`` measures the share of joint
position variance above 15 Hz over the shared trials), and filtering would have to average rotations
(or positions, which shortens bones on fast limbs). Decimating 120 -> 30 picks every 4th frame
exactly, because slerp at t = 0 returns the source frame.
"""

from __future__ import annotations

import numpy as np

from motiongen.core import rotations as R
from motiongen.core.motion import Motion
from motiongen.errors import ValidationError


def resample(motion: Motion, fps: float) -> Motion:
    """``motion`` at ``fps`` frames per second; the same object when the rate already matches."""
    fps = float(fps)
    if not np.isfinite(fps) or fps <= 0:
        raise ValidationError(f"fps must be positive, got {fps}")
    if abs(fps - motion.fps) < 1e-9:
        return motion
    duration = (motion.num_frames - 1) / motion.fps
    n_new = int(np.floor(duration * fps + 1e-9)) + 1
    src = np.arange(n_new) * (motion.fps / fps)  # fractional source frame of each new frame
    i0 = np.clip(np.floor(src + 1e-9).astype(int), 0, motion.num_frames - 1)
    i1 = np.minimum(i0 + 1, motion.num_frames - 1)
    w = np.clip(src - i0, 0.0, 1.0)
    rot = R.slerp(motion.rotations[i0], motion.rotations[i1], w[:, None] * np.ones(motion.skeleton.num_joints))
    rot = R.make_continuous(rot, axis=0)
    root = motion.root_positions[i0] * (1 - w[:, None]) + motion.root_positions[i1] * w[:, None]
    tr = None
    if motion.joint_translations is not None:
        tr = motion.joint_translations[i0] * (1 - w[:, None, None]) + motion.joint_translations[i1] * w[:, None, None]
    meta = dict(motion.meta)
    meta["resampled_from_fps"] = motion.fps
    return Motion(motion.skeleton, fps, rot, root, motion.name, meta, tr)


def resample_loop(motion: Motion, fps: float, travel) -> Motion:
    """A loop (T frames; frame T would be frame 0 with the root moved by ``travel`` (3,) m) at ``fps``.

    The cycle must be a whole number of frames at the new rate (T · fps / motion.fps integral), so the
    new loop is seamless too; ValidationError otherwise."""
    fps = float(fps)
    if abs(fps - motion.fps) < 1e-9:
        return motion
    T = motion.num_frames
    n = T * fps / motion.fps
    if abs(n - round(n)) > 1e-6 or round(n) < 2:
        raise ValidationError(f"a loop of {T} frames at {motion.fps:g} fps lasts {T / motion.fps:g} s, which is not a whole "
                              f"number of frames at {fps:g} fps; choose a length that is")
    tr = None if motion.joint_translations is None else np.concatenate([motion.joint_translations, motion.joint_translations[:1]])
    closed = Motion(motion.skeleton, motion.fps, np.concatenate([motion.rotations, motion.rotations[:1]]),
                    np.concatenate([motion.root_positions, motion.root_positions[:1] + np.asarray(travel, dtype=np.float64)]),
                    motion.name, motion.meta, tr)
    return resample(closed, fps).slice(0, int(round(n)))
