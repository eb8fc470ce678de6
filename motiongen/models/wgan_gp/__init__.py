"""WGAN-GP temporal-convolution motion model of the report §4 (2)."""

from motiongen.models.wgan_gp.config import WGANGPConfig
from motiongen.models.wgan_gp.generator import WGANGPGenerator
from motiongen.models.wgan_gp.networks import WGANGP, Critic, TemporalGenerator

__all__ = ["WGANGPConfig", "WGANGPGenerator", "WGANGP", "Critic", "TemporalGenerator"]
