"""UsdSkel specifics: validators, stage metadata, schema layout, skinning through UsdSkel itself."""

from __future__ import annotations

import numpy as np
import pytest
from tests.exporters.exporter_fixtures import validate_usd
from tests.exporters.exporter_fixtures import random_motion

import pxr  # a required dependency: a missing one fails, never skips
from pxr import Gf, Usd, UsdGeom, UsdSkel  # noqa: E402

from motiongen.core import global_transforms  # noqa: E402
from motiongen.exporters import export  # noqa: E402
from motiongen.exporters.mesh import body_mesh, skinned_vertices  # noqa: E402
from motiongen.exporters.readback import read_usd, usd_skinned_points  # noqa: E402
from motiongen.exporters.usd import joint_tokens, quatf_array  # noqa: E402


@pytest.mark.parametrize("ext", [".usda", ".usdc", ".usd", ".usdz"])
@pytest.mark.parametrize("mesh", ["default", None])
def test_usd_validators_report_nothing(tmp_path, skeletons, ext, mesh):
    motion = random_motion(skeletons["export23"], frames=4)
    path = export(motion, tmp_path / f"clip{ext}", mesh=mesh)
    assert validate_usd(path) == []


def test_validators_do_catch_problems(tmp_path):
    """The validator set is live: a stage without metadata or bindings is reported."""
    stage = Usd.Stage.CreateNew(str(tmp_path / "bad.usda"))
    UsdGeom.Mesh.Define(stage, "/m").GetPrim().CreateRelationship("skel:skeleton")
    stage.Save()
    problems = " ".join(validate_usd(tmp_path / "bad.usda"))
    assert "MissingSkelBindingAPI" in problems and "MissingUpAxisMetadata" in problems


def test_stage_metadata_and_layout(tmp_path, skeletons):
    motion = random_motion(skeletons["export23"], frames=10, fps=30.0, name="walk 01")
    path = export(motion, tmp_path / "walk.usda", metadata={"seed": 7, "checkpoint_sha256": "ab" * 32})
    stage = Usd.Stage.Open(str(path))
    assert UsdGeom.GetStageUpAxis(stage) == UsdGeom.Tokens.y
    assert UsdGeom.GetStageMetersPerUnit(stage) == 1.0
    assert stage.GetTimeCodesPerSecond() == 30.0 and stage.GetFramesPerSecond() == 30.0
    assert (stage.GetStartTimeCode(), stage.GetEndTimeCode()) == (0.0, 9.0)
    root = stage.GetDefaultPrim()
    assert root.IsA(UsdSkel.Root) and root.GetName() == "walk_01"
    assert root.HasAPI(UsdSkel.BindingAPI)
    for data in (root.GetCustomData()["motiongen"], stage.GetRootLayer().customLayerData["motiongen"]):
        assert data["seed"] == 7 and data["checkpoint_sha256"] == "ab" * 32
        assert data["generator"] == "motiongen" and data["motiongen_version"]
        assert data["source_units"] == "meters"

    skel = UsdSkel.Skeleton(root.GetChild("Skeleton"))
    joints = list(skel.GetJointsAttr().Get())
    assert joints[0] == "Hips" and joints[2] == "Hips/LeftUpLeg/LeftLeg"
    assert list(skel.GetJointNamesAttr().Get()) == list(motion.skeleton.names)
    bind = np.array(skel.GetBindTransformsAttr().Get())
    rest = np.array(skel.GetRestTransformsAttr().Get())
    np.testing.assert_allclose(bind[:, 3, :3], motion.skeleton.rest_positions(), atol=1e-12)
    np.testing.assert_allclose(rest[:, 3, :3], motion.skeleton.offsets, atol=1e-12)

    binding = UsdSkel.BindingAPI(skel.GetPrim())
    assert skel.GetPrim().HasAPI(UsdSkel.BindingAPI)
    anim_path = binding.GetAnimationSourceRel().GetTargets()[0]
    anim = UsdSkel.Animation(stage.GetPrimAtPath(anim_path))
    for attr in (anim.GetTranslationsAttr(), anim.GetRotationsAttr(), anim.GetScalesAttr()):
        assert attr.GetTimeSamples() == [float(i) for i in range(10)]
    assert list(anim.GetJointsAttr().Get()) == joints

    mesh = UsdGeom.Mesh(root.GetChild("Body"))
    mb = UsdSkel.BindingAPI(mesh.GetPrim())
    assert mesh.GetPrim().HasAPI(UsdSkel.BindingAPI)
    assert mb.GetSkeletonRel().GetTargets() == [skel.GetPath()]
    assert mb.GetJointIndicesPrimvar().GetElementSize() == 4
    assert mb.GetJointWeightsPrimvar().GetElementSize() == 4
    assert mb.GetGeomBindTransformAttr().Get() == Gf.Matrix4d(1.0)


def test_rotations_are_real_first_quatf(tmp_path, skeletons):
    q = np.array([[0.1, 0.2, 0.3, 0.927362]])
    q /= np.linalg.norm(q)
    gq = quatf_array(q)[0]
    assert gq.GetReal() == pytest.approx(q[0, 3], abs=1e-6)
    np.testing.assert_allclose(list(gq.GetImaginary()), q[0, :3], atol=1e-6)

    motion = random_motion(skeletons["small"], frames=3)
    path = export(motion, tmp_path / "q.usdc")
    stage = Usd.Stage.Open(str(path))
    anim = next(p for p in stage.Traverse() if p.IsA(UsdSkel.Animation))
    rots = UsdSkel.Animation(anim).GetRotationsAttr().Get(2.0)
    got = np.array([[r.GetImaginary()[0], r.GetImaginary()[1], r.GetImaginary()[2], r.GetReal()] for r in rots])
    np.testing.assert_allclose(got, motion.rotations[2], atol=1e-6)


def test_usdskel_skinning_matches_our_blend_skinning(tmp_path, skeletons):
    motion = random_motion(skeletons["export23"], frames=3, seed=4)
    path = export(motion, tmp_path / "skin.usdz")
    g_rot, g_pos = global_transforms(motion)
    body = body_mesh(motion.skeleton)
    for i in range(motion.num_frames):
        expected = skinned_vertices(body, motion.skeleton, g_rot[i], g_pos[i])
        assert np.abs(usd_skinned_points(path, float(i)) - expected).max() < 1e-4


def test_joint_tokens_are_valid_and_unique(skeletons):
    from motiongen.core import Skeleton

    sk = Skeleton(("root", "a.b", "a_b", "1 c"), np.array([-1, 0, 0, 2]), np.zeros((4, 3)))
    tokens = joint_tokens(sk)
    assert tokens == ["root", "root/a_b", "root/a_b_1", "root/a_b_1/_1_c"]
    assert joint_tokens(skeletons["small"])[2] == "root/spine_1/_1head"


def test_readback_reports_names_and_fps(tmp_path, skeletons):
    motion = random_motion(skeletons["small"], frames=4, fps=60)
    rb = read_usd(export(motion, tmp_path / "n.usda"))
    assert rb.names == motion.skeleton.names and rb.fps == 60.0
