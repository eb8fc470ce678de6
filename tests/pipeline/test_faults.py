"""Faults: disk full, unwritable folder, SIGTERM, concurrent runs. After recovery nothing is lost."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.pipeline.pipeline_helpers import job_dict
from motiongen.errors import MotiongenError
from motiongen.pipeline.manifest import LockError, sha256_file
from motiongen.pipeline.run import run_job
from motiongen.schemas.job import Job, Manifest

REPO = Path(__file__).resolve().parents[2]


def _consistent(out: Path) -> Manifest:
    """The manifest lists only files that exist and verify; no temp files are left."""
    m = Manifest.model_validate_json((out / "manifest.json").read_text())
    for r in m.assets:
        assert sha256_file(out / r.path) == r.sha256
    assert not [p.name for p in out.iterdir() if p.name.startswith(".") and "tmp" in p.name]
    return m


FULL_DISK_SCRIPT = """
import resource, signal, sys
signal.signal(signal.SIGXFSZ, signal.SIG_IGN)       # a write past the limit then fails with EFBIG
limit = int(sys.argv[1])
resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
from motiongen.cli import main
main(["run", sys.argv[2], "--quiet"])
"""


def test_disk_full_then_rerun_completes(tiny_model, tmp_path):
    """A write that the OS refuses part-way through a batch (here the file-size limit, which needs no root
    and no mount, as a full disk would) stops the run with an error naming the file; finished assets stay
    listed and valid; after making room the rerun makes only the missing ones."""
    out = tmp_path / "out"
    small = job_dict(tiny_model, out, count=4, formats=("usda",))["assets"][0]
    big = {**small, "group": "long", "seconds": 8.0, "name": "long_{index:04d}"}
    job = tmp_path / "job.json"
    job.write_text(json.dumps({"output": str(out), "chunk_size": 4, "assets": [small, big]}))
    probe = tmp_path / "probe"
    run_job(Job.model_validate({"output": str(probe), "assets": [small | {"count": 1}, big | {"count": 1}]}), progress=False)
    sizes = sorted(p.stat().st_size for p in probe.glob("*.usda"))
    limit = (sizes[0] + sizes[1]) // 2   # the short clips fit, the long ones do not: the "disk" fills half-way
    env = dict(os.environ, PYTHONPATH=str(REPO))
    res = subprocess.run([sys.executable, "-c", FULL_DISK_SCRIPT, str(limit), str(job)], env=env, capture_output=True, text=True)
    assert res.returncode == 1 and "long_0000" in res.stderr and "File too large" in res.stderr, res.stderr[-800:]
    m = _consistent(out)
    done = {r.path for r in m.assets}
    assert len(done) == 4 and all(p.endswith(".usda") and not p.startswith("long") for p in done)
    res = subprocess.run([sys.executable, "-m", "motiongen.cli", "run", str(job), "--quiet"], env=env, capture_output=True, text=True)
    assert res.returncode == 0, res.stderr[-800:]
    assert "written 4, already complete 4" in res.stdout
    assert len(_consistent(out).assets) == 8


def test_unwritable_output_folder(tiny_model, tmp_path):
    parent = tmp_path / "ro"
    parent.mkdir()
    parent.chmod(0o555)
    if os.geteuid() == 0:  # root ignores modes: the immutable attribute stops it too
        subprocess.run(["chattr", "+i", str(parent)], check=True, capture_output=True)
    try:
        d = job_dict(tiny_model, parent / "out", count=2)
        with pytest.raises(MotiongenError, match="output folder"):
            run_job(Job.model_validate(d), progress=False)
        assert not (parent / "out").exists()
    finally:
        if os.geteuid() == 0:
            subprocess.run(["chattr", "-i", str(parent)], capture_output=True)
        parent.chmod(0o700)


def test_sigterm_finishes_the_asset_in_flight_and_exits_cleanly(tiny_model, tmp_path):
    out = tmp_path / "out"
    job = tmp_path / "job.json"
    n = 40
    marker, release = tmp_path / "at5", tmp_path / "go"
    d = job_dict(tiny_model, out, count=n, formats=("usda",))
    d["hooks"] = {"after_export": [{"hook": "tests.pipeline.slow_hooks:pause_at", "kwargs": {"n": 5, "marker": str(marker), "release": str(release)}}]}
    job.write_text(json.dumps(d))
    env = dict(os.environ, PYTHONPATH=f"{REPO}{os.pathsep}{Path(__file__).parent}")
    proc = subprocess.Popen([sys.executable, "-m", "motiongen.cli", "run", str(job), "--quiet"], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 300
    while not marker.exists() and proc.poll() is None and time.time() < deadline:
        time.sleep(0.01)  # the child says when it is at asset 5 (and holds there)
    assert marker.exists()
    proc.send_signal(signal.SIGTERM)  # arrives while asset 5 is in flight
    release.write_text("go")
    stdout, stderr = proc.communicate(timeout=120)
    assert proc.returncode == 143, (stdout, stderr)
    assert "interrupted by a signal" in stdout
    m = _consistent(out)
    files = {p.name for p in out.glob("*.usda")}
    assert {r.path for r in m.assets} == files and len(files) == 5  # the asset in flight finished, nothing after it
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
