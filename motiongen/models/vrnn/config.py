"""VRNN configuration (report §4 (3)); defaults are the shipped model's."""

from __future__ import annotations

from dataclasses import dataclass

from motiongen.errors import ValidationError
from motiongen.models.config import ConfigMixin


@dataclass(frozen=True)
class VRNNConfig(ConfigMixin):
    # data: windows of 128 frames hop 64 (docs/architecture.md §4)
    data_setting: str = "w128"
    window: int = 128
    features: int = 58                  # x_t
    # networks (report Fig. 6-9)
    latent_dim: int = 8                 # z_t
    feature_dims: tuple[int, ...] = (56, 32)   # f1, f2 (FC + ReLU) -> x'_t (32)
    hidden_dim: int = 32                # LSTM h_t from [x'_t, z_t]
    decoder_h: bool = True              # decoder p(x_t | z_t, h_{t-1}) as in Chung et al.; False: z_t only (report Fig. 8)
    min_std: float = 1e-4               # floor added to the sigmoid standard deviations
    # loss: Gaussian NLL of x_t with fixed std `recon_std` (z-score units) + KL(q || p), per frame
    recon_std: float = 0.5
    # training (report: Adam, batch 1600, 2000 epochs)
    epochs: int = 2000
    batch_size: int = 1600
    lr: float = 1e-3
    grad_clip: float = 10.0             # max global grad norm (0: off)

    def __post_init__(self):
        if len(self.feature_dims) < 1:
            raise ValidationError("feature_dims needs at least one layer")
        if self.recon_std <= 0 or self.min_std < 0:
            raise ValidationError("recon_std must be > 0 and min_std >= 0")
        if min(self.epochs, self.batch_size, self.window, self.latent_dim, self.hidden_dim) < 1:
            raise ValidationError("epochs, batch_size, window, latent_dim and hidden_dim must be >= 1")
