"""Checkpoint files: one ``torch.save`` archive holding only tensors, dicts, lists, str and numbers.

Layout (``FORMAT_VERSION`` 1)::

    {
      "format": "motiongen-checkpoint", "format_version": 1,
      "generator": "genmm" | "wgan-gp" | "vrnn",
      "config": {...},                    # the model's config dataclass as a dict
      "skeleton": Skeleton.to_dict(),     # the 19 feature joints the model was trained with
      "layout": FeatureLayout.to_dict(),
      "normalizer": Normalizer.to_dict(), # z-score statistics of the training split
      "state_dict": {name: tensor},       # the networks' weights (and BatchNorm buffers)
      "meta": {...},                      # provenance: data file, epoch, final metrics, ...
      "training": {...},                  # training checkpoints only: optimizer and RNG states, epoch, metrics
    }

It is always read with ``torch.load(path, weights_only=True)``: a file that would run code when
unpickled is refused by torch's restricted unpickler before anything executes, and every failure
(missing, truncated, not a zip/pickle, foreign content, wrong version) becomes a :class:`CheckpointError`.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import numpy as np
import torch

from motiongen.errors import CheckpointError

FORMAT = "motiongen-checkpoint"
FORMAT_VERSION = 1
REQUIRED = ("generator", "config", "skeleton", "layout", "normalizer", "state_dict")


def file_sha256(path: str | Path) -> str:
    from motiongen.fileio import sha256_file

    return sha256_file(path)


def _cpu(obj):
    """Plain copy of a nested structure: CPU tensors, and exact builtin types only (str subclasses such as
    ``torch.__version__``, numpy scalars and paths would need globals a weights_only load refuses)."""
    if isinstance(obj, torch.Tensor):
        return obj.detach().to("cpu").clone()
    if isinstance(obj, dict):
        return {_cpu(k): _cpu(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return (list if isinstance(obj, list) else tuple)(_cpu(v) for v in obj)
    if obj is None or type(obj) in (bool, int, float, str):
        return obj
    if isinstance(obj, bool):
        return bool(obj)
    if isinstance(obj, (int, np.integer)):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        return float(obj)
    if isinstance(obj, (str, os.PathLike)):
        return str(obj)
    if isinstance(obj, np.ndarray):
        return torch.from_numpy(np.ascontiguousarray(obj))
    raise TypeError(f"checkpoint values must be tensors or plain data, got {type(obj).__name__}")


def save_checkpoint(path: str | Path, *, generator: str, config: dict, skeleton: dict, layout: dict, normalizer: dict,
                    state_dict: dict, meta: dict | None = None, training: dict | None = None) -> Path:
    """Write a checkpoint atomically (temp file in the same folder, then rename)."""
    path = Path(path)
    payload: dict[str, Any] = {
        "format": FORMAT, "format_version": FORMAT_VERSION, "generator": generator, "config": _cpu(dict(config)),
        "skeleton": _cpu(skeleton), "layout": _cpu(layout), "normalizer": _cpu(normalizer),
        "state_dict": _cpu(dict(state_dict)), "meta": _cpu(dict(meta or {})),
    }
    if training is not None:
        payload["training"] = _cpu(training)
    path.parent.mkdir(parents=True, exist_ok=True)
    from motiongen.fileio import atomic_output

    with atomic_output(path) as tmp:
        torch.save(payload, tmp)
    return path


def load_checkpoint(path: str | Path, *, expect_generator: str | None = None) -> dict:
    """Read and check a checkpoint; returns its dict with ``"sha256"`` and ``"path"`` added.

    Raises CheckpointError for a missing, truncated, corrupt, foreign or code-carrying file.
    """
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"{path}: checkpoint file not found")
    try:
        data = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as e:  # noqa: BLE001 - any failure to read is the file's fault
        msg = str(e).strip().splitlines()[0] if str(e).strip() else type(e).__name__
        if "weights_only" in str(e) or "Unsupported global" in str(e) or "Unpickler" in type(e).__name__:
            raise CheckpointError(f"{path}: refused to load: the file holds Python objects other than tensors and plain "
                                  f"data (it could run code when unpickled); motiongen checkpoints never do ({msg})") from None
        raise CheckpointError(f"{path}: not a readable checkpoint (corrupt or truncated?): {type(e).__name__}: {msg}") from None
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise CheckpointError(f"{path}: not a motiongen checkpoint (no format marker {FORMAT!r}); "
                              "expected a file written by `motiongen train`")
    version = data.get("format_version")
    if version != FORMAT_VERSION:
        raise CheckpointError(f"{path}: checkpoint format version {version!r}, this motiongen reads version {FORMAT_VERSION}")
    missing = [k for k in REQUIRED if k not in data]
    if missing:
        raise CheckpointError(f"{path}: checkpoint is missing {missing}")
    if not isinstance(data["state_dict"], dict) or not all(isinstance(v, torch.Tensor) for v in data["state_dict"].values()):
        raise CheckpointError(f"{path}: checkpoint 'state_dict' must map names to tensors")
    for key in ("config", "skeleton", "layout", "normalizer"):
        if not isinstance(data[key], dict):
            raise CheckpointError(f"{path}: checkpoint {key!r} must be a dict")
    if expect_generator is not None and data["generator"] != expect_generator:
        raise CheckpointError(f"{path}: checkpoint is of generator {data['generator']!r}, expected {expect_generator!r}")
    data["sha256"] = file_sha256(path)
    data["path"] = str(path)
    return data
