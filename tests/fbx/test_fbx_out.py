"""`--format fbx`: Blender's FBX exporter writes the clip; Blender and Assimp read the same joints as the glb."""

from __future__ import annotations

import json

import pytest

from motiongen.exporters import export
from motiongen.exporters.readback import read_fbx, read_gltf
from tests.fbx import assimp_read
from tests.fbx.fbx_helpers import figure_height, fitted_error, fbx_facts, run_cli as _cli

pytestmark = pytest.mark.fbx


def _compare(fbx, glb, workdir, frames, fps):
    """Blender's and Assimp's readings of ``fbx`` against the glb of the same clip (acceptance: 1e-3 x height)."""
    g = read_gltf(glb)
    height = figure_height(g.positions)
    b = read_fbx(fbx)
    assert b.names == g.names and b.positions.shape == g.positions[:frames].shape == (frames, len(g.names), 3)
    assert b.fps == pytest.approx(fps)
    kb, eb = fitted_error(b.positions, g.positions[:frames])
    a = assimp_read.read(fbx, workdir)
    A = a.positions(g.names)
    assert len(a.times) == frames and a.fps == pytest.approx(fps)
    ka, ea = fitted_error(A, g.positions[:frames])
    assert eb <= 1e-3 * height and ea <= 1e-3 * height, (eb, ea, height)
    assert kb == pytest.approx(1.0, abs=1e-4) and ka == pytest.approx(1.0, abs=1e-4)   # meters either way
    assert a.meshes and all(len(m["bones"]) > 0 for m in a.meshes)   # a skinned mesh
    return {"blender_max_m": eb, "assimp_max_m": ea, "height_m": height, "scale_blender": kb, "scale_assimp": ka}


def test_export_fbx_matches_the_glb_of_the_same_seed(tmp_path, capsys, assimp):
    code, out, err = _cli(["export", "--format", "fbx", "--format", "glb", "--kind", "walk", "--count", "2", "--seconds", "4",
                           "--seed", "3", "--out", tmp_path / "out", "--quiet"], capsys)
    assert code == 0, err
    records = json.loads((tmp_path / "out" / "manifest.json").read_text())["assets"]
    assert sorted(r["format"] for r in records) == ["fbx", "fbx", "glb", "glb"]
    paths = {(r["index"], r["format"]): tmp_path / "out" / r["path"] for r in records}
    for i in range(2):
        assert [r["frames"] for r in records if r["index"] == i] == [120, 120]
        figures = _compare(paths[i, "fbx"], paths[i, "glb"], tmp_path, 120, 30.0)
        print(f"FBX vs glb, clip {i}: " + ", ".join(f"{k} {v:.3g}" for k, v in figures.items()))
    facts = fbx_facts(paths[0, "fbx"], tmp_path)
    s = facts["settings"]
    # Y up (+1), front +Z, X right-handed: motiongen's (and glTF's) axes; 1 unit = 100 cm; 30 fps (TimeMode 6)
    assert (s["UpAxis"], s["UpAxisSign"], s["FrontAxis"], s["FrontAxisSign"], s["CoordAxis"], s["CoordAxisSign"]) == (1, 1, 2, 1, 0, 1)
    assert s["UnitScaleFactor"] == 100.0 and s["CustomFrameRate"] == 30.0 and s["TimeMode"] == 6
    assert facts["counts"][("Model", "LimbNode")] == 23 and facts["counts"][("Deformer", "Skin")] == 1
    assert facts["counts"][("Deformer", "Cluster")] == 23 and facts["counts"][("Model", "Mesh")] == 1
    assert facts["stacks"] == [paths[0, "fbx"].stem]
    meta = json.loads(facts["user"]["Skeleton"]["motiongen"])
    assert meta["seed"] == 3 and meta["num_frames"] == 120


@pytest.mark.parametrize("fps,loop", [(24.0, False), (30.0, True)])
def test_other_rates_and_loops_keep_their_frames(tmp_path, assimp, fps, loop):
    import motiongen

    from motiongen.mocap.resample import resample

    motion = motiongen.generate(count=1, seconds=3, seed=5, kind="walk", loop=loop)[0]
    if fps != motion.fps:
        motion = resample(motion, fps)
    fbx, glb = export(motion, tmp_path / "c.fbx"), export(motion, tmp_path / "c.glb")
    T = motion.num_frames
    assert T == int(round(3 * fps))
    _compare(fbx, glb, tmp_path, T, fps)   # a loop: T frames, the glb's closing key is not an FBX frame


def test_same_clip_same_bytes_and_skeleton_only(tmp_path):
    import motiongen

    from motiongen import blender

    motion = motiongen.generate(count=1, seconds=1.5, seed=2)[0]
    a = export(motion, tmp_path / "a.fbx")
    export(motiongen.generate(count=1, seconds=1.5, seed=9)[0], tmp_path / "other.fbx")   # another export between
    blender.stop()                                    # and another Blender process: its own hash seed
    b = export(motion, tmp_path / "b.fbx")
    assert a.read_bytes() == b.read_bytes()
    bare = read_fbx(export(motion, tmp_path / "bare.fbx", mesh=None))
    facts = fbx_facts(tmp_path / "bare.fbx", tmp_path)
    assert facts["counts"][("Model", "Mesh")] == 0 and facts["counts"][("Model", "LimbNode")] == 23
    assert bare.positions.shape == (motion.num_frames, 23, 3)


def test_job_file_writes_fbx(tmp_path):
    import motiongen

    summary = motiongen.run({"output": str(tmp_path / "job"), "assets": [{"count": 2, "seconds": 1.5, "formats": ["fbx"]}]})
    assert len(summary.written) == 2 and all((tmp_path / "job" / r.path).suffix == ".fbx" for r in summary.written)
    again = motiongen.run({"output": str(tmp_path / "job"), "assets": [{"count": 2, "seconds": 1.5, "formats": ["fbx"]}]})
    assert len(again.written) == 0   # a rerun finds them complete (their SHA-256 verifies)
