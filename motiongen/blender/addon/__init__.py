"""motiongen in Blender: a sidebar panel (3D view, N, tab "motiongen") that generates motion onto the
selected armature as Actions, or adds motiongen's mannequin.

It runs the user's installed ``motiongen`` command (its path in the add-on's preferences) in a
subprocess, so Blender's Python needs neither torch nor numpy 2: the selected armature and its meshes are
written to a temporary glb with Blender's glTF exporter, ``motiongen export --rig that.glb --format glb``
makes the clips on it (the same joint mapping and retargeting as ``--rig`` on the command line), and each
clip's glb is imported and its motion put onto the selected armature's own bones as a new Action
(``posing.transfer``: world-space, independent of how the bones are oriented), keyed on every frame from
the scene's start frame. Without an armature selected, the mannequin is imported and animated.

Packaged as a Blender extension (``blender_manifest.toml``) by ``motiongen blender-addon --out DIR``.
"""

from __future__ import annotations

import json
import os
import shlex
import shutil
import subprocess
import tempfile
import time

import bpy
from bpy.props import BoolProperty, EnumProperty, FloatProperty, IntProperty, PointerProperty, StringProperty

from . import posing

try:   # written by `motiongen blender-addon`: the kinds and the command of the motiongen that packaged it
    from . import _motiongen_info as INFO
except ImportError:   # pragma: no cover - a source checkout
    class INFO:
        KINDS = ("walk", "run", "jump", "dance", "boxing", "martial_arts", "sports", "acrobatics", "everyday", "pantomime")
        COMMAND = "motiongen"
        VERSION = "dev"


def _prefs(context):
    addon = context.preferences.addons.get(__package__)
    return addon.preferences if addon is not None else None


class MotiongenPreferences(bpy.types.AddonPreferences):
    bl_idname = __package__

    command: StringProperty(
        name="motiongen command",
        description="The motiongen command to run: its path, or a command line such as '/path/to/python -m motiongen.cli'",
        default=INFO.COMMAND)
    timeout: IntProperty(name="Time limit (s)", description="Stop motiongen after this many seconds", default=600, min=10)

    def draw(self, context):
        self.layout.prop(self, "command")
        self.layout.prop(self, "timeout")


class MotiongenSettings(bpy.types.PropertyGroup):
    source: EnumProperty(name="From", items=[("KIND", "Kind", "A kind of motion"), ("PROMPT", "Prompt", "A prompt in words")],
                         default="KIND")
    kind: EnumProperty(name="Kind", items=[(k, k.replace("_", " "), f"motiongen --kind {k}") for k in INFO.KINDS], default=INFO.KINDS[0])
    prompt: StringProperty(name="Prompt", description="What to make, in words: 'a person walks, then runs'",
                           default="a person walks, then runs")
    seconds: FloatProperty(name="Seconds", default=4.0, min=1.2, max=600.0, description="Length of each clip")
    seed: IntProperty(name="Seed", default=0, min=0, description="Seed of the first clip; clip i uses seed + i")
    loop: BoolProperty(name="Loop", default=False, description="Seamless cycles (the last frame leads into the first)")
    count: IntProperty(name="Count", default=1, min=1, max=100, description="Number of clips (one Action each)")


class MOTIONGEN_OT_generate(bpy.types.Operator):
    """Generate motion with motiongen onto the selected armature (or a new mannequin), one Action per clip"""

    bl_idname = "motiongen.generate"
    bl_label = "Generate"
    bl_options = {"REGISTER", "UNDO"}

    def execute(self, context):
        try:
            arm, actions, seconds = generate(context)
        except MotiongenFailed as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        self.report({"INFO"}, f"motiongen: {len(actions)} action(s) on {arm.name} ({seconds:.1f} s)")
        return {"FINISHED"}


class VIEW3D_PT_motiongen(bpy.types.Panel):
    bl_label = "motiongen"
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "motiongen"

    def draw(self, context):
        s = context.scene.motiongen
        layout = self.layout
        layout.prop(s, "source", expand=True)
        layout.prop(s, "kind" if s.source == "KIND" else "prompt")
        col = layout.column(align=True)
        col.prop(s, "seconds")
        col.prop(s, "seed")
        col.prop(s, "count")
        layout.prop(s, "loop")
        arm = target_armature(context)
        layout.label(text=f"onto {arm.name}" if arm else "adds the mannequin (no armature selected)",
                     icon="ARMATURE_DATA" if arm else "OUTLINER_OB_ARMATURE")
        layout.operator(MOTIONGEN_OT_generate.bl_idname, icon="PLAY")


class MotiongenFailed(Exception):
    pass


def target_armature(context):
    """The armature to animate: the active object if it is one, else the armature of the active mesh."""
    ob = context.active_object
    if ob is None:
        return None
    if ob.type == "ARMATURE":
        return ob
    if ob.type == "MESH":
        if ob.parent is not None and ob.parent.type == "ARMATURE":
            return ob.parent
        for m in ob.modifiers:
            if m.type == "ARMATURE" and m.object is not None:
                return m.object
    return None


def _command(context):
    prefs = _prefs(context)
    text = (prefs.command if prefs is not None else INFO.COMMAND).strip() or "motiongen"
    if os.path.isfile(text) or shutil.which(text):
        return [shutil.which(text) or text]
    parts = shlex.split(text)
    if not parts or not (os.path.isfile(parts[0]) or shutil.which(parts[0])):
        raise MotiongenFailed(f"the motiongen command {text!r} was not found: set its path in the add-on's preferences "
                              "(Edit > Preferences > Add-ons > motiongen)")
    return parts


def _meshes_of(arm):
    return [o for o in bpy.data.objects if o.type == "MESH" and (o.parent is arm or any(
        m.type == "ARMATURE" and m.object is arm for m in o.modifiers))]


def _export_rig(context, arm, path):
    """The armature and its skinned meshes, at rest, as a glb (what motiongen maps and retargets)."""
    view_layer = context.view_layer
    selected = [o for o in view_layer.objects if o.select_get()]
    active = view_layer.objects.active
    try:
        for o in selected:
            o.select_set(False)
        for o in [arm, *_meshes_of(arm)]:
            o.select_set(True)
        view_layer.objects.active = arm
        result = bpy.ops.export_scene.gltf(filepath=path, export_format="GLB", use_selection=True, export_animations=False,
                                           export_skins=True, export_yup=True, export_apply=False, export_extras=False,
                                           export_rest_position_armature=True)
    finally:
        for o in view_layer.objects:
            o.select_set(o in selected)
        view_layer.objects.active = active
    if "FINISHED" not in result:
        raise MotiongenFailed(f"Blender could not write {arm.name} as glTF")


def _run(context, args, timeout):
    cmd = _command(context) + args
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        raise MotiongenFailed(f"motiongen did not finish within {timeout} s") from None
    except OSError as e:
        raise MotiongenFailed(f"cannot run {cmd[0]}: {e.strerror or e}") from None
    if proc.returncode != 0:
        lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
        raise MotiongenFailed(lines[-1] if lines else f"motiongen exited with code {proc.returncode}")
    return proc


def generate(context):
    """Run motiongen with the panel's settings and put its clips on the target armature.
    Returns (armature, [actions], seconds taken)."""
    t0 = time.monotonic()
    s = context.scene.motiongen
    scene = context.scene
    prefs = _prefs(context)
    timeout = prefs.timeout if prefs is not None else 600
    arm = target_armature(context)
    fps = scene.render.fps / scene.render.fps_base
    work = tempfile.mkdtemp(prefix="motiongen-blender-")
    try:
        out = os.path.join(work, "out")
        args = ["export", "--format", "glb", "--count", str(s.count), "--seconds", f"{s.seconds:g}", "--seed", str(s.seed),
                "--fps", f"{fps:g}", "--out", out, "--quiet", "--name", "{index:04d}"]
        args += ["--kind", s.kind] if s.source == "KIND" else ["--prompt", s.prompt]
        if s.loop:
            args.append("--loop")
        if arm is not None:
            rig = os.path.join(work, "rig.glb")
            _export_rig(context, arm, rig)
            args += ["--rig", rig]
        _run(context, args, timeout)
        with open(os.path.join(out, "manifest.json")) as f:
            records = sorted(json.load(f)["assets"], key=lambda r: r["index"])
        label = s.kind if s.source == "KIND" else "prompt"
        actions = []
        start = scene.frame_start
        for i, record in enumerate(records):
            objects = _import(os.path.join(out, record["path"]))
            src = posing.armature_of(objects)
            name = f"mg_{label}_{record['seed']}"
            if arm is None:    # the mannequin: the first clip's own armature and body stay in the scene
                arm = src
                arm.name = "motiongen_mannequin"
                objects = [o for o in objects if o is not arm and o.parent is not arm]
            action, _ = posing.transfer(src, arm, range(int(record["frames"])), action_name=name, first_frame=start)
            action.use_fake_user = True   # every clip's Action stays in the file, assigned or not
            actions.append(action)
            posing.remove_objects([o for o in objects if o is not arm])
        if actions:
            arm.animation_data.action = actions[0]
            scene.frame_end = start + int(records[0]["frames"]) - 1
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return arm, actions, time.monotonic() - t0


def _import(path):
    before = set(bpy.data.objects)
    result = bpy.ops.import_scene.gltf(filepath=path, disable_bone_shape=True)
    if "FINISHED" not in result:
        raise MotiongenFailed(f"Blender could not import {path}")
    return [o for o in bpy.data.objects if o not in before]


CLASSES = (MotiongenPreferences, MotiongenSettings, MOTIONGEN_OT_generate, VIEW3D_PT_motiongen)


def register():
    for cls in CLASSES:
        bpy.utils.register_class(cls)
    bpy.types.Scene.motiongen = PointerProperty(type=MotiongenSettings)


def unregister():
    del bpy.types.Scene.motiongen
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
