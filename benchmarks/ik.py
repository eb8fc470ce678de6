"""IK speed and accuracy on 10,000 frames: closed form vs refinement vs a DLS Jacobian baseline.

    python benchmarks/ik.py [--frames 10000] [--device auto] [--skip-dls] [--skip-refine]

Targets are real CMU motion at 30 fps (one subject's AMC trials from ../shared/data/cmu/cmu-mocap.zip,
concatenated), solved on that subject's export skeleton, so the closed form can be exact; without the
archive the committed excerpts in tests/data are tiled (each copy turned to a new heading). The DLS
baseline (motiongen.ik.jacobian) iterates every frame until its worst joint is within 1 mm (or 200
iterations). All three run in this process, one after the other, on the same targets.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from motiongen.core import rotations as R  # noqa: E402
from motiongen.ik import IKConfig, solve  # noqa: E402
from benchmarks.baselines.jacobian import solve_dls  # noqa: E402
from motiongen.ik.reference import export_motion  # noqa: E402
from motiongen.mocap.canonical import feature_positions  # noqa: E402
from motiongen.mocap.resample import resample  # noqa: E402

CMU_ZIP = ROOT.parent / "shared" / "data" / "cmu" / "cmu-mocap.zip"


def targets(n: int):
    """(positions (n, 19, 3), export skeleton, description)."""
    if CMU_ZIP.is_file():
        from motiongen.mocap.sources import Source, find_trials, load_trial, read_index

        src = Source(CMU_ZIP)
        idx_path = CMU_ZIP.parent / "subset.tsv"
        index = read_index(idx_path) if idx_path.is_file() else None
        by_subject: dict[str, list] = {}
        for t in find_trials(src, index):
            if t.amc is not None:
                by_subject.setdefault(t.subject, []).append(t)
        cache: dict = {}
        for subject in sorted(by_subject, key=lambda s: -len(by_subject[s])):
            clips, total = [], 0
            for t in by_subject[subject]:
                m = resample(load_trial(src, t, asf_cache=cache), 30.0)
                clips.append(m)
                total += m.num_frames
                if total >= n:
                    break
            if total >= n:
                P = np.concatenate([feature_positions(m) for m in clips])[:n]
                return P, export_motion(clips[0]).skeleton, f"CMU subject {subject}, {len(clips)} AMC trials at 30 fps"
    from motiongen.mocap.asfamc import read_amc, read_asf

    data = ROOT / "tests" / "data" / "cmu" / "asfamc" / "02"
    m = read_amc(data / "02_03.amc", read_asf(data / "02.asf"))
    base = feature_positions(m)
    reps = []
    k = 0
    while sum(len(r) for r in reps) < n:
        rot = R.to_matrix(R.from_axis_angle(np.array([0.0, 1.0, 0.0]), 0.7 * k))
        reps.append(base @ rot.T)
        k += 1
    return np.concatenate(reps)[:n], export_motion(m).skeleton, "tests/data excerpt 02_03 (120 fps) tiled"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=10_000)
    ap.add_argument("--device", default="auto", help="refinement device: auto, cpu, cuda")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--skip-dls", action="store_true")
    ap.add_argument("--skip-refine", action="store_true")
    args = ap.parse_args(argv)

    P, skel, what = targets(args.frames)
    fps = 30.0
    print(f"targets: {len(P)} frames, {what}")
    solve(P[:200], skel, fps)  # warm up
    times = []
    for _ in range(args.repeats):
        t = time.perf_counter()
        res = solve(P, skel, fps)
        times.append(time.perf_counter() - t)
    t_cf = float(np.median(times))
    print(f"closed form : {len(P) / t_cf:12,.0f} frames/s  (median of {args.repeats}: {t_cf * 1e3:.1f} ms)  "
          f"max error {res.stats['max_position_error_m'] * 1e3:.3g} mm, mean {res.stats['mean_position_error_m'] * 1e3:.3g} mm")

    if not args.skip_refine:
        t = time.perf_counter()
        ref = solve(P, skel, fps, IKConfig(refine=True, refine_device=args.device))
        t_ref = time.perf_counter() - t
        s = ref.stats
        print(f"refinement  : {len(P) / t_ref:12,.0f} frames/s  ({t_ref:.2f} s incl. closed form, {s['refine_evaluations']} "
              f"evaluations on {s['refine_device']})  max error {s['max_position_error_m'] * 1e3:.4f} mm")

    if not args.skip_dls:
        t = time.perf_counter()
        _, st = solve_dls(P, skel, fps, tolerance_m=1e-3)
        t_dls = time.perf_counter() - t
        print(f"DLS Jacobian: {len(P) / t_dls:12,.0f} frames/s  ({t_dls:.2f} s, iterations mean {st['iterations_mean']:.1f} "
              f"max {st['iterations_max']}, unconverged {st['unconverged_frames']})  max error "
              f"{st['max_position_error_m'] * 1e3:.4f} mm, mean {st['mean_position_error_m'] * 1e3:.4f} mm")
        print(f"closed form / DLS speed ratio: {t_dls / t_cf:,.0f}x  (closed form also "
              f"{st['max_position_error_m'] / max(res.stats['max_position_error_m'], 1e-12):,.0f}x more accurate at the worst joint)")


if __name__ == "__main__":
    main()
