"""Motion (rotations on a skeleton) and PositionBatch (what generators return)."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from motiongen.core.skeleton import Skeleton
from motiongen.errors import ValidationError


def _check_fps(fps) -> float:
    try:
        fps = float(fps)
    except (TypeError, ValueError):
        raise ValidationError(f"fps must be a number, got {fps!r}") from None
    if not np.isfinite(fps) or fps <= 0:
        raise ValidationError(f"fps must be a positive finite number, got {fps}")
    return fps


def _frozen(arr: np.ndarray) -> np.ndarray:
    arr = np.array(arr, dtype=np.float64, copy=True)
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True, eq=False)
class Motion:
    """An animation of a skeleton.

    Attributes:
        skeleton: the rigid skeleton.
        fps: frames per second; frame i is at ``t = i / fps`` seconds, duration ``num_frames / fps``.
        rotations: (T, J, 4) float64 unit quaternions xyzw, each joint's rotation in its parent's frame
            (the root's in the world), sign-continuous over time.
        root_positions: (T, 3) float64 meters, the root joint's world position.
        name: a label (trial id, asset name).
        meta: free-form provenance (source file, units, dropped T-pose frame, generator, seed, ...).
        joint_translations: optional (T, J, 3) meters; where given, joint j's animated translation in
            its parent's frame replaces ``skeleton.offsets[j]`` (BVH files with position channels on
            non-root joints). Row 0 (the root) is ignored in favour of ``root_positions``.
    """

    skeleton: Skeleton
    fps: float
    rotations: np.ndarray
    root_positions: np.ndarray
    name: str = "motion"
    meta: dict[str, Any] = field(default_factory=dict)
    joint_translations: np.ndarray | None = None

    def __post_init__(self):
        if not isinstance(self.skeleton, Skeleton):
            raise ValidationError(f"skeleton must be a Skeleton, got {type(self.skeleton).__name__}")
        object.__setattr__(self, "fps", _check_fps(self.fps))
        rot = _frozen(self.rotations)
        root = _frozen(self.root_positions)
        J = self.skeleton.num_joints
        if rot.ndim != 3 or rot.shape[1:] != (J, 4):
            raise ValidationError(f"rotations must have shape (T, {J}, 4), got {rot.shape}")
        T = rot.shape[0]
        if T == 0:
            raise ValidationError("a Motion needs at least one frame")
        if root.shape != (T, 3):
            raise ValidationError(f"root_positions must have shape ({T}, 3), got {root.shape}")
        if not np.all(np.isfinite(rot)):
            raise ValidationError("rotations contain NaN or inf")
        if not np.all(np.isfinite(root)):
            raise ValidationError("root_positions contain NaN or inf")
        norms = np.linalg.norm(rot, axis=-1)
        if np.max(np.abs(norms - 1.0)) > 1e-4:
            raise ValidationError(f"rotations must be unit quaternions (largest |norm - 1| = {np.max(np.abs(norms - 1.0)):.3g})")
        if self.joint_translations is not None:
            tr = _frozen(self.joint_translations)
            if tr.shape != (T, J, 3):
                raise ValidationError(f"joint_translations must have shape ({T}, {J}, 3), got {tr.shape}")
            if not np.all(np.isfinite(tr)):
                raise ValidationError("joint_translations contain NaN or inf")
            object.__setattr__(self, "joint_translations", tr)
        object.__setattr__(self, "rotations", rot)
        object.__setattr__(self, "root_positions", root)
        object.__setattr__(self, "name", str(self.name))
        object.__setattr__(self, "meta", dict(self.meta))

    @property
    def num_frames(self) -> int:
        return self.rotations.shape[0]

    @property
    def duration(self) -> float:
        """Seconds: ``num_frames / fps``."""
        return self.num_frames / self.fps

    def local_translations(self) -> np.ndarray:
        """(T, J, 3) each joint's translation in its parent's frame (root: its world position)."""
        if self.joint_translations is not None:
            tr = np.array(self.joint_translations)
        else:
            tr = np.broadcast_to(self.skeleton.offsets, (self.num_frames, self.skeleton.num_joints, 3)).copy()
        tr[:, 0] = self.root_positions
        return tr

    def slice(self, start: int = 0, stop: int | None = None) -> "Motion":
        """Frames ``start:stop`` as a new Motion."""
        stop = self.num_frames if stop is None else stop
        if not 0 <= start < stop <= self.num_frames:
            raise ValidationError(f"frame range {start}:{stop} is outside 0:{self.num_frames} or empty")
        tr = None if self.joint_translations is None else self.joint_translations[start:stop]
        return Motion(self.skeleton, self.fps, self.rotations[start:stop], self.root_positions[start:stop], self.name, self.meta, tr)

    def replace(self, **changes) -> "Motion":
        """A copy with some fields changed (validated like a new Motion)."""
        return dataclasses.replace(self, **changes)


@dataclass(frozen=True, eq=False)
class PositionBatch:
    """Joint positions produced by a generator; IK turns them into Motions.

    Attributes:
        positions: (N, T, J, 3) float64 meters, world frame (+Y up, facing +Z at frame 0).
        skeleton: the skeleton whose joints these are (the 19 feature joints; its offsets are the rest
            geometry the generator was trained with).
        fps: frames per second.
        seeds: (N,) int64, the seed of each clip (clip i is reproducible from seeds[i]).
        generator: the generator's name (``"wgan-gp"``, ``"vrnn"``, ``"genmm"``, ...).
        meta: provenance (checkpoint SHA-256, config, ...).
        contacts: optional (N, T, 4) bool foot contacts of LeftFoot, LeftToeBase, RightFoot, RightToeBase
            (``motiongen.ik.feet.FOOT_JOINTS``) where the generator knows them (the example-based one
            takes them from the real patches); the exporter then pins exactly these.
        hands: optional (N, T, 2, 4) xyzw: each hand's turn relative to its forearm (LeftHand, RightHand:
            their local rotations on the export skeleton, whose rest frames are the world's), where the
            generator knows them (the example-based one takes them from the real takes). Positions of
            the 19 joints end at the wrists and cannot show a hand's orientation.
    """

    positions: np.ndarray
    skeleton: Skeleton
    fps: float
    seeds: np.ndarray
    generator: str = "unknown"
    meta: dict[str, Any] = field(default_factory=dict)
    contacts: np.ndarray | None = None
    hands: np.ndarray | None = None

    def __post_init__(self):
        pos = _frozen(self.positions)
        J = self.skeleton.num_joints
        if pos.ndim != 4 or pos.shape[2:] != (J, 3):
            raise ValidationError(f"positions must have shape (N, T, {J}, 3), got {pos.shape}")
        if pos.shape[0] == 0 or pos.shape[1] == 0:
            raise ValidationError(f"a PositionBatch needs at least one clip and one frame, got {pos.shape}")
        if not np.all(np.isfinite(pos)):
            raise ValidationError("positions contain NaN or inf")
        seeds = np.array(self.seeds, dtype=np.int64, copy=True).reshape(-1)
        if seeds.shape != (pos.shape[0],):
            raise ValidationError(f"seeds must have shape ({pos.shape[0]},), got {seeds.shape}")
        seeds.setflags(write=False)
        object.__setattr__(self, "positions", pos)
        object.__setattr__(self, "seeds", seeds)
        object.__setattr__(self, "fps", _check_fps(self.fps))
        object.__setattr__(self, "meta", dict(self.meta))
        if self.contacts is not None:
            c = np.array(self.contacts, dtype=bool, copy=True)
            if c.shape != pos.shape[:2] + (4,):
                raise ValidationError(f"contacts must have shape {pos.shape[:2] + (4,)}, got {c.shape}")
            c.setflags(write=False)
            object.__setattr__(self, "contacts", c)
        if self.hands is not None:
            h = np.array(self.hands, dtype=np.float64, copy=True)
            if h.shape != pos.shape[:2] + (2, 4) or not np.all(np.isfinite(h)):
                raise ValidationError(f"hands must be finite with shape {pos.shape[:2] + (2, 4)}, got {h.shape}")
            h.setflags(write=False)
            object.__setattr__(self, "hands", h)

    def __len__(self) -> int:
        return self.positions.shape[0]

    @property
    def num_frames(self) -> int:
        return self.positions.shape[1]
