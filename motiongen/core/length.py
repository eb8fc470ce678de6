"""Clip lengths: the one check of a requested length in seconds and its frame count (stdlib only).

Every entry point (a job's ``seconds``, ``--seconds``, ``motiongen.generate``, a generator's
``sample``) turns seconds into frames here, so the limits and their messages exist once.
"""

from __future__ import annotations

import math

#: the longest clip any entry point makes (seconds)
MAX_CLIP_SECONDS = 600.0
#: the shortest clip: a motion needs two frames to have a velocity
MIN_CLIP_FRAMES = 2


def clip_frames(seconds, fps: float, *, max_seconds: float = MAX_CLIP_SECONDS, who: str = "") -> int:
    """Frames of a clip of ``seconds`` at ``fps`` (``round(seconds * fps)``).

    Raises ValueError saying what was expected: a finite positive number, at most ``max_seconds``
    (``who`` names a generator with a lower limit than :data:`MAX_CLIP_SECONDS`), at least
    :data:`MIN_CLIP_FRAMES` frames."""
    if isinstance(seconds, bool):
        raise ValueError(f"seconds must be a number, got {seconds!r}")
    try:
        value = float(seconds)
    except (TypeError, ValueError):
        raise ValueError(f"seconds must be a number, got {seconds!r}") from None
    if not math.isfinite(value) or value <= 0:
        raise ValueError(f"seconds must be positive, got {seconds}")
    if value > max_seconds:
        limit = f"for {who}" if who else "(the clip length limit)"
        raise ValueError(f"seconds must be at most {max_seconds:g} {limit}, got {value:g}")
    frames = int(round(value * fps))
    if frames < MIN_CLIP_FRAMES:
        raise ValueError(f"{value:g} s is under {MIN_CLIP_FRAMES} frames at {fps:g} fps; use at least "
                         f"{MIN_CLIP_FRAMES / fps:.3f} s")
    return frames
