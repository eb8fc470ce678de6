"""File helpers shared by every writer (stdlib only): atomic output and SHA-256.

Every file motiongen writes goes through :func:`atomic_output`: the content is written to a temp
file in the destination folder (prefix :data:`TEMP_PREFIX`, so an interrupted run's leftovers are
recognised and removed by the pipeline), then renamed onto the destination in one step. On any
failure the temp file is removed, so no half-written file ever carries the final name.
"""

from __future__ import annotations

import contextlib
import hashlib
import os
import tempfile
from pathlib import Path
from typing import Iterator

TEMP_PREFIX = ".motiongen-tmp-"


def sha256_file(path: str | Path) -> str:
    """Hex SHA-256 of a file's bytes (read in 1 MiB blocks)."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


# The process umask, read once (os.umask can only be read by setting it): a new file gets the mode a
# plain open() would give it; a replaced file keeps its own.
_UMASK = os.umask(0o022)
os.umask(_UMASK)


@contextlib.contextmanager
def atomic_output(path: str | Path, suffix: str = "", *, replace: bool = True) -> Iterator[Path]:
    """Yield a temp path beside ``path`` (ending in ``suffix``, for libraries that sniff it); on
    success give it its mode (the replaced file's, else 0666 minus the umask) and rename it onto
    ``path``; on failure remove it. With ``replace=False`` a file that appeared at ``path`` meanwhile
    is not replaced (FileExistsError)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=TEMP_PREFIX + path.name + ".", suffix=suffix, dir=path.parent)
    os.close(fd)
    try:
        yield Path(tmp)
        if path.exists() and not replace:
            raise FileExistsError(f"{path} appeared while it was being written")
        mode = (path.stat().st_mode & 0o7777) if path.exists() else (0o666 & ~_UMASK)
        os.chmod(tmp, mode)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def atomic_write_bytes(path: str | Path, data: bytes) -> Path:
    with atomic_output(path) as tmp:
        with open(tmp, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
    return Path(path)


def atomic_write_text(path: str | Path, text: str) -> Path:
    return atomic_write_bytes(path, text.encode("utf-8"))
