"""parse_prompt: splitting, words, lengths, pace, honest refusals, determinism, the plan's dict."""

import json

import pytest

from motiongen.text import PromptError, TakeIndex, explain, parse_prompt


def ids(part):
    return set(part.take_ids)


# ---- parts ------------------------------------------------------------------------------------------

@pytest.mark.parametrize("prompt, parts", [
    ("walk then run", ["walk", "run"]),
    ("walk, and then run", ["walk", "run"]),
    ("walk; after that run", ["walk", "run"]),
    ("walk and run", ["walk", "run"]),
    ("sit and stand up", ["sit", "stand up"]),              # two motions: two parts
    ("jump up and down", ["jump up and down"]),             # "down" is no motion: one part
    ("walk and turn left", ["walk and turn left"]),         # a direction is no motion
    ("walk, slowly", ["walk, slowly"]),                     # only a pace: belongs to the part before
    ("walk for 3 seconds, then run and jump", ["walk for 3 seconds", "run", "jump"]),
])
def test_parts(small_index, prompt, parts):
    assert [p.text for p in parse_prompt(prompt, small_index).parts] == parts


def test_kind_words_still_work(small_index):
    plan = parse_prompt("walk then run", small_index)
    assert ids(plan.parts[0]) == {"t_walk1", "t_walk2", "t_sneak", "t_zombie"}   # every take that says walk
    assert ids(plan.parts[1]) == {"t_run1", "t_run2"}


def test_synonyms_and_base_forms(small_index):
    assert ids(parse_prompt("character climbs the stairs", small_index).parts[0]) == {"t_climb"}
    assert ids(parse_prompt("climb", small_index).parts[0]) == {"t_climb"}
    assert ids(parse_prompt("npc waves hello", small_index).parts[0]) == {"t_wave"}
    assert ids(parse_prompt("sneak forward", small_index).parts[0]) == {"t_sneak"}
    assert ids(parse_prompt("kick a ball", small_index).parts[0]) == {"t_kick"}
    assert ids(parse_prompt("pick up a box", small_index).parts[0]) == {"t_scoop"}
    assert ids(parse_prompt("sit on a chair", small_index).parts[0]) == {"t_sit"}
    jog, sprint = parse_prompt("jog then sprint", small_index).parts
    assert ids(jog) == ids(sprint) == {"t_run1", "t_run2"}
    assert (jog.pace, sprint.pace) == ("slow", "fast")


def test_a_users_own_take_list_answers_what_it_has(small_index):
    """The shipped bank has no zombie; this take list does."""
    assert ids(parse_prompt("zombie walk", small_index).parts[0]) == {"t_zombie"}


def test_pace_words(small_index):
    p = parse_prompt("walk slowly, then quickly run, then jump", small_index).parts
    assert [x.pace for x in p] == ["slow", "fast", None]
    with pytest.raises(PromptError, match="both slow and fast"):
        parse_prompt("walk slowly and quickly", small_index)


# ---- lengths ----------------------------------------------------------------------------------------

def test_one_is_never_a_length(small_index, bank_index):
    for index in (small_index, bank_index):
        part = parse_prompt("hops on one foot", index).parts[0]
        assert not part.seconds_given and part.seconds == 4.0
        assert [w.role for w in part.words if w.text == "one"] == ["soft"]
    assert parse_prompt("jump three times", small_index).parts[0].seconds == 4.0
    assert parse_prompt("hop on one foot for two seconds", small_index).parts[0].seconds == 2.0
    assert parse_prompt("hop for one second", small_index).parts[0].seconds == 1.0


@pytest.mark.parametrize("prompt, unit_seconds", [
    ("walk for 3 seconds", 3.0), ("walk 3 s", 3.0), ("walk 3s", 3.0), ("walk for 2.5 sec", 2.5),
    ("walk for three secs", 3.0), ("walk for 1 minute", 60.0),
])
def test_length_forms(small_index, prompt, unit_seconds):
    part = parse_prompt(prompt, small_index).parts[0]
    assert part.seconds_given and part.seconds == unit_seconds


def test_seconds_sharing(small_index):
    def lengths(prompt, seconds=None):
        return [p.seconds for p in parse_prompt(prompt, small_index, seconds=seconds).parts]

    assert lengths("walk then run then jump") == [4.0, 4.0, 4.0]          # no seconds: 4 s each
    assert lengths("walk", seconds=7) == [7.0]                             # one part takes it all
    assert lengths("walk then run then jump", seconds=12) == [4.0, 4.0, 4.0]
    assert lengths("walk then run", seconds=5) == [2.5, 2.5]               # shared in proportion
    assert lengths("walk for 2 s then run then jump", seconds=10) == [2.0, 4.0, 4.0]   # own kept, rest shared
    assert lengths("walk for 2 s then run") == [2.0, 4.0]
    assert lengths("walk for 2 s then run for 3 s", seconds=5) == [2.0, 3.0]
    plan = parse_prompt("walk for 2 s then run", small_index, seconds=9)
    assert plan.seconds == 9.0 and [p.seconds_given for p in plan.parts] == [True, False]
    with pytest.raises(PromptError, match="add up to 5 s, not the 6 s"):
        parse_prompt("walk for 2 s then run for 3 s", small_index, seconds=6)
    with pytest.raises(PromptError, match="leaving nothing"):
        parse_prompt("walk for 8 s then run", small_index, seconds=6)
    for bad in (0, -1, float("inf"), float("nan"), True, "4"):
        with pytest.raises(PromptError):
            parse_prompt("walk", small_index, seconds=bad)
    with pytest.raises(PromptError, match="two lengths"):
        parse_prompt("walk for 2 s for 3 s", small_index)


# ---- honest answers ---------------------------------------------------------------------------------

def test_box_is_never_boxing(small_index, bank_index):
    for index in (small_index, bank_index):
        boxing = {k for k, t in enumerate(index.takes) if "boxing" in t.tags or "box" in t.description.lower()}
        assert boxing, "the index should hold boxing takes for this test to mean anything"
        for prompt in ("pick up a box", "a person lifts a box", "lift the boxes", "carry a box", "a box",
                       "kick a box", "put the box down"):
            try:
                plan = parse_prompt(prompt, index)
            except PromptError:
                continue
            for part in plan.parts:
                assert not set(part.takes) & boxing, (prompt, part.descriptions)
    assert small_index.lemma("boxing") == "boxing" and small_index.lemma("boxes") == "box"


def test_motion_the_data_lacks_is_refused_with_every_word_named(bank_index):
    for prompt, words in [("swims", {"swims"}), ("golf swing", {"golf"}), ("do a handstand", {"handstand"}),
                          ("sweeps the floor", {"sweeps"}), ("drive a car", {"drive", "car"})]:
        with pytest.raises(PromptError) as err:
            parse_prompt(prompt, bank_index)
        assert set(err.value.unmatched) == words, (prompt, err.value.unmatched)
        assert "nearest:" in str(err.value) and err.value.nearest
        assert isinstance(err.value, ValueError)
    with pytest.raises(PromptError) as err:
        parse_prompt("sweep the floor", bank_index)
    assert any("mop floor" in n for n in err.value.nearest)       # the nearest the bank has


def test_words_the_takes_lack_together_are_refused(small_index):
    """Each word is in the data, but no take jumps to the left: refused, not answered with a jump."""
    with pytest.raises(PromptError) as err:
        parse_prompt("jump to the left", small_index)
    assert err.value.unmatched == ("left",)
    assert "no take has 'left' together with 'jump'" in str(err.value)
    with pytest.raises(PromptError, match="no take has 'jump' and 'kick' together"):
        parse_prompt("jump kick", small_index)     # jumps and kicks exist, a jumping kick does not


def test_a_negation_is_refused(small_index):
    with pytest.raises(PromptError) as err:
        parse_prompt("walk without stopping", small_index)
    assert "without" in err.value.unmatched


def test_a_typo_gets_a_spelling_suggestion(small_index):
    with pytest.raises(PromptError, match="did you mean 'climb'"):
        parse_prompt("climbb", small_index)


def test_no_motion_at_all(small_index):
    for prompt in ("a person", "slowly", "for 3 seconds"):
        with pytest.raises(PromptError):
            parse_prompt(prompt, small_index)
    for prompt in ("", "   ", None, 3):
        with pytest.raises(PromptError):
            parse_prompt(prompt, small_index)


# ---- the plan -----------------------------------------------------------------------------------------

def test_plan_is_deterministic_and_json(small_index):
    prompt = "a character sneaks forward, then climbs stairs for 3 s and waves"
    a = parse_prompt(prompt, small_index, seconds=10).to_dict()
    b = parse_prompt(prompt, small_index, seconds=10).to_dict()
    assert a == b
    assert json.loads(json.dumps(a)) == a                          # JSON-compatible as it is
    rebuilt = TakeIndex(small_index.takes)                         # not the cached object: built again
    assert rebuilt is not small_index
    assert parse_prompt(prompt, rebuilt, seconds=10).to_dict() == a
    loaded = TakeIndex.from_dict(json.loads(json.dumps(small_index.to_dict())))   # saved and loaded
    assert parse_prompt(prompt, loaded, seconds=10).to_dict() == a
    for part in a["parts"]:
        assert part["takes"] == sorted(part["takes"])              # index order
    assert a["index"] == {"fingerprint": small_index.fingerprint, "takes": len(small_index)}
    assert [p["seconds"] for p in a["parts"]] == [3.5, 3.0, 3.5]


def test_part_fields_and_masks(small_index):
    plan = parse_prompt("climb stairs then wave", small_index)
    climb, wave = plan.parts
    assert climb.take_ids == ("t_climb",) and climb.descriptions == ("climb 3 steps",)
    assert climb.takes == (small_index.ids.index("t_climb"),)
    assert climb.lemmas == ("climb", "stair") and climb.label == "climb"
    assert climb.score == 1.0 and climb.matched_seconds == 10.0
    assert "climb + step" in climb.why
    assert climb.mask(small_index.ids) == [i == "t_climb" for i in small_index.ids]
    assert wave.mask(["t_wave", "other"]) == [True, False]
    record = plan.segments_record(30.0)
    assert list(record) == ["0_climb", "1_wave"]
    assert record["1_wave"]["start_frame"] == 120 and record["1_wave"]["end_frame"] == 240


def test_explain_names_the_takes_and_why(small_index):
    text = explain(parse_prompt("a character climbs stairs, then npc waves for 3 s", small_index))
    assert "part 1 'a character climbs stairs'" in text and "part 2 'npc waves for 3 s': 3 s (its own)" in text
    assert "'climb 3 steps' x1 [t_climb]" in text
    assert "'stairs'" in text and "step" in text                 # how the word was read
    assert "ignored: 'a' (stop word), 'character' (who moves)" in text


def test_same_plan_in_every_process(tmp_path):
    """Nothing depends on set order: processes with other string hashes give the same bytes."""
    import os
    import subprocess
    import sys

    from tests.text.conftest import SMALL_TAKES, write_tsv

    tsv = write_tsv(tmp_path / "takes.tsv", SMALL_TAKES)
    script = (
        "import json, sys\n"
        "from motiongen.text import TakeIndex, parse_prompt, PromptError\n"
        "ix = TakeIndex.from_tsv(sys.argv[1])\n"
        "out = [ix.to_dict()]\n"
        "for p in ['sneak forward then climb stairs and wave', 'walk slowly for 2 s, run', 'swim', 'jump left']:\n"
        "    try:\n"
        "        out.append(parse_prompt(p, ix, seconds=9).to_dict())\n"
        "    except PromptError as e:\n"
        "        out.append(str(e))\n"
        "print(json.dumps(out, sort_keys=True))\n")
    runs = [subprocess.run([sys.executable, "-c", script, str(tsv)], capture_output=True, text=True, check=True,
                           env={**os.environ, "PYTHONHASHSEED": seed}).stdout for seed in ("1", "2")]
    assert runs[0] == runs[1] and runs[0]
