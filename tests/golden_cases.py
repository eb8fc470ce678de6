"""A fixed set of outputs whose bytes are recorded in ``tests/data/golden.json``.

Every way a clip is made and written goes through here once — plain, kind, sequence, prompt, loop,
in-place, the three models, every format, rigs of the three rig formats (glTF, USD, BVH), a job whole,
in shards and with workers, the Python API, ``sample``, ``ik`` and ``convert`` — so a restructure that
changes a single byte of any asset or manifest fails ``tests/pipeline/test_golden_outputs.py``.

A change that *means* to change outputs rerecords them (and says so in its commit)::

    .venv/bin/python -m tests.golden_cases --record

The bytes are those of one CPU's floating-point libraries (numpy's SIMD transcendental functions,
OpenBLAS, torch's kernels pick code paths by CPU): :func:`math_fingerprint` hashes what those
libraries compute, is recorded with the set, and the test compares bytes only on a machine whose
fingerprint matches (elsewhere it skips, saying so).

Manifests are compared as JSON without ``job_sha256`` (it hashes the job with its rigs' absolute
paths, which differ per temporary folder); npz files by their arrays (numpy's zip members carry the
time they were written).
"""

from __future__ import annotations

import hashlib
import os
import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
GOLDEN = ROOT / "tests" / "data" / "golden.json"
CMU_BVH = ROOT / "tests" / "data" / "cmu" / "bvh" / "02" / "02_03.bvh"
#: the key of golden.json that holds the recording machine's :func:`math_fingerprint`
FINGERPRINT_KEY = "__math_fingerprint__"


def math_fingerprint() -> str:
    """SHA-256 of what the floating-point libraries the outputs depend on compute on this machine: numpy's
    elementwise functions, reductions and linear algebra, OpenBLAS products, torch's CPU kernels."""
    import torch

    rng = np.random.default_rng(0)
    x = rng.normal(size=4099)
    a, b = rng.normal(size=(67, 33)), rng.normal(size=(33, 29))
    h = hashlib.sha256()
    for arr in (np.sin(x), np.cos(x), np.arccos(np.tanh(x)), np.arctan2(x, x[::-1]), np.exp(x), np.log1p(np.abs(x)),
                np.sqrt(np.abs(x)), np.cbrt(x), np.power(np.abs(x), 0.7), np.arcsin(np.tanh(x)), np.sum(x), np.cumsum(x),
                np.mean(x.reshape(-1, 1), axis=0), a @ b, np.einsum("ij,jk->ik", a, b), np.linalg.svd(a[:9, :9])[1],
                np.linalg.inv(a[:9, :9]), np.linalg.det(a[:9, :9]), np.linalg.eigh(a[:9, :9] @ a[:9, :9].T)[0],
                np.linalg.norm(a, axis=1), x.astype(np.float32) * np.float32(1.1)):
        h.update(np.ascontiguousarray(arr).tobytes())
    g = torch.Generator().manual_seed(0)
    t = torch.randn(2, 8, 64, generator=g)
    w = torch.randn(16, 8, 5, generator=g)
    with torch.no_grad():
        torch.backends.mkldnn.enabled, before = False, torch.backends.mkldnn.enabled
        try:
            gru = torch.nn.GRU(8, 12, batch_first=True)
            for p in gru.parameters():
                p.copy_(torch.randn(p.shape, generator=g))
            for out in (torch.nn.functional.conv1d(t, w, padding=2), torch.tanh(t), torch.sigmoid(t), torch.exp(t),
                        t.reshape(16, 64) @ t.reshape(64, 16), gru(t.transpose(1, 2))[0], torch.nn.functional.leaky_relu(t, 0.2)):
                h.update(out.numpy().tobytes())
        finally:
            torch.backends.mkldnn.enabled = before
    return h.hexdigest()


def make_rigs(folder: Path) -> dict[str, Path]:
    """The three rig files of the golden set (built by ``tests.retarget.rigs``, deterministic)."""
    from tests.retarget import rigs

    folder.mkdir(parents=True, exist_ok=True)
    return {"gltf": rigs.write_gltf(rigs.MIXAMO, folder / "mixamo.glb"),
            "usd": rigs.write_usd(rigs.CC, folder / "cc.usda"),
            "bvh": rigs.write_bvh(rigs.UNREAL, folder / "unreal.bvh")}


def job_groups(rig: dict[str, Path]) -> list[dict]:
    """The asset groups of the golden job (small: 2-3 clips of 1.2-2 s each)."""
    every_format = ["usd", "usda", "usdc", "usdz", "gltf", "glb", "bvh"]
    return [
        {"group": "plain", "count": 3, "seconds": 1.5, "seed": 5, "formats": every_format, "name": "{group}/{index}"},
        {"group": "kind", "kind": "walk", "count": 2, "seconds": 1.5, "seed": 1, "formats": ["glb"], "name": "{group}/{index}"},
        {"group": "seq", "sequence": "walk:1,run:1", "count": 2, "seed": 2, "formats": ["usda"], "name": "{group}/{index}"},
        {"group": "prompt", "prompt": "a person walks for 1 second then jumps for 1 second", "count": 2, "seed": 3,
         "formats": ["glb"], "name": "{group}/{index}"},
        {"group": "loop", "kind": "walk", "loop": True, "seconds": 1.5, "count": 2, "seed": 4, "formats": ["glb", "usda", "bvh"],
         "name": "{group}/{index}"},
        {"group": "inplace", "kind": "run", "loop": True, "in_place": True, "seconds": 1.5, "count": 2, "seed": 6,
         "formats": ["gltf"], "name": "{group}/{index}"},
        {"group": "wgan", "model": "wgan-gp", "count": 2, "seconds": 2, "seed": 7, "formats": ["glb"], "name": "{group}/{index}"},
        {"group": "vrnn", "model": "vrnn", "project": False, "count": 2, "seconds": 1.5, "seed": 8, "formats": ["bvh", "usda"],
         "name": "{group}/{index}"},
        {"group": "fps", "count": 2, "seconds": 1.5, "seed": 9, "fps": 24, "formats": ["glb"], "name": "{group}/{index}"},
        {"group": "rig_gltf", "kind": "walk", "rig": str(rig["gltf"]), "count": 2, "seconds": 1.5, "seed": 10,
         "formats": ["glb", "usda", "bvh"], "name": "{group}/{index}"},
        {"group": "rig_usd", "rig": str(rig["usd"]), "count": 2, "seconds": 1.5, "seed": 11, "formats": ["usda", "glb"],
         "name": "{group}/{index}"},
        {"group": "rig_bvh", "rig": str(rig["bvh"]), "count": 2, "seconds": 1.5, "seed": 12, "formats": ["bvh", "glb"],
         "name": "{group}/{index}"},
        {"group": "rig_loop", "kind": "walk", "loop": True, "rig": str(rig["gltf"]), "count": 2, "seconds": 1.5, "seed": 13,
         "formats": ["glb"], "name": "{group}/{index}"},
    ]


def sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def manifest_digest(path: Path) -> str:
    """The manifest's content without ``job_sha256`` (see the module doc)."""
    data = json.loads(path.read_text())
    data.pop("job_sha256", None)
    return hashlib.sha256(json.dumps(data, sort_keys=True).encode()).hexdigest()


def npz_digest(path: Path) -> str:
    """The arrays of an npz file (names, dtypes, shapes, bytes), not its zip container."""
    h = hashlib.sha256()
    with np.load(path, allow_pickle=False) as data:
        for name in sorted(data.files):
            a = data[name]
            h.update(f"{name}:{a.dtype.str}:{a.shape}".encode())
            h.update(np.ascontiguousarray(a).tobytes())
    return h.hexdigest()


def folder_digests(folder: Path, prefix: str) -> dict[str, str]:
    out = {}
    for p in sorted(folder.rglob("*")):
        if not p.is_file() or p.name.startswith("."):
            continue
        rel = p.relative_to(folder).as_posix()
        out[f"{prefix}/{rel}"] = manifest_digest(p) if p.name.startswith("manifest") else \
            npz_digest(p) if p.suffix == ".npz" else sha256(p)
    return out


def run_cases(work: Path) -> dict[str, str]:
    """Make every golden output under ``work`` and return {name: digest}."""
    from click.testing import CliRunner

    import motiongen
    from motiongen.cli import cli as main

    rig = make_rigs(work / "rigs")
    groups = job_groups(rig)
    digests: dict[str, str] = {}

    # 1. the whole job in one process
    motiongen.run({"output": str(work / "job"), "chunk_size": 2, "assets": groups})
    digests.update(folder_digests(work / "job", "job"))

    # 2. shards and workers of a smaller job (plain, a rig, a loop): the same bytes
    small = [g for g in groups if g["group"] in ("plain", "rig_usd", "loop")]
    for shard in ("0/2", "1/2"):
        motiongen.run({"output": str(work / "shards"), "chunk_size": 2, "assets": small}, shard=shard)
    digests.update({k: v for k, v in folder_digests(work / "shards", "shards").items() if "manifest" not in k})
    motiongen.run({"output": str(work / "workers"), "chunk_size": 2, "assets": small}, workers=2)
    digests.update(folder_digests(work / "workers", "workers"))

    # 3. the Python API
    api = work / "api"
    motions = motiongen.generate(count=2, seconds=1.5, seed=20)
    motiongen.export(motions[0], api / "plain.glb")
    motiongen.export(motions, api / "many", format="usda")
    loops = motiongen.generate(count=1, seconds=1.5, seed=21, kind="walk", loop=True, in_place=True)
    motiongen.export(loops[0], api / "loop.glb")
    on_rig = motiongen.generate(count=1, seconds=1.5, seed=22, kind="run", rig=rig["gltf"])
    motiongen.export(on_rig[0], api / "rig.glb")
    motiongen.export(on_rig[0], api / "rig.usda")
    story = motiongen.generate(count=1, prompt="walks for 1 second then runs for 1 second", seed=23)
    motiongen.export(story[0], api / "story.bvh")
    digests.update(folder_digests(api, "api"))

    # 4. the commands that make clips outside jobs: sample, ik, convert
    cli = work / "cli"
    cli.mkdir()
    runner = CliRunner()

    def invoke(*args):
        res = runner.invoke(main, [str(a) for a in args], catch_exceptions=False)
        assert res.exit_code == 0, res.output

    invoke("sample", "genmm", "--n", 2, "--seconds", 1.5, "--seed", 30, "--out", cli / "samples.npz")
    invoke("sample", "genmm", "--n", 1, "--seconds", 1.5, "--seed", 31, "--kind", "walk", "--loop", "--out", cli / "loops.npz")
    invoke("sample", "vrnn", "--n", 1, "--seconds", 1.5, "--seed", 32, "--no-project", "--out", cli / "vrnn.npz")
    invoke("ik", cli / "samples.npz", cli / "solved.npz", "--clean-feet", "--rig", rig["gltf"])
    invoke("ik", cli / "loops.npz", cli / "loops-solved.npz", "--clean-feet", "--rig", rig["usd"])
    invoke("convert", CMU_BVH, cli / "convert.glb")
    invoke("convert", CMU_BVH, cli / "convert-canonical.usda", "--canonical")
    invoke("convert", CMU_BVH, cli / "convert-rig.glb", "--rig", rig["gltf"])
    invoke("convert", CMU_BVH, cli / "convert-rig.bvh", "--rig", rig["bvh"])
    digests.update(folder_digests(cli, "cli"))
    return digests


def main(argv: list[str]) -> int:
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:  # noqa
        tmp = os.environ.get("GOLDEN_DIR", tmp)
        digests = run_cases(Path(tmp))
    if "--record" in argv:
        digests[FINGERPRINT_KEY] = math_fingerprint()
        GOLDEN.write_text(json.dumps(digests, indent=1, sort_keys=True) + "\n")
        print(f"recorded {len(digests)} outputs in {GOLDEN}")
        return 0
    recorded = json.loads(GOLDEN.read_text())
    digests[FINGERPRINT_KEY] = math_fingerprint()
    diff = sorted(k for k in set(recorded) | set(digests) if recorded.get(k) != digests.get(k))
    print(f"{len(digests)} outputs, {len(diff)} differ from {GOLDEN.name}" + "".join(f"\n  {k}" for k in diff))
    return 1 if diff else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
