"""The Blender add-on, in headless Blender (bpy): installed from the zip `motiongen blender-addon` writes, its
operator run on an imported character; the Action's bones, frame range and foot heights checked."""

from __future__ import annotations

import json
import os
import shlex
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

from motiongen.blender import bpy_python
from motiongen.cli import main

pytestmark = pytest.mark.fbx
ROOT = Path(__file__).resolve().parents[2]
DRIVER = Path(__file__).with_name("bpy_addon_driver.py")


@pytest.fixture(scope="module")
def addon_zip(tmp_path_factory):
    out = tmp_path_factory.mktemp("addon")
    with pytest.raises(SystemExit) as e:
        main(["blender-addon", "--out", str(out)])
    assert e.value.code == 0
    (path,) = out.glob("motiongen-*.zip")
    return path


def test_the_zip_is_a_blender_extension(addon_zip):
    with zipfile.ZipFile(addon_zip) as z:
        names = set(z.namelist())
        manifest = z.read("blender_manifest.toml").decode()
        info = z.read("_motiongen_info.py").decode()
    assert names == {"blender_manifest.toml", "__init__.py", "posing.py", "_motiongen_info.py"}
    assert 'id = "motiongen"' in manifest and 'type = "add-on"' in manifest and "{version}" not in manifest
    assert "walk" in info and "COMMAND" in info


def _drive(addon_zip, character, tmp_path, mode, seconds):
    python, _ = bpy_python()
    out = tmp_path / f"report_{mode}.json"
    env = {**os.environ, "BLENDER_USER_RESOURCES": str(tmp_path / "blender-user"),
           "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]).rstrip(os.pathsep)}
    command = shlex.join([sys.executable, "-m", "motiongen.cli"])   # this checkout's motiongen, as the preferences would name it
    proc = subprocess.run([python, str(DRIVER), str(addon_zip), str(character), command, str(out), mode, str(seconds)],
                          capture_output=True, text=True, env=env, timeout=600)
    assert proc.returncode == 0 and out.is_file(), proc.stdout[-3000:] + proc.stderr[-3000:]
    return json.loads(out.read_text())


def test_generate_a_walk_onto_an_imported_fbx_character(addon_zip, rigs, tmp_path):
    r = _drive(addon_zip, rigs / "quaternius_superhero.fbx", tmp_path, "character", 4.0)
    print(f"add-on: a 4-s walk onto {r['character']} ({len(r['bones'])} bones) in {r['seconds']:.1f} s")
    assert r["installed"] and r["addons"] == ["bl_ext.user_default.motiongen"] and r["operator"] and r["panel"]
    assert r["result"] == ["FINISHED"] and r["target"] == r["character"] and r["action"] == "mg_walk_0"
    assert r["seconds"] <= 30.0
    assert r["keyed_bones"] == sorted(r["bones"])                       # every bone of the character, by its own name
    frames = int(round(4.0 * r["fps"]))                                   # the scene's 24 fps: 96 frames from frame 1
    assert r["frame_range"] == [1.0, float(frames)] and r["scene_range"] == [1, frames]
    feet = {n: np.array(h) for n, h in r["foot_heights"].items()}
    rest = r["rest_heights"]
    for side in ("l", "r"):
        ankle, ball = feet[f"foot_{side}"], feet[f"ball_{side}"]
        assert abs(ankle.min() - rest[f"foot_{side}"]) < 0.015              # planted at its standing height
        assert ball.min() > -0.01                                           # the toes never sink into the floor
        assert ankle.max() - ankle.min() > 0.05                             # and the foot lifts: it walks
    assert "SuperHero_Male" in r["meshes"]


def test_generate_adds_the_mannequin_when_nothing_is_selected(addon_zip, rigs, tmp_path):
    r = _drive(addon_zip, rigs / "quaternius_superhero.glb", tmp_path, "mannequin", 2.0)
    assert r["result"] == ["FINISHED"] and r["target"] == "motiongen_mannequin"
    assert len(r["keyed_bones"]) == 23 and "LeftFoot" in r["keyed_bones"]
    assert r["frame_range"] == [1.0, float(int(round(2.0 * r["fps"])))]
    assert min(r["foot_heights"]["LeftFoot"]) > 0.03                         # the mannequin's ankle above the floor
