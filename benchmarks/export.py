"""Export speed and size: seconds per 4-second 30 fps clip (120 frames, 23 joints) and bytes per file.

Prints one row per registered format extension, with the default body mesh and without it (the
mesh is built once per skeleton and cached; its build time is printed separately). Run:

    .venv/bin/python benchmarks/export.py [--repeat N]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from motiongen.core import Motion  # noqa: E402
from motiongen.core import rotations as R  # noqa: E402
from motiongen.exporters import FORMATS, export  # noqa: E402


def export_skeleton():
    try:
        from motiongen.mocap.canonical import default_export_skeleton

        return default_export_skeleton()
    except Exception:  # the readers are optional for this benchmark
        sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "exporters"))
        from exporter_fixtures import EXPORT_23, make_skeleton

        return make_skeleton(EXPORT_23)


def clip(skeleton, frames: int = 120, fps: float = 30.0, seed: int = 0) -> Motion:
    """A smooth, walk-like clip: sinusoidal joint rotations and a root moving forward."""
    rng = np.random.default_rng(seed)
    t = np.arange(frames) / fps
    J = skeleton.num_joints
    amp = rng.uniform(0.05, 0.6, size=(J, 3))
    phase = rng.uniform(0, 2 * np.pi, size=(J, 3))
    rotvec = amp * np.sin(2 * np.pi * 1.0 * t[:, None, None] + phase)
    root = np.stack([0.05 * np.sin(2 * np.pi * t), 0.95 + 0.02 * np.sin(4 * np.pi * t), 1.4 * t], axis=1)
    return Motion(skeleton, fps, R.make_continuous(R.from_rotation_vector(rotvec)), root, name="bench")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=7, help="timed runs per format (median reported)")
    args = ap.parse_args(argv)

    skeleton = export_skeleton()
    motion = clip(skeleton)
    from motiongen.exporters.mesh import body_mesh

    t0 = time.perf_counter()
    body = body_mesh(skeleton)
    mesh_s = time.perf_counter() - t0  # includes importing trimesh
    print(f"clip: {motion.num_frames} frames at {motion.fps:g} fps ({motion.duration:g} s), "
          f"{skeleton.num_joints} joints; body mesh {body.num_vertices} vertices, {len(body.faces)} triangles, "
          f"built once in {mesh_s:.3f} s (cached afterwards)")
    print(f"{'format':<6} {'ext':<6} {'mesh':<5} {'s/clip (median)':>16} {'clips/s':>9} {'bytes':>10}")
    with tempfile.TemporaryDirectory() as d:
        for spec in FORMATS.values():
            for ext in spec.extensions:
                for mesh in (("default", None) if spec.supports_mesh else (None,)):
                    path = Path(d) / f"bench{ext}"
                    export(motion, path, mesh=mesh, overwrite=True)  # warm-up (imports, caches)
                    times = []
                    for _ in range(args.repeat):
                        t0 = time.perf_counter()
                        export(motion, path, mesh=mesh, overwrite=True)
                        times.append(time.perf_counter() - t0)
                    s = statistics.median(times)
                    label = "yes" if mesh else "no"
                    print(f"{spec.name:<6} {ext:<6} {label:<5} {s:>16.4f} {1 / s:>9.1f} {path.stat().st_size:>10,}")
        # .glb is assembled from a part serialised once per skeleton unless an on_document hook needs the
        # document; a pass-through hook takes the whole-document path: the same bytes, slower
        timed = {}
        for name, hook in (("assembled", None), ("document", lambda doc: doc)):
            path = Path(d) / f"{name}.glb"
            export(motion, path, overwrite=True, on_document=hook)
            times = []
            for _ in range(args.repeat):
                t0 = time.perf_counter()
                export(motion, path, overwrite=True, on_document=hook)
                times.append(time.perf_counter() - t0)
            timed[name] = statistics.median(times)
        same = (Path(d) / "assembled.glb").read_bytes() == (Path(d) / "document.glb").read_bytes()
        print(f"glb with mesh: {timed['assembled']:.4f} s/clip assembled, {timed['document']:.4f} through the whole "
              f"pygltflib document (an on_document hook's path), ratio {timed['document'] / timed['assembled']:.1f}; "
              f"same bytes: {same}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
