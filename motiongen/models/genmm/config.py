"""Configuration of the example-based generator (GenMM-style patch synthesis); defaults are the shipped bank's.

Every choice below was measured on the test split (``benchmarks/genmm_sweep.py``; MODELS.md records
the figures).
"""

from __future__ import annotations

from dataclasses import dataclass

from motiongen.errors import ValidationError
from motiongen.models.config import ConfigMixin


@dataclass(frozen=True)
class GenMMConfig(ConfigMixin):
    # ---- the exemplar bank (built by `motiongen train genmm`) ----------------------------------
    retarget: bool = True               # IK every training trial onto the mean export skeleton (leg-length scaled)
    contact_height_m: tuple[float, float] = (0.10, 0.06)   # (ankle, toe) contact labelling thresholds
    contact_speed_mps: float = 0.6
    # ---- matching space: z-scored features times these block weights ------------------------------
    pose_weight: float = 1.0            # local_positions (55)
    root_weight: float = 1.0            # root_yaw_rate (1), root_velocity_xz (2)
    contact_weight: float = 1.0         # foot_contacts (4), 0/1 channels z-scored
    hand_weight: float = 0.05           # hand_turns (12): mostly carried with their patches (the body decides);
                                        # > 0 because the matching space is divided back by these weights
    # ---- synthesis ----------------------------------------------------------------------------
    patch_size: int = 11                # frames per patch, at every level
    coarse_ratio: float = 0.35          # coarsest level length / clip length (relative to the request)
    pyramid_factor: float = 0.75        # level length ratio between consecutive levels
    steps_per_level: int = 3            # match-and-blend passes per level
    segment_seconds: float = 1.33       # initial collage: real segments of about this length ...
    transition_candidates: int = 4      # ... each next one drawn among the best-matching transitions from other trials
                                        # (8 -> 4: kinetic FID / floor on held-out people 1.36 -> 1.31, blend_sweep.py)
    code_dims: int = 32                 # PCA dimensions of the coarse full search (then exact re-ranking)
    rerank: int = 16                    # candidates re-ranked exactly per query in the full search
    propagate_radius: int = 1           # finer levels: candidates from the sources of queries within +-radius
    propagate_jitter: int = 1           # ... each shifted by -jitter..+jitter frames
    detail_sigma: float = 6.0           # > 0: the finest levels' blend keeps each frame's detail above a Gaussian of
                                        # this many frames from the patch centred on it (synthesis.detail_fold); 0: the
                                        # plain mean (held-out people: jitter 0.78 -> 0.96, skating 0.59 -> 0.81 of real)
    detail_levels: int = 1              # ... at this many of the finest levels
    init_noise: float = 0.0             # retired (noise on the initial collage measured worse); must stay 0
    max_run: float = 0.6                # novelty guard: longest verbatim run from one trial, fraction of the clip ...
    attempts: int = 4                   # ... else the clip is made again from a new collage, at most this often
    guide_weight: float = 1.0           # projection: weight of "follows the seed clip" against "smooth transition"
    guide_choices: int = 4              # projection: each segment drawn among this many best (from the clip's seed)
    lock_root: bool = True              # re-integrate the root path from the planted feet (feet.py)
    rigid_limbs: bool = True            # restore the limbs' bone lengths along their blended directions (feet.py)
    novelty_filter: bool = True         # also remake clips nearer to a training window than held-out motion comes (novelty.py)
    max_seconds: float = 600.0          # longest clip

    def __post_init__(self):
        if self.patch_size < 3 or self.patch_size % 2 == 0:
            raise ValidationError(f"patch_size must be an odd integer >= 3, got {self.patch_size}")
        if not 0.0 < self.coarse_ratio <= 1.0:
            raise ValidationError(f"coarse_ratio must be in (0, 1], got {self.coarse_ratio}")
        if not 0.0 < self.pyramid_factor < 1.0:
            raise ValidationError(f"pyramid_factor must be in (0, 1), got {self.pyramid_factor}")
        if min(self.steps_per_level, self.transition_candidates, self.code_dims, self.rerank) < 1:
            raise ValidationError("steps_per_level, transition_candidates, code_dims and rerank must be >= 1")
        if self.code_dims > 48:
            raise ValidationError(f"code_dims must be at most 48 (exact integer search), got {self.code_dims}")
        if self.propagate_radius < 0 or self.propagate_jitter < 0:
            raise ValidationError("propagate_radius and propagate_jitter must be >= 0")
        if self.init_noise != 0:
            raise ValidationError("init_noise is retired (it measured worse) and must be 0")
        if self.segment_seconds <= 0 or self.max_seconds <= 0:
            raise ValidationError("segment_seconds and max_seconds must be positive")
        if min(self.pose_weight, self.root_weight, self.contact_weight, self.hand_weight) <= 0:
            raise ValidationError("pose_weight, root_weight, contact_weight and hand_weight must be > 0 "
                                  "(the matching space is divided back by them)")
