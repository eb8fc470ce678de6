"""Do motiongen's --loop assets loop without a pop in Blender? (headless: Blender's Python module, bpy)

For each glb: import it, loop its action past the end the Blender way (a Cycles F-curve modifier on
every channel; "repeat with offset" on the root's location, so the root travel accumulates as root
motion) and read the bones' world positions at every frame of two cycles and a bit. For each USD
file: import it and play the scene's frame range in a loop (the last time code, then the first), the
travel per cycle (from the folder's manifest) added back. Prints, per file, the pose jump at the seam
(mean joint displacement, last frame -> first frame of the next cycle) against the file's ordinary
frame-to-frame changes (95th percentile and max).

    python3 -m venv /tmp/bpyenv && /tmp/bpyenv/bin/pip install bpy==5.0.1
    motiongen export --format glb --format usda --loop --kind walk --seconds 3 --count 4 --out loops/
    /tmp/bpyenv/bin/python examples/blender_loop_check.py loops/*.glb loops/*.usda
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import bpy
import numpy as np


def _reset():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.context.scene.render.fps = 30


def _armature():
    return next(o for o in bpy.context.scene.objects if o.type == "ARMATURE")


def _positions(arm, frames) -> np.ndarray:
    scene = bpy.context.scene
    out = []
    for f in frames:
        scene.frame_set(int(f))
        out.append([list(arm.matrix_world @ b.head) for b in arm.pose.bones])
    return np.asarray(out)


def _report(name: str, P: np.ndarray, T: int) -> bool:
    step = np.linalg.norm(np.diff(P, axis=0), axis=-1).mean(axis=1)
    ordinary = step[:T - 1]
    seam = step[T - 1]
    ok = seam <= ordinary.max()
    print(f"{name}: seam {seam * 1000:.1f} mm/frame, ordinary p95 {np.percentile(ordinary, 95) * 1000:.1f}, "
          f"max {ordinary.max() * 1000:.1f} -> {'no pop' if ok else 'POP'}")
    return ok


def check_glb(path: Path) -> bool:
    _reset()
    bpy.ops.import_scene.gltf(filepath=str(path))
    arm = _armature()
    action = arm.animation_data.action
    fcurves = list(action.fcurves) if hasattr(action, "fcurves") else [fc for layer in action.layers for strip in layer.strips
                                                                       for bag in strip.channelbags for fc in bag.fcurves]
    keys = sorted({round(k.co[0]) for fc in fcurves for k in fc.keyframe_points})
    first, last = keys[0], keys[-1]
    T = last - first                       # the closing key is frame T: the cycle has T frames
    root = arm.pose.bones[0].name
    for fc in fcurves:
        mod = fc.modifiers.new("CYCLES")
        if fc.data_path == f'pose.bones["{root}"].location':
            mod.mode_before = mod.mode_after = "REPEAT_OFFSET"
    return _report(f"{path.name} (glTF, Cycles modifier)", _positions(arm, range(first, first + 2 * T + 3)), T)


def check_usd(path: Path) -> bool:
    travel = np.zeros(3)   # bpy has no pxr module: the travel comes from the folder's manifest
    manifest = path.parent / "manifest.json"
    if manifest.is_file():
        for rec in json.loads(manifest.read_text())["assets"]:
            if Path(rec["path"]).name == path.name and "loop_root_travel_m" in rec.get("extra", {}):
                travel = np.asarray(rec["extra"]["loop_root_travel_m"], dtype=np.float64)
    _reset()
    bpy.ops.wm.usd_import(filepath=str(path))
    arm = _armature()
    scene = bpy.context.scene
    start, end = scene.frame_start, scene.frame_end
    T = end - start + 1
    # the timeline plays start..end and starts over: two cycles and a bit, the travel added per cycle
    frames = [start + (k % T) for k in range(2 * T + 3)]
    travel = np.array([travel[0], -travel[2], travel[1]])    # the file's +Y up is Blender's +Z up
    P = _positions(arm, frames) + (np.arange(2 * T + 3) // T)[:, None, None] * travel
    return _report(f"{path.name} (USD, timeline loop {start}..{end})", P, T)


def main(paths: list[str]) -> int:
    print(f"Blender {bpy.app.version_string}")
    ok = True
    for p in map(Path, paths):
        ok &= check_glb(p) if p.suffix.lower() in (".glb", ".gltf") else check_usd(p)
    print(json.dumps({"all_seamless": bool(ok)}))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
