"""The common Generator interface of the models (docs/architecture.md §5).

A Generator wraps trained networks plus what is needed to turn their output into joint positions:
the z-score normalizer, the feature layout and the skeleton, all read from the checkpoint. Every
random draw comes from a local ``torch.Generator`` seeded per clip (clip i of ``sample(n, s, seed)``
uses seed ``seed + i``, so ``sample(1, s, seed + i)`` reproduces it); global RNG state is never read
or changed. Noise is drawn on the CPU and then moved, so a seed means the same latent on every device.

Motions handed to ``encode``/``reconstruct``/``interpolate`` are either *raw* (un-normalized) features
``(T, 58)`` / ``(N, T, 58)`` or feature-joint positions ``(T, 19, 3)`` / ``(N, T, 19, 3)`` in meters
at the model's fps (30), or a :class:`PositionBatch`. Positions are encoded with
:func:`motiongen.represent.encode`, so their start position and heading do not matter.
"""

from __future__ import annotations

import contextlib
from pathlib import Path
from typing import Any, ClassVar

import numpy as np
import torch

from motiongen.core.motion import PositionBatch
from motiongen.core.skeleton import Skeleton
from motiongen.errors import CheckpointError, ValidationError
from motiongen.models.checkpoint import save_checkpoint
from motiongen.represent.features import NUM_JOINTS, FeatureLayout, decode, encode
from motiongen.represent.normalize import Normalizer

from motiongen.core import TRAIN_FPS as DEFAULT_FPS  # noqa: E402 - the one 30-fps constant
from motiongen.core.device import resolve_device  # noqa: E402,F401 - re-exported: the one definition
from motiongen.core.length import MAX_CLIP_SECONDS, clip_frames  # noqa: E402


@contextlib.contextmanager
def reproducible(device: torch.device):
    """Network inference whose result does not depend on thread count, load or memory alignment.

    On the CPU, oneDNN (mkldnn) convolutions picked different kernels from run to run with 2 threads
    (the WGAN-GP's samples differed by up to 1e-4 m between identical runs; measured in
    ``tests/models/test_models.py``); torch's own convolution path gives the same bits with 1 or 2
    threads, so sampling runs with oneDNN off (about 5x slower for the WGAN-GP, 11 ms per clip).
    """
    if device.type != "cpu":
        yield
        return
    before = torch.backends.mkldnn.enabled
    torch.backends.mkldnn.enabled = False  # (the flags() context also sets TF32 options, with a warning)
    try:
        yield
    finally:
        torch.backends.mkldnn.enabled = before


def clip_generator(seed: int) -> torch.Generator:
    g = torch.Generator(device="cpu")
    g.manual_seed(int(seed))
    return g


def check_seed(seed) -> int:
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or not 0 <= int(seed) < 2**63:
        raise ValidationError(f"seed must be an integer in [0, 2**63), got {seed!r}")
    return int(seed)


class Generator:
    """Base class: subclasses set ``name``/``config_cls`` and implement the ``_``-prefixed hooks."""

    name: ClassVar[str] = "generator"
    config_cls: ClassVar[type] = object

    # ---- capabilities (class attributes: what the clip engine may ask of this generator) ----------
    #: ``kinds=`` (kinds of motion, :mod:`motiongen.mocap.kinds`) and sequences of kinds steer it
    supports_kinds: ClassVar[bool] = False
    #: ``loop=True`` (seamless cyclic clips) is supported
    supports_loop: ClassVar[bool] = False
    #: it can follow a root path (:class:`~motiongen.core.path.PathPlan`, ``sample_frames(path=)``)
    supports_path: ClassVar[bool] = False
    #: its clips are made from real motion patches already: projection (``--project``) leaves them as they are
    example_based: ClassVar[bool] = False
    #: it can project another generator's clips onto real motion (``project(batch)``)
    projects: ClassVar[bool] = False
    #: a clip's bytes do not depend on the batch it is sampled in, so seeds may be sampled together; a
    #: network is sampled one clip at a time on one thread (a batched or multi-threaded convolution may
    #: round differently with the batch shape or the thread count)
    batch_independent: ClassVar[bool] = False

    def __init__(self, config, net: torch.nn.Module, *, normalizer: Normalizer, layout: FeatureLayout,
                 skeleton: Skeleton, sha256: str | None = None, meta: dict | None = None, fps: float = DEFAULT_FPS):
        if normalizer.mean.shape[0] != layout.width:
            raise ValidationError(f"normalizer has {normalizer.mean.shape[0]} features, layout {layout.width}")
        if skeleton.num_joints != NUM_JOINTS:
            raise ValidationError(f"expected the {NUM_JOINTS}-joint feature skeleton, got {skeleton.num_joints} joints")
        self.config = config
        self.net = net.eval()
        self.normalizer = normalizer
        self.layout = layout
        self.skeleton = skeleton
        self.sha256 = sha256
        self.meta = dict(meta or {})
        self.fps = float(fps)
        self._mean = torch.as_tensor(normalizer.mean, dtype=torch.float32)
        self._std = torch.as_tensor(normalizer.std, dtype=torch.float32)

    # ---- construction -------------------------------------------------------------------------
    @classmethod
    def build_net(cls, config) -> torch.nn.Module:  # pragma: no cover - abstract
        raise NotImplementedError

    @classmethod
    def net_from_state(cls, config, state_dict: dict) -> torch.nn.Module:
        """The module holding a checkpoint's tensors: by default the config's network, loaded strictly."""
        net = cls.build_net(config)
        net.load_state_dict(state_dict, strict=True)
        return net

    @classmethod
    def from_checkpoint(cls, ckpt: dict) -> "Generator":
        where = ckpt.get("path", "checkpoint")
        try:
            config = cls.config_cls.from_dict(ckpt["config"])
            normalizer = Normalizer.from_dict(ckpt["normalizer"])
            layout = FeatureLayout.from_dict(ckpt["layout"])
            skeleton = Skeleton.from_dict(ckpt["skeleton"])
        except (ValidationError, KeyError, TypeError, ValueError) as e:
            raise CheckpointError(f"{where}: invalid checkpoint contents: {e}") from None
        try:
            net = cls.net_from_state(config, ckpt["state_dict"])
        except (RuntimeError, ValidationError) as e:
            first = str(e).strip().splitlines()
            raise CheckpointError(f"{where}: weights do not fit the {cls.name} network of its config: "
                                  f"{' '.join(first[:3])[:400]}") from None
        meta = dict(ckpt.get("meta", {}))
        return cls(config, net, normalizer=normalizer, layout=layout, skeleton=skeleton,
                   sha256=ckpt.get("sha256"), meta=meta, fps=float(meta.get("fps", DEFAULT_FPS)))

    def save(self, path: str | Path, *, meta: dict | None = None, training: dict | None = None) -> Path:
        """Write the shippable checkpoint (weights + config + skeleton + layout + normalizer)."""
        return save_checkpoint(path, generator=self.name, config=self.config.to_dict(), skeleton=self.skeleton.to_dict(),
                               layout=self.layout.to_dict(), normalizer=self.normalizer.to_dict(),
                               state_dict=self.net.state_dict(), meta={**self.meta, "fps": self.fps, **(meta or {})},
                               training=training)

    # ---- helpers ------------------------------------------------------------------------------
    def _device(self, device) -> torch.device:
        dev = resolve_device(device)
        self.net.to(dev).eval()
        return dev

    #: the longest clip this generator makes (seconds); subclasses may lower it
    max_seconds: ClassVar[float] = MAX_CLIP_SECONDS

    def frames_for(self, seconds: float) -> int:
        """Frames of a clip of ``seconds`` at the model's fps (:func:`motiongen.core.length.clip_frames`)."""
        limit = min(self.max_seconds, self.seconds_limit())
        try:
            return clip_frames(seconds, self.fps, max_seconds=limit, who=self.name if limit < MAX_CLIP_SECONDS else "")
        except ValueError as e:
            raise ValidationError(str(e)) from None

    def seconds_limit(self) -> float:
        """The longest clip of this model's config (seconds); the class limit unless a config lowers it."""
        return self.max_seconds

    def normalize(self, raw: torch.Tensor) -> torch.Tensor:
        return (raw - self._mean.to(raw.device)) / self._std.to(raw.device)

    def denormalize(self, z: torch.Tensor) -> np.ndarray:
        return z.detach().to("cpu", torch.float64).numpy() * self.normalizer.std + self.normalizer.mean

    def as_features(self, motion) -> np.ndarray:
        """A motion (see module doc) -> raw features (N, T, 58) float64."""
        if isinstance(motion, PositionBatch):
            if abs(motion.fps - self.fps) > 1e-6:
                raise ValidationError(f"motion is at {motion.fps:g} fps, the model at {self.fps:g}; resample it first")
            motion = motion.positions
        arr = np.asarray(motion, dtype=np.float64)
        W = self.layout.width
        if arr.ndim in (2, 3) and arr.shape[-1] == W:
            feats = arr[None] if arr.ndim == 2 else arr
        elif arr.ndim in (3, 4) and arr.shape[-2:] == (NUM_JOINTS, 3):
            pos = arr[None] if arr.ndim == 3 else arr
            feats = np.stack([encode(p, self.fps, self.layout) for p in pos])
        else:
            raise ValidationError(f"expected features (T, {W}) / (N, T, {W}) or positions (T, {NUM_JOINTS}, 3) / "
                                  f"(N, T, {NUM_JOINTS}, 3), got shape {arr.shape}")
        if feats.shape[1] < 2:
            raise ValidationError("a motion needs at least 2 frames")
        if not np.all(np.isfinite(feats)):
            raise ValidationError("motion contains NaN or inf")
        return feats

    def to_positions(self, raw_features: np.ndarray) -> np.ndarray:
        """Raw features (N, T, 58) -> positions (N, T, 19, 3), each clip from the origin facing +Z."""
        return decode(raw_features, self.fps, self.layout)

    def batch(self, normalized: torch.Tensor, seeds, **meta) -> PositionBatch:
        raw = self.denormalize(normalized)
        return PositionBatch(self.to_positions(raw), self.skeleton, self.fps, np.asarray(seeds, dtype=np.int64), self.name,
                             {"checkpoint_sha256": self.sha256, "generator": self.name, "config": self.config.to_dict(), **meta})

    def _seeds(self, n, seed) -> list[int]:
        if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
            raise ValidationError(f"n must be a positive integer, got {n!r}")
        seed = check_seed(seed)
        if seed + int(n) > 2**63:
            raise ValidationError("seed + n must stay below 2**63")
        return [seed + i for i in range(int(n))]

    # ---- the interface ------------------------------------------------------------------------
    def check_kinds(self, kinds) -> tuple[str, ...]:
        """Validated kinds; a generator that cannot be steered by kind refuses any."""
        from motiongen.mocap.kinds import check_kinds

        try:
            kinds = check_kinds(kinds)
        except ValueError as e:
            raise ValidationError(str(e)) from None
        if kinds and not self.supports_kinds:
            raise ValidationError(f"{self.name} cannot be asked for a kind of motion (it has no class conditioning that "
                                  f"measurably works); use genmm for --kind {' --kind '.join(kinds)}")
        return kinds

    def check_request(self, seconds, kinds=None, sequence=None, loop: bool = False):
        """Validated (seconds, kinds, segments, loop) of a request: ``sequence`` is a text like
        "walk:4,run:6" or a list of :class:`~motiongen.mocap.kinds.Segment` (then ``seconds`` may be None:
        the segments' total); kinds and sequence exclude each other."""
        from motiongen.mocap.kinds import Segment, parse_sequence

        kinds = self.check_kinds(kinds)
        segments = None
        if sequence is not None:
            if kinds:
                raise ValidationError("give kinds or a sequence, not both (a sequence names the kind of each segment)")
            try:
                segments = parse_sequence(sequence) if isinstance(sequence, str) else tuple(sequence)
            except ValueError as e:
                raise ValidationError(str(e)) from None
            if not segments or not all(isinstance(x, Segment) for x in segments):
                raise ValidationError("sequence must be a text like 'walk:4,run:6' or a list of Segment")
            self.check_kinds([k for x in segments for k in x.kinds] or None)
            if not self.supports_kinds:
                raise ValidationError(f"{self.name} cannot make sequences of kinds; use genmm")
            total = float(sum(x.seconds for x in segments))
            if seconds is not None and abs(float(seconds) - total) > 1e-6:
                raise ValidationError(f"seconds ({seconds:g}) and the sequence's total ({total:g} s) differ; give one of them")
            seconds = total
        if seconds is None:
            raise ValidationError("seconds is required (or a sequence, whose segments give the length)")
        if loop and not self.supports_loop:
            raise ValidationError(f"{self.name} cannot make seamless loops; use genmm for --loop")
        return seconds, kinds, segments, bool(loop)

    def check_loop_frames(self, frames: int) -> None:
        """Refuse a loop too short for this generator (ValidationError); generators that loop override it."""

    def _sample_request(self, seeds, frames, dev, kinds: tuple[str, ...], segments=None, loop: bool = False, path=None):
        extra = {"kinds": kinds} if kinds else {}
        if segments is not None:
            extra["segments"] = segments
        if loop:
            extra["loop"] = True
        if path is not None:
            extra["path"] = path
        return self._sample(seeds, frames, dev, **extra)

    @staticmethod
    def _request_meta(kinds, segments, loop) -> dict:
        from motiongen.mocap.kinds import segment_bounds

        meta = {"kinds": list(kinds)} if kinds else {}
        if segments is not None:
            meta["segments"] = [{**s.to_dict(), "start_s": a, "end_s": b} for s, (a, b) in zip(segments, segment_bounds(segments))]
        return meta

    @torch.no_grad()
    def sample_normalized(self, n: int, frames: int, seed: int, *, device="cpu", kinds=None) -> torch.Tensor:
        """(n, frames, 58) z-scored features; clip i from seed ``seed + i``."""
        kinds = self.check_kinds(kinds)
        dev = self._device(device)
        with reproducible(dev):
            return self._sample_request(self._seeds(n, seed), int(frames), dev, kinds)

    def sample(self, n: int, seconds: float | None, seed: int, *, device: str = "cpu", kinds=None, sequence=None,
               loop: bool = False) -> PositionBatch:
        """``n`` clips of ``seconds`` at ``fps``; clip i is reproducible from seed ``seed + i``.

        ``kinds``: kinds of motion to make; ``sequence``: segments of kinds one after another ("walk:4,run:6",
        ``seconds`` then comes from it); ``loop``: seamless cyclic clips (generators that support them)."""
        return self.sample_seeds(self._seeds(n, seed), seconds, device=device, kinds=kinds, sequence=sequence, loop=loop)

    def sample_seeds(self, seeds, seconds: float | None, *, device: str = "cpu", kinds=None, sequence=None,
                     loop: bool = False) -> PositionBatch:
        """One clip per given seed (clip i equals ``sample(1, seconds, seeds[i])``)."""
        seeds = [check_seed(s) for s in seeds]
        if not seeds:
            raise ValidationError("sample_seeds needs at least one seed")
        seconds, kinds, segments, loop = self.check_request(seconds, kinds, sequence, loop)
        frames = self.frames_for(seconds)
        if loop:
            self.check_loop_frames(frames)
        dev = self._device(device)
        with torch.no_grad():
            with reproducible(dev):
                z = self._sample_request(seeds, frames, dev, kinds, segments, loop)
        return self.batch(z, seeds, seconds=float(seconds), device=str(dev), **self._request_meta(kinds, segments, loop))

    def sample_frames(self, seeds, frames: int, seconds: float, *, kinds: tuple[str, ...] = (), segments=None,
                      loop: bool = False, device: str = "cpu", path=None) -> PositionBatch:
        """One clip of ``frames`` per seed, for a request the clip engine has validated already
        (:mod:`motiongen.clips.request`: seeds, length, kinds, segments, loop and ``path``, a
        :class:`~motiongen.core.path.PathPlan` for generators that :attr:`supports_path`, are not checked again).

        A batch-independent generator samples the seeds together; a network one at a time on one
        thread, so a clip's bytes depend only on its seed (see :attr:`batch_independent`)."""
        dev = self._device(device)
        meta = dict(seconds=float(seconds), device=str(dev), **self._request_meta(kinds, segments, loop))
        if self.batch_independent:
            with torch.no_grad(), reproducible(dev):
                z = self._sample_request(list(seeds), int(frames), dev, kinds, segments, loop, path)
            return self.batch(z, seeds, **meta)
        threads = torch.get_num_threads()
        torch.set_num_threads(1)
        try:
            parts = []
            for s in seeds:
                with torch.no_grad(), reproducible(dev):
                    z = self._sample_request([int(s)], int(frames), dev, kinds, segments, loop, path)
                parts.append(self.batch(z, [s], **meta))
        finally:
            torch.set_num_threads(threads)
        first = parts[0]
        return PositionBatch(np.concatenate([p.positions for p in parts]), first.skeleton, first.fps, np.asarray(seeds, dtype=np.int64),
                             first.generator, first.meta)

    def encode(self, motion, *, device: str = "cpu") -> np.ndarray:
        """Latents of motions (see subclasses for their shape)."""
        dev = self._device(device)
        return self._encode(self.as_features(motion), dev)

    def decode(self, latents, *, device: str = "cpu") -> PositionBatch:
        """Latents (as returned by ``encode``, batched) -> PositionBatch (seeds -1: not from a seed)."""
        dev = self._device(device)
        lat = self._check_latents(latents)
        with torch.no_grad():
            with reproducible(dev):
                z = self._decode(lat, dev)
        return self.batch(z, [-1] * z.shape[0], source="decode")

    def reconstruct(self, motion, *, device: str = "cpu") -> PositionBatch:
        """The model's reconstruction of motions (seeds -1)."""
        dev = self._device(device)
        feats = self.as_features(motion)
        z = self._reconstruct(feats, dev)
        return self.batch(z, [-1] * z.shape[0], source="reconstruct")

    def interpolate(self, a, b, steps: int, *, device: str = "cpu") -> PositionBatch:
        """``steps`` clips from a to b (both ends included): a and b are two motions, or two latents.

        A latent is recognised by its shape (``latent_shape``); anything else is taken as a motion
        and encoded first. Batched inputs are not accepted here (one a, one b).
        """
        steps = self._check_steps(steps)
        dev = self._device(device)
        la, lb = (self._latent_of(x, dev) for x in (a, b))
        if la.shape != lb.shape:
            raise ValidationError(f"a and b have latents of different shapes {la.shape} and {lb.shape}; give motions of equal length")
        alphas = np.linspace(0.0, 1.0, steps)
        lat = np.stack([self._lerp(la, lb, t) for t in alphas])
        with torch.no_grad():
            with reproducible(dev):
                z = self._decode(lat, dev)
        return self.batch(z, [-1] * steps, source="interpolate", alphas=alphas.tolist())

    def interpolate_seeds(self, seed_a: int, seed_b: int, steps: int, seconds: float, *, device: str = "cpu") -> PositionBatch:
        """Latent interpolation between the clips that seeds a and b sample (each end equals ``sample(1, seconds, seed)``)."""
        steps = self._check_steps(steps)
        frames = self.frames_for(seconds)
        dev = self._device(device)
        alphas = np.linspace(0.0, 1.0, steps)
        with torch.no_grad():
            with reproducible(dev):
                z = self._sample_between(check_seed(seed_a), check_seed(seed_b), alphas, frames, dev)
        return self.batch(z, [-1] * steps, source="interpolate_seeds", seed_a=int(seed_a), seed_b=int(seed_b),
                          alphas=alphas.tolist(), seconds=float(seconds))

    # ---- shared pieces of interpolate -----------------------------------------------------------
    def _check_steps(self, steps) -> int:
        if isinstance(steps, bool) or not isinstance(steps, (int, np.integer)) or steps < 2:
            raise ValidationError(f"steps must be an integer >= 2, got {steps!r}")
        return int(steps)

    def _latent_of(self, x, dev) -> np.ndarray:
        arr = x.positions if isinstance(x, PositionBatch) else np.asarray(x, dtype=np.float64)
        if self._is_latent(arr):
            return arr
        feats = self.as_features(arr)
        if feats.shape[0] != 1:
            raise ValidationError(f"interpolate takes one motion for a and one for b, got a batch of {feats.shape[0]}")
        return self._encode(feats, dev)[0]

    def _check_latents(self, latents) -> np.ndarray:
        lat = np.asarray(latents, dtype=np.float64)
        if self._is_latent(lat):
            lat = lat[None]
        if lat.ndim < 2 or not self._is_latent(lat[0]):
            raise ValidationError(f"latents must have shape (N, {self.latent_shape_text}), got {lat.shape}")
        if not np.all(np.isfinite(lat)):
            raise ValidationError("latents contain NaN or inf")
        return lat

    # ---- subclass hooks -----------------------------------------------------------------------
    latent_shape_text: ClassVar[str] = "..."

    def _is_latent(self, arr: np.ndarray) -> bool:  # pragma: no cover - abstract
        raise NotImplementedError

    def _lerp(self, a: np.ndarray, b: np.ndarray, t: float) -> np.ndarray:
        return (1.0 - t) * a + t * b

    def _sample(self, seeds: list[int], frames: int, dev) -> torch.Tensor:  # pragma: no cover
        raise NotImplementedError

    def _sample_between(self, seed_a: int, seed_b: int, alphas, frames: int, dev) -> torch.Tensor:  # pragma: no cover
        raise NotImplementedError

    def _encode(self, feats: np.ndarray, dev) -> np.ndarray:  # pragma: no cover
        raise NotImplementedError

    def _decode(self, lat: np.ndarray, dev) -> torch.Tensor:  # pragma: no cover
        raise NotImplementedError

    def _reconstruct(self, feats: np.ndarray, dev) -> torch.Tensor:  # pragma: no cover
        raise NotImplementedError

    def parameter_counts(self) -> dict[str, Any]:
        return {name: sum(p.numel() for p in m.parameters()) for name, m in self.net.named_children()}
