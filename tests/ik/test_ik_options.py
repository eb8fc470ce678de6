"""IK options and tools: refinement, foot contacts and cleanup, the DLS baseline, the `motiongen ik` command."""

from __future__ import annotations

import json

import numpy as np
import pytest
from click.testing import CliRunner

from tests.ik.ik_helpers import DATA, excerpt, features, random_motion, subject_skeleton
from motiongen.core import rotations as R
from motiongen.core.kinematics import positions
from motiongen.core.motion import Motion
from motiongen.errors import IKError
from motiongen.ik import IKConfig, solve
from motiongen.ik.feet import FOOT_JOINTS, detect_contacts, foot_skating, pinned_targets
from benchmarks.baselines.jacobian import solve_dls
from motiongen.ik.reference import export_motion
from motiongen.ik.limbs import JOINT as _J
from motiongen.mocap.canonical import EXPORT_JOINTS, default_export_skeleton, feature_positions

MM = 1e-3


# ---------------------------------------------------------------------------------------- refinement


def test_refine_smooths_noisy_targets_and_keeps_exact_ones():
    m = excerpt("02", "02_03", 30.0)
    truth = export_motion(m)
    clean = feature_positions(m)
    noisy = clean + np.random.default_rng(0).normal(scale=0.01, size=clean.shape)
    cfg = IKConfig(refine=True, refine_iterations=25, refine_device="cpu")
    base = solve(noisy, truth.skeleton, m.fps)
    ref = solve(noisy, truth.skeleton, m.fps, cfg)
    q0, q1 = base.motion.rotations, ref.motion.rotations
    assert np.isfinite(q1).all() and np.allclose(np.linalg.norm(q1, axis=-1), 1.0)
    assert np.all(np.sum(q1[1:] * q1[:-1], axis=-1) >= 0)
    jitter = lambda q: R.angle_between(q[1:], q[:-1]).mean()  # noqa: E731
    assert jitter(q1) < 0.7 * jitter(q0)
    true_err = lambda res: np.linalg.norm(positions(res.motion)[:, [_J[n] for n in  # noqa: E731
                                                                     __import__("motiongen.mocap.canonical", fromlist=["x"]).FEATURE_JOINTS]] - clean, axis=-1).mean()
    assert true_err(ref) < true_err(base)  # closer to the noise-free motion
    assert ref.stats["refine_device"] == "cpu" and ref.stats["refine_smoothness_after"] < ref.stats["refine_smoothness_before"]
    assert np.allclose(ref.motion.root_positions, noisy[:, 0])
    exact = solve(clean, truth.skeleton, m.fps, cfg)
    assert exact.position_error_m.max() < 2 * MM


def test_refine_device_errors():
    skel = subject_skeleton()
    P = features(random_motion(skel, 5, np.random.default_rng(0)))
    with pytest.raises(IKError, match="device"):
        solve(P, skel, 30, IKConfig(refine=True, refine_device="tpu9"))


# ---------------------------------------------------------------------------------------- feet


def test_skating_metric_counts_low_fast_frames():
    T = 31
    p = np.zeros((T, 4, 3))
    p[:, :, 1] = 0.5  # airborne: never skating
    p[:, 0, 1] = 0.02
    p[:, 0, 0] = np.where(np.arange(T) < 16, 0.0, (np.arange(T) - 15) * 0.04)  # 1.2 m/s at 30 fps from frame 15
    assert foot_skating(p, 30.0) == pytest.approx(15 / 30)
    assert foot_skating(p, 30.0, speed_mps=2.0) == 0.0
    assert foot_skating(p[:1], 30.0) == 0.0


def test_contact_detection_hysteresis_and_min_length():
    T = 40
    p = np.zeros((T, 1, 3))
    h = np.full(T, 0.30)
    h[5:20] = 0.04
    h[12] = 0.065  # above the on-threshold 0.06 but below off (0.075): stays in contact
    h[30:32] = 0.03  # two frames: too short
    p[:, 0, 1] = h
    c = detect_contacts(p, 30.0, [0.06], 0.5, hysteresis=1.25, min_frames=3)[:, 0]
    assert c[5:20].all() and not c[:5].any() and not c[20:].any()
    targets, w = pinned_targets(p, c[:, None], 3)
    assert w[5, 0] == 0.0 and w[6, 0] == pytest.approx(1 / 3) and w[10, 0] == 1.0 and w[19, 0] == 0.0
    assert np.allclose(targets[10, 0], p[5:20, 0].mean(axis=0))


def test_clean_feet_reduces_skating_on_noisy_walk():
    m = excerpt("02", "02_03", 30.0)  # run/jog excerpt: contacts on each foot
    truth = export_motion(m)
    P = feature_positions(m) + np.random.default_rng(1).normal(scale=0.01, size=(m.num_frames, 19, 3))
    res = solve(P, truth.skeleton, m.fps, IKConfig(clean_feet=True))
    s = res.stats
    assert s["foot_skating_after"] < s["foot_skating_before"]
    assert set(s["contact_fraction"]) == set(FOOT_JOINTS)
    assert np.isfinite(res.motion.rotations).all()
    # everything above the legs is untouched
    base = solve(P, truth.skeleton, m.fps)
    upper = [_J[n] for n in EXPORT_JOINTS if "Leg" not in n and "Foot" not in n and "Toe" not in n]
    assert np.allclose(res.motion.rotations[:, upper], base.motion.rotations[:, upper])


def test_clean_feet_pins_a_sliding_foot():
    """A standing pose whose whole body drifts 10 cm: the feet slide on the floor; cleanup plants them
    (the legs absorb the drift) and blends back at the contact's ends."""
    skel = subject_skeleton()
    T = 60
    rot = R.identity((T, 23))
    for knee in ("LeftLeg", "RightLeg"):
        rot[:, _J[knee]] = R.from_axis_angle(np.array([1.0, 0.0, 0.0]), np.full(T, 0.35))
    m = Motion(skel, 30.0, rot, np.zeros((T, 3)))
    X = positions(m)
    root = np.zeros((T, 3))
    root[:, 1] = -X[0, [_J["LeftToeBase"], _J["RightToeBase"]], 1].min() + 0.02
    root[:, 0] = np.linspace(0.0, 0.1, T)
    m = m.replace(root_positions=root)
    res = solve(features(m), skel, 30.0, IKConfig(clean_feet=True, contact_max_drift_m=1.0))
    assert min(res.stats["contact_fraction"].values()) > 0.9
    feet = positions(res.motion)[:, [_J[n] for n in FOOT_JOINTS]]
    before = positions(m)[:, [_J[n] for n in FOOT_JOINTS]]
    inner = slice(5, 55)
    assert np.all(np.ptp(before[inner, :, 0], axis=0) > 0.08)
    assert np.all(np.ptp(feet[inner, :, 0], axis=0) < 0.005), np.ptp(feet[inner, :, 0], axis=0)
    # the body still drifts; only the legs changed (and the whole clip was grounded vertically)
    assert np.allclose(res.motion.root_positions, root + [0.0, res.stats["ground_offset_m"], 0.0])


# ---------------------------------------------------------------------------------------- DLS baseline


def test_dls_baseline_converges_to_tolerance():
    skel = subject_skeleton()
    m = random_motion(skel, 6, np.random.default_rng(0), canonical=True, min_bend=0.4)
    motion, stats = solve_dls(features(m), skel, 30.0, tolerance_m=1e-3)
    assert stats["unconverged_frames"] == 0 and stats["max_position_error_m"] < 1e-3
    assert np.allclose(motion.root_positions, features(m)[:, 0])


# ---------------------------------------------------------------------------------------- CLI


def _run(args):
    from motiongen.cli import cli

    return CliRunner().invoke(cli, args, catch_exceptions=False)


def test_ik_command_single_and_batch(tmp_path):
    m = excerpt("49", "49_05", 30.0)
    P = feature_positions(m)
    src = tmp_path / "in.npz"
    np.savez(src, positions=P, fps=30.0)
    out = tmp_path / "out.npz"
    r = _run(["ik", str(src), str(out), "--skeleton", str(DATA / "49" / "49.asf")])
    assert r.exit_code == 0, r.output
    assert "position error max" in r.output and "bone length error" in r.output
    d = np.load(out)
    assert d["rotations"].shape == (m.num_frames, 23, 4) and d["root_positions"].shape == (m.num_frames, 3)
    assert d["position_error_m"].max() < 1 * MM and list(d["joint_names"]) == list(EXPORT_JOINTS)
    skel = json.loads(str(d["skeleton"]))
    assert skel["names"] == list(EXPORT_JOINTS)

    batch = tmp_path / "batch.npz"
    np.savez(batch, positions=np.stack([P, P[::-1]]), fps=30.0)
    r = _run(["ik", str(batch), str(out), "--clean-feet"])  # mean skeleton by default
    assert r.exit_code == 0, r.output
    assert "clip 1:" in r.output and "all 2 clips" in r.output and "foot skating" in r.output
    d = np.load(out)
    assert d["rotations"].shape == (2, m.num_frames, 23, 4) and d["foot_skating_after"].shape == (2,)
    assert np.allclose(d["offsets"], default_export_skeleton().offsets)


def test_ik_command_errors(tmp_path):
    from motiongen.cli import main

    bad = tmp_path / "bad.npz"
    np.savez(bad, joints=np.zeros((3, 19, 3)))
    with pytest.raises(SystemExit) as e:
        main(["ik", str(bad), str(tmp_path / "o.npz")])
    assert e.value.code == 1
    nan = tmp_path / "nan.npz"
    P = np.full((3, 19, 3), np.nan)
    np.savez(nan, positions=P, fps=30.0)
    with pytest.raises(SystemExit) as e:
        main(["ik", str(nan), str(tmp_path / "o.npz")])
    assert e.value.code == 1
    assert not (tmp_path / "o.npz").exists()


# ---------------------------------------------------------------------------------------- given contacts, grounding


def _standing_motion(height_offset: float, T: int = 40) -> tuple[Motion, np.ndarray]:
    skel = default_export_skeleton()
    m = Motion(skel, 30.0, R.identity((T, 23)), np.zeros((T, 3)))
    X = positions(m)
    root = np.zeros((T, 3))
    root[:, 1] = -X[0, :, 1].min() + height_offset  # lowest joint `height_offset` above the floor
    return m.replace(root_positions=root), features(m.replace(root_positions=root))


def test_grounding_puts_planted_feet_at_the_planted_heights():
    cfg = IKConfig(clean_feet=True)
    for lift in (-0.03, 0.0, 0.08):  # sunk 3 cm, on the floor, floating 8 cm
        m, P = _standing_motion(lift)
        contacts = np.ones((P.shape[0], 4), dtype=bool)
        res = solve(P, m.skeleton, 30.0, cfg, contacts=contacts)
        toe = positions(res.motion)[:, [_J["LeftToeBase"], _J["RightToeBase"]], 1]
        ankle = positions(res.motion)[:, [_J["LeftFoot"], _J["RightFoot"]], 1]
        target = np.median(np.concatenate([toe.ravel() - cfg.planted_height_m[1], ankle.ravel() - cfg.planted_height_m[0]]))
        assert abs(target) < 0.01, (lift, target)
        assert res.stats["contacts_given"] and res.stats["ground_offset_m"] != 0.0
        assert res.stats["max_position_error_m"] < 1e-4  # residuals against the shifted targets (0.1 mm)
    m, P = _standing_motion(0.5)
    res = solve(P, m.skeleton, 30.0, cfg, contacts=np.ones((P.shape[0], 4), dtype=bool))
    assert res.stats["ground_offset_m"] == pytest.approx(-cfg.ground_max_shift_m)  # a jump is not pulled down fully
    res = solve(P, m.skeleton, 30.0, IKConfig(clean_feet=True, ground=False), contacts=np.ones((P.shape[0], 4), dtype=bool))
    assert res.stats["ground_offset_m"] == 0.0


def test_given_contacts_replace_the_detection():
    m = excerpt("02", "02_03", 30.0)
    truth = export_motion(m)
    P = feature_positions(m)
    none = np.zeros((P.shape[0], 4), dtype=bool)
    res = solve(P, truth.skeleton, m.fps, IKConfig(clean_feet=True, ground=False, floor_min_m=None), contacts=none)
    assert all(v == 0.0 for v in res.stats["contact_fraction"].values())
    np.testing.assert_allclose(positions(res.motion), positions(solve(P, truth.skeleton, m.fps).motion), atol=1e-9)
    with pytest.raises(ValueError, match="contacts must have shape"):
        solve(P, truth.skeleton, m.fps, IKConfig(clean_feet=True), contacts=none[:5])


def test_floor_lifts_a_foot_that_dips_under_it():
    m, P = _standing_motion(0.0)
    P = P.copy()
    P[10:20, [3, 4], 1] -= 0.06  # the left foot (ankle, toe targets) dips 6 cm into the floor
    cfg = IKConfig(clean_feet=True, ground=False)
    res = solve(P, m.skeleton, 30.0, cfg, contacts=np.zeros((P.shape[0], 4), dtype=bool))
    X = positions(res.motion)
    dip = slice(10, 20)     # 6 cm down: into the floor, lifted in full however far the knee must swing
    assert X[dip, _J["LeftToeBase"], 1].min() >= cfg.floor_min_m[1] - 1e-3
    assert X[dip, _J["LeftFoot"], 1].min() >= cfg.floor_min_m[0] - 1e-3
    assert res.stats["floored_frames"] >= 10
    # the other frames' ankle (3.5 cm, 2.5 under the floor minimum) is lifted as far as a knee move of
    # KNEE_MOVE_M allows (the straight standing leg would swing its knee ~9 cm forward for all of it; issue 23)
    from motiongen.ik.feet import KNEE_MOVE_M

    plain = positions(solve(P, m.skeleton, 30.0, IKConfig(ground=False)).motion)
    rest = np.r_[0:10, 20:len(P)]
    knee = np.linalg.norm(X[rest, _J["LeftLeg"]] - plain[rest, _J["LeftLeg"]], axis=-1)
    assert knee.max() <= KNEE_MOVE_M + 1e-3
    assert np.all(X[rest, _J["LeftFoot"], 1] > plain[rest, _J["LeftFoot"], 1] + 0.003)


def test_the_three_forward_kinematics_agree():
    """core.kinematics (numpy, the reference), the refinement's torch FK (kept separate: per-component
    autograd) and the DLS baseline's matrix FK give the same joint positions."""
    import torch

    from benchmarks.baselines.jacobian import _fk as dls_fk
    from motiongen.ik.refine import _fk as torch_fk

    m = random_motion(default_export_skeleton(), 7, np.random.default_rng(3))
    X = positions(m)
    sk = m.skeleton
    q = torch.tensor(np.array(m.rotations))
    comps = [tuple(q[:, j, c] for c in range(4)) for j in range(sk.num_joints)]
    offsets = [tuple(torch.tensor(float(v), dtype=torch.float64) for v in o) for o in sk.offsets]
    root = tuple(torch.tensor(np.array(m.root_positions[:, c])) for c in range(3))
    Xt = np.stack([np.stack([c.numpy() for c in p], axis=-1) for p in torch_fk(comps, sk.parents, offsets, root)], axis=1)
    np.testing.assert_allclose(Xt, X, atol=1e-9)
    _, Xd = dls_fk(sk.parents, sk.offsets, R.to_matrix(m.rotations), m.root_positions)
    np.testing.assert_allclose(Xd, X, atol=1e-9)
