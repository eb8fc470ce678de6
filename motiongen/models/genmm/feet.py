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


#: the rigid chains of the feature joints (names; each bone's length is the skeleton's): the spine from the hips up
#: to the thorax's base, legs from the hips (through the hip joint) down, arms from the shoulder joint out, the head from the upper neck
#: (the thorax between them is placed by :func:`_rigid_thorax`)
LIMB_CHAINS = (("Hips", "Spine", "Spine1"),
               ("Hips", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase"),
               ("Hips", "RightUpLeg", "RightLeg", "RightFoot", "RightToeBase"),
               ("LeftArm", "LeftForeArm", "LeftHand"), ("RightArm", "RightForeArm", "RightHand"), ("Neck1", "Head"))
#: the feature joints around the thorax point (where the neck and both clavicles start: the export skeleton's Neck,
#: LeftShoulder and RightShoulder joints, which the 19 positions do not include), with the joint whose rest position
#: each is measured from
THORAX_POINTS = (("Spine1", "Neck"), ("Neck1", "Neck"), ("LeftArm", "LeftShoulder"), ("RightArm", "RightShoulder"))


def _chain(P: np.ndarray, source: np.ndarray, chain, idx, rest) -> None:
    """In place: each bone of ``chain`` at its rest length along its direction in ``source``, outward."""
    for a, b in zip(chain[:-1], chain[1:]):
        ia, ib = idx[a], idx[b]
        length = float(np.linalg.norm(rest[ib] - rest[ia]))
        d = source[..., ib, :] - source[..., ia, :]
        n = np.linalg.norm(d, axis=-1, keepdims=True)
        P[..., ib, :] = P[..., ia, :] + np.where(n > 1e-9, d / np.maximum(n, 1e-12), 0.0) * length


def _rigid_thorax(P: np.ndarray, idx, rest, names, iterations: int = 10) -> None:
    """In place: the thorax point T where Spine1, Neck1 and both arm joints are nearest their rest distances from
    it (Gauss-Newton, a few steps from its rest offset above Spine1), then Neck1 and the arm joints moved onto
    their spheres about T (Spine1 stays). Blending averages these four points independently; IK's thorax solve
    then could not meet them and missed Neck1 and the shoulders by up to 0.23 m."""
    sk = {n: i for i, n in enumerate(names)}
    pts = [idx[a] for a, _ in THORAX_POINTS]
    radii = np.array([np.linalg.norm(rest[sk["Neck"]] - rest[sk[a]]) if a == "Spine1"
                      else np.linalg.norm(rest[sk[a]] - rest[sk[b]]) for a, b in THORAX_POINTS])
    X = P[..., pts, :]                                              # (..., 4, 3)
    up = P[..., idx["Neck1"], :] - P[..., idx["Spine1"], :]
    T = P[..., idx["Spine1"], :] + radii[0] * up / np.maximum(np.linalg.norm(up, axis=-1, keepdims=True), 1e-12)
    for _ in range(iterations):
        d = T[..., None, :] - X
        dist = np.maximum(np.linalg.norm(d, axis=-1), 1e-9)         # (..., 4)
        J = d / dist[..., None]                                     # (..., 4, 3)
        r = dist - radii
        H = np.einsum("...ki,...kj->...ij", J, J) + 1e-3 * np.eye(3)   # damped: four nearly coplanar spheres
        g = np.einsum("...ki,...k->...i", J, r)
        step = np.linalg.solve(H, g[..., None])[..., 0]
        n = np.linalg.norm(step, axis=-1, keepdims=True)
        T = T - step * np.minimum(1.0, 0.05 / np.maximum(n, 1e-12))   # at most 5 cm a step
    for (a, _), radius in zip(THORAX_POINTS[1:], radii[1:]):
        d = P[..., idx[a], :] - T
        n = np.linalg.norm(d, axis=-1, keepdims=True)
        P[..., idx[a], :] = T + np.where(n > 1e-9, d / np.maximum(n, 1e-12), 0.0) * radius


def rigid_limbs(positions: np.ndarray, skeleton) -> np.ndarray:
    """Feature positions (N, T, 19, 3) on the skeleton's rigid bones, along their blended directions.

    Blending overlapping patches averages joint *positions*: where the patches bend a limb differently, the
    averaged elbow or knee comes in towards the body and the limb shortens for some frames, and the chest's points
    (Spine1, the upper neck, both shoulders) drift apart (IK then missed its targets by up to 0.23 m). The spine
    keeps the hips and its blended directions; the thorax point is fitted and the neck and shoulders put at their
    distances from it (:func:`_rigid_thorax`); each leg (from the hips), arm and the head keeps its root joint
    and blended directions; only lengths change, outward along each chain."""
    src = np.array(positions, dtype=np.float64, copy=True)
    idx = {n: i for i, n in enumerate(skeleton.names)}
    from motiongen.core import rotations as R
    from motiongen.core.kinematics import forward_skeleton
    from motiongen.mocap.canonical import default_export_skeleton

    rest = skeleton.rest_positions()
    P = src.copy()
    spine = LIMB_CHAINS[0]
    if all(n in idx for n in spine):
        _chain(P, src, spine, idx, rest)
        shift = P[..., idx["Spine1"], :] - src[..., idx["Spine1"], :]
        for n in ("Neck1", "Head", "LeftArm", "RightArm", "LeftForeArm", "RightForeArm", "LeftHand", "RightHand"):
            if n in idx:   # the upper body rides on the thorax's base
                P[..., idx[n], :] += shift
        export = default_export_skeleton()
        _, export_rest = forward_skeleton(export, R.identity((export.num_joints,)), np.zeros(3))
        if all(a in idx for a, _ in THORAX_POINTS):
            _rigid_thorax(P, idx, export_rest, list(export.names))
    moved = P.copy()
    for chain in LIMB_CHAINS[1:]:
        if all(n in idx for n in chain):
            _chain(P, moved, chain, idx, rest)
    return P
