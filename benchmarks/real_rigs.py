"""Retargeting on real characters and real mocap takes (tests/data/rigs): the acceptance figures of issue 22.

1. Generated clips (walk, run, jump, boxing; ``--seeds`` each, 3 s) onto each real character, measured with
   the character's own skinning (``motiongen.retarget.quality.rig_quality``): limb directions against the clip
   without ``--rig`` (median, max), the foot's pitch from each skeleton's own flat foot (median, max; the rig
   foot's pitch is its turn about its own lateral axis from rest, ``solve.foot_pitch``, the source's that of its
   ankle->toe line: the elevation of a rig's ankle->toe line folds where the line passes the vertical, and
   CesiumMan's rests 64 degrees down, so a heel raised more than 26 degrees read as less), the
   skinned mesh's lowest vertex and the share of frames more than 1 cm under the floor, ball-of-foot skating
   against the source's; worst clip per column, and the clips over the issue's bounds named.
2. Wrist turns (the hand relative to its forearm, from the rig's own rest wrist) on the characters, against
   the real takes' wrist turns in the genmm bank.
3. ``convert`` of every BVH convention of the fixtures onto a real character: limb directions against the
   take's own forward kinematics (median, 95th percentile, max).

    python benchmarks/real_rigs.py --seeds 4
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
RIGS = ROOT / "tests" / "data" / "rigs"
#: the characters with a skinned body (and their map files)
CHARACTERS = {"quaternius_superhero.glb": None, "blender_rigify_basic.glb": None, "cesiumman.glb": "cesiumman.map.yaml",
              "blender_tpose_cm.usdc": None}
KINDS = ("walk", "run", "jump", "boxing")
LIMB_PAIRS = [(s + a, s + b) for s in ("Left", "Right") for a, b in (("UpLeg", "Leg"), ("Leg", "Foot"), ("Arm", "ForeArm"),
                                                                     ("ForeArm", "Hand"))]


def turn_deg(q: np.ndarray) -> np.ndarray:
    return np.degrees(2 * np.arccos(np.clip(np.abs(q[..., 3]), 0.0, 1.0)))


def wrist_turns(anim, rig, mapping, side: str) -> np.ndarray:
    """(T,) degrees: the rig's hand relative to its forearm, from the rig's own rest wrist."""
    from motiongen.core import rotations as R
    from motiongen.retarget.solve import RigAnimation

    def unit(W):
        return W / np.cbrt(np.linalg.det(W))[..., None, None]

    W = unit(anim.world()[..., :3, :3])
    W0 = unit(RigAnimation(rig, rig.rest_q[None], rig.rest_t[None], 30.0, ()).world()[0, :, :3, :3])
    fa, hand = mapping.joints[side + "ForeArm"], mapping.joints[side + "Hand"]
    rel = R.multiply(R.inverse(R.from_matrix(W[:, fa])), R.from_matrix(W[:, hand]))
    rel0 = R.multiply(R.inverse(R.from_matrix(W0[fa])), R.from_matrix(W0[hand]))
    return turn_deg(R.multiply(R.inverse(rel0)[None], rel))


def characters(seeds: int) -> None:
    from motiongen.clips import build_request, make_clips, rig_target
    from motiongen.core import rotations as R
    from motiongen.models import load
    from motiongen.retarget.body import rig_body_mesh
    from motiongen.retarget.quality import rig_quality
    from motiongen.retarget.solve import retarget_many
    from motiongen.schemas.job import AssetGroup

    clips = []
    for kind in KINDS:
        clips += [(kind, c) for c in make_clips(build_request(AssetGroup(kind=[kind], seconds=3.0)), list(range(1, seeds + 1)))]
    print(f"1. {len(clips)} clips ({', '.join(KINDS)}; seeds 1-{seeds}; 3 s) on each character, worst clip per column")
    print(f"{'character':28s} {'limb med/max':>13s} {'pitch med/max':>14s} {'mesh lowest':>12s} {'<-1cm':>6s} "
          f"{'ball rig/src':>13s}  over the issue's bounds")
    wrists = {}
    for name, map_file in CHARACTERS.items():
        target = rig_target(RIGS / name, None if map_file is None else RIGS / map_file)
        body = rig_body_mesh(target.rig)
        anims = retarget_many([(c.motion, c.contacts) for _, c in clips], target.rig, target.mapping)
        rows, over = [], []
        for (kind, clip), anim in zip(clips, anims):
            q = rig_quality(clip.motion, anim, target.mapping, clip.contacts, body)
            rows.append(q)
            bad = []
            if q["angle_median_deg"] > 2 or q["angle_max_deg"] > 10:
                bad.append(f"limb {q['angle_max_deg']:.1f}")
            if q.get("foot_pitch_median_deg", 0) > 5 or q.get("foot_pitch_max_deg", 0) > 20:
                bad.append(f"pitch {q['foot_pitch_max_deg']:.1f}")
            if q["mesh_below_1cm_share"] > 0.02 or q["mesh_lowest_m"] < -0.02:
                bad.append(f"mesh {q['mesh_lowest_m'] * 100:.1f} cm")
            if q.get("ball_skating_rig_mps", 0) > 1.1 * q.get("ball_skating_source_mps", 0) + 0.01:
                bad.append(f"ball {q['ball_skating_rig_mps']:.3f}/{q['ball_skating_source_mps']:.3f}")
            if bad:
                over.append(f"{kind}#{clip.seed}: {', '.join(bad)}")
        worst = lambda k: max(r.get(k, 0.0) for r in rows)   # noqa: E731
        ball = max(rows, key=lambda r: r.get("ball_skating_rig_mps", 0) - 1.1 * r.get("ball_skating_source_mps", 0))
        print(f"{name:28s} {worst('angle_median_deg'):5.1f} / {worst('angle_max_deg'):4.1f}  "
              f"{worst('foot_pitch_median_deg'):5.1f} / {worst('foot_pitch_max_deg'):4.1f}  "
              f"{min(r['mesh_lowest_m'] for r in rows) * 100:8.1f} cm {worst('mesh_below_1cm_share') * 100:5.1f}% "
              f"{ball.get('ball_skating_rig_mps', 0):.3f}/{ball.get('ball_skating_source_mps', 0):.3f}  "
              f"{len(over)} of {len(rows)}{': ' + '; '.join(over) if over else ''}")
        wrists[name] = {kind: np.concatenate([wrist_turns(a, target.rig, target.mapping, s) for (k, _), a in zip(clips, anims)
                                              if k == kind for s in ("Left", "Right")]) for kind in KINDS}
    print("\n2. wrist turn (hand relative to forearm, from the rig's rest wrist), degrees: median / 95th pct / max")
    gen = load("genmm")
    six = gen.net.features.numpy()[:, gen.layout.slice("hand_turns")].astype(np.float64).reshape(-1, 2, 6)
    real = turn_deg(R.from_6d(six))
    print(f"{'real takes (the genmm bank)':28s} all kinds {np.median(real):5.1f} / {np.percentile(real, 95):5.1f} / {real.max():5.1f}")
    for name, per_kind in wrists.items():
        print(f"{name:28s} " + "  ".join(f"{k} {np.median(v):4.1f}/{np.percentile(v, 95):4.1f}/{v.max():4.1f}"
                                         for k, v in per_kind.items()))


def conversions() -> None:
    from motiongen.clips import rig_target
    from motiongen.clips.takes import source_motion, take_positions
    from motiongen.retarget.solve import retarget

    target = rig_target(RIGS / "quaternius_superhero.glb")
    print("\n3. convert TAKE.bvh --rig quaternius_superhero.glb: limb directions vs the take's own FK, degrees")
    print(f"{'take':36s} {'frames':>6s} {'median':>7s} {'p95':>6s} {'max':>6s}  worst bone")
    for path in sorted(RIGS.glob("*.bvh")):
        motion, _ = source_motion(path)
        _, take_map, P, _ = take_positions(path)
        Q = retarget(motion, target.rig, target.mapping).positions()
        per = {}
        for a, b in LIMB_PAIRS:
            s = P[:, take_map.joints[b]] - P[:, take_map.joints[a]]
            r = Q[:, target.mapping.joints[b]] - Q[:, target.mapping.joints[a]]
            cos = np.sum(s * r, -1) / np.linalg.norm(s, axis=-1) / np.linalg.norm(r, axis=-1)
            per[f"{a}->{b}"] = np.degrees(np.arccos(np.clip(cos, -1, 1)))
        a = np.concatenate(list(per.values()))
        worst = max(per, key=lambda k: per[k].max())
        print(f"{path.stem:36s} {len(P):6d} {np.median(a):7.1f} {np.percentile(a, 95):6.1f} {a.max():6.1f}  {worst}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=4, help="clips per kind")
    args = ap.parse_args()
    characters(args.seeds)
    conversions()


if __name__ == "__main__":
    main()
