"""Root motion from planted feet: the last step of decoding a genmm clip.

Blending patches averages the root velocity and the legs separately, so a foot that every source
had planted can still slide a little where the sources' speeds differ. Where the clip's contact
channels say a foot joint is planted (in two consecutive frames), the root's horizontal step is
taken instead from that foot: the step that keeps it where it is (the mean over the planted foot
joints); elsewhere the blended step stays. The switch is smoothed over ±``smooth`` frames so the
root velocity does not jump at contact changes, and the steps over ±``step_smooth`` frames so the
frame-to-frame noise of the blended feet does not reach the root (measured: skating 0.0155 ->
0.0086 of low foot frames, jitter 1.04 -> 1.07 of real, ``benchmarks/genmm_sweep.py``). Heights and
the heading are not touched.
"""

from __future__ import annotations

import numpy as np

from motiongen.models.genmm.bank import FOOT_FEATURE_INDEX


def _box(x: np.ndarray, r: int) -> np.ndarray:
    """Centred moving average over 2r+1 frames along axis 1, edges repeated."""
    if r <= 0 or x.shape[1] < 2:
        return x
    pad = np.concatenate([np.repeat(x[:, :1], r, axis=1), x, np.repeat(x[:, -1:], r, axis=1)], axis=1)
    c = np.cumsum(pad, axis=1)
    c = np.concatenate([np.zeros_like(c[:, :1]), c], axis=1)
    return (c[:, 2 * r + 1:] - c[:, :-2 * r - 1]) / (2 * r + 1)


def lock_root_to_contacts(positions: np.ndarray, contacts: np.ndarray, smooth: int = 2, step_smooth: int = 1) -> np.ndarray:
    """Feature positions (N, T, 19, 3) and contacts (N, T, 4) (FOOT_JOINTS order) -> positions with the
    root path re-integrated from the planted feet (see module doc). The first frame stays in place."""
    P = np.array(positions, dtype=np.float64, copy=True)
    N, T = P.shape[:2]
    if T < 2:
        return P
    root = P[:, :, 0][..., [0, 2]]                                    # (N, T, 2) hips over the floor
    step = np.diff(root, axis=1)                                      # blended root steps (N, T-1, 2)
    rel = P[:, :, FOOT_FEATURE_INDEX][..., [0, 2]] - root[:, :, None]  # feet relative to the root (N, T, 4, 2)
    keep_foot = rel[:, :-1] - rel[:, 1:]                              # root step that keeps each foot fixed
    planted = (contacts[:, :-1] & contacts[:, 1:]).astype(np.float64)  # (N, T-1, 4)
    count = planted.sum(axis=-1)
    foot_step = (keep_foot * planted[..., None]).sum(axis=2) / np.maximum(count, 1.0)[..., None]
    weight = _box(np.minimum(count, 1.0), smooth)
    new_step = _box(weight[..., None] * foot_step + (1.0 - weight[..., None]) * step, step_smooth)
    new_root = np.concatenate([root[:, :1], root[:, :1] + np.cumsum(new_step, axis=1)], axis=1)
    P[..., [0, 2]] += (new_root - root)[:, :, None, :]
    return P


#: the rigid limb chains of the feature joints (names; each bone's length is the skeleton's): legs from the hip
#: joint down, arms from the shoulder joint out, the head from the upper neck
LIMB_CHAINS = (("LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase"), ("RightUpLeg", "RightLeg", "RightFoot", "RightToeBase"),
               ("LeftArm", "LeftForeArm", "LeftHand"), ("RightArm", "RightForeArm", "RightHand"), ("Neck1", "Head"))


def rigid_limbs(positions: np.ndarray, skeleton) -> np.ndarray:
    """Feature positions (N, T, 19, 3) with every limb bone at its rest length along its blended direction.

    Blending overlapping patches averages joint *positions*: where the patches bend a limb differently, the
    averaged elbow or knee comes in towards the body and the limb shortens for some frames (IK then misses its
    targets by up to 0.2 m and bends the limb to meet them). Each chain keeps its root joint (hip, shoulder,
    upper neck) and its blended bone directions; only the lengths are restored, outward along the chain."""
    P = np.array(positions, dtype=np.float64, copy=True)
    idx = {n: i for i, n in enumerate(skeleton.names)}
    rest = skeleton.rest_positions()
    for chain in LIMB_CHAINS:
        if not all(n in idx for n in chain):
            continue
        for a, b in zip(chain[:-1], chain[1:]):
            ia, ib = idx[a], idx[b]
            length = float(np.linalg.norm(rest[ib] - rest[ia]))
            d = positions[..., ib, :] - positions[..., ia, :]          # the blended direction (of the inputs)
            n = np.linalg.norm(d, axis=-1, keepdims=True)
            P[..., ib, :] = P[..., ia, :] + np.where(n > 1e-9, d / np.maximum(n, 1e-12), 0.0) * length
    return P
