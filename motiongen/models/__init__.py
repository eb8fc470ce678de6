"""Generators of motion: the registry, shipped weights and checkpoint IO (docs/architecture.md §5).

    >>> from motiongen.models import load
    >>> gen = load("vrnn")                      # shipped weights motiongen/weights/vrnn.pt
    >>> batch = gen.sample(8, 4.0, seed=0)      # PositionBatch (8, 120, 19, 3), 30 fps
    >>> gen = load("runs/wgan-gp/model.pt")     # or any checkpoint path

Models: ``genmm`` (example-based patch synthesis over real motion, after GenMM; the default of
``export``/``run``), ``wgan-gp`` (temporal-convolution WGAN-GP, report §4 (2)) and ``vrnn``
(variational RNN, report §4 (3)). All implement :class:`motiongen.models.base.Generator`.
"""

from __future__ import annotations

import importlib
from importlib import resources
from pathlib import Path

from motiongen.errors import CheckpointError, ValidationError
from motiongen.models.base import Generator
from motiongen.models.checkpoint import load_checkpoint, save_checkpoint

from motiongen.registry import MODELS as REGISTRY  # name -> (generator class, training module): the one list

__all__ = ["REGISTRY", "Generator", "available", "generator_class", "training_module", "weights_path", "load",
           "load_checkpoint", "save_checkpoint", "train"]


def available() -> list[str]:
    return list(REGISTRY)


def _check_name(name: str) -> str:
    if name not in REGISTRY:
        raise ValidationError(f"unknown generator {name!r}; available: {', '.join(REGISTRY)}")
    return name


def generator_class(name: str) -> type[Generator]:
    mod, cls = REGISTRY[_check_name(name)][0].split(":")
    return getattr(importlib.import_module(mod), cls)


def training_module(name: str):
    return importlib.import_module(REGISTRY[_check_name(name)][1])


def weights_path(name: str) -> Path:
    """Where the shipped checkpoint of a registered generator lives (motiongen/weights/<name>.pt)."""
    return Path(str(resources.files("motiongen.weights").joinpath(f"{_check_name(name)}.pt")))


def load(model_or_ckpt: str | Path, *, device: str = "cpu") -> Generator:
    """A registered name ("wgan-gp", "vrnn": the shipped weights) or a checkpoint path -> Generator.

    Raises CheckpointError for a missing, corrupt, foreign or unsafe file.
    """
    key = str(model_or_ckpt)
    if key in REGISTRY:
        path = weights_path(key)
        if not path.is_file():
            raise CheckpointError(f"the shipped weights of {key!r} are missing ({path}); train them with "
                                  f"`motiongen train {key} --data DATA --out RUN` and pass RUN/model.pt")
    else:
        path = Path(key)
        if not path.is_file():
            raise CheckpointError(f"{key}: neither a registered generator ({', '.join(REGISTRY)}) nor a checkpoint file")
    return from_checkpoint(load_checkpoint(path), device=device)


def from_checkpoint(ckpt: dict, *, device: str = "cpu") -> Generator:
    """The Generator of a checkpoint dict already read by :func:`load_checkpoint`."""
    name = ckpt["generator"]
    if name not in REGISTRY:
        raise CheckpointError(f"{ckpt.get('path')}: checkpoint of unknown generator {name!r}; available: {', '.join(REGISTRY)}")
    gen = generator_class(name).from_checkpoint(ckpt)
    gen._device(device)
    return gen


def train(name: str, **kwargs) -> dict:
    """Train a registered generator; keyword arguments of :func:`motiongen.models.training.run_training`."""
    from motiongen.models.training import run_training

    module = training_module(name)
    if hasattr(module, "build_checkpoint"):  # example-based: builds its bank, no epochs
        return module.build_checkpoint(**kwargs)
    return run_training(module, **kwargs)
