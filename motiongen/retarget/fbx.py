"""An FBX character (or an animated FBX take) as a :class:`~motiongen.retarget.Rig`, through Blender's FBX importer.

Blender (:mod:`motiongen.blender`) imports the FBX and writes its armature and meshes at rest as a glb
with its glTF exporter; that glb is loaded like any glTF rig, so an FBX character is a glTF rig in
memory (``Rig.format == "gltf"``, its document Blender's conversion): the same mapping, retargeting,
skinned body and writers as a glTF character. What stays the FBX's: the joint names (Blender keeps the
FBX's bone names; ``mixamorig:Hips`` stays ``mixamorig:Hips``), ``Rig.path`` (the .fbx: its SHA-256 is
the recipe's) and ``Rig.extra["fbx_source"]``, from which the FBX writer (:mod:`motiongen.exporters.fbx`)
re-imports the character to put the motion on its own armature, meshes and materials.

The conversion is cached by the FBX's SHA-256 (and this code's) under
``${XDG_CACHE_HOME:-~/.cache}/motiongen/fbx``, so a character is converted once.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

from motiongen.errors import MotionFormatError


def cache_dir() -> Path:
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "motiongen" / "fbx"


def _code_version() -> str:
    """A digest of the Blender-side code, so a cached conversion is redone when it changes."""
    from motiongen import blender

    h = hashlib.sha256()
    here = Path(blender.__file__).parent
    for name in ("worker.py", "addon/posing.py"):
        h.update((here / name).read_bytes())
    return h.hexdigest()[:12]


def fbx_as_glb(path: Path) -> tuple[Path, dict]:
    """(the glb Blender makes of the FBX's armature and meshes at rest, facts: bone names, armature, meshes)."""
    import json

    from motiongen import blender
    from motiongen.fileio import atomic_output, sha256_file

    path = Path(path)
    data = path.read_bytes()[:64]
    if not data.startswith(b"Kaydara FBX Binary"):
        what = "an ASCII FBX file (Blender's importer reads binary FBX only: save it as binary)" if data.lstrip().startswith(b";") \
            else "not an FBX file (no 'Kaydara FBX Binary' header)"
        raise MotionFormatError(what, path)
    key = f"{sha256_file(path)}-{_code_version()}"
    folder = cache_dir()
    glb, facts_file = folder / f"{key}.glb", folder / f"{key}.json"
    if glb.is_file() and facts_file.is_file():
        return glb, json.loads(facts_file.read_text())
    folder.mkdir(parents=True, exist_ok=True)
    try:
        with atomic_output(glb, suffix=".glb") as tmp:
            facts = blender.call("glb_from_fbx", feature="reading FBX", fbx=str(path.resolve()), out=str(Path(tmp).resolve()))
    except blender.BlenderMissing:
        raise
    except blender.BlenderError as e:
        raise MotionFormatError(str(e).removeprefix(f"{path.resolve()}: "), path) from None
    facts = {k: v for k, v in facts.items() if k != "ok"}
    with atomic_output(facts_file, suffix=".json") as tmp:
        tmp.write_text(json.dumps(facts))
    return glb, facts


def load_fbx(path: Path, load_gltf):
    """The rig of an FBX file: ``load_gltf`` (the glTF rig loader of :mod:`motiongen.retarget.rig`) on
    Blender's glb of it, with the FBX's path and facts (see the module doc)."""
    path = Path(path)
    glb, facts = fbx_as_glb(path)
    try:
        rig = load_gltf(glb)
    except MotionFormatError as e:
        raise MotionFormatError(f"{e.reason} (Blender's reading of the FBX)", path) from None
    rig.path = path
    rig.extra.update({"fbx_source": str(path.resolve()), "fbx_glb": str(glb), "fbx_armature": facts.get("armature"),
                      "fbx_meshes": facts.get("meshes")})
    return rig
