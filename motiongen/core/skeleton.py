"""The rigid skeleton: joint names, parents and rest offsets."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from motiongen.errors import ValidationError


def _frozen_array(value, dtype, name: str) -> np.ndarray:
    arr = np.array(value, dtype=dtype, copy=True)
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True, eq=False)
class Skeleton:
    """A joint hierarchy with rest offsets.

    Attributes:
        names: unique joint names, parents before children, root at index 0.
        parents: (J,) int; ``parents[0] == -1`` and ``parents[j] < j`` for every other joint.
        offsets: (J, 3) float64 meters; joint j's rest position in its parent's frame. The rest pose has
            every joint frame aligned with the world axes (docs/architecture.md §2), so offsets carry all the geometry.
            ``offsets[0]`` is the root's rest position (usually 0; the animated root translation
            replaces it).
    """

    names: tuple[str, ...]
    parents: np.ndarray
    offsets: np.ndarray

    def __post_init__(self):
        names = tuple(str(n) for n in self.names)
        parents = _frozen_array(self.parents, np.int64, "parents")
        offsets = _frozen_array(self.offsets, np.float64, "offsets")
        object.__setattr__(self, "names", names)
        object.__setattr__(self, "parents", parents)
        object.__setattr__(self, "offsets", offsets)
        J = len(names)
        if J == 0:
            raise ValidationError("a Skeleton needs at least one joint")
        if len(set(names)) != J:
            dupes = sorted({n for n in names if names.count(n) > 1})
            raise ValidationError(f"joint names must be unique; repeated: {dupes}")
        if any(not n for n in names):
            raise ValidationError("joint names must not be empty")
        if parents.shape != (J,):
            raise ValidationError(f"parents must have shape ({J},), got {parents.shape}")
        if offsets.shape != (J, 3):
            raise ValidationError(f"offsets must have shape ({J}, 3), got {offsets.shape}")
        if parents[0] != -1:
            raise ValidationError(f"the root (joint 0, {names[0]!r}) must have parent -1, got {parents[0]}")
        for j in range(1, J):
            if not 0 <= parents[j] < j:
                raise ValidationError(
                    f"joint {j} ({names[j]!r}) has parent {parents[j]}; parents must come before children"
                )
        if not np.all(np.isfinite(offsets)):
            raise ValidationError("offsets must be finite")

    @property
    def num_joints(self) -> int:
        return len(self.names)

    def index(self, name: str) -> int:
        """Index of joint ``name``; raises ValidationError listing the known names."""
        try:
            return self.names.index(name)
        except ValueError:
            raise ValidationError(f"unknown joint {name!r}; this skeleton has {list(self.names)}") from None

    def children(self, j: int) -> list[int]:
        return [int(c) for c in np.nonzero(self.parents == j)[0]]

    def bone_lengths(self) -> np.ndarray:
        """(J,) distance of each joint from its parent at rest (meters); 0 for the root."""
        lengths = np.linalg.norm(self.offsets, axis=-1)
        lengths[0] = 0.0
        return lengths

    def rest_positions(self) -> np.ndarray:
        """(J, 3) world positions of the rest pose with the root at ``offsets[0]``."""
        pos = np.zeros((self.num_joints, 3))
        pos[0] = self.offsets[0]
        for j in range(1, self.num_joints):
            pos[j] = pos[self.parents[j]] + self.offsets[j]
        return pos

    def subset(self, keep: list[int]) -> "Skeleton":
        """The skeleton of the joints ``keep`` (which must contain the root and be closed under parents)."""
        keep = sorted(set(int(k) for k in keep))
        where = {old: new for new, old in enumerate(keep)}
        if keep[0] != 0:
            raise ValidationError("a subset must keep the root")
        parents = []
        for old in keep:
            p = int(self.parents[old])
            if p != -1 and p not in where:
                raise ValidationError(f"joint {self.names[old]!r} is kept but its parent {self.names[p]!r} is not")
            parents.append(-1 if p == -1 else where[p])
        return Skeleton(tuple(self.names[k] for k in keep), np.array(parents), self.offsets[keep])

    def with_offsets(self, offsets) -> "Skeleton":
        return Skeleton(self.names, self.parents, offsets)

    def __eq__(self, other) -> bool:
        if not isinstance(other, Skeleton):
            return NotImplemented
        return (
            self.names == other.names
            and np.array_equal(self.parents, other.parents)
            and np.array_equal(self.offsets, other.offsets)
        )

    def __hash__(self):
        return hash((self.names, self.parents.tobytes(), self.offsets.tobytes()))

    def to_dict(self) -> dict:
        """Plain-Python form (lists), for checkpoints and JSON."""
        return {"names": list(self.names), "parents": self.parents.tolist(), "offsets": self.offsets.tolist()}

    @classmethod
    def from_dict(cls, d: dict) -> "Skeleton":
        try:
            return cls(tuple(d["names"]), np.asarray(d["parents"]), np.asarray(d["offsets"], dtype=np.float64))
        except KeyError as e:
            raise ValidationError(f"skeleton dict is missing the key {e.args[0]!r}") from None
