"""Checks shared by the writers (the Motion, the destination) and the metadata every asset carries.

Writing itself is :func:`motiongen.exporters.export`'s, through :func:`motiongen.fileio.atomic_output`
(the one place for temp files, modes and renames).
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import numpy as np

from motiongen.core.motion import Motion
from motiongen.errors import ExportError

def check_destination(path: str | os.PathLike, overwrite: bool) -> Path:
    """Validate an output path before anything is gathered or written.

    Creates missing parent folders. Raises ExportError (naming the path) when the file exists and
    ``overwrite`` is False, when the path is a folder, or when the folder cannot be created or written.
    """
    path = Path(path)
    if path.is_dir():
        raise ExportError(f"cannot write {path}: it is a folder")
    if path.exists() and not overwrite:
        raise ExportError(f"{path} already exists; pass overwrite=True (CLI: --overwrite) to replace it")
    folder = path.parent if str(path.parent) else Path(".")
    if folder.exists() and not folder.is_dir():
        raise ExportError(f"cannot write {path}: {folder} is not a folder")
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise ExportError(f"cannot write {path}: cannot create the folder {folder} ({e.strerror or e})") from None
    if not os.access(folder, os.W_OK | os.X_OK):
        raise ExportError(f"cannot write {path}: the folder {folder} is not writable")
    return path


def check_motion(motion: Motion) -> None:
    """Raise ExportError if ``motion`` is not a finite Motion (it is validated on construction, but a
    caller may have swapped arrays in through ``object.__setattr__``)."""
    if not isinstance(motion, Motion):
        raise ExportError(f"expected a motiongen.core.Motion, got {type(motion).__name__}")
    arrays = {"rotations": motion.rotations, "root_positions": motion.root_positions,
              "skeleton.offsets": motion.skeleton.offsets}
    if motion.joint_translations is not None:
        arrays["joint_translations"] = motion.joint_translations
    for name, arr in arrays.items():
        if not np.all(np.isfinite(arr)):
            raise ExportError(f"cannot export motion {motion.name!r}: {name} contains NaN or inf")


def asset_metadata(motion: Motion, metadata: dict | None) -> dict[str, Any]:
    """The metadata stored with an asset: motiongen's own keys, then ``motion.meta``, then ``metadata``.

    Keys: ``generator`` (what made the motion; "mocap" data keeps its source), ``motiongen_version``,
    ``name``, ``fps``, ``num_frames``, ``units`` ("meters, seconds") and whatever the Motion's meta
    and the caller add (seed, checkpoint hash, source file, source units, ...). Values are made
    JSON-safe: numbers, strings and booleans stay; numpy scalars become Python ones; anything else is
    JSON-encoded (lists, None) or converted with ``str``.
    """
    from motiongen._version import __version__

    out: dict[str, Any] = {
        "generator": "motiongen",
        "motiongen_version": __version__,
        "name": motion.name,
        "fps": float(motion.fps),
        "num_frames": int(motion.num_frames),
        "units": "meters, seconds",
    }
    for source in (motion.meta, metadata or {}):
        for k, v in source.items():
            out[str(k)] = _json_safe(v)
    for k in FILE_KEYS:
        if isinstance(out.get(k), str) and out[k]:
            # a take's file by its name only: an asset shows no folder of the machine that made it, and
            # the same take gives the same bytes in any checkout
            out[k] = Path(out[k].replace("\\", "/")).name
    return out


FILE_KEYS = ("source", "source_file", "asf")
"""Metadata keys holding a file path (the readers' ``meta``), written into assets as the file's name."""


def _json_safe(v):
    if isinstance(v, (bool, str)):
        return v
    if isinstance(v, (int, np.integer)):
        return int(v)
    if isinstance(v, (float, np.floating)):
        f = float(v)
        return f if np.isfinite(f) else str(f)
    if isinstance(v, dict):
        return {str(k): _json_safe(x) for k, x in v.items()}
    if isinstance(v, os.PathLike):
        return os.fspath(v)
    try:
        return json.dumps(v, default=str)
    except (TypeError, ValueError):
        return str(v)
