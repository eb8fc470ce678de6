"""VRNN networks (Chung et al. 2015; report §4 (3), Fig. 5-9). Shapes for the defaults, B = batch:

    feature extractor  x_t (B, 58) -> f1 FC 56 ReLU -> f2 FC 32 ReLU -> x'_t (B, 32)
    prior              h_{t-1} (B, 32) -> phi_mu FC 8, phi_sigma FC 8 + sigmoid   -> p(z_t | h_{t-1})
    encoder            [x'_t, h_{t-1}] (B, 64) -> phi_mu FC 8, phi_sigma FC 8 + sigmoid -> q(z_t | x_t, h_{t-1})
    decoder            [z_t, h_{t-1}] (B, 40) -> psi FC 32 ReLU -> f'1 FC 56 ReLU -> f'2 FC 58 -> x_t mean
                       (``decoder_h=False``: z_t (B, 8) alone, the report's Fig. 8)
    recurrence         LSTM cell, input [x'_t, z_t] (B, 40), state h_t, c_t (B, 32)

The report feeds z_t itself (not a feature phi_z(z_t)) to the LSTM; so does this module.
Standard deviations are ``sigmoid(.) + min_std`` (the floor keeps log sigma finite).
"""

from __future__ import annotations

import torch
from torch import nn

from motiongen.models.vrnn.config import VRNNConfig


def _mlp(dims: list[int], last_relu: bool) -> nn.Sequential:
    layers: list[nn.Module] = []
    for i, (a, b) in enumerate(zip(dims[:-1], dims[1:])):
        layers.append(nn.Linear(a, b))
        if last_relu or i < len(dims) - 2:
            layers.append(nn.ReLU())
    return nn.Sequential(*layers)


class Gaussian(nn.Module):
    """One FC layer each for the mean and the (sigmoid) standard deviation."""

    def __init__(self, d_in: int, d_out: int, min_std: float):
        super().__init__()
        self.mu = nn.Linear(d_in, d_out)
        self.sigma = nn.Linear(d_in, d_out)
        self.min_std = min_std

    def forward(self, h: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        return self.mu(h), torch.sigmoid(self.sigma(h)) + self.min_std


class VRNN(nn.Module):
    def __init__(self, cfg: VRNNConfig):
        super().__init__()
        self.cfg = cfg
        fx = cfg.feature_dims[-1]
        self.features = _mlp([cfg.features, *cfg.feature_dims], last_relu=True)            # f1, f2
        self.prior = Gaussian(cfg.hidden_dim, cfg.latent_dim, cfg.min_std)
        self.encoder = Gaussian(fx + cfg.hidden_dim, cfg.latent_dim, cfg.min_std)
        dec_in = cfg.latent_dim + (cfg.hidden_dim if cfg.decoder_h else 0)
        self.decoder = _mlp([dec_in, fx, *reversed(cfg.feature_dims[:-1]), cfg.features], last_relu=False)  # psi, f'1, f'2
        self.rnn = nn.LSTMCell(fx + cfg.latent_dim, cfg.hidden_dim)

    def initial_state(self, n: int, device) -> tuple[torch.Tensor, torch.Tensor]:
        z = torch.zeros(n, self.cfg.hidden_dim, device=device)
        return z, z.clone()

    def decode_step(self, z: torch.Tensor, h: torch.Tensor) -> torch.Tensor:
        return self.decoder(torch.cat([z, h], dim=1) if self.cfg.decoder_h else z)

    def forward(self, x: torch.Tensor, noise: torch.Tensor | None = None, *, use_mean: bool = False) -> dict:
        """Teacher-forced pass over x (B, T, 58).

        z_t = mu_q + sigma_q * noise_t (noise (B, T, 8); drawn from the global RNG when None), or
        mu_q with ``use_mean``. Returns x_hat (B, T, 58), KL per frame (B, T), mu_q (B, T, 8).
        """
        B, T, _ = x.shape
        xf = self.features(x)                                                  # (B, T, 32)
        h, c = self.initial_state(B, x.device)
        x_hat, kl, mu_qs = [], [], []
        for t in range(T):
            mu_p, sd_p = self.prior(h)                                         # (B, 8)
            mu_q, sd_q = self.encoder(torch.cat([xf[:, t], h], dim=1))         # (B, 8)
            if use_mean:
                z = mu_q
            else:
                eps = torch.randn_like(mu_q) if noise is None else noise[:, t]
                z = mu_q + sd_q * eps
            x_hat.append(self.decode_step(z, h))                               # (B, 58)
            kl.append((torch.log(sd_p / sd_q) + (sd_q ** 2 + (mu_q - mu_p) ** 2) / (2 * sd_p ** 2) - 0.5).sum(dim=1))
            mu_qs.append(mu_q)
            h, c = self.rnn(torch.cat([xf[:, t], z], dim=1), (h, c))
        return {"x_hat": torch.stack(x_hat, 1), "kl": torch.stack(kl, 1), "mu_q": torch.stack(mu_qs, 1)}

    def generate(self, frames: int, *, noise: torch.Tensor | None = None, z: torch.Tensor | None = None) -> torch.Tensor:
        """Free-running generation -> (B, frames, 58): z_t = mu_p + sigma_p * noise_t (B, frames, 8),
        or the given absolute z (B, frames, 8); x_t is the decoder mean, fed back through f1, f2."""
        src = noise if noise is not None else z
        B = src.shape[0]
        h, c = self.initial_state(B, src.device)
        out = []
        for t in range(frames):
            if z is not None:
                zt = z[:, t]
            else:
                mu_p, sd_p = self.prior(h)
                zt = mu_p + sd_p * noise[:, t]
            x = self.decode_step(zt, h)
            out.append(x)
            h, c = self.rnn(torch.cat([self.features(x), zt], dim=1), (h, c))
        return torch.stack(out, 1)


def elbo_terms(net: VRNN, x: torch.Tensor, noise: torch.Tensor | None = None) -> dict:
    """Per-frame mean of the negative ELBO pieces: recon (Gaussian NLL, constant dropped), kl, mse."""
    out = net(x, noise)
    se = ((out["x_hat"] - x) ** 2).sum(dim=2)                                  # (B, T)
    recon = 0.5 * se / net.cfg.recon_std ** 2
    return {"loss": (recon + out["kl"]).mean(), "recon": recon.mean(), "kl": out["kl"].mean(),
            "mse": se.mean() / x.shape[2]}


__all__ = ["VRNN", "Gaussian", "elbo_terms"]
