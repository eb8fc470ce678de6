"""A small real batch for the gallery tests: genmm clips written by a job, with a glb group, a group
written only as USD and BVH, and a clip whose name and hook metadata carry markup."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

MARKUP_NAME = '"><img src=x onerror="window.__motiongen_injected=true">{index}'
MARKUP_NOTE = '<script>window.__motiongen_injected = true</script><b>bold</b>'


def make_batch(out: Path) -> Path:
    import motiongen

    job = {
        "output": str(out),
        "assets": [
            {"group": "walks", "kind": "walk", "count": 4, "seconds": 2, "seed": 40, "formats": ["glb"]},
            {"group": "runs", "kind": "run", "count": 2, "seconds": 2, "seed": 60, "formats": ["usda", "bvh"]},
            {"group": "odd", "kind": "jump", "count": 1, "seconds": 2, "seed": 80, "formats": ["glb"], "name": MARKUP_NAME},
        ],
    }
    motiongen.run(job)
    # what an after_export hook may add to a record: shown as text, never as markup
    manifest = out / "manifest.json"
    data = json.loads(manifest.read_text())
    for rec in data["assets"]:
        if rec["group"] == "odd":
            rec["extra"]["reviewer_note"] = MARKUP_NOTE
    manifest.write_text(json.dumps(data, indent=1) + "\n")
    return out


@pytest.fixture(scope="session")
def batch_template(tmp_path_factory) -> Path:
    return make_batch(tmp_path_factory.mktemp("gallery-batch") / "out")


@pytest.fixture
def batch(batch_template, tmp_path) -> Path:
    """A private copy of the batch (tests write galleries and remove files in it)."""
    out = tmp_path / "out"
    shutil.copytree(batch_template, out)
    return out
