"""Running jobs end to end: determinism, shards, workers, Ray, resume after SIGKILL, hooks, manifest."""

import hashlib
import json
import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.pipeline.pipeline_helpers import job_dict
from motiongen.errors import HookError
from motiongen.pipeline.manifest import sha256_file
from motiongen.pipeline.run import run_job
from motiongen.schemas.job import Job, Manifest

REPO = Path(__file__).resolve().parents[2]


def _assets(folder: Path) -> dict[str, str]:
    return {p.relative_to(folder).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(folder.rglob("*")) if p.is_file() and not p.name.startswith(("manifest", "."))}


def _run(d, **kw):
    return run_job(Job.model_validate(d), progress=False, **kw)


def test_job_writes_valid_assets_and_manifest(tiny_model, tmp_path):
    out = tmp_path / "out"
    s = _run(job_dict(tiny_model, out, count=5))
    assert len(s.written) == 10
    m = Manifest.model_validate_json((out / "manifest.json").read_text())
    assert len(m.assets) == 10
    for r in m.assets:
        assert sha256_file(out / r.path) == r.sha256
        assert r.frames == 30 and r.fps == 30.0 and r.checkpoint_sha256 == sha256_file(tiny_model)
        assert r.ik.max_position_error_m >= r.ik.mean_position_error_m >= 0
    # Records are sorted by group, clip, then format in FORMAT_EXTENSIONS order (usda before glb).
    assert [r.path for r in m.assets][:4] == ["vrnn-tiny_0000.usda", "vrnn-tiny_0000.glb", "vrnn-tiny_0001.usda", "vrnn-tiny_0001.glb"]
    from motiongen.pipeline.validate import gltf_validator_dir, validate_gltf, validate_usd

    assert validate_usd(out / "vrnn-tiny_0000.usda") == []
    if gltf_validator_dir() is not None:
        rep = validate_gltf([out / "vrnn-tiny_0000.glb"])
        assert all(v["errors"] == 0 and v["warnings"] == 0 for v in rep.values())
    assert "glb" in s.table() and "written 10" in s.table()


def test_same_job_twice_is_byte_identical_and_shards_union_equals_whole(tiny_model, tmp_path):
    a, b, c = tmp_path / "a", tmp_path / "b", tmp_path / "c"
    _run(job_dict(tiny_model, a, count=10))
    _run(job_dict(tiny_model, b, count=10))
    assert _assets(a) == _assets(b) and len(_assets(a)) == 20
    assert (a / "manifest.json").read_bytes() == (b / "manifest.json").read_bytes()
    for i in range(3):
        _run(job_dict(tiny_model, c, count=10), shard=(i, 3))
    assert _assets(c) == _assets(a)
    shard_records = [r for i in range(3) for r in Manifest.model_validate_json((c / f"manifest-shard-{i}-of-3.json").read_text()).assets]
    whole = Manifest.model_validate_json((a / "manifest.json").read_text()).assets
    assert sorted(r.model_dump_json() for r in shard_records) == sorted(r.model_dump_json() for r in whole)


def test_a_shard_run_leaves_another_shards_journal_alone(tiny_model, tmp_path):
    """A killed shard's finished assets live in its journal until its manifest lists them (the manifest is
    rewritten only every few seconds): a run of another shard in the same folder must not delete it."""
    from motiongen.pipeline import manifest as mf

    out = tmp_path / "out"
    _run(job_dict(tiny_model, out, count=6), shard=(0, 2))
    name = "manifest-shard-0-of-2.json"
    m = Manifest.model_validate_json((out / name).read_text())
    # as if shard 0 was killed before its last manifest write: one finished asset only in a journal
    lost, rest = m.assets[-1], m.assets[:-1]
    (out / name).write_text(m.model_copy(update={"assets": rest}).model_dump_json())
    journal = out / f"{mf.JOURNAL_PREFIX}999999.jsonl"
    journal.write_text(lost.model_dump_json() + "\n")
    _run(job_dict(tiny_model, out, count=6), shard=(1, 2))
    assert journal.exists()                                   # shard 1's run kept shard 0's journal
    again = _run(job_dict(tiny_model, out, count=6), shard=(0, 2))
    assert lost.path not in {r.path for r in again.written}    # shard 0's rerun found it finished
    assert lost.path in {r.path for r in Manifest.model_validate_json((out / name).read_text()).assets}
    assert not journal.exists()                               # and, now listed, its journal is gone


def test_rerun_skips_complete_assets_and_redoes_damaged_ones(tiny_model, tmp_path):
    out = tmp_path / "out"
    _run(job_dict(tiny_model, out, count=4))
    before = {p: os.stat(out / p).st_mtime_ns for p in _assets(out)}
    (out / "vrnn-tiny_0002.glb").write_bytes(b"damaged")
    s = _run(job_dict(tiny_model, out, count=4))
    assert [r.path for r in s.written] == ["vrnn-tiny_0002.glb"] and s.skipped == 7
    after = {p: os.stat(out / p).st_mtime_ns for p in _assets(out)}
    assert all(after[p] == before[p] for p in before if p != "vrnn-tiny_0002.glb")


def test_workers_equal_single_process(tiny_model, tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    _run(job_dict(tiny_model, a, count=8, formats=("glb",)))
    _run(job_dict(tiny_model, b, count=8, formats=("glb",)), workers=2)
    assert _assets(a) == _assets(b)


def test_ray_executor_equals_local(tiny_model, tmp_path):
    ray = pytest.importorskip("ray")
    a, b = tmp_path / "a", tmp_path / "b"
    _run(job_dict(tiny_model, a, count=8, formats=("glb",)))
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False, runtime_env={"env_vars": {"PYTHONPATH": str(REPO)}})
    try:
        _run(job_dict(tiny_model, b, count=8, formats=("glb",)), executor="ray")
    finally:
        ray.shutdown()
    assert _assets(a) == _assets(b)


def test_sigkill_mid_batch_then_rerun_completes_exactly(tiny_model, tmp_path):
    out = tmp_path / "out"
    job = tmp_path / "job.json"
    n = 24
    target = random.Random(0).randint(3, n - 6)
    marker, release = tmp_path / "at", tmp_path / "go"
    d = job_dict(tiny_model, out, count=n, formats=("glb",))
    d["hooks"] = {"after_export": [{"hook": "tests.pipeline.slow_hooks:pause_at", "kwargs": {"n": target, "marker": str(marker), "release": str(release)}}]}
    job.write_text(json.dumps(d))
    cmd = [sys.executable, "-m", "motiongen.cli", "run", str(job), "--quiet"]
    env = dict(os.environ, PYTHONPATH=f"{REPO}{os.pathsep}{Path(__file__).parent}")
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 300
    while not marker.exists() and proc.poll() is None and time.time() < deadline:
        time.sleep(0.01)  # the child says when `target` assets are written (and holds there)
    assert marker.exists()
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    survivors = {p.name: p.stat().st_mtime_ns for p in out.glob("*.glb") if not p.name.startswith(".")}
    assert len(survivors) == target
    release.write_text("go")
    res = subprocess.run(cmd, env=env, capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    files = sorted(out.glob("*.glb"))
    assert len(files) == n
    final = Manifest.model_validate_json((out / "manifest.json").read_text())
    assert len(final.assets) == n and all(sha256_file(out / r.path) == r.sha256 for r in final.assets)
    assert not [p for p in out.iterdir() if p.name.startswith(".") and "tmp" in p.name]
    # Assets the killed run had completed were not written again, except the one in flight.
    rewritten = [name for name, t in survivors.items() if (out / name).stat().st_mtime_ns != t]
    assert len(rewritten) == 1


def test_hooks_from_examples_run_at_their_stages(tiny_model, tmp_path):
    out = tmp_path / "out"
    d = job_dict(tiny_model, out, count=2, formats=("usda", "glb"))
    d["hooks"] = {
        "before_export": [{"hook": "examples.hooks:ground_feet"},
                          {"hook": "examples.hooks:rename_joints", "kwargs": {"prefix": "mg_", "style": "snake"}}],
        "on_document": [{"hook": "examples.hooks:stamp_document", "kwargs": {"studio": "ACME"}}],
        "after_export": [{"hook": "examples.hooks:add_metadata", "kwargs": {"department": "anim"}}],
    }
    _run(d)
    from pxr import Usd, UsdSkel

    stage = Usd.Stage.Open(str(out / "vrnn-tiny_0000.usda"))
    assert stage.GetRootLayer().customLayerData["studio"] == "ACME"
    skel = next(UsdSkel.Skeleton(p) for p in stage.Traverse() if p.IsA(UsdSkel.Skeleton))
    assert str(skel.GetJointsAttr().Get()[0]) == "mg_hips"
    from motiongen.exporters.readback import read_usd

    lowest = read_usd(out / "vrnn-tiny_0000.usda").positions[..., 1].min()
    assert abs(lowest) < 1e-4  # grounded: the lowest foot joint touches y = 0
    m = Manifest.model_validate_json((out / "manifest.json").read_text())
    assert all(r.extra["department"] == "anim" and r.extra["projected_by"] == "genmm" for r in m.assets)
    import pygltflib

    assert pygltflib.GLTF2().load(str(out / "vrnn-tiny_0001.glb")).asset.extras["studio"] == "ACME"


def test_failing_hook_names_stage_hook_and_asset(tiny_model, tmp_path):
    d = job_dict(tiny_model, tmp_path / "out", count=2, formats=("glb",))
    d["hooks"] = {"after_ik": [{"hook": "examples.hooks:fail_always", "kwargs": {"message": "boom"}}]}
    with pytest.raises(HookError, match=r"examples.hooks:fail_always.*after_ik.*clips\[0\].*boom"):
        _run(d)
    d["on_error"] = "warn"
    s = _run(d)
    assert len(s.failed) == 2 and not s.written


def test_hook_timeout(tiny_model, tmp_path):
    d = job_dict(tiny_model, tmp_path / "out", count=1, formats=("glb",))
    d["hooks"] = {"before_export": [{"hook": "time:sleep", "timeout_s": 0.2}]}
    with pytest.raises(HookError):
        _run(d)  # time.sleep(motion) fails fast (TypeError) -> HookError; a real hang is covered below
    d["hooks"] = {"after_export": [{"hook": "tests.pipeline.slow_hooks:hang", "timeout_s": 0.3}]}
    with pytest.raises(HookError, match="did not return within 0.3 s"):
        _run(d)  # (it returns: a hang of an hour would time the test out, no wall-clock assert needed)
