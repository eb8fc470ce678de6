"""Rig map files (``--rig-map map.yaml``): which joint of a user's rig is which canonical joint.

    joints:
      Hips: pelvis_jnt
      Spine0: spine_a        # the rig's spine joints from the hips up, as many as it has
      Spine1: spine_b
      Head: head_jnt
      LeftUpLeg: l_thigh_jnt
      ...
    trust_geometry: false    # true: skip the humanoid rest-pose check

Required: Hips, Spine0, Head, and LeftUpLeg, LeftLeg, LeftFoot, LeftArm, LeftForeArm, LeftHand and their
Right twins; optional: LeftToeBase, RightToeBase, LeftShoulder, RightShoulder (clavicles), Neck,
Spine1.. (``Spine`` is taken as ``Spine0``). The JSON Schema: ``motiongen schema rig-map``.
"""

from __future__ import annotations

import re

from pydantic import BaseModel, ConfigDict, Field, field_validator

from motiongen.errors import ValidationError

CANONICAL = ("Hips", "Spine", "Neck", "Head", *(s + p for s in ("Left", "Right")
                                                for p in ("UpLeg", "Leg", "Foot", "ToeBase", "Shoulder", "Arm", "ForeArm", "Hand")))


class RigMap(BaseModel):
    """A rig map: canonical joint -> the rig's joint name."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    joints: dict[str, str] = Field(description="canonical joint (Hips, Spine0, Spine1, ..., Neck, Head, LeftUpLeg, LeftLeg, "
                                   "LeftFoot, LeftToeBase, LeftShoulder, LeftArm, LeftForeArm, LeftHand and the Right ones) -> "
                                   "the rig's joint name")
    trust_geometry: bool = Field(default=False, description="skip the check that the rest pose is a standing biped")

    @field_validator("joints")
    @classmethod
    def _keys(cls, v: dict[str, str]) -> dict[str, str]:
        for k in v:
            if k not in CANONICAL and not re.fullmatch(r"Spine\d", k):
                raise ValueError(f"unknown canonical joint {k!r}; use {', '.join(CANONICAL[:4])}, Spine0..Spine9, "
                                 f"{', '.join(CANONICAL[4:])}")
        if len(set(v.values())) != len(v):
            raise ValueError("two canonical joints name the same rig joint")
        return v


def load_rig_map(source) -> tuple[RigMap, str]:
    """(RigMap, label) from a YAML/JSON path or a dict; ValidationError naming the file and field."""
    from pydantic import ValidationError as PydanticError

    from motiongen.schemas.files import format_validation_error, load_file

    if isinstance(source, RigMap):
        return source, "rig map"
    if isinstance(source, dict):
        try:
            return RigMap.model_validate(source), "rig map"
        except PydanticError as e:
            raise ValidationError("rig map: invalid rig map:\n" + format_validation_error(e)) from None
    return load_file(source, RigMap, what="rig map", error=ValidationError), str(source)
