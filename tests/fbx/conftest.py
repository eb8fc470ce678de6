"""FBX tests: Blender (bpy, in its own venv: MOTIONGEN_BPY_PYTHON) and Assimp's command line (assimp-utils)."""

import shutil

import pytest

RIGS_DIR = __import__("pathlib").Path(__file__).resolve().parents[1] / "data" / "rigs"


@pytest.fixture
def assimp():
    if shutil.which("assimp") is None:
        pytest.skip("Assimp's command line is not installed (apt-get install assimp-utils)")
    return shutil.which("assimp")


@pytest.fixture
def rigs():
    return RIGS_DIR
