"""VRNN training: maximise the ELBO (Chung et al. 2015) with Adam on mini-batches of windows.

Per frame: Gaussian NLL of x_t under N(decoder mean, recon_std^2 I) (constant dropped) plus
KL(q(z_t | x_<=t, z_<t) || p(z_t | x_<t, z_<t)) in closed form; averaged over frames and windows.
One epoch = one pass over the shuffled training windows in batches of ``batch_size`` (the report's
1600 is the whole training split here, so one step per epoch). Validation: the same terms on the
validation windows with fixed-seed noise (``val_loss`` is the per-frame negative ELBO).
"""

from __future__ import annotations

import torch

from motiongen.models.vrnn.config import VRNNConfig
from motiongen.models.vrnn.generator import VRNNGenerator
from motiongen.models.vrnn.networks import VRNN, elbo_terms

NAME = "vrnn"
CONFIG = VRNNConfig
CURVES = [("negative ELBO per frame", ["train_loss", "val_loss"]),
          ("terms", ["train_recon", "train_kl", "val_recon", "val_kl"]),
          ("MSE (z-score units)", ["train_mse", "val_mse"])]
POSTFIX = ["train_loss", "val_loss", "val_kl"]


class Trainer:
    def __init__(self, cfg: VRNNConfig, data, device: torch.device):
        self.cfg, self.data, self.device = cfg, data, device
        self.net = VRNN(cfg).to(device)
        self.opt = torch.optim.Adam(self.net.parameters(), lr=cfg.lr)
        self.train_x = data.train.to(device)
        self.val_x = data.val.to(device)
        self.steps = 0
        g = torch.Generator().manual_seed(1_000_003)
        self.val_noise = torch.randn(self.val_x.shape[0], self.val_x.shape[1], cfg.latent_dim, generator=g).to(device)

    def train_epoch(self, epoch: int) -> dict:
        self.net.train()
        x = self.train_x
        perm = torch.randperm(x.shape[0], device="cpu").to(self.device)
        sums: dict[str, float] = {}
        n = 0
        for i in range(0, x.shape[0], self.cfg.batch_size):
            batch = x[perm[i:i + self.cfg.batch_size]]
            terms = elbo_terms(self.net, batch)
            self.opt.zero_grad(set_to_none=True)
            terms["loss"].backward()
            if self.cfg.grad_clip > 0:
                torch.nn.utils.clip_grad_norm_(self.net.parameters(), self.cfg.grad_clip)
            self.opt.step()
            self.steps += 1
            for k, v in terms.items():
                sums[k] = sums.get(k, 0.0) + v.item() * batch.shape[0]
            n += batch.shape[0]
        return {k: v / n for k, v in sums.items()}

    @torch.no_grad()
    def validate(self) -> dict:
        self.net.eval()
        if self.val_x.shape[0] == 0:
            return {"loss": float("nan")}
        return {k: v.item() for k, v in elbo_terms(self.net, self.val_x, self.val_noise).items()}

    def state_dict(self) -> dict:
        return {"net": self.net.state_dict(), "opt": self.opt.state_dict(), "steps": self.steps}

    def load_state_dict(self, d: dict):
        self.net.load_state_dict(d["net"])
        self.opt.load_state_dict(d["opt"])
        self.steps = int(d["steps"])

    def generator(self) -> VRNNGenerator:
        d = self.data
        return VRNNGenerator(self.cfg, self.net, normalizer=d.normalizer, layout=d.layout, skeleton=d.skeleton, fps=d.fps)


def build(cfg: VRNNConfig, data, device) -> Trainer:
    return Trainer(cfg, data, device)
