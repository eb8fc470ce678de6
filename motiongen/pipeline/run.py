"""Running a job: plan -> (sample -> IK -> export) per chunk -> manifest, resumable and shardable.

Determinism contract: clips are processed in fixed *chunks* of ``job.chunk_size`` consecutive clips
of a group, and a chunk's result depends only on the job and the weights, never on which process,
shard or Ray worker computes it. So a job run whole, in N shards, with local workers or on Ray
writes byte-identical assets. Memory is bounded by the chunk size, however large the batch.

Resume: an asset is complete when a manifest or journal of the output folder lists it, its file
verifies (size and SHA-256) *and* it was made from the same recipe (``recipe_sha256``: model and
checkpoint hash, projection, seed, length, fps, format, mesh, IK options, hooks, motiongen version).
Complete assets are never redone or rewritten; an asset made with other options is redone (the
default, ``on_change="redo"``) or the run stops before any work (``on_change="refuse"``). Each
asset is journaled the moment it is written (``.motiongen-journal-<pid>.jsonl``, one line per asset,
per process), so after a kill at most the assets in flight are made again. A run's manifest lists
every verified asset of the folder, this run's and earlier runs' alike (shard runs list their own).
"""

from __future__ import annotations

import hashlib
import json
import os
import signal
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

from motiongen.errors import HookError, JobError
from motiongen.pipeline import manifest as mf
from motiongen.pipeline.hooks import document_callback, load_hooks, run_stage
from motiongen.schemas.job import FORMAT_EXTENSIONS, AssetGroup, AssetRecord, IKResiduals, Job

# The shipped default: the example-based generator (real motion patches, contacts from the data);
# EVALUATION.md compares it with the WGAN-GP and VRNN, with and without projection.
from motiongen.registry import DEFAULT_MODEL  # noqa: E402
# The bank that projects seed-model clips onto real motion (--project).
PROJECTOR_MODEL = "genmm"
MANIFEST_INTERVAL_S = 5.0   # a running batch rewrites its manifest at most this often (journals hold the rest)


@dataclass(frozen=True)
class PlannedAsset:
    path: str  # relative, '/'-separated
    format: str
    recipe: str = ""  # recipe_sha256 (see the module doc)


@dataclass(frozen=True)
class Chunk:
    ordinal: int  # position in the whole job (shards take ordinal % N == I)
    group_index: int
    start: int  # first clip index in the group
    indices: tuple[int, ...]
    seeds: tuple[int, ...]
    assets: tuple[tuple[PlannedAsset, ...], ...]  # per clip, per format


@dataclass
class RunSummary:
    out_dir: Path
    written: list[AssetRecord] = field(default_factory=list)
    skipped: int = 0
    failed: list[str] = field(default_factory=list)
    seconds: float = 0.0
    manifest: Path | None = None
    interrupted: bool = False
    changed: int = 0  # assets the folder held from other options (redone)
    rejected_removed: int = 0  # files of clips rejected in a review (--redo), removed
    gallery: Path | None = None  # the review page, when one was written after the run

    def table(self) -> str:
        """A human summary: files, frames, IK residuals, time."""
        rows = [("format", "files", "frames", "IK max err (mm)", "IK mean err (mm)", "MB")]
        by_fmt: dict[str, list[AssetRecord]] = {}
        for r in self.written:
            by_fmt.setdefault(r.format, []).append(r)
        for fmt, recs in sorted(by_fmt.items()):
            rows.append((fmt, str(len(recs)), str(sum(r.frames for r in recs)),
                         f"{max(r.ik.max_position_error_m for r in recs) * 1000:.2f}",
                         f"{sum(r.ik.mean_position_error_m for r in recs) / len(recs) * 1000:.2f}",
                         f"{sum(r.bytes for r in recs) / 1e6:.2f}"))
        widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
        lines = ["  ".join(c.ljust(w) for c, w in zip(r, widths)) for r in rows]
        if self.written:
            lines.append("IK err: distance of the solved joints from the generated targets (normal: mean about 1-2 mm; "
                         "the max, a few cm, is where a blend shortens a limb for some frames or a foot is moved onto its plant)")
        lines.append(f"written {len(self.written)}, already complete {self.skipped}, failed {len(self.failed)}, "
                     f"{self.seconds:.1f} s -> {self.out_dir}")
        if self.rejected_removed:
            lines.append(f"{self.rejected_removed} rejected files removed; their clips were remade with new seeds (redo-seeds.json)")
        if self.changed:
            lines.append(f"{self.changed} of them replaced assets made with other options (--on-change refuse stops instead)")
        if self.interrupted:
            lines.append("interrupted by a signal: finished the asset in flight; rerun the same command to resume")
        return "\n".join(lines)


def job_sha256(job: Job) -> str:
    """SHA-256 of what the job makes (its output folder left out: the same job elsewhere hashes the same)."""
    return hashlib.sha256(json.dumps(job.model_dump(mode="json", exclude={"output"}), sort_keys=True).encode()).hexdigest()


def model_label(model: str) -> str:
    """A file-name-safe label for a model reference (a checkpoint path becomes its stem)."""
    name = DEFAULT_MODEL if model == "default" else model
    if "/" in name or name.endswith(".pt"):
        p = Path(name)
        # runs/vrnn/model.pt -> "vrnn": the run folder names a trained model better than "model".
        name = p.parent.name if p.stem in ("model", "checkpoint") and p.parent.name else p.stem
    return "".join(c if c.isalnum() or c in "-_." else "_" for c in name)


def checkpoint_facts(model: str) -> tuple[str, str]:
    """(generator name, checkpoint SHA-256) of a model reference, without building the generator."""
    from motiongen.models import REGISTRY, load_checkpoint, weights_path

    key = DEFAULT_MODEL if model == "default" else model
    if key in REGISTRY:
        return key, mf.sha256_file(weights_path(key))
    ckpt = load_checkpoint(key)
    return str(ckpt["generator"]), str(ckpt["sha256"])


def recipe_sha256(job: Job, group: AssetGroup, seed: int, fmt: str, facts: dict[str, tuple[str, str]]) -> str:
    """SHA-256 of everything that determines an asset's bytes (the module doc lists it)."""
    from motiongen import __version__

    generator, ckpt = facts[group.model]
    projected = group.project and generator != PROJECTOR_MODEL
    recipe = {
        "motiongen": __version__, "generator": generator, "checkpoint_sha256": ckpt,
        "projection_sha256": facts[PROJECTOR_MODEL][1] if projected else None,
        "seed": int(seed), "seconds": group.clip_seconds(), "fps": group.fps, "format": fmt, "mesh": group.mesh, "kind": group.kind,
        "segments": None if group.segments() is None else [x.to_dict() for x in group.segments()],
        "loop": group.loop, "in_place": group.in_place,
        "rig_sha256": mf.sha256_file(Path(group.rig)) if group.rig else None,
        "rig_map_sha256": mf.sha256_file(Path(group.rig_map)) if group.rig_map else None,
        "ik": group.ik.model_dump(mode="json"), "hooks": job.hooks.model_dump(mode="json"),
    }
    return hashlib.sha256(json.dumps(recipe, sort_keys=True).encode()).hexdigest()


def plan(job: Job, out_dir: Path) -> list[Chunk]:
    """All chunks of the job, in a fixed order; checks every asset path stays inside ``out_dir``."""
    from motiongen.registry import KIND_MODELS

    facts = {m: checkpoint_facts(m) for m in {g.model for g in job.assets} | {PROJECTOR_MODEL}}
    for gi, group in enumerate(job.assets):
        for name in ("kind", "sequence", "prompt", "loop"):
            if getattr(group, name) and facts[group.model][0] not in KIND_MODELS:
                what = {"kind": "a kind of motion", "sequence": "a sequence of kinds", "prompt": "a prompt",
                        "loop": "a seamless loop"}[name]
                raise JobError(f"assets[{gi}].{name}: {facts[group.model][0]} cannot be asked for {what}; use model genmm")
        if group.rig:
            try:
                rig_for(group.rig, group.rig_map)   # a missing or unmappable rig fails before any work
            except JobError:
                raise
            except Exception as e:
                raise JobError(f"assets[{gi}].rig: {e}") from None
        if group.segments():
            gen = generator_for(group.model)
            try:
                gen.schedule_for(group.segments())   # a kind (or pace) with too little data fails before any work
            except Exception as e:
                raise JobError(f"assets[{gi}].{'sequence' if group.sequence else 'prompt'}: {e}") from None
    chunks = []
    seen_paths: dict[str, str] = {}
    ordinal = 0
    for gi, group in enumerate(job.assets):
        seeds = group.clip_seeds()
        label = model_label(group.model)
        for start in range(0, group.count, job.chunk_size):
            idx = tuple(range(start, min(start + job.chunk_size, group.count)))
            per_clip = []
            for i in idx:
                files = []
                for fmt in group.formats:
                    field_name = f"assets[{gi}].name"
                    try:
                        stem = group.name.format(model=label, seed=seeds[i], index=i, group=group.group, format=fmt)
                    except (KeyError, ValueError, IndexError, AttributeError) as e:
                        raise JobError(f"{field_name}: cannot fill the template {group.name!r}: {e}") from None
                    rel = stem + FORMAT_EXTENSIONS[fmt]
                    mf.safe_relative_path(out_dir, rel, field=field_name)
                    rel = Path(rel).as_posix()
                    if rel in seen_paths:
                        raise JobError(f"{field_name}: two assets would both be written to {rel!r} "
                                       f"({seen_paths[rel]} and group {group.group} clip {i}); put {{index}} or {{seed}} in the name")
                    seen_paths[rel] = f"group {group.group} clip {i}"
                    files.append(PlannedAsset(rel, fmt, recipe_sha256(job, group, seeds[i], fmt, facts)))
                per_clip.append(tuple(files))
            chunks.append(Chunk(ordinal, gi, start, idx, tuple(seeds[i] for i in idx), tuple(per_clip)))
            ordinal += 1
    return chunks


def select_shard(chunks: list[Chunk], shard: tuple[int, int] | None) -> list[Chunk]:
    if shard is None:
        return chunks
    i, n = shard
    if not (n >= 1 and 0 <= i < n):
        raise JobError(f"--shard {i}/{n}: expected I/N with 0 <= I < N")
    return [c for c in chunks if c.ordinal % n == i]


def parse_shard(text: str | None) -> tuple[int, int] | None:
    if text is None:
        return None
    try:
        i, n = (int(x) for x in text.split("/"))
    except ValueError:
        raise JobError(f"--shard {text!r}: expected I/N, e.g. 0/4") from None
    if not (n >= 1 and 0 <= i < n):
        raise JobError(f"--shard {text}: expected I/N with 0 <= I < N")
    return i, n


# --------------------------------------------------------------------------------------------------
# Work on one chunk (runs in this process, a worker process or a Ray task).

_MODEL_CACHE: dict[str, Any] = {}


def generator_for(model: str):
    """The (cached, one per process) generator of a model reference: a name, "default" or a checkpoint path."""
    from motiongen.models import load as load_model

    key = DEFAULT_MODEL if model == "default" else model
    if key not in _MODEL_CACHE:
        _MODEL_CACHE[key] = load_model(key)
    return _MODEL_CACHE[key]


def rig_for(rig: str, rig_map: str | None = None):
    """The (cached, one per process) rig of a file and its joint map: (Rig, JointMap)."""
    from motiongen.retarget import load_rig, map_joints

    key = f"__rig__{rig}\0{rig_map}"
    if key not in _MODEL_CACHE:
        r = load_rig(rig)
        _MODEL_CACHE[key] = (r, map_joints(r, rig_map))
    return _MODEL_CACHE[key]


def _export_skeleton():
    from motiongen.mocap.canonical import default_export_skeleton

    if "__export_skeleton__" not in _MODEL_CACHE:
        _MODEL_CACHE["__export_skeleton__"] = default_export_skeleton()
    return _MODEL_CACHE["__export_skeleton__"]


def solve_clip(batch, k: int, index: int, label: str, cfg, *, in_place: bool = False):
    """Clip ``k`` of a PositionBatch -> (Motion on the export skeleton, IKResiduals).

    The one place a generated clip becomes a Motion: name ``{label}_{seed}_{index:04d}`` and
    provenance in ``meta`` (generator, seed, checkpoint SHA-256; a sequence's ``segments`` and a loop's
    ``loop`` record, which the writers put in the asset); used by jobs and ``motiongen.generate``.
    A loop (``batch.meta["loop"]``) is solved as a ring (:mod:`motiongen.ik.loop`); ``in_place``
    then removes its horizontal travel.
    """
    import numpy as np

    from motiongen.ik import solve
    from motiongen.ik.loop import in_place as make_in_place
    from motiongen.ik.loop import solve_loop

    seed = int(batch.seeds[k])
    contacts = None if batch.contacts is None else batch.contacts[k]
    travels = batch.meta.get("loop_root_travel_m")
    if batch.meta.get("loop") and travels is not None:
        travel = np.asarray(travels[k], dtype=np.float64)
        result = solve_loop(batch.positions[k], _export_skeleton(), batch.fps, cfg, travel=travel, contacts=contacts)
    else:
        travel = None
        result = solve(batch.positions[k], _export_skeleton(), batch.fps, cfg, contacts=contacts)
    motion = result.motion
    meta = dict(motion.meta)
    meta.update({"generator": batch.generator, "seed": seed, "checkpoint_sha256": str(batch.meta.get("checkpoint_sha256", ""))})
    if travel is not None:
        if in_place:
            motion = make_in_place(motion, travel)
            travel = travel * np.array([0.0, 1.0, 0.0])
        meta["loop"] = loop_record(motion.num_frames, motion.fps, travel, in_place)
    if batch.meta.get("segments"):
        meta["segments"] = segment_record(batch.meta["segments"], motion.fps)
    residuals = IKResiduals(
        max_position_error_m=float(np.max(result.position_error_m)),
        mean_position_error_m=float(np.mean(result.position_error_m)),
        max_bone_length_error_m=float(np.max(result.bone_length_error_m)),
        foot_skating_before=result.stats.get("foot_skating_before"),
        foot_skating_after=result.stats.get("foot_skating_after"),
    )
    return motion.replace(name=f"{label}_{seed}_{index:04d}", meta=meta), residuals


#: how loop assets are laid out (written into each loop asset's metadata)
LOOP_CONVENTION = ("frames 0..T-1 are one cycle; the last frame does not repeat the first: frame T would be frame 0 "
                   "with the root moved by root_travel_m. glTF adds a closing key at T/fps (the first pose, root moved), "
                   "so players that loop over the keys' time range loop seamlessly")


def loop_record(frames: int, fps: float, travel, in_place: bool) -> dict:
    """The ``loop`` metadata of a loop asset (USD customData, glTF extras, the manifest)."""
    x, y, z = (float(v) for v in travel)
    return {"cyclic": True, "frames": int(frames), "period_s": frames / float(fps), "in_place": bool(in_place),
            "root_travel_m": {"x": x, "y": y, "z": z}, "convention": LOOP_CONVENTION}


def loop_travel(loop: dict):
    """(3,) the root travel per cycle of a ``loop`` record."""
    t = loop["root_travel_m"]
    return [t["x"], t["y"], t["z"]]


def segment_record(segments: list[dict], fps: float) -> dict:
    """A sequence's segments as named time ranges, ``"<n>_<kind>": {kind, start_s, end_s, start_frame,
    end_frame[, pace]}`` (nested dicts: USD customData and glTF extras keep them as they are)."""
    out = {}
    for n, seg in enumerate(segments):
        kind = "+".join(seg["kind"]) or "any"
        rec = {"kind": kind, "start_s": float(seg["start_s"]), "end_s": float(seg["end_s"]),
               "start_frame": int(round(seg["start_s"] * fps)), "end_frame": int(round(seg["end_s"] * fps))}
        if seg.get("pace"):
            rec["pace"] = seg["pace"]
        out[f"{n}_{kind}"] = rec
    return out


def process_chunk(job: Job, chunk: Chunk, out_dir: str, skip: frozenset[str], hooks=None) -> tuple[list[AssetRecord], list[str]]:
    """Sample, solve and write one chunk; returns the records of the assets written and failures."""
    from motiongen.core.threads import single_blas_thread

    with single_blas_thread():   # clip-sized products: faster on one BLAS thread (motiongen.core.threads)
        return _process_chunk(job, chunk, out_dir, skip, hooks)


def _process_chunk(job: Job, chunk: Chunk, out_dir: str, skip: frozenset[str], hooks=None) -> tuple[list[AssetRecord], list[str]]:
    from motiongen.core.motion import PositionBatch
    from motiongen.exporters import export as export_motion
    from motiongen.exporters.mesh import body_mesh
    from motiongen.ik import IKConfig
    from motiongen.mocap.resample import resample, resample_loop

    out = Path(out_dir)
    if hooks is None:
        hooks = load_hooks(job.hooks)
    group: AssetGroup = job.assets[chunk.group_index]
    gen = generator_for(group.model)
    batch = sample_clips(gen, list(chunk.seeds), group.clip_seconds(), project=group.project, kinds=group.kind,
                         sequence=group.segments(), loop=group.loop)
    ckpt_sha = str(batch.meta.get("checkpoint_sha256", ""))
    label = model_label(group.model)
    records: list[AssetRecord] = []
    failures: list[str] = []

    def guarded(stage_fn, asset_name):
        try:
            return stage_fn()
        except HookError as e:
            if job.on_error == "warn":
                failures.append(f"{asset_name}: {e}")
                return None
            raise

    batch = guarded(lambda: run_stage(hooks, "after_sample", batch, asset=f"chunk {chunk.ordinal}"), f"chunk {chunk.ordinal}")
    if batch is None:
        return records, failures
    if not isinstance(batch, PositionBatch):
        raise HookError(f"after_sample hooks must return a PositionBatch, got {type(batch).__name__}")
    cfg = IKConfig(refine=group.ik.refine, clean_feet=group.ik.clean_feet)

    def prepare(k: int, clip_index: int):
        """Clip k solved, through its after_ik and before_export hooks, at the group's fps; None when
        nothing of it is to be written or a hook skipped it."""
        todo = [a for a in chunk.assets[k] if a.path not in skip]
        if not todo:
            return None
        asset_name = f"{group.group}[{clip_index}]"
        motion, residuals = solve_clip(batch, k, clip_index, label, cfg, in_place=group.in_place)
        motion = guarded(lambda: run_stage(hooks, "after_ik", motion, asset=asset_name), asset_name)
        if motion is None:
            return None
        motion = guarded(lambda: run_stage(hooks, "before_export", motion, asset=asset_name), asset_name)
        if motion is None:
            return None
        if abs(motion.fps - group.fps) > 1e-9:
            loop = motion.meta.get("loop")
            motion = resample_loop(motion, group.fps, loop_travel(loop)) if isinstance(loop, dict) else resample(motion, group.fps)
        return k, clip_index, todo, motion, residuals

    def contacts_of(k: int, motion):
        return None if batch.contacts is None or motion.num_frames != batch.num_frames else batch.contacts[k]

    def on_rig(prepared: list) -> list:
        """The prepared clips retargeted onto the group's rig: the plain ones together (retarget_many,
        bit-identical to one at a time and about twice as fast), loops one by one as rings."""
        from motiongen.retarget.solve import retarget_loop, retarget_many

        rig, mapping = rig_for(group.rig, group.rig_map)
        anims = [None] * len(prepared)
        # every prepared clip is at the group's fps (prepare resamples), as retarget_many needs
        plain = [i for i, (_, _, _, motion, _) in enumerate(prepared) if not isinstance(motion.meta.get("loop"), dict)]
        together = retarget_many([(prepared[i][3], contacts_of(prepared[i][0], prepared[i][3])) for i in plain], rig, mapping)
        for i, anim in zip(plain, together):
            anims[i] = anim
        for i, (k, _, _, motion, _) in enumerate(prepared):
            if anims[i] is None:   # a seamless loop: retargeted as a ring, the closing key in glTF
                anims[i] = retarget_loop(motion, rig, mapping, loop_travel(motion.meta["loop"]), contacts=contacts_of(k, motion))
        return anims

    def write(k: int, clip_index: int, todo: list, motion, residuals, anim) -> bool:
        """Write clip k's assets and records; False when a stop was requested."""
        mesh = body_mesh(motion.skeleton) if (group.mesh and anim is None) else None  # cached per skeleton
        for asset in todo:
            path = out / asset.path
            metadata = {"generator": batch.generator, "seed": int(chunk.seeds[k]), "checkpoint_sha256": ckpt_sha,
                        "model": label, "clip_index": int(clip_index)}
            if anim is not None:
                from motiongen.retarget import write_rig_animation

                if motion.meta.get("segments"):
                    metadata["segments"] = motion.meta["segments"]
                if isinstance(motion.meta.get("loop"), dict):
                    x, y, z = anim.meta["loop_travel_m"]
                    metadata["loop"] = {**motion.meta["loop"], "root_travel_m": {"x": x, "y": y, "z": z}}
                written = guarded(lambda: write_rig_animation(anim, path, metadata=metadata,
                                                              on_document=document_callback(hooks, asset.path)), asset.path)
            else:
                # The exporter registry resolves usda/usdc to the USD writer by extension.
                written = guarded(lambda: export_motion(motion, path, format=asset.format, mesh=mesh, overwrite=True, metadata=metadata,
                                                        on_document=document_callback(hooks, asset.path)), asset.path)
            if written is None:
                continue
            rec = AssetRecord(path=asset.path, format=asset.format, group=group.group, index=int(clip_index),
                              seed=int(chunk.seeds[k]), model=label, checkpoint_sha256=ckpt_sha, frames=motion.num_frames,
                              fps=motion.fps, ik=residuals, sha256=mf.sha256_file(path), bytes=path.stat().st_size,
                              recipe_sha256=asset.recipe or None,
                              extra={**({"kind": list(group.kind)} if group.kind else {}), **_provenance(batch, k),
                                     **({"rig": Path(group.rig).name, "rig_mapping": anim.meta["mapping"]}
                                        if anim is not None else {})})
            rec_dict = guarded(lambda: run_stage(hooks, "after_export", rec.model_dump(mode="json"), asset=asset.path), asset.path)
            if rec_dict is not None:
                extra = {k2: v for k2, v in rec_dict.items() if k2 not in AssetRecord.model_fields}
                extra.update(rec_dict.get("extra", {}))
                rec = rec.model_copy(update={"extra": extra})
            records.append(rec)
            mf.journal_append(out, rec)
            if _STOP["requested"]:
                return False
        return True

    if group.rig:
        # every clip of the chunk first (their per-clip hooks included), then one retargeting pass
        prepared = [p for p in (prepare(k, c) for k, c in enumerate(chunk.indices)) if p is not None]
        for p, anim in zip(prepared, on_rig(prepared)):
            if not write(*p, anim):
                return records, failures
        return records, failures
    for k, clip_index in enumerate(chunk.indices):
        p = prepare(k, clip_index)
        if p is not None and not write(*p, None):
            return records, failures
    return records, failures


def _provenance(batch, k: int) -> dict:
    """What the manifest records of where clip k came from: the training takes an example-based clip
    (or a projected one) was made from, with their tags and share of the clip."""
    sources = batch.meta.get("sources")
    out = {}
    if batch.meta.get("segments"):
        out["segments"] = segment_record(batch.meta["segments"], batch.fps)
    travels = batch.meta.get("loop_root_travel_m")
    if batch.meta.get("loop") and travels is not None:
        out["loop_root_travel_m"] = [float(v) for v in travels[k]]
    if sources is not None and k < len(sources):
        out["sources"] = sources[k]
    if batch.meta.get("projected_by"):
        out["projected_by"] = batch.meta["projected_by"]
    return out


def sample_clips(gen, seeds: list[int], seconds: float, *, project: bool = False, kinds=None, sequence=None,
                 loop: bool = False):
    """Sample one clip per seed (of ``kinds`` of motion, a ``sequence`` of segments, or seamless
    ``loop`` clips, for generators that support them); with ``project``, a seed model's clips are
    projected onto real motion (the genmm bank; generators that already are example-based are left as
    they are)."""
    batch = _sample_clips(gen, seeds, seconds, kinds, sequence, loop)
    if project and not hasattr(gen, "project"):
        batch = generator_for(PROJECTOR_MODEL).project(batch)
    return batch


def _sample_clips(gen, seeds: list[int], seconds: float, kinds=None, sequence=None, loop: bool = False):
    """One clip per seed. The example-based generator is batch- and thread-independent by construction;
    a network is sampled one clip at a time on one thread, because a batched or multi-threaded
    convolution may round differently with the batch shape or the thread count (a clip's bytes must
    depend only on its seed)."""
    import numpy as np

    from motiongen.core.motion import PositionBatch

    if kinds or sequence is not None or loop:
        # a seed model refuses a kind, sequence or loop before any work
        gen.check_request(None if sequence is not None else seconds, kinds, sequence, loop)
    if hasattr(gen, "project"):
        return gen.sample_seeds(seeds, None if sequence is not None else seconds, kinds=kinds, sequence=sequence, loop=loop)
    if hasattr(gen, "sample_seeds"):
        import torch

        threads = torch.get_num_threads()
        torch.set_num_threads(1)
        try:
            parts = [gen.sample_seeds([s], seconds) for s in seeds]
        finally:
            torch.set_num_threads(threads)
        first = parts[0]
        return PositionBatch(np.concatenate([p.positions for p in parts]), first.skeleton, first.fps, np.array(seeds),
                             first.generator, first.meta)
    # Clip i of sample(n, s, seed) uses seed + i: consecutive seeds are one batched call.
    if all(b - a == 1 for a, b in zip(seeds, seeds[1:])):
        return gen.sample(len(seeds), seconds, seed=int(seeds[0]))
    parts = [gen.sample(1, seconds, seed=int(s)) for s in seeds]
    first = parts[0]
    return PositionBatch(np.concatenate([p.positions for p in parts]), first.skeleton, first.fps, np.array(seeds),
                         first.generator, first.meta)


# --------------------------------------------------------------------------------------------------
# Signals: SIGTERM finishes the asset in flight, writes the manifest and exits cleanly.

_STOP = {"requested": False}


def _request_stop(signum, frame):
    _STOP["requested"] = True


def _worker_init():
    from motiongen.core.threads import one_thread_per_process

    signal.signal(signal.SIGTERM, _request_stop)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    one_thread_per_process()   # one worker per core: more threads per worker only contend


def _worker_chunk(args):
    job_json, chunk, out_dir, skip = args
    job = Job.model_validate_json(job_json)
    return chunk.ordinal, process_chunk(job, chunk, out_dir, skip)


def run_job(job: Job, *, base_dir: str | Path = ".", out: str | Path | None = None, shard: tuple[int, int] | None = None,
            workers: int = 1, executor: str = "local", ray_address: str | None = None, progress: bool = True,
            on_progress: Callable[[int, int], None] | None = None, on_change: str = "redo", redo=None) -> RunSummary:
    """Run a validated job; see the module docstring for determinism and resume.

    ``on_change``: what to do with assets the folder holds that were made with other options (another
    recipe): "redo" them (default) or "refuse" to run (JobError naming them, before any work).
    ``redo``: a gallery review (path to review.json or a ``Review``): its rejected clips get new seeds
    and are remade (:mod:`motiongen.pipeline.redo`); seeds replaced by earlier reviews of the folder
    (``redo-seeds.json``) apply with or without it."""
    from motiongen.pipeline.redo import apply_replacements, load_review, redo_replacements, write_redo_seeds

    if on_change not in ("redo", "refuse"):
        raise JobError(f"on_change must be 'redo' or 'refuse', got {on_change!r}")
    t0 = time.perf_counter()
    out_dir = Path(out) if out is not None else Path(base_dir) / job.output
    job = resolve_rig_paths(job, base_dir)
    review = load_review(redo) if isinstance(redo, (str, Path)) else redo
    replaced = redo_replacements(job, out_dir, review)   # a review naming groups or clips this job lacks fails before any work
    job = apply_replacements(job, replaced)
    hooks = load_hooks(job.hooks)  # import + signature check before any work
    chunks = select_shard(plan(job, out_dir), shard)  # every path checked before the folder exists
    created = not out_dir.exists()
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise JobError(f"output: cannot create the output folder {out_dir}: {e.strerror}") from None
    if not os.access(out_dir, os.W_OK):
        raise JobError(f"output: the output folder {out_dir} is not writable")
    if review is not None and review.rejected:
        write_redo_seeds(out_dir, replaced)   # remembered first: a later plain rerun keeps the new seeds
    try:
        return _run_job_in(job, out_dir, chunks, hooks, t0, shard=shard, workers=workers, executor=executor,
                           ray_address=ray_address, progress=progress, on_progress=on_progress, on_change=on_change,
                           replaced=replaced)
    except BaseException:
        if created:
            _remove_if_empty(out_dir)  # a run that failed before writing any asset leaves no folder behind
        raise


def _remove_if_empty(out_dir: Path) -> None:
    """Remove a folder this run created if it holds nothing but motiongen's own bookkeeping files."""
    own = (mf.MANIFEST_NAME, mf.LOCK_NAME)
    try:
        entries = list(out_dir.iterdir())
        if all(p.is_file() and (p.name in own or p.name.startswith((mf.JOURNAL_PREFIX, mf.TEMP_PREFIX))) for p in entries):
            for p in entries:
                p.unlink()
            out_dir.rmdir()
    except OSError:
        pass


def resolve_rig_paths(job: Job, base_dir: str | Path) -> Job:
    """The job with each group's rig and rig map as absolute paths (relative ones are relative to the job
    file's folder), so workers anywhere read the same files."""
    groups = []
    for g in job.assets:
        update = {k: str((Path(base_dir) / v).resolve()) for k in ("rig", "rig_map") if (v := getattr(g, k))}
        groups.append(g.model_copy(update=update) if update else g)
    return job.model_copy(update={"assets": groups})


def _run_job_in(job: Job, out_dir: Path, chunks: list[Chunk], hooks, t0: float, *, shard, workers, executor, ray_address,
                progress, on_progress, on_change, replaced=None) -> RunSummary:
    summary = RunSummary(out_dir)
    jsha = job_sha256(job)
    group_order = {g.group: i for i, g in enumerate(job.assets)}
    fmt_order = {f: i for i, f in enumerate(FORMAT_EXTENSIONS)}

    def order(r: AssetRecord):
        return (group_order.get(r.group, 1 << 30), r.index, fmt_order.get(r.format, 99), r.path)

    with mf.FolderLock(out_dir):
        mf.clean_temp_files(out_dir)
        existing = mf.load_records(out_dir)
        planned = {a.path: a for c in chunks for clip in c.assets for a in clip}
        summary.rejected_removed = _remove_rejected(out_dir, existing, planned, replaced or {})
        on_disk = {p for p, r in existing.items() if mf.file_verifies(out_dir, r)}
        complete = {p for p in planned if p in on_disk and existing[p].recipe_sha256 == planned[p].recipe}
        changed = sorted(p for p in planned if p in on_disk and p not in complete)
        if changed and on_change == "refuse":
            raise JobError(f"{len(changed)} assets in {out_dir} were made with other options than this run's "
                           f"(e.g. {changed[0]}: other model, seconds, fps, mesh, IK options, projection, hooks or motiongen "
                           "version); rerun with --on-change redo to remake them, or write to another --out")
        summary.changed = len(changed)
        # The manifest keeps every verified asset of the folder (earlier runs' too) except those this run
        # redoes; a shard run lists only its own.
        kept = {p: existing[p] for p in (complete if shard is not None else (on_disk - set(changed)))}
        summary.skipped = len(complete)
        todo = [c for c in chunks if any(a.path not in complete for clip in c.assets for a in clip)]
        total_assets = sum(len(clip) for c in todo for clip in c.assets)
        done_assets = 0
        bar = None
        if progress:
            from tqdm import tqdm

            bar = tqdm(total=total_assets, unit="asset", desc="export", leave=True)
        previous = {sig: signal.getsignal(sig) for sig in (signal.SIGTERM,)}
        signal.signal(signal.SIGTERM, _request_stop)
        _STOP["requested"] = False

        last_manifest = float("-inf")

        def absorb(records, failures):
            nonlocal done_assets, last_manifest
            for r in records:
                kept[r.path] = r
            summary.written.extend(records)
            summary.failed.extend(failures)
            # Every finished asset is already in its worker's journal (a killed run loses nothing), so the
            # manifest, which grows with the batch, is rewritten at most every MANIFEST_INTERVAL_S and at the end:
            # rewriting it after every chunk made a 2,000-clip batch quadratic (0.13 s per write at 1,200 records).
            now = time.perf_counter()
            if now - last_manifest >= MANIFEST_INTERVAL_S:
                summary.manifest = mf.write_manifest(out_dir, list(kept.values()), jsha, shard, order)
                last_manifest = now
            done_assets += len(records) + len(failures)
            if bar is not None:
                bar.update(len(records) + len(failures))
            if on_progress is not None:
                on_progress(done_assets, total_assets)

        try:
            skip = frozenset(complete)
            if executor == "ray":
                _run_ray(job, todo, out_dir, skip, absorb, ray_address)
            elif workers > 1 and len(todo) > 1:
                _run_processes(job, todo, out_dir, skip, absorb, workers)
            else:
                for c in todo:
                    if _STOP["requested"]:
                        break
                    absorb(*process_chunk(job, c, str(out_dir), skip, hooks))
            # every journaled asset is in the manifest now (absorb saw it, or the next run's load will)
            journaled = mf.load_records(out_dir)
            for p, r in journaled.items():
                if p not in kept and (shard is None or p in planned) and mf.file_verifies(out_dir, r) \
                        and (p not in planned or r.recipe_sha256 == planned[p].recipe):
                    kept[p] = r
            summary.manifest = mf.write_manifest(out_dir, list(kept.values()), jsha, shard, order)
            # a journal is done with once its assets are in this manifest; another shard's finished ones (verified
            # when the run started) are not
            mf.remove_journals(out_dir, lambda r: r.path not in kept and r.path not in planned and r.path in on_disk)
        except BaseException:
            if summary.written:   # best effort: the manifest lists what finished (the journals keep it either way)
                try:
                    summary.manifest = mf.write_manifest(out_dir, list(kept.values()), jsha, shard, order)
                except Exception:
                    pass
            raise
        finally:
            if bar is not None:
                bar.close()
            for sig, handler in previous.items():
                signal.signal(sig, handler)
            summary.interrupted = _STOP["requested"]
    summary.seconds = time.perf_counter() - t0
    return summary


def _remove_rejected(out_dir: Path, existing: dict[str, AssetRecord], planned: dict, replaced: dict[str, dict[int, int]]) -> int:
    """Forget (and delete) the files of clips whose seed was replaced by a review: a record of a
    replaced clip made with another seed. Returns how many files were removed."""
    removed = 0
    for path, r in list(existing.items()):
        seed = replaced.get(r.group, {}).get(r.index)
        if seed is None or r.seed == seed:
            continue
        del existing[path]
        if path not in planned:   # the same path is simply rewritten by this run
            try:
                (out_dir / path).unlink()
                removed += 1
            except FileNotFoundError:
                pass
        else:
            removed += 1
    return removed


def _run_processes(job: Job, todo: list[Chunk], out_dir: Path, skip, absorb, workers: int):
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor

    ctx = mp.get_context("spawn")  # torch and fork do not mix
    job_json = job.model_dump_json()
    with ProcessPoolExecutor(max_workers=workers, mp_context=ctx, initializer=_worker_init) as pool:
        pending = {pool.submit(_worker_chunk, (job_json, c, str(out_dir), skip)) for c in todo}
        try:
            from concurrent.futures import FIRST_COMPLETED, wait

            while pending:
                done, pending = wait(pending, timeout=0.5, return_when=FIRST_COMPLETED)
                for fut in done:
                    _, (records, failures) = fut.result()
                    absorb(records, failures)
                if _STOP["requested"]:
                    for fut in pending:
                        fut.cancel()
                    for fut in pending:
                        if not fut.cancelled():
                            try:
                                _, (records, failures) = fut.result()
                                absorb(records, failures)
                            except Exception:
                                pass
                    break
        except BaseException:
            for fut in pending:
                fut.cancel()
            raise


def _run_ray(job: Job, todo: list[Chunk], out_dir: Path, skip, absorb, address: str | None):
    try:
        import ray
    except ImportError:
        from motiongen.errors import MissingDependencyError

        raise MissingDependencyError("ray", "--executor ray", extra="ray") from None
    started_here = False
    if not ray.is_initialized():
        ray.init(address=address, include_dashboard=False, log_to_driver=False)
        started_here = True
    try:
        remote_chunk = ray.remote(_worker_chunk)
        job_json = job.model_dump_json()
        refs = [remote_chunk.remote((job_json, c, str(out_dir), skip)) for c in todo]
        while refs:
            ready, refs = ray.wait(refs, num_returns=1)
            _, (records, failures) = ray.get(ready[0])
            absorb(records, failures)
            if _STOP["requested"]:
                for r in refs:
                    ray.cancel(r)
                break
    finally:
        if started_here:
            ray.shutdown()


def load_job(path: str | Path) -> Job:
    """Read and validate a YAML or JSON job file; errors name the file and the field path."""
    from pydantic import ValidationError as PydanticValidationError

    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as e:
        raise JobError(f"{path}: cannot read the job file: {e.strerror}") from None
    except UnicodeDecodeError:
        raise JobError(f"{path}: not a UTF-8 text file") from None
    try:
        if path.suffix.lower() == ".json":
            data = json.loads(text)
        else:
            import yaml

            data = yaml.safe_load(text)
    except Exception as e:
        raise JobError(f"{path}: not valid {'JSON' if path.suffix.lower() == '.json' else 'YAML'}: {e}") from None
    if not isinstance(data, dict):
        raise JobError(f"{path}: a job file must be a mapping with an 'assets' list, got {type(data).__name__}")
    try:
        return Job.model_validate(data)
    except PydanticValidationError as e:
        raise JobError(f"{path}: invalid job:\n" + format_validation_error(e)) from None


def format_validation_error(e) -> str:
    lines = []
    for err in e.errors():
        loc = ".".join(str(x) if not isinstance(x, int) else f"[{x}]" for x in err["loc"]).replace(".[", "[")
        msg = err["msg"]
        if err["type"] == "extra_forbidden":
            msg = "unknown key (not allowed)"
        got = err.get("input")
        got_text = "" if err["type"] in ("missing", "extra_forbidden") else f" (got {str(got)[:60]!r})"
        lines.append(f"  {loc or '(top level)'}: {msg}{got_text}")
    return "\n".join(lines)
