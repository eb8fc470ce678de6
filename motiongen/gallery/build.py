"""Write the review gallery of an output folder: ``OUT_DIR/index.html`` and ``OUT_DIR/gallery/``.

Layout (everything the page loads is inside the folder, so it opens from ``file://`` offline)::

    OUT_DIR/index.html              the page (a fixed shell; no asset text in it)
    OUT_DIR/gallery/three.bundle.js three.js 0.182.0 + GLTFLoader as one classic script (npm run build:gallery)
    OUT_DIR/gallery/gallery.js      the viewer; gallery.css; three-LICENSE.txt
    OUT_DIR/gallery/data.js         the tiles: the manifest's records, grouped by clip (JSON in a script)
    OUT_DIR/gallery/assets/K.js     one script per clip, loaded when its tile scrolls into view

A page opened from ``file://`` may not ``fetch`` files beside it, but it may load ``<script>`` files, so
each clip's playable data travels in a script that calls ``MotiongenGallery.receive(key, payload)``:

- a glb clip: the **exported file's own bytes** (base64), parsed by three.js's GLTFLoader in the page;
- a .gltf clip: the file's JSON text (its buffer is embedded as a data URI);
- a USD or BVH clip without a glb of the same clip: the joint world positions read back from the file
  through its own API (:func:`motiongen.exporters.readback.read_asset`), (T, J, 3) float32 meters,
  drawn as a skeleton of the file's hierarchy.

Payload scripts are named by the SHA-256 of the asset they carry, so rewriting the gallery after a
rerun writes only the clips that changed. All text (names, hook metadata) goes into JSON strings that
the page shows with ``textContent``, never as markup.
"""

from __future__ import annotations

import base64
import hashlib
import json
import time
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path, PurePosixPath

import numpy as np

from motiongen._version import __version__
from motiongen.errors import ValidationError
from motiongen.fileio import atomic_output, atomic_write_bytes, atomic_write_text, sha256_file

PAGE_NAME = "index.html"
GALLERY_FOLDER = "gallery"
ASSETS_FOLDER = "assets"
# Bumped when the payload layout changes, so old payload scripts are not reused.
PAYLOAD_VERSION = 1
# Which file of a clip the page plays: the glb itself where there is one.
PLAY_ORDER = ("glb", "gltf", "usdz", "usdc", "usd", "usda", "bvh")
STATIC_FILES = ("three.bundle.js", "three-LICENSE.txt", "gallery.js", "gallery.css")
# extra fields that are shown elsewhere on the tile, or too big to list
_EXTRA_SHOWN = {"kind", "sources", "segments", "loop_root_travel_m", "rig", "rig_mapping", "projected_by", "path"}
_EXTRA_TEXT_LIMIT = 400


@dataclass
class GalleryResult:
    """What :func:`write_gallery` wrote: the page, the number of tiles, payload scripts written / kept."""

    page: Path
    tiles: int
    payloads_written: int
    payloads_kept: int
    seconds: float
    problems: list[str] = field(default_factory=list)

    def summary(self) -> str:
        text = (f"gallery: {self.page} ({self.tiles} clips; {self.payloads_written} clip scripts written, "
                f"{self.payloads_kept} unchanged; {self.seconds:.1f} s)")
        for p in self.problems:
            text += f"\nwarning: {p}"
        return text


def write_gallery(out_dir: str | Path, *, title: str | None = None, progress: bool = False) -> GalleryResult:
    """Write ``out_dir/index.html`` and ``out_dir/gallery/`` for every clip of the folder's manifests.

    ``out_dir``: an output folder of ``motiongen export`` / ``motiongen run`` (its ``manifest.json`` or
    shard manifests). A clip written in several formats is one tile that plays its glb (or its first
    format in :data:`PLAY_ORDER`). A file that is gone or no longer has its record's size is left out and
    named in ``problems``, and so is one whose SHA-256 differs when its clip script is written (kept
    scripts are not rehashed: docs/gallery.md). Raises ValidationError when the folder has no manifest with assets.
    """
    from motiongen.pipeline.manifest import MANIFEST_NAME, load_records

    t0 = time.perf_counter()
    out_dir = Path(out_dir)
    if not out_dir.is_dir():
        raise ValidationError(f"{out_dir}: no such folder (give the output folder of motiongen export or motiongen run)")
    records = load_records(out_dir)
    if not records:
        raise ValidationError(f"{out_dir}: no {MANIFEST_NAME} (or shard manifests) with assets in it; "
                              "run motiongen export or motiongen run into this folder first")
    job_sha = _job_sha256(out_dir)
    # A clip's files share their path up to the extension (formats differ only there); group, index
    # and seed alone do not tell clips apart: two runs into one folder can both have clip 0, seed 0.
    clips: dict[tuple[str, int, int, str], list] = {}
    for r in records.values():   # manifest order: group order, then index, then format
        clips.setdefault((r.group, r.index, r.seed, str(PurePosixPath(r.path).with_suffix(""))), []).append(r)

    gallery_dir = out_dir / GALLERY_FOLDER
    assets_dir = gallery_dir / ASSETS_FOLDER
    assets_dir.mkdir(parents=True, exist_ok=True)
    tiles, problems = [], []
    written = kept = 0
    wanted: set[str] = set()
    items = list(clips.items())
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(items), unit="clip", desc="gallery", leave=True)
    for tile_id, (_, recs) in enumerate(items):
        recs = sorted(recs, key=lambda r: (PLAY_ORDER.index(r.format) if r.format in PLAY_ORDER else 99, r.path))
        source = None
        for r in recs:
            p = out_dir / r.path
            if p.is_file() and p.stat().st_size == r.bytes:
                source = r
                break
        tile = _tile(tile_id, recs, source)
        if source is None:
            problems.append(f"{recs[0].path}: no file of this clip is in the folder; its tile has nothing to play")
            tile["error"] = "no file of this clip is in the folder"
        else:
            key = _payload_key(source)
            target = assets_dir / f"{key}.js"
            tile["payload"] = f"{ASSETS_FOLDER}/{key}.js"
            tile["key"] = key
            wanted.add(target.name)
            if target.is_file() and target.stat().st_size > 0:
                kept += 1
            else:
                try:
                    payload = _payload(out_dir / source.path, source)
                except (OSError, ValueError) as e:
                    problems.append(f"{source.path}: {e}")
                    tile.pop("payload")
                    tile["error"] = str(e)
                else:
                    _write_cache(target, f"MotiongenGallery.receive({json.dumps(key)}, {_js_json(payload)});\n")
                    written += 1
        tiles.append(tile)
        if bar is not None:
            bar.update(1)
    if bar is not None:
        bar.close()
    for stale in assets_dir.glob("*.js"):
        if stale.name not in wanted:
            stale.unlink()   # a clip that left the manifest
    data = {"format": "motiongen-gallery", "version": 1, "motiongen_version": __version__,
            "title": title or f"{out_dir.resolve().name}: {len(tiles)} clips", "job_sha256": job_sha, "tiles": tiles}
    # JSON.parse of a string literal: browsers parse JSON several times faster than an object literal
    atomic_write_text(gallery_dir / "data.js", f"MotiongenGallery.load(JSON.parse({_js_json(_js_json(data))}));\n")
    static = resources.files("motiongen.gallery").joinpath("static")
    for name in STATIC_FILES:
        blob = static.joinpath(name).read_bytes()
        target = gallery_dir / name
        if not (target.is_file() and target.read_bytes() == blob):
            atomic_write_bytes(target, blob)
    page = out_dir / PAGE_NAME
    atomic_write_bytes(page, static.joinpath("index.html").read_bytes())
    return GalleryResult(page, len(tiles), written, kept, time.perf_counter() - t0, problems)


def read_data(out_dir: str | Path) -> dict:
    """The gallery data of a folder (what ``gallery/data.js`` hands the page), for tools and tests."""
    text = (Path(out_dir) / GALLERY_FOLDER / "data.js").read_text()
    prefix, suffix = "MotiongenGallery.load(JSON.parse(", "));\n"
    if not (text.startswith(prefix) and text.endswith(suffix)):
        raise ValidationError(f"{out_dir}/{GALLERY_FOLDER}/data.js: not a gallery data script")
    return json.loads(json.loads(text[len(prefix):-len(suffix)]))


def _job_sha256(out_dir: Path) -> str | None:
    """The job_sha256 of the folder's manifest.json; None without one (or with one that does not validate)."""
    from motiongen.pipeline.manifest import MANIFEST_NAME
    from motiongen.schemas.job import Manifest

    try:
        return Manifest.model_validate_json((out_dir / MANIFEST_NAME).read_text()).job_sha256
    except (OSError, ValueError):   # pydantic's ValidationError is a ValueError
        return None


def _path_tile(record) -> dict | None:
    """What the page draws of a path clip's path (the manifest's ``extra["path"]``): the rounded curve the clip
    followed as floor points [x, z] every 5 cm or so, its source, and how the clip followed it; None without one."""
    from motiongen.core.path import RootPath

    if not isinstance(record, dict) or not record.get("points"):
        return None
    try:
        curve = RootPath(record["points"]).curve()
    except (TypeError, ValueError):
        return None
    keep = np.unique(np.r_[np.arange(0, len(curve.s), 3), len(curve.s) - 1])
    return {"source": str(record.get("source", "")), "length_m": round(curve.length, 3),
            "curve": [[round(float(x), 3), round(float(z), 3)] for x, z in curve.samples[keep]],
            "figures": dict(record.get("figures") or {})}


def _tile(tile_id: int, recs: list, source) -> dict:
    """The tile of one clip: what the page shows and filters on (all values JSON, shown as text)."""
    from motiongen.mocap.kinds import kinds_of

    first = source or recs[0]
    extra = dict(first.extra)
    sources = extra.get("sources") or []
    if extra.get("kind"):
        kinds, requested = list(extra["kind"]), True
    elif extra.get("segments"):
        kinds, requested = [], True
        for seg in extra["segments"].values():
            for k in str(seg.get("kind", "")).split("+"):
                if k and k not in kinds:
                    kinds.append(k)
    else:
        # an 'any' clip: the kinds of the take it draws on most
        kinds = sorted(kinds_of(sources[0]["tags"])) if sources and sources[0].get("tags") else []
        requested = False
    segments = [{"name": name, "kind": seg.get("kind"), "start_s": seg.get("start_s"), "end_s": seg.get("end_s")}
                for name, seg in (extra.get("segments") or {}).items()]
    others = []
    for key, value in extra.items():
        if key in _EXTRA_SHOWN:
            continue
        text = value if isinstance(value, str) else json.dumps(value, sort_keys=True)
        others.append([str(key)[:80], text[:_EXTRA_TEXT_LIMIT]])
    ik = first.ik
    return {
        "id": tile_id, "name": str(PurePosixPath(first.path).with_suffix("")), "group": first.group, "index": first.index, "seed": first.seed,
        "model": first.model, "kinds": kinds, "kind_requested": requested,
        "seconds": round(first.frames / first.fps, 4), "frames": first.frames, "fps": first.fps,
        "play_format": None if source is None else source.format,
        "files": [{"format": r.format, "path": r.path, "bytes": r.bytes} for r in recs],
        "ik_max_mm": round(ik.max_position_error_m * 1000, 2), "ik_mean_mm": round(ik.mean_position_error_m * 1000, 3),
        "skating": None if ik.foot_skating_after is None else round(ik.foot_skating_after, 4),
        "skating_before": None if ik.foot_skating_before is None else round(ik.foot_skating_before, 4),
        "loop": "loop_root_travel_m" in extra, "segments": segments, "rig": extra.get("rig"), "path": _path_tile(extra.get("path")),
        "sources": [{"trial": s.get("trial"), "tags": s.get("tags"), "share": s.get("share")} for s in sources[:4]],
        "extra": others,
    }


def _write_cache(path: Path, text: str) -> None:
    """Write a payload script: temp file, then rename (no half-written script ever has the name), but
    without fsync — payloads are a cache named by their content; one lost to a power cut is empty and
    gets remade by the next write (fsync per file was most of the time for 2,000 clips)."""
    with atomic_output(path) as tmp:
        tmp.write_text(text, encoding="ascii")


def _payload_key(record) -> str:
    return hashlib.sha256(f"{PAYLOAD_VERSION}:{record.format}:{record.sha256}".encode()).hexdigest()[:32]


def _payload(path: Path, record) -> dict:
    """The playable data of one asset file (module docstring); checks the file against its record."""
    # glb and gltf carry the file's own bytes; the other formats are read back through their API below
    blob = path.read_bytes() if record.format in ("glb", "gltf") else None
    digest = hashlib.sha256(blob).hexdigest() if blob is not None else sha256_file(path)
    if digest != record.sha256:
        raise ValueError("the file differs from its manifest record (changed after it was written); rerun the job to remake it")
    if record.format == "glb":
        return {"type": "glb", "data": base64.b64encode(blob).decode("ascii")}
    if record.format == "gltf":
        return {"type": "gltf", "data": blob.decode("utf-8")}
    from motiongen.exporters.readback import read_asset

    back = read_asset(path)
    positions = np.ascontiguousarray(back.positions, dtype="<f4")
    parents = back.parents if back.parents is not None else np.full(len(back.names), -1)
    return {"type": "positions", "fps": float(back.fps), "frames": int(positions.shape[0]), "joints": int(positions.shape[1]),
            "names": list(back.names), "parents": [int(p) for p in parents],
            "data": base64.b64encode(positions.tobytes()).decode("ascii")}


def _js_json(value) -> str:
    """JSON for a script file: ASCII only, and no '<' (so no '</script>' even if the text were inlined)."""
    return json.dumps(value, ensure_ascii=True, separators=(",", ":")).replace("<", "\\u003c")
