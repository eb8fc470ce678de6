"""The run manifest (``manifest.json``), output-folder safety, the folder lock and temp-file cleanup."""

from __future__ import annotations

import json
import os
from pathlib import Path

from motiongen._version import __version__
from motiongen.errors import JobError, MotiongenError
from motiongen.fileio import TEMP_PREFIX, atomic_write_text, sha256_file  # noqa: F401 (re-exported)
from motiongen.schemas.job import AssetRecord, Manifest

MANIFEST_NAME = "manifest.json"
LOCK_NAME = ".motiongen.lock"
# Per-process append-only journals: one JSON asset record per line, written the moment the asset is
# complete, so a killed run's finished assets are known even before the manifest is rewritten.
JOURNAL_PREFIX = ".motiongen-journal-"


def manifest_name(shard: tuple[int, int] | None) -> str:
    return MANIFEST_NAME if shard is None else f"manifest-shard-{shard[0]}-of-{shard[1]}.json"


def safe_relative_path(out_dir: Path, rel: str, *, field: str) -> Path:
    """``out_dir / rel`` after checking it cannot escape ``out_dir`` (``..``, absolute paths, symlinks)."""
    if "\x00" in rel:
        raise JobError(f"{field}: path contains a NUL character")
    p = Path(rel)
    if p.is_absolute() or rel.startswith(("/", "\\")) or (len(rel) > 1 and rel[1] == ":"):
        raise JobError(f"{field}: asset path {rel!r} is absolute; it must be relative to the output folder")
    if any(part == ".." for part in p.parts):
        raise JobError(f"{field}: asset path {rel!r} contains '..' and could escape the output folder")
    if not p.parts or p.name in ("", "."):
        raise JobError(f"{field}: asset path {rel!r} is empty")
    target = out_dir / p
    root = out_dir.resolve()
    # Resolve symlinks of the parts that exist: a link inside the folder must not point outside it.
    resolved = target.resolve()
    if resolved != root and root not in resolved.parents:
        raise JobError(f"{field}: asset path {rel!r} resolves to {resolved}, outside the output folder {root} (symlink?)")
    return target


def load_records(out_dir: Path) -> dict[str, AssetRecord]:
    """Every asset record of every manifest and journal in the folder (plain, per-shard, journals of
    killed runs), by path; a journal's records are newer than the manifests'."""
    records: dict[str, AssetRecord] = {}
    for mf in sorted(out_dir.glob("manifest*.json")):
        try:
            m = Manifest.model_validate_json(mf.read_text())
        except Exception:
            continue  # an unreadable manifest only means those assets are redone
        for r in m.assets:
            records[r.path] = r
    for journal in sorted(out_dir.glob(JOURNAL_PREFIX + "*.jsonl")):
        for r in read_journal(journal):
            records[r.path] = r
    return records


def read_journal(journal: Path) -> list[AssetRecord]:
    """The records of one journal file ([] if unreadable); a line a kill cut short is skipped."""
    try:
        lines = journal.read_text().splitlines()
    except OSError:
        return []
    out = []
    for line in lines:
        try:
            out.append(AssetRecord.model_validate_json(line))
        except Exception:
            continue  # the line a kill cut short: that asset was not finished
    return out


def journal_path(out_dir: Path) -> Path:
    return Path(out_dir) / f"{JOURNAL_PREFIX}{os.getpid()}.jsonl"


def journal_append(out_dir: Path, record: AssetRecord) -> None:
    """Record one finished asset in this process's journal (one line, appended and flushed)."""
    with open(journal_path(out_dir), "a", encoding="utf-8") as f:
        f.write(record.model_dump_json() + "\n")
        f.flush()


def remove_journals(out_dir: Path, still_needed=None) -> None:
    """Remove the folder's journals, except (given ``still_needed(record) -> bool``) one holding a record
    that is still needed: a shard run's manifest lists only its own assets, so another shard's journal
    stays for that shard's next run."""
    for journal in Path(out_dir).glob(JOURNAL_PREFIX + "*.jsonl"):
        try:
            if still_needed is not None and any(still_needed(r) for r in read_journal(journal)):
                continue
            journal.unlink()
        except OSError:
            pass


def file_verifies(out_dir: Path, record: AssetRecord | None) -> bool:
    """True when the asset file exists and its size and SHA-256 match the record."""
    if record is None:
        return False
    p = out_dir / record.path
    try:
        return p.is_file() and p.stat().st_size == record.bytes and sha256_file(p) == record.sha256
    except OSError:
        return False


def is_complete(out_dir: Path, record: AssetRecord | None, recipe_sha256: str | None = None) -> bool:
    """True when the asset file verifies and (given a recipe) was made from that same recipe."""
    if record is None:
        return False
    if recipe_sha256 is not None and record.recipe_sha256 != recipe_sha256:
        return False
    return file_verifies(out_dir, record)


def write_manifest(out_dir: Path, records: list[AssetRecord], job_sha256: str, shard: tuple[int, int] | None, order) -> Path:
    """Write the manifest atomically, records sorted by ``order`` (so runs give identical files)."""
    m = Manifest(motiongen_version=__version__, job_sha256=job_sha256,
                 shard=None if shard is None else f"{shard[0]}/{shard[1]}", assets=sorted(records, key=order))
    path = out_dir / manifest_name(shard)
    atomic_write_text(path, json.dumps(m.model_dump(mode="json"), indent=1, sort_keys=False) + "\n")
    return path


def clean_temp_files(out_dir: Path) -> int:
    """Remove temp files that a killed run left behind: only motiongen's own, which all carry
    :data:`motiongen.fileio.TEMP_PREFIX` (exporters, manifests, checkpoints, previews alike)."""
    n = 0
    for p in out_dir.rglob(TEMP_PREFIX + "*"):
        try:
            p.unlink()
            n += 1
        except OSError:
            pass
    return n


class LockError(MotiongenError):
    """Another motiongen run holds the output folder."""


class FolderLock:
    """An exclusive lock on an output folder (``.motiongen.lock`` holding the owner's pid).

    Two runs pointed at the same folder would race on the manifest, so the second one stops with a
    clear message. A lock whose process is gone (a killed run) is taken over.
    """

    def __init__(self, out_dir: Path):
        self.path = out_dir / LOCK_NAME
        self.held = False

    def __enter__(self):
        for _ in range(2):
            try:
                fd = os.open(self.path, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o644)
            except FileExistsError:
                try:
                    pid = int(self.path.read_text().strip() or "0")
                except (OSError, ValueError):
                    pid = 0
                if pid and _alive(pid) and pid != os.getpid():
                    raise LockError(f"{self.path.parent} is in use by another motiongen run (pid {pid}); wait for it or use another --out") from None
                try:
                    self.path.unlink()  # stale: its process is gone
                except FileNotFoundError:
                    pass
                continue
            with os.fdopen(fd, "w") as f:
                f.write(str(os.getpid()))
            self.held = True
            return self
        raise LockError(f"could not take the lock {self.path}")

    def __exit__(self, *exc):
        if self.held:
            try:
                self.path.unlink()
            except FileNotFoundError:
                pass
            self.held = False


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True
