"""WGAN-GP networks (report §4 (2), Fig. 2 and 3): temporal convolutions over all 58 features.

Shapes for the defaults (B = batch), features as channels of a Conv1d over time::

    Critic     x (B, 120, 58) -> (B, 58, 120)
               conv k15 s2, 64   -> (B, 64, 60)   LeakyReLU(0.2), Dropout(0.25)
               conv k15 s4, 128  -> (B, 128, 15)  LeakyReLU(0.2), Dropout(0.25)
               FC 1920 -> 1                        (no sigmoid: a Wasserstein critic)
    Generator  z (B, 512) ~ U(-1, 1)
               FC 512 -> 1920 -> (B, 128, 15)      LeakyReLU(0.2)
               x4 nearest, conv k15, 64  -> (B, 64, 60)   BatchNorm, LeakyReLU(0.2)
               x2 nearest, conv k15, 58  -> (B, 58, 120)  4 * tanh  -> (B, 120, 58) z-scores

The report's Conv2D with a 58-wide kernel and stride 58 over the feature axis is exactly a Conv1d
with the 58 features as input channels. The report's "convolution (kernel 15) with ×4 temporal
upsampling" is read as nearest-neighbour upsampling followed by a 'same' convolution (default,
``upsample="nearest"``); ``upsample="transpose"`` is the other reading, a stride-4 transposed
convolution (the critic's inverse), which in our runs left a period-4 checkerboard ripple in the
motion (MODELS.md).
"""

from __future__ import annotations

import torch
from torch import nn

from motiongen.models.wgan_gp.config import WGANGPConfig


class Critic(nn.Module):
    def __init__(self, cfg: WGANGPConfig):
        super().__init__()
        layers = []
        c_in, length = cfg.features, cfg.window
        for c_out, s in zip(cfg.critic_channels, cfg.critic_strides):
            layers += [nn.Conv1d(c_in, c_out, cfg.kernel, stride=s, padding=cfg.kernel // 2),
                       nn.LeakyReLU(cfg.slope), nn.Dropout(cfg.dropout)]
            c_in, length = c_out, -(-length // s)
        self.convs = nn.Sequential(*layers)
        self.fc = nn.Linear(c_in * length, 1)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """x (B, T, F) -> (B,) critic scores."""
        h = self.convs(x.transpose(1, 2))         # (B, C, T / prod(strides))
        return self.fc(h.flatten(1)).squeeze(1)


def _upsampling_conv(c_in: int, c_out: int, kernel: int, scale: int, mode: str) -> nn.Module:
    if mode == "nearest":
        return nn.Sequential(nn.Upsample(scale_factor=scale, mode="nearest"), nn.Conv1d(c_in, c_out, kernel, padding=kernel // 2))
    # (L - 1) s - 2p + k + op = L s  <=>  2p - op = k - s
    pad = max(0, -(-(kernel - scale) // 2))
    out_pad = 2 * pad - (kernel - scale)
    return nn.ConvTranspose1d(c_in, c_out, kernel, stride=scale, padding=pad, output_padding=out_pad)


class TemporalGenerator(nn.Module):
    def __init__(self, cfg: WGANGPConfig):
        super().__init__()
        self.cfg = cfg
        c0 = cfg.gen_channels[0]
        self.fc = nn.Linear(cfg.latent_dim, c0 * cfg.base_length)
        self.act = nn.LeakyReLU(cfg.slope)
        chans = list(cfg.gen_channels[1:]) + [cfg.features]
        ups, norms = [], []
        c_in = c0
        for i, (c_out, s) in enumerate(zip(chans, cfg.gen_upsample)):
            ups.append(_upsampling_conv(c_in, c_out, cfg.kernel, s, cfg.upsample))
            if i < len(chans) - 1:
                norms.append(nn.BatchNorm1d(c_out))
            c_in = c_out
        self.ups = nn.ModuleList(ups)
        self.norms = nn.ModuleList(norms)

    def forward(self, z: torch.Tensor) -> torch.Tensor:
        """z (B, latent) -> (B, window, features) z-scored features."""
        h = self.act(self.fc(z)).view(z.shape[0], self.cfg.gen_channels[0], self.cfg.base_length)  # (B, 128, 15)
        for up, norm in zip(self.ups[:-1], self.norms):
            h = self.act(norm(up(h)))                                                               # (B, 64, 60)
        h = self.ups[-1](h)                                                                         # (B, 58, 120)
        return self.cfg.output_scale * torch.tanh(h).transpose(1, 2)


class WGANGP(nn.Module):
    """Both networks in one module so one state_dict holds them (``generator.*``, ``critic.*``)."""

    def __init__(self, cfg: WGANGPConfig):
        super().__init__()
        self.generator = TemporalGenerator(cfg)
        self.critic = Critic(cfg)
