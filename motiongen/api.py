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


def generate(model: str = "default", *, count: int = 8, seconds: float = 4.0, seed: int = 0, clean_feet: bool = True,
             refine: bool = False, project: bool = True, kind=None, sequence=None, prompt: str | None = None,
             loop: bool = False, in_place: bool = False, rig=None, rig_map=None, chunk_size: int = 16) -> list:
    """Sample ``count`` clips and solve IK -> Motions on the 23-joint export skeleton (30 fps).

    ``model``: "genmm" (the default), "wgan-gp", "vrnn" or a checkpoint path; ``project`` re-makes a
    seed model's clips from real motion patches (ignored for genmm, whose clips are made that way);
    ``kind``: a kind of motion or a list of them (genmm; ``motiongen.mocap.kinds``); ``sequence``: segments
    of kinds in one clip ("walk:4,run:6" or a list of ``Segment``; ``seconds`` then comes from it);
    ``prompt``: a text turned into a sequence by keyword matching ("a person walks, then runs");
    ``loop``: seamless cyclic clips (``meta["loop"]`` holds the root travel per cycle), ``in_place``
    without the travel. Every Motion from a sequence has ``meta["segments"]`` (named time ranges).
    ``rig``: a character file (skinned glTF/glb, UsdSkel USD, BVH) or a loaded ``Rig``: the clips come back
    as :class:`~motiongen.retarget.RigAnimation` on it (``rig_map``: a map file for names it cannot read);
    ``motiongen.export`` writes them into the rig's own file.

    Clip i uses seed ``seed + i`` and equals the clip ``motiongen export`` writes for the same model,
    seed and chunk size. IK residuals are in each Motion's ``meta["ik"]``.
    """
    from motiongen.errors import ValidationError
    from motiongen.ik import IKConfig
    from motiongen.pipeline.run import generator_for, model_label, sample_clips, solve_clip

    from motiongen.mocap.kinds import parse_prompt, parse_sequence

    if count < 1:
        raise ValidationError(f"count must be at least 1, got {count}")
    if prompt is not None and sequence is not None:
        raise ValidationError("give a sequence or a prompt, not both")
    try:
        segments = parse_prompt(prompt) if prompt is not None else (parse_sequence(sequence) if isinstance(sequence, str) else sequence)
    except ValueError as e:
        raise ValidationError(str(e)) from None
    if in_place and not loop:
        raise ValidationError("in_place applies to loops: pass loop=True too")
    if segments is not None:
        seconds = float(sum(s.seconds for s in segments))
    target = None
    if rig is not None:
        from motiongen.retarget import Rig, load_rig, map_joints

        r = rig if isinstance(rig, Rig) else load_rig(rig)
        target = (r, map_joints(r, rig_map))
    gen = generator_for(model)
    label = model_label(model)
    cfg = IKConfig(refine=refine, clean_feet=clean_feet)
    motions = []
    for start in range(0, count, chunk_size):
        seeds = [seed + i for i in range(start, min(start + chunk_size, count))]
        batch = sample_clips(gen, seeds, seconds, project=project, kinds=kind, sequence=segments, loop=loop)
        for k in range(len(seeds)):
            motion, residuals = solve_clip(batch, k, start + k, label, cfg, in_place=in_place)
            meta = dict(motion.meta)
            meta["ik"] = residuals.model_dump()
            motion = motion.replace(meta=meta)
            if target is not None:
                from motiongen.retarget import retarget

                from motiongen.pipeline.run import loop_travel
                from motiongen.retarget.solve import retarget_loop

                c = None if batch.contacts is None else batch.contacts[k]
                anim = (retarget_loop(motion, *target, loop_travel(meta["loop"]), contacts=c) if isinstance(meta.get("loop"), dict)
                        else retarget(motion, *target, contacts=c))
                anim.meta = {**anim.meta, **meta}
                motions.append(anim)
            else:
                motions.append(motion)
    return motions


def export(motions: Motion | list[Motion], path: str | Path, format: str | None = None, *, mesh: Any = "default",
           overwrite: bool = False, metadata: dict | None = None) -> list[Path]:
    """Write one Motion to ``path``, or several into the folder ``path`` (``<name>.<ext>`` each).

    ``format`` defaults to the extension of ``path`` (one motion) or ``usda`` (several).
    """
    from motiongen.exporters import export as export_motion
    from motiongen.schemas.job import FORMAT_EXTENSIONS

    from motiongen.retarget import RigAnimation, write_rig_animation

    path = Path(path)
    if isinstance(motions, RigAnimation):   # the rig's own file (or its skeleton in another format)
        return [write_rig_animation(motions, path, metadata=metadata, overwrite=overwrite)]
    if isinstance(motions, Motion):
        export_motion(motions, path, format=format, mesh=mesh, overwrite=overwrite, metadata=metadata or {})
        return [path]
    fmt = format or "usda"
    ext = FORMAT_EXTENSIONS.get(fmt, "." + fmt)
    path.mkdir(parents=True, exist_ok=True)
    written = []
    for m in motions:
        p = path / f"{m.name}{ext}"
        export_motion(m, p, format=fmt, mesh=mesh, overwrite=overwrite, metadata=metadata or {})
        written.append(p)
    return written


def run(job, *, out: str | Path | None = None, shard: str | None = None, workers: int = 1, executor: str = "local",
        progress: bool = False, redo=None, gallery: bool = False):
    """Run a job (path to YAML/JSON, a dict, or a ``Job``) -> RunSummary.

    ``redo``: the gallery's review.json (a path or a ``Review``): its rejected clips are remade with new
    seeds. ``gallery``: also write the review page, ``<output>/index.html`` (``motiongen.gallery``)."""
    from motiongen.pipeline.run import load_job, parse_shard, run_job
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
