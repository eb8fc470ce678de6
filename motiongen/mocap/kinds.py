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
