"""Asking genmm for the motion you need: sequences of kinds, prompts, paces and seamless loops."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from motiongen.cli import cli
from motiongen.errors import JobError, ValidationError
from motiongen.mocap.kinds import Segment, kinds_of, parse_sequence
from motiongen.models import load
from motiongen.models.genmm import synthesis as S

ROOT = Path(__file__).resolve().parents[2]
SAMPLER = ROOT / "tests" / "exporters" / "threejs_sample.mjs"


@pytest.fixture(scope="module")
def genmm():
    return load("genmm")


# ---- sequences (prompts: tests/clips/test_prompts.py, tests/text) -------------------------------

def test_sequence_text():
    assert parse_sequence("walk:4, run:6,slow walk:2") == (Segment(("walk",), 4.0), Segment(("run",), 6.0),
                                                             Segment(("walk",), 2.0, "slow"))
    assert parse_sequence("walk+run:3")[0].kinds == ("walk", "run")
    for bad, msg in (("walk", "expected KIND:SECONDS"), ("walk:x", "not a number"), ("walk:0", "positive"),
                     ("swim:4", "unknown kind 'swim'"), ("very slow walk:2", r"\[slow\|fast\] KIND")):
        with pytest.raises(ValueError, match=msg):
            parse_sequence(bad)


def test_sequence_clips_follow_their_segments(genmm):
    b = genmm.sample(3, None, seed=4, sequence="walk:3,jump:3")
    assert b.num_frames == 180
    assert [(s["kind"], s["start_s"], s["end_s"]) for s in b.meta["segments"]] == [(["walk"], 0.0, 3.0), (["jump"], 3.0, 6.0)]
    for sources in b.meta["sources"]:
        # every patch comes from a walk or a jump take, and both appear
        kinds = [kinds_of(s["tags"]) for s in sources]
        assert all(k & {"walk", "jump"} for k in kinds)
        assert any("walk" in k for k in kinds) and any("jump" in k for k in kinds)
    # a clip depends only on its seed, in a sequence too
    one = genmm.sample_seeds([5], None, sequence="walk:3,jump:3")
    np.testing.assert_array_equal(one.positions[0], b.positions[1])
    with pytest.raises(ValidationError, match="differ"):
        genmm.sample(1, 4.0, seed=0, sequence="walk:3,jump:3")
    with pytest.raises(ValidationError, match="not both"):
        genmm.sample(1, None, seed=0, kinds=["walk"], sequence="walk:3")


def test_pace_picks_slower_or_faster_takes(genmm):
    slow, fast = genmm.kind_trials(["walk"], "slow"), genmm.kind_trials(["walk"], "fast")
    speed = genmm.trial_speeds()
    assert speed[slow].max() <= speed[fast].min() + 1e-12
    a = genmm.sample(6, None, seed=1, sequence="slow walk:4")
    b = genmm.sample(6, None, seed=1, sequence="fast walk:4")
    v = [float(np.linalg.norm(np.diff(x.positions[:, :, 0, [0, 2]], axis=1), axis=-1).mean()) for x in (a, b)]
    assert v[0] < v[1]   # the root moves slower in slow walks


# ---- seamless loops -------------------------------------------------------------------------------

def _steps(P):
    return np.linalg.norm(np.diff(P, axis=0), axis=-1).mean(axis=1)


def test_loops_continue_from_the_last_frame_into_the_first(genmm):
    b = genmm.sample(12, 3.0, seed=2, kinds=["walk"], loop=True)
    travel = np.asarray(b.meta["loop_root_travel_m"])
    assert b.meta["loop"] and travel.shape == (12, 3) and np.all(travel[:, 1] == 0)
    ratios = []
    for P, t in zip(b.positions, travel):
        T = len(P)
        cont = np.concatenate([P, P[:2] + t])               # the next cycle begins where this one ends
        step = _steps(cont)
        acc = np.linalg.norm(cont[2:] - 2 * cont[1:-1] + cont[:-2], axis=-1).mean(axis=1)
        seam = acc[T - 2:T].max()
        assert step[T - 1] <= 1.25 * step[:T - 1].max()      # the seam moves no more than the clip's other frames
        assert seam <= 1.5 * acc[:T - 2].max()                # and no velocity pop
        ratios.append(seam / np.percentile(acc[:T - 2], 95))
    assert np.median(ratios) <= 1.0                           # a typical seam is an ordinary frame
    one = genmm.sample_seeds([4], 3.0, kinds=["walk"], loop=True)
    np.testing.assert_array_equal(one.positions[0], b.positions[2])
    with pytest.raises(ValidationError, match="loop must be at least"):
        genmm.sample(1, 0.5, seed=0, loop=True)
    with pytest.raises(ValidationError, match="wgan-gp cannot make seamless loops"):
        load("wgan-gp").sample(1, 4.0, seed=0, loop=True)


def test_exported_loop_seams_stay_within_the_clips_own_p95_at_every_joint():
    """Issue 23: the seam step (last frame -> first, the travel taken out) and the velocity change either side of it
    within the clip's own 95th percentiles at all 23 export joints, through IK solved as a ring (first 8 seeds; over
    100 loops per kind benchmarks/clip_health.py --only seams measures 96-98 %)."""
    from motiongen.clips import build_request, make_clips
    from motiongen.clips.engine import loop_travel
    from motiongen.core.kinematics import positions as fk
    from motiongen.eval.metrics import loop_seam
    from motiongen.schemas.job import AssetGroup

    clips = make_clips(build_request(AssetGroup(kind=["walk"], seconds=3.0, loop=True)), list(range(8)))
    for c in clips:
        r = loop_seam(fk(c.motion), loop_travel(c.motion.meta["loop"]))
        assert r["within"], (c.seed, r["pose"] / r["pose_p95"], r["velocity"] / r["velocity_p95"])


def test_a_loop_is_cut_at_its_calmest_frame_away_from_foot_changes():
    from motiongen.models.genmm.generator import CUT_CONTACT_CLEARANCE, calmest_cut

    T = 60
    t = np.arange(T) / T
    ang = 2 * np.pi * t + 0.3 * np.sin(2 * np.pi * t)      # round a circle, slowest at frame 30
    P = np.zeros((T, 2, 3))
    P[:, 0, 0], P[:, 0, 2] = np.cos(ang), np.sin(ang)
    P[10, 1, 1] = 0.05                                     # a pop at frame 10 of another joint
    c = calmest_cut(P, np.zeros(3))
    assert abs(c - 30) <= 3
    contacts = np.zeros((T, 4), dtype=bool)
    contacts[27:34, 0] = True                             # a foot lands and lifts around frame 30
    c2 = calmest_cut(P, np.zeros(3), contacts)
    assert min(abs(c2 - 27), abs(c2 - 33)) > CUT_CONTACT_CLEARANCE and abs(c2 - 10) > 2
    assert calmest_cut(P, np.zeros(3), contacts) == c2   # deterministic


def test_ring_margin_keeps_contacts_whole_and_close_ring_spreads_a_difference():
    from motiongen.core.motion import Motion
    from motiongen.ik.loop import LOOP_MARGIN, close_ring, ring_margin
    from motiongen.mocap.canonical import default_export_skeleton

    T = 40
    c = np.zeros((T, 4), dtype=bool)
    c[30:40, 0] = c[0:8, 0] = True                         # a contact across the seam, 18 frames long
    c[:, 1] = True                                         # a foot down all cycle is left out
    m = ring_margin(c, 4)
    assert m >= 4 and not c[(T - m) % T, 0] and not c[(m - 1) % T, 0]
    assert ring_margin(np.zeros((T, 4), dtype=bool)) == LOOP_MARGIN
    # a strip whose two copies of the cycle's last frames differ by 3 cm at the root (the earlier one runs into frame 0): closed, the seam is an ordinary step
    sk = default_export_skeleton()
    m = 10
    n = T + 2 * m
    root = np.zeros((n, 3))
    root[:, 0] = 0.01 * np.arange(n) - 0.01 * m            # 1 cm per frame; travel per cycle 0.4 m
    i = np.arange(n)
    root[:, 0] += 0.03 * np.clip((i - (m + T - 20)) / 10, 0, 1)   # the main copy's last frames solved 3 cm off
    rot = np.tile(np.array([0.0, 0.0, 0.0, 1.0]), (n, sk.num_joints, 1))
    strip = Motion(sk, 30.0, rot, root)
    motion, err = close_ring(strip, np.zeros(n), T, m, np.array([0.01 * T, 0.0, 0.0]))
    x = np.concatenate([motion.root_positions[:, 0], motion.root_positions[:1, 0] + 0.01 * T])
    steps = np.diff(x)
    assert abs(steps[-1] - 0.01) < 1e-9                    # last -> first is the strip's own step
    assert np.all(np.abs(steps - 0.01) < 0.03 / 5)         # the 3 cm spread over the window, no frame takes it whole
    assert motion.num_frames == T and err.shape == (T,)


def test_cyclic_helpers_wrap():
    x = np.random.default_rng(0).normal(size=(2, 9, 3))
    np.testing.assert_allclose(S.fold_cyclic(S.unfold_cyclic(x, 4)), x)
    np.testing.assert_allclose(S.resample_periodic(S.resample_periodic(x, 18), 9), x)   # every other frame is an original


def _three(path: Path, times) -> np.ndarray:
    out = subprocess.run(["node", str(SAMPLER), str(path), *[f"{t:.9f}" for t in times]], cwd=ROOT, check=True,
                         capture_output=True, text=True).stdout
    return np.asarray(json.loads(out)["positions"])


def test_exported_loops_play_without_a_pop(tmp_path):
    from motiongen.exporters.readback import read_gltf, read_usd

    res = CliRunner().invoke(cli, ["export", "--format", "glb", "--format", "usda", "--loop", "--seconds", "2", "--count", "2",
                                   "--kind", "walk", "--out", str(tmp_path / "travel"), "--quiet"])
    assert res.exit_code == 0, res.output
    res = CliRunner().invoke(cli, ["export", "--format", "glb", "--loop", "--in-place", "--seconds", "2", "--count", "2",
                                   "--kind", "walk", "--out", str(tmp_path / "still"), "--quiet"])
    assert res.exit_code == 0, res.output
    manifest = json.loads((tmp_path / "travel" / "manifest.json").read_text())
    rec = next(r for r in manifest["assets"] if r["format"] == "glb")
    travel = np.asarray(rec["extra"]["loop_root_travel_m"])
    T = rec["frames"]
    assert T == 60 and np.linalg.norm(travel) > 0.5                 # a walk travels
    # glTF: T + 1 keys, the closing key is the first pose moved by the travel
    g = read_gltf(tmp_path / "travel" / rec["path"])
    assert len(g.times) == T + 1 and abs(g.times[-1] - T / 30.0) < 1e-6
    np.testing.assert_allclose(g.positions[T], g.positions[0] + travel, atol=1e-4)
    u = read_usd(tmp_path / "travel" / rec["path"].replace(".glb", ".usda"))
    assert len(u.times) == T                                        # USD: the cycle's T frames, none repeated
    np.testing.assert_allclose(u.positions, g.positions[:T], atol=1e-4)
    # three.js plays past the end: t = T/fps + k/fps shows frame k again (root back at its start)
    times = [k / 30.0 for k in range(2 * T + 2)]
    P = _three(tmp_path / "travel" / rec["path"], times)
    np.testing.assert_allclose(P[T:2 * T], P[:T], atol=1e-4)
    P = P + (np.arange(len(P)) // T)[:, None, None] * travel   # an engine with root motion adds the travel
    step = _steps(P)
    assert step[T - 1] <= 1.25 * step[:T - 1].max()
    # in place: no root travel at all, the loop plays seamlessly as is
    still = next(r for r in json.loads((tmp_path / "still" / "manifest.json").read_text())["assets"])
    Q = _three(tmp_path / "still" / still["path"], times)
    assert np.abs(Q[T, 0] - Q[0, 0]).max() < 1e-4
    step = _steps(Q)
    assert step[T - 1] <= 1.25 * step[:T - 1].max()
    meta = json.loads((tmp_path / "travel" / "manifest.json").read_text())
    assert meta["assets"][0]["extra"]["loop_root_travel_m"]


def test_loop_resampling_needs_a_whole_number_of_frames(tmp_path):
    res = CliRunner().invoke(cli, ["export", "--format", "bvh", "--loop", "--seconds", "2", "--count", "1", "--fps", "60",
                                   "--out", str(tmp_path / "a"), "--quiet"])
    assert res.exit_code == 0, res.output
    assert "Frames: 120" in next((tmp_path / "a").glob("*.bvh")).read_text()
    res = CliRunner().invoke(cli, ["export", "--format", "bvh", "--loop", "--seconds", "2.1", "--count", "1", "--fps", "24",
                                   "--out", str(tmp_path / "b"), "--quiet"])
    assert res.exit_code != 0 and "not a whole number of frames at 24 fps" in str(res.exception)
    assert not (tmp_path / "b").exists()   # refused before any work


# ---- jobs, the CLI and the API ----------------------------------------------------------------------

def test_job_fields_for_sequences_prompts_and_loops(tmp_path):

    from motiongen.pipeline.plan import plan
    from motiongen.schemas.job import Job

    from motiongen.pipeline.plan import build_requests

    job = Job.model_validate({"assets": [{"sequence": "walk:2,run:2", "count": 1}, {"group": "p", "prompt": "walks then jumps", "count": 1, "seed": 1},
                                         {"group": "l", "loop": True, "in_place": True, "count": 1, "seed": 2}]})
    seq, prompt, _ = build_requests(job)
    assert (seq.seconds, seq.frames) == (4.0, 120) and (prompt.seconds, prompt.frames) == (8.0, 240)
    plain = plan(Job.model_validate({"assets": [{"count": 1}, {"group": "p", "count": 1, "seed": 1}, {"group": "l", "count": 1, "seed": 2}]}), tmp_path)
    for a, b in zip(plan(job, tmp_path), plain):   # the sequence, prompt and loop are part of the recipe
        assert a.assets[0][0].recipe != b.assets[0][0].recipe
    # checked once, when the group's request is built: the error names the group's field
    for bad, msg in (({"kind": "walk", "sequence": "run:2"}, r"assets\[0\].sequence: give one of kind, sequence and prompt"),
                     ({"sequence": "walk:2", "seconds": 3}, r"assets\[0\].seconds: .*differs from the sequence's total"),
                     ({"in_place": True}, r"assets\[0\].in_place: in_place applies to loops"),
                     ({"prompt": "a person swims"}, r"assets\[0\].prompt: nothing in the data matches 'swims'; nearest: "),
                     ({"sequence": "walk"}, r"assets\[0\].sequence: .*expected KIND:SECONDS")):
        with pytest.raises(JobError, match=msg):
            plan(Job.model_validate({"assets": [bad]}), tmp_path)
    with pytest.raises(JobError, match=r"assets\[0\].loop: vrnn cannot be asked for a seamless loop"):
        plan(Job.model_validate({"assets": [{"model": "vrnn", "loop": True, "count": 1}]}), tmp_path)
    with pytest.raises(JobError, match=r"assets\[0\].sequence: kind playground"):
        plan(Job.model_validate({"assets": [{"sequence": "playground:4", "count": 1}]}), tmp_path)


def test_sequence_boundaries_are_in_the_assets_and_the_manifest(tmp_path):
    from pxr import Usd

    res = CliRunner().invoke(cli, ["export", "--format", "glb", "--format", "usda", "--prompt", "walks for 2 seconds then jumps for 2 seconds",
                                   "--count", "1", "--out", str(tmp_path), "--quiet"])
    assert res.exit_code == 0, res.output
    want = {"0_walk": (0, 60), "1_jump": (60, 120)}
    rec = json.loads((tmp_path / "manifest.json").read_text())["assets"][0]
    assert {k: (v["start_frame"], v["end_frame"]) for k, v in rec["extra"]["segments"].items()} == want
    glb = next(tmp_path.glob("*.glb"))
    import pygltflib

    extras = pygltflib.GLTF2().load(str(glb)).asset.extras
    assert {k: (v["start_frame"], v["end_frame"]) for k, v in extras["segments"].items()} == want
    stage = Usd.Stage.Open(str(next(tmp_path.glob("*.usda"))))
    data = stage.GetDefaultPrim().GetCustomData()["motiongen"]["segments"]
    assert {k: (v["start_frame"], v["end_frame"]) for k, v in data.items()} == want
    res = CliRunner().invoke(cli, ["export", "--kind", "walk", "--sequence", "run:2", "--out", str(tmp_path / "x")])
    assert res.exit_code != 0 and "--sequence: give one of kind, sequence and prompt" in str(res.exception)


def test_api_generate_sequences_and_loops():
    import motiongen

    seq = motiongen.generate(count=1, sequence="walk:2,run:2", seed=3)
    assert seq[0].num_frames == 120 and list(seq[0].meta["segments"]) == ["0_walk", "1_run"]
    loops = motiongen.generate(count=1, seconds=2, loop=True, in_place=True, seed=3, kind="walk")
    assert loops[0].meta["loop"]["in_place"] and loops[0].meta["loop"]["root_travel_m"]["z"] == 0.0
    with pytest.raises(ValidationError, match="in_place applies to loops"):
        motiongen.generate(count=1, in_place=True)
