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
