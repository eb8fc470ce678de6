"""WGAN-GP configuration (report §4 (2)); defaults are the shipped model's."""

from __future__ import annotations

from dataclasses import dataclass

from motiongen.errors import ValidationError
from motiongen.models.config import ConfigMixin


@dataclass(frozen=True)
class WGANGPConfig(ConfigMixin):
    # data: windows of `window` frames x `features` z-scored features (docs/architecture.md §4: 120 hop 60)
    data_setting: str = "w120"
    window: int = 120
    features: int = 58
    # networks (report Fig. 2 and 3)
    latent_dim: int = 512              # z ~ U(-1, 1)^512
    kernel: int = 15                   # temporal kernel of every conv
    critic_channels: tuple[int, ...] = (64, 128)
    critic_strides: tuple[int, ...] = (2, 4)        # 120 -> 60 -> 15
    dropout: float = 0.25
    gen_channels: tuple[int, ...] = (128, 64)       # FC -> 15x128, conv -> 60x64, conv -> 120x58
    gen_upsample: tuple[int, ...] = (4, 2)
    upsample: str = "nearest"          # "nearest" (x s nearest upsampling + Conv1d) or "transpose" (ConvTranspose1d)
    slope: float = 0.2                 # LeakyReLU negative slope
    output_scale: float = 4.0          # G(z) = output_scale * tanh(.) in z-score units
    # training (report: batch 100, 200 epochs, Adam; Gulrajani et al.: lambda 10, n_critic 5, Adam 1e-4 (0.5, 0.9))
    epochs: int = 200
    batch_size: int = 100
    lr: float = 1e-4
    beta1: float = 0.5
    beta2: float = 0.9
    n_critic: int = 5
    gp_lambda: float = 10.0
    # clips longer than one window: chain windows, overlap crossfaded in feature space
    chain_overlap: int = 30
    chain_candidates: int = 64
    # encode(): latent optimisation
    encode_steps: int = 300
    encode_lr: float = 0.05
    encode_candidates: int = 256

    def __post_init__(self):
        down = 1
        for s in self.critic_strides:
            down *= s
        up = 1
        for s in self.gen_upsample:
            up *= s
        if len(self.critic_strides) != len(self.critic_channels) or len(self.gen_upsample) != len(self.gen_channels):
            raise ValidationError("critic_strides/critic_channels and gen_upsample/gen_channels must have equal lengths")
        if self.window % down or self.window % up:
            raise ValidationError(f"window {self.window} must be divisible by the critic's stride product {down} "
                                  f"and the generator's upsampling product {up}")
        if self.upsample not in ("transpose", "nearest"):
            raise ValidationError(f"upsample must be 'transpose' or 'nearest', got {self.upsample!r}")
        if not 0 <= self.chain_overlap < self.window:
            raise ValidationError(f"chain_overlap must be in [0, window), got {self.chain_overlap}")
        if min(self.epochs, self.batch_size, self.n_critic, self.chain_candidates, self.encode_candidates) < 1:
            raise ValidationError("epochs, batch_size, n_critic and candidate counts must be >= 1")

    @property
    def base_length(self) -> int:
        """Frames after the FC layer (15 for the defaults)."""
        up = 1
        for s in self.gen_upsample:
            up *= s
        return self.window // up
