"""Coarse-to-fine patch nearest-neighbour synthesis over an exemplar bank (after GenMM, Li et al. 2023).

Shapes: a *sequence* is (T, F) frames in the matching space (z-scored features times block weights,
see :mod:`motiongen.models.genmm.bank`); a *patch* is ``p`` consecutive frames, flattened (p·F).

The method, per clip of T frames:

1. **Pyramid.** Level l runs at ``factors[l]`` of the clip's rate (coarsest ``coarse_ratio``, then
   ``/ pyramid_factor`` per level up to 1): the clip has ``L_l = round(T · factors[l])`` frames and
   every exemplar trial is linearly resampled by the same factor. The coarsest level is relative to
   the *requested* length, so a patch there always spans ``p / coarse_ratio`` clip frames.
2. **Initial collage** (coarsest level): a random segment of about ``segment_seconds`` from a random
   trial; each next segment continues a trial whose patch best matches the collage's last patch
   (one of the ``transition_candidates`` best, never the same trial), so the clip starts as a
   plausible chain of different real motions.
3. **Match and blend**, ``steps_per_level`` times per level: every overlapping patch of the clip is
   replaced by its nearest bank patch, and overlapping patches are averaged frame by frame. The
   coarsest level searches the whole bank (PCA codes, then exact re-ranking); finer levels search the
   neighbourhood of the sources already chosen (the sources of the queries within
   ``propagate_radius``, shifted to this query and by ``-jitter..jitter`` frames), which is where a
   full search lands anyway once the coarse structure is fixed, at a thousandth of the cost.
4. Upsample (linear) to the next level; the finest level's result is the clip.

Determinism: a clip depends only on its own seed and options, never on the batch it is made with.
The coarse search compares *integer* PCA codes whose dot products are exact in float32 whatever the
summation order (|code| ≤ 255, 32 dims: every partial sum is an integer below 2^24), ties broken by
bank index; exact distances are per-clip elementwise float64 sums. So thread counts, BLAS blocking
and batch shapes cannot change a choice.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from motiongen.errors import ValidationError

TIE_MARGIN = 8    # extra places fetched so that a group tied at the k-th score is taken whole
CLOSE_CANDIDATES = 512   # transitions compared for a loop's closing piece
TRANSITION_POOL = 512    # transitions fetched per collage step (the draw is among the best few of the fresh ones)
RECENT_TAKES = 8         # a transition does not go back to the takes of the last this many pieces (when it can)
CODE_LIMIT = 255  # |integer code| bound: with 32 dims, 2 q.b - |b|^2 stays below 2^23 (exact in float32)


def level_factors(coarse_ratio: float, pyramid_factor: float) -> list[float]:
    """Rate factors of the pyramid levels, coarsest first, ending at 1.0."""
    out = [float(coarse_ratio)]
    while out[-1] < 1.0 - 1e-9:
        out.append(min(1.0, out[-1] / pyramid_factor))
    return out


def resample_linear(x: np.ndarray, n: int) -> np.ndarray:
    """Linear resampling along axis -2 from T to n frames (end frames kept: align-corners)."""
    T = x.shape[-2]
    if T == n:
        return np.array(x, dtype=np.float64, copy=True)
    if T == 1:
        return np.repeat(x, n, axis=-2).astype(np.float64)
    t = np.linspace(0.0, T - 1.0, n)
    i0 = np.minimum(np.floor(t).astype(np.int64), T - 2)
    w = (t - i0)[:, None]
    return (1.0 - w) * x[..., i0, :] + w * x[..., i0 + 1, :]


def unfold(x: np.ndarray, p: int) -> np.ndarray:
    """(N, L, F) -> (N, L-p+1, p, F) overlapping patches (a view-free copy)."""
    idx = np.arange(x.shape[1] - p + 1)[:, None] + np.arange(p)[None, :]
    return x[:, idx]


def resample_periodic(x: np.ndarray, n: int) -> np.ndarray:
    """Linear resampling along axis -2 of a *cyclic* sequence from T to n frames (frame T is frame 0)."""
    T = x.shape[-2]
    if T == n:
        return np.array(x, dtype=np.float64, copy=True)
    t = np.arange(n) * (T / n)
    i0 = np.floor(t).astype(np.int64) % T
    w = (t - np.floor(t))[:, None]
    return (1.0 - w) * x[..., i0, :] + w * x[..., (i0 + 1) % T, :]


def unfold_cyclic(x: np.ndarray, p: int) -> np.ndarray:
    """(N, L, F) cyclic -> (N, L, p, F): the patch starting at every frame, wrapping past the end."""
    L = x.shape[1]
    idx = (np.arange(L)[:, None] + np.arange(p)[None, :]) % L
    return x[:, idx]


def fold_cyclic(patches: np.ndarray) -> np.ndarray:
    """Average the wrapping patches (N, L, p, F) of :func:`unfold_cyclic` back into (N, L, F)."""
    N, L, p, F = patches.shape
    out = np.zeros((N, L, F))
    for k in range(p):
        out += np.roll(patches[:, :, k], k, axis=1)   # patch i's frame k is clip frame i + k
    return out / p


@dataclass
class Level:
    """The bank at one pyramid level: trials resampled by ``factor``, and the valid patch starts.

    frames: (Nf, F) float32 matching-space frames of every trial, concatenated.
    offsets: (K+1,) first frame of each trial in ``frames``; lengths (K,) frames per trial.
    patch_offsets: (K+1,) first patch index of each trial; a patch index b is trial k's local start
    ``b - patch_offsets[k]`` (trials shorter than a patch have no patches).
    """

    factor: float
    frames: np.ndarray
    offsets: np.ndarray
    lengths: np.ndarray
    patch_offsets: np.ndarray
    patch: int
    detail: np.ndarray | None = None    # (Nf, F) float32 high_pass of ``frames`` (the finest level, with detail_sigma)

    @property
    def num_patches(self) -> int:
        return int(self.patch_offsets[-1])

    def patch_trial(self, b: np.ndarray) -> np.ndarray:
        return np.searchsorted(self.patch_offsets, b, side="right") - 1

    def patch_start_frame(self, b: np.ndarray) -> np.ndarray:
        k = self.patch_trial(b)
        return self.offsets[k] + (b - self.patch_offsets[k])

    def gather(self, b: np.ndarray) -> np.ndarray:
        """Patches (..., p, F) of patch indices b (...)."""
        start = self.patch_start_frame(b)
        return self.frames[start[..., None] + np.arange(self.patch)]

    def gather_detail(self, b: np.ndarray) -> np.ndarray:
        """The :attr:`detail` patches (..., p, F) of patch indices b (...)."""
        start = self.patch_start_frame(b)
        return self.detail[start[..., None] + np.arange(self.patch)]


def build_level(trials: list[np.ndarray], factor: float, patch: int) -> Level:
    lengths = np.array([max(1, int(round(len(t) * factor))) for t in trials], dtype=np.int64)
    offsets = np.concatenate([[0], np.cumsum(lengths)])
    # float32: the exact distances are memory-bound, and matching needs no more precision. Each trial is resampled
    # in float64 and cast straight into its rows (the numbers of concatenating, then casting; a 16x bank's start
    # spent 1.5 s on that copy)
    frames = np.empty((int(offsets[-1]), trials[0].shape[1]), dtype=np.float32)
    for t, a, b in zip(trials, offsets[:-1], offsets[1:]):
        frames[a:b] = t if b - a == len(t) else resample_linear(t, int(b - a))
    npatch = np.maximum(lengths - patch + 1, 0)
    return Level(factor, frames, offsets, lengths, np.concatenate([[0], np.cumsum(npatch)]), patch)


@dataclass
class CodeIndex:
    """Integer PCA codes of every patch of a level, for the exact-arithmetic full search."""

    mean: np.ndarray      # (p·F,)
    basis: np.ndarray     # (p·F, D) float64, orthonormal columns
    scale: float          # code = round((patch - mean) @ basis * scale), clipped to +-CODE_LIMIT
    augmented: np.ndarray     # (B, D+1) float32 integers: the codes and -|code|^2, for the score matmul
    lists: "CodeLists | None" = None   # a large bank's clusters of codes (:func:`build_lists`); None: exhaustive search

    def encode(self, patches: np.ndarray) -> np.ndarray:
        """(M, p·F) float64 -> (M, D) integer-valued float64 codes."""
        c = np.rint((patches - self.mean) @ self.basis * self.scale)
        return np.clip(c, -CODE_LIMIT, CODE_LIMIT)


def fit_basis(level: Level, dims: int, max_patches: int = 20000) -> tuple[np.ndarray, np.ndarray]:
    """PCA of a level's patches: (mean (p·F,), basis (p·F, dims)), from an evenly spaced subset."""
    B = level.num_patches
    pick = np.linspace(0, B - 1, min(B, max_patches)).astype(np.int64)
    X = level.gather(pick).reshape(len(pick), -1)
    mean = X.mean(axis=0)
    cov = (X - mean).T @ (X - mean) / len(X)
    w, v = np.linalg.eigh(cov)
    basis = v[:, ::-1][:, :dims]
    # a fixed sign per component (largest entry positive) so the basis is reproducible
    basis = basis * np.where(basis[np.abs(basis).argmax(axis=0), np.arange(basis.shape[1])] < 0, -1.0, 1.0)
    return mean, basis


def build_codes(level: Level, mean: np.ndarray, basis: np.ndarray) -> CodeIndex:
    p, F = level.patch, level.frames.shape[1]
    B = level.num_patches
    start = level.patch_start_frame(np.arange(B))
    # (patch - mean) @ basis without materialising the patches: a sum over the patch's frames
    raw = -np.broadcast_to(mean @ basis, (B, basis.shape[1])).copy()
    Wk = basis.reshape(p, F, -1)
    for k in range(p):
        raw += level.frames[start + k] @ Wk[k]
    scale = CODE_LIMIT / max(float(np.abs(raw).max()), 1e-12)
    codes = np.clip(np.rint(raw * scale), -CODE_LIMIT, CODE_LIMIT)
    augmented = np.concatenate([codes, -(codes.astype(np.int64) ** 2).sum(1, keepdims=True)], axis=1)
    return CodeIndex(mean, basis, scale, np.ascontiguousarray(augmented, dtype=np.float32))


#: coarsest-level patches up to which the full search stays exhaustive (the shipped bank has ~19,000); a larger bank's
#: codes are clustered (:func:`build_lists`) and searched list by list (:func:`_listed_search`)
EXHAUSTIVE_MAX = 65536
#: lists probed per query at least (the nearest centroids first), and more until the probed lists hold
#: LIST_FACTOR times the candidates asked for (after the kind and trial exclusions)
LIST_PROBE = 6
LIST_FACTOR = 4


@dataclass
class CodeLists:
    """A large bank's integer codes clustered around integer centroids (k-means in exact arithmetic).

    centroids: (C, D+1) float32: the integer centroids and -|c|^2 (scores 2 q.c - |c|^2 exact, as the codes');
    members: (B,) patch indices sorted by list (ascending within each); starts (C+1,) each list's first slot."""

    centroids: np.ndarray
    members: np.ndarray
    starts: np.ndarray
    codes: np.ndarray        # (B, D+1) the augmented codes in list order (a list is one contiguous block)
    trials: np.ndarray       # (B,) each member's trial, in list order


def _nearest_centroid(codes: np.ndarray, cent_aug: np.ndarray, block: int = 16384) -> np.ndarray:
    """(B,) the centroid of the best exact score for integer codes (B, D) (ties: the lowest centroid)."""
    out = np.empty(codes.shape[0], dtype=np.int64)
    for s in range(0, codes.shape[0], block):
        q = codes[s:s + block]
        qa = np.concatenate([2.0 * q, np.ones((len(q), 1), dtype=np.float32)], axis=1)
        out[s:s + block] = np.argmax(qa @ cent_aug.T, axis=1)     # exact integers: the first maximum is the lowest index
    return out


def _augment(cent: np.ndarray) -> np.ndarray:
    return np.concatenate([cent, -(cent.astype(np.int64) ** 2).sum(1, keepdims=True)], axis=1).astype(np.float32)


def build_lists(augmented: np.ndarray, patch_trial: np.ndarray, n_lists: int | None = None, iterations: int = 6,
                sample: int = 65536) -> CodeLists:
    """:class:`CodeLists` of integer codes (B, D) float32: about sqrt(B) lists, k-means from evenly spaced codes on
    an evenly spaced sample (integer centroids: every score is an exact integer, so the lists are the same on any
    BLAS and thread count), then every code in its nearest list."""
    codes = np.ascontiguousarray(augmented[:, :-1], dtype=np.float32)
    B, D = codes.shape
    C = int(n_lists or np.clip(round(np.sqrt(B)), 16, 4096))
    C = max(1, min(C, B))
    cent = codes[np.linspace(0, B - 1, C).astype(np.int64)].astype(np.float64)
    train = codes[np.linspace(0, B - 1, min(B, sample)).astype(np.int64)]
    for _ in range(iterations):
        a = _nearest_centroid(train, _augment(cent))
        order = np.argsort(a, kind="stable")
        used, first = np.unique(a[order], return_index=True)
        sums = np.add.reduceat(train[order].astype(np.float64), first, axis=0)     # integer sums: exact
        cent[used] = np.rint(sums / np.diff(np.r_[first, len(order)])[:, None])
    a = _nearest_centroid(codes, _augment(cent))
    members = np.argsort(a, kind="stable")
    starts = np.searchsorted(a[members], np.arange(C + 1))
    return CodeLists(_augment(cent), members.astype(np.int64), starts.astype(np.int64),
                     np.ascontiguousarray(augmented[members], dtype=np.float32), np.asarray(patch_trial)[members])


def index_arrays(index: CodeIndex) -> dict[str, np.ndarray]:
    """The built parts of a coarse index as plain integer arrays (the stored index, genmm/stored_index.py):
    ``codes`` (B, D) int16 (|code| <= CODE_LIMIT), ``scale`` () float64; a clustered bank's ``centroids`` (C, D)
    int16, ``members`` (B,) and ``starts`` (C+1,) int64. :func:`index_from_arrays` rebuilds the same index."""
    out = {"codes": index.augmented[:, :-1].astype(np.int16), "scale": np.array(index.scale, dtype=np.float64)}
    if index.lists is not None:
        L = index.lists
        out.update(centroids=L.centroids[:, :-1].astype(np.int16), members=L.members, starts=L.starts)
    return out


def index_from_arrays(arrays: dict[str, np.ndarray], mean: np.ndarray, basis: np.ndarray, patch_trial: np.ndarray,
                      listed: bool) -> CodeIndex:
    """The :class:`CodeIndex` of :func:`index_arrays`' output for the level whose patches' trials are ``patch_trial``
    (B,); ``listed``: whether this bank is searched by lists (over EXHAUSTIVE_MAX patches). The same float32
    arrays as :func:`build_codes` and :func:`build_lists` give (integers, exact); ValidationError where the arrays do
    not fit the level (the caller builds the index instead)."""
    codes = np.asarray(arrays.get("codes"))
    B, D = len(patch_trial), basis.shape[1]
    if codes.shape != (B, D) or codes.dtype != np.int16 or np.abs(codes.astype(np.int32)).max(initial=0) > CODE_LIMIT:
        raise ValidationError(f"stored coarse codes {codes.shape} {codes.dtype} do not fit the bank's ({B}, {D}) patches")
    index = CodeIndex(mean, basis, float(arrays["scale"]), _augment(codes))
    if listed != ("members" in arrays):
        raise ValidationError("the stored index and the bank disagree on searching by lists")
    if listed:
        cent, members, starts = (np.asarray(arrays[k]) for k in ("centroids", "members", "starts"))
        if (cent.ndim != 2 or cent.shape[1] != D or members.shape != (B,) or starts.shape != (cent.shape[0] + 1,)
                or starts[0] != 0 or starts[-1] != B or np.any(np.diff(starts) < 0)
                or not np.array_equal(np.sort(members), np.arange(B))):
            raise ValidationError("the stored index's lists do not fit the bank's patches")
        members = members.astype(np.int64)
        index.lists = CodeLists(_augment(cent), members, starts.astype(np.int64),
                                np.ascontiguousarray(index.augmented[members]), np.asarray(patch_trial)[members])
    return index


def _listed_search(qa: np.ndarray, index: CodeIndex, B: int, k: int, kk: int, trials, excl, barred) -> np.ndarray:
    """:func:`code_search` over a clustered bank: per query, the lists of the nearest centroids (at least
    :data:`LIST_PROBE`, and until they hold LIST_FACTOR * kk usable patches, or all of them), their usable
    patches scored exactly, and the set every patch scoring at least the k-th best among them (ties by the
    lower index where more than ``kk`` tie). Per query, so a result never depends on the others asked with it."""
    L = index.lists
    C = L.centroids.shape[0]
    usable = np.ones(B, dtype=bool) if barred is None else ~barred[L.members]      # in list order
    per_list = np.add.reduceat(usable.astype(np.int64), L.starts[:-1]) * (np.diff(L.starts) > 0)
    cs = (qa @ L.centroids.T).astype(np.float64) * C - np.arange(C)[None, :]       # exact: distinct keys
    ranks = np.argsort(-cs, axis=1)
    need = LIST_FACTOR * kk
    enough = np.cumsum(per_list[ranks], axis=1) >= need
    probes = np.maximum(LIST_PROBE, np.where(enough.any(axis=1), enough.argmax(axis=1) + 1, C))
    starts = L.starts.tolist()
    out = np.full((qa.shape[0], kk), -1, dtype=np.int64)
    for m in range(qa.shape[0]):
        n = int(probes[m])
        while True:
            spans = [(starts[c], starts[c + 1]) for c in ranks[m, :n].tolist()]
            ok = np.concatenate([usable[a:b] for a, b in spans])
            if trials is not None:
                ok &= np.concatenate([L.trials[a:b] for a, b in spans]) != excl[m]
            if int(ok.sum()) >= need or n >= C:
                break
            n = min(C, 2 * n)
        score = np.concatenate([L.codes[a:b] @ qa[m] for a, b in spans])[ok]       # exact integers
        if score.size == 0:
            continue
        cand = np.concatenate([L.members[a:b] for a, b in spans])[ok]
        key = score.astype(np.float64) * B - cand
        top = np.argpartition(-key, kk - 1)[:kk] if len(key) > kk else np.arange(len(key))
        top = top[np.argsort(-key[top])]
        sel, sc = cand[top], score[top]
        kq = min(k, len(sel))
        keep = (np.arange(len(sel)) < kq) | (sc >= sc[kq - 1])
        out[m, :len(sel)] = np.where(keep, sel, -1)
    return out


def distinct_candidates(candidates: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Candidate patch indices (M, C) (-1 = none) -> (sorted (M, C), keep (M, C) bool): each query's candidates in
    ascending order and which of them count — valid and the first of equal ones (neighbouring queries propose the
    same sources)."""
    order = np.sort(candidates, axis=1)
    keep = order >= 0
    keep[:, 1:] &= order[:, 1:] != order[:, :-1]
    return order, keep


def exact_choice(level: Level, queries: np.ndarray, candidates: np.ndarray, cols: np.ndarray | None = None,
                 weight=None) -> np.ndarray:
    """For queries (M, p, F) and candidate patch indices (M, C) (-1 = none), the nearest candidate (M,).

    Candidates are de-duplicated per query first (:func:`distinct_candidates`); squared distances are per-pair
    elementwise sums, and among equal distances the lowest patch index wins, so the choice never depends on how
    many queries are solved together. ``cols`` and ``weight`` (one per column): those columns count ``1 + weight``
    times (a path's steered choice, genmm/path.py).
    """
    M = candidates.shape[0]
    order, keep = distinct_candidates(candidates)
    rows, at = np.nonzero(keep)
    if rows.size == 0:
        raise ValidationError("no valid candidate patch for some query")
    cand = order[rows, at]
    diff = level.gather(cand)
    diff -= queries.astype(np.float32)[rows]
    np.square(diff, out=diff)
    d = diff.sum(axis=(-2, -1))
    if cols is not None:
        d = d + (diff[..., cols].sum(axis=-2) * np.asarray(weight, dtype=np.float32)).sum(axis=-1)
    return nearest_per_query(M, rows, cand, d)


def nearest_per_query(M: int, rows: np.ndarray, cand: np.ndarray, d: np.ndarray) -> np.ndarray:
    """(M,) per query the candidate with the smallest distance, then the smallest index: ``rows`` (K,) the query
    of each (query, candidate) pair, ascending, ``cand`` (K,) the candidate, ascending within a row, ``d`` (K,)
    its distance. rows ascend (np.nonzero's row-major order) and cand within a row, so the first pair of a row
    at its minimum is the lowest index there; fmin: a NaN never wins."""
    starts = np.flatnonzero(np.r_[True, rows[1:] != rows[:-1]])
    at_min = np.flatnonzero(d == np.repeat(np.fmin.reduceat(d, starts), np.diff(np.r_[starts, d.size])))
    first = at_min[np.r_[True, rows[at_min][1:] != rows[at_min][:-1]]]
    out = np.full(M, -1, dtype=np.int64)
    out[rows[first]] = cand[first]
    if np.any(out < 0):
        raise ValidationError("no valid candidate patch for some query")
    return out


def code_search(level: Level, index: CodeIndex, queries: np.ndarray, k: int, exclude_trial: np.ndarray | None = None,
                block: int = 16384, allowed: np.ndarray | None = None) -> np.ndarray:
    """The k nearest patch indices of queries (M, p, F) by integer code distance: (M, k + TIE_MARGIN), in no
    order, -1 filled.

    The score 2 q.b - |b|^2 (= |q|^2 - |q - b|^2) comes from one float32 matmul of integer codes
    augmented by a column: every partial sum is an integer below 2^24, so it is exact whatever the
    BLAS, its blocking or thread count (numpy's BLAS runs this skinny (M, 33) x (33, B) product faster
    than torch's on one core, ``benchmarks/genmm_synthesis.py`` prints both; the result is the
    same integers). The set returned is every patch scoring at least the k-th best
    score (so all of a group tied at the k-th place: the set never depends on the order topk happens
    to meet equal scores); a tie group too large for the margin is redone with the bank index as
    tie-breaker. ``exclude_trial`` (M,): a trial whose patches query m must not use (-1: none);
    ``allowed`` (B,) bool: the only patches any query may use (the requested kinds), None for all.
    A bank with :class:`CodeLists` (over :data:`EXHAUSTIVE_MAX` patches) is searched list by list instead
    (:func:`_listed_search`: the same scores, over the lists nearest each query).
    """
    M = queries.shape[0]
    q = index.encode(queries.reshape(M, -1))
    qa = np.concatenate([2.0 * q, np.ones((M, 1))], axis=1).astype(np.float32)
    B = level.num_patches
    k = min(k, B)
    kk = min(k + TIE_MARGIN, B)
    if exclude_trial is not None:
        trials = level.patch_trial(np.arange(B))
        excl = np.asarray(exclude_trial, dtype=np.int64)
    barred = None if allowed is None else ~np.asarray(allowed, dtype=bool)
    if index.lists is not None:
        return _listed_search(qa, index, B, k, kk, trials if exclude_trial is not None else None,
                              excl if exclude_trial is not None else None, barred)
    vals, idxs = [], []
    for s in range(0, B, block):
        e = min(B, s + block)
        score = qa @ index.augmented[s:e].T                               # (M, e-s) exact integers
        if exclude_trial is not None:
            score[trials[None, s:e] == excl[:, None]] = -np.inf
        if barred is not None:
            score[:, barred[s:e]] = -np.inf
        v, i = torch.topk(torch.from_numpy(score), min(kk, e - s), dim=1, largest=True, sorted=False)
        vals.append(v)
        idxs.append(i + s)
    v, pos = torch.topk(torch.cat(vals, dim=1), kk, dim=1, largest=True, sorted=True)
    idx = torch.gather(torch.cat(idxs, dim=1), 1, pos).numpy().copy()
    v = v.numpy()
    kth = v[:, k - 1:k]
    idx[(v < kth) | ~np.isfinite(v)] = -1                 # beyond the k-th score: not in the set
    if kk > k:
        overflow = np.nonzero((v[:, -1] == kth[:, 0]) & np.isfinite(kth[:, 0]))[0]   # the tie group may go on
        if overflow.size:
            redo = np.full((overflow.size, kk), -1, dtype=np.int64)
            redo[:, :k] = _exact_topk_rows(qa[overflow], index, k, None if exclude_trial is None else (trials, excl[overflow]),
                                           barred=barred)
            idx[overflow] = redo
    return idx


def _exact_topk_rows(qa: np.ndarray, index: CodeIndex, k: int, exclude, block: int = 16384, barred=None) -> np.ndarray:
    """Rows whose k-th best score ties: their k best with ties broken by the lower bank index."""
    B = index.augmented.shape[0]
    keys, idxs = [], []
    for s in range(0, B, block):
        e = min(B, s + block)
        score = (qa @ index.augmented[s:e].T).astype(np.float64)        # exact integers
        if exclude is not None:
            trials, t = exclude
            score[trials[None, s:e] == t[:, None]] = -np.inf
        if barred is not None:
            score[:, barred[s:e]] = -np.inf
        key = score * B - np.arange(s, e, dtype=np.float64)[None, :]    # exact: |score| < 2^24, B < 2^29
        val, ind = torch.topk(torch.from_numpy(key), min(k, e - s), dim=1, largest=True, sorted=False)
        keys.append(val)
        idxs.append(ind + s)
    val, pos = torch.topk(torch.cat(keys, dim=1), k, dim=1, largest=True, sorted=True)
    out = torch.gather(torch.cat(idxs, dim=1), 1, pos).numpy().copy()
    out[~torch.isfinite(val).numpy()] = -1
    return out


def fold(patches: np.ndarray, length: int) -> np.ndarray:
    """Average overlapping patches (N, Q, p, F) into sequences (N, length, F), Q = length - p + 1: each
    frame is the mean of the patch frames that cover it (GenMM's blending; sharper, centre-weighted
    blends measured worse for foot skating). The finest level keeps the detail this cancels: :func:`detail_fold`."""
    N, Q, p, F = patches.shape
    out = np.zeros((N, length, F))
    count = np.zeros((length, 1))
    for k in range(p):
        out[:, k:k + Q] += patches[:, :, k]
        count[k:k + Q] += 1.0
    return out / count


def high_pass(trials_frames: np.ndarray, offsets: np.ndarray, sigma: float, channels: np.ndarray) -> np.ndarray:
    """(Nf, F) float32 detail of a level's frames: each trial (frames ``offsets[k]:offsets[k+1]``) minus its
    Gaussian-smoothed self (``sigma`` frames, mirrored at the trial's ends), in the ``channels`` (F,) bool only
    (0 elsewhere). What a frame moves beyond its trial's slow course: the accelerations that averaging
    overlapping patches from different takes cancels."""
    from scipy.ndimage import gaussian_filter1d

    out = np.zeros(trials_frames.shape, dtype=np.float32)
    cols = np.nonzero(np.asarray(channels, dtype=bool))[0]
    for a, b in zip(offsets[:-1], offsets[1:]):
        x = trials_frames[a:b][:, cols].astype(np.float64)
        out[a:b, cols] = x - gaussian_filter1d(x, sigma, axis=0, mode="mirror")
    return out


def centre_frames(patches: np.ndarray, length: int, cyclic: bool = False) -> np.ndarray:
    """(N, length, F): every clip frame read off the one patch (N, Q, p, F) centred on it (the first/last patch
    for the frames within half a patch of a non-cyclic clip's ends; a cyclic clip's patch i starts at frame i)."""
    N, Q, p, F = patches.shape
    c = p // 2
    t = np.arange(length)
    if cyclic:
        return patches[:, (t - c) % Q, c]
    q = np.clip(t - c, 0, Q - 1)
    return patches[:, q, t - q]


def detail_fold(patches: np.ndarray, details: np.ndarray, length: int, cyclic: bool = False) -> np.ndarray:
    """The mean blend of overlapping patches (N, Q, p, F) with the averaged-away detail put back (issue 23):
    ``fold(patches) - fold(details) + centre(details)``, ``details`` the patches' :func:`high_pass` frames.

    The mean of p patches from different takes keeps their slow course but cancels their accelerations
    (jitter 0.74 of real on held-out people); the slow course stays the mean, and each frame's detail is
    the one patch centred on it. Where the patches agree (a stretch of one take) it is the take itself,
    exactly as the mean is."""
    blend = fold_cyclic if cyclic else (lambda x: fold(x, length))
    return blend(patches) - blend(details) + centre_frames(details, length, cyclic)


def _tail(pieces: list[np.ndarray], p: int) -> np.ndarray:
    """The last ``p`` frames of a chain of pieces; a chain still shorter than a patch (a short first segment
    of a sequence) is padded at its start with its first frame."""
    chain = np.concatenate(pieces)
    if len(chain) < p:
        chain = np.concatenate([np.repeat(chain[:1], p - len(chain), axis=0), chain])
    return chain[-p:]


@dataclass
class Schedule:
    """What each stretch of a clip may be made from: segment ``s`` covers the clip fractions
    ``[ends[s-1], ends[s])`` and uses the bank trials ``trials[s]`` ((K,) bool, None = all).

    ``per_segment`` (a prompt's parts, made from a few takes each): the verbatim-run guard measures each
    segment on its own (:meth:`Synthesizer.segment_runs`: its longest run from one trial as a share of
    the segment, or of the motion its trials hold when that is less; the largest over the segments)
    instead of the whole clip, where one part copied whole stays under ``max_run`` of a clip of several
    parts; and the finer levels keep each query to its segment's trials where a candidate is there (the
    neighbours' sources near a boundary come from the other segment). ``attempts``: how often a clip may
    be made again (None: the synthesizer's own). Neither changes a schedule that leaves them at their
    defaults (kinds, sequences)."""

    ends: tuple[float, ...] = (1.0,)
    trials: tuple[np.ndarray | None, ...] = (None,)
    per_segment: bool = False
    attempts: int | None = None

    def bounds(self, length: int) -> np.ndarray:
        """(S,) end frame of each segment in a sequence of ``length`` frames (the last is ``length``)."""
        b = np.rint(np.asarray(self.ends) * length).astype(np.int64)
        b[-1] = length
        return b

    def segment_of(self, frames: np.ndarray, length: int) -> np.ndarray:
        return np.searchsorted(self.bounds(length), frames, side="right").clip(0, len(self.ends) - 1)


@dataclass
class SynthesisResult:
    """Clips of one :meth:`Synthesizer.run`: ``X`` (N, frames, F) matching space; ``runs`` (N,) each
    clip's longest verbatim run (fraction of its length); ``trials`` (N, Q) the bank trial each
    finest-level patch came from and ``local`` (N, Q) its start frame in that trial; ``rejected`` (N,)
    whether the kept attempt is still a near copy."""

    X: np.ndarray
    runs: np.ndarray
    trials: np.ndarray
    rejected: np.ndarray
    local: np.ndarray | None = None


class Synthesizer:
    """The bank's pyramid and coarse index, and :meth:`run` for clips of one length."""

    def __init__(self, trials: list[np.ndarray], *, patch: int, factors: list[float], coarse_mean: np.ndarray,
                 coarse_basis: np.ndarray, rerank: int, radius: int, jitter: int, steps: int,
                 segment_frames: float, transition_candidates: int, max_run: float = 1.0,
                 attempts: int = 1, guide_weight: float = 1.0, guide_choices: int = 1,
                 openable: list[np.ndarray] | None = None, stored_index: dict[str, np.ndarray] | None = None,
                 detail_sigma: float = 0.0, detail_channels: np.ndarray | None = None, detail_levels: int = 1):
        """``stored_index``: :func:`index_arrays` of this bank's coarse index from a previous build (used where it
        fits, else the index is built; ``index_stored`` says which). ``detail_sigma`` (frames, > 0): the finest
        ``detail_levels`` levels blend with :func:`detail_fold`, the detail being the ``detail_channels`` (F,) bool
        (all where None) above a Gaussian of that sigma; 0: the plain mean (:func:`fold`)."""
        if not trials:
            raise ValidationError("the exemplar bank is empty")
        self.patch = int(patch)
        self.factors = list(factors)
        self.levels = [build_level(trials, f, self.patch) for f in self.factors]
        if self.levels[0].num_patches == 0:
            raise ValidationError(f"no exemplar trial is long enough for a {patch}-frame patch at the coarsest level")
        lev = self.levels[0]
        listed = lev.num_patches > EXHAUSTIVE_MAX     # a large bank: searched by lists (the shipped one stays exhaustive)
        patch_trial = lev.patch_trial(np.arange(lev.num_patches))
        self.index = None
        if stored_index is not None:     # the arrays a previous build stored (genmm/stored_index.py): the same index
            try:
                self.index = index_from_arrays(stored_index, coarse_mean, coarse_basis, patch_trial, listed)
            except (ValidationError, KeyError, ValueError, TypeError):
                self.index = None
        self.index_stored = self.index is not None
        if self.index is None:
            self.index = build_codes(lev, coarse_mean, coarse_basis)
            if listed:
                self.index.lists = build_lists(self.index.augmented, patch_trial)
        self.rerank, self.radius, self.jitter, self.steps = int(rerank), int(radius), int(jitter), int(steps)
        self.segment_frames = float(segment_frames)
        self.transition_candidates = int(transition_candidates)
        self.max_run, self.attempts = float(max_run), max(1, int(attempts))
        self.guide_weight = float(guide_weight)
        self.guide_choices = max(1, int(guide_choices))
        self.width = trials[0].shape[1]
        if detail_sigma > 0:
            chans = np.ones(self.width, dtype=bool) if detail_channels is None else np.asarray(detail_channels, dtype=bool)
            for lev in self.levels[-max(1, int(detail_levels)):]:
                lev.detail = high_pass(lev.frames, lev.offsets, float(detail_sigma), chans)
        # the coarsest level's patches a clip may open with (``openable``: per trial, (T,) bool at the bank's rate:
        # feet on the floor, not crouched, a travelling take already moving); all where not given
        lev = self.levels[0]
        self.open_patches = np.ones(lev.num_patches, dtype=bool)
        if openable is not None:
            for k, ok in enumerate(openable):
                a, b = int(lev.patch_offsets[k]), int(lev.patch_offsets[k + 1])
                if b > a:
                    full = np.clip(np.round(np.arange(b - a) / lev.factor).astype(np.int64), 0, len(ok) - 1)
                    self.open_patches[a:b] = np.asarray(ok, dtype=bool)[full]

    # ---- the pyramid of one request -------------------------------------------------------------
    def synthesis_frames(self, frames: int, cyclic: bool = False) -> int:
        """Frames actually synthesised for a clip of ``frames``: short clips are cut from a clip whose
        coarsest level still holds two patches (a loop is made at its own length)."""
        if cyclic:
            return int(frames)
        return max(int(frames), int(np.ceil(2 * self.patch / self.factors[0])))

    def min_loop_frames(self) -> int:
        """The shortest loop: its coarsest level must be longer than a patch."""
        return int(np.ceil((self.patch + 1) / self.factors[0]))

    def lengths(self, frames: int, cyclic: bool = False) -> list[int]:
        """Clip length at each level for a clip of ``frames`` (see :meth:`synthesis_frames`)."""
        T = self.synthesis_frames(frames, cyclic)
        least = self.patch + 1 if cyclic else 2 * self.patch
        out = [max(least, int(round(T * f))) for f in self.factors]
        out[-1] = T
        return out

    # ---- step 2: the initial collage ---------------------------------------------------------------
    def collage(self, rngs: list[np.random.Generator], total: int, first: np.ndarray | None = None,
                schedule: Schedule | None = None, allowed: list | None = None, close: bool = False) -> tuple[np.ndarray, np.ndarray]:
        """(N, total, F) frames of the coarsest level: chained real segments (see module doc), and each
        clip's first (trial, start frame) (N, 2), which a retry keeps.

        With a :class:`Schedule`, a piece never crosses a segment boundary and the transition into the
        next segment is matched among that segment's trials (``allowed``: its patch masks). With ``close``
        (a loop) the last piece is matched to the chain's start as well (:meth:`_close_loop`). Clips are
        advanced together (one batched search per transition round and segment); each clip's draws come
        from its own rng in a fixed order, and the search is exact, so a clip's collage does not depend
        on the others.
        """
        lev = self.levels[0]
        p = self.patch
        schedule = schedule or Schedule()
        allowed = allowed or [None]
        bounds = schedule.bounds(total)
        seg = max(p, int(round(self.segment_frames * self.factors[0])))
        N = len(rngs)
        pieces: list[list[np.ndarray]] = [[] for _ in range(N)]
        have = np.zeros(N, dtype=np.int64)
        trial = np.zeros(N, dtype=np.int64)
        start = np.zeros(N, dtype=np.int64)
        starts = [np.arange(lev.num_patches) if a is None else np.nonzero(a)[0] for a in allowed]
        # a kind's segment draws its start per take, then per frame: a kind is often many short takes
        # and a few long ones (CMU's runs: 1-1.5-s passes and a few slow 3-4-s jogs), and drawing per
        # frame would start most clips in the long ones
        by_trial = [None if a is None else np.split(st, np.nonzero(np.diff(lev.patch_trial(st)))[0] + 1)
                    for a, st in zip(allowed, starts)]

        # a clip opens where a real take could (feet down, standing, a run already running: see open_patches), unless
        # none of the first segment's patches can; a loop has no opening
        opening = starts[0] if close else starts[0][self.open_patches[starts[0]]]
        opening = opening if len(opening) else starts[0]
        opening_by_trial = None if by_trial[0] is None else [t for t in (x[self.open_patches[x]] for x in by_trial[0]) if len(t)]
        if opening_by_trial is not None and (close or not opening_by_trial):
            opening_by_trial = by_trial[0]

        def restart(c, s, first_draw=False):
            pool, takes = (opening, opening_by_trial) if first_draw else (starts[s], by_trial[s])
            if takes is None:
                b = np.array([pool[rngs[c].integers(len(pool))]])
            else:
                take = takes[rngs[c].integers(len(takes))]
                b = np.array([take[rngs[c].integers(len(take))]])
            trial[c] = lev.patch_trial(b)[0]
            start[c] = lev.patch_start_frame(b)[0]

        for c in range(N):
            restart(c, 0, first_draw=True)
            if first is not None:  # a retry keeps the clip's first segment (its activity) and redraws the rest
                trial[c], start[c] = first[c]
        first_out = np.stack([trial, start], axis=1)
        piece = np.full(N, seg, dtype=np.int64)   # length of each clip's next piece (a loop's closing piece: the rest)
        recent: list[list[int]] = [[] for _ in range(N)]   # the takes of each clip's pieces so far
        active = list(range(N))
        while active:
            for c in active:
                recent[c].append(int(trial[c]))
                room = int(bounds[schedule.segment_of(np.array([have[c]]), total)[0]] - have[c])
                end = min(int(lev.offsets[trial[c] + 1]), int(start[c]) + min(piece[c], max(room, 1)))
                pieces[c].append(lev.frames[start[c]:end])
                have[c] += end - start[c]
            active = [c for c in active if have[c] < total]
            if not active:
                break
            segs = schedule.segment_of(have[active], total)
            for s in np.unique(segs):   # one batched search per segment (one in all without a schedule)
                group = [c for c, g in zip(active, segs) if g == s]
                tails = np.stack([_tail(pieces[c], p) for c in group])
                cands = code_search(lev, self.index, tails, TRANSITION_POOL, exclude_trial=trial[group], allowed=allowed[s])
                closing = [c for c in group if close and total - have[c] <= 2 * seg]
                if closing:   # a loop's last piece: matched at both ends (see _close_loop)
                    self._close_loop(lev, closing, pieces, have, trial, start, total, allowed[s])
                    for c in closing:
                        piece[c] = total - have[c] if trial[c] >= 0 else seg
                for row, c in enumerate(group):
                    if c in closing and trial[c] >= 0:
                        continue
                    cand = cands[row][cands[row] >= 0]
                    # exact order among the code candidates; continue after the matched patch, where there is room
                    d = ((lev.gather(cand) - tails[row]) ** 2).sum(axis=(-2, -1))
                    cand = cand[np.lexsort((cand, d))]
                    nk = lev.patch_trial(cand)
                    nxt = lev.patch_start_frame(cand) + p
                    room = nxt < lev.offsets[nk + 1]
                    # not back into a take of the last few pieces (two similar takes would alternate for minutes)
                    fresh = room & ~np.isin(nk, recent[c][-RECENT_TAKES:])
                    if fresh.any():
                        room = fresh
                    if not room.any():  # nothing continues: restart anywhere in the segment
                        restart(c, s)
                        continue
                    nk, nxt = nk[room], nxt[room]
                    pick = int(rngs[c].integers(min(self.transition_candidates, len(nk))))
                    trial[c], start[c] = nk[pick], nxt[pick]
        return np.stack([np.concatenate(pc)[:total] for pc in pieces]), first_out

    def _close_loop(self, lev, clips, pieces, have, trial, start, total, allowed) -> None:
        """The last piece of loop collages: among the :data:`CLOSE_CANDIDATES` best transitions from the
        chain's tail, the one whose continuation, after the frames still missing, best matches the
        chain's first patch (transition distance + closing distance), so the seam starts as a matched
        transition too. Sets ``trial``/``start`` of each clip; -1 where no candidate is long enough (the
        ordinary transition is drawn instead)."""
        p = self.patch
        tails = np.stack([_tail(pieces[c], p) for c in clips])
        cands = code_search(lev, self.index, tails, CLOSE_CANDIDATES, exclude_trial=trial[clips], allowed=allowed)
        for row, c in enumerate(clips):
            rem = int(total - have[c])
            cand = cands[row][cands[row] >= 0]
            nk = lev.patch_trial(cand)
            nxt = lev.patch_start_frame(cand) + p
            ok = nxt + rem + p <= lev.offsets[nk + 1]
            if not ok.any():
                trial[c] = -1
                continue
            cand, nk, nxt = cand[ok], nk[ok], nxt[ok]
            chain = np.concatenate(pieces[c])
            head = np.concatenate([chain, np.repeat(chain[-1:], max(0, p - len(chain)), axis=0)])[:p]
            d_tail = ((lev.gather(cand) - tails[row]) ** 2).sum(axis=(-2, -1))
            d_head = ((lev.frames[(nxt + rem)[:, None] + np.arange(p)] - head) ** 2).sum(axis=(-2, -1))
            best = np.lexsort((cand, d_tail + d_head))[0]
            trial[c], start[c] = nk[best], nxt[best]

    def guided_collage(self, X: np.ndarray, rngs=None) -> np.ndarray:
        """Manifold projection's start (N, L0, F): a chain of real segments that follows the coarse seed
        sequence X. The first segment is the real patch nearest to X's first patch; each next one is the
        transition (as in :meth:`collage`: the trials whose patch best matches the chain's last patch,
        another trial) whose continuation best matches X at that time, by transition distance +
        ``guide_weight`` x distance to X. So the matching begins from coherent captured motion that the
        seed model directs."""
        lev = self.levels[0]
        p = self.patch
        N, L0, F = X.shape
        seg = max(p, int(round(self.segment_frames * self.factors[0])))
        out = np.array(X, copy=True)
        seed_patch = lambda n, a: X[n, min(a, L0 - p):min(a, L0 - p) + p]
        first = np.stack([seed_patch(n, 0) for n in range(N)])
        choice = exact_choice(lev, first, code_search(lev, self.index, first, self.rerank))
        trial, start = lev.patch_trial(choice), lev.patch_start_frame(choice)
        a = 0
        while a < L0:
            end_a = min(L0, a + seg)
            for n in range(N):
                stop = min(int(lev.offsets[trial[n] + 1]), int(start[n]) + (end_a - a))
                out[n, a:a + stop - start[n]] = lev.frames[start[n]:stop]
            a = end_a
            if a >= L0:
                break
            tails = out[:, a - p:a]
            cands = code_search(lev, self.index, tails, self.rerank, exclude_trial=trial)
            for n in range(N):
                c = cands[n][cands[n] >= 0]
                nk = lev.patch_trial(c)
                nxt = lev.patch_start_frame(c) + p
                room = nxt + p <= lev.offsets[nk + 1]
                if not room.any():
                    continue  # no transition continues: the current trial goes on where it can
                c, nk, nxt = c[room], nk[room], nxt[room]
                d_tr = ((lev.gather(c) - tails[n]) ** 2).sum(axis=(-2, -1))
                cont = lev.frames[nxt[:, None] + np.arange(p)]
                d_guide = ((cont - seed_patch(n, a)) ** 2).sum(axis=(-2, -1))
                order = np.lexsort((c, d_tr + self.guide_weight * d_guide))
                pick = 0 if (rngs is None or self.guide_choices <= 1) else int(rngs[n].integers(min(self.guide_choices, len(order))))
                trial[n], start[n] = nk[order[pick]], nxt[order[pick]]
        return out

    # ---- step 3: match and blend -----------------------------------------------------------------
    def _blend(self, lev: Level, choice: np.ndarray, length: int, cyclic: bool) -> np.ndarray:
        """The chosen patches (N, Q) of ``lev`` blended into clips (N, length, F): the mean, or at a level
        with detail the detail-preserving blend (:func:`detail_fold`)."""
        patches = lev.gather(choice)
        if lev.detail is not None:
            return detail_fold(patches, lev.gather_detail(choice), length, cyclic)
        return fold_cyclic(patches) if cyclic else fold(patches, length)

    def _full_step(self, X: np.ndarray, schedule: Schedule, allowed: list, cyclic: bool, steer=None) -> tuple[np.ndarray, np.ndarray]:
        """One pass at the coarsest level, every query searched in the whole bank (its segment's trials).
        ``steer``: a path's :class:`~motiongen.models.genmm.path.Steering` (its targets are in X already):
        a wider candidate pool and its weighted choice."""
        lev = self.levels[0]
        p = self.patch
        q = unfold_cyclic(X, p) if cyclic else unfold(X, p)
        N, Q = q.shape[:2]
        flat = q.reshape(N * Q, p, -1)
        # each query searches the trials of the segment its centre frame lies in
        centre = (np.arange(Q) + p // 2) % X.shape[1]
        segs = np.tile(schedule.segment_of(centre, X.shape[1]), N)
        choice = np.empty(N * Q, dtype=np.int64)
        for s in np.unique(segs):
            rows = np.nonzero(segs == s)[0]
            if steer is None:
                cand = code_search(lev, self.index, flat[rows], self.rerank, allowed=allowed[s])
                choice[rows] = exact_choice(lev, flat[rows], cand)
            else:   # root-path control (issue 24)
                cand = code_search(lev, self.index, flat[rows], steer.pool(self.rerank), allowed=allowed[s])
                choice[rows] = steer.choice(lev, flat[rows], cand, index=self.index)
        choice = choice.reshape(N, Q)
        return self._blend(lev, choice, X.shape[1], cyclic), choice

    def _propagate_step(self, level: int, X: np.ndarray, trial: np.ndarray, local: np.ndarray,
                        cyclic: bool = False, schedule: Schedule | None = None, steer=None) -> tuple[np.ndarray, np.ndarray]:
        """One pass at a finer level from the current sources (trial, local start) of every query (N, Q).

        ``schedule``: keep each query to the trials of its segment (by its centre frame) where one of its
        candidates is there (a prompt's parts: near a boundary, the neighbours' sources come from the
        other part's takes); None lets the neighbourhood decide (kinds and sequences). ``steer``: a path's
        steered choice among the candidates (root-path control)."""
        lev = self.levels[level]
        p = self.patch
        q = unfold_cyclic(X, p) if cyclic else unfold(X, p)
        N, Q = q.shape[:2]
        i = np.arange(Q)
        shifts = np.arange(-self.jitter, self.jitter + 1)
        cands, ks = [], []
        for d in range(-self.radius, self.radius + 1):
            src = (i + d) % Q if cyclic else np.clip(i + d, 0, Q - 1)
            k = trial[:, src]                                            # (N, Q)
            f = local[:, src] + ((-d) if cyclic else (i - src)[None, :])
            for s in shifts:
                ff = f + s
                ok = (ff >= 0) & (ff <= lev.lengths[k] - p)
                cands.append(np.where(ok, lev.patch_offsets[k] + np.clip(ff, 0, None), -1))
                ks.append(k)
        cand = np.stack(cands, axis=-1)                                  # (N, Q, C)
        if schedule is not None:
            K = len(lev.lengths)
            ok_trial = np.stack([np.ones(K, dtype=bool) if t is None else np.asarray(t, dtype=bool) for t in schedule.trials])
            seg = schedule.segment_of((i + p // 2) % X.shape[1], X.shape[1])          # (Q,)
            inside = ok_trial[seg[None, :, None], np.stack(ks, axis=-1)] & (cand >= 0)
            keep = inside.any(axis=-1, keepdims=True)
            cand = np.where(keep & ~inside, -1, cand)
        cand = cand.reshape(N * Q, -1)
        choose = exact_choice if steer is None else steer.choice
        choice = choose(lev, q.reshape(N * Q, p, -1), cand).reshape(N, Q)
        return self._blend(lev, choice, X.shape[1], cyclic), choice

    def _sources(self, level: int, choice: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        lev = self.levels[level]
        k = lev.patch_trial(choice)
        return k, choice - lev.patch_offsets[k]

    def _map_sources(self, src_level: int, dst_level: int, trial: np.ndarray, local: np.ndarray, Q_dst: int,
                     L_src: int, L_dst: int, cyclic: bool = False) -> tuple[np.ndarray, np.ndarray]:
        """Sources of the queries of a finer level, read off the coarser level's choice at the same clip time."""
        a, b = self.levels[src_level], self.levels[dst_level]
        Q_src = trial.shape[1]
        u = np.arange(Q_dst) * (L_src / L_dst)                 # query start in coarse-clip frames
        near = np.rint(u).astype(np.int64)
        i_src = near % Q_src if cyclic else np.clip(near, 0, Q_src - 1)
        k = trial[:, i_src]
        f_src = local[:, i_src] + (u - (near if cyclic else i_src))[None, :]   # source frame (coarse trial frames)
        ratio = (b.lengths[k] - 1) / np.maximum(a.lengths[k] - 1, 1)
        f = np.rint(f_src * ratio).astype(np.int64)
        return k, np.clip(f, 0, np.maximum(b.lengths[k] - self.patch, 0))

    def run(self, rngs: list[np.random.Generator], frames: int, init: np.ndarray | None = None, reject=None,
            trials: np.ndarray | None = None, schedule: Schedule | None = None, cyclic: bool = False,
            steer=None) -> SynthesisResult:
        """Clips of ``frames`` in the matching space (:class:`SynthesisResult`): one rng per clip (from its
        seed) for the collage, or ``init`` (N, T0, F) sequences that the coarsest level starts from
        instead (manifold projection).

        ``trials`` (K,) bool: the only bank trials the clips may be made from (the requested kinds), None
        for all; or a :class:`Schedule` of segments, each with its own trials (a sequence of kinds).
        ``cyclic``: the clip is a loop — patches wrap from the last frame into the first at every level,
        so frame ``frames`` would be frame 0 again (collage clips only).

        Novelty guards (collage clips only): a clip whose longest verbatim run from one trial
        (consecutive frames of the finest level taken from consecutive frames of one source) exceeds
        ``max_run`` of its length, or that ``reject(clips (M, frames, F)) -> (M,) bool`` flags (the
        generator's near-copy test), is made again from a new collage (its rng continues; the first
        segment, i.e. its activity, is kept), up to ``attempts`` times; the best attempt is kept (not
        flagged, then shortest run).

        ``steer``: root-path control (:class:`~motiongen.models.genmm.path.Steering`, collage clips of
        ``frames`` only): the coarse levels match towards the path's root targets.
        """
        if schedule is None:
            schedule = Schedule((1.0,), (None if trials is None else np.asarray(trials, dtype=bool),))
        if init is not None and (cyclic or len(schedule.ends) > 1):
            raise ValidationError("projection makes neither loops nor sequences")
        if cyclic and frames < self.min_loop_frames():
            raise ValidationError(f"a loop must be at least {self.min_loop_frames()} frames long, got {frames}")
        allowed = [None if t is None else self._allowed_patches(np.asarray(t, dtype=bool)) for t in schedule.trials]
        N = len(rngs) if init is None else int(np.shape(init)[0])
        out = np.zeros((N, frames, self.width))
        best = np.full(N, np.inf)
        flagged = np.ones(N, dtype=bool)
        todo = np.arange(N)
        first = None
        kept_trials = kept_local = None
        for attempt in range((schedule.attempts or self.attempts) if init is None else 1):
            X, runs, patch_trials, patch_local, firsts = self._run_once([rngs[i] for i in todo] if rngs else None, frames,
                                                           None if init is None else np.asarray(init)[todo], first,
                                                           schedule, allowed, cyclic, steer)
            copy = np.zeros(len(todo), dtype=bool) if (reject is None or init is not None) else np.asarray(reject(X), dtype=bool)
            better = (~copy & flagged[todo]) | ((copy == flagged[todo]) & (runs < best[todo]))
            out[todo[better]] = X[better]
            if kept_trials is None:
                kept_trials = np.zeros((N, patch_trials.shape[1]), dtype=np.int64)
                kept_local = np.zeros((N, patch_trials.shape[1]), dtype=np.int64)
            kept_trials[todo[better]] = patch_trials[better]
            kept_local[todo[better]] = patch_local[better]
            best[todo[better]] = runs[better]
            flagged[todo[better]] = copy[better]
            again = (runs > self.max_run) | copy
            if init is None:
                first = firsts[again]
            todo = todo[again]
            if todo.size == 0:
                break
        rejected = flagged & (best < np.inf) if init is None and reject is not None else np.zeros(N, dtype=bool)
        return SynthesisResult(out, best, kept_trials, rejected, kept_local)

    def _allowed_patches(self, trials: np.ndarray) -> np.ndarray:
        """(B,) bool: the coarsest level's patches that lie in the allowed trials (K,)."""
        lev = self.levels[0]
        if not trials.any() or lev.num_patches == 0:
            raise ValidationError("no bank trial is allowed for these clips")
        allowed = trials[lev.patch_trial(np.arange(lev.num_patches))]
        if not allowed.any():
            raise ValidationError("the allowed bank trials are all too short for a patch at the coarsest level")
        return allowed

    def _run_once(self, rngs, frames: int, init, first, schedule: Schedule, allowed: list, cyclic: bool, steer=None):
        """One attempt: (X (N, frames, F), runs (N,), patch trials and their local starts (N, Q), first segments
        (N, 2) or None)."""
        lengths = self.lengths(frames, cyclic)
        firsts = None
        if init is None:
            X, firsts = self.collage(rngs, lengths[0], first, schedule, allowed, close=cyclic)
        else:
            X = self.guided_collage(resample_linear(np.asarray(init, dtype=np.float64), lengths[0]), rngs)
        resample = resample_periodic if cyclic else resample_linear
        trial = local = None
        for level, n in enumerate(lengths):
            if level > 0:
                X = resample(X, n)
                Q = n if cyclic else n - self.patch + 1
                trial, local = self._map_sources(level - 1, level, trial, local, Q, lengths[level - 1], n, cyclic)
            steered = steer if (steer is not None and steer.active(level)) else None
            for step in range(self.steps):
                if steered is not None:   # root-path control: the path's root targets in the queries
                    X = steered.apply(X)
                if level == 0 and (steered is None or steered.full_search(step)):
                    X, choice = self._full_step(X, schedule, allowed, cyclic, steered)
                else:
                    X, choice = self._propagate_step(level, X, trial, local, cyclic,
                                                     schedule if schedule.per_segment else None, steered)
                trial, local = self._sources(level, choice)
        if schedule.per_segment:
            runs = self.segment_runs(trial, local, schedule, lengths[-1], cyclic, held=self.held_frames(schedule))
            return X[:, :frames], runs, trial, local, firsts
        runs = self.longest_runs(trial, local, cyclic)
        return X[:, :frames], np.minimum(runs, lengths[-1]) / lengths[-1], trial, local, firsts

    def held_frames(self, schedule: Schedule) -> np.ndarray:
        """(S,) frames of motion (finest level) the trials of each segment hold (the whole bank for None)."""
        lengths = self.levels[-1].lengths
        return np.array([int(lengths.sum() if t is None else lengths[np.asarray(t, dtype=bool)].sum())
                         for t in schedule.trials], dtype=np.int64)

    def segment_runs(self, trial: np.ndarray, local: np.ndarray, schedule: Schedule, length: int,
                     cyclic: bool = False, held: np.ndarray | None = None) -> np.ndarray:
        """(N,) the largest share of one segment of ``schedule`` taken verbatim from one trial: per segment,
        the longest stretch of consecutive patches (those whose centre frame lies in it) from consecutive
        frames of one trial, the patch length included, over the segment's frames (at least two collage
        pieces, ``2 * segment_frames``: a short segment may be one piece of one take) or, when its trials
        hold less motion than that (``held``, frames per segment), over what they hold; at most 1. So a
        part of one short take may not play that take through."""
        N, Q = trial.shape
        centre = (np.arange(Q) + self.patch // 2) % length
        seg = schedule.segment_of(centre, length)
        span = np.diff(np.r_[0, schedule.bounds(length)])
        seg_frames = np.maximum(span, int(round(2 * self.segment_frames)))
        if held is not None:
            seg_frames = np.minimum(seg_frames, np.maximum(np.asarray(held), self.patch))
        out = np.zeros(N)
        for s in np.unique(seg):
            cols = np.nonzero(seg == s)[0]
            t, f = trial[:, cols], local[:, cols]
            step = f[:, 1:] - f[:, :-1]
            cont = (t[:, 1:] == t[:, :-1]) & (step >= 0) & (step <= 2) & (np.diff(cols) == 1)[None, :]
            if cont.shape[1]:
                pos = np.arange(1, cont.shape[1] + 1)[None, :]
                last_break = np.maximum.accumulate(np.where(cont, 0, pos), axis=1)
                run = np.where(cont, pos - last_break, 0).max(axis=1) + self.patch
            else:
                run = np.full(N, self.patch)
            out = np.maximum(out, np.minimum(run, seg_frames[s]) / max(int(seg_frames[s]), 1))
        return out

    def longest_runs(self, trial: np.ndarray, local: np.ndarray, cyclic: bool = False) -> np.ndarray:
        """(N,) frames of the longest stretch of consecutive patches taken from consecutive frames of one
        trial (the patch length included), from the finest level's sources (N, Q); a loop's runs may
        go on across its seam."""
        if cyclic:
            trial, local = np.concatenate([trial, trial], axis=1), np.concatenate([local, local], axis=1)
        step = local[:, 1:] - local[:, :-1]
        # a source that stalls or skips a frame is still the same take (the jitter of the propagation)
        cont = (trial[:, 1:] == trial[:, :-1]) & (step >= 0) & (step <= 2)
        N, Q1 = cont.shape
        # length of the run of True ending at each position, vectorised: positions minus the last False
        pos = np.arange(1, Q1 + 1)[None, :]
        last_break = np.maximum.accumulate(np.where(cont, 0, pos), axis=1)
        run = np.where(cont, pos - last_break, 0)
        return (run.max(axis=1) if Q1 else np.zeros(N)) + self.patch
