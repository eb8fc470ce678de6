"""Writers for motion assets: UsdSkel (.usda/.usdc/.usd/.usdz), glTF 2.0 (.gltf/.glb), BVH and FBX.

One module per format (:mod:`~motiongen.exporters.usd`, :mod:`~motiongen.exporters.gltf`,
:mod:`~motiongen.exporters.bvh`, :mod:`~motiongen.exporters.fbx`: Blender's FBX exporter, run in a Python of
its own by :mod:`motiongen.blender`), listed once in :data:`motiongen.registry.FORMATS` (the trimesh
``exchange/`` pattern). usd-core, pygltflib and trimesh are required dependencies; importing this
package imports none of them (nor torch): a format's module and its library are imported when that
format is used.

:func:`export` is the one entry point, for a Motion and for motion on a user's rig (a
:class:`~motiongen.retarget.RigAnimation`, :mod:`~motiongen.exporters.rig`); every format goes through
the same three steps:

1. **gather** the native document — a ``pxr.Usd.Stage`` in memory, a ``pygltflib.GLTF2``, or a
   :class:`~motiongen.exporters.bvh.BVHDocument` — with one small function per spec object;
2. call ``on_document(doc)``, which may edit the document in place or return a replacement;
3. **write** atomically through :func:`motiongen.fileio.atomic_output` (a temp file in the destination
   folder, then one rename): a format module's ``write(doc, tmp, path)`` fills the temp file; no
   partial file is left on failure.

Conventions of every asset: meters, +Y up, the character faces +Z; frame ``i`` is time code ``i``
(USD) or ``i / fps`` seconds (glTF). A body mesh (:mod:`~motiongen.exporters.mesh`) makes the asset
visible in any viewer; ``mesh=None`` writes the skeleton alone (glTF then has no skin: a skin needs a
mesh, so the joints are plain animated nodes; BVH never has a mesh).

Example::

    from motiongen.exporters import export
    export(motion, "out/walk.usdz", metadata={"seed": 7})
"""

from __future__ import annotations

import importlib
import os
from pathlib import Path
from typing import Any, Callable

from motiongen.errors import ExportError


from motiongen.registry import FORMATS, FormatSpec, known_extensions, spec_for_choice, spec_for_path  # noqa: E402,F401 - the one list

def formats() -> list[FormatSpec]:
    """All registered formats, in registry order."""
    return list(FORMATS.values())


def format_for_path(path: str | os.PathLike) -> FormatSpec:
    """The format that writes ``path``, from its extension (case-insensitive).

    Raises ExportError listing the known extensions for an unknown or missing one.
    """
    ext = Path(path).suffix.lower()
    spec = spec_for_path(path)
    if spec is not None:
        return spec
    raise ExportError(
        f"cannot tell the format of {os.fspath(path)!r} from its extension {ext or '(none)'!r}; "
        f"known extensions: {', '.join(known_extensions())}"
    )


def get_format(name: str) -> FormatSpec:
    """The FormatSpec registered as ``name`` (case-insensitive; a leading dot is ignored)."""
    spec = spec_for_choice(name)  # a name, an alias ("usda") or an extension
    if spec is not None:
        return spec
    raise ExportError(f"unknown export format {name!r}; known formats: {', '.join(FORMATS)}")


def export(
    motion,
    path: str | os.PathLike,
    *,
    format: str | None = None,
    mesh: Any = "default",
    overwrite: bool = False,
    metadata: dict | None = None,
    on_document: Callable[[Any], Any] | None = None,
    **options,
) -> Path:
    """Write ``motion`` to ``path`` and return the Path written: the one entry for everything written.

    Args:
        motion: a :class:`motiongen.core.Motion` (any skeleton; optional ``joint_translations``), or a
            :class:`motiongen.retarget.RigAnimation` — motion on a user's rig, written into the rig's own
            document when the format is the rig's (its meshes, skin and materials), else as the rig's
            skeleton with its skinned body carried across (:mod:`motiongen.exporters.rig`).
        path: destination; its extension picks the format unless ``format`` is given (then the
            extension must be one of that format's).
        format: a registry name (see :func:`formats`).
        mesh: ``"default"`` builds the simple skinned humanoid of
            :func:`motiongen.exporters.mesh.body_mesh`; a :class:`~motiongen.exporters.mesh.BodyMesh`
            is used as given (rest pose, world, meters); ``None`` writes the skeleton alone.
            Ignored by BVH, and for a RigAnimation (the rig's own body is written).
        overwrite: replace an existing file; without it an existing file raises ExportError before
            anything is written.
        metadata: extra asset metadata (seed, checkpoint hash, source units, ...), merged over
            ``motion.meta``; USD stores it in the layer's and SkelRoot's customData, glTF in
            ``asset.extras``. BVH has no place for it.
        on_document: ``callable(doc) -> doc or None``, called with the gathered native document
            (``Usd.Stage`` / ``pygltflib.GLTF2`` / ``BVHDocument`` / FBX: the ``FBXDocument`` Blender will
            convert) before writing; a returned
            object replaces the document.
        **options: format-specific options (BVH: ``scale`` meters per file unit).

    Raises:
        ExportError: unknown extension or format, existing file, unwritable folder, write failure.
    """
    spec = get_format(format) if format is not None else format_for_path(path)
    ext = Path(path).suffix.lower()
    if ext not in spec.extensions:
        raise ExportError(
            f"{os.fspath(path)!r} has the extension {ext or '(none)'!r}, but the {spec.name} format writes "
            f"{', '.join(spec.extensions)}"
        )
    from motiongen.exporters._io import check_destination, check_motion
    from motiongen.retarget.solve import RigAnimation

    if isinstance(motion, RigAnimation):
        return _export_rig(motion, path, spec, overwrite=overwrite, metadata=metadata, on_document=on_document)
    if isinstance(mesh, str) and mesh != "default":
        raise ExportError(f"mesh must be 'default', None or a BodyMesh, got {mesh!r}")
    unknown = sorted(set(options) - set(spec.options))
    if unknown:
        raise ExportError(f"the {spec.name} writer has no option {', '.join(unknown)}"
                          + (f"; its options: {', '.join(spec.options)}" if spec.options else ""))
    # check -> gather -> on_document -> atomic write: the one path every format goes through
    check_motion(motion)
    path = check_destination(path, overwrite)
    module = importlib.import_module(spec.module)
    # A writer may assemble the same bytes without building the document (glTF's .glb) when no hook
    # needs to see the document.
    fast = getattr(module, "fast_bytes", None)
    data = fast(motion, path, mesh=mesh, metadata=metadata, **options) if (fast is not None and on_document is None) else None
    doc = None if data is not None else apply_hook(module.gather(motion, mesh=mesh, metadata=metadata, **options), on_document)
    return _write(module, doc, data, path, ext, overwrite)


def _export_rig(anim, path, spec: FormatSpec, *, overwrite: bool, metadata: dict | None, on_document) -> Path:
    """A RigAnimation: natively by a format that is the rig's own (``FormatSpec.rig_format``), else the
    rig's skeleton as a Motion with its body (:mod:`motiongen.exporters.rig`)."""
    from motiongen.exporters._io import check_destination
    from motiongen.exporters.rig import rig_asset_metadata, rig_motion, writes_natively

    path = check_destination(path, overwrite)
    meta = rig_asset_metadata(anim, metadata)
    if not writes_natively(spec, anim.rig):
        from motiongen.retarget.body import rig_body_mesh

        motion = rig_motion(anim)
        # a glTF rig written as USD, or a USD rig as glTF: the rig's own skinned body crosses over
        return export(motion, path, format=spec.name, mesh=rig_body_mesh(anim.rig) if spec.supports_mesh else None,
                      overwrite=True, metadata={k: v for k, v in meta.items() if k not in motion.meta}, on_document=on_document)
    module = importlib.import_module(spec.module)
    fast = getattr(module, "fast_rig_bytes", None)
    data = fast(anim, path, metadata=meta) if (fast is not None and on_document is None) else None
    doc = None if data is not None else apply_hook(module.gather_rig(anim, metadata=meta), on_document)
    return _write(module, doc, data, path, path.suffix.lower(), True)


def _write(module, doc, data: bytes | None, path: Path, ext: str, overwrite: bool) -> Path:
    """Write a gathered document (or assembled bytes) atomically to ``path``."""
    from motiongen.fileio import atomic_output

    try:
        with atomic_output(path, suffix=ext, replace=overwrite) as tmp:
            if data is not None:
                tmp.write_bytes(data)
            else:
                module.write(doc, tmp, path)
            if not tmp.exists() or tmp.stat().st_size == 0:
                raise ExportError(f"writing {path} produced no data")
    except FileExistsError:
        raise ExportError(f"{path} appeared while it was being written; pass overwrite=True to replace it") from None
    except OSError as e:
        raise ExportError(f"cannot write {path}: {e.strerror or e}") from None
    return path


def apply_hook(doc, on_document):
    """Run the ``on_document`` hook: its return value replaces ``doc`` unless it is None; a value of
    another type than ``doc`` raises ExportError (the writer could not write it)."""
    if on_document is None:
        return doc
    result = on_document(doc)
    if result is None:
        return doc
    if not isinstance(result, type(doc)):
        raise ExportError(f"on_document must return a {type(doc).__module__}.{type(doc).__name__} or None, got {type(result).__name__}")
    return result


__all__ = ["FormatSpec", "FORMATS", "formats", "format_for_path", "get_format", "known_extensions", "export"]
