"""Filmstrip grid previews: a PNG of the right size, written atomically, inputs checked."""

from __future__ import annotations

import numpy as np
import pytest

from motiongen.errors import ValidationError
from motiongen.eval.preview import filmstrip_grid
from motiongen.mocap.canonical import default_feature_skeleton


def _clips(n=5, T=40):
    sk = default_feature_skeleton()
    rest = sk.rest_positions() + np.array([0.0, 0.9, 0.0])
    t = np.arange(T) / 30.0
    P = np.repeat(rest[None, None], n, axis=0).repeat(T, axis=1).copy()
    P[..., 2] += 1.2 * t[None, :, None]
    P[..., 1] += 0.05 * np.sin(6 * t)[None, :, None]
    return P, sk.parents


def test_filmstrip_grid_writes_a_png(tmp_path):
    import matplotlib.image as mpimg

    P, parents = _clips()
    out = filmstrip_grid(P, parents, tmp_path / "sub" / "grid.png", title="five clips", labels=list("abcde"))
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    img = mpimg.imread(out)
    assert img.ndim == 3 and img.shape[0] > 50 and img.shape[1] > 100
    assert img[..., :3].std() > 0.01, "something is drawn"
    assert [p.name for p in (tmp_path / "sub").iterdir()] == ["grid.png"], "no temp files left behind"
    one = filmstrip_grid(P[0], parents, tmp_path / "one.png", rows=1, frames_per_strip=3)
    assert one.is_file()
    wide = mpimg.imread(filmstrip_grid(P, parents, tmp_path / "row.png", rows=1))
    tall = mpimg.imread(filmstrip_grid(P, parents, tmp_path / "col.png", rows=5))
    assert wide.shape[1] > tall.shape[1] and tall.shape[0] > wide.shape[0]


def test_filmstrip_grid_checks_inputs(tmp_path):
    P, parents = _clips()
    with pytest.raises(ValidationError):
        filmstrip_grid(P[..., :2], parents, tmp_path / "x.png")
    with pytest.raises(ValidationError):
        filmstrip_grid(P, parents[:-1], tmp_path / "x.png")
    bad = P.copy()
    bad[0, 0, 0, 0] = np.nan
    with pytest.raises(ValidationError):
        filmstrip_grid(bad, parents, tmp_path / "x.png")
    with pytest.raises(ValidationError):
        filmstrip_grid(P, parents, tmp_path / "x.png", labels=["a"])
    assert not (tmp_path / "x.png").exists()
