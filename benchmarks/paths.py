"""Root-path control (issue 24): how well genmm's clips follow a path, and what following it costs.

For each path shape (straight 8 m, an L-turn of 4 + 4 m, an S-curve over 7 m: ``examples/paths/``) and
kind (walk, run), COUNT clips (seeds 0..COUNT-1) made as assets are (``build_request(AssetGroup(kind=,
path=))`` + ``make_clips``: IK, foot cleanup, 30 fps), per clip the figures the manifest records
(:func:`motiongen.core.path.path_figures`, of the hips and the pelvis facing of the written motion):

* root distance from the (rounded) path, mean and max over frames, m; end distance (last frame to the
  path's end), m; max backtrack (how far the progress along the path ever fell back), m;
* facing: median angle between the pelvis facing and the path's tangent (frames moving > 0.3 m/s), deg;
* pace: median hips speed of the moving frames, m/s, against the kind's real range (the 10th-90th
  percentile of the bank takes' median speeds, :meth:`GenMMGenerator.path_pace`);
* foot skating (:func:`motiongen.eval.metrics.foot_skating_ratio`) and jitter (mean joint acceleration)
  against COUNT clips of the same kind and length without a path (ratios);
* classified kind: the share of 4-s pieces that :class:`motiongen.eval.kinds.KindClassifier` (trained on
  the dataset's training takes, ~1 min) labels as the kind asked for (``--no-classify`` skips it).

``--skate-seeds N`` (0 to skip) measures foot skating again over seeds 0..N-1 of each shape and kind, with and
without the path: the share of low foot frames that move is a count of a few frames per run clip (1/32 steps), so 20
seeds of 3-s runs put the ratio anywhere from 0.7 to 1.8 between two settings that differ in nothing that matters;
60 seeds read it firmer.

Then ``--seconds 8`` on the straight path (walk): the clip's length and end distance; and clips/s end to
end (``motiongen export --format glb --workers 2``, process start included) for the 8-m straight walk.

Acceptance (issue 24): mean distance <= 0.15 m, max <= 0.5 m, end <= 0.5 m, backtrack <= 0.2 m, facing
median <= 20 deg, pace within the real range, --seconds 8 ends at 8 s within 0.5 m; skating <= 1.5x,
jitter <= 1.3x; still classified as the kind; >= 10 clips/s on 2 cores.

    .venv/bin/python benchmarks/paths.py [--count 20] [--kinds walk,run] [--shapes straight,l_turn,s_curve]
        [--no-classify] [--no-throughput] [--skate-seeds 60] [--data data/cmu30.npz]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks._common import ROOT, machine  # noqa: E402

SHAPES = ("straight", "l_turn", "s_curve")
FIGURES = ("mean_distance_m", "max_distance_m", "end_distance_m", "max_backtrack_m", "facing_error_median_deg", "pace_mps")


def make(kind: str, count: int, *, path=None, seconds=None):
    """COUNT clips of ``kind`` (seeds 0..), following ``path`` (a file) or of ``seconds`` without one."""
    from motiongen.clips import build_request, make_clips
    from motiongen.schemas.job import AssetGroup

    request = build_request(AssetGroup(kind=[kind], path=None if path is None else str(path), seconds=seconds, count=count))
    clips = []
    for s in range(0, count, 16):
        seeds = list(range(s, min(count, s + 16)))
        clips += make_clips(request, seeds, seeds)
    return request, clips


def feature_positions(clips) -> list[np.ndarray]:
    from motiongen.eval.health import clip_feature_positions

    return [clip_feature_positions(c) for c in clips]


def body_figures(positions: list[np.ndarray]) -> tuple[float, float]:
    """(foot skating, jitter) of clips of one length."""
    from motiongen.core import TRAIN_FPS
    from motiongen.eval import metrics as M

    P = np.stack(positions)
    return M.foot_skating_ratio(P, TRAIN_FPS), M.mean_joint_acceleration(P, TRAIN_FPS)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--count", type=int, default=20, help="clips per shape and kind")
    ap.add_argument("--kinds", default="walk,run")
    ap.add_argument("--shapes", default=",".join(SHAPES))
    ap.add_argument("--data", type=Path, default=ROOT / "data" / "cmu30.npz", help="prepared dataset (the kind classifier)")
    ap.add_argument("--no-classify", action="store_true")
    ap.add_argument("--no-throughput", action="store_true")
    ap.add_argument("--skate-seeds", type=int, default=0, help="foot skating again over this many seeds (0: skip)")
    ap.add_argument("--throughput-only", action="store_true", help="only the end-to-end rate (with and without the path)")
    ap.add_argument("--throughput-clips", type=int, default=48, help="clips per end-to-end run (more: less of the start)")
    args = ap.parse_args(argv)
    if args.throughput_only:
        throughput([], args.throughput_clips)
        return 0

    from motiongen.clips.request import generator_for

    kinds = [k for k in args.kinds.split(",") if k]
    shapes = [s for s in args.shapes.split(",") if s]
    print(f"machine: {machine()}; {args.count} clips per shape and kind (seeds 0..{args.count - 1}), genmm shipped bank")
    classifier = None
    if not args.no_classify and args.data.is_file():
        from motiongen.eval.kinds import KindClassifier
        from motiongen.represent.dataset import Dataset

        t0 = time.perf_counter()
        classifier = KindClassifier(Dataset(args.data), set(), seed=0)
        print(f"kind classifier trained on {args.data.name}'s training takes: {time.perf_counter() - t0:.0f} s")
    gen = generator_for("genmm")
    head = ("path", "kind", "length m", "mean dist m", "max dist m", "end m", "backtrack m", "facing med deg",
            "pace m/s (real range)", "skating x", "jitter x", "classified", "s/clip")
    print("\n| " + " | ".join(head) + " |\n|" + "---|" * len(head))
    failures = []
    for kind in kinds:
        natural, low, high = gen.path_pace(gen.kind_trials((kind,)))
        for shape in shapes:
            file = ROOT / "examples" / "paths" / f"{shape}.json"
            t0 = time.perf_counter()
            request, clips = make(kind, args.count, path=file)
            per_clip = (time.perf_counter() - t0) / len(clips)
            figs = {k: np.array([c.metadata["path"]["figures"][k] for c in clips]) for k in FIGURES}
            pos = feature_positions(clips)
            _, plain = make(kind, args.count, seconds=request.seconds)
            skate, jitter = body_figures(pos)
            skate0, jitter0 = body_figures(feature_positions(plain))
            label = "-"
            if classifier is not None:
                labels = classifier.label_takes(pos)
                label = f"{np.mean([x == kind for x in labels]):.0%} {kind}"
            mean_d, max_d, end_d, back = (figs[k] for k in FIGURES[:4])
            facing, pace = figs["facing_error_median_deg"], figs["pace_mps"]
            in_range = np.mean((pace >= low) & (pace <= high))
            print(f"| {shape} | {kind} | {request.path.path.curve().length:.2f} | {mean_d.mean():.3f} (worst {mean_d.max():.3f}) | "
                  f"{np.median(max_d):.2f} (worst {max_d.max():.2f}) | {np.median(end_d):.2f} (worst {end_d.max():.2f}) | "
                  f"{back.max():.3f} | {np.median(facing):.1f} (worst {facing.max():.1f}) | "
                  f"{np.median(pace):.2f} ({low:.2f}-{high:.2f}; {in_range:.0%} in) | {skate / max(skate0, 1e-9):.2f} "
                  f"({skate:.4f}/{skate0:.4f}) | {jitter / jitter0:.2f} | {label} | {per_clip:.2f} |")
            checks = {"mean dist <= 0.15": mean_d.max() <= 0.15, "max dist <= 0.5": max_d.max() <= 0.5,
                      "end <= 0.5": end_d.max() <= 0.5, "backtrack <= 0.2": back.max() <= 0.2,
                      "facing <= 20": np.median(facing) <= 20, "pace in range": in_range == 1.0,
                      "skating <= 1.5x": skate <= 1.5 * skate0, "jitter <= 1.3x": jitter <= 1.3 * jitter0}
            failures += [f"{shape}/{kind}: {name}" for name, ok in checks.items() if not ok]
    print("\n(distances: the hips over the floor against the path with corners rounded by 0.5 m; 'worst' is the worst clip)")
    if args.skate_seeds:
        print(f"\nfoot skating over {args.skate_seeds} seeds, path / no path (ratio):")
        for kind in kinds:
            for shape in shapes:
                request, clips = make(kind, args.skate_seeds, path=ROOT / "examples" / "paths" / f"{shape}.json")
                _, plain = make(kind, args.skate_seeds, seconds=request.seconds)
                skate, skate0 = body_figures(feature_positions(clips))[0], body_figures(feature_positions(plain))[0]
                print(f"  {shape} {kind}: {skate:.4f} / {skate0:.4f} ({skate / max(skate0, 1e-9):.2f}x)")

    if "walk" in kinds:
        request, clips = make("walk", args.count, path=ROOT / "examples" / "paths" / "straight.json", seconds=8.0)
        ends = np.array([c.metadata["path"]["figures"]["end_distance_m"] for c in clips])
        lengths = np.array([c.motion.num_frames / c.motion.fps for c in clips])
        print(f"\n--seconds 8, straight 8 m, walk: clips last {lengths.min():.3f}-{lengths.max():.3f} s, paced at "
              f"{request.path.pace:.2f} m/s; end distance median {np.median(ends):.2f} m, worst {ends.max():.2f} m")
        if ends.max() > 0.5:
            failures.append("--seconds 8: end > 0.5 m")

    if not args.no_throughput:
        throughput(failures, args.throughput_clips)
    print("\nshort of the acceptance bounds: " + ("; ".join(failures) if failures else "none"))
    return 0


def throughput(failures: list, n: int = 48) -> None:
    """Clips/s of ``motiongen export --format glb --no-mesh --workers 2`` (process start included): walks along
    the 8-m straight path, then as many walks of the same length without a path."""
    from motiongen.clips import build_request
    from motiongen.schemas.job import AssetGroup

    path = ROOT / "examples" / "paths" / "straight.json"
    seconds = build_request(AssetGroup(kind=["walk"], path=str(path))).seconds
    rates = {}
    for label, extra in (("path", ["--path", str(path)]), ("no path", ["--seconds", f"{seconds:g}"])):
        with tempfile.TemporaryDirectory() as tmp:
            cmd = [sys.executable, "-m", "motiongen.cli", "export", "--kind", "walk", *extra, "--count", str(n), "--format", "glb",
                   "--workers", "2", "--out", tmp, "--quiet", "--no-mesh"]
            t0 = time.perf_counter()
            subprocess.run(cmd, check=True, capture_output=True, cwd=ROOT)
            wall = time.perf_counter() - t0
            made = len(json.loads((Path(tmp) / "manifest.json").read_text())["assets"])
            rates[label] = made / wall
            print(f"\nend to end, {label}: {made} walks of {seconds:.2f} s{' along the 8-m straight path' if label == 'path' else ''} "
                  f"(glb, no mesh), --workers 2: {wall:.1f} s, {rates[label]:.2f} clips/s (process start included)")
    if rates["path"] < 10:
        failures.append(f"throughput {rates['path']:.2f} < 10 clips/s")


if __name__ == "__main__":
    raise SystemExit(main())
