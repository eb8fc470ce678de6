"""Pace and facing per kind (issue 23): generated clips against the real takes of the kind.

For each kind (motiongen/mocap/kinds.py) the model's bank can be asked for, COUNT clips of SECONDS made as
assets are (``build_request(AssetGroup(kind=[k], seconds=4))`` + ``make_clips``) and the dataset's
non-mirrored trials tagged with the kind (all splits; scaled to the export skeleton's leg length, as
retargeting does), both at 30 fps, per frame:

* root speed: the Hips' horizontal speed over a centred 0.3-s difference (9 frames: about half a run
  stride, so a gait's sway averages out), m/s — the median over all frames (the ratio is generated /
  real), the real takes' median unscaled ("as captured", the subjects' own sizes), and the quartiles of
  the per-clip (per-take) medians;
* facing vs travel: the angle between the pelvis facing (up × the hips line) and the direction of travel,
  on frames moving faster than 0.5 m/s, degrees (0 forward, 90 sideways, 180 backwards) — median and
  quartiles over the moving frames.

Acceptance (issue 23), per kind with ≥ 2 min of data in the bank: median speed within 15 % of real,
median angle within 10° of real. Kinds with less are printed too and marked.

    .venv/bin/python benchmarks/pace_facing.py [--data data/cmu30.npz] [--count 100] [--kinds walk,run]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks._common import ROOT, machine  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", type=Path, default=ROOT / "data" / "cmu30.npz", help="prepared dataset: the real takes by tag")
    ap.add_argument("--model", default="default")
    ap.add_argument("--count", type=int, default=100, help="clips per kind")
    ap.add_argument("--seconds", type=float, default=4.0)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--kinds", default="", help="comma-separated kinds (default: every kind the bank can be asked for)")
    args = ap.parse_args(argv)
    if not args.data.is_file():
        print(f"skipped: needs the prepared dataset {args.data} (motiongen data prepare)")
        return 0

    from motiongen.eval import health as H
    from motiongen.mocap.kinds import KINDS, MIN_KIND_SECONDS
    from motiongen.represent.dataset import Dataset

    t_all = time.perf_counter()
    ds = Dataset(args.data)
    bank = H.bank_kind_seconds(args.model)
    kinds = [k.strip() for k in args.kinds.split(",") if k.strip()] or [k for k in KINDS if bank.get(k, 0.0) >= MIN_KIND_SECONDS]
    print(f"machine: {machine()}; model {args.model}; {args.count} clips of {args.seconds:g} s per kind, seeds {args.seed}..; "
          f"real: {args.data.name}'s trials of the kind (all splits), scaled to the export skeleton's leg length")
    print(f"root speed: Hips' horizontal speed over a centred {H.M.PACE_SPAN_FRAMES}-frame difference; facing vs travel: pelvis "
          f"facing against the travel direction on frames faster than {H.M.MOVING_MPS} m/s")
    head = (f"{'kind':13s} {'bank min':>8s} {'clips':>5s} {'takes':>5s} | {'speed gen':>9s} {'real':>6s} {'ratio':>6s} "
            f"{'as captured':>11s} {'clip medians gen q1-q3':>22s} {'take medians real q1-q3':>23s} | {'angle gen':>9s} {'real':>6s} {'diff':>6s} "
            f"{'gen q1-q3':>11s} {'real q1-q3':>11s} {'moving gen/real':>15s} | {'s':>5s}  verdict")
    print(head)
    results = []
    for kind in kinds:
        t0 = time.perf_counter()
        real = [P for _, P in H.real_takes(ds, kind, min_frames=H.M.PACE_SPAN_FRAMES)]
        clips = H.make_kind_clips(kind, args.count, args.seconds, args.seed, model=args.model)
        gen = H.pace_facing([H.clip_feature_positions(c) for c in clips])
        ref = H.pace_facing(real)
        captured = H.pace_facing([P for _, P in H.real_takes(ds, kind, scaled=False, min_frames=H.M.PACE_SPAN_FRAMES)]).median_speed
        ratio = gen.median_speed / ref.median_speed if ref.median_speed > 0 else float("nan")
        diff = gen.median_angle - ref.median_angle
        minutes = bank.get(kind, float("nan")) / 60
        applies = bank.get(kind, 0.0) >= H.ACCEPTANCE_KIND_SECONDS
        ok_speed, ok_angle = abs(ratio - 1) <= 0.15, abs(diff) <= 10.0
        if not (gen.angle.size or ref.angle.size):      # neither ever travels faster than MOVING_MPS: nothing to compare
            ok_angle, angle_verdict = True, f"angle n/a (no frame faster than {H.M.MOVING_MPS} m/s)"
        elif not (gen.angle.size and ref.angle.size):
            ok_angle, angle_verdict = False, "angle NOT met (" + ("generated" if not gen.angle.size else "real") + " never travels)"
        else:
            angle_verdict = "angle " + ("met" if ok_angle else "NOT met")
        verdict = ("speed " + ("met" if ok_speed else "NOT met") + ", " + angle_verdict
                   + ("" if applies else " (under 2 min: not in the acceptance)"))
        gq, rq = gen.clip_quartiles(), ref.clip_quartiles()
        ga, ra = gen.angle_quartiles(), ref.angle_quartiles()
        print(f"{kind:13s} {minutes:8.2f} {len(clips):5d} {len(real):5d} | {gen.median_speed:9.2f} {ref.median_speed:6.2f} {ratio:6.2f} "
              f"{captured:11.2f} {gq[0]:10.2f} - {gq[1]:4.2f}      {rq[0]:10.2f} - {rq[1]:4.2f}       | {gen.median_angle:9.1f} {ref.median_angle:6.1f} "
              f"{diff:+6.1f} {ga[0]:5.1f}-{ga[1]:5.1f} {ra[0]:5.1f}-{ra[1]:5.1f} {gen.moving_share:8.0%} /{ref.moving_share:4.0%} | "
              f"{time.perf_counter() - t0:5.0f}  {verdict}", flush=True)
        results.append((kind, applies, ok_speed, ok_angle))
    scope = [r for r in results if r[1]]
    print(f"kinds with >= 2 min of data: {len(scope)}; speed within 15 %: {sum(r[2] for r in scope)}/{len(scope)}; "
          f"angle within 10 deg: {sum(r[3] for r in scope)}/{len(scope)} ({time.perf_counter() - t_all:.0f} s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
