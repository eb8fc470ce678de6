"""Shared helpers of the writers: atomic file output, metadata, validation of the Motion to write.

Every writer ends in :func:`write_atomically`: the bytes go to a temporary file in the destination
folder (same filesystem, same extension so that format-sniffing libraries pick the right encoder),
then ``os.replace`` moves it over the destination in one step. On any failure the temporary file is
removed, so no partial asset is ever left behind.
"""

from __future__ import annotations

import contextlib
import json
import os
import tempfile
from pathlib import Path
from typing import Any, Callable, Iterator

import numpy as np

from motiongen.core.motion import Motion
from motiongen.errors import ExportError
from motiongen.fileio import TEMP_PREFIX

# The process umask, read once at import (os.umask can only be read by setting it): temporary files
# are created 0600 by mkstemp; the final file gets the mode a plain open() would give it.
_UMASK = os.umask(0o022)
os.umask(_UMASK)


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


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike, overwrite: bool) -> Iterator[Path]:
    """Yield a temporary path beside ``path`` (same suffix); on success move it onto ``path``.

    The caller writes the complete file to the yielded path. If the body raises, the temporary file
    is removed and the exception propagates (OSError becomes ExportError naming ``path``).
    """
    path = check_destination(path, overwrite)
    suffix = "".join(path.suffixes[-1:])
    try:
        # The shared motiongen temp prefix: the pipeline removes such leftovers after a killed run.
        fd, tmp_name = tempfile.mkstemp(prefix=TEMP_PREFIX + path.stem + ".", suffix=suffix, dir=path.parent)
    except OSError as e:
        raise ExportError(f"cannot write {path}: {e.strerror or e}") from None
    os.close(fd)
    tmp = Path(tmp_name)
    try:
        yield tmp
        if not tmp.exists() or tmp.stat().st_size == 0:
            raise ExportError(f"writing {path} produced no data")
        if path.exists() and not overwrite:
            raise ExportError(f"{path} appeared while it was being written; pass overwrite=True to replace it")
        mode = (path.stat().st_mode & 0o7777) if path.exists() else (0o666 & ~_UMASK)
        os.chmod(tmp, mode)
        os.replace(tmp, path)
    except OSError as e:
        _remove_quietly(tmp)
        raise ExportError(f"cannot write {path}: {e.strerror or e}") from None
    except BaseException:
        _remove_quietly(tmp)
        raise


def write_atomically(path: str | os.PathLike, writer: Callable[[Path], None], overwrite: bool) -> Path:
    """Run ``writer(tmp_path)`` and move the result onto ``path``; returns the final Path."""
    with atomic_path(path, overwrite) as tmp:
        writer(tmp)
    return Path(path)


def _remove_quietly(p: Path) -> None:
    with contextlib.suppress(OSError):
        p.unlink()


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
    from motiongen import __version__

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
    return out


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
