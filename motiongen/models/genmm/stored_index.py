"""A large bank's search index on disk, next to its checkpoint (issue 23, a bank that scales).

At 16x the shipped bank a process spent about 25 s (56 s with two workers on two loaded cores) building the
coarse level's integer codes and their k-means lists (:func:`~motiongen.models.genmm.synthesis.build_codes`,
:func:`~motiongen.models.genmm.synthesis.build_lists`) and the novelty index's PCA codes
(:class:`~motiongen.models.genmm.novelty.NoveltyIndex`) before its first clip. Those arrays are a pure function
of the checkpoint (bank, normalizer, config, the PCA bases it holds) and of this code, so they are stored once:

* ``RUN/model.pt`` -> ``RUN/model.index.npz``: one uncompressed numpy archive of plain numeric arrays, read with
  ``np.load(allow_pickle=False)`` (no object can be unpickled from it);
* keyed by :func:`index_key`: the checkpoint's SHA-256 (its whole content, so any change of bank, normalizer or
  config misses) and :data:`INDEX_VERSION` (bumped whenever the index code changes what it builds);
* written by ``motiongen train genmm`` for a bank searched by lists, and by the first process that builds such a
  bank's index without finding it (atomic rename: two workers writing at once leave one whole file);
* a file that is missing, unreadable, of another key or of the wrong shapes is ignored and the index built as
  before: the stored arrays are exactly the built ones, so clips do not depend on which happened.

The shipped bank (exhaustive search, ~1.5 s to build) has no stored index and needs none.
"""

from __future__ import annotations

import zipfile
from pathlib import Path

import numpy as np

#: bump when build_codes / build_lists / NoveltyIndex change what they compute (a stored index of the old code
#: is then ignored and rebuilt)
INDEX_VERSION = 1
SUFFIX = ".index.npz"
KEY = "key"


def index_path(checkpoint: str | Path) -> Path:
    """Where the stored index of ``checkpoint`` lives: ``model.pt`` -> ``model.index.npz`` beside it."""
    p = Path(checkpoint)
    return p.with_name(p.stem + SUFFIX)


def index_key(checkpoint_sha256: str) -> str:
    """The key a stored index must carry to be used for the checkpoint of this SHA-256."""
    return f"genmm-index-v{INDEX_VERSION}:{checkpoint_sha256}"


def read_index(path: str | Path, key: str, prefix: str) -> dict[str, np.ndarray] | None:
    """The arrays named ``prefix`` + name of the stored index at ``path`` (as {name: array}), or None where the
    file is missing, unreadable, holds another key or none of them. Never unpickles."""
    try:
        with np.load(path, allow_pickle=False) as z:
            if KEY not in z.files or str(z[KEY]) != key:
                return None
            out = {name[len(prefix):]: z[name] for name in z.files if name.startswith(prefix)}
    except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile):
        return None
    return out or None


def write_index(path: str | Path, key: str, arrays: dict[str, np.ndarray]) -> Path | None:
    """Write ``arrays`` (plain numeric arrays, names already prefixed) and ``key`` to ``path`` atomically; None
    where the folder cannot be written (a read-only install: the index is then built at each start, as before)."""
    from motiongen.fileio import atomic_output

    for name, a in arrays.items():
        if np.asarray(a).dtype.kind not in "biuf":
            raise TypeError(f"stored index array {name!r} must be numeric, got {np.asarray(a).dtype}")
    try:
        with atomic_output(path, suffix=".npz") as tmp:
            with open(tmp, "wb") as f:
                np.savez(f, **{KEY: np.array(key)}, **arrays)
    except OSError:
        return None
    return Path(path)
