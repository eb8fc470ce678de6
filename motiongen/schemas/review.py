"""``review.json``: what a supervisor rejected in the gallery (``motiongen run job.yaml --redo review.json``).

The gallery page writes it (its "save review.json" button); ``--redo`` gives every rejected clip a new
seed (:func:`motiongen.pipeline.redo.redo_seed`) and remakes it, keeping the accepted ones.
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field


class RejectedClip(BaseModel):
    model_config = ConfigDict(extra="forbid")

    group: str = Field(min_length=1, max_length=64, description="the asset group (the job's 'group')")
    index: int = Field(ge=0, description="the clip's index in its group")
    seed: int = Field(ge=0, lt=2**63, description="the seed the rejected clip was made with")
    paths: list[str] = Field(default_factory=list, description="its files, relative to the output folder (for people; --redo goes by group and index)")
    note: str = Field(default="", max_length=2000, description="the reviewer's note")


class Review(BaseModel):
    model_config = ConfigDict(extra="forbid")

    format: Literal["motiongen-review"] = "motiongen-review"
    version: Literal[1] = 1
    job_sha256: str | None = Field(default=None, description="the manifest's job_sha256 when the page was written")
    rejected: list[RejectedClip] = Field(default_factory=list)
