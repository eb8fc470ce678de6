"""The novelty filter: is a generated clip nearer to some training window than held-out real motion is?

Similarity is :func:`motiongen.represent.similarity.pose_sequence_vectors` (the whole 4-s motion,
root path included, relative to its first frame's position and heading), the distance is Euclidean,
and the reference is every ``window``-frame window (every ``hop`` frames) of the bank's trials. The
threshold comes from the training data alone: the 5th percentile of each bank window's distance to
the windows of *other* trials (leave one trial out), i.e. how near real motion that is not a copy
typically comes to the rest of the data. The eval's copy test uses the same similarity with the
held-out test windows (EVALUATION.md).

Search: PCA codes of the windows (``dims``) give lower bounds of the true distances (a projection
never lengthens a vector); only windows whose bound is under the threshold are measured exactly, so
the decision is exact and costs about one small matrix product per clip.
"""

from __future__ import annotations

import numpy as np
import torch

from motiongen.represent.similarity import pose_sequence_vectors

WINDOW = 120
HOP = 3
CLIP_HOP = 120     # a longer clip is checked window by window (back to back, and its last window)
# Clips up to 8 s are checked; longer ones rely on the verbatim-run guard: with more windows nearly every
# clip has one close window, and remaking a whole long clip for it made 16-s clips 4x slower and no
# better (benchmarks/genmm_synthesis.py).
MAX_CHECKED = 240
#: the frame stride of pose_sequence_vectors (its default): the bank windows' vectors keep every STRIDE-th frame
STRIDE = 4


class NoveltyIndex:
    """Pose-sequence vectors of the bank's windows, PCA-coded for the screen."""

    def __init__(self, trial_positions: list[np.ndarray], *, window: int = WINDOW, hop: int = HOP, dims: int = 96,
                 mean: np.ndarray | None = None, basis: np.ndarray | None = None, codes: np.ndarray | None = None):
        """``mean``/``basis``: the PCA of a previous build (the checkpoint keeps it), else fitted here; ``codes``
        (windows, dims) float32: the windows' codes a previous build with that PCA stored (genmm/stored_index.py),
        used where they fit (``codes_stored`` says whether they were), else computed (the same numbers)."""
        self.codes_stored = False
        self.window = int(window)
        starts = [(k, s) for k, p in enumerate(trial_positions) for s in range(0, len(p) - window + 1, hop)]
        self.trial = np.array([k for k, _ in starts], dtype=np.int64)
        self.start = np.array([s for _, s in starts], dtype=np.int64)
        self.positions = [np.asarray(p, dtype=np.float32) for p in trial_positions]
        if not starts:
            self.mean = np.zeros(1)
            self.basis = np.zeros((1, 0))
            self.codes = torch.zeros((0, 0))
            return
        fitted = basis is not None      # stored codes are of the given PCA only
        if basis is None:
            pick = np.linspace(0, len(starts) - 1, min(len(starts), 6000)).astype(np.int64)
            x = self._vectors(pick)
            mean = x.mean(axis=0)
            _, _, vt = np.linalg.svd(x - mean, full_matrices=False)
            basis = vt[:dims].T                                    # (D, dims) orthonormal columns
        self.mean, self.basis = np.asarray(mean, dtype=np.float64), np.asarray(basis, dtype=np.float64)
        if fitted and codes is not None and codes.shape == (len(starts), self.basis.shape[1]) and codes.dtype == np.float32:
            self.codes = torch.from_numpy(np.ascontiguousarray(codes))
            self.codes_stored = True
            return
        self.codes = torch.cat([torch.from_numpy(((self._vectors(part) - self.mean) @ self.basis).astype(np.float32))
                                for part in np.array_split(np.arange(len(starts)), max(1, len(starts) // 2048))])

    def _vectors(self, idx: np.ndarray, chunk: int = 2048) -> np.ndarray:
        # only the frames the vectors keep (every STRIDE-th, the first included) are gathered: the same vectors as
        # pose_sequence_vectors of the whole windows, at a quarter of the copying (a 16x bank's first use)
        out = []
        for s in range(0, len(idx), chunk):
            w = np.stack([self.positions[self.trial[i]][self.start[i]:self.start[i] + self.window:STRIDE] for i in idx[s:s + chunk]])
            out.append(pose_sequence_vectors(w, stride=1))
        return np.concatenate(out)

    def nearest(self, clips: np.ndarray, threshold: float, exclude_trial: np.ndarray | None = None) -> np.ndarray:
        """(N,) distance of each ``window``-frame clip (N, window, 19, 3) to its nearest bank window, where
        that is below ``threshold``; ``inf`` where no window is (the screen proved it)."""
        out = np.full(len(clips), np.inf)
        if len(self.trial) == 0 or len(clips) == 0:
            return out
        vec = pose_sequence_vectors(clips)
        q = torch.from_numpy(((vec - self.mean) @ self.basis).astype(np.float32))
        bound2 = (q * q).sum(1)[:, None] + (self.codes * self.codes).sum(1)[None, :] - 2.0 * q @ self.codes.T
        # float32 rounding can make a bound a little too large: screen with a 1e-3 relative margin
        cand = (bound2 < (threshold * (1 + 1e-3)) ** 2).numpy()
        if exclude_trial is not None:
            cand &= self.trial[None, :] != np.asarray(exclude_trial)[:, None]
        for n in np.nonzero(cand.any(axis=1))[0]:
            idx = np.nonzero(cand[n])[0]
            d = np.sqrt(((self._vectors(idx) - vec[n]) ** 2).sum(axis=1))
            if d.min() < threshold:
                out[n] = float(d.min())
        return out

    def any_within(self, clips: np.ndarray, threshold: float, chunk: int = 64) -> np.ndarray:
        """(N,) bool: some bank window is nearer than ``threshold`` to each ``window``-frame clip. Exact,
        like :meth:`nearest`, but it measures the screened windows in order of their lower bound and
        stops at the first one under the threshold."""
        out = np.zeros(len(clips), dtype=bool)
        if len(self.trial) == 0 or len(clips) == 0:
            return out
        vec = pose_sequence_vectors(clips)
        q = torch.from_numpy(((vec - self.mean) @ self.basis).astype(np.float32))
        bound2 = ((q * q).sum(1)[:, None] + (self.codes * self.codes).sum(1)[None, :] - 2.0 * q @ self.codes.T).numpy()
        limit = (threshold * (1 + 1e-3)) ** 2
        for n in range(len(clips)):
            idx = np.nonzero(bound2[n] < limit)[0]
            idx = idx[np.argsort(bound2[n, idx], kind="stable")]
            for s in range(0, len(idx), chunk):
                d2 = ((self._vectors(idx[s:s + chunk]) - vec[n]) ** 2).sum(axis=1)
                if np.any(d2 < threshold ** 2):
                    out[n] = True
                    break
        return out

    def is_copy(self, clips: np.ndarray, threshold: float) -> np.ndarray:
        """(N,) bool: some ``window``-frame window (every CLIP_HOP frames) of a clip (N, T, 19, 3) is nearer
        than ``threshold`` to a bank window. Clips shorter than a window or longer than MAX_CHECKED frames
        are not checked (False)."""
        N, T = clips.shape[:2]
        out = np.zeros(N, dtype=bool)
        if T < self.window or T > MAX_CHECKED:
            return out
        starts = sorted(set(range(0, T - self.window + 1, CLIP_HOP)) | {T - self.window})
        for s in starts:
            todo = np.nonzero(~out)[0]
            if todo.size == 0:
                break
            out[todo] = self.any_within(clips[todo, s:s + self.window], threshold)
        return out

    def leave_one_trial_out(self, percentile: float = 5.0, sample: int = 4000) -> float:
        """The ``percentile`` of bank windows' distance to the nearest window of another trial (an evenly
        spaced ``sample`` of windows), in meters: the threshold the filter uses."""
        pick = np.linspace(0, len(self.trial) - 1, min(sample, len(self.trial))).astype(np.int64)
        clips = np.stack([self.positions[self.trial[i]][self.start[i]:self.start[i] + self.window] for i in pick])
        d = np.empty(len(pick))
        big = 1e3
        for s in range(0, len(pick), 512):
            part = slice(s, s + 512)
            # exact nearest (threshold large: the screen admits everything under it; chunked for memory)
            d[part] = self._nearest_exact(clips[part], self.trial[pick[part]], big)
        return float(np.percentile(d, percentile))

    def _nearest_exact(self, clips, exclude_trial, cap: float, k: int = 32) -> np.ndarray:
        """Nearest distance to windows of other trials: the k best PCA bounds, then exact."""
        vec = pose_sequence_vectors(clips)
        q = torch.from_numpy(((vec - self.mean) @ self.basis).astype(np.float32))
        bound2 = (q * q).sum(1)[:, None] + (self.codes * self.codes).sum(1)[None, :] - 2.0 * q @ self.codes.T
        same = torch.from_numpy(self.trial[None, :] == np.asarray(exclude_trial)[:, None])
        bound2[same] = float("inf")
        idx = torch.topk(bound2, k, dim=1, largest=False).indices.numpy()
        out = np.empty(len(clips))
        for n in range(len(clips)):
            out[n] = min(cap, float(np.sqrt(((self._vectors(idx[n]) - vec[n]) ** 2).sum(axis=1)).min()))
        return out
