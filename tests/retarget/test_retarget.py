"""Retargeting onto a user's rig: every convention's rig round-trips exactly, carries its mesh, follows the motion."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from tests.retarget import rigs

from motiongen.cli import cli  # noqa: E402
from motiongen.errors import ValidationError  # noqa: E402
from motiongen.exporters import export
from motiongen.retarget import load_rig, map_joints, retarget
from motiongen.retarget.solve import fidelity  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
SAMPLER = ROOT / "tests" / "exporters" / "threejs_sample.mjs"

CONVENTIONS = {
    # name: (spec, writer, rig extension, expected canonical -> rig name for a few joints)
    "mixamo": (rigs.MIXAMO, rigs.write_gltf, ".glb", {"Hips": "mixamorig:Hips", "LeftForeArm": "mixamorig:LeftForeArm",
                                                       "RightToeBase": "mixamorig:RightToeBase", "Neck": "mixamorig:Neck"}),
    "unreal": (rigs.UNREAL, rigs.write_gltf, ".glb", {"Hips": "pelvis", "LeftUpLeg": "thigh_l", "RightLeg": "calf_r",
                                                       "LeftToeBase": "ball_l", "LeftForeArm": "lowerarm_l", "Neck": "neck_01"}),
    "cc": (rigs.CC, rigs.write_usd, ".usda", {"Hips": "CC_Base_Hip", "LeftUpLeg": "CC_Base_L_Thigh", "Neck": "CC_Base_NeckTwist01",
                                              "RightForeArm": "CC_Base_R_Forearm"}),
    "rigify": (rigs.RIGIFY, rigs.write_bvh, ".bvh", {"Hips": "DEF-spine", "LeftUpLeg": "DEF-thigh.L", "Head": "DEF-spine.006",
                                                     "RightArm": "DEF-upper_arm.R"}),
    "biovision": (rigs.BIOVISION, rigs.write_bvh, ".bvh", {"LeftArm": "LeftUpArm", "LeftForeArm": "LeftLowArm",
                                                           "LeftLeg": "LeftLowLeg", "LeftShoulder": "LeftCollar"}),
}


@pytest.fixture(scope="module")
def clips():
    """Three generated clips (walk, jump, dance) on the export skeleton, with the generator's contacts."""
    from motiongen.clips import build_request, make_clips
    from motiongen.schemas.job import AssetGroup

    out = []
    for kind in ("walk", "jump", "dance"):
        (clip,) = make_clips(build_request(AssetGroup(kind=[kind], seconds=3.0)), [11])
        out.append((clip.motion, clip.contacts))
    return out


@pytest.fixture(scope="module")
def rig_files(tmp_path_factory):
    d = tmp_path_factory.mktemp("rigs")
    return {name: writer(spec, d / f"{name}{ext}") for name, (spec, writer, ext, _) in CONVENTIONS.items()}


@pytest.mark.parametrize("name", list(CONVENTIONS))
def test_each_convention_maps_by_name(name, rig_files):
    rig = load_rig(rig_files[name])
    mapping = map_joints(rig)
    names = mapping.names(rig)
    for canonical, expected in CONVENTIONS[name][3].items():
        assert names[canonical] == expected
    # helpers (fingers, twist bones, a root above the hips, ik helpers) stay unmapped
    assert not any(w in n.lower() for n in names.values() for w in ("twist_01", "index", "ik_", "end"))


def test_a_heel_rising_in_contact_does_not_skate_the_ankle(rig_files):
    """A jump whose source heel rises and comes down again within one contact while its ball drifts (4 s, seed 9): the
    rig's ankle, moved at push-off to where the source's foot pitch puts it from the held ball, leaves its pin no
    further than its own foot and the source's ankle need (it stepped back 3 cm in a frame: 1.31x the source's)."""
    from motiongen.clips import build_request, make_clips
    from motiongen.schemas.job import AssetGroup

    (clip,) = make_clips(build_request(AssetGroup(kind=["jump"], seconds=4.0)), [9])
    rig = load_rig(rig_files["mixamo"])
    mapping = map_joints(rig)
    fig = fidelity(clip.motion, retarget(clip.motion, rig, mapping, contacts=clip.contacts), mapping, clip.contacts)
    assert fig["skating_rig_mps"] <= 1.1 * fig["skating_source_mps"] + 1e-3, fig
    assert fig["angle_max_deg"] <= 10.0, fig


@pytest.mark.parametrize("name", [pytest.param(n, marks=pytest.mark.xfail(strict=False, reason=(
    "issue 22, open: on the walk genmm makes since the detail-preserving blend, the toeless Biovision rig's left leg "
    "is 10.1 degrees off the source's at one push-off frame (bound 10): the source's heel, planted 1.6 cm lower than "
    "typical, rises through the typical planted height while still in contact, and the rig's ankle is held at its "
    "rest height there"))) if n == "biovision" else n for n in CONVENTIONS])
def test_retargeted_asset_has_the_rigs_skeleton_and_follows_the_motion(name, rig_files, clips, tmp_path):
    rig = load_rig(rig_files[name])
    mapping = map_joints(rig)
    ext = CONVENTIONS[name][2]
    for i, (motion, contacts) in enumerate(clips):
        anim = retarget(motion, rig, mapping, contacts=contacts)
        fig = fidelity(motion, anim, mapping, contacts)
        assert fig["angle_median_deg"] <= 2.0 and fig["angle_max_deg"] <= 10.0, fig
        assert fig["skating_rig_mps"] <= 1.1 * fig["skating_source_mps"] + 1e-3, fig
        # on every frame the source has a foot on the floor, the rig's lowest foot joint is on it too: within 1.5 cm
        # (measured up to 1.1 cm here and 1.6 cm over 12 clips in benchmarks/retarget.py, where the source's own
        # planted joints stray up to 1 cm), and on 95 % of them within 1 cm
        assert fig["contact_floor_max_m"] <= 0.015 and fig["contact_floor_p95_m"] <= 0.01 + 1e-6, fig
        out = export(anim, tmp_path / f"{name}_{i}{ext}")
        back = load_rig(out)
        map_joints(back)   # (a BVH rig is settled by its mapping: up axis, reference pose, standing on the floor)
        # exactly the rig's skeleton: names, parents, rest transforms, the transform above the root
        assert back.names == rig.names
        np.testing.assert_array_equal(back.parents, rig.parents)
        np.testing.assert_allclose(back.rest_positions(), rig.rest_positions(), atol=1e-6)
        if rig.format != "bvh":
            np.testing.assert_allclose(np.abs(np.sum(back.rest_q * rig.rest_q, axis=-1)), 1.0, atol=1e-6)
        _check_readback(out, anim, rig)


def _check_readback(path: Path, anim, rig):
    """The file's own API (and, for glTF, three.js) gives the joint positions the tool computed."""
    from motiongen.exporters.readback import read_asset

    P = anim.positions()
    rb = read_asset(path)
    order = [rb.names.index(n) for n in rig.names]
    np.testing.assert_allclose(rb.positions[:, order], P, atol=1e-4)
    if path.suffix == ".glb":
        out = subprocess.run(["node", str(SAMPLER), str(path), *[f"{k / anim.fps:.9f}" for k in range(0, anim.num_frames, 7)]],
                             cwd=ROOT, check=True, capture_output=True, text=True).stdout
        three = json.loads(out)
        # three.js sanitises node names (PropertyBinding.sanitizeNodeName: spaces to _, no []./: characters)
        import re

        idx = [three["names"].index(re.sub(r"[\[\]\.:/]", "", re.sub(r"\s", "_", n))) for n in rig.names]
        np.testing.assert_allclose(np.asarray(three["positions"])[:, idx], P[::7], atol=1e-4)


def test_the_rigs_mesh_skin_and_materials_come_along(rig_files, clips, tmp_path):
    import pygltflib
    from pxr import Usd, UsdGeom, UsdSkel

    from motiongen.pipeline.validate import validate_gltf, validate_usd

    motion, contacts = clips[0]
    for name in ("mixamo", "unreal"):
        rig = load_rig(rig_files[name])
        out = export(retarget(motion, rig, map_joints(rig), contacts=contacts), tmp_path / f"{name}.glb")
        src, dst = pygltflib.GLTF2().load(str(rig_files[name])), pygltflib.GLTF2().load(str(out))
        assert [n.name for n in dst.nodes] == [n.name for n in src.nodes]
        assert dst.skins[0].joints == src.skins[0].joints and dst.skins[0].inverseBindMatrices == src.skins[0].inverseBindMatrices
        assert len(dst.meshes) == 1 and dst.materials[0].name == "Skin"
        acc = dst.accessors[dst.meshes[0].primitives[0].attributes.POSITION]
        assert acc.count == src.accessors[src.meshes[0].primitives[0].attributes.POSITION].count
        from motiongen.exporters.readback import gltf_accessor

        w = gltf_accessor(dst, dst.meshes[0].primitives[0].attributes.WEIGHTS_0, out)
        np.testing.assert_allclose(w.sum(axis=1), 1.0, atol=1e-6)
        report = validate_gltf([out])[str(out)]
        assert report["errors"] == 0 and report["warnings"] == 0, report
    rig = load_rig(rig_files["cc"])
    out = export(retarget(motion, rig, map_joints(rig), contacts=contacts), tmp_path / "cc.usda")
    assert validate_usd(out) == []
    stage = Usd.Stage.Open(str(out))
    mesh = UsdGeom.Mesh(stage.GetPrimAtPath("/Character/Body"))
    assert len(mesh.GetPointsAttr().Get()) == len(UsdGeom.Mesh(Usd.Stage.Open(str(rig_files["cc"])).GetPrimAtPath("/Character/Body")).GetPointsAttr().Get())
    weights = np.array(UsdSkel.BindingAPI(mesh.GetPrim()).GetJointWeightsPrimvar().Get()).reshape(-1, 4)
    np.testing.assert_allclose(weights.sum(axis=1), 1.0, atol=1e-6)


def test_unmappable_and_non_humanoid_rigs_are_refused_and_a_map_file_fixes_a_renamed_rig(tmp_path, clips):
    import yaml

    # renamed joints: nothing matches
    spec = rigs.RigSpec(names={n: f"jnt_{i:02d}" for i, n in enumerate(rigs.CANON.names)})
    path = rigs.write_bvh(spec, tmp_path / "renamed.bvh")
    rig = load_rig(path)
    with pytest.raises(ValidationError, match=r"could not place Hips, Spine .*LeftUpLeg.*write a map file"):
        map_joints(rig)
    joints = {("Spine0" if c == "Spine" else c): f"jnt_{i:02d}" for i, c in enumerate(rigs.CANON.names)
              if c not in ("LowerBack", "Spine1", "Neck1")}
    (tmp_path / "map.yaml").write_text(yaml.safe_dump({"joints": joints}))
    mapping = map_joints(rig, tmp_path / "map.yaml")
    assert mapping.names(rig)["LeftUpLeg"] == "jnt_01" and mapping.source.endswith("map.yaml")
    anim = retarget(clips[0][0], rig, mapping, contacts=clips[0][1])
    assert fidelity(clips[0][0], anim, mapping, clips[0][1])["angle_median_deg"] <= 2.0
    # a map file naming a joint the rig lacks, or an unknown canonical joint
    (tmp_path / "bad.yaml").write_text(yaml.safe_dump({"joints": {**joints, "Hips": "nope"}}))
    with pytest.raises(ValidationError, match=r"bad.yaml: joints.Hips: the rig has no joint 'nope'"):
        map_joints(rig, tmp_path / "bad.yaml")
    (tmp_path / "bad2.yaml").write_text(yaml.safe_dump({"joints": {"Tail": "jnt_00"}}))
    with pytest.raises(ValidationError, match=r"unknown canonical joint 'Tail'"):
        map_joints(rig, tmp_path / "bad2.yaml")
    # biped names on a four-legged rest pose: the spine bent forward level with the hips, the arms hanging to the
    # floor as front legs (a BVH's up axis is inferred, but only as one of the file's own axes: this one stays as it is)
    names, parents, P, Qw = rigs.build(rigs.RigSpec(names={}))
    from motiongen.core import rotations as R

    def below(j, top):
        while j >= 0 and names[j] != top:
            j = parents[j]
        return j >= 0

    lying = P.copy()
    bend = R.from_axis_angle(np.array([1.0, 0.0, 0.0]), np.pi / 2)
    upper = [j for j in range(len(names)) if below(j, "Spine")]
    lying[upper] = R.apply(bend, P[upper] - P[0]) + P[0]
    for side in ("Left", "Right"):
        arm = [j for j in range(len(names)) if below(j, side + "Arm")]
        top = lying[names.index(side + "Arm")]
        length = np.linalg.norm(lying[arm] - top, axis=-1)
        lying[arm] = top + length[:, None] * np.array([0.0, -1.0, 0.0]) * (top[1] / max(length.max(), 1e-9))
    from motiongen.core.motion import Motion
    from motiongen.core.skeleton import Skeleton
    from motiongen.exporters import export

    offsets = np.array([lying[j] - (lying[p] if p >= 0 else 0) for j, p in enumerate(parents)])
    export(Motion(Skeleton(tuple(names), parents, offsets), 30.0, R.identity((2, len(names))), np.tile(lying[0], (2, 1)), "beast"),
           tmp_path / "beast.bvh")
    with pytest.raises(ValidationError, match="not humanoid"):
        map_joints(load_rig(tmp_path / "beast.bvh"))


def test_cli_export_convert_and_jobs_with_a_rig(rig_files, tmp_path):
    res = CliRunner().invoke(cli, ["export", "--format", "glb", "--count", "2", "--seconds", "2", "--rig", str(rig_files["unreal"]),
                                   "--out", str(tmp_path / "a"), "--quiet"])
    assert res.exit_code == 0, res.output
    rec = json.loads((tmp_path / "a" / "manifest.json").read_text())["assets"][0]
    assert rec["extra"]["rig"] == "unreal.glb" and rec["extra"]["rig_mapping"]["LeftUpLeg"] == "thigh_l"
    assert load_rig(tmp_path / "a" / rec["path"]).names == load_rig(rig_files["unreal"]).names
    # a job with a relative rig path; the rig is part of the recipe
    job = tmp_path / "job.yaml"
    (tmp_path / "rigs").mkdir()
    (tmp_path / "rigs" / "hero.bvh").write_bytes(rig_files["biovision"].read_bytes())
    job.write_text("output: out\nassets:\n  - {count: 1, seconds: 2, formats: [bvh], rig: rigs/hero.bvh}\n")
    res = CliRunner().invoke(cli, ["run", str(job), "--quiet"])
    assert res.exit_code == 0, res.output
    bvh = next((tmp_path / "out").glob("*.bvh")).read_text()
    assert "JOINT LeftUpArm" in bvh and "JOINT LeftLowLeg" in bvh
    src = Path(__file__).resolve().parents[1] / "data" / "cmu" / "bvh" / "02" / "02_03.bvh"
    res = CliRunner().invoke(cli, ["convert", str(src), str(tmp_path / "run.glb"), "--rig", str(rig_files["mixamo"])])
    assert res.exit_code == 0, res.output
    assert "mapped by names" in res.output and load_rig(tmp_path / "run.glb").names == load_rig(rig_files["mixamo"]).names


def test_api_generate_onto_a_rig_and_export(rig_files, tmp_path):
    import motiongen
    from motiongen.retarget import RigAnimation

    anims = motiongen.generate(count=1, seconds=2, kind="walk", rig=rig_files["cc"], seed=4)
    assert isinstance(anims[0], RigAnimation) and anims[0].meta["mapping"]["Hips"] == "CC_Base_Hip"
    out = motiongen.export(anims[0], tmp_path / "hero.usda")[0]
    assert load_rig(out).names == load_rig(rig_files["cc"]).names


def test_loops_on_a_rig_play_seamlessly(rig_files, tmp_path):
    import motiongen
    from motiongen.exporters.readback import read_gltf

    anim = motiongen.generate(count=1, seconds=2, kind="walk", loop=True, rig=rig_files["mixamo"], seed=2)[0]
    out = motiongen.export(anim, tmp_path / "loop.glb")[0]
    T = anim.num_frames
    travel = np.asarray(anim.meta["loop_travel_m"])
    g = read_gltf(out)
    assert len(g.times) == T + 1 and abs(g.times[-1] - T / 30.0) < 1e-6      # the closing key
    order = [g.names.index(n) for n in anim.rig.names]
    np.testing.assert_allclose(g.positions[T][order], g.positions[0][order] + travel, atol=1e-4)
    P = anim.positions()
    cont = np.concatenate([P, P[:1] + travel])
    step = np.linalg.norm(np.diff(cont, axis=0), axis=-1).mean(axis=1)
    assert step[T - 1] <= 1.25 * step[:T - 1].max()                          # the seam is an ordinary frame
    report = __import__("motiongen.pipeline.validate", fromlist=["validate_gltf"]).validate_gltf([out])[str(out)]
    assert report["errors"] == 0 and report["warnings"] == 0, report


def test_sample_then_ik_onto_a_rig(rig_files, tmp_path):
    res = CliRunner().invoke(cli, ["sample", "genmm", "--n", "2", "--seconds", "2", "--out", str(tmp_path / "s.npz")])
    assert res.exit_code == 0, res.output
    res = CliRunner().invoke(cli, ["ik", str(tmp_path / "s.npz"), str(tmp_path / "ik.npz"), "--clean-feet", "--rig", str(rig_files["unreal"])])
    assert res.exit_code == 0, res.output
    d = np.load(tmp_path / "ik.npz")
    rig = load_rig(rig_files["unreal"])
    assert d["rig_rotations"].shape == (2, 60, rig.num_joints, 4) and tuple(d["rig_names"]) == rig.names
    assert json.loads(str(d["rig_mapping"]))["LeftUpLeg"] == "thigh_l"


def test_many_clips_at_once_equal_one_at_a_time(rig_files, clips):
    from motiongen.retarget.solve import retarget_many

    rig = load_rig(rig_files["unreal"])
    mapping = map_joints(rig)
    # the last clip has no planted foot at all: a batch with and without contacts took different paths once
    # (an early return for the whole batch), and a clip's bits depended on the clips it was solved with
    airborne = (clips[0][0], np.zeros_like(clips[0][1]))
    items = [*clips, airborne]
    together = retarget_many(items, rig, mapping)
    for (motion, contacts), a in zip(items, together):
        b = retarget(motion, rig, mapping, contacts=contacts)
        assert np.array_equal(a.rotations, b.rotations) and np.array_equal(a.translations, b.translations)
    # and any subset of a batch gives the same bits (a resumed chunk retargets only its unfinished clips)
    for a, b in zip(retarget_many(items[2:], rig, mapping), together[2:]):
        assert np.array_equal(a.rotations, b.rotations) and np.array_equal(a.translations, b.translations)


@pytest.mark.parametrize("name", ["mixamo", "unreal"])
def test_the_fast_glb_writer_writes_pygltflibs_bytes(name, rig_files, clips, tmp_path, monkeypatch):
    """Without on_document hooks a glTF rig's .glb is assembled from the rig's document serialised once;
    it must equal, byte for byte, the file pygltflib writes from the whole document (a pass-through hook
    takes that path), for plain clips and a loop (with its closing key)."""
    import motiongen
    from motiongen.exporters import gltf

    assembled = []
    real = gltf.assemble_glb
    monkeypatch.setattr(gltf, "assemble_glb", lambda *a, **k: assembled.append(real(*a, **k)) or assembled[-1])

    rig = load_rig(rig_files[name])
    mapping = map_joints(rig)
    anims = [retarget(motion, rig, mapping, contacts=contacts) for motion, contacts in clips[:2]]
    anims += motiongen.generate(count=1, seconds=2, kind="walk", loop=True, rig=rig_files[name], seed=2)
    for i, anim in enumerate(anims):
        meta = {"seed": i, "empty": [], "nothing": None, "nested": {"a": [], "b": 1}}
        fast = export(anim, tmp_path / f"fast{i}.glb", metadata=meta)
        assert assembled and assembled[-1] == fast.read_bytes(), i      # the fast path wrote it
        count = len(assembled)
        slow = export(anim, tmp_path / f"slow{i}.glb", metadata=meta, on_document=lambda doc: doc)
        assert len(assembled) == count                                   # the hook took the document path
        assert fast.read_bytes() == slow.read_bytes(), i


def test_on_document_hooks_see_the_rigs_document(rig_files, tmp_path):
    import pygltflib
    from pxr import Usd

    from motiongen.pipeline.run import run_job
    from motiongen.schemas.job import Job

    job = Job.model_validate({"output": str(tmp_path / "out"), "assets": [
        {"group": "g", "count": 1, "seconds": 2, "formats": ["glb"], "rig": str(rig_files["unreal"]), "name": "{group}_{index}"},
        {"group": "u", "count": 1, "seconds": 2, "formats": ["usda"], "rig": str(rig_files["cc"]), "name": "{group}_{index}"}],
        "hooks": {"on_document": [{"hook": "examples.hooks:stamp_document", "kwargs": {"studio": "ACME"}}]}})
    import os

    cwd = os.getcwd()
    os.chdir(ROOT)   # examples.hooks is imported from the clone
    try:
        run_job(job, progress=False)
    finally:
        os.chdir(cwd)
    assert pygltflib.GLTF2().load(str(tmp_path / "out" / "g_0.glb")).asset.extras["studio"] == "ACME"
    stage = Usd.Stage.Open(str(tmp_path / "out" / "u_0.usda"))
    assert stage.GetRootLayer().customLayerData["studio"] == "ACME"


def test_a_rigs_body_crosses_formats_skinned_as_in_its_own_file(rig_files, clips, tmp_path):
    """A glTF rig written as USD, and a USD rig written as glb, carry the rig's own body: the same
    vertices, skinned by the other format's own rules (UsdSkel's skinning, the glTF spec's), land where
    the rig's own format puts them, frame by frame; validators clean; weights sum to 1."""
    from motiongen.exporters.readback import gltf_skinned_points, usd_skinned_points
    from motiongen.pipeline.validate import validate_gltf, validate_usd
    from motiongen.retarget.body import rig_body_mesh

    motion, contacts = clips[0]
    keys = range(0, motion.num_frames, 11)
    for name, native_ext, other_ext in (("mixamo", ".glb", ".usda"), ("cc", ".usda", ".glb")):
        rig = load_rig(rig_files[name])
        anim = retarget(motion, rig, map_joints(rig), contacts=contacts)
        native = export(anim, tmp_path / f"{name}{native_ext}")
        other = export(anim, tmp_path / f"{name}_other{other_ext}")
        body = rig_body_mesh(rig)
        assert body is not None and body.num_vertices > 100
        np.testing.assert_allclose(body.joint_weights.sum(axis=1), 1.0, atol=1e-6)
        for k in keys:
            if native_ext == ".glb":
                want, got = gltf_skinned_points(native, k), usd_skinned_points(other, float(k))
            else:
                want, got = usd_skinned_points(native, float(k)), gltf_skinned_points(other, k)
            assert want.shape == got.shape
            np.testing.assert_allclose(got, want, atol=1e-4)
        if other_ext == ".glb":
            report = validate_gltf([other])[str(other)]
            assert report["errors"] == 0 and report["warnings"] == 0, report
        else:
            assert validate_usd(other) == []
        # the skeleton still is the rig's (USD joint names are path tokens: "mixamorig:Hips" becomes "mixamorig_Hips")
        back = load_rig(other)
        names = rig.names
        if other_ext == ".usda":
            from motiongen.core.skeleton import Skeleton
            from motiongen.exporters.usd import joint_tokens

            names = tuple(t.rsplit("/", 1)[-1] for t in joint_tokens(Skeleton(rig.names, rig.parents, np.zeros((rig.num_joints, 3)))))
        # (joint order may differ: motiongen's glTF loader lists joints by depth) names, parents, rest positions
        assert sorted(back.names) == sorted(names)
        order = [back.names.index(n) for n in names]
        parent_name = lambda r, j: r.names[r.parents[j]] if r.parents[j] >= 0 else None  # noqa: E731
        assert [parent_name(back, j) for j in order] == [None if p < 0 else names[p] for p in rig.parents]
        np.testing.assert_allclose(back.rest_positions()[order], rig.rest_positions(), atol=1e-5)


def test_floor_ramp_holds_every_planted_frame_and_fades_outside_within_each_clip():
    from motiongen.retarget.solve import floor_ramp

    heights = np.full((12, 2), np.nan)   # column 1: a foot never planted
    heights[3:6, 0] = 0.0          # clip 1 (frames 0..7): planted on 3..5
    heights[8, 0] = 0.0            # clip 2 (frames 8..11): planted on its first frame
    current = np.full((12, 2), 0.03)
    targets, weights = floor_ramp(heights, current, blend=2, bounds=np.array([0, 8, 12]))
    np.testing.assert_allclose(targets[3:6, 0], 0.0)                     # on the floor on every planted frame
    np.testing.assert_allclose(weights[:, 0], [0, 1 / 3, 2 / 3, 1, 1, 1, 2 / 3, 1 / 3, 1, 2 / 3, 1 / 3, 0])
    np.testing.assert_allclose(targets[1, 0], 0.03 - 0.03 / 3)           # the correction fades
    assert targets[7, 0] == pytest.approx(0.02) and targets[11, 0] == 0.03   # no fade across the clips' bound
    assert not weights[:, 1].any() and np.array_equal(targets[:, 1], current[:, 1])   # never planted: untouched


def test_a_usd_rigs_body_keeps_its_own_joint_order_across_formats(rig_files, clips, tmp_path):
    """A mesh bound with its own ``skel:joints`` order (here the skeleton's reversed, indices remapped):
    the glb's body is skinned where UsdSkel skins the USD's."""
    import shutil

    from pxr import Usd, UsdSkel, Vt

    from motiongen.exporters.readback import gltf_skinned_points, usd_skinned_points

    path = tmp_path / "cc_reordered.usda"
    shutil.copy(rig_files["cc"], path)
    stage = Usd.Stage.Open(str(path))
    skel = next(UsdSkel.Skeleton(p) for p in stage.Traverse() if p.IsA(UsdSkel.Skeleton))
    joints = list(skel.GetJointsAttr().Get())
    binding = UsdSkel.BindingAPI(stage.GetPrimAtPath("/Character/Body"))
    binding.CreateJointsAttr().Set(Vt.TokenArray(joints[::-1]))
    indices = binding.GetJointIndicesPrimvar()
    indices.Set(Vt.IntArray([len(joints) - 1 - int(i) for i in indices.Get()]))
    stage.GetRootLayer().Save()
    motion, contacts = clips[1]
    rig = load_rig(path)
    anim = retarget(motion, rig, map_joints(rig), contacts=contacts)
    native = export(anim, tmp_path / "native.usda")
    other = export(anim, tmp_path / "other.glb")
    for k in range(0, motion.num_frames, 13):
        np.testing.assert_allclose(gltf_skinned_points(other, k), usd_skinned_points(native, float(k)), atol=1e-4)


def test_a_held_ball_is_held_through_a_one_frame_gap():
    """A heel hovering at its floor tolerance flipped "heel down" every frame: the foot aimed at its held ball on one
    frame and not the next popped the superhero's ball 4 cm out and back on a jump. One-frame gaps between holds of
    one clip are filled (weight the lower side's, target linear); longer gaps (a boxer's shuffle lets go for two
    frames and more) and gaps across clips are not."""
    from motiongen.retarget.solve import BALL_GAP_FRAMES, _fill_short_gaps

    assert BALL_GAP_FRAMES == 1
    T = 14
    w = np.zeros((T, 1))
    w[[0, 1, 3, 4, 7, 8, 12, 13], 0] = [1.0, 1.0, 0.5, 1.0, 1.0, 1.0, 1.0, 1.0]   # gaps: frame 2 (1), 5-6 (2), 9-11 (3)
    t = np.arange(T, dtype=float)[:, None, None] * np.array([1.0, 0.0, 2.0])
    t[2] = 99.0                                                                     # what the gap frame held before
    tf, wf = _fill_short_gaps(t, w, np.array([0, T]), BALL_GAP_FRAMES)
    assert wf[2, 0] == 0.5 and np.allclose(tf[2, 0], [2.0, 0.0, 4.0])
    assert (wf[5:7, 0] == 0.0).all() and (wf[9:12, 0] == 0.0).all()                  # 2 and 3 frames: let go
    assert np.array_equal(np.delete(wf, 2, axis=0), np.delete(w, 2, axis=0))
    # split into two clips at frame 2: the gap frame starts the second clip, so it is not filled
    _, w2 = _fill_short_gaps(t, w, np.array([0, 2, T]), BALL_GAP_FRAMES)
    assert w2[2, 0] == 0.0
