"""Write every registered format, read it back through the format's own API, compare positions.

Parametrised over every extension of every format in the registry: a new format gets these tests by
registering (and must name a reader in its ``motiongen.registry`` line). The comparison is
every joint's world position at every frame against ``motiongen.core.positions(motion)`` within
1e-4 m, which catches quaternion component order, seconds-vs-frames, un-inverted bind matrices and
row- vs column-major mix-ups.
"""

from __future__ import annotations

import numpy as np
import pytest
from tests.exporters.exporter_fixtures import random_motion

from motiongen.core import positions
from motiongen.exporters import FORMATS, export, format_for_path


EXTENSIONS = [(spec.name, ext) for spec in FORMATS.values() for ext in spec.extensions]
TOL = 1e-4  # meters


def read_back(path, motion):
    """(names, times seconds, positions (T, J, 3)) through the format's own reader."""
    spec = format_for_path(path)
    if spec.name == "bvh":
        try:
            from motiongen.mocap.bvh import read_bvh
        except ImportError:  # the reader is optional for this test: fall back to the tiny parser
            rb = FORMATS["bvh"].read(path)
            return rb.names, rb.times, rb.positions
        m = read_bvh(path, drop_tpose=False)
        return m.skeleton.names, np.arange(m.num_frames) / m.fps, positions(m)
    rb = FORMATS[spec.name].read(path)
    return rb.names, rb.times, rb.positions


def aligned(names, pos, motion):
    """Reorder read-back joints into the motion's order (BVH names have whitespace replaced)."""
    from motiongen.exporters.bvh import gather_names

    written = gather_names(motion.skeleton)
    index = []
    for original, bvh_name in zip(motion.skeleton.names, written):
        index.append(names.index(original) if original in names else names.index(bvh_name))
    return pos[:, index]


def test_every_format_has_a_reader():
    assert all(callable(getattr(__import__(s.reader.split(":")[0], fromlist=["x"]), s.reader.split(":")[1])) for s in FORMATS.values())


@pytest.mark.parametrize("fmt,ext", EXTENSIONS)
def test_readback_hierarchy(tmp_path, skeletons, fmt, ext):
    motion = random_motion(skeletons["export23"], frames=2)
    rb = FORMATS[fmt].read(export(motion, tmp_path / f"h{ext}"))
    assert rb.names == motion.skeleton.names
    np.testing.assert_array_equal(rb.parents, motion.skeleton.parents)


@pytest.mark.parametrize("fmt,ext", EXTENSIONS)
@pytest.mark.parametrize("skeleton_name", ["small", "export23", "cmu31"])
def test_positions_round_trip(tmp_path, skeletons, fmt, ext, skeleton_name):
    motion = random_motion(skeletons[skeleton_name], frames=9, fps=24.0, seed=11)
    path = export(motion, tmp_path / f"clip{ext}")
    assert path.is_file() and format_for_path(path).name == fmt
    names, times, pos = read_back(path, motion)
    assert pos.shape == (motion.num_frames, motion.skeleton.num_joints, 3)
    np.testing.assert_allclose(times, np.arange(motion.num_frames) / motion.fps, atol=1e-6)
    err = np.abs(aligned(names, pos, motion) - positions(motion)).max()
    assert err < TOL, f"{fmt}{ext}: largest joint position error {err:.3g} m"


@pytest.mark.parametrize("fmt,ext", EXTENSIONS)
def test_joint_translations_round_trip(tmp_path, skeletons, fmt, ext):
    motion = random_motion(skeletons["small"], frames=7, seed=5, translations=True)
    path = export(motion, tmp_path / f"moving{ext}", mesh=None)
    names, _, pos = read_back(path, motion)
    assert np.abs(aligned(names, pos, motion) - positions(motion)).max() < TOL


@pytest.mark.parametrize("fmt,ext", EXTENSIONS)
def test_single_frame_and_odd_fps(tmp_path, skeletons, fmt, ext):
    motion = random_motion(skeletons["small"], frames=1, fps=29.97, seed=2)
    path = export(motion, tmp_path / f"one{ext}")
    names, times, pos = read_back(path, motion)
    assert pos.shape[0] == 1 and times[0] == 0.0
    assert np.abs(aligned(names, pos, motion) - positions(motion)).max() < TOL


@pytest.mark.parametrize("fmt,ext", [e for e in EXTENSIONS if FORMATS[e[0]].supports_mesh])
def test_without_mesh(tmp_path, skeletons, fmt, ext):
    motion = random_motion(skeletons["export23"], frames=5, seed=8)
    path = export(motion, tmp_path / f"bare{ext}", mesh=None)
    names, _, pos = read_back(path, motion)
    assert np.abs(aligned(names, pos, motion) - positions(motion)).max() < TOL


def test_real_cmu_bvh_round_trips_through_every_format(tmp_path, cmu_dir):
    import motiongen.mocap as mocap
    motion = mocap.load(cmu_dir / "bvh" / "02" / "02_03.bvh").slice(0, 12)
    ref = positions(motion)
    for fmt, ext in EXTENSIONS:
        path = export(motion, tmp_path / f"02_03{ext}")
        names, _, pos = read_back(path, motion)
        err = np.abs(aligned(names, pos, motion) - ref).max()
        assert err < TOL, f"{ext}: {err:.3g} m"


def test_real_cmu_amc_round_trips_through_every_format(tmp_path, cmu_dir):
    import motiongen.mocap as mocap
    motion = mocap.load(cmu_dir / "asfamc" / "49" / "49_05.amc").slice(0, 12)
    ref = positions(motion)
    for fmt, ext in EXTENSIONS:
        path = export(motion, tmp_path / f"49_05{ext}")
        names, _, pos = read_back(path, motion)
        err = np.abs(aligned(names, pos, motion) - ref).max()
        assert err < TOL, f"{ext}: {err:.3g} m"
