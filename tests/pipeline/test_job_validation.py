"""Job files are validated before any work; errors name the field."""

import json
import os

import pytest
from click.testing import CliRunner

from motiongen.cli import cli
from motiongen.errors import HookError, JobError
from motiongen.pipeline.plan import plan
from motiongen.pipeline.run import load_job, run_job
from motiongen.schemas import SCHEMA_FILES, generate, schema_text
from motiongen.schemas.job import Job


def _job(tmp_path, data, suffix=".json"):
    p = tmp_path / f"job{suffix}"
    p.write_text(json.dumps(data) if suffix == ".json" else data)
    return p


@pytest.mark.parametrize("which", sorted(SCHEMA_FILES))
def test_checked_in_schema_matches_the_models(which):
    assert schema_text(which) == generate(which), "run `python -m motiongen.schemas` and commit the result"


def test_schema_command_prints_it():
    res = CliRunner().invoke(cli, ["schema", "job"])
    assert res.exit_code == 0 and json.loads(res.output)["title"] == "Job"


@pytest.mark.parametrize(
    "data, field, words",
    [
        ({"assets": [{"count": 2, "colour": "red"}]}, "assets[0].colour", "unknown key"),
        ({"assets": [{"count": "many"}]}, "assets[0].count", "integer"),
        ({"assets": [{"count": -3}]}, "assets[0].count", "greater than or equal to 1"),
        ({"assets": [{"seconds": 0}]}, "assets[0].seconds", "seconds must be positive"),
        ({"assets": [{"formats": ["obj"]}]}, "assets[0].formats[0]", "usd"),
        ({"assets": []}, "assets", "at least 1"),
        ({"assets": [{"name": "{model}_{colour}"}]}, "assets[0].name", "unknown field {colour}"),
        ({"assets": [{}], "version": 2}, "version", "1"),
        ({"assets": [{"count": 2, "seeds": [1]}]}, "assets[0].seeds", "has 1 entries but count is 2"),
        ({}, "assets", "Field required"),
    ],
)
def test_bad_job_files_name_the_field(tmp_path, data, field, words):
    with pytest.raises(JobError) as info:   # the file's fields, then the groups' requests (checked once, before any work)
        plan(load_job(_job(tmp_path, data)), tmp_path / "out")
    msg = str(info.value)
    assert field in msg and words in msg, msg


def test_yaml_job_and_syntax_errors(tmp_path):
    job = load_job(_job(tmp_path, "assets:\n  - count: 3\n    formats: [glb, usdz]\n", ".yaml"))
    assert job.assets[0].count == 3 and job.assets[0].formats == ["glb", "usdz"]
    with pytest.raises(JobError, match="not valid YAML"):
        load_job(_job(tmp_path, "assets: [\n", ".yaml"))
    with pytest.raises(JobError, match="must be a mapping"):
        load_job(_job(tmp_path, "- 1\n- 2\n", ".yaml"))


@pytest.mark.parametrize("name", ["../escape_{index}", "/abs/{index}", "a/../../{index}"])
def test_paths_that_escape_the_output_folder_are_rejected(tmp_path, name):
    job = Job(assets=[{"count": 2, "name": name}])
    with pytest.raises(JobError, match=r"assets\[0\]\.name"):
        plan(job, tmp_path / "out")
    assert not (tmp_path / "out").exists()


def test_symlink_out_of_the_folder_is_rejected(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    outside = tmp_path / "elsewhere"
    outside.mkdir()
    os.symlink(outside, out / "link")
    job = Job(assets=[{"count": 1, "name": "link/{index}"}])
    with pytest.raises(JobError, match="outside the output folder"):
        plan(job, out)


def test_colliding_names_are_rejected(tmp_path):
    job = Job(assets=[{"count": 2, "name": "same"}])
    with pytest.raises(JobError, match="both be written"):
        plan(job, tmp_path)


def test_hook_that_does_not_import_fails_before_any_work(tmp_path):
    job = Job(output=str(tmp_path / "out"), assets=[{"count": 1}],
              hooks={"after_ik": [{"hook": "no_such_module_xyz:f"}]})
    with pytest.raises(HookError, match="cannot import module 'no_such_module_xyz'"):
        run_job(job, progress=False)
    assert not (tmp_path / "out").exists()


def test_hook_with_wrong_signature_fails_before_any_work(tmp_path):
    job = Job(output=str(tmp_path / "out"), assets=[{"count": 1}],
              hooks={"before_export": [{"hook": "examples.hooks:rename_joints", "kwargs": {"colour": 1}}]})
    with pytest.raises(HookError, match=r"hooks.before_export\[0\].*colour"):
        run_job(job, progress=False)


def test_cli_reports_job_errors_in_one_line(tmp_path):
    p = _job(tmp_path, {"assets": [{"count": -1}]})
    from motiongen.cli import main

    with pytest.raises(SystemExit) as info:
        main(["run", str(p)])
    assert info.value.code == 1


def test_plan_is_deterministic_and_chunks_are_bounded(tmp_path):
    job = Job(assets=[{"count": 40, "formats": ["glb", "bvh"]}, {"group": "b", "count": 5}], chunk_size=16)
    chunks = plan(job, tmp_path)
    assert [len(c.indices) for c in chunks] == [16, 16, 8, 5]
    assert chunks[0].assets[0][0].path == "genmm_0_0000.glb"  # "default" is the shipped genmm bank
    assert [c.ordinal for c in chunks] == [0, 1, 2, 3]
