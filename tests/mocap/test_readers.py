"""ASF/AMC and BVH readers on real CMU excerpts, and their errors."""

from pathlib import Path

import numpy as np
import pytest

from motiongen.core import positions, rotations as R
from motiongen.errors import MotionFormatError
from motiongen.mocap import load, read_amc, read_asf, read_bvh
from motiongen.mocap.canonical import ASF_TO_BVH


def test_asf_units_and_skeleton(cmu_dir):
    asf = read_asf(cmu_dir / "asfamc/02/02.asf")
    assert asf.scale == pytest.approx(0.0254 / 0.45)  # CMU: length 0.45 -> 0.056444 m per unit
    assert asf.skeleton.num_joints == 31
    assert asf.skeleton.names[0] == "root"
    femur = asf.bones["lfemur"]
    # ltibia hangs from lfemur's far end: offset = length * direction in meters.
    tib = asf.skeleton.index("ltibia")
    np.testing.assert_allclose(asf.skeleton.offsets[tib], femur.direction * femur.length * asf.scale)
    assert asf.bones["ltibia"].dof == ["rx"]


def test_amc_reads_frames_in_meters(cmu_dir):
    m = load(cmu_dir / "asfamc/02/02_03.amc")
    assert m.num_frames == 60 and m.fps == 120.0
    # Frame 1 root translation of the file (9.28722 16.95 -34.2762) in meters.
    np.testing.assert_allclose(m.root_positions[0], np.array([9.28722, 16.95, -34.2762]) * 0.0254 / 0.45)
    p = positions(m)
    assert 0.8 < p[0, 0, 1] < 1.1  # hips about a meter up
    assert p[:, :, 1].min() > -0.05  # nothing far below the floor


def test_bvh_drops_tpose_and_matches_amc(cmu_dir):
    b = read_bvh(cmu_dir / "bvh/02/02_03.bvh")
    a = load(cmu_dir / "asfamc/02/02_03.amc")
    assert b.meta["dropped_tpose"] is True and b.num_frames == a.num_frames
    assert b.fps == 120.0 and b.meta["scale_m_per_unit"] == pytest.approx(0.056444)
    kept = read_bvh(cmu_dir / "bvh/02/02_03.bvh", drop_tpose=False)
    assert kept.num_frames == 61
    # Local rotations agree to the BVH's 4 printed decimals (degrees) for every joint.
    for i, name in enumerate(a.skeleton.names):
        j = b.skeleton.index(ASF_TO_BVH[name])
        assert np.max(R.angle_between(a.rotations[:, i], b.rotations[:, j])) < 2e-3, name
    # Positions agree exactly up to the thorax; the BVH zeroes the thorax length above it.
    pa, pb = positions(a), positions(b)
    for name in ("root", "lfemur", "ltibia", "lfoot", "ltoes", "rfoot", "upperback", "thorax"):
        i, j = a.skeleton.index(name), b.skeleton.index(ASF_TO_BVH[name])
        assert np.max(np.abs(pa[:, i] - pb[:, j])) < 1e-4, name


def test_bvh_fps_from_caller_wins(cmu_dir):
    b = read_bvh(cmu_dir / "bvh/02/02_03.bvh", fps=60)
    assert b.fps == 60 and b.meta["header_fps"] == 120.0


BVH_GENERIC = """HIERARCHY\r
ROOT\tPelvis
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Yrotation Xrotation Zrotation
  JOINT   Chest {
    OFFSET 0 10 0
    CHANNELS 6 Xposition Yposition Zposition Xrotation Zrotation Yrotation
    End Site
    {
      OFFSET 0 5 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.04
1 2 3 90 0 0    0 10 0 0 0 0
1 2 3 0 0 0     0 12 0 0 0 90
"""


def test_bvh_units_are_read_from_the_figures_size():
    """A BVH does not say its unit: real files of six exporters, each read at its own (Blender meters, MakeHuman
    decimeters, CMU data under other names in CMU's unit, Biovision and Meta's inches, mocap tools' centimeters)."""
    rigs = Path(__file__).resolve().parents[1] / "data" / "rigs"
    expected = {"blender_rigify_basic_zup": 1.0, "makehuman_walk_zup_dm": 0.1, "animdrawings_cmu_jumping_jacks": 0.056444,
                "bvhio_biovision_example": 0.0254, "animdrawings_fair_dab_zup": 0.0254, "animdrawings_rokoko_dance": 0.01,
                "assimp_boxing_toes": 0.01}
    for stem, unit in expected.items():
        m = read_bvh(rigs / f"{stem}.bvh")
        assert m.meta["scale_m_per_unit"] == unit, stem
        height = np.ptp(positions(m)[0], axis=0).max()
        assert 0.7 < height < 2.3, (stem, height)          # a person's size in meters (the first frame's extent)


def test_bvh_generic_orders_positions_and_whitespace(tmp_path):
    p = tmp_path / "generic.bvh"
    p.write_text(BVH_GENERIC)
    m = read_bvh(p, scale=0.01)   # (a two-bone figure has no human size to read a unit from)
    assert m.fps == 25 and m.meta["scale_m_per_unit"] == 0.01
    assert m.num_frames == 2 and m.meta["end_sites"] == {"Chest": [0.0, 0.05, 0.0]}
    pos = positions(m)
    np.testing.assert_allclose(pos[0, 0], [0.01, 0.02, 0.03])
    # Frame 0: pelvis yawed 90 deg about Y; chest translation (0, 10, 0) cm stays vertical.
    np.testing.assert_allclose(pos[0, 1], [0.01, 0.12, 0.03], atol=1e-12)
    # Frame 1: the chest's position channel moves it to 12 cm.
    np.testing.assert_allclose(pos[1, 1], [0.01, 0.14, 0.03], atol=1e-12)
    np.testing.assert_allclose(R.to_matrix(m.rotations[0, 0]) @ [0, 0, 1.0], [1, 0, 0], atol=1e-12)


def _write(tmp_path, name, text):
    p = tmp_path / name
    p.write_text(text)
    return p


@pytest.mark.parametrize(
    "mutate, message",
    [
        (lambda s: s.replace("Frames: 2", "Frames: 5"), "declares 5 frames"),
        (lambda s: s.replace("CHANNELS 6 Xposition Yposition Zposition Yrotation", "CHANNELS 7 Xposition Yposition Zposition Yrotation"), "unknown channel"),
        (lambda s: s.replace("1 2 3 0 0 0 ", "1 2 x 0 0 0 "), "expected a number"),
        (lambda s: s.replace("1 2 3 0 0 0 ", "1 2 nan 0 0 0 "), "finite"),
        (lambda s: s.replace("1 2 3 0 0 0     0 12 0 0 0 90", "1 2 3 0 0 0     0 12 0 0 0"), "channels"),
        (lambda s: s.split("MOTION")[0], "no MOTION"),
        (lambda s: s.replace("JOINT   Chest", "JOINT   Pelvis"), "used twice"),
        (lambda s: s.replace("  }\n}\nMOTION", "  }\nMOTION"), "unclosed"),
        (lambda s: "", "HIERARCHY"),
    ],
)
def test_bvh_errors_name_file_and_line(tmp_path, mutate, message):
    p = _write(tmp_path, "bad.bvh", mutate(BVH_GENERIC))
    with pytest.raises(MotionFormatError, match=message) as info:
        read_bvh(p)
    assert info.value.path == str(p)
    assert info.value.line is not None or "MOTION" in message


def test_amc_errors(cmu_dir, tmp_path):
    asf = read_asf(cmu_dir / "asfamc/02/02.asf")
    text = (cmu_dir / "asfamc/02/02_03.amc").read_text()
    lines = text.splitlines()
    # Truncated mid-frame: the last frame is missing bones.
    p = _write(tmp_path, "trunc.amc", "\n".join(lines[:-5]) + "\n")
    with pytest.raises(MotionFormatError, match="missing bones") as info:
        read_amc(p, asf)
    assert info.value.line is not None
    # Unknown bone.
    p = _write(tmp_path, "unknown.amc", text.replace("lowerback", "lowerbak", 1))
    with pytest.raises(MotionFormatError, match="unknown bone 'lowerbak'") as info:
        read_amc(p, asf)
    assert info.value.line == 6  # header (3 lines), frame number, root, lowerback
    # Wrong value count.
    p = _write(tmp_path, "count.amc", text.replace("ltibia 24.253", "ltibia 24.253 1.0", 1))
    with pytest.raises(MotionFormatError, match="ltibia.*needs 1 values, found 2"):
        read_amc(p, asf)
    # Non-numeric and non-finite values.
    p = _write(tmp_path, "nan.amc", text.replace("ltibia 24.253", "ltibia nan", 1))
    with pytest.raises(MotionFormatError, match="finite"):
        read_amc(p, asf)
    p = _write(tmp_path, "word.amc", text.replace("ltibia 24.253", "ltibia abc", 1))
    with pytest.raises(MotionFormatError, match="expected a number, found 'abc'"):
        read_amc(p, asf)
    # Empty motion.
    p = _write(tmp_path, "empty.amc", ":FULLY-SPECIFIED\n:DEGREES\n")
    with pytest.raises(MotionFormatError, match="no frames"):
        read_amc(p, asf)


def test_amc_without_asf(tmp_path, cmu_dir):
    p = tmp_path / "07_01.amc"
    p.write_text((cmu_dir / "asfamc/02/02_03.amc").read_text())
    with pytest.raises(MotionFormatError, match="no ASF skeleton found"):
        load(p)


def test_asf_errors(tmp_path, cmu_dir):
    text = (cmu_dir / "asfamc/02/02.asf").read_text()
    p = _write(tmp_path, "a.asf", text.replace("lfemur ltibia", "lfemur ltibiaX", 1))
    with pytest.raises(MotionFormatError, match="unknown bone 'ltibiaX'"):
        read_asf(p)
    p = _write(tmp_path, "b.asf", text.replace("length 7.59371", "length seven", 1))
    with pytest.raises(MotionFormatError, match="expected numbers"):
        read_asf(p)
    p = _write(tmp_path, "c.asf", text.split(":hierarchy")[0])
    with pytest.raises(MotionFormatError, match="hierarchy"):
        read_asf(p)
    p = _write(tmp_path, "d.asf", text.replace("name ltibia", "name lfemur", 1))
    with pytest.raises(MotionFormatError, match="used twice"):
        read_asf(p)


def test_unknown_extension(tmp_path):
    p = _write(tmp_path, "x.fbx", "")
    with pytest.raises(MotionFormatError, match="unknown mocap file type"):
        load(p)


def test_binary_garbage(tmp_path):
    p = tmp_path / "g.bvh"
    p.write_bytes(b"\x00\x01\x02" * 100)
    with pytest.raises(MotionFormatError, match="binary"):
        read_bvh(p)


def test_bvh_with_tpose_and_an_all_zero_rest_frame(cmu_dir, tmp_path):
    """Some CMU conversions have the T-pose, then an all-zero rest pose (root at the origin), then the
    motion: both synthetic frames are dropped, so the motion and its 30-fps resampling (time base
    included) equal the file without the rest frame, and match the AMC."""
    from motiongen.mocap import resample
    from motiongen.mocap.canonical import feature_positions

    src = cmu_dir / "bvh" / "02" / "02_03.bvh"
    lines = src.read_bytes().decode().splitlines(keepends=True)
    i = next(k for k, line in enumerate(lines) if line.startswith("Frames:"))
    n_values = len(lines[i + 2].split())
    nl = "\r\n" if lines[i].endswith("\r\n") else "\n"
    lines[i] = f"Frames: {int(lines[i].split()[1]) + 1}{nl}"
    lines.insert(i + 3, " ".join(["0"] * n_values) + nl)   # after the T-pose line
    two = tmp_path / "02_03_two_rest.bvh"
    two.write_bytes("".join(lines).encode())
    a, b = read_bvh(src), read_bvh(two)
    assert b.meta["dropped_lead_frames"] == 2 and a.meta["dropped_lead_frames"] == 1
    np.testing.assert_array_equal(b.rotations, a.rotations)
    np.testing.assert_array_equal(b.root_positions, a.root_positions)
    pa, pb = (feature_positions(resample(m, 30.0)) for m in (a, b))
    np.testing.assert_allclose(pb, pa, atol=1e-12)
    amc = feature_positions(resample(load(cmu_dir / "asfamc" / "02" / "02_03.amc"), 30.0))
    assert np.abs(pb[:, :9] - amc[:, :9]).max() < 1e-3  # hips and legs (the BVH zeroes thorax offsets)
