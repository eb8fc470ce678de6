"""The take index: what the data says about each take, read into concepts a prompt can be matched on.

A :class:`TakeIndex` holds, for every take (an id, its description, its tags, its length in seconds),
the concepts of its description and tags (:mod:`motiongen.text.vocabulary`): "climb 3 steps" is
{climb, 3, step}, "Mawashigeri" is {roundhouse, kick, martial_arts}. It is built from the shipped genmm
bank (:meth:`TakeIndex.from_generator`, the takes in the bank's trial order, so a take's position in
the index is its trial index in the bank) or from a subset.tsv-like table (:meth:`TakeIndex.from_tsv`).

Lemmas come from simplemma (its English dictionary ships in the wheel). Loading that dictionary takes
about 0.4 s, so it is loaded only to *build* an index: the index then keeps, as :attr:`TakeIndex.forms`,
every inflected form whose lemma is a word it knows (the vocabulary tables and the take descriptions),
and parsing a prompt looks words up there, never in simplemma. An index built once is cached for the
process (same takes -> same object), and :meth:`TakeIndex.to_dict` / :meth:`TakeIndex.from_dict` keep one
on disk or in a checkpoint, loaded in milliseconds without simplemma.
"""

from __future__ import annotations

import csv
import functools
import hashlib
import json
import re
import unicodedata
from dataclasses import dataclass
from pathlib import Path

from motiongen.text import vocabulary as V

#: the lemmatiser the index's forms come from (part of its fingerprint)
LEMMATISER = "simplemma"

#: lemmas simplemma gets wrong for motion prompts ("boxing" is not the lemma "box": a box is a thing)
OVERRIDES = {
    "boxing": "boxing", "boxings": "boxing", "bent": "bend", "jetes": "jete", "folding": "fold", "pied": "pied",
    "dove": "dive", "rose": "rise", "left": "left", "leapt": "leap", "sprang": "spring", "stairs": "stair",
    "forwards": "forward", "backwards": "backwards", "sideways": "sideways", "underneath": "underneath",
    "sits": "sit", "sitting": "sit", "ups": "up", "arts": "art", "sports": "sport",
    "cola": "cola", "rugged": "rugged", "cycling": "cycling", "fencing": "fencing",
}

_TOKEN = re.compile(r"\d+(?:\.\d+)?|[a-z_]+(?:'[a-z]+)*|[,;.!?]")


@dataclass(frozen=True)
class Token:
    """One token of a text: ``text`` (lower-cased, apostrophes dropped) at ``start``..``end`` of the
    original, ``kind`` one of "word", "number", "punct"."""

    text: str
    start: int
    end: int
    kind: str


def _fold(text: str) -> str:
    """Lower case, accents off ("jeté" -> "jete"), curly apostrophes straight; same length as ``text``
    where it can be (so token positions index the original)."""
    out = []
    for ch in text.lower().replace("\u2019", "'"):
        base = unicodedata.normalize("NFKD", ch)
        base = "".join(c for c in base if not unicodedata.combining(c))
        out.append(base if len(base) == 1 else ch)
    return "".join(out)


def tokenize(text: str) -> list[Token]:
    """Lower-cased words, numbers and punctuation of ``text`` with their positions. Apostrophes are
    dropped ("I'm" -> "im"); hyphens and slashes separate words ("push-ups", "run/jog")."""
    out: list[Token] = []
    for m in _TOKEN.finditer(_fold(text)):
        s = m.group(0)
        kind = "number" if s[0].isdigit() else "punct" if s in V.PUNCTUATION else "word"
        out.append(Token(s.replace("'", ""), m.start(), m.end(), kind))
    return out


@dataclass(frozen=True)
class Take:
    """One take of the data: ``id`` (e.g. "14_21"), ``description`` ("climb 3 steps"), ``tags``
    (("everyday",)) and ``seconds`` of motion."""

    id: str
    description: str
    tags: tuple[str, ...]
    seconds: float


@dataclass(frozen=True)
class Phrase:
    """A matched phrase: ``concept`` (None for a word the lexicon lacks: its lemma is the concept),
    ``implies`` and ``pace`` from the lexicon, the token positions ``first``..``last`` it covers."""

    concept: str
    implies: tuple[str, ...]
    pace: str | None
    first: int
    last: int
    known: bool


@functools.lru_cache(maxsize=1)
def _lexicon() -> tuple[dict[tuple[str, ...], tuple[str, tuple[str, ...], str | None]], int]:
    """The lexicon keyed by lemma tuples, and its longest phrase (in words)."""
    table = {tuple(k.split()): v for k, v in V.LEXICON.items()}
    return table, max(len(k) for k in table)


@functools.lru_cache(maxsize=1)
def concept_implies() -> dict[str, frozenset[str]]:
    """concept -> every concept some phrase of it implies (for "is this take more than was asked")."""
    out: dict[str, set[str]] = {}
    for concept, implies, _ in V.LEXICON.values():
        out.setdefault(concept, set()).update(implies)
    return {k: frozenset(v) for k, v in out.items()}


def match_phrases(lemmas: list[str], positions: list[int], *, min_words: int) -> tuple[list[Phrase], list[int]]:
    """Greedy longest-first lexicon phrases of at least ``min_words`` words in ``lemmas`` (positions:
    each lemma's token index). Returns the phrases and the indices (into ``lemmas``) left over."""
    table, longest = _lexicon()
    phrases: list[Phrase] = []
    left: list[int] = []
    i = 0
    while i < len(lemmas):
        for n in range(min(longest, len(lemmas) - i), min_words - 1, -1):
            entry = table.get(tuple(lemmas[i:i + n]))
            if entry is not None:
                phrases.append(Phrase(entry[0], entry[1], entry[2], positions[i], positions[i + n - 1], True))
                i += n
                break
        else:
            left.append(i)
            i += 1
    return phrases, left


def phrases_skipping_articles(words: list[str], lemmas: list[str], run: list[int]) -> tuple[list[Phrase], list[int]]:
    """Multi-word phrases in the tokens ``run`` (indices into ``words``/``lemmas``), articles skipped
    ("climb the stairs", "sit on the floor"). Returns the phrases and the token indices left over."""
    sub = [i for i in run if words[i] not in V.ARTICLES]
    phrases, left = match_phrases([lemmas[i] for i in sub], sub, min_words=2)
    rest = sorted([sub[j] for j in left] + [i for i in run if words[i] in V.ARTICLES])
    # an article inside a phrase belongs to it
    inside = {i for p in phrases for i in range(p.first, p.last + 1)}
    return phrases, [i for i in rest if i not in inside]


def number_concept(token: str) -> str | None:
    """"3", "three" -> "3"; "2.5" -> "2.5"; anything else None (numbers are soft concepts)."""
    if token in V.NUMBER_WORDS:
        value = float(V.NUMBER_WORDS[token])
    elif token[:1].isdigit():
        value = float(token)
    else:
        return None
    return str(int(value)) if value == int(value) else str(value)


def is_ignored(word: str, lemma: str) -> str | None:
    """Why a word is ignored ("stop word", "who moves", "animation word"), or None."""
    for w in (word, lemma):
        if w in V.STOP_WORDS:
            return "stop word"
        if w in V.PERSON_WORDS:
            return "who moves"
        if w in V.ANIMATION_WORDS:
            return "animation word"
        if w in V.TIME_UNITS:
            return "time unit without a number"
    return None


def universe() -> frozenset[str]:
    """Every lemma the concept tables name (written in lemma form: tests/text/test_vocabulary.py checks
    it): their inflections are what an index's forms map to them."""
    words: set[str] = set()
    for phrase, (concept, implies, _) in V.LEXICON.items():
        words.update(phrase.split())
        words.add(concept)
        words.update(implies)
    words |= V.MOTIONS | V.SOFT | set(V.PERSON_MOTIONS)
    for k, v in V.RELATED.items():
        words.add(k)
        words.update(v)
    words |= set(OVERRIDES.values())
    return frozenset(w for w in words if "_" not in w or w in V.LEXICON)


def word_lists() -> frozenset[str]:
    """The words of the lists matched by surface or lemma (stop, person, animation, pace, negation,
    number and time words): some are inflected ("gets", "seconds"), so only those simplemma keeps as
    they are join the known lemmas (the others reach theirs: "gets" -> "get")."""
    return frozenset(V.STOP_WORDS | V.PERSON_WORDS | V.ANIMATION_WORDS | V.NEGATIONS | set(V.PACE_WORDS)
                     | set(V.NUMBER_WORDS) | set(V.TIME_UNITS) | V.ARTICLES)


class _Simplemma:
    """simplemma, loaded on first use (about 0.4 s: its English dictionary is decoded in Python)."""

    @classmethod
    def lemma(cls, word: str) -> str:
        import simplemma

        return simplemma.lemmatize(word, lang="en").lower()

    @classmethod
    def inverse(cls, lemmas: frozenset[str]) -> dict[str, str]:
        """Every dictionary form whose lemma is in ``lemmas``: {form: lemma}."""
        from simplemma.strategies.dictionaries.dictionary_factory import DEFAULT_DICTIONARY_FACTORY

        d = DEFAULT_DICTIONARY_FACTORY.get_dictionary("en")
        raw = getattr(d, "_dict", None)   # bytes -> bytes: 10x faster to scan than the str view
        out: dict[str, str] = {}
        if isinstance(raw, dict):
            wanted = {w.encode(): w for w in lemmas}
            for k, v in raw.items():
                w = wanted.get(v)
                if w is not None:
                    out[k.decode()] = w
        else:
            for k, v in d.items():
                if v in lemmas:
                    out[k] = v
        return {k: v for k, v in out.items() if k.isalpha() and k.islower()}


def _suffix_lemma(word: str, known: frozenset[str] | set[str]) -> str | None:
    """A known lemma reached by stripping a regular English ending ("cartwheeling" -> "cartwheel")."""
    cands = []
    for suf, rep in (("ies", "y"), ("es", ""), ("s", ""), ("ing", ""), ("ing", "e"), ("ed", ""), ("ed", "e"),
                     ("ly", "")):
        if word.endswith(suf) and len(word) > len(suf) + 2:
            stem = word[: -len(suf)]
            cands.append(stem + rep)
            if suf in ("ing", "ed") and len(stem) > 2 and stem[-1] == stem[-2]:
                cands.append(stem[:-1])   # "hopping" -> "hop"
    for c in cands:
        if c in known:
            return c
    return None


def _take_words(take: Take) -> list[str]:
    """The words of a take's description and tags (tags keep their underscores: "martial_arts")."""
    words = [t.text for t in tokenize(take.description) if t.kind != "punct"]
    for tag in take.tags:
        words.append(tag.strip().lower())
    return words


class TakeIndex:
    """The takes of a bank (or of a take list) and the concepts each one's description and tags hold.

    ``takes`` (tuple of :class:`Take`, in the bank's trial order), ``concepts[k]`` (frozenset: every
    concept of take k, implied ones included), ``motions[k]`` (the motions its description itself names),
    ``vocabulary`` (every concept of any take), ``forms`` ({word: lemma} for the words the index knows),
    ``fingerprint`` (sha256 of the takes, the vocabulary version and the lemmatiser: what a plan records).
    """

    def __init__(self, takes, *, forms: dict[str, str] | None = None):
        self.takes: tuple[Take, ...] = tuple(takes)
        if not self.takes:
            raise ValueError("a take index needs at least one take")
        ids = [t.id for t in self.takes]
        if len(set(ids)) != len(ids):
            raise ValueError("take ids must be unique")
        self.forms: dict[str, str] = dict(forms) if forms is not None else self._build_forms(self.takes)
        self._known = frozenset(self.forms.values())
        self.concepts: tuple[frozenset[str], ...]
        self.motions: tuple[frozenset[str], ...]
        concepts, motions = [], []
        for take in self.takes:
            c, m = self._take_concepts(take)
            concepts.append(c)
            motions.append(m)
        self.concepts, self.motions = tuple(concepts), tuple(motions)
        self.vocabulary: frozenset[str] = frozenset().union(*self.concepts)
        payload = json.dumps([[t.id, t.description, list(t.tags), t.seconds] for t in self.takes])
        self.fingerprint = hashlib.sha256(
            f"{V.VOCABULARY_VERSION}:{LEMMATISER}:{payload}".encode()).hexdigest()

    # ---- construction -----------------------------------------------------------------------------
    @staticmethod
    def _build_forms(takes: tuple[Take, ...]) -> dict[str, str]:
        """{form: lemma} for the vocabulary's lemmas and the takes' words, from simplemma."""
        base = universe()
        base = base | frozenset(w for w in word_lists() - base if w.isalpha() and _Simplemma.lemma(w) == w)

        def lemma(w: str) -> str:
            if w in OVERRIDES:
                return OVERRIDES[w]
            if w in base or "_" in w or not w.isalpha():
                return w
            return _Simplemma.lemma(w)

        described: dict[str, str] = {}
        for take in takes:
            for w in _take_words(take):
                if w.isalpha() or "_" in w:
                    described[w] = lemma(w)
        known = base | frozenset(described.values())
        forms = _Simplemma.inverse(known)
        forms.update({w: w for w in known})      # a known lemma is its own lemma ("left", not "leave")
        forms.update(described)
        forms.update(OVERRIDES)
        return dict(sorted(forms.items()))

    @classmethod
    def from_takes(cls, takes) -> "TakeIndex":
        """The index of ``takes`` (an iterable of :class:`Take`), cached: the same takes give the same
        index object for the life of the process."""
        return _cached_index(tuple(takes))

    @classmethod
    def from_meta(cls, ids, descriptions, tags, seconds) -> "TakeIndex":
        """From parallel lists: take ids, descriptions, tags (comma-joined strings or lists), seconds."""
        ids, descriptions, tags, seconds = list(ids), list(descriptions), list(tags), list(seconds)
        if not (len(ids) == len(descriptions) == len(tags) == len(seconds)):
            raise ValueError(f"ids, descriptions, tags and seconds differ in length: "
                             f"{len(ids)}, {len(descriptions)}, {len(tags)}, {len(seconds)}")
        takes = []
        for i, d, g, s in zip(ids, descriptions, tags, seconds):
            g = [x for x in (g.split(",") if isinstance(g, str) else g)]
            takes.append(Take(str(i), str(d), tuple(x.strip() for x in g if str(x).strip()), float(s)))
        return cls.from_takes(takes)

    @classmethod
    def from_generator(cls, generator) -> "TakeIndex":
        """The takes of a loaded genmm generator's bank, in its trial order (index k = bank trial k):
        ``meta['trial_ids' | 'trial_descriptions' | 'trial_tags']`` and each trial's frames
        (``net.offsets``) at the bank's fps."""
        meta = generator.meta
        offsets = [int(x) for x in generator.net.offsets.cpu().numpy()]
        ids = meta.get("trial_ids") or []
        if len(ids) != len(offsets) - 1:
            raise ValueError("this bank records no trial ids/descriptions for its trials; rebuild it from a dataset "
                             "prepared with an index (subset.tsv)")
        fps = float(generator.fps)
        seconds = [(b - a) / fps for a, b in zip(offsets[:-1], offsets[1:])]
        return cls.from_meta(ids, meta.get("trial_descriptions") or [""] * len(ids),
                             meta.get("trial_tags") or [""] * len(ids), seconds)

    @classmethod
    def from_tsv(cls, path) -> "TakeIndex":
        """From a subset.tsv-like table (tab-separated, a header line): a take id column (``motion_id``
        or ``id``), ``description``, optional ``tags`` (comma-separated) and the take's length: ``seconds``,
        else ``amc_frames`` / ``fps`` (fps 120 when absent), else ``bvh_frames`` / 120, else 0."""
        path = Path(path)
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f, delimiter="\t"))
        if not rows:
            raise ValueError(f"{path}: no takes (a header line and one row per take expected)")
        head = rows[0].keys()
        id_col = "motion_id" if "motion_id" in head else "id" if "id" in head else None
        if id_col is None or "description" not in head:
            raise ValueError(f"{path}: expected columns motion_id (or id) and description, got {', '.join(head)}")

        def seconds(r: dict) -> float:
            for key, div in (("seconds", None), ("amc_frames", r.get("fps") or 120), ("bvh_frames", 120)):
                v = (r.get(key) or "").strip()
                if v:
                    try:
                        return float(v) if div is None else float(v) / float(div)
                    except ValueError:
                        raise ValueError(f"{path}: take {r[id_col]}: {key} {v!r} is not a number") from None
            return 0.0

        return cls.from_meta([r[id_col].strip() for r in rows], [r["description"] or "" for r in rows],
                             [r.get("tags") or "" for r in rows], [seconds(r) for r in rows])

    def to_dict(self) -> dict:
        """A JSON-compatible dict that :meth:`from_dict` turns back into this index (without simplemma)."""
        return {"format": "motiongen.text.TakeIndex", "vocabulary_version": V.VOCABULARY_VERSION,
                "lemmatiser": LEMMATISER, "fingerprint": self.fingerprint,
                "takes": [[t.id, t.description, list(t.tags), t.seconds] for t in self.takes],
                "forms": self.forms}

    @classmethod
    def from_dict(cls, data: dict) -> "TakeIndex":
        """The index :meth:`to_dict` wrote (ValueError when the vocabulary changed since: rebuild it)."""
        if not isinstance(data, dict) or data.get("format") != "motiongen.text.TakeIndex":
            raise ValueError("not a motiongen.text.TakeIndex dict")
        if data.get("vocabulary_version") != V.VOCABULARY_VERSION:
            raise ValueError(f"take index of vocabulary version {data.get('vocabulary_version')}, this motiongen has "
                             f"{V.VOCABULARY_VERSION}: rebuild it")
        takes = tuple(Take(str(i), str(d), tuple(g), float(s)) for i, d, g, s in data["takes"])
        return cls(takes, forms=data["forms"])

    # ---- words --------------------------------------------------------------------------------------
    def lemma(self, word: str) -> str:
        """The lemma of a lower-cased word: the overrides, the index's forms, a regular ending stripped
        to reach a known lemma, else the word itself."""
        if word in OVERRIDES:
            return OVERRIDES[word]
        hit = self.forms.get(word)
        if hit is not None:
            return hit
        return _suffix_lemma(word, self._known) or word

    def _take_concepts(self, take: Take) -> tuple[frozenset[str], frozenset[str]]:
        """(every concept of the take, the motions its description names) from its words."""
        concepts: set[str] = set()
        motions: set[str] = set()
        desc_words = [t.text for t in tokenize(take.description) if t.kind != "punct"]
        for source, words in (("description", desc_words), ("tags", [g.strip().lower() for g in take.tags])):
            lemmas = [self.lemma(w) for w in words]
            for p in analyse(words, lemmas):
                concepts.add(p.concept)
                concepts.update(p.implies)
                if source == "description" and p.concept in V.MOTIONS:
                    motions.add(p.concept)
        return frozenset(concepts), frozenset(motions)

    # ---- sizes ------------------------------------------------------------------------------------
    def __len__(self) -> int:
        return len(self.takes)

    @property
    def ids(self) -> tuple[str, ...]:
        return tuple(t.id for t in self.takes)

    def seconds_of(self, indices) -> float:
        """Total seconds of the takes at ``indices``."""
        return float(sum(self.takes[k].seconds for k in indices))

    def __repr__(self) -> str:
        return f"TakeIndex({len(self.takes)} takes, {self.seconds_of(range(len(self))):.0f} s, {self.fingerprint[:12]})"


def analyse(words: list[str], lemmas: list[str]) -> list[Phrase]:
    """The concepts of a description's words (their lemmas given): multi-word phrases first (they may
    hold stop words: "range of motion"), then stop words, person and animation words and pace words are
    dropped and the rest is read as phrases or single words. Numbers become number concepts."""
    pass1, rest = phrases_skipping_articles(words, lemmas, list(range(len(lemmas))))
    out = list(pass1)
    for run in _runs(rest):
        keep = [i for i in run if not is_ignored(words[i], lemmas[i]) and words[i] not in V.PACE_WORDS
                and lemmas[i] not in V.PACE_WORDS]
        phrases, left = match_phrases([lemmas[i] for i in keep], keep, min_words=1)
        out += phrases
        for j in left:
            i = keep[j]
            num = number_concept(words[i])
            out.append(Phrase(num or lemmas[i], (), None, i, i, False))
    return sorted(out, key=lambda p: p.first)


def _runs(indices: list[int]) -> list[list[int]]:
    """Consecutive runs of sorted indices ([1, 2, 4] -> [[1, 2], [4]]): a phrase never spans a gap."""
    runs: list[list[int]] = []
    for i in indices:
        if runs and runs[-1][-1] == i - 1:
            runs[-1].append(i)
        else:
            runs.append([i])
    return runs


@functools.lru_cache(maxsize=8)
def _cached_index(takes: tuple[Take, ...]) -> TakeIndex:
    return TakeIndex(takes)
