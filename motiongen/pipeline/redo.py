"""Remaking rejected clips: ``motiongen run job.yaml --redo review.json``.

The gallery's ``review.json`` (:mod:`motiongen.schemas.review`) lists rejected clips by group, index
and the seed they were made with. Each gets a new seed (:func:`redo_seed`);
the folder remembers the replacements in ``redo-seeds.json``, so a later plain rerun of the job keeps
the redone clips instead of going back to the rejected ones (delete the file to return to the job's
own seeds). The rejected files are removed from the folder and its manifest; every other asset is
kept as it is.
"""

from __future__ import annotations

import json
from collections import Counter
from pathlib import Path

from motiongen.errors import JobError
from motiongen.fileio import atomic_write_text
from motiongen.schemas.job import MAX_COUNT, AssetGroup, Job
from motiongen.schemas.review import Review

REDO_SEEDS_NAME = "redo-seeds.json"
# A rejected clip's new seed is its old one plus a multiple of this step: readable in file names
# (seed 11 -> 1000011 -> 2000011 when rejected again), and past the consecutive seeds of any group
# (a group holds at most MAX_COUNT = 1,000,000 clips).
REDO_SEED_STEP = MAX_COUNT


def redo_seed(seed: int, used: set[int]) -> int:
    """The new seed of a clip rejected with ``seed``: ``seed + k * REDO_SEED_STEP`` for the smallest
    k >= 1 that no clip of its group uses (``used``), wrapping within [0, 2**63)."""
    k = 1
    while True:
        candidate = (seed + k * REDO_SEED_STEP) % (2**63)
        if candidate not in used:
            return candidate
        k += 1


def load_review(path: str | Path) -> Review:
    """Read and validate a review.json; errors name the file and the field."""
    from motiongen.schemas.files import load_file

    return load_file(path, Review, what="review file", error=JobError, formats="json")


def read_redo_seeds(out_dir: Path) -> dict[str, dict[int, int]]:
    """The folder's seed replacements, ``{group: {clip index: seed}}`` (empty when there are none)."""
    path = Path(out_dir) / REDO_SEEDS_NAME
    if not path.is_file():
        return {}
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
        return {str(g): {int(i): int(s) for i, s in clips.items()} for g, clips in data["seeds"].items()}
    except (OSError, ValueError, KeyError, TypeError, AttributeError) as e:
        raise JobError(f"{path}: unreadable seed replacements ({e}); fix or delete the file "
                       "(deleting it goes back to the job's own seeds)") from None


def write_redo_seeds(out_dir: Path, seeds: dict[str, dict[int, int]]) -> Path:
    data = {"format": "motiongen-redo-seeds", "version": 1,
            "about": "seeds that replace the job's for clips rejected in the gallery (motiongen run --redo); "
                     "delete this file to go back to the job's own seeds",
            "seeds": {g: {str(i): s for i, s in sorted(clips.items())} for g, clips in sorted(seeds.items())}}
    return atomic_write_text(Path(out_dir) / REDO_SEEDS_NAME, json.dumps(data, indent=1) + "\n")


def redo_replacements(job: Job, out_dir: Path, review: Review | None) -> dict[str, dict[int, int]]:
    """The folder's replacements plus a new seed for every clip ``review`` rejects, checked against
    the job (a group it lacks, or an index past its count, is an error naming the entry). An entry whose
    seed is no longer the clip's (it was remade since: the same review given twice) changes nothing."""
    seeds = read_redo_seeds(out_dir)
    if review is None:
        return seeds
    groups = {g.group: g for g in job.assets}
    # per group, computed once: its current seeds (replacements overlaid) and how many clips use each
    # seed; both follow the replacements made below, so `used` is always set(current)
    state: dict[str, tuple[list[int], Counter, set[int]]] = {}
    for n, clip in enumerate(review.rejected):
        group = groups.get(clip.group)
        if group is None:
            raise JobError(f"review: rejected[{n}]: group {clip.group!r} is not in this job (its groups: "
                           f"{', '.join(sorted(groups))}); was the review made for another job?")
        if clip.index >= group.count:
            raise JobError(f"review: rejected[{n}]: clip {clip.index} is past the end of group {clip.group!r} "
                           f"(count {group.count})")
        if clip.group not in state:
            current = current_seeds(group, seeds.get(clip.group, {}))
            state[clip.group] = (current, Counter(current), set(current))
        current, counts, used = state[clip.group]
        if current[clip.index] != clip.seed:
            continue   # that clip was remade since the review (the same review applied twice): it stands
        new = redo_seed(clip.seed, used)
        seeds.setdefault(clip.group, {})[clip.index] = new
        old = current[clip.index]
        current[clip.index] = new
        counts[old] -= 1
        if not counts[old]:
            used.discard(old)
        counts[new] += 1
        used.add(new)
    return seeds


def current_seeds(group: AssetGroup, replaced: dict[int, int]) -> list[int]:
    """The group's clip seeds with the replacements ``{clip index: seed}`` overlaid (indices the group
    does not have are ignored)."""
    seeds = group.clip_seeds()
    for i, s in replaced.items():
        if 0 <= i < len(seeds):
            seeds[i] = s
    return seeds


def apply_replacements(job: Job, seeds: dict[str, dict[int, int]]) -> Job:
    """The job with the replaced clips' seeds (groups with replacements get an explicit ``seeds``
    list; the others are unchanged). Replacements for groups or clips the job no longer has are
    ignored."""
    if not seeds:
        return job
    groups = []
    for g in job.assets:
        replaced = seeds.get(g.group)
        if not replaced:
            groups.append(g)
            continue
        groups.append(g.model_copy(update={"seeds": current_seeds(g, replaced)}))
    return job.model_copy(update={"assets": groups})
