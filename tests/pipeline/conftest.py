"""A tiny, really trained VRNN checkpoint for pipeline tests (1 epoch on a synthetic dataset)."""

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "models"))
sys.path.insert(0, str(Path(__file__).resolve().parent))  # slow_hooks.py


@pytest.fixture(scope="session")
def tiny_model(tmp_path_factory) -> Path:
    from _tiny_models import write_dataset

    from motiongen.models import train

    root = tmp_path_factory.mktemp("tiny-model")
    data = write_dataset(root / "data.npz")
    train("vrnn", data=data, out=root / "vrnn-tiny", epochs=1, overrides=("window=16", "batch_size=8"), progress=False,
          threads=1, log=lambda *a, **k: None)
    return root / "vrnn-tiny" / "model.pt"


from pipeline_helpers import job_dict  # noqa: E402,F401 - re-exported for old imports
