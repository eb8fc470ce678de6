"""The clip request is built and checked once per group, and everything after it trusts it."""

from pathlib import Path

import pytest

from motiongen.clips import request as request_module
from motiongen.clips.request import RequestError, build_request
from motiongen.errors import JobError
from motiongen.pipeline.run import run_job
from motiongen.schemas.job import AssetGroup, Job
from tests.retarget import rigs


def test_a_rig_is_loaded_and_hashed_and_a_prompt_parsed_once_per_group(tmp_path, monkeypatch):
    """100 clips x 2 formats on one rig, in chunks of 16: the rig file is read, hashed and mapped once, the prompt
    parsed once (they were 2 and 200 and 400 times before the request existed)."""
    import motiongen.fileio
    import motiongen.retarget
    import motiongen.text

    rig = rigs.write_gltf(rigs.MIXAMO, tmp_path / "hero.glb")
    counts = {"load": 0, "hash": 0, "map": 0, "prompt": 0}

    def counted(name, fn, only=None):
        def wrapper(*a, **k):
            if only is None or only(*a):
                counts[name] += 1
            return fn(*a, **k)
        return wrapper

    monkeypatch.setattr(request_module, "_RIGS", {})
    monkeypatch.setattr(motiongen.retarget, "load_rig", counted("load", motiongen.retarget.load_rig))
    monkeypatch.setattr(motiongen.retarget, "map_joints", counted("map", motiongen.retarget.map_joints))
    monkeypatch.setattr(motiongen.fileio, "sha256_file", counted("hash", motiongen.fileio.sha256_file,
                                                                 lambda p, *a: Path(p).name == "hero.glb"))
    monkeypatch.setattr(motiongen.text, "parse_prompt", counted("prompt", motiongen.text.parse_prompt))
    job = Job.model_validate({"output": str(tmp_path / "out"), "chunk_size": 16, "assets": [
        {"group": "hero", "rig": str(rig), "prompt": "walks for 1 second", "count": 100, "formats": ["glb", "bvh"],
         "name": "{group}/{index}"}]})
    summary = run_job(job, progress=False)
    assert len(summary.written) == 200
    assert counts == {"load": 1, "hash": 1, "map": 1, "prompt": 1}, counts


@pytest.mark.parametrize("group, field, words", [
    ({"seconds": -1}, "seconds", "seconds must be positive"),
    ({"seconds": 601}, "seconds", "at most 600"),
    ({"seconds": 0.01}, "seconds", "under 2 frames"),
    ({"kind": ["walk"], "prompt": "runs"}, "prompt", "give one of kind, sequence and prompt"),
    ({"sequence": "walk:2", "seconds": 3}, "seconds", "differs from the sequence's total"),
    ({"prompt": "a person swims"}, "prompt", "nothing in the data matches 'swims'; nearest: "),
    ({"prompt": "walks for 2 s then runs for 3 s", "seconds": 6}, "seconds", "add up to 5 s, not the 6 s"),
    ({"prompt": "walks for 8 s then runs", "seconds": 6}, "seconds", "leaving nothing for the other 1"),
    ({"prompt": "walks for 700 s"}, "prompt", "over the 600-s limit"),
    ({"model": "vrnn", "prompt": "walks"}, "prompt", "vrnn cannot be asked for a prompt; use model genmm"),
    ({"loop": True, "seconds": 0.5, "kind": ["walk"]}, "seconds", "a loop must be at least"),
    ({"loop": True, "seconds": 1.5, "fps": 24.5}, "fps", "not a whole number of frames"),
    ({"in_place": True}, "in_place", "applies to loops"),
    ({"rig_map": "map.yaml"}, "rig_map", "needs a rig"),
    ({"model": "vrnn", "kind": ["walk"]}, "kind", "vrnn cannot be asked for a kind of motion; use model genmm"),
    ({"model": "wgan-gp", "loop": True}, "loop", "cannot be asked for a seamless loop"),
    ({"kind": ["playground"]}, "kind", "too little to make new clips"),
    ({"rig": "no-such-rig.glb"}, "rig", "no such rig file"),
])
def test_a_bad_request_names_its_field_once(group, field, words):
    with pytest.raises(RequestError) as info:
        build_request(AssetGroup(**group))
    assert info.value.field == field and words in info.value.reason, str(info.value)
    # a job locates it in its group; the CLI names the option (tests/test_cli.py)
    with pytest.raises(JobError, match=rf"assets\[3\]\.{field}: "):
        raise info.value.at(3)


def test_the_request_carries_what_the_engine_needs():
    r = build_request(AssetGroup(sequence="walk:1.5, slow run:1", fps=24))
    assert (r.generator, r.seconds, r.frames, r.fps, r.project) == ("genmm", 2.5, 75, 24.0, False)
    assert [(s.kinds, s.seconds, s.pace) for s in r.segments] == [(("walk",), 1.5, None), (("run",), 1.0, "slow")]
    projected = build_request(AssetGroup(model="wgan-gp"))
    assert projected.project and projected.projection_sha256 == build_request(AssetGroup()).checkpoint_sha256
    assert (projected.seconds, projected.frames) == (4.0, 120)
    with pytest.raises(AttributeError):   # frozen: nothing downstream changes it
        r.seconds = 3.0
