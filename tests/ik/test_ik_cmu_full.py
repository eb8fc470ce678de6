"""Full-data IK checks over every shared CMU AMC trial at 30 fps (slow; skipped without the archive).

Run with ``pytest -m slow tests/ik``. Figures are printed (``-s``) for the report.
"""

from __future__ import annotations

import numpy as np
import pytest

from tests.ik.ik_helpers import CMU_ZIP
from motiongen.core import rotations as R
from motiongen.core.kinematics import global_transforms
from motiongen.ik import solve
from motiongen.ik.reference import export_motion
from motiongen.ik.limbs import JOINT as _J
from motiongen.mocap.canonical import EXPORT_JOINTS, default_export_skeleton, feature_positions

pytestmark = [
    pytest.mark.slow,
    pytest.mark.skipif(not CMU_ZIP.is_file(), reason=f"shared CMU archive not found at {CMU_ZIP}"),
]

# Largest frame-to-frame change of a local rotation may exceed the AMC ground truth's by at most this
# (the worst case over all trials, 14 deg, is a knee in 05_15 where the AMC itself flips the thigh 178 deg
# in two frames and our thigh stays put instead, the knee's bend sign taking the jump).
F2F_MARGIN_DEG = 15.0
LIMBS = (("LeftUpLeg", "LeftLeg"), ("RightUpLeg", "RightLeg"), ("LeftArm", "LeftForeArm"), ("RightArm", "RightForeArm"))


@pytest.fixture(scope="module")
def trials():
    from motiongen.mocap.resample import resample
    from motiongen.mocap.sources import Source, find_trials, load_trial, read_index

    src = Source(CMU_ZIP)
    index_path = CMU_ZIP.parent / "subset.tsv"
    index = read_index(index_path) if index_path.is_file() else None
    cache: dict = {}
    out = []
    for t in find_trials(src, index):
        if t.amc is None:
            continue
        m = resample(load_trial(src, t, asf_cache=cache), 30.0)
        out.append((t.trial_id, m, export_motion(m)))
    src.close()
    assert len(out) > 100
    return out


def test_every_trial_own_skeleton(trials):
    worst = 0.0
    frames = 0
    obs_err = {n: [] for n in ("Hips", "LeftUpLeg", "RightUpLeg", "LeftLeg", "RightLeg", "LeftArm", "RightArm",
                               "LeftForeArm", "RightForeArm")}
    unobs = {n: [] for n in ("LowerBack", "Spine", "Spine1", "Neck", "Neck1", "LeftShoulder", "RightShoulder",
                             "LeftFoot", "RightFoot")}
    excess = np.zeros(len(EXPORT_JOINTS))
    flips = 0
    for tid, m, truth in trials:
        res = solve(feature_positions(m), truth.skeleton, m.fps)
        worst = max(worst, float(res.position_error_m.max()))
        assert res.position_error_m.max() < 1e-3, tid
        frames += m.num_frames
        ga = R.angle_between(global_transforms(truth)[0], global_transforms(res.motion)[0])
        obs_err["Hips"].append(ga[:, 0])
        for upper, lower in LIMBS:
            bend = R.to_axis_angle(truth.rotations[:, _J[lower]])[1]
            bent = bend > np.radians(15)
            obs_err[upper].append(ga[bent, _J[upper]])
            obs_err[lower].append(ga[bent, _J[lower]])
            # straight-limb frames: no 180-degree twist flips of the upper bone (beyond the AMC's own)
            straight = ~bent[1:] | ~bent[:-1]
            g = global_transforms(res.motion)[0][:, _J[upper]]
            g_true = global_transforms(truth)[0][:, _J[upper]]
            step = R.angle_between(g[1:], g[:-1])
            step_true = R.angle_between(g_true[1:], g_true[:-1])  # a few real motions turn > 90 deg a frame
            flips += int(np.sum(straight & (step > np.radians(90)) & (step > step_true + np.radians(45))))
        for n in unobs:
            unobs[n].append(ga[:, _J[n]])
        q = res.motion.rotations
        assert np.all(np.sum(q[1:] * q[:-1], axis=-1) >= 0), tid
        ours = R.angle_between(q[1:], q[:-1]).max(axis=0)
        gt = R.angle_between(truth.rotations[1:], truth.rotations[:-1]).max(axis=0)
        excess = np.maximum(excess, ours - gt)
    print(f"\n{len(trials)} trials, {frames} frames at 30 fps; max position error {worst * 1e3:.3g} mm")
    for n, v in obs_err.items():
        v = np.degrees(np.concatenate(v))
        print(f"  observable {n:13s} mean {v.mean():.2e} deg  max {v.max():.2e} deg")
        assert v.max() < 0.1, n  # within the hinge tolerance (5e-5 m at the end joint)
    for n, v in unobs.items():
        v = np.degrees(np.concatenate(v))
        print(f"  unobservable part {n:13s} mean {v.mean():.2f} deg  p99 {np.percentile(v, 99):.2f} deg")
    print("  f2f excess over AMC (deg):", {EXPORT_JOINTS[j]: round(float(np.degrees(excess[j])), 2) for j in np.argsort(-excess)[:5]})
    assert np.degrees(excess.max()) < F2F_MARGIN_DEG
    assert flips == 0


def test_every_trial_mean_skeleton(trials):
    """The shipped mean skeleton on real targets: bone lengths differ from each subject's, so the errors
    are centimetres, growing along chains (reported)."""
    mean = default_export_skeleton()
    errs = []
    for tid, m, truth in trials:
        res = solve(feature_positions(m), mean, m.fps)
        assert np.isfinite(res.position_error_m).all(), tid
        errs.append(res.position_error_m)
    e = np.concatenate(errs) * 1e3
    print(f"\nmean skeleton: position error mean {e.mean():.2f} mm, p99 {np.percentile(e, 99):.1f} mm, max {e.max():.1f} mm")
    print("  per joint mean (mm):", dict(zip(__import__("motiongen.mocap.canonical", fromlist=["x"]).FEATURE_JOINTS,
                                            np.round(e.mean(axis=0), 1).tolist())))
    assert e.mean() < 20 and e.max() < 200
