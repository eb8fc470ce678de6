"""Fixtures of the model tests."""

from __future__ import annotations

import pytest

from tests.models._tiny_models import write_dataset


@pytest.fixture(scope="session")
def dataset_file(tmp_path_factory):
    return write_dataset(tmp_path_factory.mktemp("data") / "tiny.npz")
