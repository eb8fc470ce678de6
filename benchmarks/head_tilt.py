"""How far from upright generated clips hold the head, against IK of a real take and the take itself.

The 19 generated positions end at the head joint, so the head's own turn is inferred (IK aims Neck1 at the head and
the head keeps its parent's turn). Prints the median tilt (degrees between the head's up axis and +Y) of a real CMU
walk (tests/data, as captured and through IK of its positions) and, per generated 4-s clip, of walks, runs and
default clips (seeds 1-12).

    python benchmarks/head_tilt.py
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def head_tilt_deg(motion, joint: str = "Head") -> float:
    """Median over frames of the angle (degrees) between the joint's turned +Y and the world's +Y."""
    from motiongen.core import rotations as R
    from motiongen.core.kinematics import forward

    G, _ = forward(motion.skeleton.parents, motion.rotations, motion.local_translations())
    up = R.apply(G[:, motion.skeleton.names.index(joint)], np.array([0.0, 1.0, 0.0]))
    return float(np.median(np.degrees(np.arccos(np.clip(up[:, 1], -1.0, 1.0)))))


def main() -> None:
    import motiongen.mocap as mocap
    from motiongen.clips import build_request, make_clips
    from motiongen.clips.engine import export_skeleton
    from motiongen.core.kinematics import positions
    from motiongen.ik.solver import solve
    from motiongen.mocap.canonical import FEATURE_JOINTS
    from motiongen.schemas.job import AssetGroup

    take = mocap.load(ROOT / "tests" / "data" / "cmu" / "bvh" / "02" / "02_03.bvh")
    X = positions(take)
    P = X[:, [take.skeleton.names.index(n) for n in FEATURE_JOINTS]]
    solved = solve(P, export_skeleton(), take.fps).motion
    print(f"real walk 02_03: head {head_tilt_deg(take):.1f} deg as captured, {head_tilt_deg(solved):.1f} deg through IK "
          "of its positions")
    for kind in ("walk", "run", None):
        group = AssetGroup(kind=[kind], seconds=4.0) if kind else AssetGroup(seconds=4.0)
        tilts = [head_tilt_deg(c.motion) for c in make_clips(build_request(group), list(range(1, 13)))]
        print(f"{kind or 'default':8s} 12 clips: per-clip median {np.min(tilts):.1f}-{np.max(tilts):.1f} deg, "
              f"median of clips {np.median(tilts):.1f} deg")


if __name__ == "__main__":
    main()
