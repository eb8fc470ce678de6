"""The 58-D frame: layout, exact inverse, heading invariance."""

import numpy as np
import pytest

from motiongen.mocap import load, resample
from motiongen.mocap.canonical import FEATURE_JOINTS, feature_positions, mirror_feature_positions
from motiongen.represent import SEED_LAYOUT, Normalizer, cut_windows, decode, encode, initial_root, window_starts


def _rot_y(p, angle):
    c, s = np.cos(angle), np.sin(angle)
    m = np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    return p @ m.T


@pytest.fixture
def real_positions(cmu_dir):
    return feature_positions(resample(load(cmu_dir / "asfamc/49/49_05.amc"), 30))


def test_layout_is_58_named_blocks():
    assert SEED_LAYOUT.width == 58
    assert SEED_LAYOUT.names() == ["local_positions", "root_yaw_rate", "root_velocity_xz"]
    assert SEED_LAYOUT.slice("root_velocity_xz") == slice(56, 58)
    assert len(FEATURE_JOINTS) == 19


def test_decode_inverts_encode_on_real_data(real_positions):
    P = real_positions
    F = encode(P, 30)
    assert F.shape == (P.shape[0], 58)
    np.testing.assert_allclose(decode(F, 30, origin=initial_root(P)), P, atol=1e-9)


def test_features_do_not_depend_on_heading_or_place(real_positions):
    F0 = encode(real_positions, 30)
    for angle in np.deg2rad([30, 90, 180, 270]):
        moved = _rot_y(real_positions, angle) + np.array([3.0, 0.0, -2.0])
        np.testing.assert_allclose(encode(moved, 30), F0, atol=1e-9)


def test_heading_frame_is_right_handed():
    # A T-pose facing +Z: left joints at +x. Its local frame equals the world.
    from motiongen.mocap.canonical import default_feature_skeleton

    rest = default_feature_skeleton().rest_positions()
    P = np.stack([rest, rest + [0, 0, 0.1]])  # walking forward 0.1 m in one frame
    F = encode(P, 30)
    vel = F[0, SEED_LAYOUT.slice("root_velocity_xz")]
    np.testing.assert_allclose(vel, [0.0, 3.0], atol=0.02)  # forward (+z) at 3 m/s (the mean rest pose is not exactly symmetric)
    local = np.zeros(57)
    local[[k for k in range(57) if k not in (0, 2)]] = F[0, SEED_LAYOUT.slice("local_positions")]
    left_arm = local.reshape(19, 3)[FEATURE_JOINTS.index("LeftArm")]
    assert left_arm[0] > 0.1  # the character's left is +x


def test_batched_decode(real_positions):
    F = encode(real_positions, 30)
    batch = decode(np.stack([F, F]), 30)
    np.testing.assert_allclose(batch[0], batch[1])
    np.testing.assert_allclose(batch[0, 0, 0, [0, 2]], [0, 0], atol=1e-12)


def test_mirror_is_an_involution(real_positions):
    np.testing.assert_allclose(mirror_feature_positions(mirror_feature_positions(real_positions)), real_positions)


def test_normalizer_and_windows():
    x = np.random.default_rng(0).normal(3.0, 2.0, size=(500, 58))
    x[:, 5] = 1.0  # constant column stays finite
    n = Normalizer.fit(x)
    z = n.normalize(x)
    np.testing.assert_allclose(z[:, :5].mean(0), 0, atol=1e-9)
    np.testing.assert_allclose(n.denormalize(z), x)
    assert np.all(np.isfinite(z))
    np.testing.assert_array_equal(window_starts(300, 120, 60), [0, 60, 120, 180])
    assert cut_windows(x, 120, 60).shape == (7, 120, 58)
    assert cut_windows(x[:100], 120, 60).shape == (0, 120, 58)


@pytest.mark.slow
def test_decode_inverts_encode_on_every_shared_trial(shared_zip):
    from motiongen.mocap.sources import Source, find_trials, load_trial, read_index

    src = Source(shared_zip)
    trials = find_trials(src, read_index(shared_zip.parent / "subset.tsv"))
    worst = 0.0
    cache = {}
    for t in trials:
        P = feature_positions(resample(load_trial(src, t, asf_cache=cache), 30))
        worst = max(worst, float(np.abs(decode(encode(P, 30), 30, origin=initial_root(P)) - P).max()))
    print(f"max |decode(encode(P)) - P| over {len(trials)} trials: {worst:.3g} m")
    assert worst < 1e-4
