"""Fixtures of the pipeline tests: a tiny, really trained VRNN checkpoint (committed, not trained here)."""

from pathlib import Path

import pytest

TINY_VRNN = Path(__file__).resolve().parents[1] / "data" / "models" / "vrnn-tiny.pt"


@pytest.fixture(scope="session")
def tiny_model() -> Path:
    """The committed tiny VRNN (``tests/data/models/make_tiny_models.py`` rebuilds it)."""
    return TINY_VRNN
