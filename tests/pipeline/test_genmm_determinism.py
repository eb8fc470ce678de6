"""The default generator's jobs are byte-identical however they run: threads, load, shards, workers, count."""

import hashlib
import json
import os
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


def _run(tmp: Path, name: str, *args: str, count: int = 5, chunk: int = 2, threads: int = 2) -> dict[str, str]:
    out = tmp / name
    job = tmp / f"{name}.json"
    job.write_text(json.dumps({"output": str(out), "chunk_size": chunk,
                               "assets": [{"count": count, "seconds": 2, "seed": 7, "formats": ["glb"]}]}))
    env = dict(os.environ, OMP_NUM_THREADS=str(threads), MKL_NUM_THREADS=str(threads), PYTHONPATH=str(REPO))
    subprocess.run([sys.executable, "-m", "motiongen.cli", "run", str(job), "--quiet", *args], env=env, check=True, capture_output=True)
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(out.glob("*.glb"))}


def test_genmm_jobs_are_byte_identical_across_threads_load_shards_workers_and_count(tmp_path):
    whole = _run(tmp_path, "whole", threads=1)
    assert len(whole) == 5
    burner = subprocess.Popen([sys.executable, "-c", "while True: pass"])  # another process loading the CPU
    try:
        assert _run(tmp_path, "loaded", threads=2) == whole
    finally:
        burner.kill()
    shards = {}
    for i in range(2):  # chunks of 2 clips: shard 0 makes clips 0-1 and 4, shard 1 clips 2-3
        shards.update(_run(tmp_path, "shards", "--shard", f"{i}/2"))
    assert shards == whole
    assert _run(tmp_path, "workers", "--workers", "2") == whole
    # a clip does not depend on the batch it is made in: other chunk sizes and counts give the same bytes
    fewer = _run(tmp_path, "fewer", count=3, chunk=16)
    assert fewer == {k: v for k, v in whole.items() if k in fewer} and len(fewer) == 3


def test_sequences_prompts_and_loops_are_byte_identical_across_shards_workers_and_ray(tmp_path):
    import pytest

    from motiongen.pipeline.run import run_job
    from motiongen.schemas.job import Job

    def job(out):
        return Job.model_validate({"output": str(out), "chunk_size": 2, "assets": [
            {"group": "seq", "sequence": "walk:1.5,run:1.5", "count": 3, "seed": 1, "formats": ["glb"], "name": "{group}_{index}"},
            {"group": "loop", "kind": "walk", "loop": True, "seconds": 2, "count": 3, "seed": 2, "formats": ["usda"], "name": "{group}_{index}"},
            {"group": "prompt", "prompt": "walks for 1 second then jumps for 1.5 seconds", "loop": True, "in_place": True, "count": 2,
             "seed": 3, "formats": ["glb"], "name": "{group}_{index}"},
            # a part of one take (climb 3 steps): the per-part guards remake clips, still from the seed alone
            {"group": "stairs", "prompt": "climbs stairs for 2 s, then waves", "seconds": 3, "count": 3, "seed": 4,
             "formats": ["glb"], "name": "{group}_{index}"}]})

    def assets(folder):
        return {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(folder.iterdir()) if p.suffix in (".glb", ".usda")}

    run_job(job(tmp_path / "whole"), progress=False)
    whole = assets(tmp_path / "whole")
    assert len(whole) == 11
    for i in range(3):
        run_job(job(tmp_path / "shards"), shard=(i, 3), progress=False)
    assert assets(tmp_path / "shards") == whole
    run_job(job(tmp_path / "workers"), workers=2, progress=False)
    assert assets(tmp_path / "workers") == whole
    ray = pytest.importorskip("ray")
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False, runtime_env={"env_vars": {"PYTHONPATH": str(REPO)}})
    try:
        run_job(job(tmp_path / "ray"), executor="ray", progress=False)
    finally:
        ray.shutdown()
    assert assets(tmp_path / "ray") == whole
