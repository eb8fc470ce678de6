"""Shared fixtures: paths to the committed CMU excerpts and the (optional) full shared data."""

from pathlib import Path

import os

import pytest
from hypothesis import settings

# Shared, noisy machines: no per-example deadlines. CI explores a fixed set of examples
# (derandomize) so a landing never depends on luck; local runs keep exploring new ones.
settings.register_profile("default", deadline=None)
settings.register_profile("ci", deadline=None, derandomize=True)
settings.load_profile("ci" if os.environ.get("CI") else "default")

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


# Under CI, a skip is a failure unless it is one of the documented ones (the full shared CMU data is
# not there): a broken import, a missing validator or a missing tool must not pass as "skipped".
ALLOWED_CI_SKIPS = ("full shared CMU data not present", "shared CMU archive not found", "needs the prepared dataset",
                    # the golden bytes belong to the CPU that recorded them (tests/golden_cases.py)
                    "golden bytes were recorded on a CPU whose floating-point libraries compute other bits")


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    report = outcome.get_result()
    if not os.environ.get("CI") or not report.skipped or hasattr(report, "wasxfail"):
        return
    reason = str(report.longrepr[2] if isinstance(report.longrepr, tuple) else report.longrepr)
    if any(a in reason for a in ALLOWED_CI_SKIPS):
        return
    report.outcome = "failed"
    report.longrepr = f"skipped under CI, which allows only the shared-data skips: {reason}"


# FBX is written and read by Blender (motiongen.blender), in a Python of its own with bpy: `make test` installs
# it (.venv-bpy) and points MOTIONGEN_BPY_PYTHON at it. Every test that touches FBX — tests/fbx, and the
# registry-wide tests' fbx cases — carries the `fbx` marker; where no bpy is found they skip (under CI, a skip
# is a failure: CI must have Blender).
NO_BPY = "Blender's bpy is not installed (motiongen setup fbx, or MOTIONGEN_BPY_PYTHON)"


def _uses_fbx(item) -> bool:
    if item.get_closest_marker("fbx") is not None:
        return True
    params = getattr(getattr(item, "callspec", None), "params", {})
    return any(isinstance(v, str) and v.lower() in ("fbx", ".fbx") for v in params.values())


def pytest_collection_modifyitems(config, items):
    for item in items:
        if _uses_fbx(item) and item.get_closest_marker("fbx") is None:
            item.add_marker(pytest.mark.fbx)


def has_bpy() -> bool:
    from motiongen.blender import BlenderMissing, bpy_python

    try:
        bpy_python()
    except BlenderMissing:
        return False
    return True


def pytest_runtest_setup(item):
    if item.get_closest_marker("fbx") is not None and item.get_closest_marker("no_bpy_needed") is None and not has_bpy():
        pytest.skip(NO_BPY)
