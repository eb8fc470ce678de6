"""The clip engine: the one place that samples, projects, solves, loops, resamples and retargets.

    from motiongen.clips import build_request, make_clips
    clips = make_clips(request, seeds=[7, 8], indices=[0, 1])   # list[Clip]
    exporters.export(clips[0].asset, "walk.glb", metadata=clips[0].metadata)

Jobs (:mod:`motiongen.pipeline.work`), :func:`motiongen.generate`, ``motiongen sample``, ``ik`` and
the benchmarks call these functions; none of them repeats a step. The request (:mod:`.request`) was
validated when it was built, so nothing here checks a value again.

The stages of a clip, in order (``stages`` runs a job's hooks between them):

1. :func:`sample_batch` — the generator samples one clip per seed (:meth:`Generator.sample_frames`);
   a seed model's clips are projected onto real motion when the request says so;
2. ``stages.after_sample(batch)``;
3. :func:`solve_batch` per clip — IK on the export skeleton (a loop as a ring, :mod:`motiongen.ik.loop`;
   ``in_place`` then removes its travel), the clip's name and provenance in ``Motion.meta``;
   ``stages.after_ik`` and ``stages.before_export``; resampled to the request's fps;
4. onto the request's rig, if any: the plain clips of the batch together
   (:func:`~motiongen.retarget.solve.retarget_many`, bit-identical to one at a time), loops as rings.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Sequence

import numpy as np

from motiongen.clips.request import PROJECTOR_MODEL, ClipRequest, generator_for
from motiongen.core import rotations as R
from motiongen.core.motion import Motion, PositionBatch
from motiongen.errors import HookError

#: how loop assets are laid out (written into each loop asset's metadata)
LOOP_CONVENTION = ("frames 0..T-1 are one cycle; the last frame does not repeat the first: frame T would be frame 0 "
                   "with the root moved by root_travel_m. glTF adds a closing key at T/fps (the first pose, root moved), "
                   "so players that loop over the keys' time range loop seamlessly")


@dataclass
class Clip:
    """One made clip.

    ``motion``: on the export skeleton at the request's fps, after the per-clip hooks; ``anim``: the
    same on the request's rig (:class:`~motiongen.retarget.RigAnimation`) or None; ``asset`` is what
    is written (the rig animation when there is one). ``residuals``: the IK summary
    (:class:`~motiongen.schemas.job.IKResiduals`); ``result``: the solver's own
    :class:`~motiongen.ik.IKResult` (per-frame errors). ``contacts``: (T, 4) foot contacts of the
    motion's frames, or None. ``metadata``: what the writers store in the asset; ``provenance``: what
    the manifest records of where the clip came from (its ``extra``)."""

    index: int
    seed: int
    motion: Motion
    residuals: Any
    result: Any
    contacts: np.ndarray | None
    metadata: dict
    provenance: dict
    anim: Any = None

    @property
    def asset(self):
        return self.anim if self.anim is not None else self.motion


class ClipStages:
    """Where a job's hooks run between the engine's steps. Each method returns the value to go on with,
    or None to skip (the chunk for ``after_sample``, the clip for the others); by default every value
    passes through unchanged."""

    def after_sample(self, batch: PositionBatch):
        return batch

    def after_ik(self, motion: Motion, asset: str):
        return motion

    def before_export(self, motion: Motion, asset: str):
        return motion


def sample_batch(request: ClipRequest, seeds: Sequence[int]) -> PositionBatch:
    """One clip per seed from the request's generator (projected onto real motion when ``request.project``)."""
    gen = generator_for(request.model)
    extra = {} if request.path is None else {"path": request.path}   # a root path (generators that supports_path)
    batch = gen.sample_frames([int(s) for s in seeds], request.frames, request.seconds, kinds=request.kinds,
                              segments=request.segments, loop=request.loop, device=request.device, **extra)
    if request.project:
        batch = generator_for(PROJECTOR_MODEL).project(batch)
    return batch


def make_clips(request: ClipRequest, seeds: Sequence[int], indices: Sequence[int] | None = None, *, group: str = "clips",
               stages: ClipStages | None = None, wanted: Callable[[int], bool] | None = None) -> list[Clip]:
    """Sample, solve and (onto the request's rig) retarget one clip per seed: :func:`sample_batch` then
    :func:`solve_batch`. ``indices``: the clips' indexes in their group (default 0..n-1); ``wanted(k)``:
    whether clip k of the batch is needed (a resumed job skips complete ones; default all)."""
    from motiongen.core.threads import single_blas_thread

    stages = stages or ClipStages()
    indices = list(range(len(seeds))) if indices is None else list(indices)
    with single_blas_thread():   # clip-sized products: faster on one BLAS thread (motiongen.core.threads)
        batch = stages.after_sample(sample_batch(request, seeds))
        if batch is None:
            return []
        if not isinstance(batch, PositionBatch):
            raise HookError(f"after_sample hooks must return a PositionBatch, got {type(batch).__name__}")
        return solve_batch(request, batch, indices, group=group, stages=stages, wanted=wanted)


def solve_batch(request: ClipRequest, batch: PositionBatch, indices: Sequence[int] | None = None, *, group: str = "clips",
                stages: ClipStages | None = None, wanted: Callable[[int], bool] | None = None, skeleton=None) -> list[Clip]:
    """Clips of a PositionBatch: IK, hooks, fps and rig (see the module doc). ``skeleton``: the export
    skeleton to solve on (default: the shipped mean one)."""
    stages = stages or ClipStages()
    indices = list(range(len(batch))) if indices is None else list(indices)
    skeleton = skeleton or export_skeleton()
    clips = []
    for k, index in enumerate(indices):
        if wanted is not None and not wanted(k):
            continue
        clip = _solve_clip(request, batch, k, index, group, stages, skeleton)
        if clip is not None:
            clips.append(clip)
    if request.rig is not None:
        _retarget(request, clips)
    return clips


def _solve_clip(request: ClipRequest, batch: PositionBatch, k: int, index: int, group: str, stages: ClipStages,
                skeleton) -> Clip | None:
    """Clip ``k`` of the batch solved, through its hooks, at the request's fps; None when a hook skipped it."""
    from motiongen.ik import solve
    from motiongen.ik.loop import in_place as make_in_place
    from motiongen.ik.loop import solve_loop
    from motiongen.mocap.resample import resample, resample_loop
    from motiongen.schemas.job import IKResiduals

    seed = int(batch.seeds[k])
    contacts = None if batch.contacts is None else batch.contacts[k]
    travels = batch.meta.get("loop_root_travel_m")
    cfg = request.ik_config()
    if batch.meta.get("loop") and travels is not None:
        travel = np.asarray(travels[k], dtype=np.float64)
        result = solve_loop(batch.positions[k], skeleton, batch.fps, cfg, travel=travel, contacts=contacts)
    else:
        travel = None
        result = solve(batch.positions[k], skeleton, batch.fps, cfg, contacts=contacts)
    motion = result.motion
    if batch.hands is not None:
        # the hands turn as the real takes' did (the 19 positions end at the wrists: IK leaves them at rest)
        hands = [skeleton.index(n) for n in ("LeftHand", "RightHand")]
        rotations = np.array(motion.rotations)
        rotations[:, hands] = batch.hands[k]
        motion = motion.replace(rotations=R.make_continuous(rotations, axis=0))
    meta = dict(motion.meta)
    meta.update({"generator": batch.generator, "seed": seed, "checkpoint_sha256": str(batch.meta.get("checkpoint_sha256", ""))})
    if travel is not None:
        if request.in_place:
            motion = make_in_place(motion, travel)
            travel = travel * np.array([0.0, 1.0, 0.0])
        meta["loop"] = loop_record(motion.num_frames, motion.fps, travel, request.in_place)
    if batch.meta.get("segments"):
        meta["segments"] = segment_record(batch.meta["segments"], motion.fps)
    if request.plan is not None:
        meta.update(prompt_record(request.plan))
    residuals = IKResiduals(
        max_position_error_m=float(np.max(result.position_error_m)),
        mean_position_error_m=float(np.mean(result.position_error_m)),
        max_bone_length_error_m=float(np.max(result.bone_length_error_m)),
        foot_skating_before=result.stats.get("foot_skating_before"),
        foot_skating_after=result.stats.get("foot_skating_after"),
    )
    motion = motion.replace(name=f"{request.label}_{seed}_{index:04d}", meta=meta)
    asset = f"{group}[{index}]"
    for stage in (stages.after_ik, stages.before_export):
        motion = stage(motion, asset)
        if motion is None:
            return None
    if abs(motion.fps - request.fps) > 1e-9:
        loop = motion.meta.get("loop")
        motion = resample_loop(motion, request.fps, loop_travel(loop)) if isinstance(loop, dict) else resample(motion, request.fps)
    clip_contacts = contacts if contacts is not None and motion.num_frames == batch.num_frames else None
    ckpt = str(batch.meta.get("checkpoint_sha256", ""))
    metadata = {"generator": batch.generator, "seed": seed, "checkpoint_sha256": ckpt, "model": request.label,
                "clip_index": int(index)}
    if request.path is not None:   # the path and how this clip followed it (the manifest, the asset's metadata)
        metadata["path"] = path_record(request.path, motion)
    provenance = {**({"kind": list(request.kinds)} if request.kinds else {}),
                  **({"path": metadata["path"]} if request.path is not None else {}),
                  **({"prompt": request.prompt} if request.prompt is not None else {}),
                  **(prompt_record(request.plan) if request.plan is not None else {}), **_provenance(batch, k)}
    return Clip(int(index), seed, motion, residuals, result, clip_contacts, metadata, provenance)


def _retarget(request: ClipRequest, clips: list[Clip]) -> None:
    """The clips onto the request's rig, in place: the plain ones together (retarget_many, bit-identical to
    one at a time and about twice as fast), loops one by one as rings; the rig's facts into their
    metadata and provenance."""
    from motiongen.retarget.solve import retarget_loop, retarget_many

    rig, mapping = request.rig.rig, request.rig.mapping
    plain = [c for c in clips if not isinstance(c.motion.meta.get("loop"), dict)]
    for clip, anim in zip(plain, retarget_many([(c.motion, c.contacts) for c in plain], rig, mapping)):
        clip.anim = anim
    for clip in clips:
        if clip.anim is None:   # a seamless loop: retargeted as a ring, the closing key in glTF
            clip.anim = retarget_loop(clip.motion, rig, mapping, loop_travel(clip.motion.meta["loop"]), contacts=clip.contacts)
        if clip.motion.meta.get("segments"):
            clip.metadata["segments"] = clip.motion.meta["segments"]
        for key in ("prompt", "prompt_plan"):
            if key in clip.motion.meta:
                clip.metadata[key] = clip.motion.meta[key]
        if isinstance(clip.motion.meta.get("loop"), dict):
            x, y, z = clip.anim.meta["loop_travel_m"]
            clip.metadata["loop"] = {**clip.motion.meta["loop"], "root_travel_m": {"x": x, "y": y, "z": z}}
        clip.provenance.update({"rig": request.rig.name, "rig_mapping": clip.anim.meta["mapping"]})


_EXPORT_SKELETON: list = []


def export_skeleton():
    """The shipped mean export skeleton (built once per process)."""
    from motiongen.mocap.canonical import default_export_skeleton

    if not _EXPORT_SKELETON:
        _EXPORT_SKELETON.append(default_export_skeleton())
    return _EXPORT_SKELETON[0]


# ---- what a clip records of itself -------------------------------------------------------------------

def loop_record(frames: int, fps: float, travel, in_place: bool) -> dict:
    """The ``loop`` metadata of a loop asset (USD customData, glTF extras, the manifest)."""
    x, y, z = (float(v) for v in travel)
    return {"cyclic": True, "frames": int(frames), "period_s": frames / float(fps), "in_place": bool(in_place),
            "root_travel_m": {"x": x, "y": y, "z": z}, "convention": LOOP_CONVENTION}


def loop_travel(loop: dict) -> list[float]:
    """(3,) the root travel per cycle of a ``loop`` record."""
    t = loop["root_travel_m"]
    return [t["x"], t["y"], t["z"]]


def segment_record(segments: list[dict], fps: float) -> dict:
    """A sequence's segments as named time ranges, ``"<n>_<kind>": {kind, start_s, end_s, start_frame,
    end_frame[, pace]}``; a prompt's parts ``"<n>_<what the part said>"`` ("0_climbs stairs"): {name,
    takes (the ids it was made from), start_s, end_s, start_frame, end_frame[, pace]} (nested dicts: USD
    customData and glTF extras keep them as they are)."""
    out = {}
    for n, seg in enumerate(segments):
        if seg.get("takes") is not None:
            name = seg.get("name") or "any"
            rec = {"name": name, "takes": list(seg["takes"])}
        else:
            name = "+".join(seg["kind"]) or "any"
            rec = {"kind": name}
        rec.update({"start_s": float(seg["start_s"]), "end_s": float(seg["end_s"]),
                    "start_frame": int(round(seg["start_s"] * fps)), "end_frame": int(round(seg["end_s"] * fps))})
        if seg.get("pace"):
            rec["pace"] = seg["pace"]
        out[f"{n}_{name}"] = rec
    return out


def path_record(plan, motion: Motion) -> dict:
    """What a path clip records of its path: the path (:meth:`~motiongen.core.path.PathPlan.to_dict`: its
    source, points, length, pace and arrival) and ``figures``, how the clip as written followed it
    (:func:`~motiongen.core.path.path_figures`: mean/max distance of the hips from the rounded path, end
    distance, backtrack, pelvis facing against the tangent, pace)."""
    from motiongen.core.kinematics import positions as fk
    from motiongen.core.path import heading_of, path_figures

    P = fk(motion)
    names = list(motion.skeleton.names)
    across = P[:, names.index("LeftUpLeg")] - P[:, names.index("RightUpLeg")]
    facing = heading_of(np.stack([-across[:, 2], across[:, 0]], axis=-1))   # up x the hips line
    figures = path_figures(P[:, names.index("Hips")][:, [0, 2]], facing, plan.path.curve(), motion.fps)
    return {**plan.to_dict(), "figures": {k: round(v, 4) for k, v in figures.items()}}


def prompt_record(plan) -> dict:
    """What a prompt's clip records of it (its Motion's meta, the asset's metadata, the manifest's extra):
    ``prompt`` (the text) and ``prompt_plan`` (:meth:`~motiongen.text.PromptPlan.to_dict`: how each
    word was read, each part's takes, scores, reasons and length)."""
    return {"prompt": plan.text, "prompt_plan": plan.to_dict()}


def _provenance(batch: PositionBatch, k: int) -> dict:
    """What the manifest records of where clip k came from: the training takes an example-based clip
    (or a projected one) was made from, with their tags and share of the clip."""
    sources = batch.meta.get("sources")
    out: dict = {}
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


__all__ = ["Clip", "ClipStages", "make_clips", "sample_batch", "solve_batch", "export_skeleton", "loop_record", "loop_travel",
           "segment_record", "prompt_record", "path_record", "LOOP_CONVENTION"]
