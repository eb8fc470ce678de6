"""Without Blender's bpy, FBX is refused before any work: one line naming `motiongen setup fbx`, exit 1."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest


def _run(args, tmp_path, **env):
    base = {k: v for k, v in os.environ.items() if k != "MOTIONGEN_BPY_PYTHON"}
    base.update({"XDG_DATA_HOME": str(tmp_path / "data"), "XDG_CACHE_HOME": str(tmp_path / "cache"),
                 "MOTIONGEN_HOME": str(tmp_path / "home"), **env})
    res = subprocess.run([sys.executable, "-m", "motiongen.cli", *map(str, args)], capture_output=True, text=True, env=base)
    return res.returncode, [ln for ln in res.stderr.splitlines() if ln.strip()]


@pytest.mark.parametrize("env", [{}, {"MOTIONGEN_BPY_PYTHON": "/nonexistent/python"}])
def test_export_without_bpy_is_one_line_before_any_work(tmp_path, env):
    code, lines = _run(["export", "--format", "glb", "--format", "FBX".lower(), "--count", "1", "--out", tmp_path / "o"], tmp_path, **env)
    assert code == 1 and len(lines) == 1, lines
    assert lines[0].startswith("error: --format: writing FBX needs Blender's Python module bpy") and "motiongen setup fbx" in lines[0]
    assert not (tmp_path / "o").exists()


def test_a_python_without_bpy_is_named(tmp_path, rigs):
    code, lines = _run(["convert", rigs / "blender_rigify_basic_zup.bvh", tmp_path / "o.fbx"], tmp_path,
                       MOTIONGEN_BPY_PYTHON=sys.executable)
    assert code == 1 and len(lines) == 1 and "cannot import bpy" in lines[0] and "motiongen setup fbx" in lines[0], lines
    code, lines = _run(["export", "--rig", rigs / "quaternius_superhero.fbx", "--format", "glb", "--count", "1",
                        "--out", tmp_path / "o2"], tmp_path)
    assert code == 1 and len(lines) == 1 and "reading FBX needs Blender's Python module bpy" in lines[0], lines
    assert not (tmp_path / "o2").exists()
