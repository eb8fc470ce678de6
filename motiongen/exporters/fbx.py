"""FBX (binary, 7.4) through Blender's own FBX exporter, run beside motiongen (:mod:`motiongen.blender`).

The clip goes to Blender as what motiongen writes best, a glb — the Motion's skeleton, skinned body
and animation (:func:`motiongen.exporters.gltf.gather`), or for a glTF rig its own document animated
(:func:`motiongen.exporters.gltf.gather_rig`: every mesh, skin and material of the character) — which
Blender's glTF importer reads at the clip's fps and its FBX exporter writes: the skeleton (one
``LimbNode`` per joint, the joints' names), the skinned meshes and one take with a key on every frame.
A character that came from an FBX file (:mod:`motiongen.retarget.fbx`) is written from that file
instead: Blender imports it and the motion is put onto its own armature (the add-on's transfer,
``motiongen/blender/addon/posing.py``), so its bones, meshes, materials and textures are its own.

What the file says (checked by ``tests/fbx``): Y up, the character facing +Z, X to its left (right-handed,
as motiongen's world); ``UnitScaleFactor`` 100 (1 unit = 1 m = 100 cm), objects at scale 1;
``TimeMode`` and ``CustomFrameRate`` the clip's fps; the take named after the clip, frames 0..T-1 (a
loop's T frames, the last not repeating the first, as in USD and BVH); motiongen's metadata as the
armature's ``motiongen`` user property (JSON). The worker fixes the exporter's time stamp and its object ids
(Blender derives them from Python's per-process ``hash``): the same clip gives the same bytes with the same
Blender (``bpy`` version), in any process.

The document an ``on_document`` hook gets is :class:`FBXDocument`: the glb that Blender will convert
(a ``pygltflib.GLTF2``), its fps and frame count, which the hook may edit.
"""

from __future__ import annotations

import json
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

from motiongen.errors import ExportError


@dataclass
class FBXDocument:
    """What is sent to Blender: ``gltf`` (the clip as a glb document), ``fps``, ``frames`` (the frames written,
    from 0), ``name`` (the take), ``metadata`` (stored as the armature's ``motiongen`` property), and
    ``source_fbx`` (an FBX character's own file: the motion goes onto its armature), ``skeleton_only``
    (``mesh=None``: the glb carries the default body only because Blender's glTF importer makes an armature
    of a skin alone; Blender drops it before writing)."""

    gltf: object
    fps: float
    frames: int
    name: str
    metadata: dict = field(default_factory=dict)
    source_fbx: Path | None = None
    skeleton_only: bool = False


def check_available() -> None:
    """Raise :class:`motiongen.blender.BlenderMissing` (one line: how to install it) when no Python with
    Blender's bpy is configured; called before any work by a request that asks for FBX."""
    from motiongen.blender import bpy_python

    bpy_python("writing FBX")


def gather(motion, *, mesh="default", metadata: dict | None = None) -> FBXDocument:
    from motiongen.exporters import gltf
    from motiongen.exporters._io import asset_metadata

    return FBXDocument(gltf.gather(motion, mesh="default" if mesh is None else mesh, metadata=metadata), float(motion.fps),
                       int(motion.num_frames), motion.name or "motiongen", asset_metadata(motion, metadata),
                       skeleton_only=mesh is None)


def gather_rig(anim, *, metadata: dict) -> FBXDocument:
    """A glTF rig's animation: its own document animated; a rig read from an FBX file, that file."""
    from motiongen.exporters import gltf

    source = anim.rig.extra.get("fbx_source")
    return FBXDocument(gltf.gather_rig(anim, metadata=metadata), float(anim.fps), int(anim.num_frames),
                       anim.name or "motiongen", dict(metadata), None if source is None else Path(source))


def write(doc: FBXDocument, tmp: Path, path: Path) -> None:
    from motiongen import blender
    from motiongen.exporters import gltf

    if not isinstance(doc, FBXDocument):
        raise ExportError(f"the FBX writer needs an FBXDocument, got {type(doc).__name__}")
    with tempfile.TemporaryDirectory(prefix="motiongen-fbx-") as work:
        glb = Path(work) / "clip.glb"
        glb.write_bytes(gltf.gltf_bytes(doc.gltf, binary=True))
        try:
            blender.call("fbx_from_glb", feature="writing FBX", glb=str(glb), out=str(Path(tmp).resolve()), fps=doc.fps,
                         frames=doc.frames, name=doc.name, skeleton_only=doc.skeleton_only, metadata=json.dumps(doc.metadata, sort_keys=True, default=str),
                         source_fbx=None if doc.source_fbx is None else str(Path(doc.source_fbx).resolve()))
        except blender.BlenderMissing:
            raise
        except blender.BlenderError as e:
            raise ExportError(f"cannot write {path}: {e}") from None
