"""The work on one chunk (in this process, a worker process or a Ray task): its clips from the clip
engine, their assets written, one manifest record each, journaled the moment the file is complete.

A job's hooks run at their stages through :class:`HookStages`; with ``on_error: warn`` a failing hook
skips its chunk, clip or asset and is reported, otherwise it stops the run. A stop request (SIGTERM,
SIGINT in a batch) is honoured after the asset in flight.
"""

from __future__ import annotations

from pathlib import Path

from motiongen.clips.engine import ClipStages, make_clips
from motiongen.clips.request import ClipRequest
from motiongen.errors import HookError
from motiongen.pipeline import manifest as mf
from motiongen.pipeline.hooks import document_callback, load_hooks, run_stage
from motiongen.pipeline.plan import Chunk, after_export_sha256, build_requests, job_sha256, recipe_fields
from motiongen.schemas.job import AssetGroup, AssetRecord, Job

#: set by the signal handlers of a run (and of its workers): finish the asset in flight, then stop
STOP = {"requested": False, "signal": None}


def request_stop(signum, frame) -> None:
    STOP["requested"] = True
    STOP["signal"] = signum


def interrupt_once(signum, frame) -> None:
    """Ctrl-C during a batch: the first finishes the asset in flight (:func:`request_stop`), a second stops now."""
    if STOP["requested"] and STOP["signal"] == signum:
        raise KeyboardInterrupt
    request_stop(signum, frame)


class HookStages(ClipStages):
    """The engine's stages running a job's hooks; a HookError under ``on_error: warn`` skips (None) and is
    reported in ``failures``."""

    def __init__(self, hooks: dict, on_error: str, failures: list[str], chunk_name: str):
        self.hooks, self.on_error, self.failures, self.chunk_name = hooks, on_error, failures, chunk_name

    def guarded(self, stage: str, value, asset: str):
        try:
            return run_stage(self.hooks, stage, value, asset=asset)
        except HookError as e:
            if self.on_error == "warn":
                self.failures.append(f"{asset}: {e}")
                return None
            raise

    def after_sample(self, batch):
        return self.guarded("after_sample", batch, self.chunk_name)

    def after_ik(self, motion, asset):
        return self.guarded("after_ik", motion, asset)

    def before_export(self, motion, asset):
        return self.guarded("before_export", motion, asset)


_REQUESTS: dict[tuple[str, int], ClipRequest] = {}


def request_of(job: Job, group_index: int) -> ClipRequest:
    """The request of a job's group, built once per process (workers build their own from the job)."""
    key = (job_sha256(job), group_index)
    if key not in _REQUESTS:
        for gi, request in enumerate(build_requests(job)):
            _REQUESTS[(key[0], gi)] = request
    return _REQUESTS[key]


def process_chunk(job: Job, chunk: Chunk, out_dir: str, skip: frozenset[str], hooks=None,
                  request: ClipRequest | None = None) -> tuple[list[AssetRecord], list[str]]:
    """Make and write one chunk; returns the records of the assets written and the failures (warn mode)."""
    from motiongen.core.threads import single_blas_thread
    from motiongen.exporters import export
    from motiongen.exporters.mesh import body_mesh

    out = Path(out_dir)
    hooks = load_hooks(job.hooks) if hooks is None else hooks
    group: AssetGroup = job.assets[chunk.group_index]
    request = request or request_of(job, chunk.group_index)
    records: list[AssetRecord] = []
    failures: list[str] = []
    stages = HookStages(hooks, job.on_error, failures, f"chunk {chunk.ordinal}")
    position = {index: k for k, index in enumerate(chunk.indices)}
    recipe = recipe_fields(request, job)
    records_sha = after_export_sha256(job)
    with single_blas_thread():   # clip-sized products: faster on one BLAS thread (motiongen.core.threads)
        clips = make_clips(request, chunk.seeds, chunk.indices, group=group.group, stages=stages,
                           wanted=lambda k: any(a.path not in skip for a in chunk.assets[k]))
        for clip in clips:
            mesh = body_mesh(clip.motion.skeleton) if (request.mesh and clip.anim is None) else None  # cached per skeleton
            for asset in chunk.assets[position[clip.index]]:
                if asset.path in skip:
                    continue
                path = out / asset.path
                written = _guarded(stages, lambda: export(clip.asset, path, format=asset.format, mesh=mesh, overwrite=True,
                                                          metadata=clip.metadata,
                                                          on_document=document_callback(hooks, asset.path)), asset.path)
                if written is None:
                    continue
                rec = AssetRecord(path=asset.path, format=asset.format, group=group.group, index=clip.index, seed=clip.seed,
                                  model=request.label, checkpoint_sha256=clip.metadata["checkpoint_sha256"],
                                  frames=clip.motion.num_frames, fps=clip.motion.fps, ik=clip.residuals,
                                  sha256=mf.sha256_file(path), bytes=path.stat().st_size, recipe_sha256=asset.recipe or None,
                                  extra=dict(clip.provenance), recipe=recipe, after_export_sha256=records_sha)
                rec = after_export(rec, stages, asset.path)
                records.append(rec)
                mf.journal_append(out, rec)
                if STOP["requested"]:
                    return records, failures
    return records, failures


def after_export(record: AssetRecord, stages: HookStages, asset: str) -> AssetRecord:
    """The record through the job's after_export hooks (their keys go into ``extra``; the extra they were
    given is kept as ``base_extra``, so a rerun with other after_export hooks rewrites the record only)."""
    if not stages.hooks.get("after_export"):
        return record
    base = dict(record.extra)
    rec_dict = stages.guarded("after_export", record.model_dump(mode="json"), asset)
    if rec_dict is None:
        return record.model_copy(update={"base_extra": base})
    extra = {k: v for k, v in rec_dict.items() if k not in AssetRecord.model_fields}
    extra.update(rec_dict.get("extra", {}))
    return record.model_copy(update={"extra": extra, "base_extra": base})


def refresh_record(record: AssetRecord, job: Job, hooks, out_dir: Path) -> AssetRecord:
    """A complete asset's record made again by this job's after_export hooks, its file untouched."""
    stages = HookStages(hooks, job.on_error, [], "records")
    base = record.base_extra if record.base_extra is not None else record.extra
    rec = record.model_copy(update={"extra": dict(base), "base_extra": None, "after_export_sha256": after_export_sha256(job)})
    rec = after_export(rec, stages, record.path)
    mf.journal_append(out_dir, rec)
    return rec


def _guarded(stages: HookStages, write, asset: str):
    """``write()``, a failing ``on_document`` hook skipping the asset under ``on_error: warn``."""
    try:
        return write()
    except HookError as e:
        if stages.on_error == "warn":
            stages.failures.append(f"{asset}: {e}")
            return None
        raise
