"""The 58-D frame (FeatureLayout, encode/decode), normalization and windowing."""

from motiongen.represent.features import SEED_LAYOUT, FeatureLayout, decode, encode, heading_angles, initial_root
from motiongen.represent.normalize import Normalizer, cut_windows, window_starts

__all__ = ["FeatureLayout", "SEED_LAYOUT", "encode", "decode", "heading_angles", "initial_root", "Normalizer", "cut_windows", "window_starts"]
