"""Shared fixtures: paths to the committed CMU excerpts and the (optional) full shared data."""

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "tests" / "data" / "cmu"
SHARED_CMU_ZIP = ROOT.parent / "shared" / "data" / "cmu" / "cmu-mocap.zip"
SHARED_CMU_INDEX = ROOT.parent / "shared" / "data" / "cmu" / "subset.tsv"


@pytest.fixture
def cmu_dir() -> Path:
    return DATA


@pytest.fixture
def shared_zip() -> Path:
    if not SHARED_CMU_ZIP.is_file():
        pytest.skip(f"full shared CMU data not present at {SHARED_CMU_ZIP}")
    return SHARED_CMU_ZIP
