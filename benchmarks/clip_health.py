"""Seams, starts, holds and IK errors of clips as made for assets (issue 23's acceptance figures).

Clips come from the clip engine as every asset does (``build_request(AssetGroup(...))`` + ``make_clips``:
the generator the registry loads, IK onto the export skeleton, loops solved as rings), measured on the
Motion the writers get (30 fps). Real takes are the dataset's non-mirrored trials of the kind (all splits),
scaled to the export skeleton's leg length (as retargeting does), so heights compare on one body.

(a) **Loop seams**: LOOPS loops of 3 s per kind in --loop-kinds (``AssetGroup(kind=[k], loop=True,
    seconds=3)``). Per loop and per export joint (23, world), the seam step (last frame -> first frame,
    the root's travel per cycle taken out as in motiongen/ik/loop.py) and the velocity change (|second
    difference|) at the frames either side of it, against the clip's own 95th percentile of the same
    changes over its other frames. A seam passes when both stay within it at every joint. The same
    test on an ordinary frame (the middle one) is printed as the base rate: 23 joints x 2 changes under
    their own p95 at once is not a given even away from the seam. Target: >= 95 % of >= 100 loops.
(b) **Openings**: STARTS clips of --seconds per kind in --start-kinds. Thresholds from the kind's real
    takes (every frame): hips above their 99th-percentile height at frame 0, or both feet above the
    99th percentile of the lowest foot's height ("mid-air"; not counted for jump and acrobatics); the
    hips' mean height over the first 0.5 s under the 1st percentile of any 0.5 s of the real takes
    ("crouched"); for walk and run, a first 0.5 s slower than half the kind's real median root speed
    ("standing"). Printed with the same flags on the real takes' own first frames and at openings
    anywhere in them (every 5th frame).
(c) **Frozen holds**: in the same clips, the longest stretch whose mean joint speed stays under 0.1 m/s,
    against the kind's real takes' longest (their maximum and 90th percentile over takes).
(d) **IK errors**: IK_CLIPS default clips (any kind, 4 s); per frame the largest feature-joint error
    (``clip.result.position_error_m``): the share of frames within 3 cm and the worst. Target: <= 3 cm on
    99.9 % of frames over 2,000 clips.

    .venv/bin/python benchmarks/clip_health.py [--loops 100] [--starts 200] [--ik-clips 2000] [--only seams,starts,ik]
"""

from __future__ import annotations

import argparse
import sys
import time
from collections import Counter
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks._common import ROOT, machine  # noqa: E402

START_KINDS = "any,walk,run,jump,dance,martial_arts,everyday,pantomime"


def _kind(k: str):
    return None if k in ("any", "") else k


def seams(args, H) -> None:
    print(f"\n(a) loop seams: {args.loops} loops of {args.loop_seconds:g} s per kind; per joint (23 export joints, world), seam "
          "step and velocity change vs the clip's own p95 (the root travel per cycle taken out)")
    print(f"{'kind':8s} {'loops':>5s} {'seam within p95':>15s} {'pose only':>9s} {'vel. only':>9s} {'ordinary frame':>14s} "
          f"{'worst seam/p95 median (max): pose':>34s} {'velocity':>15s} {'travel m':>8s}  most often worst joint   s")
    total = passed = 0
    for k in args.loop_kinds.split(","):
        t0 = time.perf_counter()
        clips = H.make_kind_clips(_kind(k), args.loops, args.loop_seconds, args.seed, loop=True, model=args.model)
        r = H.seam_health(clips)
        within = np.array([x["within"] for x in r])
        pose = np.array([np.all(x["pose"] <= x["pose_p95"]) for x in r])
        vel = np.array([np.all(x["velocity"] <= x["velocity_p95"]) for x in r])
        ordinary = np.array([x["ordinary_within"] for x in r])
        wp = np.array([x["worst_pose"] for x in r])
        wv = np.array([x["worst_velocity"] for x in r])
        joints = Counter(x["worst_joint"] for x in r if not x["within"]).most_common(3)
        travel = np.median([x["travel_m"] for x in r])
        total += len(r)
        passed += int(within.sum())
        print(f"{k:8s} {len(r):5d} {within.mean():15.0%} {pose.mean():9.0%} {vel.mean():9.0%} {ordinary.mean():14.0%} "
              f"{np.median(wp):24.2f} ({wp.max():5.2f}) {np.median(wv):8.2f} ({wv.max():5.2f}) {travel:8.2f}  "
              f"{', '.join(f'{j} {c}' for j, c in joints) or '-':22s} {time.perf_counter() - t0:4.0f}", flush=True)
    print(f"all loops: {passed}/{total} = {passed / max(total, 1):.0%} seams within the clip's own p95 at every joint (target >= 95 %)")


def starts_and_holds(args, H, ds) -> None:
    print(f"\n(b) openings and (c) frozen holds: {args.starts} clips of {args.seconds:g} s per kind; thresholds from the kind's real "
          "takes (all splits, scaled to the export skeleton)")
    print(f"{'kind':13s} {'takes':>5s} {'hips>m':>6s} {'feet>m':>6s} {'crouch<m':>8s} {'slow<m/s':>8s} | {'clips':>5s} {'mid-air':>7s} "
          f"{'crouched':>8s} {'standing':>8s} {'implausible':>11s} | {'real 1st frames':>15s} {'real anywhere':>13s} | "
          f"{'hold real max/p90 s':>19s} {'gen max s':>9s} {'> real max':>10s} {'> real p90':>10s} {'s':>4s}")
    totals = Counter()
    for k in args.start_kinds.split(","):
        t0 = time.perf_counter()
        kind = _kind(k)
        real = [P for _, P in H.real_takes(ds, kind)]
        th = H.opening_thresholds(real, kind)
        clips = H.make_kind_clips(kind, args.starts, args.seconds, args.seed, model=args.model)
        P = [H.clip_feature_positions(c) for c in clips]
        flags = [H.opening_flags(p, th) for p in P]
        first, anywhere = H.real_opening_rates(real, th)
        airborne = sum((f["hips_high"] or f["feet_off"]) for f in flags)
        crouched = sum(f["crouched"] for f in flags)
        slow = sum(f["slow"] for f in flags)
        bad = sum(f["implausible"] for f in flags)
        holds_real = H.longest_holds_s(real)
        holds = H.longest_holds_s(P)
        rmax, rp90 = float(holds_real.max()), float(np.percentile(holds_real, 90))
        over_max, over_p90 = int((holds > rmax).sum()), int((holds > rp90).sum())
        totals.update(clips=len(P), implausible=bad, over_max=over_max)
        air_note = "*" if kind in H.JUMPING_KINDS else " "
        slow_th = f"{th.slow_mps:8.2f}" if th.slow_mps is not None else f"{'-':>8s}"
        print(f"{k:13s} {len(real):5d} {th.hips_high_m:6.2f} {th.feet_off_m:6.2f} {th.crouch_m:8.2f} {slow_th} | {len(P):5d} "
              f"{airborne:6d}{air_note} {crouched:8d} {slow:8d} {bad:11d} | {first['implausible']:15.0%} {anywhere['implausible']:13.0%} | "
              f"{rmax:9.1f} / {rp90:6.1f} {holds.max():9.1f} {over_max:10d} {over_p90:10d} {time.perf_counter() - t0:4.0f}", flush=True)
    print("* mid-air openings of jumping kinds are counted but not implausible")
    print(f"all kinds: {totals['implausible']}/{totals['clips']} clips open implausibly for their kind; {totals['over_max']} hold longer "
          "than any real take of their kind")


def ik(args, H) -> None:
    t0 = time.perf_counter()
    clips = []
    errs = []
    worst_clip = (0.0, None)
    for s in range(0, args.ik_clips, 64):      # in batches, so memory stays flat
        batch = H.make_kind_clips(None, min(64, args.ik_clips - s), 4.0, args.seed + s, model=args.model)
        e = [H.ik_frame_errors([c]) for c in batch]
        errs += e
        for c, x in zip(batch, e):
            if x.max() > worst_clip[0]:
                worst_clip = (float(x.max()), c.seed)
        clips.append(len(batch))
    frames = np.concatenate(errs)
    per_clip = np.array([x.max() for x in errs])
    share = float(np.mean(frames <= 0.03))
    print(f"\n(d) IK error per frame (largest feature-joint error), {sum(clips)} default clips of 4 s ({frames.size} frames):")
    print(f"  frames within 3 cm: {share:.3%} (target >= 99.9 %: {'met' if share >= 0.999 else 'NOT met'}); frames over 3 cm: "
          f"{int((frames > 0.03).sum())}, in {int((per_clip > 0.03).sum())} clips")
    print(f"  per frame: median {np.median(frames) * 1000:.1f} mm, p99 {np.percentile(frames, 99) * 1000:.1f} mm, p99.9 "
          f"{np.percentile(frames, 99.9) * 1000:.1f} mm, worst {frames.max() * 1000:.1f} mm (seed {worst_clip[1]}); per clip max: median "
          f"{np.median(per_clip) * 1000:.1f} mm, p95 {np.percentile(per_clip, 95) * 1000:.1f} mm ({time.perf_counter() - t0:.0f} s)")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", type=Path, default=ROOT / "data" / "cmu30.npz", help="prepared dataset: the real takes by tag")
    ap.add_argument("--model", default="default")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--only", default="seams,starts,ik", help="which parts: seams, starts (openings and holds), ik")
    ap.add_argument("--loops", type=int, default=100, help="loops per kind of --loop-kinds")
    ap.add_argument("--loop-seconds", type=float, default=3.0)
    ap.add_argument("--loop-kinds", default="walk,run,any")
    ap.add_argument("--starts", type=int, default=200, help="clips per kind of --start-kinds, for openings and holds")
    ap.add_argument("--seconds", type=float, default=6.0, help="length of the openings-and-holds clips")
    ap.add_argument("--start-kinds", default=START_KINDS)
    ap.add_argument("--ik-clips", type=int, default=2000, help="default clips for the IK errors")
    args = ap.parse_args(argv)
    parts = {p.strip() for p in args.only.split(",")}
    from motiongen.eval import health as H

    print(f"machine: {machine()}; model {args.model}; seeds from {args.seed}")
    t0 = time.perf_counter()
    if "seams" in parts:
        seams(args, H)
    if "starts" in parts:
        if not args.data.is_file():
            print(f"(b), (c) skipped: needs the prepared dataset {args.data}")
        else:
            from motiongen.represent.dataset import Dataset

            starts_and_holds(args, H, Dataset(args.data))
    if "ik" in parts:
        ik(args, H)
    print(f"\n({time.perf_counter() - t0:.0f} s in all)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
