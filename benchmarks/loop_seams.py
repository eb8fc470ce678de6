"""Seamless loops, as players play them: the seam of ``--loop`` clips against the clip's own frame changes.

Exports COUNT loops (glb, genmm; with root travel, and the same seeds ``--in-place``), plays each
file in **three.js** (GLTFLoader + AnimationMixer, LoopRepeat; ``tests/exporters/threejs_sample.mjs``)
at every frame time of two cycles and a bit — times past the end wrap, as a game loop plays them — and
measures, per clip:

* pose jump: mean displacement of the joints relative to the Hips from one frame to the next (m);
* velocity jump: mean joint |second difference| of the world positions (m / frame²), root included;

at the seam (last frame -> first frame of the next cycle) against the clip's ordinary frames: every
frame of the clip (its 95th percentile) and one ordinary frame, the middle one (the same figure as the
seam, so the same share of clips exceeds the clip's 95th percentile if the seam is ordinary). For the
root-travel loops the player puts the root back at its start each cycle; the root travel per cycle
(from the manifest) is added back, as an engine with root motion does. The in-place loops are
measured as played, in world space.

    python benchmarks/loop_seams.py --count 100 --seconds 4
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
SAMPLER = ROOT / "tests" / "exporters" / "threejs_sample.mjs"
FPS = 30.0


def export(out: Path, count: int, seconds: float, seed: int, kind: str | None, in_place: bool) -> None:
    cmd = [sys.executable, "-m", "motiongen.cli", "export", "--format", "glb", "--loop", "--count", str(count), "--seconds", str(seconds),
           "--seed", str(seed), "--out", str(out), "--quiet", "--no-mesh"]
    if kind:
        cmd += ["--kind", kind]
    if in_place:
        cmd.append("--in-place")
    subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True)


def played(path: Path, frames: int) -> np.ndarray:
    """(2T + 3, J, 3) joint world positions three.js shows at t = k / fps."""
    times = [f"{k / FPS:.9f}" for k in range(2 * frames + 3)]
    out = subprocess.run(["node", str(SAMPLER), str(path), *times], cwd=ROOT, check=True, capture_output=True, text=True).stdout
    return np.asarray(json.loads(out)["positions"], dtype=np.float64)


def seam_figures(P: np.ndarray, T: int) -> dict:
    pose = P - P[:, :1]                                                               # joints relative to the Hips
    step = np.linalg.norm(np.diff(pose, axis=0), axis=-1).mean(axis=1)              # step k: frame k -> k+1
    acc = np.linalg.norm(P[2:] - 2 * P[1:-1] + P[:-2], axis=-1).mean(axis=1)        # acc k: around frame k+1
    ordinary_step, ordinary_acc = step[:T - 1], acc[:T - 2]                          # inside the first cycle
    h = T // 2                                                                       # an ordinary frame: the middle
    return {"seam_step": float(step[T - 1]), "step_p95": float(np.percentile(ordinary_step, 95)),
            "seam_acc": float(max(acc[T - 2], acc[T - 1])), "acc_p95": float(np.percentile(ordinary_acc, 95)),
            "mid_step": float(step[h - 1]), "mid_acc": float(max(acc[h - 2], acc[h - 1]))}


def measure(folder: Path, add_travel: bool) -> list[dict]:
    manifest = json.loads((folder / "manifest.json").read_text())
    rows = []
    for rec in manifest["assets"]:
        T = int(rec["frames"])
        P = played(folder / rec["path"], T)
        if add_travel:
            travel = np.asarray(rec["extra"]["loop_root_travel_m"], dtype=np.float64)
            cycle = np.arange(len(P)) // T
            P = P + cycle[:, None, None] * travel[None, None, :]
        rows.append(seam_figures(P, T))
    return rows


def report(name: str, rows: list[dict]) -> None:
    def col(k):
        return np.array([r[k] for r in rows])

    print(f"{name}: {len(rows)} clips")
    for label, seam, mid, p95 in (("pose jump (m/frame)     ", "seam_step", "mid_step", "step_p95"),
                                  ("velocity jump (m/frame²)", "seam_acc", "mid_acc", "acc_p95")):
        print(f"  {label}: 95th percentile over clips: seam {np.percentile(col(seam), 95):.4f} | the middle frame "
              f"{np.percentile(col(mid), 95):.4f} | every frame, per clip (median) {np.median(col(p95)):.4f}; "
              f"within the clip's own 95th percentile: seam {np.mean(col(seam) <= col(p95)):.0%}, middle frame {np.mean(col(mid) <= col(p95)):.0%}")
    print(f"  seam / clip p95, worst clip: pose {np.max(col('seam_step') / col('step_p95')):.2f}, velocity "
          f"{np.max(col('seam_acc') / col('acc_p95')):.2f}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--count", type=int, default=100)
    ap.add_argument("--seconds", type=float, default=4.0)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--kind", default=None, help="a kind of motion (default: any)")
    args = ap.parse_args()
    print(f"machine: {os.cpu_count()} CPUs; three.js {json.loads((ROOT / 'node_modules/three/package.json').read_text())['version']}")
    with tempfile.TemporaryDirectory() as tmp:
        for in_place in (False, True):
            folder = Path(tmp) / ("in_place" if in_place else "travel")
            t0 = time.perf_counter()
            export(folder, args.count, args.seconds, args.seed, args.kind, in_place)
            t1 = time.perf_counter()
            rows = measure(folder, add_travel=not in_place)
            label = "--loop --in-place, as played" if in_place else "--loop, root travel added per cycle"
            report(f"{label} ({args.seconds:g} s, kind {args.kind or 'any'}; export {t1 - t0:.0f} s, playback {time.perf_counter() - t1:.0f} s)", rows)


if __name__ == "__main__":
    main()
