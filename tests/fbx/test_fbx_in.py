"""FBX characters and takes in: `--rig hero.fbx`, `convert take.fbx`; bad files are one line, exit 1."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from motiongen.exporters.readback import read_asset
from motiongen.retarget import load_rig, map_joints
from tests.fbx import assimp_read
from tests.fbx.fbx_helpers import UE_LIMBS, limb_angles, run_cli as _cli

pytestmark = pytest.mark.fbx


def test_an_fbx_character_loads_with_its_joint_names(rigs, tmp_path, assimp):
    rig = load_rig(rigs / "quaternius_superhero.fbx")
    fbx_nodes = set(assimp_read.read(rigs / "quaternius_superhero.fbx", tmp_path).names)
    assert set(rig.names) <= fbx_nodes and len(rig.names) == 65          # the FBX's own bone names
    assert set(rig.names) == set(load_rig(rigs / "quaternius_superhero.glb").names)
    assert map_joints(rig).joints["Hips"] == rig.names.index("pelvis")
    # the same character in both files: the same standing height
    assert np.ptp(rig.rest_positions()[:, 1]) == pytest.approx(np.ptp(load_rig(rigs / "quaternius_superhero.glb").rest_positions()[:, 1]), abs=1e-3)
    cm = load_rig(rigs / "blender_tpose_cm.fbx")                         # bones in cm under a 0.01 armature
    assert 1.0 < np.ptp(cm.rest_positions()[:, 1]) < 2.5


def test_fbx_character_as_rig_keeps_names_and_mesh_and_moves_like_the_glb(rigs, tmp_path, capsys, assimp):
    common = ["--kind", "walk", "--count", "1", "--seconds", "4", "--seed", "3", "--quiet"]
    code, out, err = _cli(["export", "--rig", rigs / "quaternius_superhero.fbx", "--format", "fbx", "--format", "glb",
                           "--format", "usda", "--out", tmp_path / "fbxrig", *common], capsys)
    assert code == 0, err
    code, _, err = _cli(["export", "--rig", rigs / "quaternius_superhero.glb", "--format", "glb", "--out", tmp_path / "glbrig",
                         *common], capsys)
    assert code == 0, err
    ref = read_asset(tmp_path / "glbrig" / "genmm_3_0000.glb")
    names = set(load_rig(rigs / "quaternius_superhero.fbx").names)
    for ext in (".fbx", ".glb", ".usda"):
        path = tmp_path / "fbxrig" / f"genmm_3_0000{ext}"
        rb = read_asset(path)
        assert set(rb.names) == names and rb.positions.shape == (120, 65, 3)
        ang = limb_angles(rb.positions, ref.positions, rb.names, ref.names, UE_LIMBS)
        with capsys.disabled():
            print(f"{ext}: limb directions vs the glb character: median {np.median(ang):.4f} deg, max {ang.max():.4f} deg")
        assert np.median(ang) <= 2.0 and ang.max() <= 10.0
    # the mesh: FBX (its own meshes, skinned), glb (Blender's glTF of the character), USD (its body)
    scene = assimp_read.read(tmp_path / "fbxrig" / "genmm_3_0000.fbx", tmp_path)
    source = assimp_read.read(rigs / "quaternius_superhero.fbx", tmp_path)
    assert sorted(m["vertices"] for m in scene.meshes) == sorted(m["vertices"] for m in source.meshes)
    assert all(len(m["bones"]) > 0 for m in scene.meshes)
    assert {"Armature", "SuperHero_Male", "Eyes", "Eyebrows"} <= set(scene.names)   # its own objects, their names
    import pygltflib

    gl = pygltflib.GLTF2.load(str(tmp_path / "fbxrig" / "genmm_3_0000.glb"))
    assert gl.skins and sum(len(m.primitives) for m in gl.meshes) >= 3
    from pxr import Usd, UsdSkel

    stage = Usd.Stage.Open(str(tmp_path / "fbxrig" / "genmm_3_0000.usda"))
    assert any(p.HasAPI(UsdSkel.BindingAPI) and p.GetTypeName() == "Mesh" for p in stage.Traverse())


def test_convert_an_animated_fbx_take(rigs, tmp_path, capsys):
    """The Rigify walk as FBX and as glb (the same take, Blender's two exporters): the same motion on the character."""
    outs = {}
    for ext in (".fbx", ".glb"):
        out = tmp_path / f"take{ext.replace('.', '_')}.glb"
        code, stdout, err = _cli(["convert", rigs / f"blender_rigify_basic{ext}", out, "--rig", rigs / "quaternius_superhero.glb"], capsys)
        assert code == 0, err
        assert "source blender_rigify_basic" in stdout
        outs[ext] = read_asset(out)
    a, b = outs[".fbx"], outs[".glb"]
    assert a.positions.shape == b.positions.shape and a.fps == pytest.approx(24.0, abs=1e-3) and b.fps == pytest.approx(24.0, abs=1e-3)
    ang = limb_angles(a.positions, b.positions, a.names, b.names, UE_LIMBS)
    with capsys.disabled():
        print(f"FBX take vs glb take: median {np.median(ang):.3f} deg, max {ang.max():.3f} deg")
    assert np.median(ang) <= 2.0 and ang.max() <= 10.0
    # and an FBX take written as FBX on an FBX character
    code, stdout, err = _cli(["convert", rigs / "blender_rigify_basic.fbx", tmp_path / "hero.fbx", "--rig",
                              rigs / "quaternius_superhero.fbx"], capsys)
    assert code == 0 and "with the rig's own meshes" in stdout, err
    assert read_asset(tmp_path / "hero.fbx").positions.shape[0] == a.positions.shape[0]


def _bad_files(rigs, tmp_path):
    data = (rigs / "quaternius_superhero.fbx").read_bytes()
    truncated = tmp_path / "truncated.fbx"
    truncated.write_bytes(data[: len(data) // 3])
    foreign = tmp_path / "foreign.fbx"
    foreign.write_bytes((rigs / "quaternius_superhero.glb").read_bytes()[:20000])
    ascii_fbx = tmp_path / "ascii.fbx"
    ascii_fbx.write_text("; FBX 7.3.0 project file\n; ----------------------------------------------------\n\nFBXHeaderExtension:  {\n")
    return {"truncated": truncated, "foreign": foreign, "ascii": ascii_fbx}


@pytest.mark.parametrize("how", ["rig", "convert"])
def test_truncated_or_foreign_fbx_is_one_line_exit_1(rigs, tmp_path, how):
    for what, path in _bad_files(rigs, tmp_path).items():
        if how == "rig":
            args = ["export", "--rig", str(path), "--format", "glb", "--count", "1", "--out", str(tmp_path / f"o_{what}")]
        else:
            args = ["convert", str(path), str(tmp_path / f"o_{what}.glb"), "--rig", str(rigs / "quaternius_superhero.glb")]
        res = subprocess.run([sys.executable, "-m", "motiongen.cli", *args], capture_output=True, text=True)
        lines = [ln for ln in res.stderr.splitlines() if ln.strip()]
        assert res.returncode == 1 and len(lines) == 1 and lines[0].startswith("error: "), (what, res.stderr)
        assert path.name in lines[0], lines[0]
        print(f"{how} {what}: {lines[0]}")
        assert not (tmp_path / f"o_{what}").exists() and not (tmp_path / f"o_{what}.glb").exists()
