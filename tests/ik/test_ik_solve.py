"""Closed-form IK: consistency, real CMU excerpts, heading, continuity, noise, degenerate input."""

from __future__ import annotations

import numpy as np
import pytest

from tests.ik.ik_helpers import (EXCERPTS, LEAVES, bend_angles, excerpt, features, global_angles, random_motion, rot_y,
                        subject_skeleton)
from motiongen.core import rotations as R
from motiongen.core.kinematics import positions
from motiongen.errors import IKError
from motiongen.ik import IKConfig, IKResult, solve
from motiongen.ik.reference import export_motion
from motiongen.ik.limbs import JOINT as _J
from motiongen.mocap.canonical import EXPORT_JOINTS, FEATURE_JOINTS, default_export_skeleton, feature_positions

MM = 1e-3


@pytest.fixture(scope="module")
def skel():
    return subject_skeleton("02")


# ---------------------------------------------------------------------------------------- consistency


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_random_poses_reproduce_positions(skel, seed):
    """Every DOF random (in-between joints, twists, leaves, straight limbs): FK(solve(FK(q))) = FK(q)."""
    rng = np.random.default_rng(seed)
    m = random_motion(skel, 240, rng, min_bend=0.0)
    res = solve(features(m), skel, m.fps)
    assert isinstance(res, IKResult)
    assert res.position_error_m.shape == (240, 19) and res.bone_length_error_m.shape == (19,)
    assert res.position_error_m.max() < 0.1 * MM
    assert np.allclose(positions(res.motion)[:, [_J[n] for n in FEATURE_JOINTS]], features(m), atol=0.1 * MM)
    # the result is what exporters need: the given skeleton, fps and root = Hips target
    assert res.motion.skeleton is skel and res.motion.fps == m.fps
    assert np.allclose(res.motion.root_positions, features(m)[:, 0])


@pytest.mark.parametrize("skeleton_name", ["subject", "mean"])
def test_random_poses_recover_observable_rotations(skel, skeleton_name):
    """With unobservable DOFs at the minimal choice, all rotations come back exactly (1e-6 rad)."""
    sk = skel if skeleton_name == "subject" else default_export_skeleton()
    m = random_motion(sk, 300, np.random.default_rng(5), canonical=True, min_bend=np.radians(20))
    res = solve(features(m), sk, m.fps)
    glob = global_angles(m, res.motion)
    for name in ("Hips", "Spine1", "LeftUpLeg", "RightUpLeg", "LeftLeg", "RightLeg", "LeftArm", "RightArm",
                 "LeftForeArm", "RightForeArm", "LeftFoot", "RightFoot", "Neck1", "Neck", "LeftShoulder", "RightShoulder"):
        assert glob[:, _J[name]].max() < 1e-6, name
    local = R.angle_between(m.rotations, res.motion.rotations)
    for name in ("LeftLeg", "RightLeg", "LeftForeArm", "RightForeArm", "Neck", "LeftShoulder", "RightShoulder", *LEAVES):
        assert local[:, _J[name]].max() < 1e-6, name
    # the back's twist split is a choice; its bends (bone directions) are observable
    assert res.position_error_m.max() < 1e-3 * MM


def test_hinges_are_one_axis(skel):
    """Knees and elbows come out as rotations about their fixed rest hinge axis."""
    m = random_motion(skel, 200, np.random.default_rng(3))
    res = solve(features(m), skel, m.fps)
    for lower in ("LeftLeg", "RightLeg", "LeftForeArm", "RightForeArm"):
        axis, angle = R.to_axis_angle(res.motion.rotations[:, _J[lower]])
        bent = angle > 1e-3
        ref = axis[bent][np.argmax(angle[bent])]
        assert np.all(np.abs(axis[bent] @ ref) > 1 - 1e-9), lower


# ---------------------------------------------------------------------------------------- real CMU


@pytest.mark.parametrize("subject,trial", EXCERPTS)
@pytest.mark.parametrize("fps", [None, 30.0])
def test_real_excerpts_subject_skeleton(subject, trial, fps):
    """Real CMU targets on the subject's own export skeleton: < 1 mm; observable rotations as in the AMC."""
    m = excerpt(subject, trial, fps)
    truth = export_motion(m)
    res = solve(feature_positions(m), truth.skeleton, m.fps)
    assert res.position_error_m.max() < 1 * MM
    glob = global_angles(truth, res.motion)
    assert glob[:, 0].max() < 1e-6  # pelvis: two rigid hip vectors fix it
    for upper, lower in (("LeftUpLeg", "LeftLeg"), ("RightUpLeg", "RightLeg"), ("LeftArm", "LeftForeArm"),
                         ("RightArm", "RightForeArm")):
        bent = bend_angles(truth, lower) > np.radians(15)
        assert glob[bent, _J[upper]].max(initial=0) < 1e-5, upper  # twist fixed by the bend plane
        assert glob[:, _J[lower]][bent].max(initial=0) < 1e-5, lower
        assert R.angle_between(truth.rotations[:, _J[lower]], res.motion.rotations[:, _J[lower]]).max() < 1e-5


def test_mean_skeleton_on_real_targets_reports_residuals():
    """The mean skeleton cannot meet a subject's bone lengths: errors are centimetres, reported, finite."""
    m = excerpt("49", "49_05", 30.0)
    res = solve(feature_positions(m), default_export_skeleton(), m.fps)
    assert np.isfinite(res.position_error_m).all()
    assert 1 * MM < res.stats["mean_position_error_m"] < 50 * MM
    assert res.bone_length_error_m.max() > 1 * MM
    assert res.stats["max_position_error_m"] == pytest.approx(res.position_error_m.max())




def _shoulders_wider(P: np.ndarray, spread_m: float, noise_m: float, rng) -> np.ndarray:
    """Feature targets (T, 19, 3) with both arms moved ``spread_m`` outwards along the shoulder line and
    Gaussian noise of ``noise_m`` added: a thorax the rigid clavicles cannot meet, as a real take's on the
    mean skeleton (real CMU windows: the arm targets up to 2-3 cm wider apart than the mean skeleton's)."""
    across = P[:, 13] - P[:, 16]                                     # RightArm -> LeftArm
    across = across / np.linalg.norm(across, axis=-1, keepdims=True)
    Q = P.copy()
    Q[:, 13:16] += spread_m * across[:, None]                       # LeftArm, LeftForeArm, LeftHand
    Q[:, 16:19] -= spread_m * across[:, None]                       # RightArm, RightForeArm, RightHand
    return Q + rng.normal(0.0, noise_m, Q.shape)


@pytest.mark.parametrize("seed", [0, 1])
def test_thorax_fit_adds_no_jitter_where_the_clavicles_cannot_meet_the_arms(seed):
    """Shoulders 2 cm wider than the skeleton's and 2 mm of noise: the solved Neck1, Head and arms accelerate as
    their targets do (within 5 %). The thorax fit's plain Gauss-Newton steps overshot there, 20-50 degrees a step a
    different way each frame: Neck1 2.1-2.5x, Head 1.8-2.3x its targets' acceleration (the eval's "Real, as
    exported" row: kinetic FID 2.2x the real floor, jitter 1.18)."""
    skel = default_export_skeleton()
    rng = np.random.default_rng(seed)
    Q = _shoulders_wider(features(random_motion(skel, 120, rng)), 0.02, 0.002, rng)
    X = features(solve(Q, skel, 30.0, IKConfig()).motion)

    def accel(P):   # (19,) mean |second difference| per joint, m per frame^2
        return np.linalg.norm(np.diff(P, n=2, axis=0), axis=-1).mean(axis=0)

    upper = [FEATURE_JOINTS.index(n) for n in ("Neck1", "Head", "LeftArm", "RightArm")]
    assert (accel(X)[upper] / accel(Q)[upper]).max() < 1.05


def test_thorax_steps_never_raise_a_frames_cost():
    """The thorax fit (Levenberg-Marquardt) ends no worse than it starts on every frame, and meets consistent
    targets exactly: per frame, the in-between bones' length residuals plus the prior."""
    from motiongen.ik import _geometry as g
    from motiongen.ik.solver import _thorax

    rng = np.random.default_rng(3)
    T = 200
    X_s1 = rng.normal(0.0, 0.01, (3, T))
    offsets = [np.array([0.0, 0.05, 0.0])] * 3                       # one thorax point, as the export skeleton's
    lengths = [0.14, 0.17, 0.17]                                       # Neck1, LeftArm, RightArm from it (m)
    truth = g.axis_angle(g.unit(rng.normal(size=(3, T)))[0], rng.uniform(0.0, 0.6, T))
    y = g.matvec(truth, offsets[0])
    dirs = [np.array([0.0, 1.0, 0.0]), np.array([1.0, 0.0, 0.0]), np.array([-1.0, 0.0, 0.0])]
    consistent = [X_s1 + y + r * g.matvec(truth, d[:, None] * np.ones((1, T))) for r, d in zip(lengths, dirs)]
    start = g.eye(T)

    def cost(G, targets):
        return sum((g.norm(X_s1 + g.matvec(G, o) - c) - r) ** 2 for o, c, r in zip(offsets, targets, lengths))

    for targets in (consistent, [c + rng.normal(0.0, 0.03, c.shape) for c in consistent]):
        G = _thorax(start, X_s1, offsets, targets, lengths, 6, 1e-9)
        assert np.all(cost(G, targets) <= cost(start, targets) + 1e-15)
    G = _thorax(start, X_s1, offsets, consistent, lengths, 30, 1e-12)
    assert np.sqrt(cost(G, consistent)).max() < 1e-4
# ---------------------------------------------------------------------------------------- heading


def test_heading_invariance(skel):
    """The same (noisy) clip turned about Y by 0..330 deg: same errors (1%), same local rotations."""
    m = excerpt("02", "02_03", 30.0)
    rng = np.random.default_rng(0)
    P = feature_positions(m) + rng.normal(scale=0.005, size=(m.num_frames, 19, 3))
    sk = export_motion(m).skeleton
    base = solve(P, sk, m.fps)
    for deg in range(30, 360, 30):
        res = solve(P @ rot_y(deg).T, sk, m.fps)
        np.testing.assert_allclose(res.position_error_m, base.position_error_m, rtol=0.01, atol=1e-9)
        np.testing.assert_allclose(res.bone_length_error_m, base.bone_length_error_m, rtol=0.01, atol=1e-9)
        assert R.angle_between(res.motion.rotations[:, 1:], base.motion.rotations[:, 1:]).max() < 1e-6, deg
        turned = R.multiply(R.from_axis_angle(np.array([0.0, 1.0, 0.0]), np.radians(deg)), base.motion.rotations[:, 0])
        assert R.angle_between(res.motion.rotations[:, 0], turned).max() < 1e-6


# ---------------------------------------------------------------------------------------- continuity


@pytest.mark.parametrize("subject,trial", EXCERPTS)
def test_continuity_on_real_data(subject, trial):
    m = excerpt(subject, trial, 30.0)
    truth = export_motion(m)
    q = solve(feature_positions(m), truth.skeleton, m.fps).motion.rotations
    assert np.all(np.sum(q[1:] * q[:-1], axis=-1) >= 0)  # sign-continuous
    ours = R.angle_between(q[1:], q[:-1]).max(axis=0)
    gt = R.angle_between(truth.rotations[1:], truth.rotations[:-1]).max(axis=0)
    assert np.all(ours <= gt + np.radians(5)), [EXPORT_JOINTS[j] for j in np.nonzero(ours > gt + np.radians(5))[0]]


def test_no_twist_flip_through_straight_limbs(skel):
    """Knees and elbows that straighten and bend again (even slightly past straight) keep the thigh's and
    upper arm's twist continuous: no 180-degree flips on the straight frames."""
    T = 120
    rng = np.random.default_rng(11)
    m = random_motion(skel, T, rng, canonical=True)
    rot = np.array(m.rotations)
    from motiongen.ik.limbs import _rest_hinge
    from motiongen.ik.solver import IKConfig as C

    bend = np.radians(40) * np.cos(2 * np.pi * np.arange(T) / 60.0)  # through 0 into -40 deg and back
    bend = np.maximum(bend, np.radians(-3))  # slight hyperextension at most
    for lower, end, flex in (("LeftLeg", "LeftFoot", C().knee_flexion), ("RightForeArm", "RightHand", C().elbow_flexion)):
        _, _, h, _ = _rest_hinge(skel.offsets[_J[lower]], skel.offsets[_J[end]], flex)
        rot[:, _J[lower]] = R.from_axis_angle(h, bend)
    m = m.replace(rotations=R.make_continuous(rot, axis=0))
    for noise in (0.0, 0.005):
        P = features(m) + np.random.default_rng(1).normal(scale=noise, size=(T, 19, 3))
        res = solve(P, skel, m.fps)
        g_rot = __import__("motiongen.core.kinematics", fromlist=["x"]).global_transforms(res.motion)[0]
        for upper in ("LeftUpLeg", "RightArm"):
            step = R.angle_between(g_rot[1:, _J[upper]], g_rot[:-1, _J[upper]])
            # exact targets: smooth; 5 mm noise on a 3-degree hyperextension: jitter, never a flip
            limit = 30 if noise == 0.0 else 60
            assert step.max() < np.radians(limit), (upper, noise, np.degrees(step.max()))
        if noise == 0.0:
            assert res.position_error_m.max() < 0.1 * MM


# ---------------------------------------------------------------------------------------- noise


@pytest.mark.parametrize("seed", [0, 1])
def test_noisy_input_valid_and_reported(skel, seed):
    """1 cm Gaussian noise and +-5% bone lengths: unit finite rotations, residuals reported, never NaN."""
    rng = np.random.default_rng(seed)
    m = random_motion(skel, 200, rng)
    perturbed = skel.with_offsets(skel.offsets * rng.uniform(0.95, 1.05, size=(23, 1)))
    P = features(m.replace(skeleton=perturbed)) + rng.normal(scale=0.01, size=(200, 19, 3))
    res = solve(P, skel, m.fps)
    q = res.motion.rotations
    assert np.isfinite(q).all() and np.allclose(np.linalg.norm(q, axis=-1), 1.0)
    assert np.all(np.sum(q[1:] * q[:-1], axis=-1) >= 0)
    assert np.isfinite(res.position_error_m).all() and np.isfinite(res.bone_length_error_m).all()
    assert 1 * MM < res.stats["mean_position_error_m"] < 30 * MM
    assert res.bone_length_error_m[1:].min() > 0
    assert 0.005 < res.stats["noise_m"] < 0.05


# ---------------------------------------------------------------------------------------- degenerate


def test_nan_targets_raise_naming_frames_and_joints(skel):
    P = features(random_motion(skel, 20, np.random.default_rng(0)))
    P[7, FEATURE_JOINTS.index("LeftHand")] = np.nan
    P[12, FEATURE_JOINTS.index("Head"), 1] = np.inf
    with pytest.raises(IKError, match=r"frames 7, 12.*LeftHand"):
        solve(P, skel, 30)
    res = solve(P, skel, 30, IKConfig(nan_policy="interpolate"))
    assert np.isfinite(res.motion.rotations).all()
    P[:, 0] = np.nan
    with pytest.raises(IKError, match="Hips"):
        solve(P, skel, 30, IKConfig(nan_policy="interpolate"))


def test_coincident_joints_fall_back_without_nan(skel):
    m = random_motion(skel, 30, np.random.default_rng(2))
    P = features(m)
    f = {n: i for i, n in enumerate(FEATURE_JOINTS)}
    P[5, f["LeftLeg"]] = P[5, f["LeftFoot"]]  # knee = ankle
    P[6, f["Head"]] = P[6, f["Neck1"]]  # head = neck
    P[8] = P[8, 0]  # every joint at the hips
    res = solve(P, skel, 30)
    q = res.motion.rotations
    assert np.isfinite(q).all() and np.isfinite(res.position_error_m).all()
    assert res.stats["coincident_frames"]["Neck1"] >= 1 and res.stats["coincident_frames"]["Hips"] == 1
    # a joint without direction keeps the previous frame's rotation
    assert np.allclose(q[6, _J["Neck1"]], q[5, _J["Neck1"]], atol=1e-12)
    zero = solve(np.zeros((4, 19, 3)), skel, 30)  # nothing usable at all: identity/rest, no NaN
    assert np.isfinite(zero.motion.rotations).all()


def test_tiny_clips_and_bad_arguments(skel):
    P = features(random_motion(skel, 3, np.random.default_rng(4)))
    for T in (1, 2, 3):
        assert solve(P[:T], skel, 30).position_error_m.max() < 0.1 * MM
    with pytest.raises(IKError, match=r"\(T, 19, 3\)"):
        solve(P[:, :18], skel, 30)
    with pytest.raises(IKError, match="export skeleton"):
        solve(P, skel.subset(list(range(19))), 30)
    with pytest.raises(IKError, match="fps"):
        solve(P, skel, 0)
    with pytest.raises(IKError, match="zero-length"):
        offs = np.array(skel.offsets)
        offs[_J["LeftForeArm"]] = 0
        solve(P, skel.with_offsets(offs), 30)


def test_solve_has_a_contract_docstring():
    doc = solve.__doc__
    for word in ("Preconditions", "cannot be recovered", "Degenerate", "twist", "NaN"):
        assert word in doc


def test_pelvis_fit_with_spine_direction(skel):
    """hips_spine_weight > 0 adds the Hips->Spine direction to the pelvis fit (SVD path): still valid, and
    on noisy targets the pelvis turns less from frame to frame."""
    rng = np.random.default_rng(8)
    m = random_motion(skel, 120, rng)
    P = features(m) + rng.normal(scale=0.01, size=(120, 19, 3))
    plain = solve(P, skel, m.fps)
    spine = solve(P, skel, m.fps, IKConfig(hips_spine_weight=1.0))
    assert np.isfinite(spine.motion.rotations).all()
    assert spine.stats["mean_position_error_m"] < 2 * plain.stats["mean_position_error_m"]
    jitter = lambda q: R.angle_between(q[1:, 0], q[:-1, 0]).mean()  # noqa: E731
    assert jitter(spine.motion.rotations) < jitter(plain.motion.rotations)


def test_noise_estimate_and_bone_length_error(skel):
    from motiongen.ik import bone_length_error, estimate_noise

    m = random_motion(skel, 50, np.random.default_rng(9))
    P = features(m)
    assert estimate_noise(P, skel) < 1e-9
    assert 0.003 < estimate_noise(P + np.random.default_rng(0).normal(scale=0.005, size=P.shape), skel) < 0.01
    X = positions(m)
    assert np.allclose(bone_length_error(P, X, skel), 0.0, atol=1e-9)
    longer = skel.with_offsets(skel.offsets * 1.1)
    ble = bone_length_error(features(m.replace(skeleton=longer)), positions(m.replace(skeleton=longer)), skel)
    assert ble[FEATURE_JOINTS.index("LeftLeg")] == pytest.approx(0.1 * np.linalg.norm(skel.offsets[_J["LeftLeg"]]), rel=1e-6)
