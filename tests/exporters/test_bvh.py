"""BVH writer: the reader's counterpart — exact round trips, continuous Euler angles, units."""

from __future__ import annotations

import numpy as np
import pytest
from tests.exporters.exporter_fixtures import random_motion

from motiongen.core import Motion, positions
from motiongen.core import rotations as R
from motiongen.exporters import export
from motiongen.exporters.bvh import CMU_SCALE, DEFAULT_SCALE, BVHDocument, default_scale, gather_document

import motiongen.mocap.bvh as mocap_bvh


def _read(path, **kw) -> Motion:
    return mocap_bvh.read_bvh(path, drop_tpose=False, **kw)


@pytest.mark.parametrize("skeleton_name", ["small", "export23", "cmu31"])
@pytest.mark.parametrize("translations", [False, True])
def test_write_read_is_exact(tmp_path, skeletons, skeleton_name, translations):
    motion = random_motion(skeletons[skeleton_name], frames=15, seed=21, translations=translations)
    back = _read(export(motion, tmp_path / "rt.bvh"))
    assert back.num_frames == motion.num_frames and back.fps == pytest.approx(motion.fps)
    assert np.abs(positions(back) - positions(motion)).max() < 1e-4
    assert R.angle_between(back.rotations, motion.rotations).max() < 1e-4
    np.testing.assert_allclose(back.skeleton.offsets, motion.skeleton.offsets, atol=1e-6)
    if translations:
        np.testing.assert_allclose(back.joint_translations[:, 1:], motion.joint_translations[:, 1:], atol=1e-6)
    else:
        assert back.joint_translations is None


def test_channels_and_structure(tmp_path, skeletons):
    motion = random_motion(skeletons["export23"], frames=4)
    text = export(motion, tmp_path / "s.bvh").read_text()
    lines = [ln.strip() for ln in text.splitlines()]
    assert lines[0] == "HIERARCHY" and lines[1] == "ROOT Hips"
    assert "CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation" in lines
    assert lines.count("CHANNELS 3 Zrotation Yrotation Xrotation") == 22
    assert lines.count("End Site") == 5  # toes, head, hands
    i = lines.index("MOTION")
    assert lines[i + 1] == "Frames: 4" and lines[i + 2].startswith("Frame Time: 0.0333333")
    assert len(lines[i + 3].split()) == 6 + 3 * 22


def test_only_translated_joints_get_position_channels(tmp_path, skeletons):
    motion = random_motion(skeletons["small"], frames=5)
    tr = np.broadcast_to(motion.skeleton.offsets, (5, 5, 3)).copy()
    tr[:, 3, 0] += np.linspace(0, 0.1, 5)  # only "arm.L" slides
    doc = gather_document(motion.replace(joint_translations=tr))
    assert [len(j.channels) for j in doc.joints] == [6, 3, 3, 6, 3]


def test_euler_angles_are_continuous(tmp_path, skeletons):
    """A joint spinning through many full turns gives angles without ±360° jumps."""
    sk = skeletons["small"]
    T = 90
    angle = np.linspace(0, 6 * np.pi, T)
    q = R.identity((T, sk.num_joints))
    q[:, 1] = R.from_axis_angle(np.array([0.0, 1.0, 0.0]), angle)
    q[:, 3] = R.from_axis_angle(np.array([1.0, 0.3, 0.2]), angle)
    motion = Motion(sk, 30, R.make_continuous(q), np.zeros((T, 3)))
    doc = gather_document(motion)
    rot = np.concatenate([doc.frames[:, s][:, -3:] for s in doc.channel_slices()], axis=1)
    assert np.abs(np.diff(rot, axis=0)).max() < 20.0  # degrees per frame; the spin is 6°/frame
    back = _read(export(motion, tmp_path / "spin.bvh"))
    assert R.angle_between(back.rotations, motion.rotations).max() < 1e-4


def test_euler_angles_come_from_matrices_in_zyx_order(skeletons):
    motion = random_motion(skeletons["small"], frames=3)
    doc = gather_document(motion)
    rz, ry, rx = np.radians(doc.frames[1, 3:6])
    np.testing.assert_allclose(R.to_matrix(R.from_euler([rz, ry, rx], "ZYX")), R.to_matrix(motion.rotations[1, 0]),
                               atol=1e-6)


def test_units(tmp_path, skeletons):
    assert default_scale(skeletons["export23"]) == DEFAULT_SCALE == 0.01
    assert default_scale(skeletons["cmu31"]) == CMU_SCALE  # the reader recognises CMU names
    motion = random_motion(skeletons["export23"], frames=3)
    doc = BVHDocument.parse(export(motion, tmp_path / "cm.bvh").read_text())
    np.testing.assert_allclose(doc.joints[2].offset, motion.skeleton.offsets[2] * 100, atol=1e-5)
    path = export(motion, tmp_path / "m.bvh", scale=1.0)
    assert np.abs(positions(_read(path, scale=1.0)) - positions(motion)).max() < 1e-4
    with pytest.raises(Exception, match="scale"):
        export(motion, tmp_path / "bad.bvh", scale=0.0)


def test_whitespace_in_names_is_replaced(tmp_path, skeletons):
    motion = random_motion(skeletons["small"], frames=2)
    back = _read(export(motion, tmp_path / "names.bvh"))
    assert back.skeleton.names == ("root", "spine_1", "1head", "arm.L", "hand.L")


def test_real_cmu_bvh_round_trip(tmp_path, cmu_dir):
    original = mocap_bvh.read_bvh(cmu_dir / "bvh" / "02" / "02_03.bvh")
    back = _read(export(original, tmp_path / "02_03.bvh"))
    assert back.meta["scale_m_per_unit"] == CMU_SCALE
    assert back.skeleton.names == original.skeleton.names and back.fps == original.fps
    assert np.abs(positions(back) - positions(original)).max() < 1e-4
    assert R.angle_between(back.rotations, original.rotations).max() < 1e-4
    for name, site in original.meta["end_sites"].items():
        np.testing.assert_allclose(back.meta["end_sites"][name], site, atol=1e-6)


def test_minimal_parser_agrees_with_the_reader(tmp_path, skeletons):
    from motiongen.exporters.readback import read_bvh

    motion = random_motion(skeletons["cmu31"], frames=5, translations=True)
    path = export(motion, tmp_path / "p.bvh")
    ours = read_bvh(path)
    theirs = _read(path)
    assert ours.names == theirs.skeleton.names
    assert np.abs(ours.positions - positions(theirs)).max() < 1e-9


def test_breadth_first_skeleton_is_written_depth_first(tmp_path):
    """BVH nests joints, so a skeleton whose order is not depth-first has its channels reordered."""
    from motiongen.core import Skeleton

    sk = Skeleton(("hips", "legL", "legR", "footL", "footR"), np.array([-1, 0, 0, 1, 2]),
                  np.array([[0, 1, 0], [0.1, -0.1, 0], [-0.1, -0.1, 0], [0, -0.8, 0], [0, -0.8, 0]], float))
    motion = random_motion(sk, frames=6, seed=1)
    path = export(motion, tmp_path / "bf.bvh")
    back = _read(path)
    assert back.skeleton.names == ("hips", "legL", "footL", "legR", "footR")
    order = [back.skeleton.names.index(n) for n in sk.names]
    assert np.abs(positions(back)[:, order] - positions(motion)).max() < 1e-4
