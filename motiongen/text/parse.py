"""Prompts in words -> a plan of parts, each matched against the takes of a :class:`TakeIndex`.

``parse_prompt("a character climbs stairs, then waves for 3 s", index)`` gives a :class:`PromptPlan` of
two :class:`PromptPart`: the takes whose descriptions say "climb 3 steps", then those that say "direct
traffic, wave, point" (3 s). How a part is read (see :mod:`motiongen.text.vocabulary` for the tables):

* **Parts.** Commas, ";", ".", "then", "and then", "after that", "afterwards", "followed by", "finally"
  end a part. "and" ends one only when both sides name a motion ("walk and run" is two parts; "jump up
  and down" and "walk and turn left" are one). A part that names no motion, only a pace or a length
  ("walk, slowly"), belongs to the part before it.
* **Words.** Each word is lemmatised (the index's forms, from simplemma) and read as a lexicon phrase
  (longest first: "pick up", "climb stairs" -> climb + step), a pace ("slowly"), a length (a number
  followed by a time unit: "for 3 seconds", "2.5 s"; "hops on one foot" has no length), or ignored (stop
  words, who moves, animation words). Every other word is a concept: a **motion**, a **required** word
  (objects, directions, anything the lexicon does not know) or a **soft** one (particles, body parts,
  places, generic objects such as "box", numbers).
* **Matching.** A take is a candidate when it has one of the part's motions (a part without motions:
  its required words). Candidates are scored 8 per motion, 4 per required word, 2 per implied concept
  ("sneak" implies walk, "a dancer" dance) and 1 per soft word they have, and the best-scoring ones are
  kept. Of those, the takes that are *only* what was asked (their descriptions name no other motion:
  "run", not "Run Jump Over") are kept alone when they hold at least ``MIN_KIND_SECONDS`` (30 s).
* **Honesty.** A part is refused when a motion or required word is not in the data at all, or no kept
  take has it (nothing jumps to the left). One :class:`PromptError` names every such word of every part
  and the nearest motions the data has. Soft words the data lacks are ignored and listed ("box: not in
  the data, ignored"): a box is not boxing, and "one" is not a length.
* **Lengths.** A part's own length stays. With ``seconds`` given, the other parts share what is left in
  equal proportion (one part takes all of it); without, each lasts ``PROMPT_SEGMENT_SECONDS`` (4 s).

Deterministic: the same prompt and index give the same plan, takes in index order.
"""

from __future__ import annotations

import difflib
import math
from dataclasses import dataclass

from motiongen.mocap.kinds import MIN_KIND_SECONDS, PROMPT_SEGMENT_SECONDS
from motiongen.text import vocabulary as V
from motiongen.text.index import (
    Phrase, TakeIndex, Token, _runs, concept_implies, is_ignored, match_phrases, number_concept,
    phrases_skipping_articles, tokenize,
)

#: weights of what a take has of a part (integers: ties are exact)
W_MOTION, W_REQUIRED, W_IMPLIED, W_SOFT = 8, 4, 2, 1
#: at most this many suggestions in a refusal
NEAREST = 4


class PromptError(ValueError):
    """A prompt the data cannot answer. ``problems``: one dict per refused part (``part`` number,
    ``text``, ``words``: the words as typed, ``reason``, ``nearest``: descriptions the data has);
    ``unmatched``: every refused word of the prompt, in order; ``nearest``: all suggestions."""

    def __init__(self, message: str, problems: list[dict] | None = None):
        super().__init__(message)
        self.problems = problems or []
        self.unmatched = tuple(w for p in self.problems for w in p.get("words", ()))
        self.nearest = tuple(dict.fromkeys(n for p in self.problems for n in p.get("nearest", ())))


@dataclass(frozen=True)
class WordReading:
    """How one word or phrase of a part was read: ``text`` as typed, ``lemma`` (lemmas, space-joined),
    ``role`` ("motion", "required", "soft", "implied", "pace", "length", "ignored", "unknown"),
    ``concept`` (None for pace/length/ignored) and a ``note`` (why)."""

    text: str
    lemma: str
    role: str
    concept: str | None
    note: str

    def to_dict(self) -> dict:
        return {"text": self.text, "lemma": self.lemma, "role": self.role, "concept": self.concept, "note": self.note}


@dataclass(frozen=True)
class PromptPart:
    """One part of a prompt and the takes that answer it.

    ``text`` (the part as typed), ``lemmas`` (of its words), ``words`` (:class:`WordReading` each),
    ``takes`` (indices into the index's order — for an index built from a genmm bank, its trial
    indices), ``take_ids`` and ``descriptions`` of those takes, ``scores`` (each take's share of what the
    part asked, 0..1), ``reasons`` (what each take has of the part: "climb + step"), ``score`` (the
    best), ``why`` (one line), ``pace`` ("slow", "fast" or None),
    ``seconds`` (its length in the clip), ``seconds_given`` (the part said its own length) and
    ``matched_seconds`` (how much motion the matched takes hold).
    """

    text: str
    lemmas: tuple[str, ...]
    words: tuple[WordReading, ...]
    takes: tuple[int, ...]
    take_ids: tuple[str, ...]
    descriptions: tuple[str, ...]
    scores: tuple[float, ...]
    reasons: tuple[str, ...]
    score: float
    why: str
    pace: str | None
    seconds: float
    seconds_given: bool
    matched_seconds: float

    @property
    def label(self) -> str:
        """A short name of the part for segment names: its motions ("climb"), else its other concepts."""
        names = [w.concept for w in self.words if w.role == "motion" and w.concept]
        names = names or [w.concept for w in self.words if w.role == "required" and w.concept]
        return "+".join(dict.fromkeys(names)) or "any"

    @property
    def name(self) -> str:
        """What the part says, in its own words: the words read as motions (a one-word motion in its base
        form), objects and refinements, lower-cased ("climb stairs" of "a character climbs stairs for
        3 s", "walk" of "a person walks slowly"); else its label."""
        words = [w.lemma if (w.role == "motion" and " " not in w.text.strip()) else w.text.lower()
                 for w in self.words if w.role in ("motion", "required", "soft", "implied")]
        return " ".join(" ".join(words).split()) or self.label

    def mask(self, trial_ids) -> "list[bool]":
        """A bool per trial of ``trial_ids`` (a bank's ``meta['trial_ids']``): True for the matched
        takes. By id, so it is right even for an index whose order is not the bank's."""
        wanted = set(self.take_ids)
        return [str(t) in wanted for t in trial_ids]

    def to_dict(self) -> dict:
        return {"text": self.text, "lemmas": list(self.lemmas), "words": [w.to_dict() for w in self.words],
                "takes": list(self.takes), "take_ids": list(self.take_ids), "descriptions": list(self.descriptions),
                "scores": list(self.scores), "reasons": list(self.reasons), "score": self.score, "why": self.why, "pace": self.pace,
                "seconds": self.seconds, "seconds_given": self.seconds_given, "matched_seconds": self.matched_seconds,
                "label": self.label, "name": self.name}


@dataclass(frozen=True)
class PromptPlan:
    """A parsed prompt: ``text``, its ``parts`` in order, the clip's ``seconds`` (their sum) and the
    index it was matched against (``index_fingerprint``, ``index_takes``)."""

    text: str
    parts: tuple[PromptPart, ...]
    seconds: float
    index_fingerprint: str
    index_takes: int

    def to_dict(self) -> dict:
        """JSON-compatible: for the manifest record, USD customData and glTF extras."""
        return {"prompt": self.text, "seconds": self.seconds, "index": {"fingerprint": self.index_fingerprint,
                                                                          "takes": self.index_takes},
                "parts": [p.to_dict() for p in self.parts]}

    def segments_record(self, fps: float) -> dict:
        """The named time ranges of the parts, like a sequence's ``extra.segments``:
        ``{"0_climb": {"prompt": part text, "takes": ids, "pace", "start_s", "end_s", "start_frame",
        "end_frame"}}`` (frames at ``fps``; the last part ends at the clip's last frame)."""
        out = {}
        total = int(round(self.seconds * fps))
        for n, (p, (a, b)) in enumerate(zip(self.parts, self.segment_bounds())):
            out[f"{n}_{p.label}"] = {"prompt": p.text, "takes": list(p.take_ids), "pace": p.pace,
                                     "start_s": a, "end_s": b, "start_frame": int(round(a * fps)),
                                     "end_frame": total if n == len(self.parts) - 1 else int(round(b * fps))}
        return out

    def segment_bounds(self) -> list[tuple[float, float]]:
        """(start, end) seconds of each part in the clip."""
        out, t = [], 0.0
        for p in self.parts:
            out.append((t, t + p.seconds))
            t += p.seconds
        return out


# ---- reading a part's words ------------------------------------------------------------------------

@dataclass
class _Item:
    """A concept of a part being read (internal): ``reading`` plus what matching needs."""

    reading: WordReading
    implies: tuple[str, ...] = ()
    pace: str | None = None


def _read(tokens: list[Token], text: str, index: TakeIndex) -> tuple[list[_Item], float | None, str | None, list[str]]:
    """A part's tokens -> (its items in order, its own length in seconds or None, its pace or None,
    problems of its own (two lengths, both slow and fast))."""
    words = [t.text for t in tokens]
    lemmas = [index.lemma(w) if t.kind == "word" else w for w, t in zip(words, tokens)]
    items: dict[int, _Item] = {}
    problems: list[str] = []
    seconds: float | None = None
    pace_words: list[tuple[str, str]] = []
    used: set[int] = set()

    def surface(a: int, b: int) -> str:
        return text[tokens[a].start:tokens[b].end]

    # lengths: a number followed by a time unit ("for 3 seconds", "3s", "three secs")
    for i in range(len(tokens) - 1):
        value = _number(words[i])
        if value is not None and words[i + 1] in V.TIME_UNITS:
            length = value * V.TIME_UNITS[words[i + 1]]
            items[i] = _Item(WordReading(surface(i, i + 1), f"{lemmas[i]} {lemmas[i + 1]}", "length", None,
                                         f"{length:g} s"))
            used.update((i, i + 1))
            if seconds is not None:
                problems.append(f"gives two lengths ({seconds:g} s and {length:g} s)")
            seconds = length if seconds is None else seconds
    free = [i for i in range(len(tokens)) if i not in used and tokens[i].kind != "punct"]
    # phrases that may hold stop words ("get up", "act like", "range of motion"), then the rest
    for run in _runs(free):
        phrases, left = phrases_skipping_articles(words, lemmas, run)
        for p in phrases:
            items[p.first] = _concept_item(p, surface(p.first, p.last), " ".join(lemmas[p.first:p.last + 1]))
            used.update(range(p.first, p.last + 1))
        keep = []
        for i in left:
            w, lem = words[i], lemmas[i]
            why = is_ignored(w, lem)
            pace = V.PACE_WORDS.get(w) or V.PACE_WORDS.get(lem)
            if pace is not None:
                items[i] = _Item(WordReading(surface(i, i), lem, "pace", None, pace))
                pace_words.append((w, pace))
            elif w in V.NEGATIONS or lem in V.NEGATIONS:
                items[i] = _Item(WordReading(surface(i, i), lem, "unknown", lem, "a negation: motiongen cannot leave "
                                                                                "a motion out"))
            elif lem in V.PERSON_MOTIONS:
                items[i] = _Item(WordReading(surface(i, i), lem, "implied", V.PERSON_MOTIONS[lem],
                                             f"who moves, implies {V.PERSON_MOTIONS[lem]}"))
            elif why is not None:
                items[i] = _Item(WordReading(surface(i, i), lem, "ignored", None, why))
            else:
                keep.append(i)
        # stop words in between do not break a phrase: "stand on one leg" is stand + one + leg
        phrases, left2 = match_phrases([lemmas[i] for i in keep], keep, min_words=1)
        for p in phrases:
            items[p.first] = _concept_item(p, surface(p.first, p.last),
                                           " ".join(lemmas[i] for i in keep if p.first <= i <= p.last))
        for j in left2:
            i = keep[j]
            num = number_concept(words[i])
            concept = num if num is not None else lemmas[i]
            items[i] = _concept_item(Phrase(concept, (), None, i, i, False), surface(i, i), lemmas[i])
    paces = {p for _, p in pace_words}
    pace = None
    if len(paces) > 1:
        problems.append("says both slow and fast (" + ", ".join(repr(w) for w, _ in pace_words) + ")")
    elif paces:
        pace = paces.pop()
    ordered = [items[i] for i in sorted(items)]
    if pace is None:
        pace = next((it.pace for it in ordered if it.pace is not None), None)
    return ordered, seconds, pace, problems


def _number(word: str) -> float | None:
    if word in V.NUMBER_WORDS:
        return float(V.NUMBER_WORDS[word])
    try:
        return float(word) if word[:1].isdigit() else None
    except ValueError:
        return None


def _concept_item(p: Phrase, text: str, lemma: str) -> _Item:
    """The item of a concept phrase, its role from the vocabulary tables."""
    concept = p.concept
    if concept in V.MOTIONS:
        role, note = "motion", "motion"
    elif concept in V.SOFT or number_concept(concept) is not None:
        role, note = "soft", "refines the match"
    else:
        role, note = "required", "must be in the matched takes"
    if p.known and concept != lemma:
        note += f"; means {concept}"
    return _Item(WordReading(text, lemma, role, concept, note), implies=p.implies, pace=p.pace)


def _has_motion(tokens: list[Token], text: str, index: TakeIndex) -> bool:
    items, _, _, _ = _read(tokens, text, index)
    return any(it.reading.role == "motion" for it in items)


def _only_pace_or_length(tokens: list[Token], text: str, index: TakeIndex) -> bool:
    items, _, _, _ = _read(tokens, text, index)
    return all(it.reading.role in ("pace", "length", "ignored") for it in items)


# ---- splitting a prompt into parts -----------------------------------------------------------------

def _split(tokens: list[Token], text: str, index: TakeIndex) -> list[list[Token]]:
    """The prompt's tokens -> the tokens of each part (see the module docstring)."""
    clauses: list[list[Token]] = [[]]
    i = 0
    words = [t.text for t in tokens]
    while i < len(tokens):
        if tokens[i].kind == "punct":
            clauses.append([])
            i += 1
            continue
        sep = next((s for s in sorted(V.SEPARATORS, key=len, reverse=True) if tuple(words[i:i + len(s)]) == s), None)
        if sep is not None:
            clauses.append([])
            i += len(sep)
            continue
        clauses[-1].append(tokens[i])
        i += 1
    parts: list[list[Token]] = []
    for clause in clauses:
        if not clause:
            continue
        # "and" splits a clause only between two chunks that both name a motion
        chunks: list[list[Token]] = [[]]
        for t in clause:
            if t.text == "and":
                chunks.append([])
            else:
                chunks[-1].append(t)
        current = chunks[0]
        for chunk in chunks[1:]:
            if current and chunk and _has_motion(current, text, index) and _has_motion(chunk, text, index):
                parts.append(current)
                current = chunk
            else:
                current = current + chunk
        if current:
            parts.append(current)
    # a part that only says how fast or how long belongs to the part before it (the next, when first)
    merged: list[list[Token]] = []
    for part in parts:
        if merged and _only_pace_or_length(part, text, index):
            merged[-1] = merged[-1] + part
        else:
            merged.append(part)
    if len(merged) > 1 and _only_pace_or_length(merged[0], text, index):
        merged[1] = merged[0] + merged[1]
        merged.pop(0)
    return merged


# ---- matching ----------------------------------------------------------------------------------------

def _match(items: list[_Item], index: TakeIndex) -> tuple[list[int], list[float], list[str], str, list[_Item], str]:
    """A part's items -> (kept take indices, their scores, what each has of the part, why, the items
    refused, the refusal reason)."""
    vocab = index.vocabulary
    unknown = [it for it in items if it.reading.role == "unknown"
               or (it.reading.role in ("motion", "required") and it.reading.concept not in vocab)]
    motions = [it for it in items if it.reading.role == "motion"]
    required = [it for it in items if it.reading.role == "required"]
    soft = [it for it in items if it.reading.role == "soft" and it.reading.concept in vocab]
    implied = sorted({c for it in items for c in it.implies} | {it.reading.concept for it in items
                                                                 if it.reading.role == "implied"})
    if unknown:
        return [], [], [], "", unknown, "not in the data"
    if not motions:
        motions, required = required, []
    if not motions:   # "a dancer": the person says the motion
        motions = [it for it in items if it.reading.role == "implied"]
        implied = [c for c in implied if c not in {it.reading.concept for it in motions}]
    if not motions:
        return [], [], [], "", [], "names no motion"
    asked = [(it.reading.concept, W_MOTION) for it in motions] + [(it.reading.concept, W_REQUIRED) for it in required]
    asked += [(c, W_IMPLIED) for c in implied if c not in {a for a, _ in asked}]
    asked += [(it.reading.concept, W_SOFT) for it in soft]
    best_possible = sum(w for _, w in asked)
    motion_concepts = {it.reading.concept for it in motions}
    scores: dict[int, int] = {}
    for k, have in enumerate(index.concepts):
        if motion_concepts & have:
            scores[k] = sum(w for c, w in asked if c in have)
    if not scores:
        return [], [], [], "", motions, "not in the data"
    top = max(scores.values())
    tier = [k for k in sorted(scores) if scores[k] == top]
    # prefer the takes that are only what was asked when there is enough of them to make clips from
    asked_concepts = {c for c, _ in asked}
    implies = concept_implies()
    pure = [k for k in tier if all(m in asked_concepts or (implies.get(m, frozenset()) & asked_concepts)
                                   for m in index.motions[k])]
    kept = pure if pure and (len(pure) == len(tier) or index.seconds_of(pure) >= MIN_KIND_SECONDS) else tier
    # every kept take must have every motion and required word: equal scores from different words would
    # be a mixture ("jump kick": jumps and kicks, no jumping kick)
    missing = [it for it in motions + required if not all(it.reading.concept in index.concepts[k] for k in kept)]
    if missing:
        return [], [], [], "", missing, "no take has it with the rest of the part"
    covered = [c for c, _ in asked if c in index.concepts[kept[0]]]
    why = (f"{len(kept)} take{'s' if len(kept) != 1 else ''} ({index.seconds_of(kept):.1f} s) with "
           + " + ".join(dict.fromkeys(covered)))
    if kept is pure and len(pure) < len(tier):
        why += f"; {len(tier) - len(pure)} takes that also do other motions left out"
    ignored = [it.reading.text for it in items if it.reading.role == "soft" and it.reading.concept not in vocab]
    if ignored:
        why += "; not in the data, ignored: " + ", ".join(repr(w) for w in ignored)
    reasons = [" + ".join(dict.fromkeys(c for c, _ in asked if c in index.concepts[k])) for k in kept]
    return kept, [round(scores[k] / best_possible, 4) for k in kept], reasons, why, [], ""


def _nearest(index: TakeIndex, items: list[_Item], refused: list[_Item]) -> list[str]:
    """Suggestions for a refused part: takes of the concepts related to the refused words (RELATED),
    of the refused words themselves (for "jump to the left": the takes that do go left) and of the part's
    other words, one concept after the other; else the motions the data has most of."""
    related: list[str] = []
    for it in refused:
        related += list(V.RELATED.get(it.reading.concept or "", ()))
    related += [it.reading.concept for it in refused if it.reading.concept]
    related += [it.reading.concept for it in items if it not in refused and it.reading.concept
                and it.reading.role in ("motion", "required", "implied")]
    related = [c for c in dict.fromkeys(related) if c in index.vocabulary]
    # per concept, its takes grouped by description, most motion first
    per_concept: list[list[tuple[str, list[int]]]] = []
    for c in related:
        groups: dict[str, list[int]] = {}
        for k, have in enumerate(index.concepts):
            if c in have:
                groups.setdefault(index.takes[k].description, []).append(k)
        per_concept.append(sorted(groups.items(), key=lambda kv: (-index.seconds_of(kv[1]), kv[0])))
    out: list[str] = []
    seen: set[str] = set()
    depth = 0
    while len(out) < NEAREST and any(depth < len(g) for g in per_concept):
        for groups in per_concept:
            if depth < len(groups) and groups[depth][0] not in seen and len(out) < NEAREST:
                desc, ks = groups[depth]
                seen.add(desc)
                out.append(f"{desc!r} ({_ids(index, ks)})")
        depth += 1
    if not out:
        totals: dict[str, float] = {}
        for k, ms in enumerate(index.motions):
            for m in ms:
                totals[m] = totals.get(m, 0.0) + index.takes[k].seconds
        for m, s in sorted(totals.items(), key=lambda kv: (-kv[1], kv[0]))[:6]:
            out.append(f"{m} ({s:.0f} s)")
    return out


def _ids(index: TakeIndex, ks: list[int], most: int = 3) -> str:
    ids = [index.takes[k].id for k in ks]
    return ", ".join(ids[:most]) + (f", +{len(ids) - most}" if len(ids) > most else "")


def _close_words(word: str, index: TakeIndex) -> list[str]:
    """Known words spelled like ``word`` (a typo's likely meaning)."""
    lexicon = {k: v[0] for k, v in V.LEXICON.items() if " " not in k}
    known = sorted(w for w, lem in index.forms.items()
                   if len(w) > 2 and (lem in index.vocabulary or lexicon.get(lem) in index.vocabulary))
    return difflib.get_close_matches(word, known, n=2, cutoff=0.86)


# ---- the plan -------------------------------------------------------------------------------------

def parse_prompt(text: str, index: TakeIndex, *, seconds: float | None = None) -> PromptPlan:
    """A prompt like "a person walks slowly, then climbs stairs for 3 seconds" -> a :class:`PromptPlan`
    matched against ``index`` (see the module docstring). ``seconds``: the clip's length, shared by the
    parts without one of their own. Raises :class:`PromptError` (a ValueError) naming every word the
    data cannot answer, with the nearest motions it has."""
    if not isinstance(text, str) or not text.strip():
        raise PromptError("prompt must be a text like 'a person walks, then climbs stairs'")
    if not isinstance(index, TakeIndex):
        raise TypeError(f"index must be a TakeIndex, got {type(index).__name__}")
    if seconds is not None:
        if isinstance(seconds, bool) or not isinstance(seconds, (int, float)) or not (0 < seconds < math.inf):
            raise PromptError(f"seconds must be a positive number, got {seconds!r}")
        seconds = float(seconds)
    tokens = tokenize(text)
    part_tokens = _split(tokens, text, index)
    if not part_tokens:
        raise PromptError(f"prompt {text!r} names no motion; " + _has_line(index))
    read = []
    problems: list[dict] = []
    for n, toks in enumerate(part_tokens, start=1):
        part_text = text[toks[0].start:toks[-1].end]
        items, own, pace, own_problems = _read(toks, text, index)
        kept, scores, reasons, why, refused, reason = _match(items, index)
        if own_problems:
            problems.append({"part": n, "text": part_text, "words": [], "reason": "; ".join(own_problems),
                             "nearest": []})
        if own is not None and own <= 0:
            problems.append({"part": n, "text": part_text, "words": [], "reason": "a length must be more than 0 s",
                             "nearest": []})
        if reason:
            words = [it.reading.text for it in refused]
            others = [it.reading.text for it in items if it not in refused
                      and it.reading.role in ("motion", "required")]
            problems.append({"part": n, "text": part_text, "words": words, "reason": reason, "with": others,
                             "nearest": _nearest(index, items, refused), "concepts": [it.reading.concept for it in refused],
                             "close": {w: _close_words(w, index) for w in words if w.isalpha() and w not in index.forms}})
        read.append((part_text, toks, items, own, pace, kept, scores, reasons, why))
    if problems:
        raise PromptError(_refusal(text, problems), problems)
    lengths = _share([r[3] for r in read], seconds)
    parts = []
    for (part_text, toks, items, own, pace, kept, scores, reasons, why), length in zip(read, lengths):
        parts.append(PromptPart(
            text=part_text, lemmas=tuple(index.lemma(t.text) if t.kind == "word" else t.text for t in toks
                                         if t.kind != "punct"),
            words=tuple(it.reading for it in items), takes=tuple(kept),
            take_ids=tuple(index.takes[k].id for k in kept),
            descriptions=tuple(index.takes[k].description for k in kept), scores=tuple(scores),
            reasons=tuple(reasons),
            score=max(scores), why=why, pace=pace, seconds=length, seconds_given=own is not None,
            matched_seconds=round(index.seconds_of(kept), 3)))
    return PromptPlan(text, tuple(parts), float(sum(p.seconds for p in parts)), index.fingerprint, len(index))


def _share(own: list[float | None], seconds: float | None) -> list[float]:
    """Each part's length: its own; the rest share ``seconds`` less the own lengths equally, or last
    PROMPT_SEGMENT_SECONDS each without ``seconds``."""
    fixed = sum(s for s in own if s is not None)
    free = [s is None for s in own]
    if seconds is None:
        return [float(PROMPT_SEGMENT_SECONDS) if s is None else float(s) for s in own]
    if not any(free):
        if abs(fixed - seconds) > 1e-6:
            raise PromptError(f"the parts' own lengths add up to {fixed:g} s, not the {seconds:g} s asked for")
        return [float(s) for s in own]
    left = seconds - fixed
    if left <= 1e-9:
        raise PromptError(f"the parts with their own length take {fixed:g} s of the {seconds:g} s asked for, "
                          f"leaving nothing for the other {sum(free)}")
    share = left / sum(free)
    return [share if s is None else float(s) for s in own]


def _has_line(index: TakeIndex) -> str:
    totals: dict[str, float] = {}
    for k, ms in enumerate(index.motions):
        for m in ms:
            totals[m] = totals.get(m, 0.0) + index.takes[k].seconds
    top = [m for m, _ in sorted(totals.items(), key=lambda kv: (-kv[1], kv[0]))[:8]]
    return "the data has: " + ", ".join(top)


def _refusal(text: str, problems: list[dict]) -> str:
    """One message for all refused parts."""
    lines = []
    for p in problems:
        head = f"part {p['part']} {p['text']!r}"
        if p["reason"] == "not in the data":
            words = ", ".join(repr(w) for w in p["words"])
            msg = f"{head}: nothing in the data matches {words}"
        elif p["reason"] == "names no motion":
            msg = f"{head}: names no motion"
        elif p["words"]:
            words = " and ".join(repr(w) for w in p["words"])
            if p.get("with"):
                msg = f"{head}: no take has {words} together with " + " and ".join(repr(w) for w in p["with"])
            else:
                msg = f"{head}: no take has {words} together"
        else:
            msg = f"{head}: {p['reason']}"
        close = [f"{c[0]!r} for {w!r}" for w, c in (p.get("close") or {}).items() if c and c[0] != w]
        if close:
            msg += " (did you mean " + ", ".join(close) + "?)"
        if p.get("nearest"):
            msg += "; nearest: " + "; ".join(p["nearest"])
        lines.append(msg)
    return f"prompt {text!r}: " + " | ".join(lines)


def explain(plan: PromptPlan) -> str:
    """The plan as a person reads it: per part, how each word was read and which takes it matched."""
    lines = [f"prompt {plan.text!r}: {len(plan.parts)} part{'s' if len(plan.parts) != 1 else ''}, "
             f"{plan.seconds:g} s, matched against {plan.index_takes} takes"]
    for n, p in enumerate(plan.parts, start=1):
        pace = f", {p.pace}" if p.pace else ""
        own = " (its own)" if p.seconds_given else ""
        lines.append(f"part {n} {p.text!r}: {p.seconds:g} s{own}{pace}")
        for w in p.words:
            if w.role == "ignored":
                continue
            what = w.concept if w.concept else w.note
            lines.append(f"    {w.text!r:24} {w.role:9} {what}" + (f"  ({w.note})" if w.concept else ""))
        ignored = [f"{w.text!r} ({w.note})" for w in p.words if w.role == "ignored"]
        if ignored:
            lines.append("    ignored: " + ", ".join(ignored))
        lines.append(f"    -> {p.why}")
        if p.matched_seconds < p.seconds:
            lines.append(f"    note: its takes hold {p.matched_seconds:g} s, less than the part's {p.seconds:g} s: "
                         "the part repeats pieces of them")
        groups: dict[str, list[int]] = {}
        for i, d in enumerate(p.descriptions):
            groups.setdefault(d, []).append(i)
        for d, idx in sorted(groups.items(), key=lambda kv: (-p.scores[kv[1][0]], kv[1][0])):
            ids = [p.take_ids[i] for i in idx]
            shown = ", ".join(ids[:6]) + (f", +{len(ids) - 6}" if len(ids) > 6 else "")
            lines.append(f"       {d!r} x{len(ids)} [{shown}] score {p.scores[idx[0]]:.2f}: {p.reasons[idx[0]]}")
    return "\n".join(lines)
