"""Root-path control (issue 24): path files and USD curves, the rounded curve, clips that follow it, the
request's checks, determinism and the manifest."""

import hashlib
import json
import math
from pathlib import Path

import numpy as np
import pytest

from motiongen.clips.paths import PathFileError, load_path, resolve_reference, split_reference
from motiongen.core.path import CORNER_ROUNDING_M, PathPlan, RootPath, path_figures

REPO = Path(__file__).resolve().parents[2]
EXAMPLES = REPO / "examples" / "paths"


def _write(tmp_path, text, name="p.json"):
    p = tmp_path / name
    p.write_text(text if isinstance(text, str) else json.dumps(text))
    return str(p)


# ---- path files ----------------------------------------------------------------------------------

@pytest.mark.parametrize("content, field", [
    ({"points": [[0, 0]]}, "points: a path needs at least 2 points, got 1"),
    ({"points": []}, "points: a path needs at least 2 points, got 0"),
    ('{"points": [[0, 0], [NaN, 1]]}', "points[1][0]: must be finite"),
    ({"points": [[0, 0], [1, "2"]]}, "points[1][1]: not a number"),
    ({"points": [[0, 0], [True, 1]]}, "points[1][0]: not a number"),
    ({"points": [[0, 0], [0, 0], [0, 0]]}, "points: the path has zero length"),
    ({"points": [[0, 0, 0], [1, 1, 1]]}, "points[0]: must be a pair [x, z]"),
    ({"points": [0, 1]}, "points[0]: must be a pair [x, z]"),
    ({"points": {"x": 1}}, "points: must be a list of [x, z] pairs"),
    ({"pts": [[0, 0], [1, 1]]}, "pts: unknown field"),
    ({}, "points: missing"),
    ({"points": [[0, 0], [0, 3]], "speed": -1}, "speed: must be a positive number"),
    ([[0, 0], [0, 3]], "a path file is an object"),
    ("{not json", "not valid JSON"),
])
def test_bad_path_files_are_one_line_errors_naming_file_and_field(tmp_path, content, field):
    file = _write(tmp_path, content)
    with pytest.raises(PathFileError) as e:
        load_path(file)
    msg = str(e.value)
    assert msg.startswith(file + ": ") and field in msg and "\n" not in msg, msg


def test_a_path_file_reads_points_speed_and_names_itself_by_file_name(tmp_path):
    file = _write(tmp_path, {"points": [[0, 0], [0, 4], [0, 4], [3, 4]], "speed": 1.2}, "hero path.json")
    path = load_path(file)
    assert path.points.tolist() == [[0, 0], [0, 4], [3, 4]]   # the repeated vertex dropped
    assert path.speed == 1.2 and path.source == "hero path.json"
    with pytest.raises(PathFileError, match="no-such.json: cannot read"):
        load_path(str(tmp_path / "no-such.json"))


def test_references_split_and_resolve_relative_to_a_folder(tmp_path):
    assert split_reference("a/layout.usda:/World/Paths/hero") == ("a/layout.usda", "/World/Paths/hero")
    assert split_reference("walk.json") == ("walk.json", None)
    assert resolve_reference("layout.usd:/P", tmp_path) == f"{(tmp_path / 'layout.usd').resolve()}:/P"
    with pytest.raises(PathFileError, match="needs the curve's prim path"):
        load_path(str(tmp_path / "layout.usda"))


# ---- USD curves ----------------------------------------------------------------------------------

def _stage(path, up="Y", mpu=1.0):
    from pxr import Usd, UsdGeom

    stage = Usd.Stage.CreateNew(str(path))
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.y if up == "Y" else UsdGeom.Tokens.z)
    UsdGeom.SetStageMetersPerUnit(stage, mpu)
    return stage


def test_a_basis_curve_reads_in_the_stages_units_up_axis_and_world_transform(tmp_path):
    from pxr import Gf, UsdGeom

    # a Y-up stage in centimetres: the curve under a parent moved 100 cm along +X
    f = tmp_path / "layout.usda"
    stage = _stage(f, "Y", 0.01)
    UsdGeom.Xform.Define(stage, "/World/Paths").AddTranslateOp().Set(Gf.Vec3d(100, 0, 0))
    curve = UsdGeom.BasisCurves.Define(stage, "/World/Paths/hero")
    curve.CreatePointsAttr([(0, 0, 0), (0, 0, 400), (300, 0, 400)])
    curve.CreateCurveVertexCountsAttr([3])
    curve.CreateTypeAttr("linear")
    stage.GetRootLayer().Save()
    path = load_path(f"{f}:/World/Paths/hero")
    np.testing.assert_allclose(path.points, [[1, 0], [1, 4], [4, 4]], atol=1e-9)
    assert path.source == "layout.usda:/World/Paths/hero"

    # a Z-up stage in metres: its floor is XY, and +Y there is -Z here
    g = tmp_path / "zup.usda"
    stage = _stage(g, "Z", 1.0)
    prim = stage.DefinePrim("/Track", "Xform")       # any prim with a points attribute
    from pxr import Sdf

    prim.CreateAttribute("points", Sdf.ValueTypeNames.Point3fArray).Set([(0, 0, 0), (0, 5, 0)])
    stage.GetRootLayer().Save()
    np.testing.assert_allclose(load_path(f"{g}:/Track").points, [[0, 0], [0, -5]], atol=1e-6)


def test_usd_errors_name_the_prim(tmp_path):
    f = tmp_path / "layout.usda"
    stage = _stage(f)
    stage.DefinePrim("/World/Empty", "Xform")
    stage.GetRootLayer().Save()
    with pytest.raises(PathFileError, match=r"layout.usda:/World/Missing: no such prim"):
        load_path(f"{f}:/World/Missing")
    with pytest.raises(PathFileError, match=r"layout.usda:/World/Empty: points: the prim has no points"):
        load_path(f"{f}:/World/Empty")
    with pytest.raises(PathFileError, match="no such file"):
        load_path(f"{tmp_path / 'other.usda'}:/World")


# ---- the curve -----------------------------------------------------------------------------------

def test_corners_are_rounded_by_at_most_half_a_metre_and_figures_measure_against_the_curve():
    path = RootPath(np.array([[0.0, 0.0], [0.0, 4.0], [4.0, 4.0]]))
    curve = path.curve()
    # a 90-degree corner: an arc of radius 0.5 from 0.5 m before the corner to 0.5 m after it
    assert curve.length == pytest.approx(8.0 - 1.0 + 0.5 * math.pi / 2, abs=1e-3)
    corner_gap = np.min(np.linalg.norm(curve.samples - [0.0, 4.0], axis=1))
    assert corner_gap == pytest.approx(CORNER_ROUNDING_M * (math.sqrt(2) - 1), abs=0.01)
    assert curve.heading_at(0.0) == pytest.approx(0.0, abs=1e-6)             # faces +Z at the start
    assert curve.heading_at(curve.length) == pytest.approx(math.pi / 2, abs=1e-6)   # then +X
    assert curve.curvature_at(4.0) > 0                                           # a turn towards +X: heading grows
    # a root walking the curve exactly follows it; a shifted one is off by its shift
    t = np.linspace(0, curve.length, 200)
    on = curve.point_at(t)
    figs = path_figures(on, curve.heading_at(t), curve, 30.0)
    assert figs["mean_distance_m"] < 1e-6 and figs["end_distance_m"] < 1e-6 and figs["max_backtrack_m"] < 1e-6
    assert figs["facing_error_median_deg"] < 1.0
    back = np.concatenate([on[:100], on[100:90:-1], on[90:]])
    assert path_figures(back, np.zeros(len(back)), curve, 30.0)["max_backtrack_m"] > 0.3


def test_a_plan_covers_the_path_by_its_arrival():
    path = RootPath(np.array([[0.0, 0.0], [0.0, 6.0]]))
    plan = PathPlan.at_pace(path, 1.2)
    assert plan.distance(plan.arrive_s) == pytest.approx(6.0)
    assert plan.speed(0.0) == pytest.approx(1.2) and plan.speed(plan.arrive_s) == pytest.approx(0.0)
    assert PathPlan(path, PathPlan.pace_to_arrive(path, 8.0), 8.0).distance(8.0) == pytest.approx(6.0)


def test_a_root_path_refuses_bad_points():
    for bad in ([[0, 0]], [[0, 0], [0, 0]], [[0, 0], [np.nan, 1]], [[0, 0, 0], [1, 1, 1]]):
        with pytest.raises(ValueError):
            RootPath(np.array(bad, dtype=float))


# ---- clips that follow paths -----------------------------------------------------------------------

def _clips(path, count=2, seed=0, **group):
    from motiongen.clips import build_request, make_clips
    from motiongen.schemas.job import AssetGroup

    request = build_request(AssetGroup(path=path, count=count, seed=seed, **{"kind": ["walk"], **group}))
    return request, make_clips(request, [seed + i for i in range(count)])


@pytest.mark.parametrize("points", [[[0, 0], [0, 5]], [[0, 0], [0, 3], [3, 3]]], ids=["straight", "l_turn"])
def test_walks_follow_a_straight_and_an_l_path_within_bounds(points):
    from motiongen.core.kinematics import positions as fk

    request, clips = _clips({"points": points}, count=2)
    curve = request.path.path.curve()
    # without seconds: the natural pace of the kind's takes, arriving at the end of the clip
    assert request.seconds == pytest.approx(request.path.arrive_s, abs=1 / 30)
    for clip in clips:
        figs = clip.metadata["path"]["figures"]
        assert figs["mean_distance_m"] <= 0.15 and figs["max_distance_m"] <= 0.5, figs
        assert figs["end_distance_m"] <= 0.5 and figs["max_backtrack_m"] <= 0.2, figs
        assert figs["facing_error_median_deg"] <= 20, figs
        hips = fk(clip.motion)[:, 0]
        # it starts at the first point (the hips over it), facing the second, and ends near the last
        assert np.linalg.norm(hips[0, [0, 2]] - curve.samples[0]) < 0.1
        assert np.linalg.norm(hips[-1, [0, 2]] - curve.samples[-1]) < 0.5
        assert hips[:, 1].min() > 0.5    # upright: hips at walking height all along
    assert clips[0].provenance["path"]["points"] == [[float(x), float(z)] for x, z in points]


def test_seconds_paces_the_clip_to_arrive_then_or_is_refused_naming_the_path(tmp_path):
    from motiongen.clips import RequestError, build_request
    from motiongen.schemas.job import AssetGroup

    file = _write(tmp_path, {"points": [[0, 0], [0, 6]]}, "six.json")
    request = build_request(AssetGroup(kind=["walk"], path=file, seconds=6.0))
    assert request.seconds == 6.0 and request.path.arrive_s == 6.0
    assert request.path.pace == pytest.approx(6.0 / 5.5)
    with pytest.raises(RequestError) as e:
        build_request(AssetGroup(kind=["walk"], path=file, seconds=1.5))
    assert e.value.field == "seconds" and file in e.value.reason and "needs 6.00 m/s" in e.value.reason
    assert "real speed range" in e.value.reason
    with pytest.raises(RequestError, match="speed 9.00 m/s is outside walk's real speed range"):
        build_request(AssetGroup(kind=["walk"], path={"points": [[0, 0], [0, 6]], "speed": 9}))
    with pytest.raises(RequestError, match="does not loop"):
        build_request(AssetGroup(kind=["walk"], path=file, loop=True, seconds=2))
    with pytest.raises(RequestError, match="wgan-gp cannot follow a path"):
        build_request(AssetGroup(model="wgan-gp", path=file))
    with pytest.raises(RequestError) as e:
        build_request(AssetGroup(kind=["walk"], path=str(tmp_path / "missing.json")))
    assert e.value.field == "path" and "missing.json: cannot read the path file" in e.value.reason


def test_a_path_request_records_the_path_and_others_record_nothing_new():
    from motiongen.clips import build_request
    from motiongen.schemas.job import AssetGroup

    with_path = build_request(AssetGroup(kind=["walk"], path={"points": [[0, 0], [0, 3]]})).recipe()
    assert with_path["path"]["points"] == [[0.0, 0.0], [0.0, 3.0]] and with_path["path"]["source"] == "path"
    assert "path" not in build_request(AssetGroup(kind=["walk"], seconds=2)).recipe()


def test_a_path_clip_does_not_depend_on_its_batch():
    path = {"points": [[0, 0], [0, 3], [2, 3]]}
    _, alone = _clips(path, count=1, seed=5)
    _, batch = _clips(path, count=3, seed=3)
    a, b = alone[0].motion, batch[2].motion
    assert b.meta["seed"] == 5
    assert np.array_equal(a.rotations, b.rotations) and np.array_equal(a.root_positions, b.root_positions)


def test_a_prompt_follows_a_path_with_its_parts_sharing_the_length():
    request, clips = _clips({"points": [[0, 0], [0, 4]]}, count=1, kind=None, prompt="a person walks")
    assert request.plan is not None and request.seconds == pytest.approx(request.path.arrive_s, abs=1 / 30)
    figs = clips[0].metadata["path"]["figures"]
    assert figs["mean_distance_m"] <= 0.15 and figs["end_distance_m"] <= 0.5, figs


def test_runs_on_the_s_curve_stay_on_it_and_come_from_plain_run_takes():
    """Seeds 12 and 19 once opened with a take facing 53 deg off its travel (0.6 m off the S-curve); a run path
    clip once ducked under a bar and rolled (run-and-duck, dive-over-roll takes). Neither may come back."""
    from motiongen.clips.request import generator_for
    from motiongen.mocap.kinds import kinds_of

    request, clips = _clips(str(EXAMPLES / "s_curve.json"), count=1, seed=12, kind=["run"])
    _, more = _clips(str(EXAMPLES / "s_curve.json"), count=1, seed=19, kind=["run"])
    gen = generator_for("genmm")
    tags = dict(zip(gen.meta["trial_ids"], gen.meta["trial_tags"]))
    for clip in clips + more:
        figs = clip.metadata["path"]["figures"]
        assert figs["mean_distance_m"] <= 0.15 and figs["max_distance_m"] <= 0.5, figs
        assert all(kinds_of(tags[s["trial"]]) == {"run"} for s in clip.provenance["sources"]), clip.provenance["sources"]
    # the plain-run takes are a subset of the run kind's, and the request's pace comes from them
    plain, every = gen.path_trials(("run",)), gen.kind_trials(("run",))
    assert plain.sum() < every.sum() and not (plain & ~every).any()
    assert request.path.pace == pytest.approx(gen.path_pace(plain)[0])


def test_a_path_walk_is_made_of_takes_that_travel_near_its_pace():
    """A 1.1 m/s walk once blended slow, stealthy walks (0.4-0.6 m/s): 2 m in its first 3 s, 0.7 m short of the end."""
    from motiongen.clips.request import generator_for
    from motiongen.models.genmm.generator import PATH_PACE_SPREAD

    request, clips = _clips(str(EXAMPLES / "straight.json"), count=1, seed=4)
    gen = generator_for("genmm")
    pace = request.path.pace
    speed = dict(zip(gen.meta["trial_ids"], gen.trial_travel_speeds()))
    assert all(pace / PATH_PACE_SPREAD <= speed[s["trial"]] <= pace * PATH_PACE_SPREAD for s in clips[0].provenance["sources"])
    assert clips[0].metadata["path"]["figures"]["end_distance_m"] <= 0.5
    near = gen.path_trials(("walk",), pace)
    assert 0 < near.sum() < gen.path_trials(("walk",)).sum()


def test_the_steered_shortlist_is_the_nearest_by_code_and_steered_distance_and_batch_independent():
    from motiongen.clips.request import generator_for
    from motiongen.models.genmm.path import steered_shortlist

    gen = generator_for("genmm")
    syn = gen.synthesizer
    level, index = syn.levels[0], syn.index
    rng = np.random.default_rng(0)
    starts = rng.integers(0, level.num_patches, 40)
    queries = level.gather(starts) + rng.normal(0, 0.05, (40, level.patch, level.frames.shape[1])).astype(np.float32)
    candidates = rng.integers(-1, level.num_patches, (40, 30))
    candidates[:, 3] = candidates[:, 2]                      # duplicates count once
    cols, weight = np.array([0, 1, 2]), np.array([1.0, 6.0, 2.0])
    short = steered_shortlist(level, index, queries, candidates, cols, weight, 8)
    # the same in float64 by brute force
    for m in range(40):
        cand = np.unique(candidates[m][candidates[m] >= 0])
        q = index.encode(queries[m].reshape(1, -1).astype(np.float64))[0]
        code = index.augmented[cand][:, :-1].astype(np.float64)
        d = ((code - q) ** 2).sum(axis=1) / index.scale ** 2
        patches = level.gather(cand).astype(np.float64)
        d += (((patches[..., cols] - queries[m][:, cols].astype(np.float64)) ** 2).sum(axis=1) * weight).sum(axis=1)
        want = cand[np.argsort(d, kind="stable")[:8]]
        assert set(short[m][short[m] >= 0]) == set(want)
    assert np.array_equal(steered_shortlist(level, index, queries[:7], candidates[:7], cols, weight, 8), short[:7])


# ---- jobs: determinism and the manifest --------------------------------------------------------------

def _path_job(path_file, out):
    """Three walks along ``path_file`` as a job writing glb (no mesh) to ``out``, two clips a chunk."""
    from motiongen.schemas.job import Job

    return Job.model_validate({"output": str(out), "chunk_size": 2, "assets": [
        {"kind": "walk", "path": path_file, "count": 3, "seed": 11, "formats": ["glb"], "mesh": False}]})


def _glb_digests(folder) -> dict[str, str]:
    """SHA-256 of each glb in ``folder``, by file name."""
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(folder.glob("*.glb"))}


def test_path_jobs_are_byte_identical_across_shards_and_workers_and_the_manifest_carries_the_path(tmp_path):
    from motiongen.pipeline.run import run_job

    path_file = _write(tmp_path, {"points": [[0, 0], [0, 2], [1.5, 2]]}, "l.json")

    run_job(_path_job(path_file, tmp_path / "whole"), progress=False)
    whole = _glb_digests(tmp_path / "whole")
    assert len(whole) == 3
    for i in range(2):
        run_job(_path_job(path_file, tmp_path / "shards"), shard=(i, 2), progress=False)
    assert _glb_digests(tmp_path / "shards") == whole
    run_job(_path_job(path_file, tmp_path / "workers"), workers=2, progress=False)
    assert _glb_digests(tmp_path / "workers") == whole
    manifest = json.loads((tmp_path / "whole" / "manifest.json").read_text())
    rec = manifest["assets"][0]["extra"]["path"]
    assert rec["source"] == "l.json" and rec["points"] == [[0.0, 0.0], [0.0, 2.0], [1.5, 2.0]]
    assert set(rec["figures"]) >= {"mean_distance_m", "max_distance_m", "end_distance_m", "max_backtrack_m",
                                   "facing_error_median_deg", "pace_mps"}
    assert rec["figures"]["max_distance_m"] <= 0.5
    # the review page draws the path on the floor: each tile carries the rounded curve and the figures
    from motiongen.gallery import write_gallery
    from motiongen.gallery.build import read_data

    write_gallery(tmp_path / "whole")
    tile = read_data(tmp_path / "whole")["tiles"][0]
    assert tile["path"]["source"] == "l.json" and tile["path"]["figures"] == rec["figures"]
    curve = np.array(tile["path"]["curve"])
    assert curve[0].tolist() == [0.0, 0.0] and curve[-1].tolist() == [1.5, 2.0] and len(curve) > 20
    assert "path" not in dict(tile["extra"])


@pytest.mark.slow
def test_path_jobs_are_byte_identical_on_ray(tmp_path):
    from motiongen.pipeline.run import run_job

    ray = pytest.importorskip("ray")
    path_file = _write(tmp_path, {"points": [[0, 0], [0, 2], [1.5, 2]]}, "l.json")

    run_job(_path_job(path_file, tmp_path / "whole"), progress=False)
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False, runtime_env={"env_vars": {"PYTHONPATH": str(REPO)}})
    try:
        run_job(_path_job(path_file, tmp_path / "ray"), executor="ray", progress=False)
    finally:
        ray.shutdown()
    assert _glb_digests(tmp_path / "ray") == _glb_digests(tmp_path / "whole")


def test_the_cli_and_the_api_take_a_path(tmp_path):
    from click.testing import CliRunner

    import motiongen
    from motiongen.cli import cli

    bad = _write(tmp_path, {"points": [[0, 0]]}, "bad.json")
    res = CliRunner().invoke(cli, ["export", "--kind", "walk", "--path", bad, "--out", str(tmp_path / "o"), "--quiet"])
    assert res.exit_code == 1
    msg = str(res.exception)   # cli.main prints it as one line
    assert msg.startswith("--path: ") and "bad.json: points: a path needs at least 2 points" in msg and "\n" not in msg
    motions = motiongen.generate(count=1, kind="walk", path={"points": [[0, 0], [0, 2.5]]})
    assert motions[0].meta["path"]["figures"]["end_distance_m"] <= 0.5
