#!/usr/bin/env python3
"""Build skinned humanoid test rigs with headless Blender (bpy) and export them.

    /work/bpy-venv/bin/python build_blender_rigs.py [--out DIR] [--rigs basic,human,tpose_cm]
                                                   [--frames 48] [--fps 24] [--faces 8000]

Rigs (all Blender-style names: spine, spine.001.., thigh.L, shin.L, foot.L, toe.L, ...):
  basic     Rigify "Basic Human" metarig (29 bones, incl. pelvis.L/R, breast.L/R, heel.02.L/R),
            Blender's own rest pose (arms angled down, knees/elbows slightly bent). Z-up, metres.
  human     Rigify "Human" metarig with fingers (face bones removed unless --keep-face).
  tpose_cm  Scripted armature in an exact T-pose with a 'root' bone at the origin, authored in
            centimetres with the armature object scaled 0.01 (the classic Maya/FBX unit quirk).
Each rig gets a body mesh (ellipsoid per bone + joint spheres, voxel-remeshed into one
watertight skin, decimated), skinned with automatic weights (bone heat, ARMATURE_AUTO),
and a short procedural walk cycle on the bones (root bone translates forward, -Y).

Exports per rig, into DIR/<rig>/:
  <rig>.glb                 bpy.ops.export_scene.gltf (GLB, +Y up, skins + animation)
  <rig>.usda / <rig>.usdc   bpy.ops.wm.usd_export (UsdSkel, Blender Z-up, metres; ASCII for basic)
  <rig>_yup.usda            same with convert_orientation (Y up, -Z forward)   [basic only]
  <rig>.bvh                 bpy.ops.export_anim.bvh defaults (6 channels on EVERY joint)
  <rig>_rootonly.bvh        same with root_transform_only=True (6 on root, 3 elsewhere)
  <rig>.fbx                 bpy.ops.export_scene.fbx (defaults: leaf bones added, -Z fwd, Y up)
  <rig>_build.json          bones, deform bones, weight coverage, operator results
"""
import argparse
import json
import math
import os
import sys
import time

import bpy
import bmesh
from mathutils import Matrix, Quaternion, Vector

# ---------------------------------------------------------------- armatures

def clear_scene():
    bpy.ops.wm.read_factory_settings(use_empty=True)


def enable_rigify():
    import addon_utils
    loaded = addon_utils.check("rigify")[1]
    if not loaded:
        bpy.ops.preferences.addon_enable(module="rigify")
    return addon_utils.check("rigify")[1]


def add_metarig(kind, keep_face=False):
    if not enable_rigify():
        raise RuntimeError("rigify add-on not available in this bpy build")
    if kind == "basic":
        bpy.ops.object.armature_basic_human_metarig_add()
    else:
        bpy.ops.object.armature_human_metarig_add()
    arm = bpy.context.object
    arm.name = "metarig_" + kind
    arm.data.name = arm.name
    if kind == "human" and not keep_face:
        bpy.ops.object.mode_set(mode="EDIT")
        eb = arm.data.edit_bones
        face = eb.get("face")
        if face:
            for b in [face] + list(face.children_recursive):
                eb.remove(b)
        bpy.ops.object.mode_set(mode="OBJECT")
    # heel bones are IK helpers in Rigify, not deform bones
    for b in arm.data.bones:
        if b.name.startswith("heel"):
            b.use_deform = False
    return arm


TPOSE_CM = [
    # name, parent, head(cm), tail(cm)   -- character faces -Y, left is +X, Z up
    ("root", None, (0, 0, 0), (0, 20, 0)),
    ("spine", "root", (0, 0, 98), (0, 1, 110)),
    ("spine.001", "spine", (0, 1, 110), (0, 1, 122)),
    ("spine.002", "spine.001", (0, 1, 122), (0, 0, 134)),
    ("spine.003", "spine.002", (0, 0, 134), (0, -1, 146)),
    ("spine.004", "spine.003", (0, -1, 146), (0, -2, 154)),   # neck
    ("spine.005", "spine.004", (0, -2, 154), (0, -2, 160)),
    ("spine.006", "spine.005", (0, -2, 160), (0, -2, 180)),   # head
    ("shoulder.L", "spine.003", (2, -3, 144), (17, 2, 144)),
    ("upper_arm.L", "shoulder.L", (17, 2, 144), (45, 2, 144)),
    ("forearm.L", "upper_arm.L", (45, 2, 144), (70, 2, 144)),
    ("hand.L", "forearm.L", (70, 2, 144), (88, 2, 144)),
    ("thigh.L", "spine", (10, 0, 96), (10, -1, 52)),
    ("shin.L", "thigh.L", (10, -1, 52), (10, 3, 9)),
    ("foot.L", "shin.L", (10, 3, 9), (10, -12, 2)),
    ("toe.L", "foot.L", (10, -12, 2), (10, -19, 2)),
]


def mirror_lr(spec):
    out = []
    for name, parent, h, t in spec:
        out.append((name, parent, h, t))
        if name.endswith(".L"):
            out.append((name[:-2] + ".R", parent[:-2] + ".R" if parent and parent.endswith(".L") else parent,
                        (-h[0], h[1], h[2]), (-t[0], t[1], t[2])))
    return out


def add_tpose_cm():
    arm_data = bpy.data.armatures.new("tpose_cm")
    arm = bpy.data.objects.new("tpose_cm", arm_data)
    bpy.context.scene.collection.objects.link(arm)
    bpy.context.view_layer.objects.active = arm
    arm.select_set(True)
    bpy.ops.object.mode_set(mode="EDIT")
    eb = arm_data.edit_bones
    for name, parent, h, t in mirror_lr(TPOSE_CM):
        b = eb.new(name)
        b.head, b.tail = Vector(h), Vector(t)
        b.roll = 0.0
        if parent:
            b.parent = eb[parent]
            b.use_connect = (Vector(h) - eb[parent].tail).length < 1e-6
    bpy.ops.object.mode_set(mode="OBJECT")
    arm_data.bones["root"].use_deform = False
    arm.scale = (0.01, 0.01, 0.01)      # bones in cm, object scale 0.01 -> 1.8 m tall
    return arm

# ---------------------------------------------------------------- body mesh

RADIUS = [  # (substring, radius as fraction of body height) first match wins
    ("spine.006", 0.055), ("spine.005", 0.035), ("spine.004", 0.035),
    ("spine.003", 0.09), ("spine.002", 0.085), ("spine.001", 0.08), ("spine", 0.085),
    ("breast", 0.0), ("pelvis", 0.0), ("heel", 0.0), ("root", 0.0),
    ("shoulder", 0.032), ("upper_arm", 0.03), ("forearm", 0.024), ("hand", 0.02),
    ("thumb", 0.007), ("f_", 0.007), ("palm", 0.012),
    ("thigh", 0.045), ("shin", 0.033), ("foot", 0.024), ("toe", 0.018),
]


def bone_radius(name, height):
    for key, r in RADIUS:
        if key in name:
            return r * height
    return 0.02 * height


def build_body(arm, target_faces):
    """Ellipsoids along deform bones + joint spheres, voxel remesh, decimate (armature space)."""
    bones = [b for b in arm.data.bones if b.use_deform]
    zs = [p.z for b in arm.data.bones for p in (b.head_local, b.tail_local)]
    height = max(zs) - min(0.0, min(zs))
    bm = bmesh.new()
    for b in bones:
        r = bone_radius(b.name, height)
        if r <= 0:
            continue
        h, t = b.head_local, b.tail_local
        L = (t - h).length
        axis = (t - h).normalized()
        rot = Vector((0, 0, 1)).rotation_difference(axis).to_matrix().to_4x4()
        sc = Matrix.Diagonal((r, r, max(L * 0.55, r), 1.0))
        m = Matrix.Translation((h + t) / 2) @ rot @ sc
        bmesh.ops.create_uvsphere(bm, u_segments=16, v_segments=10, radius=1.0, matrix=m)
        bmesh.ops.create_uvsphere(bm, u_segments=12, v_segments=8, radius=r * 0.95, matrix=Matrix.Translation(h))
    me = bpy.data.meshes.new(arm.name + "_body_raw")
    bm.to_mesh(me)
    bm.free()
    body = bpy.data.objects.new(arm.name + "_body", me)
    bpy.context.scene.collection.objects.link(body)
    body.parent = arm
    body.matrix_parent_inverse = Matrix.Identity(4)
    rem = body.modifiers.new("remesh", "REMESH")
    rem.mode = "VOXEL"
    rem.voxel_size = height / 90.0
    rem.use_smooth_shade = True
    bake_modifiers(body)
    nf = len(body.data.polygons)
    if nf > target_faces:
        dec = body.modifiers.new("decimate", "DECIMATE")
        dec.ratio = target_faces / nf
        bake_modifiers(body)
    body.data.shade_smooth()
    mat = bpy.data.materials.new("skin")
    mat.diffuse_color = (0.8, 0.62, 0.5, 1.0)
    mat.use_nodes = True
    bsdf = mat.node_tree.nodes.get("Principled BSDF")
    if bsdf:
        bsdf.inputs["Base Color"].default_value = (0.8, 0.62, 0.5, 1.0)
        bsdf.inputs["Roughness"].default_value = 0.7
    body.data.materials.append(mat)
    return body, height


def bake_modifiers(obj):
    dg = bpy.context.evaluated_depsgraph_get()
    new = bpy.data.meshes.new_from_object(obj.evaluated_get(dg))
    old = obj.data
    obj.modifiers.clear()
    obj.data = new
    new.name = old.name
    bpy.data.meshes.remove(old)


def skin_auto(arm, body):
    for o in bpy.context.view_layer.objects:
        o.select_set(False)
    body.select_set(True)
    arm.select_set(True)
    bpy.context.view_layer.objects.active = arm
    res = bpy.ops.object.parent_set(type="ARMATURE_AUTO")
    # parent_set stores inverse(armature world) as parent inverse; keep the body in armature
    # space instead, so a scaled armature (tpose_cm, 0.01) scales its mesh too.
    body.matrix_parent_inverse = Matrix.Identity(4)
    me = body.data
    zero = sum(1 for v in me.vertices if sum(g.weight for g in v.groups) <= 1e-6)
    used = {body.vertex_groups[g.group].name for v in me.vertices for g in v.groups if g.weight > 1e-4}
    deform = [b.name for b in arm.data.bones if b.use_deform]
    return {"parent_set": sorted(res), "vertices": len(me.vertices), "faces": len(me.polygons),
            "unweighted_vertices": zero, "deform_bones": len(deform),
            "deform_bones_without_weights": [b for b in deform if b not in used]}

# ---------------------------------------------------------------- animation

def rot_about(pb, axis_arm, angle):
    """Pose-bone quaternion rotating the bone about an armature-space axis (parent at rest)."""
    R = pb.bone.matrix_local.to_3x3()
    q = Quaternion(axis_arm, angle)
    return (R.inverted() @ q.to_matrix() @ R).to_quaternion()


def animate_walk(arm, frames, fps, stride):
    scn = bpy.context.scene
    scn.render.fps = fps
    scn.frame_start, scn.frame_end = 1, frames
    arm.animation_data_create()
    act = bpy.data.actions.new(arm.name + "_walk")
    arm.animation_data.action = act
    pbs = arm.pose.bones
    X = Vector((1, 0, 0))
    Z = Vector((0, 0, 1))
    root = [pb for pb in pbs if pb.parent is None][0]
    hips = pbs.get("spine") or root
    same = hips.name == root.name   # PoseBone wrappers are not identical objects; compare names
    for pb in pbs:
        pb.rotation_mode = "QUATERNION"
    for f in range(1, frames + 1):
        ph = 2 * math.pi * (f - 1) / frames
        s = math.sin(ph)
        for side, sg in (("L", 1), ("R", -1)):
            sw = s * sg
            if f"thigh.{side}" in pbs:
                pbs[f"thigh.{side}"].rotation_quaternion = rot_about(pbs[f"thigh.{side}"], X, math.radians(28) * sw)
            if f"shin.{side}" in pbs:
                bend = math.radians(35) * max(0.0, -math.cos(ph + (0 if sg > 0 else math.pi)))
                pbs[f"shin.{side}"].rotation_quaternion = rot_about(pbs[f"shin.{side}"], X, -bend - math.radians(5))
            if f"foot.{side}" in pbs:
                pbs[f"foot.{side}"].rotation_quaternion = rot_about(pbs[f"foot.{side}"], X, math.radians(10) * sw)
            if f"upper_arm.{side}" in pbs:
                ua = pbs[f"upper_arm.{side}"]
                d = (ua.bone.tail_local - ua.bone.head_local).normalized()
                if abs(d.z) < 0.5:   # T-pose arm: swing forward/back about the vertical axis
                    ua.rotation_quaternion = rot_about(ua, Z, math.radians(25) * sw * (1 if d.x > 0 else -1))
                else:
                    ua.rotation_quaternion = rot_about(ua, X, -math.radians(25) * sw)
            if f"forearm.{side}" in pbs:
                pbs[f"forearm.{side}"].rotation_quaternion = rot_about(pbs[f"forearm.{side}"], X, math.radians(15 + 10 * sw))
        if "spine.003" in pbs:
            pbs["spine.003"].rotation_quaternion = rot_about(pbs["spine.003"], Z, math.radians(6) * s)
        # root motion: forward along -Y plus a vertical bob, converted into the root bone's rest frame
        fwd = Vector((0, -stride * 2 * (f - 1) / frames, 0))
        bob = Vector((0, 0, abs(math.cos(ph)) * stride * 0.04))
        R = root.bone.matrix_local.to_3x3()
        root.location = R.inverted() @ (fwd + (bob if same else Vector()))
        if not same:
            hips.location = hips.bone.matrix_local.to_3x3().inverted() @ bob
        for pb in pbs:
            pb.keyframe_insert("rotation_quaternion", frame=f)
        root.keyframe_insert("location", frame=f)
        if not same:
            hips.keyframe_insert("location", frame=f)
    return act

# ---------------------------------------------------------------- export

def select_only(objs):
    for o in bpy.context.view_layer.objects:
        o.select_set(False)
    for o in objs:
        o.select_set(True)
    bpy.context.view_layer.objects.active = objs[0]


def export_all(arm, body, outdir, name, frames, extra_yup):
    os.makedirs(outdir, exist_ok=True)
    res = {}

    def run(key, fn, path):
        t = time.time()
        try:
            r = fn()
            res[key] = {"result": sorted(r), "file": os.path.basename(path),
                        "bytes": os.path.getsize(path) if os.path.exists(path) else None,
                        "seconds": round(time.time() - t, 2)}
        except Exception as e:  # keep going, report
            res[key] = {"error": repr(e)}

    select_only([arm, body])
    p = os.path.join(outdir, name + ".glb")
    run("export_scene.gltf", lambda: bpy.ops.export_scene.gltf(
        filepath=p, export_format="GLB", use_selection=True, export_yup=True, export_skins=True,
        export_animations=True, export_animation_mode="ACTIONS", export_apply=False), p)
    p = os.path.join(outdir, name + (".usda" if extra_yup else ".usdc"))
    run("wm.usd_export", lambda: bpy.ops.wm.usd_export(
        filepath=p, selected_objects_only=True, export_animation=True, export_armatures=True,
        only_deform_bones=False, export_materials=True), p)
    if extra_yup:
        p = os.path.join(outdir, name + "_yup.usda")
        run("wm.usd_export(yup)", lambda: bpy.ops.wm.usd_export(
            filepath=p, selected_objects_only=True, export_animation=True, export_armatures=True,
            only_deform_bones=False, export_materials=True, convert_orientation=True,
            export_global_forward_selection="NEGATIVE_Z", export_global_up_selection="Y"), p)
    select_only([arm])
    p = os.path.join(outdir, name + ".bvh")
    run("export_anim.bvh", lambda: bpy.ops.export_anim.bvh(filepath=p, frame_start=1, frame_end=frames), p)
    p = os.path.join(outdir, name + "_rootonly.bvh")
    run("export_anim.bvh(root_transform_only)", lambda: bpy.ops.export_anim.bvh(
        filepath=p, frame_start=1, frame_end=frames, root_transform_only=True), p)
    select_only([arm, body])
    p = os.path.join(outdir, name + ".fbx")
    run("export_scene.fbx", lambda: bpy.ops.export_scene.fbx(
        filepath=p, use_selection=True, object_types={"ARMATURE", "MESH"}, bake_anim=True,
        bake_anim_use_all_actions=False, bake_anim_use_nla_strips=False), p)
    return res


def build(rig, args):
    clear_scene()
    t0 = time.time()
    if rig in ("basic", "human"):
        arm = add_metarig(rig, keep_face=args.keep_face)
    elif rig == "tpose_cm":
        arm = add_tpose_cm()
    else:
        raise SystemExit("unknown rig " + rig)
    bpy.context.view_layer.update()
    body, height_local = build_body(arm, args.faces)
    weights = skin_auto(arm, body)
    height_world = height_local * arm.scale.z
    animate_walk(arm, args.frames, args.fps, stride=height_local * 0.35)
    bpy.context.scene.frame_set(1)
    outdir = os.path.join(args.out, rig)
    exports = export_all(arm, body, outdir, rig, args.frames, extra_yup=(rig == "basic"))
    info = {
        "rig": rig, "blender": bpy.app.version_string, "bones": len(arm.data.bones),
        "bone_names": [b.name for b in arm.data.bones],
        "non_deform_bones": [b.name for b in arm.data.bones if not b.use_deform],
        "armature_object_scale": list(arm.scale), "height_world_m": round(height_world, 4),
        "skinning": weights, "frames": args.frames, "fps": args.fps, "exports": exports,
        "seconds": round(time.time() - t0, 2),
    }
    with open(os.path.join(outdir, rig + "_build.json"), "w") as fh:
        json.dump(info, fh, indent=1)
    print(f"[build_blender_rigs] {rig}: {len(arm.data.bones)} bones, {weights['faces']} faces, "
          f"unweighted verts {weights['unweighted_vertices']}, exports "
          + ", ".join(f"{k}={'ok' if 'result' in v else v['error']}" for k, v in exports.items()))
    return info


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "fixtures", "blender_built"))
    ap.add_argument("--rigs", default="basic,human,tpose_cm")
    ap.add_argument("--frames", type=int, default=48)
    ap.add_argument("--fps", type=int, default=24)
    ap.add_argument("--faces", type=int, default=8000)
    ap.add_argument("--keep-face", action="store_true")
    args = ap.parse_args(argv)
    args.out = os.path.abspath(args.out)
    infos = [build(r.strip(), args) for r in args.rigs.split(",") if r.strip()]
    bad = [i["rig"] for i in infos if any("error" in v for v in i["exports"].values())]
    return 1 if bad else 0


if __name__ == "__main__":
    argv = sys.argv[1:]
    if "--" in argv:
        argv = argv[argv.index("--") + 1:]
    sys.exit(main(argv))
