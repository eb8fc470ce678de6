"""A :class:`~motiongen.text.parse.PromptPlan` -> what genmm's synthesis takes: per part a bool mask over
the bank's trials (pace applied as genmm applies it to kinds), and the :class:`Schedule` of the clip.

This is the consuming side of a plan, kept here so the plan format and its use stay together. The clip
request (:mod:`motiongen.clips.request`) turns a plan into :func:`plan_segments`, segments of named
takes that travel with the request like a sequence's segments; genmm's ``schedule_for`` makes their
schedule (:meth:`~motiongen.models.genmm.generator.GenMMGenerator.take_trials` per part), so a prompt
and a sequence meet the same synthesis. :func:`schedule_for_plan` is that schedule from the plan itself.
"""

from __future__ import annotations

import numpy as np

from motiongen.mocap.kinds import Segment
from motiongen.text.parse import PromptError, PromptPart, PromptPlan


def plan_segments(plan: PromptPlan) -> tuple[Segment, ...]:
    """The plan's parts as :class:`~motiongen.mocap.kinds.Segment` of takes: each part's matched take
    ids, its length, its pace and its name (what the part said: "climbs stairs")."""
    return tuple(Segment((), float(p.seconds), p.pace, takes=tuple(p.take_ids), name=p.name) for p in plan.parts)


def trial_mask(part: PromptPart, generator) -> np.ndarray:
    """(K,) bool over the bank's trials: the part's matched takes (by id), of them the slower or faster
    half by mean joint speed for a "slow" / "fast" part (as ``GenMM.kind_trials`` does for kinds)."""
    from motiongen.errors import ValidationError

    try:
        return generator.take_trials(part.take_ids, part.pace)
    except ValidationError as e:
        raise PromptError(f"part {part.text!r}: {e}; parse the prompt against this bank's "
                          "TakeIndex.from_generator") from None


def schedule_for_plan(plan: PromptPlan, generator, *, min_seconds: float = 0.0):
    """The synthesis :class:`~motiongen.models.genmm.synthesis.Schedule` of ``plan``: segment ends at
    the parts' cumulative share of the clip, each made only from its part's trials, the verbatim-run
    guard measured per part (``generator.schedule_for(plan_segments(plan))``).

    ``min_seconds``: refuse a part whose trials (after pace) hold less motion than this. genmm refuses
    a *kind* with less than ``MIN_KIND_SECONDS`` (30 s); a prompt part is usually narrower ("climb 3
    steps" is 10 s of the bank), and the synthesis guards it per part (verbatim runs, the novelty
    filter), so the default is no floor: the caller decides."""
    offs = generator.net.offsets.cpu().numpy()
    seconds = np.diff(offs) / float(generator.fps)
    for n, part in enumerate(plan.parts, start=1):
        held = float(seconds[trial_mask(part, generator)].sum())
        if held < min_seconds:
            raise PromptError(f"part {n} {part.text!r}: its takes hold {held:.1f} s of motion, less than the "
                              f"{min_seconds:g} s asked for")
    return generator.schedule_for(plan_segments(plan))
