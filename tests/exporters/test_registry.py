"""The format registry, the export() entry point, its errors, atomic writes and the on_document hook."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from tests.exporters.exporter_fixtures import random_motion

import motiongen.exporters as exporters
from motiongen.errors import ExportError, MissingDependencyError, MotiongenError
from motiongen.exporters import FORMATS, export, format_for_path, formats, get_format


EXTENSIONS = [(spec.name, ext) for spec in FORMATS.values() for ext in spec.extensions]


def leftovers(folder):
    """Files in ``folder`` other than the expected ones (temporary files of failed writes)."""
    return sorted(p.name for p in folder.iterdir())


def test_import_is_light():
    code = ("import sys, motiongen.exporters, motiongen.exporters.readback, motiongen.exporters.mesh, "
            "motiongen.exporters.bvh; print(sorted(m for m in ('pxr', 'pygltflib', 'torch', 'trimesh') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert json.loads(out.strip().replace("'", '"')) == []


def test_registry_contents():
    assert [s.name for s in formats()] == ["usd", "usdz", "gltf", "glb", "bvh", "fbx"]
    assert FORMATS["usd"].extensions == (".usd", ".usda", ".usdc")  # .usd first: what --format usd writes
    assert format_for_path("a/b/C.USDZ").name == "usdz"
    assert format_for_path("x.gltf").name == "gltf" and format_for_path("x.glb").name == "glb"
    assert get_format("usda").name == "usd" and get_format(".BVH").name == "bvh"
    for spec in formats():
        assert spec.description and spec.module.startswith("motiongen.exporters.")


def test_unknown_extension_lists_the_known_ones(tmp_path, motion):
    with pytest.raises(ExportError) as e:
        export(motion, tmp_path / "clip.abc")
    for ext in (".usda", ".usdz", ".glb", ".gltf", ".bvh", ".fbx"):
        assert ext in str(e.value)
    with pytest.raises(ExportError, match="known extensions"):
        export(motion, tmp_path / "noext")
    with pytest.raises(ExportError, match="unknown export format"):
        export(motion, tmp_path / "a.usda", format="abc")
    with pytest.raises(ExportError, match="writes .glb"):
        export(motion, tmp_path / "a.usda", format="glb")
    assert leftovers(tmp_path) == []


@pytest.mark.parametrize("fmt,ext", EXTENSIONS)
def test_existing_file_needs_overwrite(tmp_path, motion, fmt, ext):
    path = tmp_path / f"clip{ext}"
    path.write_bytes(b"precious")
    with pytest.raises(ExportError, match="already exists"):
        export(motion, path)
    assert path.read_bytes() == b"precious" and leftovers(tmp_path) == [path.name]
    export(motion, path, overwrite=True)
    assert path.read_bytes() != b"precious" and leftovers(tmp_path) == [path.name]
    FORMATS[fmt].read(path)  # a complete, readable file


@pytest.mark.parametrize("fmt,ext", EXTENSIONS)
def test_unwritable_folder_names_the_path(tmp_path, motion, fmt, ext):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    target = blocker / "sub" / f"clip{ext}"
    with pytest.raises(ExportError) as e:
        export(motion, target)
    assert str(blocker) in str(e.value)
    assert leftovers(tmp_path) == ["file"]


def _make_unwritable(folder) -> None:
    """Nobody may create files in ``folder``: mode 0555, and for root (who ignores modes) the immutable
    attribute (chattr +i, ext4 and most Linux file systems)."""
    folder.chmod(0o555)
    if os.geteuid() == 0:
        subprocess.run(["chattr", "+i", str(folder)], check=True, capture_output=True)


def _make_writable(folder) -> None:
    if os.geteuid() == 0:
        subprocess.run(["chattr", "-i", str(folder)], capture_output=True)
    folder.chmod(0o700)


def test_read_only_folder(tmp_path, motion):
    ro = tmp_path / "ro"
    ro.mkdir()
    _make_unwritable(ro)
    try:
        with pytest.raises(ExportError, match="not writable|cannot write") as e:
            export(motion, ro / "clip.usda")
        assert str(ro) in str(e.value)
        assert list(ro.iterdir()) == []
    finally:
        _make_writable(ro)


def test_missing_folders_are_created(tmp_path, motion):
    path = export(motion, tmp_path / "a" / "b" / "clip.bvh")
    assert path.is_file()


def test_path_that_is_a_folder(tmp_path, motion):
    (tmp_path / "x.usda").mkdir()
    with pytest.raises(ExportError, match="folder"):
        export(motion, tmp_path / "x.usda")


@pytest.mark.parametrize("fmt,ext", EXTENSIONS)
def test_failure_while_writing_leaves_nothing(tmp_path, motion, monkeypatch, fmt, ext):
    import motiongen.exporters._io as io

    def broken_replace(src, dst):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(io.os, "replace", broken_replace)
    with pytest.raises(ExportError, match="No space left"):
        export(motion, tmp_path / f"clip{ext}")
    assert leftovers(tmp_path) == []


@pytest.mark.parametrize("fmt,ext", EXTENSIONS)
def test_failing_overwrite_keeps_the_old_file(tmp_path, motion, monkeypatch, fmt, ext):
    path = tmp_path / f"clip{ext}"
    path.write_bytes(b"old")

    def hook(doc):
        raise RuntimeError("hook failed")

    with pytest.raises(RuntimeError, match="hook failed"):
        export(motion, path, overwrite=True, on_document=hook)
    assert path.read_bytes() == b"old" and leftovers(tmp_path) == [path.name]


def test_nan_motion_is_refused(tmp_path, motion):
    bad = np.array(motion.rotations)
    bad[0, 0, 0] = np.nan
    object.__setattr__(motion, "rotations", bad)  # bypass the Motion's own validation
    for _, ext in EXTENSIONS:
        with pytest.raises(ExportError, match="NaN"):
            export(motion, tmp_path / f"nan{ext}")
    assert leftovers(tmp_path) == []


def test_unknown_option(tmp_path, motion):
    with pytest.raises(ExportError, match="no option scale"):
        export(motion, tmp_path / "a.usda", scale=0.01)
    export(motion, tmp_path / "a.bvh", scale=0.01)


def test_not_a_motion(tmp_path):
    with pytest.raises(ExportError, match="Motion"):
        export("walk", tmp_path / "a.usda")


def test_bad_mesh_argument(tmp_path, motion):
    with pytest.raises(ExportError, match="mesh"):
        export(motion, tmp_path / "a.glb", mesh="fancy")
    with pytest.raises(ExportError, match="BodyMesh"):
        export(motion, tmp_path / "a.usda", mesh=42)
    assert leftovers(tmp_path) == []


def test_custom_mesh(tmp_path, motion):
    from motiongen.exporters.mesh import BodyMesh

    tri = BodyMesh(np.array([[0, 1, 0], [0.1, 1, 0], [0, 1.1, 0]]), np.tile([0.0, 0.0, 1.0], (3, 1)),
                   np.array([[0, 1, 2]]), np.tile([1, 0, 0, 0], (3, 1)), np.tile([1.0, 0, 0, 0], (3, 1)))
    for ext in (".usda", ".glb"):
        export(motion, tmp_path / f"tri{ext}", mesh=tri)
    wrong = BodyMesh(tri.vertices, tri.normals, tri.faces, np.full((3, 4), 99), tri.joint_weights)
    with pytest.raises(MotiongenError, match="99"):
        export(motion, tmp_path / "wrong.glb", mesh=wrong)
    assert sorted(leftovers(tmp_path)) == ["tri.glb", "tri.usda"]


def test_written_files_get_ordinary_permissions(tmp_path, motion):
    old = os.umask(0o022)
    try:
        import importlib

        import motiongen.fileio as fileio

        importlib.reload(fileio)  # the umask is read once, at import
        path = export(motion, tmp_path / "p.bvh")
    finally:
        os.umask(old)
    assert path.stat().st_mode & 0o777 == 0o644


# on_document: one editing hook per format; a new format must add one here.


def _edit_usd(stage):
    stage.GetRootLayer().customLayerData = {"edited": True}


def _check_usd(path):
    from pxr import Usd

    stage = Usd.Stage.Open(str(path))
    return stage.GetRootLayer().customLayerData.get("edited") is True


def _edit_gltf(gltf):
    gltf.asset.copyright = "edited"
    return gltf


def _check_gltf(path):
    import pygltflib

    return pygltflib.GLTF2.load(str(path)).asset.copyright == "edited"


def _edit_bvh(doc):
    doc.frame_time = 0.5


def _check_bvh(path):
    return "Frame Time: 0.5\n" in path.read_text()


def _edit_fbx(doc):
    doc.metadata["edited"] = True   # the FBXDocument: stored as the armature's 'motiongen' user property


def _check_fbx(path):
    from motiongen import blender

    return '"edited": true' in (blender.call("read_fbx", fbx=str(path), out=str(path.with_suffix(".npy")))["metadata"] or "")


HOOKS = {"usd": (_edit_usd, _check_usd), "usdz": (_edit_usd, _check_usd), "gltf": (_edit_gltf, _check_gltf),
         "glb": (_edit_gltf, _check_gltf), "bvh": (_edit_bvh, _check_bvh), "fbx": (_edit_fbx, _check_fbx)}


def test_every_format_has_a_hook_test():
    assert set(HOOKS) == set(FORMATS)


@pytest.mark.parametrize("fmt,ext", EXTENSIONS)
def test_on_document_can_edit_the_document(tmp_path, motion, fmt, ext):
    edit, check = HOOKS[fmt]
    seen = []

    def hook(doc):
        seen.append(type(doc).__name__)
        return edit(doc)

    path = export(motion, tmp_path / f"hooked{ext}", on_document=hook)
    assert len(seen) == 1 and check(path)


@pytest.mark.parametrize("fmt,ext", [("usd", ".usda"), ("gltf", ".glb"), ("bvh", ".bvh")])
def test_on_document_returning_the_wrong_type(tmp_path, motion, fmt, ext):
    with pytest.raises(ExportError, match="on_document"):
        export(motion, tmp_path / f"x{ext}", on_document=lambda doc: "nonsense")
    assert leftovers(tmp_path) == []
