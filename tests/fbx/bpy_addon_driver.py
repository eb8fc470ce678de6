"""Run under a Python with bpy (headless Blender) by tests/fbx/test_addon.py: install the add-on zip as an
extension, import a character, run the panel's operator on it, and report what it made as JSON.

    python bpy_addon_driver.py ADDON.zip CHARACTER COMMAND OUT.json [--mannequin]
"""

import json
import sys
import time

import bpy


def main(zip_path, character, command, out, mannequin=False):
    report = {}
    r = bpy.ops.extensions.package_install_files(filepath=zip_path, repo="user_default", enable_on_install=True)
    report["installed"] = "FINISHED" in r
    report["addons"] = [k for k in bpy.context.preferences.addons.keys() if "motiongen" in k]
    report["operator"] = hasattr(bpy.ops.motiongen, "generate")
    report["panel"] = hasattr(bpy.types, "VIEW3D_PT_motiongen")
    prefs = bpy.context.preferences.addons[report["addons"][0]].preferences
    prefs.command = command
    scene = bpy.context.scene
    if character.lower().endswith(".fbx"):
        bpy.ops.import_scene.fbx(filepath=character)
    else:
        bpy.ops.import_scene.gltf(filepath=character)
    arm = next(o for o in scene.objects if o.type == "ARMATURE")
    report["character"] = arm.name
    report["bones"] = [b.name for b in arm.data.bones]
    for o in scene.objects:
        o.select_set(False)
    if mannequin:
        bpy.context.view_layer.objects.active = None
    else:
        arm.select_set(True)
        bpy.context.view_layer.objects.active = arm
    s = scene.motiongen
    s.source, s.kind, s.seconds, s.seed, s.count, s.loop = "KIND", "walk", float(sys.argv[6]) if len(sys.argv) > 6 else 4.0, 0, 1, False
    t0 = time.monotonic()
    result = bpy.ops.motiongen.generate()
    report["seconds"] = time.monotonic() - t0
    report["result"] = sorted(result)
    target = arm if not mannequin else bpy.data.objects.get("motiongen_mannequin")
    report["target"] = target.name if target else None
    action = target.animation_data.action if target and target.animation_data else None
    report["action"] = action.name if action else None
    report["actions"] = [a.name for a in bpy.data.actions if a.name.startswith("mg_")]
    if action is not None:
        from bpy_extras import anim_utils

        bag = anim_utils.animdata_get_channelbag_for_assigned_slot(target.animation_data)
        report["keyed_bones"] = sorted({fc.data_path.split('"')[1] for fc in bag.fcurves if fc.data_path.startswith("pose.bones")})
        report["frame_range"] = list(action.frame_range)
        report["scene_range"] = [scene.frame_start, scene.frame_end]
        report["fps"] = scene.render.fps / scene.render.fps_base
        want = [n for n in ("foot_l", "foot_r", "ball_l", "ball_r", "LeftFoot", "RightFoot", "LeftToeBase", "RightToeBase")
                if n in target.pose.bones]
        heights = {n: [] for n in want}
        for f in range(scene.frame_start, scene.frame_end + 1):
            scene.frame_set(f)
            for n in want:
                heights[n].append((target.matrix_world @ target.pose.bones[n].head).z)   # Blender: Z up
        report["foot_heights"] = heights
        report["rest_heights"] = {n: (target.matrix_world @ target.data.bones[n].head_local).z for n in want}
        report["meshes"] = [o.name for o in scene.objects if o.type == "MESH"]
    with open(out, "w") as f:
        json.dump(report, f)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], mannequin=sys.argv[5] == "mannequin")
