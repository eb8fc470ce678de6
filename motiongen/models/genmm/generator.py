"""The example-based generator (GenMM-style) as a :class:`motiongen.models.base.Generator`.

No network: the "weights" are the exemplar bank (real training motion retargeted onto the export
skeleton, with foot-contact channels; :mod:`motiongen.models.genmm.bank`), kept as tensors in the
usual checkpoint format, and synthesis is patch matching (:mod:`motiongen.models.genmm.synthesis`).

* ``sample(n, seconds, seed)``: clip i is synthesised from ``numpy.random.default_rng(seed + i)``;
  its output depends on nothing else (not the batch, chunk or count).
* ``project(batch)``: manifold projection of another model's clips (the WGAN-GP's, the VRNN's):
  the matching starts from the clip itself at the coarsest level instead of from a collage, so the
  seed model directs and real patches give the detail.
* ``reconstruct(motion)`` is the same projection of any motion. There is no latent space, so
  ``encode``/``decode``/``interpolate`` are refused with a clear message.

Every returned :class:`~motiongen.core.motion.PositionBatch` carries ``contacts`` (N, T, 4): the
foot contacts of the real patches the clip was made from, which the exporter pins; the root path is
re-integrated from the planted feet (:mod:`motiongen.models.genmm.feet`), so they do not slide.
"""

from __future__ import annotations

import numpy as np
import torch

from motiongen.core.motion import PositionBatch
from motiongen.core.threads import single_blas_thread
from motiongen.errors import ValidationError
from motiongen.models.base import Generator
from motiongen.models.genmm.bank import CONTACT_BLOCK, label_contacts, matching_weights
from motiongen.models.genmm.config import GenMMConfig
from motiongen.models.genmm.feet import lock_root_to_contacts
from motiongen.models.genmm.synthesis import Schedule, Synthesizer, level_factors
from motiongen.represent.features import encode

#: clips synthesised together (memory ~ 30 MB per 4-s clip in flight; results do not depend on it)
SYNTH_CHUNK = 16
#: a prompt's clip may be made again this many times as often as the config's ``attempts``: its parts
#: are often one or two takes, whose clips the novelty filter flags more often (EVALUATION.md, Prompts)
PROMPT_ATTEMPTS = 2


def remove_net_turn(raw: np.ndarray, layout, fps: float) -> np.ndarray:
    """Loop clips' raw features (N, T, F) with the heading change per cycle (wrapped to (-pi, pi]) spread
    evenly over the frames and removed, so every cycle faces where the first one did (a full pirouette
    is kept: 2 pi is no change of heading)."""
    yaw = layout.slice("root_yaw_rate")
    out = np.array(raw, copy=True)
    turn = out[..., yaw].sum(axis=1, keepdims=True) / fps              # (N, 1, 1) rad per cycle
    residual = (turn + np.pi) % (2 * np.pi) - np.pi
    out[..., yaw] -= residual * fps / out.shape[1]
    return out


#: a bank take whose median root speed is over this (m/s) is a run: clips open in it only where it is running already
#: (CMU's walks have medians of 1.0-1.6 m/s, its runs 3.2-3.5, jogs over 2)
RUN_PACE_MPS = 2.0

#: a path clip is made of the takes travelling within this factor of its pace (median root speed), where they hold
#: enough motion (GenMMGenerator.path_trials): the pace warp plays a clip within +-20 %
PATH_PACE_SPREAD = 1.5

#: a loop is not cut within this many frames of a foot landing or lifting (the foot cleanup's pin blends in there
#: and the leg re-solve moves the knee: those frames are the least ordinary of a walk after IK)
CUT_CONTACT_CLEARANCE = 5


def calmest_cut(positions: np.ndarray, travel, contacts: np.ndarray | None = None) -> int:
    """Where to cut a loop's ring (positions (T, J, 3) m, frame T = frame 0 moved by ``travel`` (3,)): the frame c
    whose seam (c-1 -> c) has the smallest pose and velocity change against the ring's own 95th percentiles, at
    its worst joint (the largest of step / p95 and of both frames' |second difference| / p95). A loop of a walk
    cut mid-swing has its seam among its fastest frames; cut at the calmest one, the seam is the ring's
    ordinary step where it is least noticed. With ``contacts`` (T, 4) bool, only frames at least
    :data:`CUT_CONTACT_CLEARANCE` frames from a contact's start or end are cut (where there are any). Ties: the
    earliest frame (deterministic)."""
    P = np.asarray(positions, dtype=np.float64)
    T = P.shape[0]
    off = np.asarray(travel, dtype=np.float64).reshape(1, 1, 3)
    nxt = np.concatenate([P[1:], P[:1] + off])                 # frame t+1 around the ring
    prv = np.concatenate([P[-1:] - off, P[:-1]])               # frame t-1
    step = np.linalg.norm(nxt - P, axis=-1)                    # (T, J): t -> t+1
    acc = np.linalg.norm(nxt - 2 * P + prv, axis=-1)           # (T, J): at t
    eps = 1e-4
    rs = step / (np.percentile(step, 95, axis=0) + eps)
    ra = acc / (np.percentile(acc, 95, axis=0) + eps)
    # cut c: seam step is step[c-1], the velocity changes either side are acc[c-1] and acc[c]
    score = np.maximum(np.maximum(np.roll(rs, 1, axis=0), np.roll(ra, 1, axis=0)), ra).max(axis=1)
    if contacts is not None:
        c = np.asarray(contacts, dtype=bool)
        steady = np.ones(T, dtype=bool)
        for d in range(-CUT_CONTACT_CLEARANCE, CUT_CONTACT_CLEARANCE + 1):
            steady &= (np.roll(c, d, axis=0) == c).all(axis=1)
        if steady.any():
            score = np.where(steady, score, np.inf)
    return int(np.argmin(score))


class BankModule(torch.nn.Module):
    """The exemplar bank as buffers, so it rides in the checkpoint's ``state_dict``.

    features (N, 62) float32 raw frames (BANK_LAYOUT), offsets (K+1,) int64 trial starts,
    coarse_mean (p·62,) and coarse_basis (p·62, D) float64: PCA of the coarsest level's patches;
    novelty_mean (1710,) and novelty_basis (1710, 96) float32: PCA of the bank's 4-s windows (novelty.py).
    """

    def __init__(self, features: torch.Tensor, offsets: torch.Tensor, coarse_mean: torch.Tensor, coarse_basis: torch.Tensor,
                 novelty_mean: torch.Tensor | None = None, novelty_basis: torch.Tensor | None = None):
        super().__init__()
        self.register_buffer("features", features)
        self.register_buffer("offsets", offsets)
        self.register_buffer("coarse_mean", coarse_mean)
        self.register_buffer("coarse_basis", coarse_basis)
        if novelty_basis is not None:
            self.register_buffer("novelty_mean", novelty_mean)
            self.register_buffer("novelty_basis", novelty_basis)


class GenMMGenerator(Generator):
    name = "genmm"
    config_cls = GenMMConfig
    supports_kinds = True
    supports_loop = True
    example_based = True
    projects = True
    batch_independent = True
    supports_path = True

    @classmethod
    def net_from_state(cls, config: GenMMConfig, state_dict: dict) -> BankModule:
        try:
            net = BankModule(*(state_dict[k] for k in ("features", "offsets", "coarse_mean", "coarse_basis")),
                             state_dict.get("novelty_mean"), state_dict.get("novelty_basis"))
        except KeyError as e:
            raise ValidationError(f"genmm bank is missing the tensor {e.args[0]!r}") from None
        f, o = net.features, net.offsets
        if f.ndim != 2 or o.ndim != 1 or o.shape[0] < 2 or int(o[-1]) != f.shape[0] or bool((o[1:] < o[:-1]).any()):
            raise ValidationError(f"genmm bank tensors are inconsistent: features {tuple(f.shape)}, offsets {tuple(o.shape)}")
        return net

    @classmethod
    def from_checkpoint(cls, ckpt: dict) -> "GenMMGenerator":
        gen = super().from_checkpoint(ckpt)
        gen.checkpoint_path = ckpt.get("path")      # where a large bank's stored index lives (stored_index.py)
        return gen

    def __init__(self, config, net, **kwargs):
        super().__init__(config, net, **kwargs)
        self._synth: Synthesizer | None = None
        self._novelty = None
        self.weights = matching_weights(config, self.layout)
        #: the checkpoint file this bank was loaded from (None: built in memory, no stored index)
        self.checkpoint_path: str | None = None
        #: read and write the bank's stored search index (genmm/stored_index.py); False: always build it
        self.use_stored_index = True

    # ---- the stored search index (a large bank's codes, lists and novelty codes; stored_index.py) ----------
    def _index_store(self):
        """(path, key) of this checkpoint's stored index, or None (not loaded from a file, or switched off)."""
        from motiongen.models.genmm.stored_index import index_key, index_path

        if not self.use_stored_index or not self.checkpoint_path or not self.sha256:
            return None
        return index_path(self.checkpoint_path), index_key(self.sha256)

    def _stored(self, prefix: str) -> dict | None:
        from motiongen.models.genmm.stored_index import read_index

        store = self._index_store()
        return None if store is None else read_index(*store, prefix)

    def write_index(self, path=None):
        """Store the bank's built search index (building what is not built yet) beside the checkpoint, or at
        ``path``; returns the file written, or None where there is no checkpoint or the folder is read-only.
        ``motiongen train`` calls it for a bank searched by lists; the first process to build such a bank's index
        without a stored one calls it too."""
        from motiongen.models.genmm.stored_index import index_key, index_path, write_index
        from motiongen.models.genmm.synthesis import index_arrays

        if not self.sha256 or (path is None and not self.checkpoint_path):
            return None
        arrays = {"synth." + k: v for k, v in index_arrays(self.synthesizer.index).items()}
        if "novelty_basis" in dict(self.net.named_buffers()):
            arrays["novelty.codes"] = self.novelty_index().codes.numpy()
        return write_index(path or index_path(self.checkpoint_path), index_key(self.sha256), arrays)

    # ---- the synthesizer (built on first use: ~1 s) ----------------------------------------------
    @property
    def synthesizer(self) -> Synthesizer:
        if self._synth is None:
            cfg = self.config
            raw = self.net.features.detach().cpu().numpy().astype(np.float64)
            # normalize(raw) * weights, in place: the same numbers, without two more bank-sized arrays (a 16x bank's start)
            z = raw - self.normalizer.mean
            z /= self.normalizer.std
            z *= self.weights
            offs = self.net.offsets.cpu().numpy()
            trials = [z[a:b] for a, b in zip(offs[:-1], offs[1:]) if b > a]
            self._synth = Synthesizer(
                trials, patch=cfg.patch_size, factors=level_factors(cfg.coarse_ratio, cfg.pyramid_factor),
                coarse_mean=self.net.coarse_mean.cpu().numpy().astype(np.float64),
                coarse_basis=self.net.coarse_basis.cpu().numpy().astype(np.float64), rerank=cfg.rerank,
                radius=cfg.propagate_radius, jitter=cfg.propagate_jitter, steps=cfg.steps_per_level,
                segment_frames=cfg.segment_seconds * self.fps, transition_candidates=cfg.transition_candidates,
                max_run=cfg.max_run, attempts=cfg.attempts, guide_weight=cfg.guide_weight,
                guide_choices=cfg.guide_choices, openable=self._openable(raw, offs), stored_index=self._stored("synth."),
                detail_sigma=cfg.detail_sigma, detail_channels=self._detail_channels(), detail_levels=cfg.detail_levels)
            if self._synth.index.lists is not None and not self._synth.index_stored and self._index_store() is not None:
                self.write_index()     # a large bank built here: the next process loads it in a second
        return self._synth

    def _detail_channels(self) -> np.ndarray:
        """(F,) bool: the matching-space channels whose detail the blend keeps (synthesis.detail_fold): the pose and
        the root's motion; not the foot contacts (0/1 labels, voted by the mean) nor the hands' turns."""
        keep = np.zeros(self.layout.width, dtype=bool)
        for name in ("local_positions", "root_yaw_rate", "root_velocity_xz"):
            keep[self.layout.slice(name)] = True
        return keep

    def _openable(self, raw: np.ndarray, offs: np.ndarray) -> list[np.ndarray]:
        """Per bank trial, (T,) bool: the frames a clip may open at — a foot on the floor for four frames (the
        contact labels, and an ankle within 8.5 cm or a toe within 5 cm of the floor), the hips over the next half second no lower than 0.9 of the bank's median height (a sprint
        start or a crouch is not an opening), and in a run (a take whose median root speed is over
        :data:`RUN_PACE_MPS`) already moving at 0.8 of its median speed. A take with no such frame may open at any
        frame with a foot down (or any). Clips opened mid-air, crouched and standing still before (issue 23's
        openings count). Walks may open standing, as real walks start: asking every take over 0.5 m/s to be moving
        already kept clips from the walks' starts and stops, and cost kinetic FID on held-out people (1.41 -> 1.43,
        benchmarks/blend_sweep.py); a run's sprint start is what the issue's "a run runs" rules out."""
        window = int(round(0.5 * self.fps))
        hips = raw[:, self.layout.slice("local_positions")][:, 0]
        down = raw[:, self.layout.slice(CONTACT_BLOCK)] > 0.5
        speed = np.linalg.norm(raw[:, self.layout.slice("root_velocity_xz")], axis=1)
        # heights of LeftFoot, LeftToeBase, RightFoot, RightToeBase (local_positions keeps y of joint j >= 1 at 3j - 1)
        feet_y = raw[:, self.layout.slice("local_positions")][:, [3 * j - 1 for j in (3, 4, 7, 8)]]
        stand = 0.9 * float(np.median(hips))

        def ahead(x):   # mean over the next `window` frames (fewer at the end)
            c = np.concatenate([[0.0], np.cumsum(x)])
            i = np.arange(len(x))
            j = np.minimum(i + window, len(x))
            return (c[j] - c[i]) / (j - i)

        out = []
        for a, b in zip(offs[:-1], offs[1:]):
            if b <= a:
                out.append(np.zeros(0, dtype=bool))
                continue
            foot = down[a:b].any(axis=1) & ((feet_y[a:b, ::2].min(axis=1) <= 0.085) | (feet_y[a:b, 1::2].min(axis=1) <= 0.05))
            grounded = foot.copy()
            for k in range(1, 4):   # down for a few frames (the finer levels may move the opening by a frame or two)
                grounded[:-k] &= foot[k:]
            ok = grounded & (ahead(hips[a:b]) >= stand)
            typical = float(np.median(speed[a:b]))
            if typical > RUN_PACE_MPS:
                ok &= ahead(speed[a:b]) >= 0.8 * typical
            out.append(ok if ok.any() else (grounded if grounded.any() else np.ones(b - a, dtype=bool)))
        return out

    def seconds_limit(self) -> float:
        return float(self.config.max_seconds)

    def check_loop_frames(self, frames: int) -> None:
        if frames < self.min_loop_frames():
            raise ValidationError(f"a loop must be at least {self.min_loop_frames()} frames ({self.min_loop_frames() / self.fps:.2f} s) "
                                  f"long, got {frames}")

    def min_loop_frames(self) -> int:
        """The shortest loop (frames): its coarsest level must be longer than a patch (from the config, without
        building the synthesizer)."""
        factors = level_factors(self.config.coarse_ratio, self.config.pyramid_factor)
        return int(np.ceil((self.config.patch_size + 1) / factors[0]))

    @property
    def novelty_threshold_m(self) -> float | None:
        """The near-copy distance of the novelty filter (from the bank's build), or None when it is off."""
        t = self.meta.get("novelty_threshold_m")
        return float(t) if (t is not None and self.config.novelty_filter) else None

    def novelty_index(self):
        if self._novelty is None:
            from motiongen.models.genmm.novelty import NoveltyIndex

            sd = dict(self.net.named_buffers())
            fitted = "novelty_basis" in sd
            stored = self._stored("novelty.") if fitted else None
            self._novelty = NoveltyIndex(self.bank_positions(), mean=sd["novelty_mean"].numpy() if fitted else None,
                                         basis=sd["novelty_basis"].numpy() if fitted else None,
                                         codes=None if stored is None else stored.get("codes"))
        return self._novelty

    def bank_positions(self) -> list[np.ndarray]:
        """Feature positions (T_k, 19, 3) of every bank trial (decoded from its own features)."""
        raw = self.net.features.detach().cpu().numpy().astype(np.float64)
        offs = self.net.offsets.cpu().numpy()
        return [self.to_positions(raw[a:b]) for a, b in zip(offs[:-1], offs[1:]) if b - a >= 2]

    def _is_copy(self, X: np.ndarray) -> np.ndarray:
        """The synthesizer's reject test: matching-space clips -> near copies of a training window."""
        raw = self.normalizer.denormalize(X / self.weights)
        return self.novelty_index().is_copy(self.to_positions(raw), self.novelty_threshold_m)

    # ---- sampling ----------------------------------------------------------------------------
    def kind_trials(self, kinds, pace: str | None = None) -> np.ndarray:
        """(K,) bool: the bank trials of any of ``kinds`` (all trials for none), of them the slower or
        faster half by mean joint speed for ``pace`` "slow" / "fast"; refuses a set with too little
        motion to make new clips from (:data:`motiongen.mocap.kinds.MIN_KIND_SECONDS`)."""
        from motiongen.mocap.kinds import MIN_KIND_SECONDS, kinds_of

        offs = self.net.offsets.cpu().numpy()
        if kinds:
            wanted = set(kinds)
            tags = self.meta.get("trial_tags") or []
            mask = np.array([bool(kinds_of(t) & wanted) for t in tags], dtype=bool)
            if mask.shape[0] != len(offs) - 1:
                raise ValidationError("this genmm bank records no trial tags, so it cannot select kinds; rebuild it from a "
                                      "dataset prepared with an index (subset.tsv)")
        else:
            mask = np.ones(len(offs) - 1, dtype=bool)
        label = ", ".join(kinds) if kinds else "any motion"
        if pace is not None:
            if pace not in ("slow", "fast"):
                raise ValidationError(f"pace must be 'slow' or 'fast', got {pace!r}")
            speed = self.trial_speeds()
            median = float(np.median(speed[mask])) if mask.any() else 0.0
            mask = mask & ((speed <= median) if pace == "slow" else (speed >= median))
            label = f"{pace} {label}"
        seconds = float(np.diff(offs)[mask].sum() / self.fps)
        if seconds < MIN_KIND_SECONDS:
            raise ValidationError(f"kind {label}: the bank has only {seconds:.0f} s of it ({int(mask.sum())} takes), "
                                  f"too little to make new clips from without copying (at least {MIN_KIND_SECONDS:g} s); "
                                  "see `motiongen kinds`")
        return mask

    def path_trials(self, kinds, pace: float | None = None) -> np.ndarray:
        """(K,) bool: the bank trials a path clip of ``kinds`` is made of: those of the kinds whose tags name no
        other kind, and with ``pace`` (m/s, the plan's) of them those travelling within :data:`PATH_PACE_SPREAD` of
        it (median root speed), each where they hold enough motion (:data:`~motiongen.mocap.kinds.MIN_KIND_SECONDS`),
        else the set before (:meth:`kind_trials` at first). A "run, duck underneath" or "run, dive over roll" take
        crouches and rolls on the floor between its strides: steered to the path's pace, 2 of 60 runs along a
        straight path ducked, lost 2.8 m and ended 0.8 m off the line; a 1.1 m/s walk blended from slow, stealthy
        walks (0.4-0.6 m/s) covered 2 m in its first 3 s and ended 0.7 m short."""
        from motiongen.mocap.kinds import MIN_KIND_SECONDS, kinds_of

        offs = self.net.offsets.cpu().numpy()

        def enough(m):
            return float(np.diff(offs)[m].sum() / self.fps) >= MIN_KIND_SECONDS

        mask = self.kind_trials(kinds)
        tags = self.meta.get("trial_tags") or []
        pure = mask & np.array([kinds_of(t) <= set(kinds) for t in tags], dtype=bool)
        mask = pure if enough(pure) else mask
        if pace is not None:
            speed = self.trial_travel_speeds()
            near = mask & (speed >= pace / PATH_PACE_SPREAD) & (speed <= pace * PATH_PACE_SPREAD)
            mask = near if enough(near) else mask
        return mask

    def trial_travel_speeds(self) -> np.ndarray:
        """(K,) median root speed over the floor (m/s) of each bank trial (0 for an empty one)."""
        if getattr(self, "_travel_speeds", None) is None:
            raw = self.net.features.detach().cpu().numpy()
            offs = self.net.offsets.cpu().numpy()
            speed = np.linalg.norm(raw[:, self.layout.slice("root_velocity_xz")].astype(np.float64), axis=1)
            self._travel_speeds = np.array([float(np.median(speed[a:b])) if b > a else 0.0 for a, b in zip(offs[:-1], offs[1:])])
        return self._travel_speeds

    def trial_speeds(self) -> np.ndarray:
        """(K,) mean joint speed (m/s, world) of each bank trial: what "slow" and "fast" sort by."""
        if getattr(self, "_speeds", None) is None:
            self._speeds = np.array([float(np.linalg.norm(np.diff(p, axis=0), axis=-1).mean() * self.fps) if len(p) > 1 else 0.0
                                     for p in self.bank_positions()])
        return self._speeds

    def take_trials(self, take_ids, pace: str | None = None) -> np.ndarray:
        """(K,) bool: the bank trials whose id is in ``take_ids`` (a prompt part's matched takes), of them
        the slower or faster half by mean joint speed for ``pace`` (as :meth:`kind_trials` does). No
        floor on their seconds: a prompt part is as narrow as what it asked for, and the synthesis guards
        a small set against copying (:class:`~motiongen.models.genmm.synthesis.Schedule` ``per_segment``)."""
        ids = [str(t) for t in (self.meta.get("trial_ids") or [])]
        if len(ids) != int(self.net.offsets.shape[0]) - 1:
            raise ValidationError("this genmm bank records no trial ids, so it cannot select takes; rebuild it from a "
                                  "dataset prepared with an index (subset.tsv)")
        wanted = {str(t) for t in take_ids}
        mask = np.array([t in wanted for t in ids], dtype=bool)
        if not mask.any():
            shown = ", ".join(sorted(wanted)[:5]) + (", ..." if len(wanted) > 5 else "")
            raise ValidationError(f"none of the takes {shown} is in this genmm bank")
        if pace is not None:
            if pace not in ("slow", "fast"):
                raise ValidationError(f"pace must be 'slow' or 'fast', got {pace!r}")
            speed = self.trial_speeds()
            median = float(np.median(speed[mask]))
            mask = mask & ((speed <= median) if pace == "slow" else (speed >= median))
        return mask

    def path_pace(self, trials: np.ndarray | None = None) -> tuple[float, float, float]:
        """(natural pace, low, high) m/s of the bank trials ``trials`` (K,) bool (all for None): the median of
        the travelling takes' median root speeds, and their 10th and 90th percentiles (the real speed range a
        path clip may be paced in; :func:`~motiongen.models.genmm.path.pace_range`). Takes that travel move
        at more than 0.3 m/s at the median; a set with none travels at none."""
        from motiongen.models.genmm.path import pace_range

        offs = self.net.offsets.cpu().numpy()
        mask = np.ones(len(offs) - 1, dtype=bool) if trials is None else np.asarray(trials, dtype=bool)
        medians = self.trial_travel_speeds()[mask & (np.diff(offs) > 0)]
        moving = medians[medians > 0.3]
        if moving.size == 0:
            raise ValidationError("none of these takes travels (median root speed over 0.3 m/s), so no clip of them can follow a path")
        return pace_range(moving)

    def schedule_for(self, segments) -> Schedule:
        """The synthesis schedule of a sequence of :class:`~motiongen.mocap.kinds.Segment`: a sequence's
        segments from their kinds; a prompt's parts (segments with ``takes``) from their takes, with the
        near-copy guards adapted to sets of one or two takes (``Schedule.per_segment``: the verbatim-run
        guard measured per part, over the part or the motion its takes hold when that is less, and each
        part kept to its own takes at the finer levels too; :data:`PROMPT_ATTEMPTS` times the attempts).
        A part of one take must not be a copy of it even when the whole clip is not (EVALUATION.md,
        Prompts, has the figures)."""
        total = float(sum(s.seconds for s in segments))
        ends = tuple(float(e) for e in np.cumsum([s.seconds for s in segments]) / total)
        masks = tuple(self.take_trials(s.takes, s.pace) if s.takes is not None
                      else None if (not s.kinds and s.pace is None) else self.kind_trials(s.kinds, s.pace) for s in segments)
        if not any(s.takes is not None for s in segments):
            return Schedule(ends, masks)
        return Schedule(ends, masks, per_segment=True, attempts=PROMPT_ATTEMPTS * self.config.attempts)

    def _sample(self, seeds, frames, dev, kinds: tuple[str, ...] = (), segments=None, loop: bool = False, path=None):
        syn = self.synthesizer
        steer = None
        if path is not None:   # root-path control (issue 24, path.py): longer for the pace warp, steered
            from motiongen.models.genmm.path import Steering, synthesis_frames

            asked, frames = int(frames), synthesis_frames(int(frames))
            steer = Steering.for_plan(path, frames, self.fps, self.layout, self.normalizer, self.weights, travel_of=self._travel)
        if segments is None:
            trials = (self.path_trials(kinds, path.pace) if path is not None else self.kind_trials(kinds)) if kinds else None
            schedule = Schedule((1.0,), (trials,))
        else:
            schedule = self.schedule_for(segments)
        reject = self._is_copy if self.novelty_threshold_m is not None else None
        out, runs, sources = [], [], []
        with single_blas_thread():   # clip-sized products run faster on one BLAS thread (motiongen.core.threads)
            for s in range(0, len(seeds), SYNTH_CHUNK):
                res = syn.run([np.random.default_rng(int(x)) for x in seeds[s:s + SYNTH_CHUNK]], int(frames), reject=reject,
                              schedule=schedule, cyclic=loop, steer=steer)
                out.append(res.X)
                runs.append(res.runs)
                sources += [self._source_summary(row) for row in res.trials]
        # handed to batch() with the clips (see Generator._sample_request): provenance of each clip
        self._made = {"longest_source_run": [float(r) for r in np.concatenate(runs)], "sources": sources, "loop": loop,
                      "path": None if path is None else (path, asked)}
        return torch.from_numpy(np.concatenate(out) / self.weights)   # z-scores, float64

    def _travel(self, X: np.ndarray, fps: float) -> np.ndarray:
        """(N, L) the distance (m) the root of matching-space clips (N, L, F) at ``fps`` covers by each frame,
        integrated as decoding will (the root from the planted feet): what a path clip's steering reads."""
        from motiongen.models.genmm.path import clip_travel
        from motiongen.represent.features import decode

        raw = self.normalizer.denormalize(X / self.weights)
        return clip_travel(lock_root_to_contacts(decode(raw, fps, self.layout), raw[..., self.layout.slice(CONTACT_BLOCK)] > 0.5))

    def batch(self, normalized: torch.Tensor, seeds, **meta) -> PositionBatch:
        raw = self.denormalize(normalized)
        made = self.__dict__.pop("_made", None) or {}  # set by the _sample call that made these clips
        if made and len(made["sources"]) == raw.shape[0]:
            meta = {**meta, "longest_source_run": made["longest_source_run"], "sources": made["sources"]}
        if made.get("loop"):
            raw = remove_net_turn(raw, self.layout, self.fps)
            contacts = raw[..., self.layout.slice(CONTACT_BLOCK)] > 0.5
            positions, travel = self._loop_positions(raw, contacts)
            if not meta.get("segments"):   # a ring has no start of its own: cut it where it is calmest (a sequence keeps its order)
                cut = np.array([calmest_cut(P, t, c) for P, t, c in zip(positions, travel, contacts)])
                if cut.any():
                    raw = np.stack([np.roll(r, -c, axis=0) for r, c in zip(raw, cut)])
                    contacts = raw[..., self.layout.slice(CONTACT_BLOCK)] > 0.5
                    positions, travel = self._loop_positions(raw, contacts)
            meta = {**meta, "loop": True, "loop_root_travel_m": travel.tolist()}
        elif made.get("path") is not None:   # played at its pace, then walked onto the path (path.py)
            from motiongen.models.genmm.path import clip_travel, follow_path, warp_raw

            plan, frames = made["path"]
            travel = clip_travel(lock_root_to_contacts(self.to_positions(raw), raw[..., self.layout.slice(CONTACT_BLOCK)] > 0.5))
            raw = warp_raw(raw, travel, plan, frames, self.fps, self.layout)
            contacts = raw[..., self.layout.slice(CONTACT_BLOCK)] > 0.5
            positions = follow_path(self._positions(raw, contacts), contacts, plan, self.fps)
            meta = {**meta, "path": plan.to_dict()}
        else:
            contacts = raw[..., self.layout.slice(CONTACT_BLOCK)] > 0.5
            positions = self._positions(raw, contacts)
        return PositionBatch(positions, self.skeleton, self.fps, np.asarray(seeds, dtype=np.int64), self.name,
                             {"checkpoint_sha256": self.sha256, "generator": self.name, "config": self.config.to_dict(), **meta},
                             contacts=contacts, hands=self._hands(raw))

    def _hands(self, raw: np.ndarray) -> np.ndarray | None:
        """(N, T, 2, 4) the hands' turns relative to their forearms, from a bank with hand channels (else None)."""
        from motiongen.core import rotations as R
        from motiongen.models.genmm.bank import HAND_BLOCK

        if HAND_BLOCK not in self.layout.names():
            return None
        six = raw[..., self.layout.slice(HAND_BLOCK)]
        return R.make_continuous(R.from_6d(six.reshape(six.shape[:-1] + (2, 6))), axis=1)

    def _loop_positions(self, raw: np.ndarray, contacts: np.ndarray, margin: int = 8) -> tuple[np.ndarray, np.ndarray]:
        """Loop clips (N, T, 62) -> positions (N, T, 19, 3) starting at the origin facing +Z, and each
        loop's root travel per cycle (N, 3) m: frame T (the next cycle's frame 0) is frame 0 moved by it.

        Decoded (and the root re-locked to the planted feet) over the loop extended by ``margin`` frames
        on both sides, so the seam is decoded like any other frame."""
        from motiongen.represent.features import _rotate_y, heading_angles

        T = raw.shape[1]
        m = min(margin, T)
        ext = np.concatenate([raw[:, T - m:], raw, raw[:, :m + 1]], axis=1)
        c_ext = np.concatenate([contacts[:, T - m:], contacts, contacts[:, :m + 1]], axis=1)
        P = self._positions(ext, c_ext)
        out, travel = [], []
        for clip in P:
            origin = clip[m, 0] * np.array([1.0, 0.0, 1.0])
            theta = heading_angles(clip[m:m + 1])[0]
            clip = _rotate_y(clip - origin, np.full(clip.shape[:2], -theta))
            out.append(clip[m:m + T])
            travel.append((clip[m + T, 0] - clip[m, 0]) * np.array([1.0, 0.0, 1.0]))
        out, travel = np.stack(out), np.stack(travel)
        # a foot down for the whole cycle cannot travel: the root's drift over the cycle (a few mm of blending) is
        # spread over its frames and the loop stays where it is (else IK pins that foot once and it jumps at the seam)
        still = contacts.all(axis=1).any(axis=-1)
        out[still] -= (np.arange(T) / T)[None, :, None, None] * travel[still][:, None, None, :]
        travel[still] = 0.0
        return out, travel

    def _source_summary(self, trial_per_patch: np.ndarray) -> list[dict]:
        """The training trials a clip was made from: [{"trial", "tags", "share"}], largest share first."""
        ids = self.meta.get("trial_ids") or []
        tags = self.meta.get("trial_tags") or []
        k, n = np.unique(np.asarray(trial_per_patch), return_counts=True)
        order = np.argsort(-n, kind="stable")
        return [{"trial": str(ids[k[i]]) if k[i] < len(ids) else int(k[i]), "tags": str(tags[k[i]]) if k[i] < len(tags) else "",
                 "share": round(float(n[i] / n.sum()), 3)} for i in order]

    def _positions(self, raw: np.ndarray, contacts: np.ndarray) -> np.ndarray:
        """Raw features (N, T, 74) -> feature positions on rigid bones (``rigid_limbs``), the root path from the
        planted feet (``lock_root``; after the bone lengths, which move the feet)."""
        from motiongen.models.genmm.feet import rigid_limbs

        positions = self.to_positions(raw)
        positions = rigid_limbs(positions, self.skeleton) if self.config.rigid_limbs else positions
        return lock_root_to_contacts(positions, contacts) if self.config.lock_root else positions

    # ---- manifold projection -------------------------------------------------------------------
    def project(self, batch: PositionBatch) -> PositionBatch:
        """Another model's clips (a PositionBatch on the 19 feature joints at this bank's fps) -> the same
        clips re-made from real patches, the matching started from each clip at the coarsest level.

        Seeds, generator name and meta of the input are kept (meta gains ``projected_by``)."""
        if not isinstance(batch, PositionBatch):
            raise ValidationError(f"project takes a PositionBatch, got {type(batch).__name__}")
        if abs(batch.fps - self.fps) > 1e-6:
            raise ValidationError(f"clips are at {batch.fps:g} fps, the bank at {self.fps:g}; resample them first")
        init = self._matching_space(batch.positions)
        syn = self.synthesizer
        frames = batch.num_frames
        # the projection's own draws (which of the best transitions) come from each clip's seed
        rngs = [np.random.default_rng([int(max(s, 0)), 1]) for s in batch.seeds]
        out, sources = [], []
        for s in range(0, len(init), SYNTH_CHUNK):
            res = syn.run(rngs[s:s + SYNTH_CHUNK], frames, init=init[s:s + SYNTH_CHUNK])
            out.append(res.X)
            sources += [self._source_summary(row) for row in res.trials]
        out = np.concatenate(out)
        raw = self.denormalize(torch.from_numpy(out / self.weights))
        contacts = raw[..., self.layout.slice(CONTACT_BLOCK)] > 0.5
        return PositionBatch(self._positions(raw, contacts), self.skeleton, self.fps, batch.seeds,
                             batch.generator, {**batch.meta, "projected_by": self.name, "projection_checkpoint_sha256": self.sha256,
                                               "sources": sources},
                             contacts=contacts, hands=self._hands(raw))

    def _matching_space(self, positions: np.ndarray) -> np.ndarray:
        """Feature positions (N, T, 19, 3) -> (N, T, F) matching-space frames (contacts labelled like the bank's;
        hands, which positions do not show, at rest: they are not matched)."""
        from motiongen.core import rotations as R

        cfg = self.config
        extra = self.layout.width - 62
        rows = []
        for clip in np.asarray(positions, dtype=np.float64):
            contacts = label_contacts(clip, self.fps, cfg.contact_height_m, cfg.contact_speed_mps)
            hands = np.tile(R.to_6d(R.identity((2,))).reshape(-1), (len(clip), 1))[:, :extra]
            rows.append(np.concatenate([encode(clip, self.fps), contacts.astype(np.float64), hands], axis=1))
        return self.normalizer.normalize(np.stack(rows)) * self.weights

    def _reconstruct(self, feats, dev):
        raise ValidationError("use project() for genmm")  # pragma: no cover - reconstruct is overridden

    def reconstruct(self, motion, *, device: str = "cpu") -> PositionBatch:
        """The projection of motions (positions (T, 19, 3) / (N, T, 19, 3) or a PositionBatch) onto the bank."""
        if isinstance(motion, PositionBatch):
            return self.project(motion)
        pos = np.asarray(motion, dtype=np.float64)
        if pos.ndim == 3:
            pos = pos[None]
        if pos.ndim != 4 or pos.shape[2:] != (self.skeleton.num_joints, 3):
            raise ValidationError(f"genmm reconstructs positions (T, 19, 3) or (N, T, 19, 3), got shape {pos.shape}")
        return self.project(PositionBatch(pos, self.skeleton, self.fps, np.full(pos.shape[0], -1), "input"))

    # ---- no latent space ------------------------------------------------------------------------
    latent_shape_text = "(none: genmm has no latent space)"

    def _no_latent(self, *_a, **_k):
        raise ValidationError("genmm is example-based and has no latent space: encode, decode and interpolate are "
                              "available for wgan-gp and vrnn; use project() to put their clips onto real motion")

    encode = decode = interpolate = interpolate_seeds = _no_latent

    def parameter_counts(self) -> dict:
        return {"bank_frames": int(self.net.features.shape[0]), "bank_trials": int(self.net.offsets.shape[0] - 1)}
