"""Faults: disk full, unwritable folder, SIGTERM, concurrent runs. After recovery nothing is lost."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from pipeline_helpers import job_dict
from motiongen.errors import MotiongenError
from motiongen.pipeline.manifest import FolderLock, LockError, sha256_file
from motiongen.pipeline.run import run_job
from motiongen.schemas.job import Job, Manifest

REPO = Path(__file__).resolve().parents[2]


def _mount_tmpfs(path: Path, options: str) -> bool:
    path.mkdir(parents=True, exist_ok=True)
    res = subprocess.run(["mount", "-t", "tmpfs", "-o", options, "tmpfs", str(path)], capture_output=True)
    return res.returncode == 0


def _umount(path: Path):
    subprocess.run(["umount", "-l", str(path)], capture_output=True)


def _consistent(out: Path) -> Manifest:
    """The manifest lists only files that exist and verify; no temp files are left."""
    m = Manifest.model_validate_json((out / "manifest.json").read_text())
    for r in m.assets:
        assert sha256_file(out / r.path) == r.sha256
    assert not [p.name for p in out.iterdir() if p.name.startswith(".") and "tmp" in p.name]
    return m


def test_disk_full_then_rerun_completes(tiny_model, tmp_path):
    mnt = tmp_path / "small"
    if not _mount_tmpfs(mnt, "size=1200k"):
        pytest.skip("cannot mount a tmpfs here (needs root and mount permission)")
    try:
        out = mnt / "out"
        d = job_dict(tiny_model, out, count=24, formats=("usda",))  # ~0.4 MB each: the disk fills
        with pytest.raises(MotiongenError, match="No space left|cannot write"):
            run_job(Job.model_validate(d), progress=False)
        m = _consistent(out)
        assert 0 < len(m.assets) < 24
        # Make room (grow the volume) and rerun: only the missing assets are made.
        done = {r.path for r in m.assets}
        subprocess.run(["mount", "-o", "remount,size=20m", str(mnt)], check=True)
        s = run_job(Job.model_validate(d), progress=False)
        assert {r.path for r in s.written}.isdisjoint(done)
        assert len(_consistent(out).assets) == 24
    finally:
        _umount(mnt)


def test_unwritable_output_folder(tiny_model, tmp_path):
    mnt = tmp_path / "ro"
    if not _mount_tmpfs(mnt, "size=1m,ro"):
        pytest.skip("cannot mount a read-only tmpfs here")
    try:
        d = job_dict(tiny_model, mnt / "out", count=2)
        with pytest.raises(MotiongenError, match="output folder"):
            run_job(Job.model_validate(d), progress=False)
        assert not (mnt / "out").exists()
    finally:
        _umount(mnt)


def test_sigterm_finishes_the_asset_in_flight_and_exits_cleanly(tiny_model, tmp_path):
    out = tmp_path / "out"
    job = tmp_path / "job.json"
    n = 40
    job.write_text(json.dumps(job_dict(tiny_model, out, count=n, formats=("usda",))))
    env = dict(os.environ, PYTHONPATH=str(REPO))
    proc = subprocess.Popen([sys.executable, "-m", "motiongen.cli", "run", str(job), "--quiet"], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 60
    while time.time() < deadline and len(list(out.glob("*.usda"))) < 5:
        time.sleep(0.01)
    proc.send_signal(signal.SIGTERM)
    stdout, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 143, (stdout, stderr)
    assert "interrupted by a signal" in stdout
    m = _consistent(out)
    files = {p.name for p in out.glob("*.usda")}
    assert {r.path for r in m.assets} == files  # every finished file is in the manifest
    assert len(files) < n
    res = subprocess.run([sys.executable, "-m", "motiongen.cli", "run", str(job), "--quiet"], env=env, capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    assert len(_consistent(out).assets) == n


def test_second_run_on_the_same_folder_is_refused(tiny_model, tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    holder = subprocess.Popen([sys.executable, "-c", "import sys, time\nfrom pathlib import Path\n"
                               "from motiongen.pipeline.manifest import FolderLock\n"
                               f"l = FolderLock(Path({str(out)!r})).__enter__()\nprint('locked', flush=True)\ntime.sleep(30)"],
                              env=dict(os.environ, PYTHONPATH=str(REPO)), stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "locked"
        with pytest.raises(LockError, match=r"in use by another motiongen run \(pid \d+\)"):
            run_job(Job.model_validate(job_dict(tiny_model, out, count=1)), progress=False)
    finally:
        holder.kill()
        holder.wait()
    # The holder died without unlocking: its stale lock is taken over.
    s = run_job(Job.model_validate(job_dict(tiny_model, out, count=1)), progress=False)
    assert len(s.written) == 2 and not (out / ".motiongen.lock").exists()
