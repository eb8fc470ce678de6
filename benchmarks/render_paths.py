"""Render path clips from above in headless Blender, with the path drawn (issue 24's "look at it").

Runs in a Python that has ``bpy`` (``motiongen setup fbx`` makes one; or ``/path/to/bpy-venv/bin/python``):

    python benchmarks/render_paths.py CLIP.glb PATH.json [CLIP.glb PATH.json ...] --out DIR [--frames 8] [--res 640]

Per clip, in DIR: ``<stem>_top.png``, a sheet of ``--frames`` top views (orthographic, the camera fixed over the
whole path) at evenly spaced times, each with the asked path (the polyline from PATH.json, blue), the hips'
own track over the whole clip (orange) and the character at that time; and ``<stem>_feet.png``, a close
top view (2.5 m across) of the frames 0.1 s apart around the sharpest turn of the hips track (a planted foot
stays on its spot of the 0.5-m grid; one that slides moves against it).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import bpy
import numpy as np


def clear():
    bpy.ops.wm.read_factory_settings(use_empty=True)


def material(name, rgba):
    m = bpy.data.materials.new(name)
    m.diffuse_color = rgba
    return m


def polyline(name, points_xyz, rgba, width=0.025):
    """A curve object through Blender points (x, y, z) with a round bevel, coloured."""
    data = bpy.data.curves.new(name, "CURVE")
    data.dimensions = "3D"
    data.bevel_depth = width
    spline = data.splines.new("POLY")
    spline.points.add(len(points_xyz) - 1)
    for p, (x, y, z) in zip(spline.points, points_xyz):
        p.co = (x, y, z, 1.0)
    obj = bpy.data.objects.new(name, data)
    obj.data.materials.append(material(name, rgba))
    bpy.context.scene.collection.objects.link(obj)
    return obj


def hips_track(armature, frames):
    """(F, 3) world positions of the hips bone head over the frames."""
    bone = next((b for b in armature.pose.bones if "hips" in b.name.lower()), armature.pose.bones[0])
    out = []
    for f in frames:
        bpy.context.scene.frame_set(int(f))
        out.append(tuple(armature.matrix_world @ bone.head))
    return np.array(out)


def render(path_png, res_x, res_y):
    scene = bpy.context.scene
    scene.render.resolution_x, scene.render.resolution_y = res_x, res_y
    scene.render.filepath = str(path_png)
    bpy.ops.render.render(write_still=True)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("items", nargs="+", help="CLIP.glb PATH.json pairs")
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--frames", type=int, default=8)
    ap.add_argument("--res", type=int, default=480)
    args = ap.parse_args(argv)
    from PIL import Image

    args.out.mkdir(parents=True, exist_ok=True)
    for clip_file, path_file in zip(args.items[::2], args.items[1::2]):
        clear()
        scene = bpy.context.scene
        scene.render.engine = "BLENDER_WORKBENCH"
        scene.display.shading.light = "STUDIO"
        scene.display.shading.color_type = "MATERIAL"
        bpy.ops.import_scene.gltf(filepath=clip_file)
        arm = next(o for o in scene.objects if o.type == "ARMATURE")
        for o in scene.objects:
            if o.type == "MESH":
                o.data.materials.clear()
                o.data.materials.append(material("body", (0.75, 0.75, 0.72, 1.0)))
        action = arm.animation_data.action if arm.animation_data else None
        start, end = (int(action.frame_range[0]), int(action.frame_range[1])) if action else (0, 1)
        scene.frame_start, scene.frame_end = start, end
        # glTF +Y up, +Z forward -> Blender: x = x, y = -z, z = y
        pts = json.loads(Path(path_file).read_text())["points"]
        asked = [(x, -z, 0.01) for x, z in pts]
        polyline("asked", asked, (0.2, 0.55, 1.0, 1.0), 0.03)
        track = hips_track(arm, range(start, end + 1))
        polyline("track", [(x, y, 0.02) for x, y, _ in track], (1.0, 0.6, 0.15, 1.0), 0.012)
        # floor: a 0.5-m checker so sliding shows against it
        bpy.ops.mesh.primitive_plane_add(size=1)
        floor = bpy.context.object
        allxy = np.concatenate([np.array(asked)[:, :2], track[:, :2]])
        lo, hi = allxy.min(axis=0) - 1.0, allxy.max(axis=0) + 1.0
        # the floor reaches past the view's edges (the close-up looks along it)
        flo, fhi = lo - 3.0, hi + 3.0
        floor.scale = ((fhi - flo)[0], (fhi - flo)[1], 1)
        floor.location = ((flo + fhi)[0] / 2, (flo + fhi)[1] / 2, 0)
        floor.data.materials.append(material("floor", (0.35, 0.37, 0.4, 1.0)))
        grid_lines = []
        for gx in np.arange(math.floor(flo[0]), math.ceil(fhi[0]) + 0.01, 0.5):
            grid_lines.append(polyline(f"gx{gx}", [(gx, flo[1], 0.002), (gx, fhi[1], 0.002)], (0.5, 0.52, 0.55, 1.0), 0.004))
        for gy in np.arange(math.floor(flo[1]), math.ceil(fhi[1]) + 0.01, 0.5):
            grid_lines.append(polyline(f"gy{gy}", [(flo[0], gy, 0.002), (fhi[0], gy, 0.002)], (0.5, 0.52, 0.55, 1.0), 0.004))
        cam_data = bpy.data.cameras.new("top")
        cam_data.type = "ORTHO"
        span = float(max(hi - lo))
        cam_data.ortho_scale = span
        cam = bpy.data.objects.new("top", cam_data)
        cam.location = ((lo + hi)[0] / 2, (lo + hi)[1] / 2, 20.0)
        scene.collection.objects.link(cam)
        scene.camera = cam
        stem = Path(clip_file).stem
        rx = args.res
        ry = int(round(args.res * (hi - lo)[1] / (hi - lo)[0]))
        if ry > 2 * rx:
            ry = 2 * rx
        cam_data.sensor_fit = "AUTO"
        images = []
        times = np.linspace(start, end, args.frames).round().astype(int)
        for k, f in enumerate(times):
            scene.frame_set(int(f))
            png = args.out / f"{stem}_top_{k}.png"
            render(png, rx, ry)
            images.append(Image.open(png).convert("RGB"))
        w, h = images[0].size
        cols = min(4, len(images))
        rows = math.ceil(len(images) / cols)
        sheet = Image.new("RGB", (w * cols, h * rows), (255, 255, 255))
        for k, im in enumerate(images):
            sheet.paste(im, ((k % cols) * w, (k // cols) * h))
        sheet.save(args.out / f"{stem}_top.png")
        for png in args.out.glob(f"{stem}_top_*.png"):
            png.unlink()
        # the feet at the sharpest turn of the hips track, from above and close (2.5 m across), one camera for
        # all the frames, 0.1 s apart: a planted foot stays on its spot of the 0.5-m grid from frame to frame
        heading = np.unwrap(np.arctan2(np.diff(track[:, 1]), np.diff(track[:, 0])))
        rate = np.abs(np.convolve(np.diff(heading), np.ones(9) / 9, mode="same"))
        turn = int(np.argmax(rate)) + 1 if len(rate) else len(track) // 2
        close = bpy.data.cameras.new("feet")
        close.type = "ORTHO"
        close.ortho_scale = 2.5
        pc = bpy.data.objects.new("feet", close)
        pc.location = (track[turn, 0], track[turn, 1], 20.0)
        scene.collection.objects.link(pc)
        scene.camera = pc
        feet = []
        for k, f in enumerate(np.clip(np.arange(turn - 9, turn + 10, 3), 0, len(track) - 1)):
            scene.frame_set(int(start + f))
            png = args.out / f"{stem}_feet_{k}.png"
            render(png, 320, 320)
            feet.append(Image.open(png).convert("RGB"))
        strip = Image.new("RGB", (320 * len(feet), 320), (255, 255, 255))
        for k, im in enumerate(feet):
            strip.paste(im, (320 * k, 0))
        strip.save(args.out / f"{stem}_feet.png")
        for png in args.out.glob(f"{stem}_feet_*.png"):
            png.unlink()
        print(f"{clip_file}: {args.out / (stem + '_top.png')}, {args.out / (stem + '_feet.png')} (turn at frame {start + turn})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
