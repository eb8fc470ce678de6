"""Running a job: plan -> chunks through the clip engine -> manifest, resumable and shardable.

The pieces: :mod:`~motiongen.pipeline.plan` (requests, asset paths and recipes, chunks, shards),
:mod:`~motiongen.pipeline.work` (one chunk: clips made and written, records journaled),
:mod:`~motiongen.pipeline.executors` (this process, worker processes, Ray); this module orchestrates.

Resume: an asset is complete when a manifest or journal of the output folder lists it, its file
verifies (size and SHA-256) *and* it was made from the same recipe (``recipe_sha256``, see
:mod:`~motiongen.pipeline.plan`). Complete assets are never redone or rewritten; an asset made with other
options is redone (the default, ``on_change="redo"``) or the run stops before any work
(``on_change="refuse"``). Each asset is journaled the moment it is written
(``.motiongen-journal-<pid>.jsonl``, one line per asset, per process), so after a kill at most the
assets in flight are made again. A run's manifest lists every verified asset of the folder, this run's
and earlier runs' alike (shard runs list their own).
"""

from __future__ import annotations

import os
import signal
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

from motiongen.errors import JobError
from motiongen.pipeline import manifest as mf
from motiongen.pipeline.executors import run_local, run_processes, run_ray
from motiongen.pipeline.hooks import load_hooks
from motiongen.pipeline.plan import (after_export_sha256, build_requests, changed_fields, job_sha256, plan, recipe_fields,
                                     resolve_rig_paths, select_shard)
from motiongen.pipeline.work import STOP, interrupt_once, refresh_record, request_stop
from motiongen.schemas.job import FORMAT_EXTENSIONS, AssetRecord, Job

MANIFEST_INTERVAL_S = 5.0   # a running batch rewrites its manifest at most this often (journals hold the rest)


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
    records_refreshed: int = 0  # complete assets whose records other after_export hooks made: records rewritten, files kept
    stop_signal: int | None = None  # the signal that interrupted the run (SIGINT, SIGTERM), when one did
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
                         "the max, a few cm, is where the foot cleanup moves a foot onto its plant, and its knee with it)")
        lines.append(f"written {len(self.written)}, already complete {self.skipped}, failed {len(self.failed)}, "
                     f"{self.seconds:.1f} s -> {self.out_dir}")
        if self.rejected_removed:
            lines.append(f"{self.rejected_removed} rejected files removed; their clips were remade with new seeds (redo-seeds.json)")
        if self.changed:
            lines.append(f"{self.changed} of them replaced assets made with other options (--on-change refuse stops instead)")
        if self.records_refreshed:
            lines.append(f"{self.records_refreshed} records rewritten by this job's after_export hooks (their files kept)")
        if self.interrupted:
            lines.append("interrupted by a signal: finished the asset in flight; rerun the same command to resume")
        return "\n".join(lines)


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
    requests = build_requests(job)  # every group validated once, before any work
    chunks = select_shard(plan(job, out_dir, requests), shard)  # every path checked before the folder exists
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
        return _run_job_in(job, out_dir, chunks, hooks, requests, t0, shard=shard, workers=workers, executor=executor,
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


def _run_job_in(job: Job, out_dir: Path, chunks: list, hooks, requests, t0: float, *, shard, workers, executor, ray_address,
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
            raise JobError(_changed_message(changed, existing, planned, [recipe_fields(r, job) for r in requests], out_dir))
        summary.changed = len(changed)
        # after_export hooks make records, not files: a complete asset whose record other ones made keeps its file
        records_sha = after_export_sha256(job)
        for p in sorted(complete):
            if existing[p].after_export_sha256 != records_sha:
                existing[p] = refresh_record(existing[p], job, hooks, out_dir)
                summary.records_refreshed += 1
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
        # SIGTERM and a first Ctrl-C finish the asset in flight (the chunks in flight, with workers), write the
        # manifest and return; a second Ctrl-C stops at once (journals keep every finished asset)
        previous = {sig: signal.getsignal(sig) for sig in (signal.SIGTERM, signal.SIGINT)}
        signal.signal(signal.SIGTERM, request_stop)
        signal.signal(signal.SIGINT, interrupt_once)
        STOP["requested"], STOP["signal"] = False, None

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
                run_ray(job, todo, out_dir, skip, absorb, ray_address)
            elif workers > 1 and len(todo) > 1:
                run_processes(job, todo, out_dir, skip, absorb, workers)
            else:
                run_local(job, todo, out_dir, skip, absorb, hooks, requests)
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
            summary.interrupted = STOP["requested"]
            summary.stop_signal = STOP["signal"]
    summary.seconds = time.perf_counter() - t0
    return summary


def _changed_message(changed: list[str], existing: dict, planned: dict, recipes: list[dict], out_dir: Path) -> str:
    """Why ``--on-change refuse`` stops: which fields changed, old -> new, for how many assets (an example each)."""
    by_change: dict[tuple[str, ...], list[str]] = {}
    for p in changed:
        key = tuple(changed_fields(existing[p].recipe, recipes[planned[p].group_index])) or ("the seed or format",)
        by_change.setdefault(key, []).append(p)
    parts = [f"{', '.join(fields)} ({len(paths)} assets, e.g. {paths[0]})" for fields, paths in by_change.items()]
    return (f"{len(changed)} assets in {out_dir} were made with other options than this run's: {'; '.join(parts)}; "
            "rerun with --on-change redo to remake them, or write to another --out")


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


def load_job(path: str | Path) -> Job:
    """Read and validate a YAML or JSON job file; errors name the file and the field path."""
    from motiongen.schemas.files import load_file

    return load_file(path, Job, what="job", error=JobError)
