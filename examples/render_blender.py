"""Render exported clips in Blender (headless, Workbench on the CPU) as contact sheets, to look at them.

Each clip is imported with Blender's own importer (glTF/glb, USD, BVH or FBX), a floor and a following
camera are added, and frames every ``--step`` seconds are rendered side by side into one PNG per clip
(with a close-up row of the feet, where skating and sinking show first).

Needs the ``bpy`` wheel (Python 3.11): ``python3.11 -m venv /tmp/bpy && /tmp/bpy/bin/pip install bpy==5.0.1 pillow``
(pillow joins the frames into the sheet);
then ``/tmp/bpy/bin/python examples/render_blender.py clips/*.glb --out docs/renders``.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
from pathlib import Path


def _clear(bpy):
    bpy.ops.wm.read_factory_settings(use_empty=True)


def _import(bpy, path: Path):
    ext = path.suffix.lower()
    if ext in (".glb", ".gltf"):
        bpy.ops.import_scene.gltf(filepath=str(path))
    elif ext in (".usd", ".usda", ".usdc", ".usdz"):
        bpy.ops.wm.usd_import(filepath=str(path))
    elif ext == ".bvh":
        bpy.ops.import_anim.bvh(filepath=str(path), axis_forward="Z", axis_up="Y", global_scale=0.056444)
    elif ext == ".fbx":
        bpy.ops.import_scene.fbx(filepath=str(path), anim_offset=0.0)
    else:
        raise SystemExit(f"{path}: cannot import {ext}")
    arm = next(o for o in bpy.context.scene.objects if o.type == "ARMATURE")
    return arm


def _hips_world(arm, frame, scene):
    scene.frame_set(frame)
    bone = next((arm.pose.bones[n] for n in ("Hips", "pelvis", "hips", "mixamorig:Hips") if n in arm.pose.bones), arm.pose.bones[0])
    return arm.matrix_world @ bone.head


def _setup(bpy, scene, size):
    import mathutils

    scene.render.engine = "BLENDER_WORKBENCH"
    scene.display.shading.light = "STUDIO"
    scene.display.shading.color_type = "OBJECT"
    scene.display.shading.show_shadows = True
    scene.display.shading.show_cavity = True
    scene.render.resolution_x, scene.render.resolution_y = size
    scene.render.film_transparent = False
    bpy.ops.mesh.primitive_plane_add(size=40, location=(0, 0, 0))
    floor = bpy.context.object
    floor.color = (0.55, 0.58, 0.62, 1.0)
    # a grid of thin lines so sliding feet show against the floor
    for i in range(-20, 21):
        for axis in (0, 1):
            bpy.ops.mesh.primitive_cube_add(size=1, location=(i if axis == 0 else 0, 0 if axis == 0 else i, 0.001))
            line = bpy.context.object
            line.scale = (0.01, 40, 0.001) if axis == 0 else (40, 0.01, 0.001)
            line.color = (0.35, 0.37, 0.4, 1.0)
    cam_data = bpy.data.cameras.new("cam")
    cam = bpy.data.objects.new("cam", cam_data)
    scene.collection.objects.link(cam)
    scene.camera = cam
    target = bpy.data.objects.new("target", None)
    scene.collection.objects.link(target)
    con = cam.constraints.new("TRACK_TO")
    con.target = target
    con.track_axis = "TRACK_NEGATIVE_Z"
    con.up_axis = "UP_Y"
    return cam, target, mathutils


def render_clip(path: Path, out: Path, step_s: float = 0.5, size=(320, 400)):
    import bpy
    from PIL import Image

    _clear(bpy)
    arm = _import(bpy, path)
    return render_armature(arm, out, step_s, size)


def render_armature(arm, out: Path, step_s: float = 0.5, size=(320, 400)):
    """The contact sheet of an armature already in the scene, over its action's frames."""
    import bpy
    from PIL import Image

    scene = bpy.context.scene
    for o in scene.objects:
        if o.type == "MESH":
            o.color = (0.85, 0.55, 0.35, 1.0)
    cam, target, mathutils = _setup(bpy, scene, size)
    action = arm.animation_data.action if arm.animation_data else None
    f0, f1 = (int(action.frame_range[0]), int(action.frame_range[1])) if action else (scene.frame_start, scene.frame_end)
    fps = scene.render.fps / scene.render.fps_base
    frames = list(range(f0, f1 + 1, max(1, int(round(step_s * fps)))))
    tiles, feet = [], []
    tmp = out.with_suffix(".tmp.png")
    for f in frames:
        hips = _hips_world(arm, f, scene)
        for close, rows in ((False, tiles), (True, feet)):
            look = mathutils.Vector((hips.x, hips.y, 0.15 if close else 0.9))
            target.location = look
            # Blender is Z-up after import: the character faces -Y; view from its front-left
            d = mathutils.Vector((1.4, -2.2, 0.35 if close else 0.6)) * (0.55 if close else 1.6)
            cam.location = look + d
            cam.data.lens = 50
            scene.frame_set(f)
            scene.render.filepath = str(tmp)
            bpy.ops.render.render(write_still=True)
            img = Image.open(tmp).convert("RGB")
            rows.append(img.resize((size[0], size[1] // 2)) if close else img.copy())
    tmp.unlink(missing_ok=True)
    W, H = size
    sheet = Image.new("RGB", (W * len(frames), H + H // 2), "white")
    for i, (a, b) in enumerate(zip(tiles, feet)):
        sheet.paste(a, (i * W, 0))
        sheet.paste(b, (i * W, H))
    out.parent.mkdir(parents=True, exist_ok=True)
    sheet.save(out)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("clips", nargs="+", type=Path)
    ap.add_argument("--out", type=Path, required=True, help="folder for the contact sheets")
    ap.add_argument("--step", type=float, default=0.5, help="seconds between rendered frames")
    args = ap.parse_args()
    for clip in args.clips:
        dest = args.out / (clip.stem + ".png")
        render_clip(clip, dest, args.step)
        print(f"wrote {dest}", flush=True)


if __name__ == "__main__":
    main()
