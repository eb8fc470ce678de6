"""Five real CMU trials of different kinds, on the 31-joint and the 23-joint skeletons, through every
format: joint world positions read back through each format's own API match the source FK (slow)."""

import numpy as np
import pytest

from motiongen.core import positions
from motiongen.exporters import export
from motiongen.exporters.readback import read_asset
from motiongen.ik.reference import export_motion
from motiongen.mocap import resample
from motiongen.mocap.sources import Source, find_trials, load_trial, read_index
from motiongen.pipeline.validate import gltf_validator_dir, validate_gltf, validate_usd

TRIALS = {"02_01": "walk", "49_02": "jump", "14_02": "boxing", "135_02": "martial arts", "05_18": "dance"}
EXTENSIONS = [".usda", ".usdc", ".usdz", ".gltf", ".glb", ".bvh"]


@pytest.mark.slow
@pytest.mark.parametrize("trial_id", sorted(TRIALS))
def test_real_trial_round_trips_in_every_format(shared_zip, tmp_path, trial_id):
    src = Source(shared_zip)
    trials = {t.trial_id: t for t in find_trials(src, read_index(shared_zip.parent / "subset.tsv"))}
    m30 = resample(load_trial(src, trials[trial_id]), 30)
    full = m30.slice(0, min(120, m30.num_frames))  # up to 4 s of it
    canonical = export_motion(full)
    glbs = []
    for label, motion in (("31", full), ("23", canonical)):
        want = positions(motion)
        for ext in EXTENSIONS:
            path = tmp_path / f"{trial_id}_{label}{ext}"
            export(motion, path)
            got = read_asset(path).positions
            assert got.shape == want.shape
            err = float(np.abs(got - want).max())
            assert err < 1e-4, f"{path.name}: {err}"
            if ext.startswith(".usd"):
                assert validate_usd(path) == [], path.name
            if ext in (".glb", ".gltf"):
                glbs.append(path)
    if gltf_validator_dir() is not None:
        for p, r in validate_gltf(glbs).items():
            assert r["errors"] == 0 and r["warnings"] == 0, (p, r["messages"])
