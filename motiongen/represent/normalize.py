"""Z-score standardization and windowing of feature sequences."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from motiongen.errors import ValidationError

# Features whose spread over the training data is below this are left unscaled (std set to 1),
# so a constant column does not blow up.
MIN_STD = 1e-6


@dataclass(frozen=True, eq=False)
class Normalizer:
    """Per-feature z-score: ``(x - mean) / std``. mean, std: (F,) float64, fitted on the training split."""

    mean: np.ndarray
    std: np.ndarray

    def __post_init__(self):
        mean = np.asarray(self.mean, dtype=np.float64)
        std = np.asarray(self.std, dtype=np.float64)
        if mean.ndim != 1 or std.shape != mean.shape:
            raise ValidationError(f"mean and std must be 1-D of equal length, got {mean.shape} and {std.shape}")
        if not (np.all(np.isfinite(mean)) and np.all(np.isfinite(std)) and np.all(std > 0)):
            raise ValidationError("normalizer statistics must be finite with std > 0")
        object.__setattr__(self, "mean", mean)
        object.__setattr__(self, "std", std)

    @classmethod
    def fit(cls, data: np.ndarray) -> "Normalizer":
        """Fit on data (..., F) (all leading dimensions pooled)."""
        flat = np.asarray(data, dtype=np.float64).reshape(-1, np.shape(data)[-1])
        if flat.shape[0] < 2:
            raise ValidationError("need at least two frames to fit a normalizer")
        std = flat.std(axis=0)
        return cls(flat.mean(axis=0), np.where(std < MIN_STD, 1.0, std))

    def normalize(self, x):
        return (np.asarray(x, dtype=np.float64) - self.mean) / self.std

    def denormalize(self, z):
        return np.asarray(z, dtype=np.float64) * self.std + self.mean

    def to_dict(self) -> dict:
        return {"mean": self.mean.tolist(), "std": self.std.tolist()}

    @classmethod
    def from_dict(cls, d: dict) -> "Normalizer":
        return cls(np.asarray(d["mean"]), np.asarray(d["std"]))


def window_starts(num_frames: int, length: int, hop: int) -> np.ndarray:
    """Start frames of the windows of ``length`` every ``hop`` that fit in ``num_frames``."""
    if length <= 0 or hop <= 0:
        raise ValidationError("window length and hop must be positive")
    if num_frames < length:
        return np.zeros(0, dtype=np.int64)
    return np.arange(0, num_frames - length + 1, hop, dtype=np.int64)


def cut_windows(sequence: np.ndarray, length: int, hop: int) -> np.ndarray:
    """(T, F) -> (N, length, F) windows every ``hop`` frames (a view-free copy)."""
    starts = window_starts(sequence.shape[0], length, hop)
    if starts.size == 0:
        return np.zeros((0, length) + sequence.shape[1:], dtype=sequence.dtype)
    return np.stack([sequence[s:s + length] for s in starts])
