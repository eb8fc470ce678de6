"""Previews of any source: what an exported asset draws equals what its Motion draws."""

import numpy as np
import pytest

from motiongen.core import positions
from motiongen.eval.sources import preview_assets, read_positions
from motiongen.exporters import export
from motiongen.mocap import load


@pytest.mark.parametrize("ext", [".glb", ".usda", ".bvh"])
def test_exported_asset_reads_back_to_the_motion_positions(cmu_dir, tmp_path, ext):
    m = load(cmu_dir / "asfamc/02/02_03.amc").slice(0, 20)
    path = tmp_path / f"clip{ext}"
    export(m, path, mesh=None if ext != ".glb" else "default")
    src = read_positions(path)
    assert src.positions.shape == (1, 20, m.skeleton.num_joints, 3)
    np.testing.assert_allclose(src.positions[0], positions(m), atol=1e-4)
    np.testing.assert_array_equal(src.parents, m.skeleton.parents)


def test_png_of_asset_and_of_motion_are_identical(cmu_dir, tmp_path):
    m = load(cmu_dir / "bvh/02/02_03.bvh").slice(0, 16)
    export(m, tmp_path / "clip.glb")
    np.savez(tmp_path / "motion.npz", positions=positions(m)[None], parents=m.skeleton.parents, fps=m.fps)
    from PIL import Image

    from motiongen.eval.sources import write_preview
    from motiongen.eval.sources import read_positions as rp

    a = tmp_path / "asset.png"
    b = tmp_path / "motion.png"
    write_preview(rp(tmp_path / "clip.glb"), a, title="x")
    write_preview(rp(tmp_path / "motion.npz"), b, title="x")
    pa, pb = np.asarray(Image.open(a).convert("L"), dtype=float), np.asarray(Image.open(b).convert("L"), dtype=float)
    assert pa.shape == pb.shape
    assert np.mean(np.abs(pa - pb)) < 1.0  # visibly the same (float32 storage may move a few pixels' antialiasing)


def test_gif_preview(cmu_dir, tmp_path):
    out = preview_assets([cmu_dir / "asfamc/49/49_05.amc"], tmp_path / "a.gif", stride=10)
    from PIL import Image

    assert Image.open(out).n_frames == 6


def test_bad_source(tmp_path):
    (tmp_path / "x.abc").write_text("")
    from motiongen.errors import MotiongenError

    with pytest.raises(MotiongenError, match="cannot preview"):
        read_positions(tmp_path / "x.abc")
