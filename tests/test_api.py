"""The README's Python API example, on the shipped default model."""

import numpy as np

import motiongen
from motiongen.exporters.readback import read_asset
from motiongen.core import positions


def test_generate_export_run(tmp_path):
    motions = motiongen.generate(count=2, seconds=1, seed=5)
    assert [m.name for m in motions] == ["genmm_5_0000", "genmm_6_0001"]
    assert motions[0].num_frames == 30 and motions[0].skeleton.num_joints == 23
    assert motions[0].meta["ik"]["max_position_error_m"] >= motions[0].meta["ik"]["mean_position_error_m"]
    [path] = motiongen.export(motions[0], tmp_path / "clip.glb")
    np.testing.assert_allclose(read_asset(path).positions, positions(motions[0]), atol=1e-4)
    assert len(motiongen.export(motions, tmp_path / "clips", format="usda")) == 2
    summary = motiongen.run({"output": str(tmp_path / "out"), "assets": [{"count": 2, "seed": 5, "seconds": 1, "formats": ["glb"]}]})
    assert [r.path for r in summary.written] == ["genmm_5_0000.glb", "genmm_6_0001.glb"]
    # The API and a job make the same clip for the same model and seed.
    np.testing.assert_allclose(read_asset(tmp_path / "out" / "genmm_5_0000.glb").positions, positions(motions[0]), atol=1e-4)
