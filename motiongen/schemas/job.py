"""Job files and manifests: pydantic models (``extra="forbid"``), the source of their JSON Schemas.

The models check each field's type and its own values (a kind's name, a name template); what depends on
several fields, on the model or on the data (lengths, loops, kinds with too little data, rigs) is checked
once, when the group's :class:`~motiongen.clips.request.ClipRequest` is built.

The generated schemas are checked in as ``motiongen/schemas/job.schema.json`` and
``manifest.schema.json``; ``motiongen schema job`` prints them and a test fails when they drift
(regenerate with ``python -m motiongen.schemas``).
"""

from __future__ import annotations

import string
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from motiongen.mocap.kinds import KINDS
from motiongen.registry import CHOICE_EXTENSIONS, DEFAULT_MODEL, MODELS

JOB_VERSION = 1
MANIFEST_VERSION = 1
# Format choices (registry names and aliases) and the extension each writes: from the one registry.
FORMATS = tuple(CHOICE_EXTENSIONS)
FORMAT_EXTENSIONS = dict(CHOICE_EXTENSIONS)
HOOK_STAGES = ("after_sample", "after_ik", "before_export", "on_document", "after_export")
NAME_FIELDS = {"model", "seed", "index", "group", "format"}
MAX_COUNT = 1_000_000
from motiongen.core.length import MAX_CLIP_SECONDS as MAX_SECONDS  # noqa: E402 - the one limit
MAX_TEXT = 512


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class HookSpec(_Strict):
    """A hook: ``module:function`` (or a ``motiongen.hooks`` entry-point name) with keyword arguments.

    Hooks run the code they name, with your permissions: only use job files you trust.
    """

    hook: str = Field(min_length=1, max_length=MAX_TEXT, description="'package.module:function' or an entry-point name in the 'motiongen.hooks' group")
    kwargs: dict[str, Any] = Field(default_factory=dict, description="keyword arguments passed to the hook")
    timeout_s: float | None = Field(default=None, gt=0, le=3600, description="fail the hook if it runs longer than this")


class Hooks(_Strict):
    after_sample: list[HookSpec] = Field(default_factory=list, description="f(batch: PositionBatch, **kwargs) -> PositionBatch")
    after_ik: list[HookSpec] = Field(default_factory=list, description="f(motion: Motion, **kwargs) -> Motion, per clip")
    before_export: list[HookSpec] = Field(default_factory=list, description="f(motion: Motion, **kwargs) -> Motion, per clip")
    on_document: list[HookSpec] = Field(default_factory=list, description="f(document, **kwargs) -> document (Usd.Stage, pygltflib.GLTF2 or BVH text)")
    after_export: list[HookSpec] = Field(default_factory=list, description="f(asset: dict, **kwargs) -> dict, the manifest record")


class IKOptions(_Strict):
    refine: bool = Field(default=False, description="run the optimisation stage after the closed form")
    clean_feet: bool = Field(default=True, description="detect foot contacts and pin the feet while in contact")


def _check_template(template: str) -> str:
    try:
        fields = [f for _, f, _, _ in string.Formatter().parse(template) if f is not None]
    except ValueError as e:
        raise ValueError(f"not a valid name template: {e}") from None
    for f in fields:
        base = f.split(".")[0].split("[")[0]
        if base not in NAME_FIELDS:
            raise ValueError(f"unknown field {{{f}}} in the name template; use {sorted(NAME_FIELDS)}")
    if "\x00" in template:
        raise ValueError("name template must not contain NUL")
    return template


class AssetGroup(_Strict):
    """``count`` clips from one model, each written in every format of ``formats``."""

    group: str = Field(default="clips", min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_.-]+$", description="group label, usable in names as {group}")
    model: str = Field(default="default", min_length=1, max_length=MAX_TEXT,
                       description=f"{', '.join(repr(m) for m in MODELS)}, 'default' ({DEFAULT_MODEL}) or a checkpoint path")
    kind: list[str] | None = Field(default=None, description="kinds of motion to make (generators steered by kind): one or "
                                   f"several of {', '.join(KINDS)} (`motiongen kinds`); a single string is one kind")
    sequence: str | None = Field(default=None, max_length=MAX_TEXT, description="one clip of segments of kinds, "
                                 "'KIND:SECONDS' comma-separated, e.g. 'walk:4, run:6, slow walk:2'; the clip lasts their total")
    prompt: str | None = Field(default=None, max_length=MAX_TEXT, description="what to make, in words: 'a character "
                               "climbs stairs, then waves for 3 s', read against the takes the model's bank holds (their "
                               "descriptions and tags; not a language model); each part is made only from the takes it "
                               "matched; parts last 4 s unless they say 'for N seconds', or share 'seconds'; a motion the "
                               "data lacks is refused, naming the nearest it has")
    loop: bool = Field(default=False, description="seamless cyclic clips (the last frame leads into the first; the "
                       "root's travel per cycle is in the asset and the manifest)")
    in_place: bool = Field(default=False, description="with loop: remove the root's horizontal travel (a treadmill cycle)")
    rig: str | None = Field(default=None, max_length=MAX_TEXT, description="a character to put the motion on: a skinned "
                            "glTF/glb, a UsdSkel USD file or a BVH (relative to the job file); the assets get exactly its "
                            "skeleton, and in its own format its mesh and materials")
    rig_map: str | None = Field(default=None, max_length=MAX_TEXT, description="map file for a rig whose joint names are not "
                                "recognised (schema: motiongen schema rig-map)")
    path: str | dict | None = Field(default=None, description="a root path the clips follow: a JSON file {\"points\": [[x, z], "
                                    "...], \"speed\": m/s (optional)} in metres on the floor (+Y up), or 'stage.usda:/Prim/Path' "
                                    "(a BasisCurves prim, or any prim with points, in the stage's units and up axis), relative to "
                                    "the job file; or the file's mapping inline. Without seconds the clip lasts what the kind's "
                                    "natural pace needs, then stops; with seconds it paces itself to arrive then")
    project: bool = Field(default=True, description="generators that are not example-based: re-make each clip from real motion patches (manifold projection onto the example-based bank); example-based clips are made that way already")
    count: int = Field(default=8, ge=1, le=MAX_COUNT, description="number of clips")
    seconds: float | None = Field(default=None, description="clip length in seconds, more than 0 and at most "
                                  f"{MAX_SECONDS:g} (default 4, or a sequence's total; a prompt's parts share it)")
    seed: int = Field(default=0, ge=0, lt=2**63, description="seed of clip 0; clip i uses seed + i unless 'seeds' is given")
    seeds: list[int] | None = Field(default=None, description="explicit seed per clip (length = count)")
    formats: list[Literal[FORMATS]] = Field(default_factory=lambda: ["usd"], min_length=1)  # type: ignore[valid-type]
    name: str = Field(default="{model}_{seed}_{index:04d}", min_length=1, max_length=MAX_TEXT, description="file name template without extension; fields: model, seed, index, group, format; may contain '/' for subfolders inside the output folder")
    fps: float = Field(default=30.0, gt=0, le=240, description="frame rate of the written assets")
    mesh: bool = Field(default=True, description="include the skinned body mesh")
    ik: IKOptions = Field(default_factory=IKOptions)

    @field_validator("name")
    @classmethod
    def _name(cls, v: str) -> str:
        return _check_template(v)

    @field_validator("kind", mode="before")
    @classmethod
    def _kind(cls, v):
        from motiongen.mocap.kinds import check_kinds

        if v is None:
            return None
        kinds = check_kinds(v)  # ValueError names the known kinds
        return list(kinds) or None

    @field_validator("seeds")
    @classmethod
    def _seeds(cls, v):
        if v is not None and any(s < 0 or s >= 2**63 for s in v):
            raise ValueError("seeds must be in [0, 2**63)")
        return v

    def clip_seeds(self) -> list[int]:
        return list(self.seeds) if self.seeds is not None else [self.seed + i for i in range(self.count)]


class Job(_Strict):
    """A batch of assets: ``motiongen run job.yaml``."""

    version: Literal[1] = Field(default=1, description="job file format version")
    output: str = Field(default="motiongen-out", min_length=1, max_length=MAX_TEXT, description="output folder (relative paths are relative to the job file)")
    assets: list[AssetGroup] = Field(min_length=1, description="asset groups")
    hooks: Hooks = Field(default_factory=Hooks)
    on_error: Literal["abort", "warn"] = Field(default="abort", description="what a failing hook does: abort the run, or warn and skip the asset")
    chunk_size: int = Field(default=16, ge=1, le=4096, description="clips sampled, solved and written together (bounds memory; part of the determinism contract)")

    @model_validator(mode="after")
    def _unique_groups(self):
        names = [g.group for g in self.assets]
        dupes = sorted({n for n in names if names.count(n) > 1})
        if dupes:
            raise ValueError(f"group names must be unique; repeated: {dupes}")
        return self


class IKResiduals(_Strict):
    max_position_error_m: float
    mean_position_error_m: float
    max_bone_length_error_m: float
    foot_skating_before: float | None = None
    foot_skating_after: float | None = None


class AssetRecord(_Strict):
    path: str = Field(description="relative to the output folder, '/'-separated")
    format: str
    group: str
    index: int
    seed: int
    model: str
    checkpoint_sha256: str
    frames: int
    fps: float
    ik: IKResiduals
    sha256: str
    bytes: int
    recipe_sha256: str | None = Field(default=None, description="SHA-256 of everything that determines the file's bytes "
                                      "(model and checkpoint, projection, seed, length, fps, format, mesh, IK options, hooks, "
                                      "motiongen version): a rerun keeps the asset only if it matches")
    extra: dict[str, Any] = Field(default_factory=dict, description="where the clip came from (kind, prompt and "
                                  "prompt_plan: how the prompt was read and the takes of each part, segments, loop, sources, "
                                  "rig) and what after_export hooks added")
    recipe: dict[str, Any] | None = Field(default=None, description="what recipe_sha256 hashes, but the seed and format: a "
                                          "rerun with other options names the fields that changed")
    after_export_sha256: str | None = Field(default=None, description="SHA-256 of the after_export hooks that made this record "
                                            "(they change records, not files: a rerun with others rewrites the record only)")
    base_extra: dict[str, Any] | None = Field(default=None, description="extra before the after_export hooks (present when "
                                              "there are any), so they can be run again on it")


class Manifest(_Strict):
    version: Literal[1] = 1
    motiongen_version: str
    job_sha256: str
    shard: str | None = Field(default=None, description="'I/N' when this manifest covers one shard")
    assets: list[AssetRecord]
