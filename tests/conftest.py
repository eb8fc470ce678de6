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
