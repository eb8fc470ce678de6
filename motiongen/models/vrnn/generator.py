"""The VRNN as a :class:`motiongen.models.base.Generator`.

* sampling: z_t from the prior p(z_t | h_{t-1}) with standard-normal noise drawn per clip from its
  seeded generator (noise (T, 8) in frame order, so a longer clip of a seed starts with the shorter
  one), x_t = the decoder mean (no observation noise), fed back; any length;
* latent of a motion: the posterior means z_1..T (T, 8), teacher-forced (``encode`` -> (N, T, 8));
* ``decode(z)``: free-running generation with the given z_t (h_t from the generated frames);
* ``reconstruct``: teacher-forced, z_t = posterior mean, x_hat_t = decoder mean (the standard VRNN
  reconstruction; h_t sees the real frames);
* ``interpolate(a, b)``: lerp of the two posterior-mean sequences (equal lengths), then ``decode``;
  ``interpolate_seeds``: per-frame noise eps = ((1 - a) eps_A + a eps_B) / sqrt((1 - a)^2 + a^2)
  (keeps eps ~ N(0, I)), then sampling; the ends equal the seeds' own samples.
"""

from __future__ import annotations

import numpy as np
import torch

from motiongen.models.base import Generator, clip_generator
from motiongen.models.vrnn.config import VRNNConfig
from motiongen.models.vrnn.networks import VRNN


class VRNNGenerator(Generator):
    name = "vrnn"
    config_cls = VRNNConfig

    @classmethod
    def build_net(cls, config: VRNNConfig) -> VRNN:
        return VRNN(config)

    @property
    def latent_shape_text(self) -> str:
        return f"T, {self.config.latent_dim}"

    def _is_latent(self, arr: np.ndarray) -> bool:
        return arr.ndim == 2 and arr.shape[1] == self.config.latent_dim

    def _noise(self, seed: int, frames: int) -> torch.Tensor:
        return torch.randn(frames, self.config.latent_dim, generator=clip_generator(seed))

    def _sample(self, seeds, frames, dev):
        noise = torch.stack([self._noise(s, frames) for s in seeds]).to(dev)      # (n, T, 8)
        return self.net.generate(frames, noise=noise)

    def _sample_between(self, seed_a, seed_b, alphas, frames, dev):
        ea, eb = self._noise(seed_a, frames), self._noise(seed_b, frames)
        noise = torch.stack([((1 - t) * ea + t * eb) / float(np.sqrt((1 - t) ** 2 + t ** 2)) for t in map(float, alphas)])
        return self.net.generate(frames, noise=noise.to(dev))

    @torch.no_grad()
    def _encode(self, feats, dev):
        x = self.normalize(torch.as_tensor(feats, dtype=torch.float32).to(dev))
        return self.net(x, use_mean=True)["mu_q"].to("cpu", torch.float64).numpy()

    def _decode(self, lat, dev):
        z = torch.as_tensor(lat, dtype=torch.float32).to(dev)
        return self.net.generate(z.shape[1], z=z)

    @torch.no_grad()
    def _reconstruct(self, feats, dev):
        x = self.normalize(torch.as_tensor(feats, dtype=torch.float32).to(dev))
        return self.net(x, use_mean=True)["x_hat"]
