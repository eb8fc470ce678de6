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


# ---- requests: a sequence of segments, from --sequence or --prompt -----------------------------------

PACES = ("slow", "fast")
#: default length of a prompt's part when it names none ("for 3 seconds")
PROMPT_SEGMENT_SECONDS = 4.0


@dataclass(frozen=True)
class Segment:
    """One stretch of a requested clip: ``kinds`` (() = any motion), ``seconds`` long, ``pace`` "slow" /
    "fast" (the slower or faster half of the kind's takes, by mean joint speed) or None.

    A prompt's part (:mod:`motiongen.text`) is a segment of named ``takes`` instead of kinds: ``takes``
    holds the take ids it is made from (a bank's ``trial_ids``), ``name`` what the part said ("climbs
    stairs"); both are None for a sequence's segments."""

    kinds: tuple[str, ...]
    seconds: float
    pace: str | None = None
    takes: tuple[str, ...] | None = None
    name: str | None = None

    def to_dict(self) -> dict:
        out = {"kind": list(self.kinds), "seconds": self.seconds, "pace": self.pace}
        if self.takes is not None:
            out.update({"name": self.name, "takes": list(self.takes)})
        return out

    @property
    def label(self) -> str:
        if self.takes is not None:
            return self.name or "any"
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
