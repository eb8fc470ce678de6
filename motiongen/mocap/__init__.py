"""Mocap readers (ASF/AMC, BVH) -> Motion, the canonical CMU skeletons, and resampling.

No torch and no pxr here (a test checks it).
"""

from __future__ import annotations

from pathlib import Path

from motiongen.core.motion import Motion
from motiongen.errors import MotionFormatError
from motiongen.mocap.asfamc import find_sibling_asf, load_asfamc, read_amc, read_asf
from motiongen.mocap.bvh import CMU_SCALE, read_bvh
from motiongen.mocap.resample import resample

READABLE_EXTENSIONS = (".bvh", ".amc")


def load(path: str | Path, *, fps: float | None = None, asf: str | Path | None = None, scale: float | None = None,
         drop_tpose="auto") -> Motion:
    """Read any mocap file motiongen understands -> Motion in meters.

    ``.bvh``: any skeleton; ``.amc``: with ``asf`` or the CMU sibling ``<subject>.asf``. ``fps`` is the
    true capture rate when known (AMC default 120; BVH default: its header). ``scale`` is meters per
    file unit (default: from the ASF units; CMU BVH 0.056444; other BVH centimeters).
    """
    path = Path(path)
    ext = path.suffix.lower()
    if ext == ".bvh":
        return read_bvh(path, fps=fps, scale=scale, drop_tpose=drop_tpose)
    if ext == ".amc":
        return load_asfamc(path, asf, fps=fps, scale=scale)
    raise MotionFormatError(f"unknown mocap file type {ext or '(none)'!r}; expected one of {', '.join(READABLE_EXTENSIONS)}", path)


__all__ = ["load", "read_bvh", "read_asf", "read_amc", "load_asfamc", "find_sibling_asf", "resample", "CMU_SCALE", "READABLE_EXTENSIONS"]
