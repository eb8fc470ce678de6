"""Kinds of motion: a small, documented set that the CMU subset's coarse tags map onto (stdlib only).

``subset.tsv`` tags each trial with one or more of walk, run, jump, dance, boxing, martial_arts,
sports, acrobatics, duck, everyday, exercise, pantomime, animal_pantomime, playground,
range_of_motion and other (made for the subset from CMU's descriptions). A trial belongs to every kind
one of its tags maps to:

| kind | tags |
|---|---|
| walk | walk |
| run | run |
| jump | jump |
| dance | dance |
| boxing | boxing |
| martial_arts | martial_arts |
| sports | sports |
| acrobatics | acrobatics |
| everyday | everyday, exercise, duck |
| pantomime | pantomime, animal_pantomime |
| playground | playground |
| other | range_of_motion, other |

``motiongen kinds`` lists them with the minutes of motion the shipped bank holds of each; a kind with
less than :data:`MIN_KIND_SECONDS` is refused (its clips would be near-copies of its few takes).
"""

from __future__ import annotations

from dataclasses import dataclass

KINDS: dict[str, tuple[str, ...]] = {
    "walk": ("walk",), "run": ("run",), "jump": ("jump",), "dance": ("dance",), "boxing": ("boxing",),
    "martial_arts": ("martial_arts",), "sports": ("sports",), "acrobatics": ("acrobatics",),
    "everyday": ("everyday", "exercise", "duck"), "pantomime": ("pantomime", "animal_pantomime"),
    "playground": ("playground",), "other": ("range_of_motion", "other"),
}
MIN_KIND_SECONDS = 30.0
_TAG_TO_KIND = {tag: kind for kind, tags in KINDS.items() for tag in tags}


def kinds_of(tags: str | list[str]) -> set[str]:
    """The kinds of a trial from its tags (a comma-joined string or a list)."""
    items = tags.split(",") if isinstance(tags, str) else list(tags)
    return {_TAG_TO_KIND[t.strip()] for t in items if t.strip() in _TAG_TO_KIND}


def check_kinds(kinds) -> tuple[str, ...]:
    """Validated, de-duplicated kind names in the given order (ValueError listing the known ones)."""
    if kinds is None:
        return ()
    if isinstance(kinds, str):
        kinds = [kinds]
    if not isinstance(kinds, (list, tuple)) or not all(isinstance(k, str) for k in kinds):
        raise ValueError(f"kind must be a kind name or a list of them, got {kinds!r}; known kinds: {', '.join(KINDS)}")
    out: list[str] = []
    for k in kinds:
        key = k.strip().lower().replace("-", "_").replace(" ", "_")
        if key not in KINDS:
            raise ValueError(f"unknown kind {k!r}; known kinds: {', '.join(KINDS)}")
        if key not in out:
            out.append(key)
    return tuple(out)


# ---- requests: a sequence of segments, from --kind, --sequence or --prompt --------------------------

PACES = ("slow", "fast")
#: default length of a prompt's segment when it names none ("for 3 seconds")
PROMPT_SEGMENT_SECONDS = 4.0


@dataclass(frozen=True)
class Segment:
    """One stretch of a requested clip: ``kinds`` (() = any motion), ``seconds`` long, ``pace`` "slow" /
    "fast" (the slower or faster half of the kind's takes, by mean joint speed) or None."""

    kinds: tuple[str, ...]
    seconds: float
    pace: str | None = None

    def to_dict(self) -> dict:
        return {"kind": list(self.kinds), "seconds": self.seconds, "pace": self.pace}

    @property
    def label(self) -> str:
        return "+".join(self.kinds) or "any"


def segment_bounds(segments) -> list[tuple[float, float]]:
    """(start, end) seconds of each segment in the clip."""
    out, t = [], 0.0
    for s in segments:
        out.append((t, t + s.seconds))
        t += s.seconds
    return out


def sequence_text(segments) -> str:
    """Segments as the text :func:`parse_sequence` reads back to the same segments ("slow walk+run:2.5, jump:1")."""
    if not segments or not all(isinstance(s, Segment) for s in segments):
        raise ValueError("sequence must be a text like 'walk:4,run:6' or a list of Segment")
    return ", ".join(f"{s.pace + ' ' if s.pace else ''}{'+'.join(s.kinds) or 'any'}:{s.seconds!r}" for s in segments)


def parse_sequence(text: str) -> tuple[Segment, ...]:
    """``"walk:4, run:6, slow walk:2"`` -> segments. Items are separated by commas; each is
    ``[slow|fast] KIND[+KIND...]:SECONDS`` (ValueError naming the item and what was expected)."""
    if not isinstance(text, str) or not text.strip():
        raise ValueError("sequence must be a text like 'walk:4,run:6,jump:2' (kind:seconds, comma-separated)")
    out = []
    for n, item in enumerate(text.split(","), start=1):
        item = item.strip()
        if ":" not in item:
            raise ValueError(f"sequence item {n} {item!r}: expected KIND:SECONDS, e.g. walk:4")
        head, secs = item.rsplit(":", 1)
        try:
            seconds = float(secs)
        except ValueError:
            raise ValueError(f"sequence item {n} {item!r}: {secs.strip()!r} is not a number of seconds") from None
        if not (seconds > 0 and seconds < float("inf")):
            raise ValueError(f"sequence item {n} {item!r}: seconds must be positive")
        words = head.split()
        pace = None
        if len(words) == 2 and words[0].lower() in PACES:
            pace, words = words[0].lower(), words[1:]
        if len(words) != 1:
            raise ValueError(f"sequence item {n} {item!r}: expected [slow|fast] KIND:SECONDS")
        try:
            kinds = () if words[0].lower() == "any" else check_kinds(words[0].split("+"))
        except ValueError as e:
            raise ValueError(f"sequence item {n} {item!r}: {e}") from None
        out.append(Segment(kinds, seconds, pace))
    return tuple(out)


#: prompt words -> kinds (verbs in their usual forms; documented in the README)
PROMPT_WORDS: dict[str, str] = {
    **{w: "walk" for w in ("walk", "walks", "walking", "walked", "stroll", "strolls", "strolling", "march", "marches",
                           "marching", "stride", "strides", "striding")},
    **{w: "run" for w in ("run", "runs", "running", "ran", "jog", "jogs", "jogging", "sprint", "sprints", "sprinting",
                          "dash", "dashes")},
    **{w: "jump" for w in ("jump", "jumps", "jumping", "jumped", "hop", "hops", "hopping", "leap", "leaps", "leaping")},
    **{w: "dance" for w in ("dance", "dances", "dancing", "danced", "twirl", "twirls", "pirouette", "pirouettes")},
    **{w: "boxing" for w in ("box", "boxes", "boxing", "punch", "punches", "punching", "spar", "spars", "sparring")},
    **{w: "martial_arts" for w in ("kick", "kicks", "kicking", "karate", "kungfu", "taichi", "fights", "fighting")},
    **{w: "sports" for w in ("sport", "sports", "swordplay", "fences", "fencing", "basketball", "golf", "dribbles", "swings")},
    **{w: "acrobatics" for w in ("cartwheel", "cartwheels", "flip", "flips", "handstand", "handstands", "tumbles", "tumbling")},
    **{w: "everyday" for w in ("sits", "sit", "sitting", "bends", "lifts", "stretches", "stretching", "exercises",
                               "exercising", "ducks", "ducking", "crouches", "washes", "sweeps")},
    **{w: "pantomime" for w in ("mimes", "miming", "pantomime", "pantomimes", "acts")},
    **{k: k for k in KINDS},
    "martial": "martial_arts",
}
PROMPT_PACE: dict[str, str] = {
    **{w: "slow" for w in ("slow", "slowly", "gently", "leisurely", "calmly", "lazily")},
    **{w: "fast" for w in ("fast", "quickly", "quick", "rapidly", "briskly", "energetically", "hard")},
}
#: words that only join or decorate (ignored); "then", "and" and commas separate segments
PROMPT_FILLERS = frozenset((
    "a", "an", "the", "person", "man", "woman", "someone", "somebody", "character", "he", "she", "they", "it", "actor",
    "boxer", "dancer", "runner", "walker",
    "then", "and", "after", "that", "afterwards", "next", "finally", "first", "starts", "start", "to", "begins", "begin",
    "for", "about", "around", "forward", "forwards", "in", "place", "on", "spot", "of", "with", "while", "again", "some",
    "seconds", "second", "secs", "sec", "s", "bit", "little", "arts", "goes", "keeps", "on", "is", "does", "do", "few",
))
_NUMBER_WORDS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8, "nine": 9, "ten": 10,
                 "twelve": 12, "fifteen": 15, "twenty": 20, "thirty": 30}


def parse_prompt(text: str, segment_seconds: float = PROMPT_SEGMENT_SECONDS) -> tuple[Segment, ...]:
    """A text like "a person walks slowly, then runs for 3 seconds and jumps" -> segments, by keyword
    matching on the dataset's kinds (not a language model).

    Every kind word (PROMPT_WORDS) starts a segment, in order; a pace word (PROMPT_PACE) and a number
    of seconds ("for 3 seconds", "3 s") belong to the segment of the nearest kind word before them in
    the same clause (clauses end at ",", "then" and "and"), else to the next one. Segments last
    ``segment_seconds`` unless given. A word that is none of these nor a filler (PROMPT_FILLERS) is a
    ValueError listing the known kinds.
    """
    import re

    if not isinstance(text, str) or not text.strip():
        raise ValueError("prompt must be a text like 'a person walks, then runs and jumps'")
    tokens = re.findall(r"[a-z_]+|\d+(?:\.\d+)?|,|;", text.lower().replace("-", "").replace("'", ""))
    segments: list[dict] = []
    pending: dict = {}           # pace/seconds seen in this clause before its kind word
    clause_start = 0             # index in segments of the clause's first segment
    for tok in tokens:
        if tok in (",", ";", "then", "and"):
            if pending and len(segments) > clause_start:
                segments[-1].update({k: v for k, v in pending.items() if segments[-1].get(k) is None})
            pending, clause_start = {}, len(segments)
            continue
        value = _NUMBER_WORDS.get(tok)
        if value is None and re.fullmatch(r"\d+(?:\.\d+)?", tok):
            value = float(tok)
        if tok in PROMPT_WORDS:
            segments.append({"kind": PROMPT_WORDS[tok], "pace": pending.pop("pace", None), "seconds": pending.pop("seconds", None)})
        elif tok in PROMPT_PACE or value is not None:
            key, v = ("pace", PROMPT_PACE[tok]) if tok in PROMPT_PACE else ("seconds", float(value))
            if len(segments) > clause_start and segments[-1].get(key) is None:
                segments[-1][key] = v
            else:
                pending[key] = v
        elif tok not in PROMPT_FILLERS:
            raise ValueError(f"prompt word {tok!r} is not a kind of motion motiongen knows; known kinds: {', '.join(KINDS)} "
                             "(and their verbs: walks, runs, jogs, jumps, hops, dances, punches, kicks, ...; see the README)")
    if not segments:
        raise ValueError(f"prompt {text!r} names no kind of motion; known kinds: {', '.join(KINDS)}")
    out = []
    for s in segments:
        seconds = float(s["seconds"]) if s["seconds"] is not None else float(segment_seconds)
        if seconds <= 0:
            raise ValueError(f"prompt {text!r}: a segment must last more than 0 s")
        out.append(Segment((s["kind"],), seconds, s["pace"]))
    return tuple(out)
