"""The Blender side of motiongen's FBX support: a small server run by a Python that has ``bpy``.

Started by :mod:`motiongen.blender` as ``PYTHON -I worker.py FD``: it reads one JSON request per line
on stdin and writes one JSON answer per line to the file descriptor FD (its stdout and stderr, where
Blender prints, go to a log file). It imports nothing of motiongen — motiongen needs numpy 2 and bpy
pins numpy < 2, so the two live in separate environments — only ``bpy``, the standard library and
``posing.py`` of the add-on (the same transfer the add-on uses). Each request starts from an empty
factory scene.

Operations (paths are absolute; axes: Blender's own, Z up; motiongen's +Y-up world is glTF's, which
Blender's glTF importer and exporter convert):

* ``ping`` -> Blender's version.
* ``fbx_from_glb`` {glb, out, fps, frames, metadata, source_fbx?}: import the glb (a motiongen clip,
  or a rig's own document animated) with Blender's glTF importer at the clip's fps and write ``out``
  with Blender's FBX exporter, ``frames`` frames from frame 0. With ``source_fbx`` (a character that
  came from an FBX file), that file is imported instead and the glb's motion put onto its own
  armature (``posing.transfer``), so the FBX keeps the character's own bones, meshes and materials.
* ``glb_from_fbx`` {fbx, out}: import an FBX with Blender's FBX importer and write its armature and
  meshes, at rest, as a glb (how motiongen loads an FBX character into its Rig model).
* ``read_fbx`` {fbx, out}: import an FBX and evaluate its armature at every frame of its animation:
  joint (bone head) world positions, Y up, meters, saved to ``out`` as float64 .npy (T, J, 3).
"""

from __future__ import annotations

import datetime
import hashlib
import json
import os
import re
import sys
import traceback

HERE = os.path.dirname(os.path.abspath(__file__))


class UserError(Exception):
    """A problem with the input (a file Blender cannot read, no armature): one line back to motiongen."""


def _bpy():
    import bpy

    return bpy


def _reset():
    bpy = _bpy()
    bpy.ops.wm.read_factory_settings(use_empty=True)


def _set_fps(scene, fps: float):
    scene.render.fps = max(1, int(round(fps)))
    scene.render.fps_base = scene.render.fps / float(fps)


def _import_fbx(path: str, **options):
    bpy = _bpy()
    if not os.path.isfile(path):
        raise UserError(f"{path}: no such file")
    with open(path, "rb") as f:
        head = f.read(64)
    if head.startswith(b"; FBX") or head.lstrip().startswith(b";"):
        raise UserError(f"{path}: an ASCII FBX file; Blender's FBX importer reads binary FBX (6.1 and later) only: "
                        "save it as binary FBX")
    if not head.startswith(b"Kaydara FBX Binary"):
        raise UserError(f"{path}: not an FBX file (no 'Kaydara FBX Binary' header)")
    before = set(bpy.data.objects)
    try:
        result = bpy.ops.import_scene.fbx(filepath=path, **options)
    except Exception as e:   # the importer raises on damaged files
        msg = " ".join(str(e).split()).removeprefix("Error: ")
        inner = re.match(r"Couldn't open file '.*' \((.*)\)$", msg)   # the importer's wrapper names the path again
        raise UserError(f"{path}: Blender's FBX importer cannot read it ({(inner.group(1) if inner else msg)[:200]})") from None
    if "FINISHED" not in result:
        raise UserError(f"{path}: Blender's FBX importer cannot read it")
    return [o for o in bpy.data.objects if o not in before]


def _import_glb(path: str):
    bpy = _bpy()
    before = set(bpy.data.objects)
    result = bpy.ops.import_scene.gltf(filepath=path, disable_bone_shape=True)
    if "FINISHED" not in result:
        raise UserError(f"{path}: Blender's glTF importer cannot read it")
    return [o for o in bpy.data.objects if o not in before]


def _posing():
    sys.path.insert(0, os.path.join(HERE, "addon"))
    try:
        import posing
    finally:
        sys.path.pop(0)
    return posing


def _armature(objects, path):
    arms = [o for o in objects if o.type == "ARMATURE"]
    if not arms:
        raise UserError(f"{path}: no armature (skeleton) in the file; a character or a take needs one")
    return max(arms, key=lambda o: len(o.data.bones))


def _skinned_meshes(objects, arm):
    out = []
    for o in objects:
        if o.type != "MESH":
            continue
        if o.parent is arm or any(m.type == "ARMATURE" and m.object is arm for m in o.modifiers):
            out.append(o)
    return out


def _stable_hash(key) -> int:
    return int.from_bytes(hashlib.sha256(repr(key).encode()).digest()[:8], "little", signed=True)


def _deterministic_fbx():
    """The same scene gives the same bytes: Blender's FBX exporter stamps the file with the time of day (here
    the epoch) and derives its object ids from Python's ``hash``, which differs between processes (here a
    SHA-256 of the key), remembering them across exports (here forgotten before each)."""
    from io_scene_fbx import export_fbx_bin, fbx_utils

    fbx_utils._keys_to_uuids.clear()
    fbx_utils._uuids_to_keys.clear()
    if getattr(export_fbx_bin.fbx_header_elements, "_motiongen", False):
        return
    fbx_utils.hash = _stable_hash   # the module's global 'hash' shadows the builtin inside fbx_utils only
    original = export_fbx_bin.fbx_header_elements

    def header(root, scene_data, time=None):
        return original(root, scene_data, datetime.datetime(1970, 1, 1, 0, 0, 0))

    header._motiongen = True
    export_fbx_bin.fbx_header_elements = header


#: Blender's FBX exporter settings of every file motiongen writes (README: "FBX for Unity and Unreal").
FBX_EXPORT = dict(
    object_types={"ARMATURE", "MESH"},
    use_selection=True,
    apply_unit_scale=True,
    apply_scale_options="FBX_SCALE_ALL",   # the unit scale goes into the file's UnitScaleFactor, objects keep scale 1
    axis_forward="-Z", axis_up="Y",         # Y up; the character (facing -Y in Blender) faces +Z, as in motiongen's world
    bake_space_transform=False,
    add_leaf_bones=False,                   # no '_end' bones: the skeleton is the rig's, joint for joint
    primary_bone_axis="Y", secondary_bone_axis="X",
    use_armature_deform_only=False,
    armature_nodetype="NULL",
    bake_anim=True, bake_anim_use_all_bones=True, bake_anim_use_nla_strips=False, bake_anim_use_all_actions=False,
    bake_anim_force_startend_keying=True, bake_anim_step=1.0, bake_anim_simplify_factor=0.0,   # every frame, no curve simplification
    mesh_smooth_type="FACE", use_mesh_modifiers=False, use_custom_props=True,
    path_mode="COPY", embed_textures=True,
)


def _export_fbx(out: str, arm, meshes, *, frames: int, fps: float, metadata: str | None, name: str | None):
    bpy = _bpy()
    scene = bpy.context.scene
    _set_fps(scene, fps)
    scene.frame_start, scene.frame_end = 0, max(0, int(frames) - 1)
    for o in bpy.context.view_layer.objects:
        o.select_set(False)
    for o in [arm, *meshes]:
        o.select_set(True)
    bpy.context.view_layer.objects.active = arm
    if metadata:
        arm["motiongen"] = metadata
    _deterministic_fbx()
    scene.name = name or "motiongen"   # the take (animation stack) is named after the scene
    result = bpy.ops.export_scene.fbx(filepath=out, **FBX_EXPORT)
    if "FINISHED" not in result or not os.path.isfile(out):
        raise RuntimeError("Blender's FBX exporter did not write the file")


# ---- operations -------------------------------------------------------------------------------------

def op_ping(req):
    bpy = _bpy()
    return {"blender": bpy.app.version_string}


def op_fbx_from_glb(req):
    bpy = _bpy()
    _reset()
    scene = bpy.context.scene
    frames = int(req["frames"])
    if req.get("source_fbx"):
        posing = _posing()
        # the character first, so that its objects keep their names (the glb's get the '.001's)
        fbx_objects = _import_fbx(req["source_fbx"], use_anim=False)
        dst = _armature(fbx_objects, req["source_fbx"])
        meshes = [o for o in fbx_objects if o.type == "MESH"]
        if dst.animation_data is not None:
            dst.animation_data.action = None
        _set_fps(scene, req["fps"])      # the FBX importer set the character's; the glb's keys are at the clip's
        objects = _import_glb(req["glb"])
        src = _armature(objects, req["glb"])
        action, moved = posing.transfer(src, dst, range(frames), action_name=req.get("name") or "motiongen")
        posing.remove_objects(objects)
        _export_fbx(req["out"], dst, meshes, frames=frames, fps=req["fps"], metadata=req.get("metadata"), name=req.get("name"))
        return {"bones": len(dst.data.bones), "moved": len(moved), "meshes": len(meshes)}
    _set_fps(scene, req["fps"])          # before the import: the glTF importer turns key times into frames at this rate
    objects = _import_glb(req["glb"])
    src = _armature(objects, req["glb"])
    meshes = [o for o in objects if o.type == "MESH"]
    if req.get("skeleton_only"):
        posing = _posing()
        posing.remove_objects(meshes)
        meshes = []
    if src.animation_data is not None and src.animation_data.action is not None and req.get("name"):
        src.animation_data.action.name = req["name"]
    _export_fbx(req["out"], src, meshes, frames=frames, fps=req["fps"], metadata=req.get("metadata"), name=req.get("name"))
    return {"bones": len(src.data.bones), "meshes": len(meshes)}


def op_glb_from_fbx(req):
    bpy = _bpy()
    _reset()
    objects = _import_fbx(req["fbx"], use_anim=False)
    arm = _armature(objects, req["fbx"])
    meshes = [o for o in objects if o.type == "MESH"]
    for o in bpy.context.view_layer.objects:
        o.select_set(o is arm or o in meshes)
    bpy.context.view_layer.objects.active = arm
    result = bpy.ops.export_scene.gltf(filepath=req["out"], export_format="GLB", use_selection=True, export_animations=False,
                                       export_skins=True, export_yup=True, export_apply=False, export_extras=False,
                                       export_rest_position_armature=True, export_def_bones=False)
    if "FINISHED" not in result or not os.path.isfile(req["out"]):
        raise RuntimeError("Blender's glTF exporter did not write the file")
    return {"bones": [b.name for b in arm.data.bones], "armature": arm.name,
            "meshes": len(_skinned_meshes(objects, arm)), "fps": scene_fps(bpy.context.scene)}


def scene_fps(scene) -> float:
    return scene.render.fps / scene.render.fps_base


def op_read_fbx(req):
    """Joint world positions at every frame of the armature's action, evaluated by Blender."""
    import numpy as np

    bpy = _bpy()
    _reset()
    objects = _import_fbx(req["fbx"], use_anim=True, anim_offset=0.0)
    arm = _armature(objects, req["fbx"])
    scene = bpy.context.scene
    fps = scene_fps(scene)
    action = arm.animation_data.action if arm.animation_data else None
    if action is not None:
        lo, hi = action.frame_range
        frames = list(range(int(round(lo)), int(round(hi)) + 1))
    else:
        frames = [scene.frame_current]
    names = [b.name for b in arm.data.bones]
    index = {n: i for i, n in enumerate(names)}
    parents = [index[b.parent.name] if b.parent is not None else -1 for b in arm.data.bones]
    P = np.zeros((len(frames), len(names), 3))
    for k, f in enumerate(frames):
        scene.frame_set(f)
        mw = arm.matrix_world
        for i, pb in enumerate(arm.pose.bones):
            p = mw @ pb.head
            P[k, index[pb.name]] = (p.x, p.z, -p.y)    # Blender Z up -> +Y up (glTF's axes)
    np.save(req["out"], P)
    meshes = _skinned_meshes(objects, arm)
    return {"names": names, "parents": parents, "fps": fps, "frames": [frames[0], frames[-1]],
            "meshes": len(meshes), "vertices": sum(len(m.data.vertices) for m in meshes),
            "armature": arm.name, "action": action.name if action is not None else None,
            "metadata": arm.get("motiongen")}


OPS = {"ping": op_ping, "fbx_from_glb": op_fbx_from_glb, "glb_from_fbx": op_glb_from_fbx, "read_fbx": op_read_fbx}


def main(argv):
    answers = os.fdopen(int(argv[1]), "w", buffering=1)
    try:
        import bpy  # noqa: F401
    except ImportError as e:
        answers.write(json.dumps({"ok": False, "kind": "no_bpy", "error": f"{e}"}) + "\n")
        return 3
    answers.write(json.dumps({"ok": True, "ready": True, "blender": _bpy().app.version_string,
                              "python": sys.version.split()[0]}) + "\n")
    for line in sys.stdin:
        if not line.strip():
            continue
        try:
            req = json.loads(line)
            answer = {"ok": True, **OPS[req["op"]](req)}
        except UserError as e:
            answer = {"ok": False, "kind": "user", "error": str(e)}
        except Exception as e:
            answer = {"ok": False, "kind": "internal", "error": f"{type(e).__name__}: {e}",
                      "traceback": traceback.format_exc()[-4000:]}
        sys.stdout.flush()
        answers.write(json.dumps(answer) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
