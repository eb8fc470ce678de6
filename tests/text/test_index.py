"""TakeIndex: from the bank, from a take list, saved and loaded; and a plan's masks/schedule for genmm."""

import json

import numpy as np
import pytest
from hypothesis import given, strategies as st

from motiongen.text import PromptError, Take, TakeIndex, parse_prompt
from motiongen.text.schedule import schedule_for_plan, trial_mask

from tests.text.conftest import SMALL_TAKES, write_tsv


def test_bank_index_is_in_trial_order(bank, bank_index):
    meta = bank.meta
    assert bank_index.ids == tuple(meta["trial_ids"]) and len(bank_index) == 200
    assert [t.description for t in bank_index.takes] == list(meta["trial_descriptions"])
    frames = np.diff(bank.net.offsets.cpu().numpy())
    assert np.allclose([t.seconds for t in bank_index.takes], frames / bank.fps)
    assert TakeIndex.from_generator(bank) is bank_index          # cached: built once per process


def test_from_tsv_reads_a_users_take_list(tmp_path):
    index = TakeIndex.from_tsv(write_tsv(tmp_path / "mine.tsv", SMALL_TAKES))
    assert index.ids[:2] == ("t_walk1", "t_walk2") and index.takes[7] == Take("t_climb", "climb 3 steps", ("everyday",), 10.0)
    assert {"climb", "step", "3", "everyday"} <= index.concepts[7]
    # the CMU subset.tsv form: frames and fps instead of seconds
    (tmp_path / "cmu.tsv").write_text("motion_id\ttags\tdescription\tfps\tamc_frames\n01_01\twalk\twalk\t120\t240\n")
    assert TakeIndex.from_tsv(tmp_path / "cmu.tsv").takes[0].seconds == 2.0
    (tmp_path / "bad.tsv").write_text("name\twhat\nx\ty\n")
    with pytest.raises(ValueError, match="motion_id"):
        TakeIndex.from_tsv(tmp_path / "bad.tsv")
    (tmp_path / "dup.tsv").write_text("id\tdescription\na\twalk\na\trun\n")
    with pytest.raises(ValueError, match="unique"):
        TakeIndex.from_tsv(tmp_path / "dup.tsv")


def test_saved_index_loads_without_the_lemmatiser(small_index):
    data = json.loads(json.dumps(small_index.to_dict()))
    loaded = TakeIndex.from_dict(data)
    assert loaded.fingerprint == small_index.fingerprint
    assert loaded.concepts == small_index.concepts and loaded.forms == small_index.forms
    with pytest.raises(ValueError, match="rebuild"):
        TakeIndex.from_dict({**data, "vocabulary_version": -1})
    with pytest.raises(ValueError):
        TakeIndex.from_dict({"format": "something else"})


def plan_or_prompt_error(index, text):
    """A plan with takes and lengths for every part, or a PromptError: never another exception."""
    try:
        plan = parse_prompt(text, index)
    except PromptError:
        return
    assert plan.parts and all(p.takes and p.seconds > 0 for p in plan.parts)


@given(st.text(max_size=60))
def test_any_text_gives_a_plan_or_a_prompt_error(small_index, text):
    plan_or_prompt_error(small_index, text)


@given(st.lists(st.sampled_from(["walk", "run", "then", "and", ",", "slowly", "for", "3", "seconds", "one",
                                 "foot", "hop", "box", "the", "jump", "up", "down", "left", "climb", "stairs"]),
                max_size=12))
def test_word_salad_gives_a_plan_or_a_prompt_error(small_index, words):
    plan_or_prompt_error(small_index, " ".join(words))


def test_trial_masks_and_schedule_for_genmm(bank, bank_index):
    plan = parse_prompt("a character climbs stairs, then walks slowly", bank_index, seconds=10)
    climb, walk = plan.parts
    ids = list(bank.meta["trial_ids"])
    m = trial_mask(climb, bank)
    assert m.dtype == bool and m.shape == (len(ids),) and [ids[k] for k in np.flatnonzero(m)] == list(climb.take_ids)
    slow = trial_mask(walk, bank)                                  # the slower half of the walks
    every_walk = np.array(walk.mask(ids))
    assert slow.sum() < every_walk.sum() and not (slow & ~every_walk).any()
    speed = bank.trial_speeds()
    assert speed[slow].max() <= np.median(speed[every_walk])
    schedule = schedule_for_plan(plan, bank)
    assert schedule.ends == (0.5, 1.0) and len(schedule.trials) == 2
    assert (schedule.trials[0] == m).all() and (schedule.trials[1] == slow).all()
    with pytest.raises(PromptError, match="less than the 30 s"):
        schedule_for_plan(plan, bank, min_seconds=30)            # genmm's kind floor refuses 10 s of climbing
