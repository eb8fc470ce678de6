"""Batches you can trust: a rerun keeps only assets made from the same recipe, one manifest lists every
asset of the folder, a kill redoes only the assets in flight, and a redone asset is byte-identical."""

import hashlib
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.pipeline.pipeline_helpers import job_dict
from motiongen.errors import JobError
from motiongen.pipeline.run import run_job
from motiongen.schemas.job import Job, Manifest

REPO = Path(__file__).resolve().parents[2]


def _run(d, **kw):
    return run_job(Job.model_validate(d), progress=False, **kw)


def _mtimes(folder: Path, pattern="*.glb") -> dict[str, int]:
    """Finished assets (not the hidden temp file a kill may leave mid-write)."""
    return {p.name: p.stat().st_mtime_ns for p in folder.glob(pattern) if not p.name.startswith(".")}


@pytest.mark.parametrize("change", [{"seconds": 1.5}, {"mesh": False}, {"ik": {"clean_feet": False}},
                                    {"ik": {"refine": True}}, {"fps": 24.0}, {"project": False}])
def test_a_rerun_with_other_options_redoes_exactly_the_affected_assets(tiny_model, tmp_path, change):
    out = tmp_path / "out"
    base = job_dict(tiny_model, out, count=4, formats=("glb",))
    first = _run(base)
    assert len(first.written) == 4
    same = _run(base)
    assert same.written == [] and same.skipped == 4
    changed = json.loads(json.dumps(base))
    changed["assets"][0].update(change)
    with pytest.raises(JobError, match="made with other options"):
        _run(changed, on_change="refuse")
    redo = _run(changed)
    assert len(redo.written) == 4 and redo.changed == 4 and redo.skipped == 0
    m = Manifest.model_validate_json((out / "manifest.json").read_text())
    assert len({r.recipe_sha256 for r in m.assets}) == 4 and all(r.recipe_sha256 for r in m.assets)
    # only the changed group is affected: a second group with its own options stays complete
    two = json.loads(json.dumps(changed))
    two["assets"].append({**base["assets"][0], "group": "other", "name": "other_{index:04d}"})
    _run(two)
    again = _run(two)
    assert again.written == [] and again.skipped == 8


def test_runs_into_one_folder_add_to_one_manifest(tiny_model, tmp_path):
    out = tmp_path / "out"
    _run(job_dict(tiny_model, out, count=3, formats=("usda",)))
    _run(job_dict(tiny_model, out, count=3, formats=("bvh",)))
    m = Manifest.model_validate_json((out / "manifest.json").read_text())
    assert sorted(r.format for r in m.assets) == ["bvh"] * 3 + ["usda"] * 3
    # a file damaged on disk drops out of the record, it does not linger as complete
    (out / m.assets[0].path).write_bytes(b"damaged")
    _run(job_dict(tiny_model, out, count=1, seed=100, formats=("glb",), name="extra_{index:04d}"))
    paths = {r.path for r in Manifest.model_validate_json((out / "manifest.json").read_text()).assets}
    assert m.assets[0].path not in paths and len(paths) == 6


def test_a_killed_run_redoes_only_the_asset_in_flight_and_matches_an_uninterrupted_one(tiny_model, tmp_path):
    n = 16
    ref = tmp_path / "ref"
    _run(job_dict(tiny_model, ref, count=n, formats=("glb",)))
    digest = lambda folder: {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in folder.glob("*.glb")  # noqa: E731
                             if not p.name.startswith(".")}
    env = dict(os.environ, PYTHONPATH=f"{REPO}{os.pathsep}{Path(__file__).parent}")
    for target in (3, 7, 12):  # kill at several points, each in a fresh folder
        out = tmp_path / f"out{target}"
        marker, release = tmp_path / f"at{target}", tmp_path / f"go{target}"
        job = tmp_path / f"job{target}.json"
        d = job_dict(tiny_model, out, count=n, formats=("glb",))
        d["hooks"] = {"after_export": [{"hook": "tests.pipeline.slow_hooks:pause_at",
                                        "kwargs": {"n": target, "marker": str(marker), "release": str(release)}}]}
        job.write_text(json.dumps(d))
        cmd = [sys.executable, "-m", "motiongen.cli", "run", str(job), "--quiet"]
        proc = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        deadline = time.time() + 300
        while not marker.exists() and proc.poll() is None and time.time() < deadline:
            time.sleep(0.01)  # the child signals the moment: `target` assets are written, the last not journaled
        assert marker.exists(), "the run never reached the chosen asset"
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        before = _mtimes(out)
        assert len(before) == target
        release.write_text("go")  # the same job again (same recipe), its hook no longer waits
        res = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=300)
        assert res.returncode == 0, res.stderr
        after = _mtimes(out)
        rewritten = [name for name, t in before.items() if after[name] != t]
        assert len(rewritten) == 1, rewritten  # exactly the asset in flight (written, not yet journaled)
        assert digest(out) == digest(ref)      # the resumed folder equals an uninterrupted run's
        assert not list(out.glob(".motiongen-journal-*"))
        assert len(Manifest.model_validate_json((out / "manifest.json").read_text()).assets) == n
