"""What a rerun does with a folder made by other options, and how an interrupted command ends."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from motiongen.errors import JobError
from motiongen.pipeline.run import run_job
from motiongen.schemas.job import Job, Manifest
from tests.pipeline.pipeline_helpers import job_dict

REPO = Path(__file__).resolve().parents[2]


def _files(out: Path) -> dict[str, int]:
    return {p.name: p.stat().st_mtime_ns for p in out.glob("*.glb")}


def test_only_after_export_hooks_changed_rewrites_the_records_and_keeps_the_files(tiny_model, tmp_path):
    out = tmp_path / "out"
    d = job_dict(tiny_model, out, count=3, formats=("glb",))
    d["hooks"] = {"after_export": [{"hook": "examples.hooks:add_metadata", "kwargs": {"department": "anim"}}]}
    run_job(Job.model_validate(d), progress=False)
    before = _files(out)
    d["hooks"]["after_export"][0]["kwargs"] = {"department": "fx", "shot": 12}
    summary = run_job(Job.model_validate(d), progress=False)
    assert summary.written == [] and summary.skipped == 3 and summary.records_refreshed == 3
    assert _files(out) == before   # no file rewritten
    records = Manifest.model_validate_json((out / "manifest.json").read_text()).assets
    assert all(r.extra["department"] == "fx" and r.extra["shot"] == 12 for r in records)
    assert all("department" not in r.base_extra for r in records)   # the hooks ran on the clip's own extra
    # and with the hook gone, the records go back to what the clip itself recorded
    del d["hooks"]
    run_job(Job.model_validate(d), progress=False)
    records = Manifest.model_validate_json((out / "manifest.json").read_text()).assets
    assert all("department" not in r.extra for r in records) and _files(out) == before


def test_on_change_refuse_names_the_fields_that_changed(tiny_model, tmp_path):
    out = tmp_path / "out"
    run_job(Job.model_validate(job_dict(tiny_model, out, count=2, formats=("glb",))), progress=False)
    changed = job_dict(tiny_model, out, count=2, formats=("glb",), seconds=1.5, fps=24)
    with pytest.raises(JobError) as info:
        run_job(Job.model_validate(changed), progress=False, on_change="refuse")
    msg = str(info.value)
    assert "2 assets" in msg and "seconds 1.0 -> 1.5" in msg and "fps 30.0 -> 24.0" in msg, msg
    assert "mesh" not in msg and "model" not in msg   # only what changed


def test_the_prompt_is_in_the_manifest(tmp_path):
    prompt = "a person walks for 1 second then jumps for 1 second"
    run_job(Job.model_validate({"output": str(tmp_path / "out"), "assets": [{"prompt": prompt, "count": 1, "formats": ["glb"]}]}),
            progress=False)
    (record,) = Manifest.model_validate_json((tmp_path / "out" / "manifest.json").read_text()).assets
    assert record.extra["prompt"] == prompt and list(record.extra["segments"]) == ["0_walk", "1_jump"]
    assert record.extra["prompt_plan"]["prompt"] == prompt and len(record.extra["prompt_plan"]["parts"]) == 2
    assert record.recipe["prompt"]["text"] == prompt   # a changed parse (another bank, vocabulary) is a changed recipe


def _export(tmp_path: Path, *extra: str) -> subprocess.Popen:
    env = dict(os.environ, PYTHONPATH=str(REPO))
    cmd = [sys.executable, "-m", "motiongen.cli", "export", "--format", "glb", "--seconds", "1", "--out", str(tmp_path / "out"),
           "--quiet", *extra]
    return subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


@pytest.mark.parametrize("when", ["importing", "writing"])
def test_ctrl_c_ends_with_exit_130_and_the_resume_hint(tmp_path, when):
    """Ctrl-C while the command is still importing its libraries, or while the first assets are written: no
    traceback, exit 130, one line saying how to resume; a rerun completes the batch."""
    proc = _export(tmp_path, "--count", "40")
    if when == "importing":
        time.sleep(0.3)   # inside `import torch` / the generator's load
    else:
        deadline = time.time() + 120
        while not list((tmp_path / "out").glob(".motiongen-journal-*")) and time.time() < deadline:
            time.sleep(0.02)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    lines = [line for line in err.splitlines() if line.strip()]
    assert proc.returncode == 130, err
    assert "Traceback" not in err and lines[-1] == "Aborted. Complete assets are kept: rerun the same command to resume.", err
    done = json.loads((tmp_path / "out" / "manifest.json").read_text())["assets"] if (tmp_path / "out" / "manifest.json").exists() else []
    assert len(done) < 40
    rerun = _export(tmp_path, "--count", "40")
    _, err = rerun.communicate(timeout=300)
    assert rerun.returncode == 0, err
    assert len(json.loads((tmp_path / "out" / "manifest.json").read_text())["assets"]) == 40
