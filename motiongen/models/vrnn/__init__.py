"""VRNN (Chung et al. 2015) motion model of the report §4 (3)."""

from motiongen.models.vrnn.config import VRNNConfig
from motiongen.models.vrnn.generator import VRNNGenerator
from motiongen.models.vrnn.networks import VRNN

__all__ = ["VRNNConfig", "VRNNGenerator", "VRNN"]
