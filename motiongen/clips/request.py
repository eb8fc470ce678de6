"""The clip request: what a group of clips is to be, typed, frozen and validated once.

A :class:`ClipRequest` is built by :func:`build_request` from a job's asset group (the CLI and the
Python API build an :class:`~motiongen.schemas.job.AssetGroup` from their options first, so all three
meet the same checks). Everything downstream — planning, the clip engine, the writers, the recipe
hash — takes the request and never checks a value again.

What :func:`build_request` checks, once, naming the group's field (``RequestError.field``):

* the model: a registered generator or a checkpoint (its SHA-256 read, not the generator built, unless
  the data behind a kind must be counted), and what it can be asked (kinds, sequences, prompts, loops);
* the length: one of ``kind``/``sequence``/``prompt``; a sequence sets the length (its total, and
  ``seconds`` must agree); a prompt's parts last what they say ("for 3 seconds"), the others 4 s each or,
  with ``seconds``, share what is left of it; ``seconds`` → frames at the models' rate through
  :func:`motiongen.core.length.clip_frames`, within the generator's limit; a loop at least the
  generator's shortest and a whole number of frames at ``fps``;
* the data: a kind (or a sequence's paces and kinds) with too little motion in the bank is refused; a
  prompt is parsed once, against the bank's own takes (:mod:`motiongen.text`, :func:`take_index`), into
  a :class:`~motiongen.text.PromptPlan` whose parts become segments of the takes they matched; a prompt
  whose motion the bank lacks is refused naming every unmatched word and the nearest motions it has;
* the rig: loaded, hashed and mapped once per process (:func:`rig_target`); an unmappable rig fails here;
* the path (:func:`path_plan`): read once (:mod:`motiongen.clips.paths`), followed by a generator that
  can; without ``seconds`` the clip lasts until the kind's natural pace (or the path's ``speed``) arrives,
  which must lie in the kind's real speed range, as must the pace that arrives at ``seconds``; not with a
  loop or a sequence;
* ``in_place`` needs ``loop``, ``rig_map`` needs ``rig``, ``seeds`` one per clip, formats unrepeated.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from motiongen.core import TRAIN_FPS
from motiongen.errors import JobError, MotiongenError
from motiongen.mocap.kinds import Segment

#: the generator whose bank projects a seed model's clips onto real motion (``project``)
PROJECTOR_MODEL = "genmm"
#: a clip's length when the group gives none (and no sequence or prompt sets it)
DEFAULT_SECONDS = 4.0


class RequestError(JobError):
    """A request that cannot be made: ``field`` names the asset group's field (``seconds``, ``rig``, ...),
    ``reason`` says what was expected. Callers prefix where the group came from (``assets[0].``, ``--``)."""

    def __init__(self, field: str, reason: str, group_index: int | None = None):
        self.field, self.reason, self.group_index = field, reason, group_index
        where = f"assets[{group_index}].{field}" if group_index is not None else field
        super().__init__(f"{where}: {reason}")

    def at(self, group_index: int) -> "RequestError":
        """The same error located in a job's group ``group_index``."""
        return RequestError(self.field, self.reason, group_index)


@dataclass(frozen=True)
class RigTarget:
    """A user's character, loaded, hashed and mapped once: ``rig`` (:class:`~motiongen.retarget.Rig`),
    ``mapping`` (:class:`~motiongen.retarget.JointMap`), the files' paths and SHA-256s."""

    path: str
    map_path: str | None
    sha256: str
    map_sha256: str | None
    rig: Any = field(compare=False, repr=False)
    mapping: Any = field(compare=False, repr=False)

    @property
    def name(self) -> str:
        return Path(self.path).name


@dataclass(frozen=True)
class ClipRequest:
    """One group's clips: every value the engine, the writers and the recipe need, checked.

    ``model`` is the reference as given ("default", "genmm", a checkpoint path), ``generator`` the
    registered generator it is; ``label`` names files. ``frames`` is the length at the models' rate
    (:data:`~motiongen.core.TRAIN_FPS`), ``fps`` the rate of the written assets. ``project``: the clips
    are re-made from real patches by :data:`PROJECTOR_MODEL` (only for generators that are not
    example-based). ``segments``: a sequence's segments of kinds, or a prompt's parts as segments of
    the takes each matched (None for one stretch of ``kinds``); ``plan``: the prompt's
    :class:`~motiongen.text.PromptPlan` (how it was read, which takes each part matched and why), None
    without a prompt. ``rig``: the character to put the motion on, or None for the export skeleton.
    ``path``: the :class:`~motiongen.core.path.PathPlan` every clip follows (the path, its pace and
    arrival), or None.
    ``device`` samples, ``refine_device`` runs the IK refinement (neither changes what is made)."""

    model: str
    generator: str
    checkpoint_sha256: str
    label: str
    seconds: float
    frames: int
    fps: float = TRAIN_FPS
    project: bool = False
    projection_sha256: str | None = None
    kinds: tuple[str, ...] = ()
    segments: tuple[Segment, ...] | None = None
    sequence: str | None = None
    prompt: str | None = None
    plan: Any = None
    loop: bool = False
    in_place: bool = False
    refine: bool = False
    clean_feet: bool = True
    mesh: bool = True
    rig: RigTarget | None = None
    device: str = "cpu"
    refine_device: str = "auto"
    path: Any = None

    def ik_config(self):
        """The :class:`~motiongen.ik.IKConfig` of the request."""
        from motiongen.ik import IKConfig

        return IKConfig(refine=self.refine, clean_feet=self.clean_feet, refine_device=self.refine_device)

    def recipe(self) -> dict:
        """What determines the bytes of every asset of the request, but the seed, the format and the job's
        hooks (see :func:`recipe_sha256`)."""
        from motiongen._version import __version__

        return {
            "motiongen": __version__, "generator": self.generator, "checkpoint_sha256": self.checkpoint_sha256,
            "projection_sha256": self.projection_sha256 if self.project else None,
            "seconds": self.seconds, "fps": self.fps, "mesh": self.mesh, "kind": list(self.kinds) or None,
            "segments": None if self.segments is None else [x.to_dict() for x in self.segments],
            "loop": self.loop, "in_place": self.in_place,
            "rig_sha256": self.rig.sha256 if self.rig else None,
            "rig_map_sha256": self.rig.map_sha256 if self.rig else None,
            "ik": {"refine": self.refine, "clean_feet": self.clean_feet},
            # a prompt's parse is written into every asset (the segments above hold its takes and lengths)
            **({"prompt": {"text": self.plan.text, "plan_sha256": plan_sha256(self.plan)}} if self.plan is not None else {}),
            # only with a path, so the recipes (and bytes) of requests without one are as they were
            **({"path": self.path.to_dict()} if self.path is not None else {}),
        }


def plan_sha256(plan) -> str:
    """SHA-256 of a :class:`~motiongen.text.PromptPlan`'s dict (what the assets record of the parse)."""
    return hashlib.sha256(json.dumps(plan.to_dict(), sort_keys=True).encode()).hexdigest()


def positions_request(frames: int, fps: float, *, loop: bool = False, refine: bool = False, clean_feet: bool = True,
                      refine_device: str = "auto", rig: RigTarget | None = None, generator: str = "input") -> ClipRequest:
    """The request of clips whose joint positions are given (``motiongen ik``): solved at their own ``fps``,
    as loops when they are, onto ``rig`` when given; nothing is sampled."""
    return ClipRequest(model="input", generator=generator, checkpoint_sha256="", label="ik", seconds=frames / fps, frames=frames,
                       fps=fps, loop=loop, refine=refine, clean_feet=clean_feet, refine_device=refine_device, rig=rig)


def recipe_sha256(recipe: dict, seed: int, fmt: str, hooks: dict) -> str:
    """SHA-256 of everything that determines an asset's bytes: the request's :meth:`ClipRequest.recipe`, the
    clip's seed, the format and the job's hooks."""
    full = {**recipe, "seed": int(seed), "format": fmt, "hooks": hooks}
    return hashlib.sha256(json.dumps(full, sort_keys=True).encode()).hexdigest()


# ---- the models behind requests (one of each per process) -------------------------------------------

_GENERATORS: dict[str, Any] = {}
_FACTS: dict[str, tuple[str, str]] = {}
_INDEXES: dict[str, Any] = {}
_RIGS: dict[tuple[str, str | None], RigTarget] = {}


def model_key(model: str) -> str:
    """The registered name or checkpoint path of a model reference ("default" is the shipped default)."""
    from motiongen.registry import DEFAULT_MODEL

    return DEFAULT_MODEL if model == "default" else model


def generator_for(model: str):
    """The generator of a model reference, built once per process."""
    from motiongen.models import load as load_model

    key = model_key(model)
    if key not in _GENERATORS:
        _GENERATORS[key] = load_model(key)
    return _GENERATORS[key]


def take_index(model: str):
    """The :class:`~motiongen.text.TakeIndex` of a model's bank (its takes in trial order: what a prompt
    is matched against), built once per process (ValueError for a bank that records no takes)."""
    from motiongen.text import TakeIndex

    key = model_key(model)
    if key not in _INDEXES:
        _INDEXES[key] = TakeIndex.from_generator(generator_for(model))
    return _INDEXES[key]


def checkpoint_facts(model: str) -> tuple[str, str]:
    """(generator name, checkpoint SHA-256) of a model reference: a registered model's from its weights' hash, without
    building the generator; a checkpoint file's from the file, whose generator is kept for :func:`generator_for`
    (a big bank's checkpoint is read and hashed once per process, not twice)."""
    from motiongen.models import load_checkpoint, weights_path
    from motiongen.fileio import sha256_file
    from motiongen.registry import MODELS

    key = model_key(model)
    if key not in _FACTS and key in _GENERATORS and _GENERATORS[key].sha256:
        _FACTS[key] = (_GENERATORS[key].name, str(_GENERATORS[key].sha256))
    if key not in _FACTS:
        if key in MODELS:
            _FACTS[key] = (key, sha256_file(weights_path(key)))
        else:
            ckpt = load_checkpoint(key)
            _FACTS[key] = (str(ckpt["generator"]), str(ckpt["sha256"]))
            if key not in _GENERATORS and ckpt["generator"] in MODELS:
                # kept from the file just read: generator_for (which a request asks next) would read and hash it again
                from motiongen.models import from_checkpoint

                _GENERATORS[key] = from_checkpoint(ckpt)
    return _FACTS[key]


def model_label(model: str) -> str:
    """A file-name-safe label for a model reference (a checkpoint path becomes its stem)."""
    name = model_key(model)
    if "/" in name or name.endswith(".pt"):
        p = Path(name)
        # runs/vrnn/model.pt -> "vrnn": the run folder names a trained model better than "model".
        name = p.parent.name if p.stem in ("model", "checkpoint") and p.parent.name else p.stem
    return "".join(c if c.isalnum() or c in "-_." else "_" for c in name)


def rig_target(rig, rig_map=None) -> RigTarget:
    """A rig file (or a loaded :class:`~motiongen.retarget.Rig`) and its map file, loaded, hashed and mapped
    once per process; a missing, unreadable or unmappable rig raises MotiongenError."""
    from motiongen.fileio import sha256_file
    from motiongen.retarget import Rig, load_rig, map_joints

    if isinstance(rig, Rig):
        return RigTarget(str(rig.path), None if rig_map is None else str(rig_map), sha256_file(rig.path),
                         None if rig_map is None or isinstance(rig_map, dict) else sha256_file(Path(rig_map)),
                         rig, map_joints(rig, rig_map))
    key = (str(rig), None if rig_map is None else str(rig_map))
    if key not in _RIGS:
        loaded = load_rig(rig)
        mapping = map_joints(loaded, rig_map)
        _RIGS[key] = RigTarget(key[0], key[1], sha256_file(Path(rig)),
                               None if rig_map is None else sha256_file(Path(rig_map)), loaded, mapping)
    return _RIGS[key]


# ---- building a request ------------------------------------------------------------------------------

_ASKS = {"kind": "a kind of motion", "sequence": "a sequence of kinds", "prompt": "a prompt", "loop": "a seamless loop"}


def _check_formats(formats) -> None:
    """Each format can be written here (one that runs a tool, FBX's Blender, says how to install it), before any work."""
    from motiongen.registry import spec_for_choice

    for name in formats:
        spec = spec_for_choice(name)
        try:
            if spec is not None:
                spec.check_available()
        except MotiongenError as e:
            raise RequestError("formats", str(e)) from None


def build_request(group, *, device: str = "cpu") -> ClipRequest:
    """The validated request of an :class:`~motiongen.schemas.job.AssetGroup` (its rig and rig map as
    absolute paths, or relative to the current folder). Raises :class:`RequestError` naming the field."""
    from motiongen.core.length import MAX_CLIP_SECONDS, clip_frames
    from motiongen.mocap.kinds import parse_sequence
    from motiongen.models import generator_class

    given = [n for n in ("kind", "sequence", "prompt") if getattr(group, n)]
    if len(given) > 1:
        raise RequestError(given[1], f"give one of kind, sequence and prompt, not {' and '.join(given)}")
    if group.in_place and not group.loop:
        raise RequestError("in_place", "in_place applies to loops: set loop too")
    if group.rig_map is not None and group.rig is None:
        raise RequestError("rig_map", "rig_map needs a rig")
    if group.seeds is not None and len(group.seeds) != group.count:
        raise RequestError("seeds", f"'seeds' has {len(group.seeds)} entries but count is {group.count}")
    if len(set(group.formats)) != len(group.formats):
        raise RequestError("formats", "formats must not repeat")
    _check_formats(group.formats)

    generator, ckpt = checkpoint_facts(group.model)
    cls = generator_class(generator)
    for name in ("kind", "sequence", "prompt", "loop"):
        if getattr(group, name) and not (cls.supports_loop if name == "loop" else cls.supports_kinds):
            raise RequestError(name, f"{generator} cannot be asked for {_ASKS[name]}; use model "
                               f"{_capable_model('supports_loop' if name == 'loop' else 'supports_kinds')}")

    segments = plan = None
    path = None
    if group.path is not None:
        path = load_request_path(group, cls, generator)
    if group.sequence is not None:
        try:
            segments = parse_sequence(group.sequence)
        except ValueError as e:
            raise RequestError("sequence", str(e)) from None
        total = float(sum(x.seconds for x in segments))
        if total > MAX_CLIP_SECONDS:
            raise RequestError("sequence", f"the sequence lasts {total:g} s, over the {MAX_CLIP_SECONDS:g}-s limit")
        if group.seconds is not None and abs(float(group.seconds) - total) > 1e-6:
            raise RequestError("seconds", f"seconds ({group.seconds:g}) differs from the sequence's total ({total:g} s); "
                               "leave seconds out")
        seconds = total
    elif group.prompt is not None:
        from motiongen.text.schedule import plan_segments

        plan = prompt_plan(group.model, group.prompt, group.seconds)
        segments = plan_segments(plan)
        if path is not None:   # the parts share the path's length (their takes set its pace)
            path = path_plan(group, path, segments=segments)
            plan = prompt_plan(group.model, group.prompt, group.seconds if group.seconds is not None else _path_seconds(path))
            segments = plan_segments(plan)
        if plan.seconds > MAX_CLIP_SECONDS + 1e-9:
            raise RequestError("prompt" if group.seconds is None else "seconds",
                               f"the prompt's parts last {plan.seconds:g} s, over the {MAX_CLIP_SECONDS:g}-s limit")
        seconds = plan.seconds if group.seconds is None else float(group.seconds)
    else:
        if path is not None:
            path = path_plan(group, path)
        seconds = DEFAULT_SECONDS if group.seconds is None else float(group.seconds)
        if path is not None and group.seconds is None:
            seconds = _path_seconds(path)
    limit = min(cls.max_seconds, _config_limit(group.model, generator))
    try:
        frames = clip_frames(seconds, TRAIN_FPS, max_seconds=limit, who=generator if limit < MAX_CLIP_SECONDS else "")
    except ValueError as e:
        raise RequestError("seconds" if segments is None or group.seconds is not None else given[0], str(e)) from None

    kinds = tuple(group.kind or ())
    if group.loop:
        out_frames = frames * group.fps / TRAIN_FPS
        if abs(out_frames - round(out_frames)) > 1e-6:
            raise RequestError("fps", f"a loop of {frames} frames at {TRAIN_FPS:g} fps ({frames / TRAIN_FPS:g} s) is not a whole "
                               f"number of frames at {group.fps:g} fps; choose a length that is")
    if group.loop or kinds or segments is not None:
        gen = generator_for(group.model)   # the bank's data decides: its kinds' minutes, its shortest loop
        try:
            if group.loop:
                gen.check_loop_frames(frames)
            if kinds:
                gen.kind_trials(kinds)
            if segments is not None:
                gen.schedule_for(segments)
        except MotiongenError as e:
            raise RequestError("seconds" if "loop must be" in str(e) else (given[0] if given else "loop"), str(e)) from None

    project = bool(group.project) and not cls.example_based
    projection = checkpoint_facts(PROJECTOR_MODEL)[1] if project else None
    target = None
    if group.rig is not None:
        try:
            target = rig_target(group.rig, group.rig_map)
        except MotiongenError as e:
            raise RequestError("rig", str(e)) from None
    return ClipRequest(
        model=group.model, generator=generator, checkpoint_sha256=ckpt, label=model_label(group.model),
        seconds=seconds, frames=frames, fps=float(group.fps), project=project, projection_sha256=projection,
        kinds=kinds, segments=segments, sequence=group.sequence, prompt=group.prompt, plan=plan, loop=bool(group.loop),
        in_place=bool(group.in_place), refine=group.ik.refine, clean_feet=group.ik.clean_feet, mesh=bool(group.mesh),
        rig=target, device=device, path=path)


def load_request_path(group, cls, generator: str):
    """The :class:`~motiongen.core.path.RootPath` of a group's ``path`` (RequestError naming ``path``): a
    generator that can follow one, no loop, no sequence."""
    from motiongen.clips.paths import load_path

    if not cls.supports_path:
        raise RequestError("path", f"{generator} cannot follow a path; use model {_capable_model('supports_path')}")
    if group.loop:
        raise RequestError("path", "a clip that follows a path does not loop; leave loop out")
    if group.sequence is not None:
        raise RequestError("path", "a sequence sets its own length; give a path with a kind or a prompt")
    try:
        return load_path(group.path)
    except MotiongenError as e:
        raise RequestError("path", str(e)) from None


def path_plan(group, path, segments=None):
    """The :class:`~motiongen.core.path.PathPlan` of a group's path: its pace from the takes the clips are made
    of (``segments``' takes, else the group's kinds' takes that name no other kind (:meth:`GenMMGenerator.path_trials`), else the whole bank): their natural pace, or the path's
    ``speed``, or with ``seconds`` the pace that arrives then; a speed outside the takes' real range
    (:meth:`GenMMGenerator.path_pace`) is refused naming the path, the speed needed and the range."""
    import numpy as np

    from motiongen.core.path import PathPlan

    gen = generator_for(group.model)
    try:
        if segments is not None:
            mask = np.zeros(int(gen.net.offsets.shape[0]) - 1, dtype=bool)
            for seg in segments:
                mask |= gen.take_trials(seg.takes) if seg.takes is not None else gen.kind_trials(seg.kinds)
        else:
            mask = gen.path_trials(tuple(group.kind)) if group.kind else None
        natural, low, high = gen.path_pace(mask)
    except MotiongenError as e:
        raise RequestError("path", f"{group.path if isinstance(group.path, str) else 'path'}: {e}") from None
    where = group.path if isinstance(group.path, str) else "path"   # the file as given, for messages
    what = "+".join(group.kind) if group.kind else ("the prompt's takes" if segments is not None else "the bank's takes")
    length = path.curve().length
    if group.seconds is not None:
        if path.speed is not None:
            raise RequestError("seconds", f"{where} sets a speed ({path.speed:g} m/s); give the speed or seconds, not both")
        pace = PathPlan.pace_to_arrive(path, float(group.seconds))
        if not low <= pace <= high:
            raise RequestError("seconds", f"{where}: arriving at the end of the {length:.2f}-m path in {float(group.seconds):g} s "
                               f"needs {pace:.2f} m/s, outside {what}'s real speed range {low:.2f}-{high:.2f} m/s")
        return PathPlan(path, pace, float(group.seconds))
    pace = natural if path.speed is None else float(path.speed)
    if not low <= pace <= high:
        raise RequestError("path", f"{where}: speed {pace:.2f} m/s is outside {what}'s real speed range "
                           f"{low:.2f}-{high:.2f} m/s")
    return PathPlan.at_pace(path, pace)


def _path_seconds(plan) -> float:
    """A path clip's length without ``seconds``: until it arrives (it slows to a stop over its last
    :data:`~motiongen.core.path.STOP_SECONDS`), in whole frames at the models' rate. (Standing half a second
    more left runs, whose takes hardly ever stop, 0.5-1.1 m past the end.)"""
    return max(round(plan.arrive_s * TRAIN_FPS), 2) / TRAIN_FPS


def prompt_plan(model: str, text: str, seconds: float | None = None):
    """The :class:`~motiongen.text.PromptPlan` of a prompt against a model's bank (:func:`take_index`),
    ``seconds`` shared by its parts. A prompt the bank cannot answer raises :class:`RequestError`
    ("prompt", one line naming every unmatched word and the nearest motions; "seconds" when only the
    length cannot be shared)."""
    from motiongen.text import PromptError, parse_prompt

    try:
        index = take_index(model)
    except ValueError as e:
        raise RequestError("prompt", str(e)) from None
    try:
        return parse_prompt(text, index, seconds=seconds)
    except PromptError as e:
        field = "prompt"
        if seconds is not None and not e.problems:
            try:   # the prompt reads, but its own lengths do not fit the seconds asked for
                parse_prompt(text, index)
                field = "seconds"
            except PromptError:
                pass
        raise RequestError(field, refusal_line(e, text)) from None


def refusal_line(error, text: str) -> str:
    """A :class:`~motiongen.text.PromptError` as the one line a RequestError gives: without the prompt
    (the option or field names it), and without "part 1" when the prompt is one part."""
    msg = " ".join(str(error).split())
    head = f"prompt {text!r}: "
    msg = msg[len(head):] if msg.startswith(head) else msg
    problems = getattr(error, "problems", None) or []
    if len(problems) == 1 and problems[0].get("part") == 1 and problems[0].get("text") == text.strip().rstrip(".!?;,").strip():
        part_head = f"part 1 {problems[0]['text']!r}: "
        msg = msg[len(part_head):] if msg.startswith(part_head) else msg
    return msg


def _config_limit(model: str, generator: str) -> float:
    """A generator's own length limit: its class's, or its config's where the class reads one (genmm's
    ``max_seconds``; the generator is built for that, once per process)."""
    from motiongen.models import Generator, generator_class

    cls = generator_class(generator)
    if cls.seconds_limit is Generator.seconds_limit:
        return cls.max_seconds
    return generator_for(model).seconds_limit()


def _capable_model(capability: str) -> str:
    """The registered generators that have a capability, for messages ("use model genmm")."""
    from motiongen.models import generator_class
    from motiongen.registry import MODELS

    return " or ".join(n for n in MODELS if getattr(generator_class(n), capability))
