"""Inverse kinematics: 19 feature-joint positions -> rotations on the 23-joint export skeleton (docs/architecture.md §6).

``solve(targets, skeleton, fps, config) -> IKResult`` is closed form and vectorised over frames; the
optional refinement (:mod:`motiongen.ik.refine`, torch) and foot-contact cleanup (:mod:`motiongen.ik.feet`)
run after it when :class:`IKConfig` asks for them. :func:`motiongen.ik.reference.export_motion` maps a
CMU motion onto the export skeleton (the ground truth the tests compare with).
"""

from motiongen.ik.solver import IKConfig, IKResult, bone_length_error, estimate_noise, solve

__all__ = ["IKConfig", "IKResult", "solve", "bone_length_error", "estimate_noise"]
