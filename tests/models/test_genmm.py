"""genmm, the example-based generator: building a bank, synthesis, determinism, projection, guards."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch
from click.testing import CliRunner

from motiongen.cli import cli
from motiongen.core.motion import PositionBatch
from motiongen.errors import ValidationError
from motiongen.eval import metrics as M
from motiongen.models import load, train
from motiongen.models.genmm import synthesis as S
from motiongen.models.genmm.feet import lock_root_to_contacts
from motiongen.models.genmm.novelty import NoveltyIndex

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def genmm():
    return load("genmm")


@pytest.fixture(scope="module")
def clips(genmm):
    return genmm.sample(24, 4.0, seed=100)


# ---- building a bank ---------------------------------------------------------------------------

def test_train_builds_a_bank_that_loads_and_samples(dataset_file, tmp_path):
    summary = train("genmm", data=dataset_file, out=tmp_path / "run", progress=False, log=lambda m: None)
    model = Path(summary["model"])
    assert model.is_file() and summary["epochs"] == 0
    raw = torch.load(model, map_location="cpu", weights_only=True)  # no pickled code
    assert raw["generator"] == "genmm" and raw["layout"]["blocks"][-2:] == [["foot_contacts", 4], ["hand_turns", 12]]
    report = json.loads((tmp_path / "run" / "bank.json").read_text())
    assert report["frames"] == raw["state_dict"]["features"].shape[0] > 0
    assert all(abs(t["retarget_scale"] - 1.0) < 0.3 for t in report["trials"])
    gen = load(model)
    batch = gen.sample(3, 2.0, seed=1)
    assert batch.positions.shape == (3, 60, 19, 3) and batch.contacts.shape == (3, 60, 4)
    assert batch.hands.shape == (3, 60, 2, 4)
    assert np.all(np.isfinite(batch.positions)) and np.allclose(np.linalg.norm(batch.hands, axis=-1), 1.0)


def test_a_stored_search_index_gives_the_clips_a_built_one_gives(dataset_file, tmp_path, monkeypatch):
    """Issue 23, a bank that scales: a bank searched by lists stores its built index beside the checkpoint
    (``motiongen train`` writes it; read without pickle), and a process that loads it makes the same clips, bit for
    bit, as one that builds the index; a stale or foreign file is ignored and rebuilt. (The tiny bank is made to
    search by lists by lowering EXHAUSTIVE_MAX.)"""
    from motiongen.models.genmm import stored_index as SI

    monkeypatch.setattr(S, "EXHAUSTIVE_MAX", 200)
    model = Path(train("genmm", data=dataset_file, out=tmp_path / "run", progress=False, log=lambda m: None)["model"])
    path = SI.index_path(model)
    assert path.name == "model.index.npz" and path.is_file()
    with np.load(path, allow_pickle=False) as z:
        assert {"key", "synth.codes", "synth.members", "novelty.codes"} <= set(z.files)
    built = load(model)
    built.use_stored_index = False
    stored = load(model)
    assert built.synthesizer.index.lists is not None and not built.synthesizer.index_stored
    assert stored.synthesizer.index_stored and stored.novelty_index().codes_stored
    for a, b in [(built.synthesizer.index.augmented, stored.synthesizer.index.augmented),
                 (built.synthesizer.index.lists.codes, stored.synthesizer.index.lists.codes),
                 (built.novelty_index().codes.numpy(), stored.novelty_index().codes.numpy())]:
        assert a.dtype == b.dtype and np.array_equal(a, b)
    x, y = built.sample(4, 3.0, seed=7), stored.sample(4, 3.0, seed=7)
    assert np.array_equal(x.positions, y.positions) and np.array_equal(x.contacts, y.contacts)
    # another checkpoint's (or an older code's) index: ignored, built again and rewritten with this key
    SI.write_index(path, SI.index_key("0" * 64), {"synth.codes": np.zeros((3, 2), dtype=np.int16)})
    again = load(model)
    assert not again.synthesizer.index_stored
    assert np.array_equal(again.sample(4, 3.0, seed=7).positions, x.positions)
    assert SI.read_index(path, SI.index_key(again.sha256), "synth.") is not None


def test_train_refuses_epoch_options(dataset_file, tmp_path):
    res = CliRunner().invoke(cli, ["train", "genmm", "--data", str(dataset_file), "--out", str(tmp_path / "r"), "--epochs", "5"])
    assert isinstance(res.exception, ValidationError) and "no training epochs" in str(res.exception)


# ---- the shipped bank: what an animator needs ------------------------------------------------------

def test_shipped_clips_have_contacts_feet_on_the_floor_and_real_speed(clips, genmm):
    P = clips.positions
    assert P.shape == (24, 120, 19, 3) and clips.generator == "genmm"
    bank = np.stack([p[s:s + 120] for p in genmm.bank_positions() for s in range(0, len(p) - 119, 120)])
    ratio = M.mean_joint_acceleration(P, 30.0) / M.mean_joint_acceleration(bank, 30.0)
    assert 0.7 < ratio < 1.4, ratio                                  # neither jittery nor frozen
    assert 0.3 < clips.contacts.mean() < 0.95                       # feet plant and lift
    assert M.foot_skating_ratio(P, 30.0) < 0.05
    assert -0.01 < M.foot_floating_m(P) < 0.06                      # toes near the floor, not under it
    assert M.bone_length_std_m(P) < 0.01                            # blended real bones stay nearly rigid
    assert max(clips.meta["longest_source_run"]) <= 1.0


def test_a_clip_depends_only_on_its_own_seed(genmm, clips):
    again = genmm.sample_seeds([103, 100, 117], 4.0)
    for k, i in enumerate((3, 0, 17)):
        np.testing.assert_array_equal(again.positions[k], clips.positions[i])
        np.testing.assert_array_equal(again.contacts[k], clips.contacts[i])
    other = genmm.sample(1, 4.0, seed=101)
    np.testing.assert_array_equal(other.positions[0], clips.positions[1])


DETERMINISM_SCRIPT = """
import hashlib, sys
import numpy as np
from motiongen.models import load
g = load("genmm")
b = g.sample(6, 4.0, seed=42)
p = g.project(load("vrnn").sample(3, 4.0, seed=7))
print(hashlib.sha256(b.positions.tobytes() + b.contacts.tobytes() + p.positions.tobytes()).hexdigest())
"""


def test_byte_identical_across_thread_counts_and_under_load():
    def run(threads):
        env = dict(os.environ, OMP_NUM_THREADS=str(threads), MKL_NUM_THREADS=str(threads), PYTHONPATH=str(ROOT))
        out = subprocess.run([sys.executable, "-c", DETERMINISM_SCRIPT], env=env, capture_output=True, text=True, check=True)
        return out.stdout.strip()

    hashes = {run(1), run(2)}
    burner = subprocess.Popen([sys.executable, "-c", "while True: pass"])  # a CPU-heavy neighbour
    try:
        hashes |= {run(2), run(1)}
    finally:
        burner.kill()
    assert len(hashes) == 1, hashes


def test_short_and_long_clips(genmm):
    short = genmm.sample(2, 0.3, seed=5)
    assert short.positions.shape == (2, 9, 19, 3)
    long = genmm.sample(1, 20.0, seed=5)
    P = long.positions[0]
    assert P.shape == (600, 19, 3) and np.all(np.isfinite(P))
    # keeps moving: the pose changes over every 5-s stretch, never freezes
    spread = [np.ptp(P[s:s + 150] - P[s:s + 150, :1], axis=0).max() for s in range(0, 600, 150)]
    assert min(spread) > 0.05, spread
    with pytest.raises(ValidationError, match="at most"):
        genmm.sample(1, 601.0, seed=0)


def test_no_latent_space(genmm, clips):
    for call in (lambda: genmm.encode(clips), lambda: genmm.decode(np.zeros((1, 4))),
                 lambda: genmm.interpolate_seeds(1, 2, 4, 4.0)):
        with pytest.raises(ValidationError, match="no latent space"):
            call()


# ---- projection of the seed models ---------------------------------------------------------------

def test_projection_turns_a_jittery_wgan_clip_into_real_motion(genmm):
    raw = load("wgan-gp").sample(6, 4.0, seed=3)
    proj = genmm.project(raw)
    assert proj.positions.shape == raw.positions.shape and proj.contacts.shape == (6, 120, 4)
    np.testing.assert_array_equal(proj.seeds, raw.seeds)
    assert proj.generator == "wgan-gp" and proj.meta["projected_by"] == "genmm"
    assert M.mean_joint_acceleration(proj.positions, 30) < 0.25 * M.mean_joint_acceleration(raw.positions, 30)
    assert M.bone_length_std_m(proj.positions) < 0.25 * M.bone_length_std_m(raw.positions)
    np.testing.assert_array_equal(genmm.project(raw).positions, proj.positions)   # deterministic
    with pytest.raises(ValidationError, match="fps"):
        genmm.project(PositionBatch(raw.positions[:, ::2], raw.skeleton, 15.0, raw.seeds))


# ---- pieces -------------------------------------------------------------------------------------

def _toy_level(rng, trials=4, frames=60, width=3, patch=5, duplicate=False):
    seqs = [rng.standard_normal((frames, width)) for _ in range(trials)]
    if duplicate:  # two identical trials: every patch has an exact twin (tied scores)
        seqs.append(seqs[0].copy())
    lev = S.build_level(seqs, 1.0, patch)
    mean, basis = S.fit_basis(lev, 8)
    return lev, S.build_codes(lev, mean, basis)


def test_integer_code_search_is_exact_and_batch_independent():
    rng = np.random.default_rng(0)
    lev, index = _toy_level(rng, duplicate=True)
    q = lev.gather(np.arange(0, lev.num_patches, 7)) + 0.01 * rng.standard_normal((len(range(0, lev.num_patches, 7)), 5, 3)).astype(np.float32)
    whole = S.code_search(lev, index, q, 4, block=64)
    for m in range(len(q)):  # one at a time, other block sizes: the same sets
        alone = S.code_search(lev, index, q[m:m + 1], 4, block=1000)[0]
        assert set(alone[alone >= 0]) == set(whole[m][whole[m] >= 0])
    # the float32 score of integer codes equals the exact integer arithmetic
    codes = index.augmented.astype(np.int64)
    qc = index.encode(q.reshape(len(q), -1)).astype(np.int64)
    exact = 2 * qc @ codes[:, :-1].T + codes[:, -1][None, :]
    qa = np.concatenate([2.0 * qc, np.ones((len(q), 1))], axis=1).astype(np.float32)
    assert np.array_equal((qa @ index.augmented.T).astype(np.int64), exact)
    # a tied twin comes with its original: the set holds whole tie groups
    twins = lev.patch_offsets[-2]
    first = S.code_search(lev, index, lev.gather(np.array([0])), 1)[0]
    assert {0, twins} <= set(first[first >= 0])


def test_listed_search_matches_the_exhaustive_search_and_is_batch_independent(monkeypatch):
    """A large bank's clustered search (issue 23, a bank that scales): with every list probed it returns the
    exhaustive search's sets; with the default probing most of them, the same exact choice nearly always; a
    query's set never depends on the queries asked with it; the lists are the same when built again."""
    rng = np.random.default_rng(3)
    lev, index = _toy_level(rng, trials=12, frames=400, width=4, patch=5, duplicate=True)
    B = lev.num_patches
    trial = lev.patch_trial(np.arange(B))
    pick = np.arange(0, B, 23)
    q = lev.gather(pick) + 0.05 * rng.standard_normal((len(pick), 5, 4)).astype(np.float32)
    excl = trial[pick]
    allowed = (trial % 3) != 1
    exhaustive = [S.code_search(lev, index, q, 6, exclude_trial=excl), S.code_search(lev, index, q, 6, allowed=allowed)]
    lists = S.build_lists(index.augmented, trial, n_lists=24)
    again = S.build_lists(index.augmented, trial, n_lists=24)
    assert np.array_equal(lists.members, again.members) and np.array_equal(lists.centroids, again.centroids)
    assert np.array_equal(np.sort(lists.members), np.arange(B))
    index.lists = lists
    monkeypatch.setattr(S, "LIST_PROBE", 24)   # every list: the same sets as the exhaustive search
    full = [S.code_search(lev, index, q, 6, exclude_trial=excl), S.code_search(lev, index, q, 6, allowed=allowed)]
    for a, b in zip(exhaustive, full):
        for x, y in zip(a, b):
            assert set(x[x >= 0]) == set(y[y >= 0])
    monkeypatch.setattr(S, "LIST_PROBE", 6)    # a quarter of the lists (random codes: no clusters to help)
    part = S.code_search(lev, index, q, 6, exclude_trial=excl)
    assert np.all(trial[np.where(part >= 0, part, 0)][part >= 0] != np.repeat(excl, part.shape[1]).reshape(part.shape)[part >= 0])
    same = np.mean(S.exact_choice(lev, q, part) == S.exact_choice(lev, q, exhaustive[0]))
    assert same >= 0.9
    for m in range(0, len(q), 5):   # alone, the same set
        alone = S.code_search(lev, index, q[m:m + 1], 6, exclude_trial=excl[m:m + 1])[0]
        assert set(alone[alone >= 0]) == set(part[m][part[m] >= 0])


def test_a_level_resamples_every_trial_as_resample_linear_does():
    """build_level's frames are resample_linear's, bit for bit, for
    trials of one frame, trials kept at their length, shrunk and stretched ones."""
    from motiongen.models.genmm.synthesis import build_level, resample_linear

    rng = np.random.default_rng(0)
    trials = [rng.normal(size=(int(n), 5)) for n in [1, 2, 3, 40, 97, 250, *rng.integers(1, 300, 60)]]
    for factor in (0.35, 0.47, 0.75, 1.0, 1.6):
        level = build_level(trials, factor, 11)
        want = np.concatenate([resample_linear(t, max(1, int(round(len(t) * factor)))) for t in trials]).astype(np.float32)
        assert np.array_equal(level.frames, want), factor
        assert np.array_equal(np.diff(level.offsets), [max(1, int(round(len(t) * factor))) for t in trials])


def test_exact_choice_prefers_the_nearest_then_the_lowest_index():
    rng = np.random.default_rng(1)
    lev, _ = _toy_level(rng, duplicate=True)
    twin = int(lev.patch_offsets[-2])
    q = lev.gather(np.array([3]))
    assert S.exact_choice(lev, q, np.array([[twin + 3, 10, 3, -1]]))[0] == 3
    assert S.exact_choice(lev, q, np.array([[10, 11, -1, -1]]))[0] in (10, 11)


def test_planted_feet_do_not_slide_after_the_root_lock(clips):
    P = clips.positions.copy()
    slide = np.zeros_like(P)
    slide[..., [0, 2]] = 0.02 * np.arange(120)[None, :, None, None]  # the whole body slides 0.6 m/s
    locked = lock_root_to_contacts(P + slide, clips.contacts, smooth=0, step_smooth=0)
    both = clips.contacts.all(axis=-1)
    assert both.any()
    feet = locked[:, :, [3, 4, 7, 8]]
    step = np.linalg.norm(np.diff(feet[..., [0, 2]], axis=1), axis=-1)   # (N, T-1, 4)
    planted = both[:, 1:] & both[:, :-1]
    assert np.median(step[planted]) < 0.002  # 2 mm per frame, down from 20


def test_limbs_keep_their_length_through_the_blend(clips, genmm):
    from motiongen.models.genmm.feet import LIMB_CHAINS
    names = list(genmm.skeleton.names)
    rest = genmm.skeleton.rest_positions()
    for chain in LIMB_CHAINS:
        for a, b in zip(chain[:-1], chain[1:]):
            ia, ib = names.index(a), names.index(b)
            length = np.linalg.norm(clips.positions[..., ib, :] - clips.positions[..., ia, :], axis=-1)
            assert np.abs(length - np.linalg.norm(rest[ib] - rest[ia])).max() < 1e-6, (a, b)


def test_the_foot_cleanup_keeps_the_knees_near_their_targets():
    """Issue 23: pinning an ankle a few mm off a nearly straight leg swung the knee by up to 65 mm (2.1 % of the
    frames of 24 default clips missed a target by over 3 cm, the worst by 85 mm); the pin's change of reach is
    eased near full extension where it pulls the ankle farther (ik/feet.py: SOFT_REACH_M): 0.35 %, 37 mm."""
    from motiongen.eval import health as H

    clips = H.make_kind_clips(None, 24, 4.0, 0)
    e = np.concatenate([H.ik_frame_errors([c]) for c in clips])
    assert np.mean(e > 0.03) <= 0.01
    assert e.max() <= 0.06


def test_ik_meets_every_generated_joint_without_the_foot_cleanup(clips):
    """Rigid bones and a rigid thorax (the neck and both shoulders at their distances from one thorax point): IK
    meets the generated joints exactly; what the export's IK error still shows is the foot cleanup's own moves.
    (Blended positions missed by up to 0.23 m at the neck and shoulders, 0.14 m at knees and elbows.)"""
    from motiongen.ik import IKConfig, solve
    from motiongen.mocap.canonical import default_export_skeleton

    skeleton = default_export_skeleton()
    worst = max(float(solve(clips.positions[k], skeleton, 30.0, IKConfig(clean_feet=False)).position_error_m.max())
                for k in range(len(clips)))
    assert worst < 1e-3, worst


def _turn_deg(q):
    return np.degrees(2 * np.arccos(np.clip(np.abs(q[..., 3]), 0.0, 1.0)))


def test_hands_turn_as_the_real_takes_did(genmm):
    """The 19 positions end at the wrists; the hands' turns come from the real takes' patches."""
    from motiongen.core import rotations as R
    real = R.from_6d(genmm.net.features.numpy()[:, genmm.layout.slice("hand_turns")].astype(np.float64).reshape(-1, 2, 6))
    real_median = np.median(_turn_deg(real))
    boxing = genmm.sample(6, 4.0, seed=5, kinds=["boxing"]).hands
    walk = genmm.sample(6, 4.0, seed=5, kinds=["walk"]).hands
    assert np.allclose(np.linalg.norm(boxing, axis=-1), 1.0)
    feats, offs, tags = genmm.net.features.numpy(), genmm.net.offsets.numpy(), genmm.meta["trial_tags"]

    def real_step_p99(kind):   # the kind's own takes: a boxer's wrists turn over 20 degrees a frame at times (p99 24)
        steps = []
        for k, (a, b) in enumerate(zip(offs[:-1], offs[1:])):
            if kind in str(tags[k]) and b - a > 1:
                h = R.from_6d(feats[a:b, genmm.layout.slice("hand_turns")].astype(np.float64).reshape(-1, 2, 6))
                steps.append(_turn_deg(R.multiply(R.inverse(h[:-1]), h[1:])).ravel())
        return float(np.percentile(np.concatenate(steps), 99))
    for kind, hands in (("boxing", boxing), ("walk", walk)):
        turn = _turn_deg(hands)
        assert 0.3 * real_median < np.median(turn) < 2.0 * real_median   # neither frozen at rest nor wild
        step = _turn_deg(R.multiply(R.inverse(hands[:, :-1]), hands[:, 1:]))
        # no flips between frames (at 30 fps): within 20 degrees, or a fifth over the kind's own takes
        assert np.percentile(step, 99) < max(20.0, 1.2 * real_step_p99(kind))
    # a boxer's wrists work more than a walker's
    assert np.median(np.ptp(_turn_deg(boxing), axis=1)) > np.median(np.ptp(_turn_deg(walk), axis=1))


def test_novelty_index_flags_copies_and_passes_new_motion(genmm):
    trials = [p for p in genmm.bank_positions() if len(p) >= 200][:12]
    index = NoveltyIndex(trials)
    copy = trials[3][40:160][None]
    assert index.is_copy(copy, 0.5)[0]
    other = trials[5][40:160].copy()
    other[:, :, 1] *= 0.7  # a crouched version of another take is far from every window
    assert not index.is_copy(other[None], 0.5)[0]
    exact = trials[3][39:159][None]  # windows start every HOP = 3 frames
    assert index.nearest(exact, 0.5)[0] < 1e-6
    assert np.isinf(index.nearest(other[None], 0.5)[0])


def test_cli_sample_writes_contacts_and_ik_pins_them(tmp_path):
    runner = CliRunner()
    out = tmp_path / "s.npz"
    res = runner.invoke(cli, ["sample", "genmm", "--n", "2", "--seconds", "2", "--out", str(out)])
    assert res.exit_code == 0, res.output
    with np.load(out) as z:
        assert z["contacts"].shape == (2, 60, 4)
    res = runner.invoke(cli, ["ik", str(out), str(tmp_path / "r.npz"), "--clean-feet"])
    assert res.exit_code == 0, res.output
    res = runner.invoke(cli, ["sample", "genmm", "--interpolate", "1", "2", "--out", str(tmp_path / "i.npz")])
    assert isinstance(res.exception, ValidationError) and "no latent space" in str(res.exception)


# ---- kinds ----------------------------------------------------------------------------------------

def test_kinds_restrict_the_takes_a_clip_is_made_from(genmm):
    from motiongen.mocap.kinds import kinds_of

    for kinds in (["walk"], ["dance"], ["walk", "run"]):
        b = genmm.sample(4, 4.0, seed=11, kinds=kinds)
        assert b.meta["kinds"] == kinds
        for sources in b.meta["sources"]:
            assert all(kinds_of(s["tags"]) & set(kinds) for s in sources), sources
    # still one clip per seed: the same seed and kind give the same clip in any batch
    one = genmm.sample_seeds([13], 4.0, kinds=["walk"])
    np.testing.assert_array_equal(one.positions[0], genmm.sample(4, 4.0, seed=11, kinds=["walk"]).positions[2])


def test_kind_requests_that_cannot_be_met_are_refused(genmm):
    with pytest.raises(ValidationError, match="too little to make new clips"):
        genmm.sample(1, 4.0, seed=0, kinds=["playground"])
    with pytest.raises(ValidationError, match="unknown kind 'swim'; known kinds: walk"):
        genmm.sample(1, 4.0, seed=0, kinds=["swim"])
    with pytest.raises(ValidationError, match="vrnn cannot be asked for a kind"):
        load("vrnn").sample(1, 4.0, seed=0, kinds=["walk"])


def test_kinds_command_and_job_field(tmp_path):
    from motiongen.errors import JobError
    from motiongen.pipeline.plan import plan
    from motiongen.schemas.job import Job

    res = CliRunner().invoke(cli, ["kinds"])
    assert res.exit_code == 0 and "walk" in res.output and "too little to generate from" in res.output
    job = Job.model_validate({"assets": [{"kind": "walk", "count": 1}, {"group": "b", "kind": ["run", "jump"], "count": 1, "seed": 5}]})
    assert job.assets[0].kind == ["walk"] and job.assets[1].kind == ["run", "jump"]
    a, b = plan(job, tmp_path)[0].assets[0][0].recipe, plan(Job.model_validate({"assets": [{"count": 1}]}), tmp_path)[0].assets[0][0].recipe
    assert a != b  # the kind is part of an asset's recipe
    with pytest.raises(JobError, match=r"assets\[0\].kind: vrnn cannot"):
        plan(Job.model_validate({"assets": [{"model": "vrnn", "kind": "walk", "count": 1}]}), tmp_path)


def test_kind_field_rejects_what_is_not_a_kind_name():
    from pydantic import ValidationError as PydanticError

    from motiongen.schemas.job import Job

    for bad in (False, 3, [1], {"a": 1}, "swim"):
        with pytest.raises(PydanticError, match="kind"):
            Job.model_validate({"assets": [{"kind": bad}]})


# ---- issue 23: the detail-preserving blend and the openings ------------------------------------

def test_detail_fold_keeps_the_detail_the_mean_cancels_and_is_exact_on_one_take():
    """Patches of one take, shifted one frame a step, blend back into the take exactly (mean and detail blend
    alike). Patches that alternate between two takes whose fast wobble is out of phase: the mean cancels the
    wobble (its accelerations fall towards 0), the detail blend keeps each frame's own from the patch centred
    on it, and the slow course stays the mean's."""
    p, L = 11, 90
    t = np.arange(200, dtype=np.float64)
    slow = np.sin(2 * np.pi * t / 120.0)
    a = (slow + 0.05 * np.sin(2 * np.pi * t / 6.0))[:, None]            # a take: slow course + a 5-Hz wobble
    b = (slow - 0.05 * np.sin(2 * np.pi * t / 6.0))[:, None]            # another: the wobble out of phase
    offsets = np.array([0, 200, 400])
    frames = np.concatenate([a, b]).astype(np.float32)
    detail = S.high_pass(frames, offsets, 3.0, np.array([True]))
    Q = L - p + 1
    idx = np.arange(Q)[:, None] + np.arange(p)[None, :]                  # patch i starts at frame i of its take
    one = frames[idx][None].astype(np.float64)
    assert np.allclose(S.fold(one, L)[0], a[:L], atol=1e-6)
    assert np.allclose(S.detail_fold(one, detail[idx][None], L)[0], a[:L], atol=1e-5)
    take = np.where(np.arange(Q) % 2 == 0, 0, 200)[:, None]              # alternate takes, same clip time
    mixed, mixed_d = frames[take + idx][None].astype(np.float64), detail[take + idx][None].astype(np.float64)
    mean, kept = S.fold(mixed, L)[0, :, 0], S.detail_fold(mixed, mixed_d, L)[0, :, 0]
    inner = slice(p, L - p)
    real_acc = np.abs(np.diff(a[:L, 0], 2))[inner].mean()
    assert np.abs(np.diff(mean, 2))[inner].mean() < 0.3 * real_acc      # the mean cancels the wobble ...
    assert np.abs(np.diff(kept, 2))[inner].mean() > 0.8 * real_acc      # ... the detail blend keeps it
    assert np.abs(S.centre_frames(mixed, L)[0, :, 0] - kept)[inner].max() < 0.05   # near a real frame
    assert np.abs(slow[:L] - kept)[inner].max() < 0.06                  # the slow course stays


def test_runs_open_running_and_walks_may_open_standing():
    """The openings filter (issue 23): a take faster than a walk (a run) opens only where it runs already; a walk
    may open standing, as real walks start; a crouch opens in neither (the hips over the next half second)."""
    from types import SimpleNamespace

    from motiongen.models.genmm.bank import BANK_LAYOUT, CONTACT_BLOCK
    from motiongen.models.genmm.generator import RUN_PACE_MPS, GenMMGenerator

    T = 120
    def take(speed_mps, crouch=()):
        raw = np.zeros((T, BANK_LAYOUT.width))
        lp = raw[:, BANK_LAYOUT.slice("local_positions")]
        lp[:, 0] = 0.95                                                  # hips height (m)
        lp[:, [3 * j - 1 for j in (3, 4, 7, 8)]] = 0.04                  # ankles and toes on the floor
        lp[list(crouch), 0] = 0.5
        raw[:, BANK_LAYOUT.slice("local_positions")] = lp
        raw[:, BANK_LAYOUT.slice(CONTACT_BLOCK)] = 1.0
        raw[40:, BANK_LAYOUT.slice("root_velocity_xz").start] = speed_mps   # stands for 40 frames, then goes
        return raw
    raw = np.concatenate([take(1.3), take(RUN_PACE_MPS + 1.3), take(1.3, crouch=range(60, 90))])
    fake = SimpleNamespace(fps=30.0, layout=BANK_LAYOUT)
    walk, run, crouched = GenMMGenerator._openable(fake, raw, np.array([0, T, 2 * T, 3 * T]))
    assert walk[0] and walk[:40].all()                                   # a walk opens standing
    assert not run[:30].any() and run[40:].all()                         # a run opens only running
    assert not crouched[50:85].any() and crouched[0]                     # not in (or just before) a crouch
