"""ASF/AMC versus BVH for the trials present in both formats in the shared CMU data.

Prints, over all such trials (BVH T-pose frame dropped):
* the largest local-rotation difference (the BVH prints 4 decimals of degrees);
* the largest per-joint world-position difference, for the joints below the thorax (exact: same
  offsets) and above it (the BVH conversion zeroes the thorax/clavicle offsets, so these differ by
  up to the thorax length), and after applying the BVH rotations to the ASF skeleton (rotations only);
* the same for the feature joints after `repair_cmu_bvh_offsets`.
Also: the share of joint-position variance above 15 Hz (the Nyquist limit of 30 fps) in the 120 fps
AMC trials, the reason resampling has no low-pass step.

Run: .venv/bin/python benchmarks/readers_crosscheck.py
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks._common import machine, require_shared  # noqa: E402
from motiongen.core import Motion, positions, rotations as R  # noqa: E402
from motiongen.mocap.canonical import ASF_TO_BVH, FEATURE_JOINTS, feature_positions, repair_cmu_bvh_offsets  # noqa: E402
from motiongen.mocap.sources import Source, find_trials, load_trial, read_index  # noqa: E402

BELOW_THORAX = {"root", "lhipjoint", "lfemur", "ltibia", "lfoot", "ltoes", "rhipjoint", "rfemur", "rtibia", "rfoot",
                "rtoes", "lowerback", "upperback", "thorax"}


def main():
    zip_path = require_shared()
    src = Source(zip_path)
    trials = find_trials(src, read_index(zip_path.parent / "subset.tsv"))
    both = [t for t in trials if t.amc and t.bvh]
    print(f"machine: {machine()}")
    print(f"trials: {len(trials)} ({sum(1 for t in trials if t.amc)} with AMC, {sum(1 for t in trials if t.bvh)} with BVH, {len(both)} in both)")
    worst = {"rot_deg": 0.0, "pos_below": 0.0, "pos_above": 0.0, "pos_rot_only": 0.0, "feat_raw": 0.0, "feat_repaired": 0.0}
    frame_mismatch = []
    cache = {}
    for t in both:
        a = load_trial(src, t, prefer="amc", asf_cache=cache)
        b = load_trial(src, t, prefer="bvh", repair_bvh=False)
        if a.num_frames != b.num_frames:
            frame_mismatch.append((t.trial_id, a.num_frames, b.num_frames))
            n = min(a.num_frames, b.num_frames)
            a, b = a.slice(0, n), b.slice(0, n)
        perm = [b.skeleton.index(ASF_TO_BVH[n]) for n in a.skeleton.names]
        worst["rot_deg"] = max(worst["rot_deg"], float(np.rad2deg(R.angle_between(a.rotations, b.rotations[:, perm]).max())))
        pa, pb = positions(a), positions(b)[:, perm]
        diff = np.abs(pa - pb).max(axis=(0, 2))
        below = [i for i, n in enumerate(a.skeleton.names) if n in BELOW_THORAX]
        above = [i for i, n in enumerate(a.skeleton.names) if n not in BELOW_THORAX]
        worst["pos_below"] = max(worst["pos_below"], float(diff[below].max()))
        worst["pos_above"] = max(worst["pos_above"], float(diff[above].max()))
        rot_only = Motion(a.skeleton, a.fps, b.rotations[:, perm], b.root_positions)
        worst["pos_rot_only"] = max(worst["pos_rot_only"], float(np.abs(positions(rot_only) - pa).max()))
        fa = feature_positions(a)
        worst["feat_raw"] = max(worst["feat_raw"], float(np.abs(feature_positions(b) - fa).max()))
        worst["feat_repaired"] = max(worst["feat_repaired"], float(np.abs(feature_positions(repair_cmu_bvh_offsets(b)) - fa).max()))
    print(f"frame counts equal after the T-pose drop: {len(both) - len(frame_mismatch)}/{len(both)} {frame_mismatch or ''}")
    print(f"max local rotation difference: {worst['rot_deg']:.4f} deg")
    print(f"max position difference, joints up to the thorax: {worst['pos_below']:.2e} m")
    print(f"max position difference, joints above the thorax (BVH zeroes thorax/clavicle offsets): {worst['pos_above']:.4f} m")
    print(f"max position difference with BVH rotations on the ASF skeleton: {worst['pos_rot_only']:.2e} m")
    print(f"max feature-joint difference: raw BVH {worst['feat_raw']:.4f} m, thorax-repaired BVH {worst['feat_repaired']:.4f} m")
    # Spectrum: share of variance above 15 Hz in the 120 fps AMC feature positions (root-relative).
    total, high = 0.0, 0.0
    for t in trials:
        if not t.amc:
            continue
        m = load_trial(src, t, asf_cache=cache)
        if m.fps != 120 or m.num_frames < 240:
            continue
        p = feature_positions(m)
        p = p - p[:, :1]  # root-relative: the global drift is not what aliasing would hurt
        p = p - p.mean(axis=0)
        spec = np.abs(np.fft.rfft(p, axis=0)) ** 2
        freqs = np.fft.rfftfreq(p.shape[0], 1 / 120)
        total += spec[1:].sum()
        high += spec[freqs > 15].sum()
    print(f"share of root-relative joint-position variance above 15 Hz (120 fps AMC trials): {high / total:.2e}")


if __name__ == "__main__":
    main()
