"""Prompts in the product (issue 26): parsed once against the bank's takes, each part made from the takes
it matched, the parse in every asset and record, lengths shared, refusals before any work, --explain."""

import hashlib
import json
import subprocess
import sys

import numpy as np
import pytest
from click.testing import CliRunner

from motiongen.cli import cli
from motiongen.clips import build_request, make_clips
from motiongen.clips.request import RequestError, generator_for, take_index
from motiongen.errors import JobError, ValidationError
from motiongen.schemas.job import AssetGroup
from motiongen.text import explain, parse_prompt

STAIRS = "a character climbs stairs, then waves for 3 s"


def _export(out, *args):
    return CliRunner().invoke(cli, ["export", "--count", "2", "--seed", "5", "--out", str(out), "--quiet", *map(str, args)])


def test_the_request_holds_the_plan_and_its_parts_as_segments_of_takes():
    r = build_request(AssetGroup(prompt=STAIRS))
    assert r.plan.text == STAIRS and r.plan.to_dict() == parse_prompt(STAIRS, take_index("genmm")).to_dict()
    climb, wave = r.segments
    assert (climb.takes, climb.name, climb.seconds) == (("14_21",), "climb stairs", 4.0)
    assert (wave.takes, wave.name, wave.seconds) == (("14_24", "14_25", "14_26"), "wave", 3.0)
    assert (r.seconds, r.frames) == (7.0, 210)
    assert take_index("genmm") is take_index("default")          # one index per bank and process
    assert r.recipe()["prompt"]["text"] == STAIRS and "prompt" not in build_request(AssetGroup()).recipe()


@pytest.mark.parametrize("prompt, seconds, lengths", [
    ("walks", 7, [7.0]),                                          # one part takes it all
    ("walks then runs", 5, [2.5, 2.5]),                           # several share it in proportion
    ("walks then runs then jumps", None, [4.0, 4.0, 4.0]),        # 4 s a part without --seconds
    ("walks for 2 s then runs then jumps", 10, [2.0, 4.0, 4.0]),  # a part's own length holds, the rest share
    ("walks for 2 s then runs", 9, [2.0, 7.0]),
])
def test_seconds_are_shared_by_the_parts(prompt, seconds, lengths):
    r = build_request(AssetGroup(prompt=prompt, seconds=seconds))
    assert [s.seconds for s in r.segments] == lengths
    assert r.seconds == pytest.approx(sum(lengths)) and r.frames == round(sum(lengths) * 30)


def test_a_prompts_clips_are_made_from_its_matching_takes(tmp_path):
    res = _export(tmp_path, "--format", "glb", "--prompt", STAIRS, "--seconds", 8)
    assert res.exit_code == 0, res.output
    plan = build_request(AssetGroup(prompt=STAIRS, seconds=8)).plan
    matched = {i for p in plan.parts for i in p.take_ids}
    records = json.loads((tmp_path / "manifest.json").read_text())["assets"]
    assert len(records) == 2
    for rec in records:
        sources = rec["extra"]["sources"]
        share = sum(s["share"] for s in sources if s["trial"] in matched)
        assert share >= 0.6, sources
        assert any(s["trial"] == "14_21" for s in sources) and any(s["trial"] in ("14_24", "14_25", "14_26") for s in sources)
        segments = rec["extra"]["segments"]
        assert list(segments) == ["0_climb stairs", "1_wave"]
        assert segments["0_climb stairs"] == {"name": "climb stairs", "takes": ["14_21"], "start_s": 0.0, "end_s": 5.0,
                                              "start_frame": 0, "end_frame": 150}
        assert (segments["1_wave"]["start_s"], segments["1_wave"]["end_frame"]) == (5.0, 240)


def test_each_part_is_made_only_from_its_own_takes():
    r = build_request(AssetGroup(prompt="walks, then climbs stairs, then waves", seconds=6))
    gen = generator_for(r.model)
    schedule = gen.schedule_for(r.segments)
    assert schedule.per_segment and schedule.attempts == 2 * gen.config.attempts
    res = gen.synthesizer.run([np.random.default_rng(s) for s in (1, 2)], r.frames, schedule=schedule, reject=gen._is_copy)
    ids = gen.meta["trial_ids"]
    length = gen.synthesizer.lengths(r.frames)[-1]
    seg = schedule.segment_of(np.arange(res.trials.shape[1]) + gen.synthesizer.patch // 2, length)
    for clip in range(2):
        for n, part in enumerate(r.segments):
            used = {ids[k] for k in res.trials[clip][seg == n]}
            assert used and used <= set(part.takes), (part.name, used)
    # a sequence keeps the clip-wide guard and the config's attempts
    plain = gen.schedule_for(build_request(AssetGroup(sequence="walk:2,run:2")).segments)
    assert not plain.per_segment and plain.attempts is None


def test_the_parse_is_in_the_manifest_usd_and_gltf(tmp_path):
    from pxr import Usd
    import pygltflib

    res = _export(tmp_path, "--format", "glb", "--format", "usda", "--prompt", STAIRS)
    assert res.exit_code == 0, res.output
    want = build_request(AssetGroup(prompt=STAIRS)).plan.to_dict()
    rec = json.loads((tmp_path / "manifest.json").read_text())["assets"][0]
    assert rec["extra"]["prompt"] == STAIRS and rec["extra"]["prompt_plan"] == want
    stage = Usd.Stage.Open(str(next(tmp_path.glob("*.usda"))))
    for meta in (pygltflib.GLTF2().load(str(next(tmp_path.glob("*.glb")))).asset.extras,
                 stage.GetDefaultPrim().GetCustomData()["motiongen"]):
        assert meta["prompt"] == STAIRS
        plan = meta["prompt_plan"]   # lists are JSON text in asset metadata (exporters/_io.asset_metadata)
        assert plan["prompt"] == STAIRS and plan["index"]["fingerprint"] == want["index"]["fingerprint"]
        assert json.loads(plan["parts"]) == want["parts"]
        assert list(meta["segments"]) == ["0_climb stairs", "1_wave"]


def test_explain_prints_the_parse_before_the_work_and_changes_nothing(tmp_path):
    plain = _export(tmp_path / "a", "--format", "glb", "--prompt", STAIRS)
    explained = _export(tmp_path / "b", "--format", "glb", "--prompt", STAIRS, "--explain")
    assert plain.exit_code == explained.exit_code == 0, explained.output
    text = explain(build_request(AssetGroup(prompt=STAIRS)).plan)
    assert explained.output.startswith(text + "\n")
    assert "part 1 'a character climbs stairs': 4 s" in text and "'climb 3 steps' x1 [14_21]" in text
    assert "'direct traffic, wave, point' x3 [14_24, 14_25, 14_26]" in text
    digest = {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in (tmp_path / "a").glob("*.glb")}
    assert digest == {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in (tmp_path / "b").glob("*.glb")}
    assert len(digest) == 2
    # sample --explain prints the same before sampling; --explain without a prompt is refused
    res = CliRunner().invoke(cli, ["sample", "genmm", "--n", "1", "--prompt", STAIRS, "--explain", "--out",
                                   str(tmp_path / "s.npz")])
    assert res.exit_code == 0 and res.output.startswith(text + "\n"), res.output
    for cmd in (["export", "--out", str(tmp_path / "c")], ["sample", "genmm", "--out", str(tmp_path / "c.npz")]):
        res = CliRunner().invoke(cli, [*cmd, "--explain"])
        assert res.exit_code == 1 and "--explain: explains how a --prompt was read" in str(res.exception)
    assert not (tmp_path / "c").exists() and not (tmp_path / "c.npz").exists()


def test_a_prompt_the_data_cannot_answer_fails_before_any_work_naming_every_word(tmp_path):
    out = tmp_path / "out"
    prompt = "a zombie swims, then golfs and rides a bicycle, then walks"
    for extra in ([], ["--explain"]):
        res = CliRunner().invoke(cli, ["export", "--format", "glb", "--prompt", prompt, "--out", str(out), *extra])
        assert res.exit_code == 1 and str(res.exception).startswith("--prompt: part 1 'a zombie swims': "), res.output
        assert not out.exists()
    proc = subprocess.run([sys.executable, "-m", "motiongen.cli", "export", "--prompt", "a person swims", "--out", str(out)],
                          capture_output=True, text=True)
    assert proc.returncode == 1 and not out.exists()
    line = proc.stderr.strip()
    assert "\n" not in line and line.startswith("error: --prompt: nothing in the data matches 'swims'; nearest: "), line
    with pytest.raises(RequestError) as info:
        build_request(AssetGroup(prompt=prompt))
    e = info.value
    assert e.field == "prompt" and "\n" not in e.reason
    for word in ("'zombie'", "'swims'", "'golfs'", "'rides a bicycle'"):
        assert word in e.reason
    assert e.reason.count("nearest: ") == 3 and "part 4" not in e.reason   # the walk is fine
    from motiongen.pipeline.run import run_job
    from motiongen.schemas.job import Job

    with pytest.raises(JobError, match=r"assets\[0\]\.prompt: part 1 'a zombie swims': nothing in the data matches"):
        run_job(Job.model_validate({"output": str(out), "assets": [{"prompt": prompt}]}), progress=False)
    assert not out.exists()


def test_the_api_takes_a_prompt_and_keeps_its_parse():
    import motiongen

    (m,) = motiongen.generate(count=1, prompt="climbs stairs then waves", seconds=3, seed=2)
    assert m.num_frames == 90 and list(m.meta["segments"]) == ["0_climb stairs", "1_wave"]
    assert m.meta["prompt_plan"]["parts"][0]["take_ids"] == ["14_21"] and m.meta["prompt"] == "climbs stairs then waves"
    (clip,) = make_clips(build_request(AssetGroup(prompt="climbs stairs then waves", seconds=3)), [2])
    np.testing.assert_array_equal(clip.motion.rotations, m.rotations)   # the API's clip is the engine's
    with pytest.raises(ValidationError, match="prompt: nothing in the data matches 'swims'"):
        motiongen.generate(count=1, prompt="swims")
