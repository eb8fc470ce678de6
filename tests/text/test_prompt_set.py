"""The acceptance measure of issue 26: the prompt set of tests/text/prompts.yaml against the shipped
genmm bank (200 takes) and the full subset.tsv (260 takes). Timing is not asserted (benchmarks/prompts.py
prints it)."""

import re

import pytest

from motiongen.text import PromptError, parse_prompt
from motiongen.text.evaluate import load_prompt_set, evaluate, summary

from tests.text.conftest import PROMPTS

CASES = load_prompt_set(PROMPTS)


def _report(outcomes) -> str:
    return "\n".join(f"  {o.status:8} {o.case.section:15} {o.case.prompt!r}: {o.detail}" for o in outcomes
                     if o.status not in ("correct", "refused"))


def test_the_prompt_set_is_large_enough_and_has_a_holdout():
    holdable = [c for c in CASES if c.parts is not None]
    lacking = [c for c in CASES if c.parts is None]
    assert len(holdable) >= 60
    assert len(lacking) >= 15
    assert 15 <= sum(c.holdout for c in CASES) <= 25
    assert len({c.prompt for c in CASES}) == len(CASES), "a prompt is listed twice"
    for c in holdable:
        for part in c.parts:
            assert part and all(re.fullmatch(r"\d+_\d+", i) for i in part), (c.prompt, sorted(part))


def test_every_expected_take_is_in_subset_tsv(subset_index):
    known = set(subset_index.ids)
    for c in CASES:
        assert c.ids() <= known, (c.prompt, sorted(c.ids() - known))


def _check(index, label):
    outcomes = evaluate(CASES, index)
    s = summary(outcomes)
    print(f"\n{label}: {s}")
    hold = [o for o in outcomes if o.case.holdout]
    print(f"{label} holdout only: {summary(hold)}")
    report = _report(outcomes)
    assert s["holdable_correct_rate"] >= 0.80, f"{label}: {s}\n{report}"
    assert s["lacking_refused_rate"] >= 0.90, f"{label}: {s}\n{report}"
    assert s["silently_wrong_rate"] <= 0.05, f"{label}: {s}\n{report}"
    return outcomes


def test_accuracy_against_the_shipped_bank(bank_index):
    outcomes = _check(bank_index, "shipped bank")
    # prompts whose correct takes the bank does not hold are refused there, not answered with others
    bank_ids = set(bank_index.ids)
    only_outside = [c for c in CASES if c.parts and any(not (p & bank_ids) for p in c.parts)]
    assert only_outside, "the set should have prompts answered only by takes outside the bank (e.g. 02_06)"
    for o in outcomes:
        if o.case in only_outside:
            assert o.status == "refused", (o.case.prompt, o.detail)


def test_accuracy_against_subset_tsv(subset_index):
    _check(subset_index, "subset.tsv")


def test_refusals_name_every_unmatched_word_and_suggest(bank_index):
    for c in CASES:
        if c.parts is not None:
            continue
        try:
            parse_prompt(c.prompt, bank_index)
        except PromptError as e:
            assert e.unmatched, (c.prompt, str(e))
            for w in e.unmatched:
                assert repr(w) in str(e), (c.prompt, w, str(e))
            assert e.nearest and "nearest:" in str(e), (c.prompt, str(e))


def test_one_error_names_every_unknown_word_of_every_part(bank_index):
    with pytest.raises(PromptError) as err:
        parse_prompt("a zombie swims, then golfs and rides a bicycle, then walks", bank_index)
    e = err.value
    assert e.unmatched == ("zombie", "swims", "golfs", "rides a bicycle")
    for word in e.unmatched:
        assert repr(word) in str(e)
    assert len(e.problems) == 3            # three parts refused, the walk is fine
    assert all(p["nearest"] for p in e.problems)
