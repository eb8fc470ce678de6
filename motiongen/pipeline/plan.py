"""Planning a job: every group's request built once, every asset's path and recipe, in fixed chunks.

Determinism contract: clips are processed in fixed *chunks* of ``job.chunk_size`` consecutive clips
of a group, and a chunk's result depends only on the job and the weights, never on which process,
shard or Ray worker computes it. Shards take the chunks whose ordinal is ``I mod N``.

An asset's ``recipe`` (:func:`motiongen.clips.request.recipe_sha256`) hashes everything that determines
its bytes: the group's request (model and checkpoint, projection, length, fps, mesh, kinds, segments,
loop, rig and rig map, IK options, motiongen version), its seed and format, and the job's hooks that
touch files (``after_export`` hooks only change manifest records, so they are left out).
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from pathlib import Path

from motiongen.clips.request import ClipRequest, RequestError, build_request, recipe_sha256
from motiongen.errors import JobError
from motiongen.pipeline import manifest as mf
from motiongen.schemas.job import FORMAT_EXTENSIONS, Job

#: the hook stages whose hooks change files (the recipe covers them); after_export only changes records
FILE_HOOK_STAGES = ("after_sample", "after_ik", "before_export", "on_document")


@dataclass(frozen=True)
class PlannedAsset:
    path: str  # relative, '/'-separated
    format: str
    recipe: str = ""  # recipe_sha256 (see the module doc)
    group_index: int = 0


@dataclass(frozen=True)
class Chunk:
    ordinal: int  # position in the whole job (shards take ordinal % N == I)
    group_index: int
    start: int  # first clip index in the group
    indices: tuple[int, ...]
    seeds: tuple[int, ...]
    assets: tuple[tuple[PlannedAsset, ...], ...]  # per clip, per format


def job_sha256(job: Job) -> str:
    """SHA-256 of what the job makes (its output folder left out: the same job elsewhere hashes the same)."""
    return hashlib.sha256(json.dumps(job.model_dump(mode="json", exclude={"output"}), sort_keys=True).encode()).hexdigest()


def file_hooks(job: Job) -> dict:
    """The job's hooks that change files (see :data:`FILE_HOOK_STAGES`), as the recipe hashes them."""
    dump = job.hooks.model_dump(mode="json")
    return {stage: dump[stage] for stage in FILE_HOOK_STAGES}


def recipe_fields(request: ClipRequest, job: Job) -> dict:
    """What an asset's recipe hashes besides its seed and format (stored in its record, so a rerun with other
    options can name the fields that changed)."""
    return {**request.recipe(), "hooks": file_hooks(job)}


def after_export_sha256(job: Job) -> str:
    """SHA-256 of the job's after_export hooks: they make the records, not the files."""
    return hashlib.sha256(json.dumps(job.hooks.model_dump(mode="json")["after_export"], sort_keys=True).encode()).hexdigest()


def changed_fields(old: dict | None, new: dict) -> list[str]:
    """``field old -> new`` for every recipe field that differs (nested ones dotted), or a note when the
    old record has no recipe (made by motiongen 0.3 or earlier)."""
    if old is None:
        return ["the recipe (not recorded by the motiongen that made them)"]
    out = []
    for key in sorted(set(old) | set(new)):
        a, b = old.get(key), new.get(key)
        if a == b:
            continue
        if isinstance(a, dict) and isinstance(b, dict):
            out += [f"{key}.{x}" for x in changed_fields(a, b)]
        else:
            out.append(f"{key} {_short(a)} -> {_short(b)}")
    return out


def _short(value) -> str:
    text = json.dumps(value, sort_keys=True)
    return text if len(text) <= 40 else text[:16] + "..." + text[-8:]


def build_requests(job: Job) -> list[ClipRequest]:
    """The validated request of every group of the job (errors name ``assets[i].field``)."""
    out = []
    for gi, group in enumerate(job.assets):
        try:
            out.append(build_request(group))
        except RequestError as e:
            raise e.at(gi) from None
    return out


def resolve_rig_paths(job: Job, base_dir: str | Path) -> Job:
    """The job with each group's rig, rig map and path file as absolute paths (relative ones are relative to the job
    file's folder), so workers anywhere read the same files."""
    groups = []
    for g in job.assets:
        update = {k: str((Path(base_dir) / v).resolve()) for k in ("rig", "rig_map") if (v := getattr(g, k))}
        if isinstance(g.path, str):   # a path file (and a USD prim path after it)
            from motiongen.clips.paths import resolve_reference

            update["path"] = resolve_reference(g.path, base_dir)
        groups.append(g.model_copy(update=update) if update else g)
    return job.model_copy(update={"assets": groups})


def plan(job: Job, out_dir: Path, requests: list[ClipRequest] | None = None) -> list[Chunk]:
    """All chunks of the job, in a fixed order; checks every asset path stays inside ``out_dir``.
    ``requests``: the groups' requests when the caller built them already (else built here)."""
    requests = build_requests(job) if requests is None else requests
    hooks = file_hooks(job)
    chunks = []
    seen_paths: dict[str, str] = {}
    ordinal = 0
    for gi, (group, request) in enumerate(zip(job.assets, requests)):
        seeds = group.clip_seeds()
        recipe = request.recipe()
        field_name = f"assets[{gi}].name"
        for start in range(0, group.count, job.chunk_size):
            idx = tuple(range(start, min(start + job.chunk_size, group.count)))
            per_clip = []
            for i in idx:
                files = []
                for fmt in group.formats:
                    try:
                        stem = group.name.format(model=request.label, seed=seeds[i], index=i, group=group.group, format=fmt)
                    except (KeyError, ValueError, IndexError, AttributeError) as e:
                        raise JobError(f"{field_name}: cannot fill the template {group.name!r}: {e}") from None
                    rel = stem + FORMAT_EXTENSIONS[fmt]
                    mf.safe_relative_path(out_dir, rel, field=field_name)
                    rel = Path(rel).as_posix()
                    if rel in seen_paths:
                        raise JobError(f"{field_name}: two assets would both be written to {rel!r} "
                                       f"({seen_paths[rel]} and group {group.group} clip {i}); put {{index}} or {{seed}} in the name")
                    seen_paths[rel] = f"group {group.group} clip {i}"
                    files.append(PlannedAsset(rel, fmt, recipe_sha256(recipe, seeds[i], fmt, hooks), gi))
                per_clip.append(tuple(files))
            chunks.append(Chunk(ordinal, gi, start, idx, tuple(seeds[i] for i in idx), tuple(per_clip)))
            ordinal += 1
    return chunks


def parse_shard(text: str | None) -> tuple[int, int] | None:
    """``"I/N"`` -> (I, N), checked; None for None."""
    if text is None:
        return None
    try:
        i, n = (int(x) for x in text.split("/"))
    except ValueError:
        raise JobError(f"--shard {text!r}: expected I/N, e.g. 0/4") from None
    if not (n >= 1 and 0 <= i < n):
        raise JobError(f"--shard {text}: expected I/N with 0 <= I < N")
    return i, n


def select_shard(chunks: list[Chunk], shard: tuple[int, int] | None) -> list[Chunk]:
    """The chunks of shard (I, N): ordinals I, I + N, I + 2N, ... (all chunks for None)."""
    if shard is None:
        return chunks
    i, n = shard
    if not (n >= 1 and 0 <= i < n):
        raise JobError(f"--shard {i}/{n}: expected I/N with 0 <= I < N")
    return [c for c in chunks if c.ordinal % n == i]
