import numpy as np
import pytest

from motiongen.core import Motion, positions, rotations as R
from motiongen.mocap import load, resample
from motiongen.mocap.canonical import (
    EXPORT_JOINTS, FEATURE_IN_EXPORT, FEATURE_JOINTS, default_export_skeleton, export_skeleton_from,
    feature_positions, repair_cmu_bvh_offsets,
)


def test_export_skeleton_reproduces_feature_positions_at_rest(cmu_dir):
    m = load(cmu_dir / "asfamc/02/02_03.amc")
    ex = export_skeleton_from(m.skeleton)
    assert ex.names == EXPORT_JOINTS and ex.num_joints == 23
    full_rest = m.skeleton.rest_positions()
    full_rest -= full_rest[0]
    np.testing.assert_allclose(ex.rest_positions()[FEATURE_IN_EXPORT], full_rest[[m.skeleton.index(n) for n in
        ("root", "lfemur", "ltibia", "lfoot", "ltoes", "rfemur", "rtibia", "rfoot", "rtoes", "upperback", "thorax",
         "upperneck", "head", "lhumerus", "lradius", "lwrist", "rhumerus", "rradius", "rwrist")]], atol=1e-12)


def test_feature_positions_same_from_amc_and_bvh_names(cmu_dir):
    a = load(cmu_dir / "asfamc/02/02_03.amc")
    b = load(cmu_dir / "bvh/02/02_03.bvh")
    pa, pb = feature_positions(a), feature_positions(b)
    legs = [FEATURE_JOINTS.index(n) for n in ("Hips", "LeftFoot", "RightToeBase", "Spine", "Spine1")]
    np.testing.assert_allclose(pa[:, legs], pb[:, legs], atol=1e-4)


def test_bvh_thorax_repair_brings_upper_body_close(cmu_dir):
    a = load(cmu_dir / "asfamc/02/02_03.amc")
    b = load(cmu_dir / "bvh/02/02_03.bvh")
    head = FEATURE_JOINTS.index("Head")
    before = np.abs(feature_positions(b)[:, head] - feature_positions(a)[:, head]).max()
    after = np.abs(feature_positions(repair_cmu_bvh_offsets(b))[:, head] - feature_positions(a)[:, head]).max()
    assert after < 0.3 * before


def test_default_export_skeleton_is_human_sized():
    s = default_export_skeleton()
    rest = s.rest_positions()
    height = rest[:, 1].max() - rest[:, 1].min()
    assert 1.3 < height < 1.9
    assert rest[s.index("LeftArm"), 0] > 0  # left is +x


def test_resample_120_to_30_picks_every_fourth_frame(cmu_dir):
    m = load(cmu_dir / "asfamc/02/02_03.amc")
    r = resample(m, 30)
    assert r.fps == 30 and r.num_frames == 15
    np.testing.assert_allclose(positions(r), positions(m)[::4], atol=1e-9)
    half = resample(m, 45)  # a non-integer ratio interpolates
    assert half.num_frames == 23
    assert np.all(np.isfinite(half.rotations))
