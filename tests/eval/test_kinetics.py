"""Issue 23's measures on cases with known answers: kinetic FID, pace and facing, loop seams, holds,
openings, the held-out folder and the eval's held-out splits."""

import numpy as np
import pytest

from motiongen.eval import metrics as M
from motiongen.mocap.canonical import FEATURE_JOINTS, default_feature_skeleton

FPS = 30.0
ARMS_LEGS = [FEATURE_JOINTS.index(n) for n in FEATURE_JOINTS if any(p in n for p in ("Arm", "Hand", "Leg", "Foot", "Toe"))]


def _rest():
    rest = default_feature_skeleton().rest_positions()
    return rest - [0, rest[:, 1].min(), 0]   # feet on the floor, facing +Z


def _clip(T, speed, freq, amp, heading=0.0, phase=0.0):
    """(T, 19, 3): the rest pose travelling at ``speed`` m/s along ``heading`` (rad from +Z, facing +Z) with
    its limbs swinging at ``freq`` Hz by ``amp`` m (a stand-in for a gait: its timing is what varies)."""
    t = np.arange(T) / FPS
    P = np.broadcast_to(_rest(), (T, 19, 3)).copy()
    P[:, :, 0] += (speed * t * np.sin(heading))[:, None]
    P[:, :, 2] += (speed * t * np.cos(heading))[:, None]
    swing = amp * np.sin(2 * np.pi * freq * t + phase)
    for k, j in enumerate(ARMS_LEGS):
        P[:, j, 2] += swing * (1 if k % 2 else -1)
    return P


def _set(n, seed, slow=1.0, T=120):
    rng = np.random.default_rng(seed)
    return np.stack([_clip(T, rng.uniform(0.8, 1.6) / slow, rng.uniform(0.8, 1.6) / slow, rng.uniform(0.1, 0.25),
                           phase=rng.uniform(0, 2 * np.pi)) for _ in range(n)])


def test_kinetic_features_shape_and_units():
    P = _clip(120, 1.2, 1.0, 0.0)        # rigid translation at 1.2 m/s
    f = M.kinetic_features(P[None], FPS)
    J = 19
    assert f.shape == (1, 3 * J + 4)
    assert np.allclose(f[0, :J], 1.2)                  # every joint's mean speed
    assert np.allclose(f[0, J:2 * J], 0.0, atol=1e-9)  # constant speed
    assert np.allclose(f[0, 2 * J:3 * J], 0.0, atol=1e-6)
    assert f[0, 3 * J] == pytest.approx(1.2)           # root speed
    assert f[0, 3 * J + 2] == pytest.approx(0.0, abs=1e-9)   # no turning
    with pytest.raises(Exception):
        M.kinetic_features(P[None, :2], FPS)


def test_kinetic_fid_is_zero_against_itself_and_grows_when_slowed():
    a, b = _set(200, 0), _set(200, 1)
    slow = _set(200, 1, slow=2.0)     # the same kind of clips, half the pace and swing rate
    fa = M.kinetic_features(a, FPS)
    mu, sd = fa.mean(0), fa.std(0) + 1e-6
    z = lambda x: (M.kinetic_features(x, FPS) - mu) / sd   # noqa: E731 - z-scored like the Scorer does
    assert M.fid(z(a), z(a)) == pytest.approx(0.0, abs=1e-6)
    same = M.fid(z(a), z(b))
    slowed = M.fid(z(a), z(slow))
    assert slowed > 10 * max(same, 0.1)


def test_pace_and_facing_forward_sideways_backwards_and_standing():
    for heading, angle in ((0.0, 0.0), (np.pi / 2, 90.0), (np.pi, 180.0), (-np.pi / 2, 90.0)):
        P = _clip(60, 1.5, 1.0, 0.0, heading=heading)
        speed, ang = M.pace_and_facing(P[None], FPS)
        assert speed.shape == (1, 60 - M.PACE_SPAN_FRAMES + 1)
        assert np.allclose(speed, 1.5)
        assert np.allclose(ang, angle, atol=1e-6)
    still = _clip(60, 0.0, 1.0, 0.0)
    speed, ang = M.pace_and_facing(still[None], FPS)
    assert np.allclose(speed, 0.0) and np.all(np.isnan(ang))


def test_pace_facing_pools_frames_and_clip_medians():
    from motiongen.eval.health import pace_facing

    r = pace_facing([_clip(60, 1.0, 1.0, 0.0), _clip(90, 3.0, 1.0, 0.0, heading=np.pi / 2), _clip(5, 9.0, 1.0, 0.0)])
    assert r.clip_median_speed.tolist() == pytest.approx([1.0, 3.0])   # the 5-frame clip is too short
    assert r.median_speed == pytest.approx(3.0)                          # more frames of the faster one
    assert r.median_angle == pytest.approx(90.0)


def _loop(T=90, travel=np.array([0.9, 0.0, 0.0])):
    """A seamless cycle: limbs swing twice per T frames (the seam and the middle frame at the same phase,
    an eighth of a swing from a turn: neither its step nor its acceleration is in the top 5 % of the
    cycle's), the body travels ``travel`` per cycle."""
    t = np.arange(T)
    P = np.broadcast_to(_rest(), (T, 19, 3)).copy()
    P += (t / T)[:, None, None] * travel[None, None, :]
    for k, j in enumerate(ARMS_LEGS):
        P[:, j, 2] += (0.1 + 0.02 * k) * np.cos(2 * np.pi * t / T * 2 + np.pi / 4)
    return P, travel


def test_seam_of_a_seamless_loop_passes_and_a_pop_fails():
    P, travel = _loop()
    ok = M.loop_seam(P, travel)
    assert ok["within"] and ok["ordinary_within"]
    assert np.all(ok["pose"] <= ok["pose_p95"] + 1e-12)
    # without the travel taken out the seam jumps back by the whole cycle's travel
    assert not M.loop_seam(P, None)["within"]
    popped = P.copy()
    neck = FEATURE_JOINTS.index("Neck1")
    popped[-1, neck] += [0.0, 0.05, 0.0]      # a 5-cm pop of one joint on the last frame
    bad = M.loop_seam(popped, travel)
    assert not bad["within"]
    assert bad["pose"][neck] > 3 * bad["pose_p95"][neck]
    others = [j for j in range(19) if j != neck]
    assert np.all(bad["pose"][others] <= bad["pose_p95"][others] + 1e-12)


def test_longest_hold_frames():
    P = _clip(90, 1.0, 1.0, 0.0)
    P[30:60] = P[30]                   # frozen for 30 frames (29 still steps)
    assert M.longest_hold_frames(P[None], FPS).tolist() == [30]
    assert M.longest_hold_frames(_clip(90, 1.0, 1.0, 0.0)[None], FPS).tolist() == [0]


def test_opening_flags_from_real_thresholds():
    from motiongen.eval import health as H

    rng = np.random.default_rng(0)
    real = [_clip(200, rng.uniform(1.0, 1.5), 1.0, 0.1, phase=rng.uniform(0, 6)) for _ in range(10)]
    th = H.opening_thresholds(real, "walk")
    assert th.slow_mps == pytest.approx(0.5 * H.pace_facing(real).median_speed)
    normal = H.opening_flags(real[0], th)
    assert not normal["implausible"]
    up = real[0].copy()
    up[:3, :, 1] += 0.5                   # opens half a metre up
    f = H.opening_flags(up, th)
    assert f["hips_high"] and f["feet_off"] and f["implausible"]
    jump = H.opening_thresholds(real, "jump")
    assert not H.opening_flags(up, jump)["implausible"]      # a jump may open in the air
    crouch = real[0].copy()
    crouch[:20, :9, 1] -= 0.3             # hips and legs' top low for the first 0.5 s
    assert H.opening_flags(crouch, th)["crouched"]
    standing = _clip(60, 0.0, 1.0, 0.1)
    assert H.opening_flags(standing, th)["slow"]
    assert not H.opening_flags(standing, H.opening_thresholds(real, "dance"))["slow"]   # not a travelling kind


def test_holdout_folder_reads_amc_and_bvh_and_skips_bad_files(tmp_path):
    import shutil
    from pathlib import Path

    from motiongen.eval.holdout import read_holdout

    src = Path(__file__).resolve().parents[1] / "data" / "cmu"
    shutil.copytree(src, tmp_path / "takes")
    (tmp_path / "takes" / "broken.bvh").write_text("HIERARCHY\nnot a bvh\n")
    takes, skipped = read_holdout(tmp_path / "takes")
    names = [n for n, _ in takes]
    assert names == ["asfamc/02/02_03.amc", "asfamc/49/49_05.amc", "bvh/02/02_03.bvh"]
    for _, P in takes:
        assert P.shape == (15, 19, 3) and np.all(np.isfinite(P))   # 60 frames at 120 fps -> 15 at 30
    assert len(skipped) == 1 and skipped[0].startswith("broken.bvh")
    # the AMC and the BVH conversion of the same take agree
    amc, bvh = dict(takes)["asfamc/02/02_03.amc"], dict(takes)["bvh/02/02_03.bvh"]
    assert np.abs(amc - bvh).max() < 0.05
    (tmp_path / "empty").mkdir()
    with pytest.raises(Exception, match="no readable"):
        read_holdout(tmp_path / "empty")


def test_holdout_maps_a_non_cmu_bvh():
    from pathlib import Path

    from motiongen.eval.holdout import take_feature_positions

    path = Path(__file__).resolve().parents[1] / "data" / "rigs" / "makehuman_walk_zup_dm.bvh"
    P = take_feature_positions(path)
    assert P.ndim == 3 and P.shape[1:] == (19, 3) and np.all(np.isfinite(P))
    assert 0.7 < float(np.median(P[:, 0, 1])) < 1.2      # hips at a standing height, +Y up, meters


def test_held_out_splits_and_ratios():
    from motiongen.eval.evaluate import RowResult, acceptance_markdown, add_ratios, held_out_splits

    assert held_out_splits({"split_by": np.array("subject")}) == (1, 2)
    assert held_out_splits({"split_by": np.array("trial")}) == (2,)
    assert held_out_splits({}) == (2,)
    assert held_out_splits({"split_by": np.array("subject")}, "test") == (2,)
    with pytest.raises(Exception):
        held_out_splits({}, "train")
    real, gen = RowResult("Real"), RowResult("genmm")
    for v in (2.0, 2.0):
        real.add("fid_kinetic", v)
        real.add("skating", 0.01)
    for v in (2.4, 2.8):
        gen.add("fid_kinetic", v)
        gen.add("skating", 0.02)
    gen.add("jitter", 1.0)
    gen.add("near_copies", 0.01)
    add_ratios([real, gen])
    assert gen.values["fid_kinetic_ratio"] == pytest.approx([1.2, 1.4])
    assert real.mean("fid_kinetic_ratio") == pytest.approx(1.0)
    text = acceptance_markdown([real, gen])
    assert "1.30 met" in text and "2.00 **not met**" in text and "1.0% met" in text


def test_eval_cli_refuses_bad_kinds_and_a_kind_of_a_folder(tmp_path):
    from click.testing import CliRunner

    from motiongen.cli import cli

    data = tmp_path / "d.npz"
    data.write_bytes(b"")          # only its existence is checked before the options are
    res = CliRunner().invoke(cli, ["eval", "--data", str(data), "--kind", "flying"])
    assert res.exit_code != 0 and "unknown kind" in res.output
    res = CliRunner().invoke(cli, ["eval", "--data", str(data), "--holdout", str(tmp_path), "--kind", "walk"])
    assert res.exit_code != 0 and "--holdout" in res.output
