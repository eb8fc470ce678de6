"""Metrics on cases with known answers."""

import numpy as np
import pytest

from motiongen.eval import metrics as M
from motiongen.mocap import load, resample
from motiongen.mocap.canonical import FEATURE_JOINTS, default_feature_skeleton, feature_positions


def _standing(T=60, n=1):
    rest = default_feature_skeleton().rest_positions()
    rest = rest - [0, rest[:, 1].min(), 0]  # feet on the floor
    return np.broadcast_to(rest, (n, T, 19, 3)).copy()


def test_sliding_foot_gives_skating_ratio_one():
    p = _standing()
    p[:, :, :, 0] += np.arange(60)[None, :, None] * (1.0 / 30)  # whole body slides 1 m/s
    assert M.foot_skating_ratio(p, 30) == 1.0


def test_standing_still_does_not_skate():
    p = _standing()
    assert M.foot_skating_ratio(p, 30) == 0.0
    assert M.foot_penetration_m(p) == 0.0
    assert M.bone_length_std_m(p) == pytest.approx(0.0, abs=1e-12)
    assert M.mean_joint_speed_ms(p, 30) == 0.0


def test_penetration_and_floating():
    p = _standing()
    p[..., 1] -= 0.02
    assert M.foot_penetration_m(p) == pytest.approx(0.02, abs=1e-9)
    q = _standing()
    q[..., 1] += 0.3
    assert M.foot_floating_m(q) == pytest.approx(0.3, abs=1e-9)


def test_fid_identical_sets_is_zero_and_shift_increases_it():
    rng = np.random.default_rng(0)
    a = rng.normal(size=(500, 8))
    assert M.fid(a, a) == pytest.approx(0.0, abs=1e-6)
    b = rng.normal(size=(500, 8))
    small = M.fid(a, b)
    assert M.fid(a, b + 1.0) > small + 7.0  # mean shift of 1 in 8 dims adds ~8
    assert M.kid(a, b + 1.0) > M.kid(a, b)


def test_precision_recall():
    rng = np.random.default_rng(1)
    real = rng.normal(size=(300, 4))
    p, r = M.precision_recall(real, rng.normal(size=(300, 4)))
    assert p > 0.8 and r > 0.8
    p, r = M.precision_recall(real, rng.normal(size=(300, 4)) + 10)
    assert p == 0.0 and r == 0.0
    collapsed = np.zeros((300, 4))  # mode collapse: precise, no recall
    p, r = M.precision_recall(real, collapsed)
    assert p == 1.0 and r < 0.1


def test_diversity_apd_and_memorisation(cmu_dir):
    P = feature_positions(resample(load(cmu_dir / "asfamc/49/49_05.amc"), 30))[None, :12]
    same = np.repeat(P, 4, axis=0)
    assert M.apd_m(same) == pytest.approx(0.0, abs=1e-12)
    vec = M.pose_sequence_vectors(same)
    assert np.allclose(M.nearest_distances(vec[:1], vec[1:]), 0.0, atol=1e-6)  # a copy is at distance 0
    shifted = same.copy()
    shifted[1:, :, 13:16, 1] += 0.2  # raise the left arm of three clips
    assert M.apd_m(shifted) > 0.01
    hand = M.kinetic_geometric_features(shifted, 30)
    assert hand.shape == (4, 2 * 19 + 6) and np.all(np.isfinite(hand))


def test_acceleration_jerk_and_toe_contact():
    p = _standing(T=30)
    assert M.mean_joint_acceleration(p, 30) == 0.0 and M.mean_joint_jerk(p, 30) == 0.0
    q = p.copy()
    q[:, :, :, 1] += 0.5 * 9.81 * (np.arange(30) / 30.0)[None, :, None] ** 2  # uniform 9.81 m/s^2 upward
    assert M.mean_joint_acceleration(q, 30) == pytest.approx(9.81, rel=1e-9)
    assert M.mean_joint_jerk(q, 30) == pytest.approx(0.0, abs=1e-6)
    assert M.toe_contact_share(p) == 1.0  # rest toes sit below 5 cm
    q = p.copy()
    q[:, 15:, :, 1] += 0.2
    assert M.toe_contact_share(q) == 0.5


def test_longest_verbatim_run_finds_copies_and_stalls():
    rng = np.random.default_rng(0)
    ref = rng.standard_normal((200, 55)) * 0.3         # two "trials" of 100 frames
    trial = np.repeat([0, 1], 100)
    frame = np.concatenate([np.arange(100), np.arange(100)])
    clip = np.concatenate([ref[10:40], ref[120:130], rng.standard_normal((20, 55)) * 5.0])[None]  # 30 + 10 copied, 20 new
    assert M.longest_verbatim_runs(clip, ref, trial, frame)[0] == 30
    stalled = np.repeat(ref[50:60], 2, axis=0)[None]   # a copy played at half speed is still a copy
    assert M.longest_verbatim_runs(stalled, ref, trial, frame)[0] == 20
    assert M.longest_verbatim_runs(rng.standard_normal((1, 20, 55)) * 5.0, ref, trial, frame)[0] == 0
