"""The one list of asset formats and of generators (stdlib only: ``--help`` and the job schema import it
without numpy, torch or pxr).

Adding a format: a writer module (``gather`` + ``write``), a reader in
:mod:`motiongen.exporters.readback`, and one :class:`FormatSpec` line below; the job schema, every CLI
choice, the exporters, the read-back and the eval's sources follow from it.
"""

from __future__ import annotations

import importlib
import os
from dataclasses import dataclass, field
from pathlib import Path


@dataclass(frozen=True)
class FormatSpec:
    """One asset format.

    Attributes:
        name: registry key (``"usd"``, ``"usdz"``, ``"gltf"``, ``"glb"``, ``"bvh"``, ``"fbx"``).
        extensions: lower-case file extensions with the dot; the first is the default.
        aliases: other names a user may give for one of its extensions (``{"usda": ".usda"}``).
        module: dotted path of the writer module (``gather(motion, *, mesh, metadata, **options)`` and
            ``write(document, tmp_path, path)``).
        reader: ``module:function`` reading a written file back (a ``ReadBack``).
        supports_mesh: whether the format can carry the skinned body mesh.
        description: one line for ``--help`` and listings.
        options: names of the format-specific keyword options its writer takes.
        rig_format: the rig format (:attr:`motiongen.retarget.Rig.format`) this writer keeps natively: a rig
            read from such a file is written by the module's ``gather_rig(anim, metadata=)`` (and
            ``fast_rig_bytes``, when it has one) with the rig's own document; every other rig goes
            through the Motion writer (:mod:`motiongen.exporters.rig`). None: no native rig path. (FBX
            names "gltf": its writer converts a glTF rig's own document, and an FBX character is loaded as
            one, :mod:`motiongen.retarget.fbx`.)
        check: ``module:function`` that raises a MotiongenError when the format cannot be written on this
            machine (a tool it runs is missing); requests call it before any work. None: always writable.
    """

    name: str
    extensions: tuple[str, ...]
    module: str
    reader: str
    supports_mesh: bool
    description: str
    aliases: dict[str, str] = field(default_factory=dict)
    options: tuple[str, ...] = ()
    rig_format: str | None = None
    check: str | None = None

    def read(self, path):
        """Read a written file back through the format's own library (``ReadBack``)."""
        module, _, fn = self.reader.partition(":")
        return getattr(importlib.import_module(module), fn)(path)

    def check_available(self) -> None:
        """Raise a MotiongenError (one line: what to install) when this format cannot be written here."""
        if self.check is not None:
            module, _, fn = self.check.partition(":")
            getattr(importlib.import_module(module), fn)()


FORMATS: dict[str, FormatSpec] = {
    "usd": FormatSpec("usd", (".usd", ".usda", ".usdc"), "motiongen.exporters.usd", "motiongen.exporters.readback:read_usd", True, "UsdSkel stage: .usd (binary crate), ASCII .usda, crate .usdc",
                      aliases={"usda": ".usda", "usdc": ".usdc"}, rig_format="usd"),
    "usdz": FormatSpec("usdz", (".usdz",), "motiongen.exporters.usd", "motiongen.exporters.readback:read_usd", True, "UsdSkel stage packaged as a .usdz archive (crate inside)",
                       rig_format="usd"),
    "gltf": FormatSpec("gltf", (".gltf",), "motiongen.exporters.gltf", "motiongen.exporters.readback:read_gltf", True, "glTF 2.0 JSON with the binary buffer embedded (base64 data URI)",
                       rig_format="gltf"),
    "glb": FormatSpec("glb", (".glb",), "motiongen.exporters.gltf", "motiongen.exporters.readback:read_gltf", True, "glTF 2.0 binary container",
                      rig_format="gltf"),
    "bvh": FormatSpec("bvh", (".bvh",), "motiongen.exporters.bvh", "motiongen.exporters.readback:read_bvh", False,
                      "Biovision hierarchy; centimeters by default, CMU units for CMU skeletons (scale= meters per unit)",
                      options=("scale",), rig_format="bvh"),
    "fbx": FormatSpec("fbx", (".fbx",), "motiongen.exporters.fbx", "motiongen.exporters.readback:read_fbx", True,
                      "Autodesk FBX 7.4 binary, through Blender's own FBX exporter (Unity, Unreal; needs `motiongen setup fbx`)",
                      rig_format="gltf", check="motiongen.exporters.fbx:check_available"),
}

#: Every name a user may give as a format (registry names and aliases) -> (format name, extension written).
CHOICES: dict[str, tuple[str, str]] = {}
for _spec in FORMATS.values():
    CHOICES[_spec.name] = (_spec.name, _spec.extensions[0])
    for _alias, _ext in _spec.aliases.items():
        CHOICES[_alias] = (_spec.name, _ext)
del _spec
#: Format choice -> the extension its files get (``usd`` -> ``.usd``, ``usda`` -> ``.usda``).
CHOICE_EXTENSIONS: dict[str, str] = {c: ext for c, (_, ext) in CHOICES.items()}


def known_extensions() -> list[str]:
    return [ext for spec in FORMATS.values() for ext in spec.extensions]


def spec_for_extension(ext: str) -> FormatSpec | None:
    ext = ext.lower()
    return next((s for s in FORMATS.values() if ext in s.extensions), None)


def spec_for_path(path: str | os.PathLike) -> FormatSpec | None:
    return spec_for_extension(Path(path).suffix)


def spec_for_choice(name: str) -> FormatSpec | None:
    """The spec of a format name or alias (case-insensitive, a leading dot ignored), None if unknown."""
    key = str(name).lower().lstrip(".")
    if key in CHOICES:
        return FORMATS[CHOICES[key][0]]
    return spec_for_extension("." + key)


# ---- generators -------------------------------------------------------------------------------------

#: name -> (generator class "module:Class", training module). The default of export/run is DEFAULT_MODEL.
MODELS: dict[str, tuple[str, str]] = {
    "genmm": ("motiongen.models.genmm.generator:GenMMGenerator", "motiongen.models.genmm.train"),
    "wgan-gp": ("motiongen.models.wgan_gp.generator:WGANGPGenerator", "motiongen.models.wgan_gp.train"),
    "vrnn": ("motiongen.models.vrnn.generator:VRNNGenerator", "motiongen.models.vrnn.train"),
}
DEFAULT_MODEL = "genmm"
# What a generator can be asked (kinds, loops, projection) is said by its class's attributes
# (motiongen.models.base.Generator), not here.
