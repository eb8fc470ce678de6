"""Clips: the typed request and the one engine that makes clips from it.

    from motiongen.clips import build_request, make_clips
    from motiongen.schemas.job import AssetGroup
    request = build_request(AssetGroup(kind=["walk"], seconds=3, loop=True))   # validated once
    clips = make_clips(request, seeds=[0, 1])                                    # list[Clip]

:mod:`~motiongen.clips.request` builds and checks a :class:`ClipRequest`; :mod:`~motiongen.clips.engine`
samples, projects, solves, loops, resamples and retargets. Jobs, the Python API, ``motiongen sample``
and ``motiongen ik`` all go through them.
"""

from motiongen.clips.engine import Clip, ClipStages, make_clips, sample_batch, solve_batch
from motiongen.clips.request import ClipRequest, RequestError, RigTarget, build_request, generator_for, model_label, rig_target

__all__ = ["ClipRequest", "RequestError", "RigTarget", "build_request", "generator_for", "model_label", "rig_target", "Clip",
           "ClipStages", "make_clips", "sample_batch", "solve_batch"]
