"""Fixtures of the exporter tests (helpers live in exporter_fixtures.py)."""

from __future__ import annotations


import pytest

from tests.exporters.exporter_fixtures import CMU_31, EXPORT_23, SMALL, make_skeleton, random_motion

SKELETONS = {"small": SMALL, "export23": EXPORT_23, "cmu31": CMU_31}


@pytest.fixture(scope="session")
def skeletons():
    return {k: make_skeleton(v) for k, v in SKELETONS.items()}


@pytest.fixture
def motion(skeletons):
    return random_motion(skeletons["small"], frames=6, seed=3)
