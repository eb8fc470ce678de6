import numpy as np
import pytest

from motiongen.core import Motion, PositionBatch, Skeleton, positions, rotations as R
from motiongen.core.kinematics import forward
from motiongen.errors import ValidationError


def chain(n=3):
    return Skeleton(tuple(f"j{i}" for i in range(n)), np.arange(-1, n - 1), np.tile([0.0, 1.0, 0.0], (n, 1)))


def test_skeleton_validates():
    with pytest.raises(ValidationError, match="unique"):
        Skeleton(("a", "a"), [-1, 0], np.zeros((2, 3)))
    with pytest.raises(ValidationError, match="parents must come before"):
        Skeleton(("a", "b", "c"), [-1, 2, 0], np.zeros((3, 3)))
    with pytest.raises(ValidationError, match="parent -1"):
        Skeleton(("a",), [0], np.zeros((1, 3)))
    with pytest.raises(ValidationError, match="finite"):
        Skeleton(("a", "b"), [-1, 0], [[0, 0, 0], [np.nan, 0, 0]])
    s = chain()
    with pytest.raises(ValueError):
        s.offsets[0, 0] = 1.0  # frozen arrays


def test_motion_validates():
    s = chain()
    with pytest.raises(ValidationError, match="unit"):
        Motion(s, 30, np.ones((2, 3, 4)), np.zeros((2, 3)))
    with pytest.raises(ValidationError, match="NaN"):
        Motion(s, 30, np.full((2, 3, 4), np.nan), np.zeros((2, 3)))
    with pytest.raises(ValidationError, match="fps"):
        Motion(s, 0, R.identity((2, 3)), np.zeros((2, 3)))
    with pytest.raises(ValidationError, match="at least one frame"):
        Motion(s, 30, R.identity((0, 3)), np.zeros((0, 3)))
    with pytest.raises(ValidationError, match="shape"):
        PositionBatch(np.zeros((1, 2, 4, 3)), s, 30, [0])


def test_fk_rotating_root_bends_chain():
    s = chain()
    rot = R.identity((1, 3))
    rot[0, 0] = R.from_axis_angle([0, 0, 1.0], np.pi / 2)  # +Y rotates to -X
    m = Motion(s, 30, rot, np.zeros((1, 3)))
    np.testing.assert_allclose(positions(m)[0], [[0, 0, 0], [-1, 0, 0], [-2, 0, 0]], atol=1e-12)
    assert m.duration == pytest.approx(1 / 30)


def test_fk_single_and_batched_agree():
    rng = np.random.default_rng(0)
    s = chain(5)
    rot = R.random((4, 6, 5), rng)
    tr = np.broadcast_to(s.offsets, (4, 6, 5, 3))
    g_rot, g_pos = forward(s.parents, rot, tr)
    for i in range(4):
        for t in range(6):
            r1, p1 = forward(s.parents, rot[i, t], s.offsets)
            np.testing.assert_allclose(g_pos[i, t], p1, atol=1e-12)
            np.testing.assert_allclose(g_rot[i, t], r1, atol=1e-12)


def test_core_imports_without_torch():
    import subprocess
    import sys
    code = "import sys, motiongen.core, motiongen.mocap, motiongen.exporters; assert 'torch' not in sys.modules, 'torch imported'; assert 'pxr' not in sys.modules"
    subprocess.run([sys.executable, "-c", code], check=True)
