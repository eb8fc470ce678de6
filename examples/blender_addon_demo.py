"""The Blender add-on, end to end in headless Blender: install the extension zip, import a character, press
Generate (a walk), and render the result as a contact sheet (README, "Blender add-on").

    motiongen blender-addon --out dist/
    BLENDER_USER_RESOURCES=$(mktemp -d) .venv-bpy/bin/python examples/blender_addon_demo.py dist/motiongen-0.4.0.zip \\
        tests/data/rigs/quaternius_superhero.fbx --command "$(command -v motiongen)" --out docs/fbx/addon-walk.png

Needs the bpy wheel and pillow in that Python (``pip install pillow``); the add-on runs ``--command``.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import bpy

sys.path.insert(0, str(Path(__file__).resolve().parent))
from render_blender import render_armature  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("addon", type=Path)
    ap.add_argument("character", type=Path)
    ap.add_argument("--command", required=True, help="the motiongen command the add-on runs")
    ap.add_argument("--kind", default="walk")
    ap.add_argument("--seconds", type=float, default=4.0)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--step", type=float, default=0.5)
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args()
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.extensions.package_install_files(filepath=str(args.addon), repo="user_default", enable_on_install=True)
    key = next(k for k in bpy.context.preferences.addons.keys() if k.endswith("motiongen"))
    bpy.context.preferences.addons[key].preferences.command = args.command
    if args.character.suffix.lower() == ".fbx":
        bpy.ops.import_scene.fbx(filepath=str(args.character))
    else:
        bpy.ops.import_scene.gltf(filepath=str(args.character))
    arm = next(o for o in bpy.context.scene.objects if o.type == "ARMATURE")
    bpy.context.view_layer.objects.active = arm
    arm.select_set(True)
    s = bpy.context.scene.motiongen
    s.source, s.kind, s.seconds, s.seed, s.count = "KIND", args.kind, args.seconds, args.seed, 1
    t0 = time.monotonic()
    result = bpy.ops.motiongen.generate()
    print(f"Generate: {sorted(result)} in {time.monotonic() - t0:.1f} s; action {arm.animation_data.action.name}", flush=True)
    render_armature(arm, args.out, args.step, size=(320, 400))
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
