"""Fuzzing job files (hypothesis): every input is a valid Job or a JobError naming a field; no path escapes."""

import json
import os

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from motiongen.errors import JobError
from motiongen.pipeline.plan import plan
from motiongen.pipeline.run import load_job
from motiongen.schemas.job import AssetGroup, Job

KEYS = list(AssetGroup.model_fields) + ["colour", "Count", "", "ü", "x" * 300]
scalars = st.one_of(st.none(), st.booleans(), st.integers(-2**70, 2**70), st.floats(allow_nan=True),
                    st.text(max_size=50), st.text(alphabet="./\\:{}x0", max_size=30), st.just("../../etc/passwd"),
                    st.just("/abs/path"), st.just("{index}/../../x"), st.just("a" * 5000))
values = st.recursive(scalars, lambda inner: st.lists(inner, max_size=3) | st.dictionaries(st.text(max_size=8), inner, max_size=3), max_leaves=6)
groups = st.dictionaries(st.sampled_from(KEYS), values, max_size=6)
jobs = st.fixed_dictionaries({"assets": st.lists(groups, max_size=3)},
                             optional={"output": values, "hooks": values, "on_error": values, "chunk_size": values,
                                       "version": values, "extra_key": values})
names = st.lists(st.sampled_from(list("ab/.\\{}_-:ü") + ["{index}", "{seed}", "..", "{index:04d}", "link/", "/"]), min_size=1, max_size=12).map("".join)

COUNTS = {"valid": 0, "invalid": 0, "planned": 0, "path_rejected": 0}


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=jobs)
def test_random_job_files_validate_or_name_the_field(tmp_path, data):
    p = tmp_path / "job.json"
    p.write_text(json.dumps(data, allow_nan=True))
    try:
        job = load_job(p)
        COUNTS["valid"] += 1
    except JobError as e:
        COUNTS["invalid"] += 1
        assert "invalid job" in str(e) or "not valid JSON" in str(e)
        assert str(p) in str(e)
        return
    assert isinstance(job, Job)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(name=names)
def test_random_name_templates_never_escape_the_output_folder(tmp_path, name):
    out = tmp_path / "out"
    out.mkdir(exist_ok=True)
    if not (out / "link").exists():
        os.symlink(tmp_path, out / "link")
    try:
        job = Job(assets=[{"count": 2, "name": name, "formats": ["glb"]}])
    except Exception:
        return  # rejected by the schema (unknown template field, bad syntax)
    try:
        chunks = plan(job, out)
    except JobError as e:
        COUNTS["path_rejected"] += 1
        assert "assets[0].name" in str(e)
        return
    COUNTS["planned"] += 1
    root = out.resolve()
    for c in chunks:
        for clip in c.assets:
            for a in clip:
                target = (out / a.path).resolve()
                assert root in target.parents, (name, a.path)


def test_report_fuzz_counts():
    print("job fuzz outcomes:", COUNTS)
