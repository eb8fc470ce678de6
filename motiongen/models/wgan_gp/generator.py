"""The WGAN-GP as a :class:`motiongen.models.base.Generator`.

* latent: one z in [-1, 1]^512 per window (``encode`` returns (N, 512));
* clips up to one window (4 s) are the generator's output cropped;
* longer clips chain windows: window k+1 starts ``window - chain_overlap`` frames after window k; its
  latent is the best of ``chain_candidates`` uniform draws (from the clip's own seeded generator) at
  matching the previous window's last ``chain_overlap`` frames (MSE in z-score feature space), and
  the overlap is crossfaded with a raised-cosine weight in z-score feature space. The 58-D frame is
  local (heading-frame pose + root rates), so blending two frames blends poses and velocities and
  ``decode`` still integrates one continuous root path. The first window of a long clip is the
  clip of the same seed at 4 s, up to the crossfade;
* ``encode``: latent optimisation — the best of ``encode_candidates`` draws (fixed seed 0), then
  ``encode_steps`` Adam steps on the z-score MSE, z clamped to [-1, 1] after each step.
"""

from __future__ import annotations

import math

import numpy as np
import torch

from motiongen.errors import ValidationError
from motiongen.models.base import Generator, clip_generator
from motiongen.models.wgan_gp.config import WGANGPConfig
from motiongen.models.wgan_gp.networks import WGANGP

_CHUNK = 4096


class WGANGPGenerator(Generator):
    name = "wgan-gp"
    config_cls = WGANGPConfig

    @classmethod
    def build_net(cls, config: WGANGPConfig) -> WGANGP:
        return WGANGP(config)

    @property
    def latent_shape_text(self) -> str:
        return str(self.config.latent_dim)

    def _is_latent(self, arr: np.ndarray) -> bool:
        return arr.ndim == 1 and arr.shape[0] == self.config.latent_dim

    def _G(self, z: torch.Tensor) -> torch.Tensor:
        G = self.net.generator
        return torch.cat([G(z[i:i + _CHUNK]) for i in range(0, z.shape[0], _CHUNK)]) if z.shape[0] else z.new_zeros((0, self.config.window, self.config.features))

    def _uniform(self, g: torch.Generator, *shape) -> torch.Tensor:
        return torch.rand(*shape, self.config.latent_dim, generator=g) * 2.0 - 1.0

    # ---- sampling ------------------------------------------------------------------------------
    def _sample(self, seeds, frames, dev):
        gens = [clip_generator(s) for s in seeds]
        z0 = torch.stack([self._uniform(g) for g in gens]).to(dev)
        return self._chain(self._G(z0), gens, frames, dev)

    def _chain(self, first: torch.Tensor, gens, frames: int, dev) -> torch.Tensor:
        """Extend (n, W, F) first windows to (n, frames, F) by matched, crossfaded windows."""
        cfg = self.config
        W, O = cfg.window, cfg.chain_overlap
        out = first
        if frames > W and not gens:
            raise ValidationError("clips longer than one window need a seeded generator")
        n = first.shape[0]
        w = torch.tensor([0.5 - 0.5 * math.cos(math.pi * (i + 0.5) / O) for i in range(O)], dtype=out.dtype, device=dev)[None, :, None] if O else None
        while out.shape[1] < frames:
            C = cfg.chain_candidates
            cand_z = torch.stack([self._uniform(g, C) for g in gens]).to(dev)                    # (n, C, latent)
            cand = self._G(cand_z.reshape(n * C, -1)).reshape(n, C, W, -1)                       # (n, C, W, F)
            if O:
                tail = out[:, -O:]                                                               # (n, O, F)
                err = ((cand[:, :, :O] - tail[:, None]) ** 2).mean(dim=(2, 3))                   # (n, C)
                best = cand[torch.arange(n, device=dev), err.argmin(dim=1)]                      # (n, W, F)
                blended = (1 - w) * tail + w * best[:, :O]
                out = torch.cat([out[:, :-O], blended, best[:, O:]], dim=1)
            else:
                out = torch.cat([out, cand[:, 0]], dim=1)
        return out[:, :frames]

    def _sample_between(self, seed_a, seed_b, alphas, frames, dev):
        if frames > self.config.window:
            raise ValidationError(f"wgan-gp interpolates one window: at most {self.config.window / self.fps:g} s "
                                  f"({self.config.window} frames), got {frames} frames")
        za, zb = (self._uniform(clip_generator(s)) for s in (seed_a, seed_b))
        z = torch.stack([(1 - float(t)) * za + float(t) * zb for t in alphas]).to(dev)
        return self._G(z)[:, :frames]

    # ---- manifold operations ---------------------------------------------------------------------
    def _encode(self, feats: np.ndarray, dev) -> np.ndarray:
        cfg = self.config
        T = feats.shape[1]
        if T > cfg.window:
            raise ValidationError(f"wgan-gp encodes one window: at most {cfg.window} frames, got {T}")
        target = self.normalize(torch.as_tensor(feats, dtype=torch.float32).to(dev))          # (N, T, F)
        with torch.no_grad():
            cand_z = self._uniform(clip_generator(0), cfg.encode_candidates).to(dev)           # (C, latent)
            cand = self._G(cand_z)[:, :T]                                                      # (C, T, F)
            err = torch.cdist(target.flatten(1), cand.flatten(1))                              # (N, C)
            z = cand_z[err.argmin(dim=1)].clone()
        G = self.net.generator
        req = [p.requires_grad for p in G.parameters()]
        for p in G.parameters():
            p.requires_grad_(False)
        try:
            with torch.enable_grad():
                z.requires_grad_(True)
                opt = torch.optim.Adam([z], lr=cfg.encode_lr)
                for _ in range(cfg.encode_steps):
                    opt.zero_grad()
                    loss = ((G(z)[:, :T] - target) ** 2).mean(dim=(1, 2)).sum()
                    loss.backward()
                    opt.step()
                    with torch.no_grad():
                        z.clamp_(-1.0, 1.0)
        finally:
            for p, r in zip(G.parameters(), req):
                p.requires_grad_(r)
        return z.detach().to("cpu", torch.float64).numpy()

    def _decode(self, lat, dev):
        return self._G(torch.as_tensor(lat, dtype=torch.float32).to(dev))

    def _reconstruct(self, feats, dev):
        z = self._encode(feats, dev)
        with torch.no_grad():
            return self._decode(z, dev)[:, :feats.shape[1]]
