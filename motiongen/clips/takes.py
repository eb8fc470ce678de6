"""Any humanoid mocap take as a source: a BVH of any naming convention the mapper knows, or an animated
skinned glTF/USD character, -> the same motion on the 23-joint export skeleton, ready for :func:`retarget`.

The take is read as a rig (:func:`motiongen.retarget.load_rig`) and mapped as one (:func:`map_joints`: names
and hierarchy, its up axis and reference pose settled), so every convention a target rig may have, a source
may have too. Its 19 feature joints are read off its own forward kinematics — the mapped joints, the spine's
points at the export skeleton's fractions of the hips-to-neck arc, a toe in front of the foot when the take has
none — put on the floor at the export skeleton's planted ankle height, scaled to the export skeleton's leg
length, and solved by IK (:func:`motiongen.ik.solve`): the bones take the take's directions.

    motion = source_motion("take.bvh")                      # Motion on the export skeleton
    anim = retarget(motion, rig, map_joints(rig))           # onto a character
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from motiongen.core.motion import Motion
from motiongen.errors import MotionFormatError


def take_positions(path: str | Path):
    """(rig, mapping, positions (T, J, 3) m world +Y up, fps) of a mocap take read as a rig."""
    from motiongen.retarget import load_rig, map_joints
    from motiongen.retarget.solve import RigAnimation

    path = Path(path)
    rig = load_rig(path)
    mapping = map_joints(rig)
    if rig.format == "bvh":
        take = rig.doc
        rotations = np.array(take.rotations, dtype=np.float64)
        translations = np.broadcast_to(rig.rest_t, rotations.shape[:2] + (3,)).copy()
        if take.joint_translations is not None:
            translations = np.array(take.joint_translations, dtype=np.float64)
        root = int(np.nonzero(rig.parents < 0)[0][0])
        translations[:, root] = take.root_positions
        P = RigAnimation(rig, rotations, translations, take.fps, (root,)).positions()
        return rig, mapping, P, float(take.fps)
    from motiongen.exporters.readback import read_asset

    try:
        rb = read_asset(path)
    except (ValueError, KeyError, IndexError) as e:
        raise MotionFormatError(f"cannot read the animation of the take: {e}", path) from None
    index = {n: i for i, n in enumerate(rb.names)}
    if not all(n in index for n in rig.names):
        raise MotionFormatError("the take's animated joints are not its rig's joints", path)
    P = rb.positions[:, [index[n] for n in rig.names]]
    if len(P) < 2:
        raise MotionFormatError("the take has no animation (a rig needs two or more keys to be a source)", path)
    return rig, mapping, P, float(rb.fps)


def feature_positions_of(rig, mapping, P: np.ndarray) -> np.ndarray:
    """(T, 19, 3) the take's feature-joint positions (FEATURE_JOINTS order) from its mapped joints."""
    from motiongen.mocap.canonical import FEATURE_JOINTS, default_export_skeleton
    from motiongen.retarget.mapping import spine_joints
    from motiongen.retarget.solve import _polyline_points

    jm = mapping.joints
    out = np.zeros((len(P), len(FEATURE_JOINTS), 3))
    direct = {n: jm[n] for n in ("Hips", "Head") + tuple(s + p for s in ("Left", "Right")
                                                         for p in ("UpLeg", "Leg", "Foot", "Arm", "ForeArm", "Hand"))}
    for n, j in direct.items():
        out[:, FEATURE_JOINTS.index(n)] = P[:, j]
    # toes: the take's, or a point ahead of the ankle on the floor, along the foot's heading from the knee
    for side in ("Left", "Right"):
        k = FEATURE_JOINTS.index(side + "ToeBase")
        if side + "ToeBase" in jm:
            out[:, k] = P[:, jm[side + "ToeBase"]]
        else:
            ankle, knee = P[:, jm[side + "Foot"]], P[:, jm[side + "Leg"]]
            ahead = np.cross(P[:, jm["LeftUpLeg"]] - P[:, jm["RightUpLeg"]], np.array([0.0, 1.0, 0.0]))
            ahead = -ahead / np.maximum(np.linalg.norm(ahead, axis=-1, keepdims=True), 1e-9)
            foot = 0.3 * float(np.median(np.linalg.norm(knee - ankle, axis=-1)))
            out[:, k] = ankle + foot * ahead - np.array([0.0, 0.035, 0.0])
    # the spine: the export skeleton's Spine, Spine1 and Neck1 at their fractions of the hips..head arc
    ex = default_export_skeleton()
    from motiongen.core.kinematics import forward_skeleton
    from motiongen.core import rotations as R

    _, Pe = forward_skeleton(ex, R.identity((ex.num_joints,)), np.zeros(3))
    ei = {n: i for i, n in enumerate(ex.names)}
    arc = [ei[n] for n in ("Hips", "Spine", "Spine1", "Neck1", "Head")]
    seg = np.linalg.norm(np.diff(Pe[arc], axis=0), axis=-1)
    fractions = np.concatenate([[0.0], np.cumsum(seg)]) / seg.sum()
    path = [jm["Hips"], *spine_joints(jm), *([jm["Neck"]] if "Neck" in jm else []), jm["Head"]]
    rest = rig.rest_positions()[path]
    cum = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(rest, axis=0), axis=-1))])
    cum = cum / max(cum[-1], 1e-9)
    pts = _polyline_points(P[:, path], fractions, cum)
    for n, i in (("Spine", 1), ("Spine1", 2), ("Neck1", 3)):
        out[:, FEATURE_JOINTS.index(n)] = pts[:, i]
    return out


#: (feature parent, feature child) bones of the export skeleton; the export joints between them are scaled together
FEATURE_BONES = (("Hips", "LeftUpLeg"), ("LeftUpLeg", "LeftLeg"), ("LeftLeg", "LeftFoot"), ("LeftFoot", "LeftToeBase"),
                 ("Hips", "RightUpLeg"), ("RightUpLeg", "RightLeg"), ("RightLeg", "RightFoot"), ("RightFoot", "RightToeBase"),
                 ("Hips", "Spine"), ("Spine", "Spine1"), ("Spine1", "Neck1"), ("Neck1", "Head"),
                 ("Spine1", "LeftArm"), ("LeftArm", "LeftForeArm"), ("LeftForeArm", "LeftHand"),
                 ("Spine1", "RightArm"), ("RightArm", "RightForeArm"), ("RightForeArm", "RightHand"))


def take_skeleton(F: np.ndarray):
    """The export skeleton with the take's proportions: each bone between two feature joints (through the
    in-between joints: the lower back, the neck's base, the clavicles) scaled to the take's median length of
    it, directions as the mean skeleton's. IK on it meets the take's joints with their own directions."""
    from motiongen.core import rotations as R
    from motiongen.core.kinematics import forward_skeleton
    from motiongen.mocap.canonical import FEATURE_JOINTS, default_export_skeleton

    base = default_export_skeleton()
    si = {n: i for i, n in enumerate(base.names)}
    fi = {n: i for i, n in enumerate(FEATURE_JOINTS)}
    _, Pe = forward_skeleton(base, R.identity((base.num_joints,)), np.zeros(3))
    offsets = np.array(base.offsets, dtype=np.float64)
    # the hip joints where the take has them in its pelvis: CMU's sit below and in front of its pelvis joint, a
    # Mixamo or Biovision rig's beside it; with CMU's directions IK could not put the thighs where the take's are
    # (they came out 22-28 degrees off). (The shoulders stay scaled: the clavicles and the neck start at one thorax
    # point, which turning a clavicle alone would break.)
    placed = {}
    for root, up, side_joints in (("Hips", "Spine", ("LeftUpLeg", "RightUpLeg")),):
        frames_take = _body_frames(F[:, fi[root]], F[:, fi[side_joints[0]]], F[:, fi[side_joints[1]]], F[:, fi[up]])
        frame_rest = _body_frames(Pe[si[root]], Pe[si[side_joints[0]]], Pe[si[side_joints[1]]], Pe[si[up]])
        for b in side_joints:
            local = np.median(np.einsum("tji,tj->ti", frames_take, F[:, fi[b]] - F[:, fi[root]]), axis=0)
            placed[(root, b)] = frame_rest @ local
    for a, b in FEATURE_BONES:
        chain = []
        j = si[b]
        while j != si[a] and j > 0:             # the export joints from b up to (not including) a
            chain.append(j)
            j = int(base.parents[j])
        ours_vec = Pe[si[b]] - Pe[si[a]]
        ours = float(np.linalg.norm(ours_vec))
        want = placed.get((a, b))
        take = float(np.median(np.linalg.norm(F[:, fi[b]] - F[:, fi[a]], axis=-1))) if want is None else float(np.linalg.norm(want))
        if ours < 1e-6 or take < 1e-6:
            continue
        turn = R.identity() if want is None else R.between_vectors(ours_vec, want)
        for j in chain:                         # the chain turned and scaled as one: its sum is the take's bone
            offsets[j] = R.apply(turn, offsets[j]) * (take / ours)
    return base.with_offsets(offsets)


def _body_frames(root, left, right, up) -> np.ndarray:
    """(..., 3, 3) orthonormal frames (columns: left, up, forward) of a pelvis or chest from its joints."""
    x = left - right
    x = x / np.maximum(np.linalg.norm(x, axis=-1, keepdims=True), 1e-12)
    y = up - root
    y = y - np.sum(y * x, -1, keepdims=True) * x
    y = y / np.maximum(np.linalg.norm(y, axis=-1, keepdims=True), 1e-12)
    return np.stack([x, y, np.cross(x, y)], axis=-1)


def source_motion(path: str | Path, *, clean_feet: bool = True) -> tuple[Motion, dict]:
    """(Motion on the export skeleton at the take's fps, facts: the take's mapping, scale and IK residuals)."""
    from motiongen.ik import IKConfig, solve
    from motiongen.mocap.canonical import FEATURE_JOINTS, default_export_skeleton

    rig, mapping, P, fps = take_positions(path)
    F = feature_positions_of(rig, mapping, P)
    if not np.all(np.isfinite(F)):
        raise MotionFormatError("the take's joint positions are not finite", path)
    skeleton = default_export_skeleton()
    fi = {n: i for i, n in enumerate(FEATURE_JOINTS)}
    si = {n: i for i, n in enumerate(skeleton.names)}
    from motiongen.core.kinematics import forward_skeleton
    from motiongen.core import rotations as R

    _, Pe = forward_skeleton(skeleton, R.identity((skeleton.num_joints,)), np.zeros(3))

    def leg(X, a, b, c):
        return np.linalg.norm(X[..., b, :] - X[..., a, :], axis=-1) + np.linalg.norm(X[..., c, :] - X[..., b, :], axis=-1)

    take_leg = float(np.median([leg(F, fi[s + "UpLeg"], fi[s + "Leg"], fi[s + "Foot"]) for s in ("Left", "Right")]))
    ours = float(np.mean([leg(Pe, si[s + "UpLeg"], si[s + "Leg"], si[s + "Foot"]) for s in ("Left", "Right")]))
    if take_leg < 1e-4:
        raise MotionFormatError("the take's legs have no length", path)
    k = ours / take_leg
    F = F * k
    # on the floor: the lower ankle of each frame, at its 5th percentile, at the planted ankle height
    ankles = F[:, [fi["LeftFoot"], fi["RightFoot"]], 1].min(axis=1)
    F[..., 1] += IKConfig().planted_height_m[0] - float(np.percentile(ankles, 5))
    skeleton = take_skeleton(F)   # the take's proportions: the bones keep the take's directions
    # the pelvis fitted to both hips and the spine: a take's hip joints may lie on one line through its pelvis joint
    # (Mixamo, Biovision), where the two hip vectors alone do not fix its turn
    result = solve(F, skeleton, fps, IKConfig(clean_feet=clean_feet, hips_spine_weight=1.0))
    motion = result.motion.replace(name=Path(path).stem)
    facts = {"source_mapping": mapping.names(rig), "source_scale": k, "source_joints": rig.num_joints,
             "ik_max_m": float(result.position_error_m.max())}
    if rig.extra.get("reference_pose"):
        facts["source_reference_pose"] = rig.extra["reference_pose"]
    return motion, facts
