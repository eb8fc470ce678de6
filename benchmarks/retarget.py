"""Retargeting speed: frames per second onto the test rigs, and end-to-end export with --rig.

1. ``--clips`` generated 4-s clips (genmm, IK with the foot cleanup) are retargeted onto each test rig
   of ``tests/retarget/rigs.py`` (Mixamo glTF, Unreal glTF, CC USD, Rigify and Biovision BVH): frames
   per second clip by clip, 16 clips per call (``retarget_many``, a job's chunk; bit-identical results),
   and that with one process per core (``--workers``), the clips dealt round-robin.
2. The acceptance figures per rig over 12 clips (walk, run, jump, dance), worst clip per column.
3. ``motiongen export --format glb --rig <Mixamo test rig> --count N --seconds 4 --workers W`` (W = one
   worker per core) against the same export without ``--rig``, in the same run: clips per second and per
   core, the process start included (and the steady rate after the first chunk, from the files' times).

    python benchmarks/retarget.py --clips 64 --count 1000
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests" / "retarget"))


def make_rigs(folder: Path) -> dict[str, Path]:
    import rigs

    table = {"mixamo": (rigs.MIXAMO, rigs.write_gltf, ".glb"), "unreal": (rigs.UNREAL, rigs.write_gltf, ".glb"),
             "cc": (rigs.CC, rigs.write_usd, ".usda"), "rigify": (rigs.RIGIFY, rigs.write_bvh, ".bvh"),
             "biovision": (rigs.BIOVISION, rigs.write_bvh, ".bvh")}
    return {name: writer(spec, folder / f"{name}{ext}") for name, (spec, writer, ext) in table.items()}


def make_clips(n: int, seed: int = 0, kind: str | None = None):
    """n default 4-s clips (seeds seed..seed+n-1) from the clip engine, as (motion, contacts) pairs."""
    from motiongen.clips import build_request
    from motiongen.clips import make_clips as engine_clips
    from motiongen.schemas.job import AssetGroup

    request = build_request(AssetGroup(seconds=4.0, kind=None if kind is None else [kind]))
    return [(c.motion, c.contacts) for c in engine_clips(request, list(range(seed, seed + n)))]


def _retarget_all(args) -> tuple[int, float]:
    """(frames, seconds) retargeting ``clips`` one by one (batch 1) or ``batch`` at a time (retarget_many)."""
    rig_path, clips, batch = args
    from motiongen.core.threads import one_thread_per_process

    one_thread_per_process()   # as an export worker runs
    from motiongen.retarget import load_rig, map_joints
    from motiongen.retarget.solve import retarget_many

    rig = load_rig(rig_path)
    mapping = map_joints(rig)
    retarget_many(clips[:batch], rig, mapping)          # warm-up (the rig's constants are cached)
    t0 = time.perf_counter()
    frames = 0
    for s in range(0, len(clips), batch):
        frames += sum(a.num_frames for a in retarget_many(clips[s:s + batch], rig, mapping))
    return frames, time.perf_counter() - t0


def fidelity_table(rigs: dict[str, Path]) -> None:
    """The acceptance figures per rig over 12 clips (walk, run, jump, dance; 3 each, seed 7), as the tests
    measure them (``motiongen.retarget.solve.fidelity``), worst clip per column."""
    from motiongen.retarget import load_rig, map_joints, retarget
    from motiongen.retarget.solve import fidelity

    clips = []
    for kind in ("walk", "run", "jump", "dance"):
        clips += make_clips(3, 7, kind)
    print(f"{'rig':10s} {'angle median/max deg':>21s} {'skating rig/source':>19s} {'on-floor median/p95/max cm':>27s} {'source p95 cm':>14s}")
    for name, path in rigs.items():
        rig = load_rig(path)
        mapping = map_joints(rig)
        rows = [fidelity(m, retarget(m, rig, mapping, contacts=c), mapping, c) for m, c in clips]
        ratio = max(r["skating_rig_mps"] / max(r["skating_source_mps"], 1e-9) for r in rows)
        print(f"{name:10s} {max(r['angle_median_deg'] for r in rows):10.2f} / {max(r['angle_max_deg'] for r in rows):5.1f}"
              f" {ratio:19.2f} {max(abs(r['contact_floor_median_m']) for r in rows) * 100:13.1f} / "
              f"{max(r['contact_floor_p95_m'] for r in rows) * 100:.2f} / {max(r['contact_floor_max_m'] for r in rows) * 100:.2f}"
              f" {max(r['source_floor_p95_m'] for r in rows) * 100:14.1f}")


def export_rate(args: list[str], count: int, workers: int) -> tuple[float, float]:
    """(clips/s over the whole command, process start included; steady clips/s after the first chunk,
    :func:`benchmarks._common.steady_rate`)."""
    from benchmarks._common import steady_rate

    with tempfile.TemporaryDirectory() as d:
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-m", "motiongen.cli", "export", "--format", "glb", "--count", str(count), "--seconds", "4",
                        "--out", d, "--quiet", "--workers", str(workers), *args], cwd=ROOT, check=True, capture_output=True)
        return count / (time.perf_counter() - t0), steady_rate(Path(d), "*.glb")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--clips", type=int, default=64)
    ap.add_argument("--count", type=int, default=1000, help="clips for the end-to-end export")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="processes (retargeting) and export workers")
    args = ap.parse_args()
    print(f"machine: {os.cpu_count()} CPUs; {args.clips} clips of 4 s (120 frames)")
    with tempfile.TemporaryDirectory() as d:
        rigs = make_rigs(Path(d))
        clips = make_clips(args.clips)
        print(f"{'rig':10s} {'frames/s: clip by clip':>23s} {'16 clips at once':>17s} {str(args.workers) + ' processes, 16 at once':>24s}")
        with ProcessPoolExecutor(args.workers) as pool:
            for name, path in rigs.items():
                f1, w1 = _retarget_all((path, clips, 1))
                f16, w16 = _retarget_all((path, clips, 16))
                parts = [clips[i::args.workers] for i in range(args.workers)]
                results = list(pool.map(_retarget_all, [(path, p, 16) for p in parts]))
                # the processes run side by side: all their frames over the slowest one's time (warm, as in a batch)
                print(f"{name:10s} {f1 / w1:23.0f} {f16 / w16:17.0f} {sum(f for f, _ in results) / max(w for _, w in results):24.0f}")
        fidelity_table(rigs)
        w = args.workers
        plain, plain_steady = export_rate([], args.count, w)
        rigged, rigged_steady = export_rate(["--rig", str(rigs["mixamo"])], args.count, w)
        print(f"end to end, {args.count} glb clips of 4 s, {w} workers on {os.cpu_count()} cores, process start included:")
        print(f"  without a rig: {plain:.1f} clips/s = {plain / w:.1f} per core (steady {plain_steady / w:.1f} per core)")
        print(f"  --rig (Mixamo-style glTF with its mesh): {rigged:.1f} clips/s = {rigged / w:.1f} per core "
              f"(steady {rigged_steady / w:.1f} per core); ratio to without {rigged / plain:.2f}")


if __name__ == "__main__":
    main()
