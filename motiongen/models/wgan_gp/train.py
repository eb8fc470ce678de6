"""WGAN-GP training (Gulrajani et al. 2017, Algorithm 1) with the report's settings.

One epoch = one pass of the critic over the shuffled training windows in batches of ``batch_size``;
after every ``n_critic`` critic steps (counted across epochs) the generator takes one step. Critic
loss ``D(G(z)) - D(x) + lambda (||grad D(x_hat)|| - 1)^2`` with x_hat uniformly mixed per window;
generator loss ``-D(G(z))``; both Adam. The critic runs in train mode (dropout on) for both losses.

Validation (each epoch, its own fixed-seed latents, critic in eval mode): the Wasserstein estimate
``mean D(val) - mean D(G(z_fixed))`` and the z-score MSE between the per-feature mean/std of the
generated and the validation windows (``val_moment_err``, a cheap mode-coverage check).
"""

from __future__ import annotations

import torch

from motiongen.models.wgan_gp.config import WGANGPConfig
from motiongen.models.wgan_gp.generator import WGANGPGenerator
from motiongen.models.wgan_gp.networks import WGANGP

NAME = "wgan-gp"
CONFIG = WGANGPConfig
CURVES = [("critic (train)", ["train_critic_loss", "train_wdist", "train_gp"]),
          ("generator (train)", ["train_gen_loss"]),
          ("validation", ["val_wdist", "val_moment_err"])]
POSTFIX = ["train_wdist", "val_wdist", "train_gen_loss"]


def gradient_penalty(critic, real: torch.Tensor, fake: torch.Tensor) -> torch.Tensor:
    eps = torch.rand(real.shape[0], 1, 1, device=real.device)
    mix = (eps * real + (1 - eps) * fake).requires_grad_(True)
    grad, = torch.autograd.grad(critic(mix).sum(), mix, create_graph=True)
    return ((grad.flatten(1).norm(dim=1) - 1.0) ** 2).mean()


class Trainer:
    def __init__(self, cfg: WGANGPConfig, data, device: torch.device):
        self.cfg, self.data, self.device = cfg, data, device
        self.net = WGANGP(cfg).to(device)
        G, D = self.net.generator, self.net.critic
        self.opt_g = torch.optim.Adam(G.parameters(), lr=cfg.lr, betas=(cfg.beta1, cfg.beta2))
        self.opt_d = torch.optim.Adam(D.parameters(), lr=cfg.lr, betas=(cfg.beta1, cfg.beta2))
        self.train_x = data.train.to(device)
        self.val_x = data.val.to(device)
        self.critic_steps = 0
        self.gen_steps = 0
        g = torch.Generator().manual_seed(1_000_003)
        self.val_z = (torch.rand(max(256, self.val_x.shape[0]), cfg.latent_dim, generator=g) * 2 - 1).to(device)

    def z(self, n: int) -> torch.Tensor:
        return torch.rand(n, self.cfg.latent_dim, device=self.device) * 2 - 1

    def train_step(self, real: torch.Tensor) -> dict:
        """One critic step (and a generator step after every n_critic of them)."""
        G, D, cfg = self.net.generator, self.net.critic, self.cfg
        G.train(); D.train()
        with torch.no_grad():
            fake = G(self.z(real.shape[0]))
        d_real, d_fake = D(real).mean(), D(fake).mean()
        gp = gradient_penalty(D, real, fake)
        loss_d = d_fake - d_real + cfg.gp_lambda * gp
        self.opt_d.zero_grad(set_to_none=True)
        loss_d.backward()
        self.opt_d.step()
        self.critic_steps += 1
        out = {"critic_loss": loss_d.item(), "wdist": (d_real - d_fake).item(), "gp": gp.item()}
        if self.critic_steps % cfg.n_critic == 0:
            for p in D.parameters():
                p.requires_grad_(False)
            loss_g = -D(G(self.z(cfg.batch_size))).mean()
            self.opt_g.zero_grad(set_to_none=True)
            loss_g.backward()
            self.opt_g.step()
            for p in D.parameters():
                p.requires_grad_(True)
            self.gen_steps += 1
            out["gen_loss"] = loss_g.item()
        return out

    def train_epoch(self, epoch: int) -> dict:
        x = self.train_x
        perm = torch.randperm(x.shape[0], device="cpu").to(self.device)
        sums: dict[str, list[float]] = {}
        for i in range(0, x.shape[0], self.cfg.batch_size):
            for k, v in self.train_step(x[perm[i:i + self.cfg.batch_size]]).items():
                sums.setdefault(k, []).append(v)
        res = {k: sum(v) / len(v) for k, v in sums.items()}
        res.setdefault("gen_loss", float("nan"))
        res["gen_steps"] = float(self.gen_steps)
        return res

    @torch.no_grad()
    def validate(self) -> dict:
        G, D = self.net.generator, self.net.critic
        G.eval(); D.eval()
        fake = G(self.val_z)
        real = self.val_x
        wd = (D(real).mean() - D(fake).mean()).item() if real.shape[0] else float("nan")
        ref = real if real.shape[0] else self.train_x
        mom = (((fake.mean(dim=(0, 1)) - ref.mean(dim=(0, 1))) ** 2).mean() +
               ((fake.std(dim=(0, 1)) - ref.std(dim=(0, 1))) ** 2).mean()).item()
        return {"wdist": wd, "moment_err": mom}

    def state_dict(self) -> dict:
        return {"net": self.net.state_dict(), "opt_g": self.opt_g.state_dict(), "opt_d": self.opt_d.state_dict(),
                "critic_steps": self.critic_steps, "gen_steps": self.gen_steps}

    def load_state_dict(self, d: dict):
        self.net.load_state_dict(d["net"])
        self.opt_g.load_state_dict(d["opt_g"])
        self.opt_d.load_state_dict(d["opt_d"])
        self.critic_steps = int(d["critic_steps"])
        self.gen_steps = int(d["gen_steps"])

    def generator(self) -> WGANGPGenerator:
        d = self.data
        return WGANGPGenerator(self.cfg, self.net, normalizer=d.normalizer, layout=d.layout, skeleton=d.skeleton, fps=d.fps)


def build(cfg: WGANGPConfig, data, device) -> Trainer:
    return Trainer(cfg, data, device)
