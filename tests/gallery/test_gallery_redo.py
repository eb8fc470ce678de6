"""The review loop's second half: `motiongen run job.yaml --redo review.json`."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from motiongen.errors import JobError
from motiongen.pipeline.redo import REDO_SEED_STEP, REDO_SEEDS_NAME, redo_seed
from motiongen.pipeline.run import run_job
from motiongen.schemas.job import Job

JOB = {"assets": [{"group": "walks", "kind": "walk", "count": 3, "seconds": 1, "seed": 10, "formats": ["glb"]}]}


def review(*clips) -> dict:
    return {"format": "motiongen-review", "version": 1,
            "rejected": [{"group": g, "index": i, "seed": s, "paths": []} for g, i, s in clips]}


def write(path: Path, data: dict) -> Path:
    path.write_text(json.dumps(data))
    return path


def files(out: Path) -> list[str]:
    return sorted(p.name for p in out.glob("*.glb"))


def test_rejected_clips_get_new_seeds_and_the_rest_stays(tmp_path):
    out = tmp_path / "out"
    job = Job.model_validate(JOB)
    run_job(job, out=out, progress=False)
    kept = {p: (out / p).stat().st_mtime_ns for p in ("genmm_10_0000.glb", "genmm_12_0002.glb")}
    summary = run_job(job, out=out, progress=False, redo=write(tmp_path / "review.json", review(("walks", 1, 11))))
    assert [r.path for r in summary.written] == ["genmm_1000011_0001.glb"]
    assert summary.rejected_removed == 1 and summary.skipped == 2
    assert files(out) == ["genmm_1000011_0001.glb", "genmm_10_0000.glb", "genmm_12_0002.glb"]
    assert all((out / p).stat().st_mtime_ns == t for p, t in kept.items())   # accepted clips untouched
    manifest = json.loads((out / "manifest.json").read_text())
    assert sorted((r["index"], r["seed"]) for r in manifest["assets"]) == [(0, 10), (1, 1000011), (2, 12)]
    # the folder remembers: a plain rerun keeps the redone clip, and rejecting it again moves on
    again = run_job(job, out=out, progress=False)
    assert not again.written and again.skipped == 3
    third = run_job(job, out=out, progress=False, redo=write(tmp_path / "r2.json", review(("walks", 1, 1000011))))
    assert [r.seed for r in third.written] == [2000011]
    assert json.loads((out / REDO_SEEDS_NAME).read_text())["seeds"] == {"walks": {"1": 2000011}}
    # deleting redo-seeds.json goes back to the job's own seeds
    (out / REDO_SEEDS_NAME).unlink()
    back = run_job(job, out=out, progress=False)
    assert [r.seed for r in back.written] == [11]


def test_the_same_review_given_twice_remakes_nothing_the_second_time(tmp_path):
    out = tmp_path / "out"
    job = Job.model_validate(JOB)
    run_job(job, out=out, progress=False)
    rev = write(tmp_path / "review.json", review(("walks", 1, 11)))
    first = run_job(job, out=out, progress=False, redo=rev)
    assert [r.seed for r in first.written] == [1000011]
    second = run_job(job, out=out, progress=False, redo=rev)
    assert not second.written and second.rejected_removed == 0 and second.skipped == 3
    assert files(out) == ["genmm_1000011_0001.glb", "genmm_10_0000.glb", "genmm_12_0002.glb"]


def test_a_redone_clip_equals_the_same_seed_made_directly(tmp_path):
    job = Job.model_validate(JOB)
    run_job(job, out=tmp_path / "a", progress=False)
    run_job(job, out=tmp_path / "a", progress=False, redo=write(tmp_path / "r.json", review(("walks", 0, 10))))
    direct = Job.model_validate({"assets": [{**JOB["assets"][0], "seeds": [1000010, 11, 12]}]})
    run_job(direct, out=tmp_path / "b", progress=False)
    for name in files(tmp_path / "b"):
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes()


def test_new_seeds_never_collide_with_the_groups_own():
    assert redo_seed(5, {5, 6}) == 5 + REDO_SEED_STEP
    assert redo_seed(5, {5, 5 + REDO_SEED_STEP}) == 5 + 2 * REDO_SEED_STEP
    assert redo_seed(2**63 - 1, set()) == REDO_SEED_STEP - 1   # wraps inside the seed range


@pytest.mark.parametrize("clips, message", [
    ((("runs", 0, 1),), "group 'runs' is not in this job"),
    ((("walks", 3, 13),), "clip 3 is past the end of group 'walks'"),
])
def test_a_review_for_another_job_fails_before_any_work(tmp_path, clips, message):
    with pytest.raises(JobError, match=message):
        run_job(Job.model_validate(JOB), out=tmp_path / "out", progress=False, redo=write(tmp_path / "r.json", review(*clips)))
    assert not (tmp_path / "out").exists()


def test_a_bad_review_file_names_the_field(tmp_path):
    bad = write(tmp_path / "r.json", {"rejected": [{"group": "walks", "index": "one", "seed": 1}]})
    with pytest.raises(JobError, match=r"r.json: invalid review file:\n  rejected\[0\].index"):
        run_job(Job.model_validate(JOB), out=tmp_path / "out", progress=False, redo=bad)
    (tmp_path / "t.txt").write_text("not json")
    with pytest.raises(JobError, match="t.txt: not valid JSON"):
        run_job(Job.model_validate(JOB), out=tmp_path / "out", progress=False, redo=tmp_path / "t.txt")


def test_the_cli_redo_and_gallery_flags(tmp_path):
    from click.testing import CliRunner

    from motiongen.cli import cli

    job_file = tmp_path / "job.json"
    job_file.write_text(json.dumps({**JOB, "output": "out"}))
    runner = CliRunner()
    res = runner.invoke(cli, ["run", str(job_file), "--gallery", "--quiet"])
    assert res.exit_code == 0, res.output
    assert (tmp_path / "out" / "index.html").is_file() and "gallery:" in res.output
    res = runner.invoke(cli, ["run", str(job_file), "--redo", str(write(tmp_path / "r.json", review(("walks", 2, 12)))), "--quiet"])
    assert res.exit_code == 0, res.output
    assert "1 rejected files removed" in res.output
    assert "genmm_1000012_0002.glb" in files(tmp_path / "out")
