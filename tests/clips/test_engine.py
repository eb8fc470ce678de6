"""The clip engine: what a sampled batch carries reaches the solved clip."""

import numpy as np

from motiongen.clips.engine import export_skeleton, make_clips, sample_batch
from motiongen.clips.request import build_request
from motiongen.core import rotations as R
from motiongen.schemas.job import AssetGroup


def test_the_hands_of_the_real_takes_reach_the_exported_clip():
    """IK solves the 19 feature joints (they end at the wrists); the hands' local rotations are the batch's."""
    request = build_request(AssetGroup.model_validate({"group": "g", "kind": ["boxing"], "seconds": 2.0, "count": 2}))
    batch = sample_batch(request, [7, 8])
    assert batch.hands is not None
    clips = make_clips(request, [7, 8])
    skeleton = export_skeleton()
    hands = [skeleton.index("LeftHand"), skeleton.index("RightHand")]
    for k, clip in enumerate(clips):
        local = np.asarray(clip.motion.rotations)[:, hands]
        diff = R.multiply(R.inverse(local), batch.hands[k])
        assert np.degrees(2 * np.arccos(np.clip(np.abs(diff[..., 3]), 0, 1))).max() < 1e-3
        assert not np.allclose(np.abs(local[..., 3]), 1.0)   # not left at rest
