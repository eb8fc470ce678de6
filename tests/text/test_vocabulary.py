"""The vocabulary tables: written in lemma form, and the synonyms the issue asks for."""

import pytest

from motiongen.text import vocabulary as V
from motiongen.text.index import OVERRIDES, TakeIndex, Take


def test_table_words_are_lemmas():
    """Every word of the tables is what simplemma gives for it (or an override), so a table entry
    matches all inflections of its word."""
    import simplemma

    words = set()
    for phrase, (concept, implies, _) in V.LEXICON.items():
        words.update(phrase.split())
    words |= V.MOTIONS | V.SOFT | set(V.RELATED)
    bad = sorted(w for w in words if "_" not in w and w not in OVERRIDES.values() and w not in OVERRIDES
                 and simplemma.lemmatize(w, lang="en").lower() != w
                 and w not in V.STOP_WORDS | V.ARTICLES)
    assert not bad, f"not in lemma form: {bad}"


def test_tables_are_consistent():
    concepts = {c for c, _, _ in V.LEXICON.values()}
    for concept, implies, pace in V.LEXICON.values():
        assert pace in (None, "slow", "fast")
        for c in implies:
            assert c in concepts or c in V.MOTIONS | V.SOFT, c
    assert not (V.MOTIONS & V.SOFT)
    assert set(V.PACE_WORDS.values()) == {"slow", "fast"}
    assert not (set(V.PACE_WORDS) & V.STOP_WORDS)


@pytest.fixture(scope="module")
def index():
    return TakeIndex.from_takes([Take("a", "walk", ("walk",), 10.0)])


@pytest.mark.parametrize("words, concept", [
    ("stairs", "step"), ("steps", "step"), ("staircase", "step"),
    ("chair", "stool"), ("stools", "stool"), ("stepstool", "stool"),
    ("stealthily", "stealth"), ("tiptoe", "stealth"), ("sneaking", "stealth"),
    ("pick up", "pick_up"), ("picked up", "pick_up"), ("scoop up", "pick_up"), ("lifts", "pick_up"),
    ("jogging", "run"), ("sprints", "run"), ("ran", "run"),
    ("crouch", "duck"), ("crouching", "duck"), ("swing", "swing"), ("swung", "swing"),
    ("roundhouse kick", "roundhouse"), ("mawashigeri", "roundhouse"), ("t-rex", "dinosaur"),
    ("turns", "turn"), ("veers", "veer"), ("backwards", "backward"),
])
def test_synonyms(index, words, concept):
    from motiongen.text.index import match_phrases, tokenize

    lemmas = [index.lemma(t.text) for t in tokenize(words)]
    phrases, left = match_phrases(lemmas, list(range(len(lemmas))), min_words=1)
    assert not left and [p.concept for p in phrases] == [concept], (words, lemmas, phrases)


def test_what_words_imply():
    assert V.LEXICON["sneak"] == ("stealth", ("walk",), None)       # a sneak is a stealthy walk
    assert V.LEXICON["sprint"] == ("run", (), "fast")               # a sprint is a fast run
    assert V.LEXICON["jog"] == ("run", (), "slow")
    assert V.PACE_WORDS["slowly"] == "slow" and V.PACE_WORDS["quickly"] == "fast"
    for direction in ("left", "right", "backward", "turn"):
        assert direction not in V.SOFT and direction not in V.MOTIONS   # required: the takes must have it
    assert "box" in V.SOFT and "boxing" in V.MOTIONS                 # a box is a thing, boxing a motion
    assert "one" in V.NUMBER_WORDS and "one" not in V.TIME_UNITS


@pytest.mark.parametrize("word, lemma", [
    ("gets", "get"), ("kids", "kid"), ("guards", "guard"), ("jumping", "jump"), ("climbs", "climb"),
    ("stairs", "stair"), ("boxing", "boxing"), ("boxes", "box"), ("left", "left"), ("sat", "sit"),
    ("stood", "stand"), ("feet", "foot"), ("swam", "swim"), ("cartwheeling", "cartwheel"), ("hopping", "hop"),
])
def test_lemmas(index, word, lemma):
    assert index.lemma(word) == lemma
