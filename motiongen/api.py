"""The Python API for pipeline scripts: ``generate``, ``export`` and ``run``.

    import motiongen
    motions = motiongen.generate(count=4, seconds=4, seed=0)            # list[Motion], 23 joints
    motiongen.export(motions[0], "walk.glb")                            # format from the extension
    summary = motiongen.run("job.yaml")                                  # or a dict / Job
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from motiongen.core.motion import Motion


def generate(model: str = "default", *, count: int = 8, seconds: float | None = None, seed: int = 0, clean_feet: bool = True,
             refine: bool = False, project: bool = True, kind=None, sequence=None, prompt: str | None = None,
             loop: bool = False, in_place: bool = False, rig=None, rig_map=None, path=None, chunk_size: int = 16) -> list:
    """Sample ``count`` clips and solve IK -> Motions on the 23-joint export skeleton (30 fps).

    ``model``: a registered generator (``motiongen.registry.MODELS``; "default" is the shipped default) or a
    checkpoint path; ``project`` re-makes a seed model's clips from real motion patches (ignored for
    example-based generators, whose clips are made that way); ``seconds``: the clip length (default 4 s,
    or a sequence's total; a prompt's parts share it);
    ``kind``: a kind of motion or a list of them (``motiongen.mocap.kinds``); ``sequence``: segments
    of kinds in one clip ("walk:4,run:6" or a list of ``Segment``; ``seconds`` then comes from it);
    ``prompt``: what to make, in words ("a character climbs stairs, then waves for 3 s"), read against
    the takes of the model's bank (:mod:`motiongen.text`); each part is made from the takes it matched,
    and every Motion has ``meta["prompt_plan"]`` (how it was read, the takes, why); a motion the data
    lacks raises ValidationError naming every unmatched word and the nearest motions;
    ``loop``: seamless cyclic clips (``meta["loop"]`` holds the root travel per cycle), ``in_place``
    without the travel. Every Motion from a sequence or prompt has ``meta["segments"]`` (named time ranges).
    ``rig``: a character file (skinned glTF/glb, UsdSkel USD, BVH) or a loaded ``Rig``: the clips come back
    as :class:`~motiongen.retarget.RigAnimation` on it (``rig_map``: a map file for names it cannot read);
    ``motiongen.export`` writes them into the rig's own file.
    ``path``: a root path every clip follows: a JSON file (``{"points": [[x, z], ...], "speed": m/s}``,
    metres on the floor), ``"stage.usda:/Prim/Path"`` (a curve in a USD stage) or that mapping as a dict;
    without ``seconds`` a clip lasts what its kind's natural pace needs, with it the pace that arrives
    then; each Motion's ``meta["path"]`` holds the path and how the clip followed it.

    Clip i uses seed ``seed + i`` and equals the clip ``motiongen export`` writes for the same model,
    seed and options. IK residuals are in each Motion's ``meta["ik"]``. The options are checked once,
    as a job's are (:mod:`motiongen.clips.request`); a bad one raises ValidationError naming it.
    """
    from motiongen.clips import make_clips
    from motiongen.errors import ValidationError

    if not isinstance(chunk_size, int) or isinstance(chunk_size, bool) or chunk_size < 1:
        raise ValidationError(f"chunk_size must be a positive integer, got {chunk_size!r}")
    request = _request(model=model, count=count, seconds=seconds, seed=seed, clean_feet=clean_feet, refine=refine,
                       project=project, kind=kind, sequence=sequence, prompt=prompt, loop=loop, in_place=in_place, rig=rig,
                       rig_map=rig_map, path=path)
    out = []
    for start in range(0, count, chunk_size):
        indices = list(range(start, min(start + chunk_size, count)))
        for clip in make_clips(request, [seed + i for i in indices], indices):
            meta = {**clip.motion.meta, "ik": clip.residuals.model_dump(),
                    **({"path": clip.metadata["path"]} if "path" in clip.metadata else {})}
            if clip.anim is not None:
                clip.anim.meta = {**clip.anim.meta, **meta}
                out.append(clip.anim)
            else:
                out.append(clip.motion.replace(meta=meta))
    return out


def _request(*, rig, rig_map, sequence, kind, path=None, **options):
    """The :class:`~motiongen.clips.ClipRequest` of :func:`generate`'s options (ValidationError naming the option)."""
    import dataclasses

    from pydantic import ValidationError as PydanticValidationError

    from motiongen.clips import RequestError, build_request, rig_target
    from motiongen.errors import ValidationError
    from motiongen.retarget import Rig
    from motiongen.schemas.files import format_validation_error
    from motiongen.schemas.job import AssetGroup

    if sequence is not None and not isinstance(sequence, str):
        from motiongen.mocap.kinds import sequence_text

        sequence = sequence_text(sequence)
    loaded = isinstance(rig, Rig)
    try:
        if path is not None and not isinstance(path, dict):
            from motiongen.clips.paths import resolve_reference

            path = resolve_reference(str(path), ".")
        group = AssetGroup(kind=[kind] if isinstance(kind, str) else kind, sequence=sequence, path=path,
                           rig=None if (rig is None or loaded) else str(rig), rig_map=None if (rig_map is None or loaded) else str(rig_map),
                           ik={"refine": options.pop("refine"), "clean_feet": options.pop("clean_feet")}, **options)
        request = build_request(group)
        if loaded:
            request = dataclasses.replace(request, rig=rig_target(rig, rig_map))
    except PydanticValidationError as e:
        raise ValidationError("invalid options:\n" + format_validation_error(e)) from None
    except RequestError as e:
        raise ValidationError(f"{e.field}: {e.reason}") from None
    return request


def export(motions: Motion | list[Motion], path: str | Path, format: str | None = None, *, mesh: Any = "default",
           overwrite: bool = False, metadata: dict | None = None) -> list[Path]:
    """Write one Motion (or RigAnimation: into the rig's own file) to ``path``, or several into the folder
    ``path`` (``<name>.<ext>`` each).

    ``format`` defaults to the extension of ``path`` (one motion) or ``usda`` (several).
    """
    from motiongen.exporters import export as export_one
    from motiongen.retarget import RigAnimation
    from motiongen.schemas.job import FORMAT_EXTENSIONS

    path = Path(path)
    if isinstance(motions, (Motion, RigAnimation)):
        export_one(motions, path, format=format, mesh=mesh, overwrite=overwrite, metadata=metadata or {})
        return [path]
    fmt = format or "usda"
    ext = FORMAT_EXTENSIONS.get(fmt, "." + fmt)
    path.mkdir(parents=True, exist_ok=True)
    written = []
    for m in motions:
        p = path / f"{m.name}{ext}"
        export_one(m, p, format=fmt, mesh=mesh, overwrite=overwrite, metadata=metadata or {})
        written.append(p)
    return written


def run(job, *, out: str | Path | None = None, shard: str | None = None, workers: int = 1, executor: str = "local",
        progress: bool = False, redo=None, gallery: bool = False):
    """Run a job (path to YAML/JSON, a dict, or a ``Job``) -> RunSummary.

    ``redo``: the gallery's review.json (a path or a ``Review``): its rejected clips are remade with new
    seeds. ``gallery``: also write the review page, ``<output>/index.html`` (``motiongen.gallery``)."""
    from motiongen.pipeline.plan import parse_shard
    from motiongen.pipeline.run import load_job, run_job
    from motiongen.schemas.job import Job

    base = "."
    if isinstance(job, (str, Path)):
        base = Path(job).parent
        job = load_job(job)
    elif isinstance(job, dict):
        job = Job.model_validate(job)
    summary = run_job(job, base_dir=base, out=out, shard=parse_shard(shard), workers=workers, executor=executor,
                      progress=progress, redo=redo)
    if gallery:
        from motiongen.gallery import write_gallery

        summary.gallery = write_gallery(summary.out_dir).page
    return summary
