"""`motiongen data prepare` on the committed excerpts (folder and zip), and the split."""

import shutil
import zipfile

import numpy as np
import pytest
from click.testing import CliRunner

from motiongen.cli import cli
from motiongen.represent.dataset import Dataset, prepare, split_trials


def _zip_of(folder, dest):
    with zipfile.ZipFile(dest, "w") as z:
        for p in sorted(folder.rglob("*")):
            if p.is_file():
                z.write(p, p.relative_to(folder).as_posix())
    return dest


def test_prepare_from_folder_and_zip_agree(cmu_dir, tmp_path):
    r1 = prepare(cmu_dir, tmp_path / "a.npz", progress=False)
    r2 = prepare(_zip_of(cmu_dir, tmp_path / "cmu.zip"), tmp_path / "b.npz", index=cmu_dir / "subset.tsv", progress=False)
    assert r1.trials_read == r2.trials_read == 2  # 02_03 (AMC preferred over its BVH) and 49_05
    assert r1.by_format == {"amc": 2}
    a, b = Dataset(tmp_path / "a.npz"), Dataset(tmp_path / "b.npz")
    np.testing.assert_array_equal(a["features"], b["features"])
    assert list(a["trial_ids"]) == ["02_03", "49_05"]
    assert a["features"].shape == (30, 58)  # 2 trials x 15 frames at 30 fps
    assert a["export_offsets"].shape == (23, 3)
    assert list(a["trial_descriptions"]) == ["run/jog", "run, leap"]


def test_prepare_prefers_bvh_on_request_and_skips_bad_files(cmu_dir, tmp_path):
    src = tmp_path / "src"
    shutil.copytree(cmu_dir, src)
    (src / "asfamc" / "49" / "49_06.amc").write_text(":DEGREES\n1\nroot 1 2\n")
    rep = prepare(src, tmp_path / "c.npz", prefer="bvh", progress=False)
    assert rep.by_format == {"bvh": 1, "amc": 1}
    assert [f[0] for f in rep.failures] == ["49_06"]
    assert "root" in rep.failures[0][1]
    assert "skipped 49_06" in rep.summary()


def test_windows_and_splits(tmp_path):
    ids = [f"{s:02d}_{t:02d}" for s in range(1, 11) for t in range(1, 11)]
    frames = {t: 100 + 10 * i for i, t in enumerate(ids)}
    splits = split_trials(ids, frames=frames)
    assert splits == split_trials(list(reversed(ids)), frames=frames)  # deterministic, order-free
    share = [sum(frames[t] for t in ids if splits[t] == s) / sum(frames.values()) for s in range(3)]
    assert share[0] == pytest.approx(0.8, abs=0.03) and share[1] == pytest.approx(0.1, abs=0.03)
    assert split_trials(ids, seed=1) != split_trials(ids, seed=0)


def test_cli_prepare_and_info(cmu_dir, tmp_path):
    runner = CliRunner()
    res = runner.invoke(cli, ["data", "prepare", "--source", str(cmu_dir), "--out", str(tmp_path / "d.npz"), "--mirror"])
    assert res.exit_code == 0, res.output
    assert "trials read: 2" in res.output
    res = runner.invoke(cli, ["data", "info", str(tmp_path / "d.npz")])
    assert res.exit_code == 0 and "windows 120 hop 60" in res.output
    ds = Dataset(tmp_path / "d.npz")
    assert ds["trial_mirrored"].sum() == (ds["trial_splits"][~ds["trial_mirrored"]] == 0).sum()


@pytest.mark.slow
def test_prepare_full_shared_data(shared_zip, tmp_path):
    rep = prepare(shared_zip, tmp_path / "full.npz", progress=False)
    print(rep.summary())
    assert rep.trials_read == 260 and not rep.failures
