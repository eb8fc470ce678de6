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


def test_sample_then_ik_keeps_the_hands(tmp_path):
    """`motiongen sample` writes the hands' turns and `motiongen ik` sets them: the two-step path gives the hands
    the one-step export gives."""
    from click.testing import CliRunner

    from motiongen.cli import cli

    runner = CliRunner()
    res = runner.invoke(cli, ["sample", "genmm", "--n", "1", "--seconds", "2", "--seed", "3", "--kind", "boxing",
                              "--out", str(tmp_path / "s.npz")])
    assert res.exit_code == 0, res.output
    res = runner.invoke(cli, ["ik", str(tmp_path / "s.npz"), str(tmp_path / "o.npz"), "--clean-feet"])
    assert res.exit_code == 0, res.output
    sampled, solved = np.load(tmp_path / "s.npz"), np.load(tmp_path / "o.npz")
    left = list(solved["joint_names"]).index("LeftHand")
    diff = R.multiply(R.inverse(solved["rotations"][0, :, left]), sampled["hands"][0, :, 0].astype(np.float64))
    assert np.degrees(2 * np.arccos(np.clip(np.abs(diff[..., 3]), 0, 1))).max() < 0.1   # float32 in the file
