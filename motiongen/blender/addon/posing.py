"""Motion from one Blender armature onto another of the same joint names, as an Action (Blender side).

Runs inside Blender (it imports ``bpy`` and ``mathutils``; nothing of motiongen): the FBX worker
(:mod:`motiongen.blender.worker`) uses it to put a clip onto an FBX character's own armature, and the
add-on (this folder) to put it onto the armature selected in the artist's scene. Both get the clip as
an armature imported from a glb motiongen wrote for that very rig, so every bone of the target has a
source bone of the same name.

The transfer is made in world space and is independent of how each importer orients its bones: the
source bone's turn and shift from its own rest, ``D(t) = S(t) · S_rest⁻¹`` (world matrices), is applied
to the target bone's world rest, ``T(t) = D(t) · T_rest``, and the target's pose-bone channels follow
in closed form from its parent's target (no depsgraph update per bone). The channels are written as
F-curves with one key per frame (linear), in each bone's own rotation mode.
"""

from __future__ import annotations

import bpy
from mathutils import Matrix, Quaternion


def armature_of(objects):
    """The armature among ``objects`` with the most bones (None if there is none)."""
    arms = [o for o in objects if o.type == "ARMATURE"]
    return max(arms, key=lambda o: len(o.data.bones)) if arms else None


def sample_world(arm, frames, scene=None):
    """{bone name: [world Matrix per frame]} of an armature's pose bones, evaluated by Blender."""
    scene = scene or bpy.context.scene
    out = {pb.name: [] for pb in arm.pose.bones}
    for f in frames:
        scene.frame_set(int(f))
        mw = arm.matrix_world.copy()
        for pb in arm.pose.bones:
            out[pb.name].append(mw @ pb.matrix)
    return out


def rest_world(arm):
    """{bone name: world Matrix at rest}."""
    mw = arm.matrix_world
    return {b.name: mw @ b.matrix_local for b in arm.data.bones}


def _parents_first(arm):
    done, order = set(), []

    def visit(b):
        if b.name in done:
            return
        if b.parent is not None:
            visit(b.parent)
        done.add(b.name)
        order.append(b)

    for b in arm.data.bones:
        visit(b)
    return order


def transfer(src, dst, src_frames, *, action_name, first_frame=0, scene=None):
    """Put the motion of armature ``src`` at ``src_frames`` onto armature ``dst`` as a new Action
    named ``action_name``, keyed at ``first_frame``, ``first_frame + 1``, ... Bones of ``dst`` without a
    source bone of the same name keep their rest pose. Returns (action, names of the bones moved)."""
    scene = scene or bpy.context.scene
    frames = list(src_frames)
    S = sample_world(src, frames, scene)
    S_rest = rest_world(src)
    dst_mw = dst.matrix_world.copy()
    dst_mw_inv = dst_mw.inverted()
    order = _parents_first(dst)
    moved = [b.name for b in order if b.name in S]
    # target pose matrices (armature space of dst), then each bone's basis from its parent's
    pose = {}
    for b in order:
        T_rest = dst_mw @ b.matrix_local
        if b.name in S:
            inv = S_rest[b.name].inverted()
            pose[b.name] = [dst_mw_inv @ (m @ inv) @ T_rest for m in S[b.name]]
        elif b.parent is not None:   # no source: keeps its rest relative to its parent
            rel = b.parent.matrix_local.inverted() @ b.matrix_local
            pose[b.name] = [p @ rel for p in pose[b.parent.name]]
        else:
            pose[b.name] = [b.matrix_local.copy() for _ in frames]
    basis = {}
    for b in order:
        if b.parent is None:
            rest_inv = b.matrix_local.inverted()
            basis[b.name] = [rest_inv @ p for p in pose[b.name]]
        else:
            rel_inv = (b.parent.matrix_local.inverted() @ b.matrix_local).inverted()
            basis[b.name] = [rel_inv @ pp.inverted() @ p for pp, p in zip(pose[b.parent.name], pose[b.name])]
    action = _write_action(dst, basis, moved, action_name, first_frame)
    return action, moved


def _write_action(arm, basis, moved, name, first_frame):
    """A new Action on ``arm`` with location / rotation / scale F-curves of the ``moved`` bones."""
    from bpy_extras import anim_utils

    action = bpy.data.actions.new(name)
    if arm.animation_data is None:
        arm.animation_data_create()
    arm.animation_data.action = action
    slot = arm.animation_data.action_slot
    if slot is None:
        slot = action.slots.new(id_type="OBJECT", name=arm.name)
        arm.animation_data.action_slot = slot
    channelbag = anim_utils.action_ensure_channelbag_for_slot(action, slot)
    for name_ in moved:
        pb = arm.pose.bones[name_]
        mats = basis[name_]
        n = len(mats)
        locs, rots, scales = [], [], []
        prev_q, prev_e = None, None
        for m in mats:
            t, q, s = m.decompose()
            if prev_q is not None and prev_q.dot(q) < 0:
                q.negate()
            prev_q = q
            locs.append(t)
            scales.append(s)
            if pb.rotation_mode == "QUATERNION":
                rots.append(tuple(q))
            elif pb.rotation_mode == "AXIS_ANGLE":
                axis, angle = q.to_axis_angle()
                rots.append((angle, axis.x, axis.y, axis.z))
            else:
                e = q.to_euler(pb.rotation_mode, prev_e) if prev_e is not None else q.to_euler(pb.rotation_mode)
                prev_e = e
                rots.append(tuple(e))
        rot_path = {"QUATERNION": "rotation_quaternion", "AXIS_ANGLE": "rotation_axis_angle"}.get(pb.rotation_mode, "rotation_euler")
        for prop, values in (("location", locs), (rot_path, rots), ("scale", scales)):
            path = f'pose.bones["{_escape(name_)}"].{prop}'
            for i in range(len(values[0])):
                fc = channelbag.fcurves.new(path, index=i, group_name=name_)
                fc.keyframe_points.add(n)
                co = []
                for k, v in enumerate(values):
                    co += [first_frame + k, v[i]]
                fc.keyframe_points.foreach_set("co", co)
                fc.keyframe_points.foreach_set("interpolation", [1] * n)   # LINEAR
                fc.update()
    return action


def _escape(name: str) -> str:
    return name.replace("\\", "\\\\").replace('"', '\\"')


def remove_objects(objects):
    """Delete objects and the armature / mesh / material data only they used."""
    datas = [o.data for o in objects if o.data is not None]
    actions = [o.animation_data.action for o in objects if o.animation_data and o.animation_data.action]
    for o in list(objects):
        bpy.data.objects.remove(o, do_unlink=True)
    bpy.context.view_layer.update()   # else the view layer still lists the removed objects (as None)
    for d in datas:
        if d.users == 0:
            if isinstance(d, bpy.types.Armature):
                bpy.data.armatures.remove(d)
            elif isinstance(d, bpy.types.Mesh):
                bpy.data.meshes.remove(d)
    for a in actions:
        if a.users == 0:
            bpy.data.actions.remove(a)


__all__ = ["armature_of", "sample_world", "rest_world", "transfer", "remove_objects", "Matrix", "Quaternion"]
