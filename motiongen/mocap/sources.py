"""Finding and reading CMU trials in a folder or a zip archive (the shared zip, CMU's allasfamc.zip).

A *trial* is ``<subject>_<trial>`` (``02_03``). Each may exist as AMC (with its subject's ASF) and/or
BVH; ASF/AMC is preferred where both exist (it has the true thorax and wrist lengths).
"""

from __future__ import annotations

import csv

import zipfile
from dataclasses import dataclass
from pathlib import Path

from motiongen.core.motion import Motion
from motiongen.errors import MotionFormatError, ValidationError
from motiongen.mocap.asfamc import AsfSkeleton, read_amc, read_asf
from motiongen.mocap.bvh import read_bvh


@dataclass
class TrialIndexRow:
    trial_id: str
    fps: float | None = None
    description: str = ""
    tags: tuple[str, ...] = ()


@dataclass
class TrialFiles:
    trial_id: str
    subject: str
    amc: str | None = None
    asf: str | None = None
    bvh: str | None = None
    info: TrialIndexRow | None = None


class Source:
    """A folder or zip archive of mocap files; members are addressed by their relative path."""

    def __init__(self, path: str | Path):
        self.path = Path(path)
        if not self.path.exists():
            raise ValidationError(f"source {self.path} does not exist")
        self._zip = None
        if self.path.is_file():
            if not zipfile.is_zipfile(self.path):
                raise ValidationError(f"source {self.path} is neither a folder nor a zip archive")
            self._zip = zipfile.ZipFile(self.path)
            self.members = [n for n in self._zip.namelist() if not n.endswith("/")]
        else:
            self.members = [str(p.relative_to(self.path)).replace("\\", "/") for p in self.path.rglob("*") if p.is_file()]

    def read(self, member: str) -> bytes:
        if self._zip is not None:
            return self._zip.read(member)
        return (self.path / member).read_bytes()

    def label(self, member: str) -> str:
        return f"{self.path}!{member}" if self._zip is not None else str(self.path / member)

    def close(self):
        if self._zip is not None:
            self._zip.close()


def read_index(path: str | Path) -> dict[str, TrialIndexRow]:
    """Read a trial index (``subset.tsv`` or ``cmu_motion_index.tsv``): id -> fps, description, tags."""
    rows = {}
    with open(path, newline="", encoding="utf-8") as f:
        reader = csv.DictReader(f, delimiter="\t")
        if reader.fieldnames is None or "motion_id" not in reader.fieldnames:
            raise ValidationError(f"{path}: expected a tab-separated index with a 'motion_id' column")
        for r in reader:
            fps = r.get("fps") or None
            try:
                fps = float(fps) if fps else None
            except ValueError:
                raise ValidationError(f"{path}: trial {r['motion_id']}: fps {fps!r} is not a number") from None
            tags = tuple(t for t in (r.get("tags") or "").split(",") if t)
            rows[r["motion_id"]] = TrialIndexRow(r["motion_id"], fps, r.get("description", ""), tags)
    return rows


def find_trials(source: Source, index: dict[str, TrialIndexRow] | None = None) -> list[TrialFiles]:
    """All trials in a source, sorted by id, with their files."""
    trials: dict[str, TrialFiles] = {}
    asfs: dict[str, str] = {}
    for m in source.members:
        p = Path(m)
        suffix = p.suffix.lower()
        if suffix == ".asf":
            asfs[p.stem] = m
        elif suffix in (".amc", ".bvh"):
            tid = p.stem
            subject = tid.split("_")[0]
            t = trials.setdefault(tid, TrialFiles(tid, subject))
            setattr(t, suffix[1:], m)
    for t in trials.values():
        if t.amc is not None:
            t.asf = asfs.get(t.subject)
        if index is not None:
            t.info = index.get(t.trial_id)
    return [trials[k] for k in sorted(trials)]


def load_trial(source: Source, trial: TrialFiles, *, prefer: str = "amc", asf_cache: dict | None = None,
               repair_bvh: bool = True) -> Motion:
    """Read one trial (AMC preferred where both formats exist); fps from the index when known.

    ``repair_bvh`` restores the thorax length that the CMU BVH conversion drops
    (:func:`motiongen.mocap.canonical.repair_cmu_bvh_offsets`).
    """
    fps = trial.info.fps if trial.info is not None else None
    use_amc = trial.amc is not None and (prefer == "amc" or trial.bvh is None)
    if use_amc:
        if trial.asf is None:
            raise MotionFormatError(f"AMC without its ASF: no {trial.subject}.asf in the source", source.label(trial.amc))
        cache = {} if asf_cache is None else asf_cache
        if trial.asf not in cache:
            cache[trial.asf] = read_asf(source.label(trial.asf), data=source.read(trial.asf))
        asf: AsfSkeleton = cache[trial.asf]
        motion = read_amc(source.label(trial.amc), asf, fps=fps, data=source.read(trial.amc), name=trial.trial_id)
    else:
        motion = read_bvh(source.label(trial.bvh), fps=fps, data=source.read(trial.bvh), name=trial.trial_id)
        if repair_bvh:
            from motiongen.mocap.canonical import repair_cmu_bvh_offsets

            motion = repair_cmu_bvh_offsets(motion)
    meta = dict(motion.meta)
    meta["subject"] = trial.subject
    if trial.info is not None:
        meta["description"] = trial.info.description
        meta["tags"] = list(trial.info.tags)
    return motion.replace(meta=meta)
