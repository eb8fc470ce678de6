"""``motiongen convert``: real CMU excerpts to every format, frame ranges, resampling, errors."""

from __future__ import annotations

import importlib

import numpy as np
import pytest

from motiongen.cli import main
from motiongen.core import positions
from motiongen.exporters import FORMATS
from motiongen.exporters.readback import read_asset

import motiongen.mocap as mocap  # a broken import must fail these tests, never skip them

EXTENSIONS = [ext for spec in FORMATS.values() for ext in spec.extensions]


def run(args, capsys):
    """Run the console entry point; returns (exit code, stdout, stderr)."""
    with pytest.raises(SystemExit) as e:
        main(["convert", *map(str, args)])
    out, err = capsys.readouterr()
    return e.value.code, out, err


@pytest.fixture
def bvh(cmu_dir):
    return cmu_dir / "bvh" / "02" / "02_03.bvh"


@pytest.fixture
def amc(cmu_dir):
    return cmu_dir / "asfamc" / "49" / "49_05.amc"


@pytest.mark.parametrize("ext", EXTENSIONS)
def test_convert_bvh_to_every_format(tmp_path, capsys, bvh, ext):
    out = tmp_path / f"02_03{ext}"
    code, stdout, err = run([bvh, out, "--end", "10"], capsys)
    assert code == 0, err
    assert "10 frames at 120 fps, 31 joints" in stdout
    expected = positions(mocap.load(bvh).slice(0, 10))
    rb = read_asset(out)
    order = [rb.names.index(n) for n in mocap.load(bvh).skeleton.names]
    assert np.abs(rb.positions[:, order] - expected).max() < 1e-4


def test_convert_amc_finds_its_asf(tmp_path, capsys, amc):
    out = tmp_path / "49_05.glb"
    code, stdout, err = run([amc, out, "--start", "5", "--end", "17"], capsys)
    assert code == 0, err
    expected = positions(mocap.load(amc).slice(5, 17))
    rb = read_asset(out)
    assert rb.positions.shape == expected.shape
    assert np.abs(rb.positions - expected).max() < 1e-4


def test_resampling_to_30_fps(tmp_path, capsys, bvh):
    out = tmp_path / "30.usda"
    code, stdout, err = run([bvh, out, "--fps", "30"], capsys)
    assert code == 0, err
    src = mocap.load(bvh)
    expected = positions(mocap.resample(src, 30))
    rb = read_asset(out)
    assert rb.fps == 30.0 and rb.positions.shape[0] == expected.shape[0]
    assert np.abs(rb.positions - expected).max() < 1e-4


def test_metadata_and_no_mesh(tmp_path, capsys, bvh):
    from pxr import Usd, UsdGeom

    out = tmp_path / "bare.usda"
    assert run([bvh, out, "--no-mesh", "--end", "3"], capsys)[0] == 0
    stage = Usd.Stage.Open(str(out))
    assert not [p for p in stage.Traverse() if p.IsA(UsdGeom.Mesh)]
    data = stage.GetRootLayer().customLayerData["motiongen"]
    assert data["source_file"] == bvh.name and data["source_units"] == "0.056444 m per unit"
    assert data["source_frames"] == "0:3" and data["source"] == bvh.name


def test_the_same_take_in_any_folder_gives_the_same_bytes(tmp_path, capsys, bvh):
    """An asset names its take by file name only: no folder of the machine that made it (CI's clone and a
    user's checkout made different glb bytes when the absolute path went into the metadata)."""
    import shutil

    made = []
    for folder in (tmp_path / "a", tmp_path / "deeper" / "b"):
        folder.mkdir(parents=True)
        take = shutil.copy(bvh, folder / bvh.name)
        assert run([take, folder / "out.glb", "--end", "6"], capsys)[0] == 0
        made.append((folder / "out.glb").read_bytes())
    assert made[0] == made[1]
    assert str(tmp_path).encode() not in made[0]


def test_bvh_output_units(tmp_path, capsys, bvh):
    out = tmp_path / "m.bvh"
    assert run([bvh, out, "--end", "4", "--bvh-scale", "1"], capsys)[0] == 0
    back = mocap.read_bvh(out, scale=1.0, drop_tpose=False)
    assert np.abs(positions(back) - positions(mocap.load(bvh).slice(0, 4))).max() < 1e-4


def test_overwrite(tmp_path, capsys, bvh):
    out = tmp_path / "a.glb"
    assert run([bvh, out, "--end", "2"], capsys)[0] == 0
    before = out.read_bytes()
    code, _, err = run([bvh, out, "--end", "3"], capsys)
    assert code == 1 and "already exists" in err and "--overwrite" in err
    assert out.read_bytes() == before
    assert run([bvh, out, "--end", "3", "--overwrite"], capsys)[0] == 0
    assert out.read_bytes() != before


def test_errors_are_one_line(tmp_path, capsys, bvh):
    code, _, err = run([bvh, tmp_path / "a.abc"], capsys)
    assert code == 1 and ".usda" in err and ".glb" in err and err.count("\n") == 1
    code, _, err = run([bvh, tmp_path / "a.usda", "--start", "100"], capsys)
    assert code == 1 and "outside" in err and "60 frames" in err
    code, _, err = run([bvh, tmp_path / "a.usda", "--start", "5", "--end", "5"], capsys)
    assert code != 0 and "--end" in err
    bad = tmp_path / "bad.bvh"
    bad.write_text("HIERARCHY\nROOT Hips\n{\n")
    code, _, err = run([bad, tmp_path / "b.usda"], capsys)
    assert code == 1 and "bad.bvh" in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.bvh"]


@pytest.mark.parametrize("source", ["bvh", "amc"])
def test_canonical(tmp_path, capsys, request, source):
    path = request.getfixturevalue(source)
    if importlib.util.find_spec("motiongen.ik.reference") is None:
        code, _, err = run([path, tmp_path / "c.glb", "--canonical"], capsys)
        assert code == 1 and "requires motiongen.ik" in err
        return
    from motiongen.mocap.canonical import ASF_TO_BVH, EXPORT_JOINTS

    code, stdout, err = run([path, tmp_path / "c.glb", "--canonical", "--end", "6"], capsys)
    assert code == 0, err
    assert "23 joints" in stdout
    rb = read_asset(tmp_path / "c.glb")
    assert rb.names == EXPORT_JOINTS
    src = mocap.load(path).slice(0, 6)
    names = [ASF_TO_BVH.get(n, n) for n in src.skeleton.names]
    expected = positions(src)[:, [names.index(n) for n in EXPORT_JOINTS]]
    assert np.abs(rb.positions - expected).max() < 1e-4


def test_canonical_of_a_take_that_is_not_a_humanoid_names_what_it_could_not_place(tmp_path, capsys):
    """A non-CMU take is mapped as a rig before it is solved onto the export skeleton: a skeleton that is not a
    humanoid fails there, naming the file and the joints it could not place, and nothing is written."""
    from tests.exporters.exporter_fixtures import SMALL, make_skeleton, random_motion

    from motiongen.exporters import export

    src = export(random_motion(make_skeleton(SMALL), frames=3), tmp_path / "small.bvh")
    code, _, err = run([src, tmp_path / "c.usda", "--canonical"], capsys)
    assert code == 1 and "small.bvh: could not place Hips" in err and not (tmp_path / "c.usda").exists()


def test_skeleton_is_the_same_option_as_asf(tmp_path, capsys, amc, cmu_dir):
    asf = cmu_dir / "asfamc" / "49" / "49.asf"
    a, b = tmp_path / "a.glb", tmp_path / "b.glb"
    assert run([amc, a, "--end", "8", "--asf", asf], capsys)[0] == 0
    assert run([amc, b, "--end", "8", "--skeleton", asf], capsys)[0] == 0
    np.testing.assert_array_equal(read_asset(a).positions, read_asset(b).positions)
