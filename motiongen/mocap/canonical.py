"""The canonical skeletons of docs/architecture.md §4: 19 feature joints and the 23-joint export skeleton.

* CMU's 31 joints are named by ASF bone (``lfemur``) in ASF/AMC files and by the BVH conversion's
  names (``LeftUpLeg``) in BVH files; :data:`ASF_TO_BVH` maps one onto the other. A joint is the
  proximal end of its ASF bone in both.
* :data:`FEATURE_JOINTS` — the 19 joints whose positions make the 58-D frame.
* :data:`EXPORT_JOINTS` — those 19 plus LowerBack, Neck, LeftShoulder and RightShoulder, the joints
  whose motion the 19 positions imply. With them every bone is rigid, so IK can meet real targets.
"""

from __future__ import annotations

import json
from importlib import resources

import numpy as np

from motiongen.core import rotations as R

from motiongen.core.kinematics import positions as fk_positions
from motiongen.core.motion import Motion
from motiongen.core.skeleton import Skeleton
from motiongen.errors import ValidationError

ASF_TO_BVH: dict[str, str] = {
    "root": "Hips", "lhipjoint": "LHipJoint", "lfemur": "LeftUpLeg", "ltibia": "LeftLeg", "lfoot": "LeftFoot",
    "ltoes": "LeftToeBase", "rhipjoint": "RHipJoint", "rfemur": "RightUpLeg", "rtibia": "RightLeg",
    "rfoot": "RightFoot", "rtoes": "RightToeBase", "lowerback": "LowerBack", "upperback": "Spine",
    "thorax": "Spine1", "lowerneck": "Neck", "upperneck": "Neck1", "head": "Head", "lclavicle": "LeftShoulder",
    "lhumerus": "LeftArm", "lradius": "LeftForeArm", "lwrist": "LeftHand", "lhand": "LeftFingerBase",
    "lfingers": "LeftHandIndex1", "lthumb": "LThumb", "rclavicle": "RightShoulder", "rhumerus": "RightArm",
    "rradius": "RightForeArm", "rwrist": "RightHand", "rhand": "RightFingerBase", "rfingers": "RightHandIndex1",
    "rthumb": "RThumb",
}
BVH_TO_ASF = {v: k for k, v in ASF_TO_BVH.items()}

FEATURE_JOINTS: tuple[str, ...] = (
    "Hips",
    "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase",
    "RightUpLeg", "RightLeg", "RightFoot", "RightToeBase",
    "Spine", "Spine1", "Neck1", "Head",
    "LeftArm", "LeftForeArm", "LeftHand",
    "RightArm", "RightForeArm", "RightHand",
)

# (name, parent) in topological order: parents before children.
EXPORT_HIERARCHY: tuple[tuple[str, str | None], ...] = (
    ("Hips", None),
    ("LeftUpLeg", "Hips"), ("LeftLeg", "LeftUpLeg"), ("LeftFoot", "LeftLeg"), ("LeftToeBase", "LeftFoot"),
    ("RightUpLeg", "Hips"), ("RightLeg", "RightUpLeg"), ("RightFoot", "RightLeg"), ("RightToeBase", "RightFoot"),
    ("LowerBack", "Hips"), ("Spine", "LowerBack"), ("Spine1", "Spine"),
    ("Neck", "Spine1"), ("Neck1", "Neck"), ("Head", "Neck1"),
    ("LeftShoulder", "Spine1"), ("LeftArm", "LeftShoulder"), ("LeftForeArm", "LeftArm"), ("LeftHand", "LeftForeArm"),
    ("RightShoulder", "Spine1"), ("RightArm", "RightShoulder"), ("RightForeArm", "RightArm"), ("RightHand", "RightForeArm"),
)
EXPORT_JOINTS: tuple[str, ...] = tuple(n for n, _ in EXPORT_HIERARCHY)
# The foot joints (ankle and toe of each side): contacts, skating and grounding are about these.
FOOT_JOINTS: tuple[str, ...] = ("LeftFoot", "LeftToeBase", "RightFoot", "RightToeBase")
TOE_JOINTS: tuple[str, ...] = ("LeftToeBase", "RightToeBase")
IN_BETWEEN_JOINTS: tuple[str, ...] = ("LowerBack", "Neck", "LeftShoulder", "RightShoulder")
# Index of each feature joint in the export skeleton.
FEATURE_IN_EXPORT = np.array([EXPORT_JOINTS.index(n) for n in FEATURE_JOINTS])
# Left/right pairs of feature joints, for mirroring.
FEATURE_MIRROR = np.array([FEATURE_JOINTS.index(n.replace("Left", "#").replace("Right", "Left").replace("#", "Right"))
                           for n in FEATURE_JOINTS])


def _bvh_names(skeleton: Skeleton) -> list[str]:
    """The skeleton's joint names in BVH spelling (ASF names translated)."""
    return [ASF_TO_BVH.get(n, n) for n in skeleton.names]


def is_cmu_skeleton(skeleton: Skeleton) -> bool:
    names = set(_bvh_names(skeleton))
    return set(EXPORT_JOINTS) <= names


def _require_cmu(skeleton: Skeleton) -> list[str]:
    names = _bvh_names(skeleton)
    missing = [n for n in EXPORT_JOINTS if n not in names]
    if missing:
        raise ValidationError(
            f"not a CMU skeleton: joints {missing} are missing (expected the CMU ASF bone names or the CMU BVH names)"
        )
    return names


def feature_indices(skeleton: Skeleton) -> np.ndarray:
    """(19,) indices of the feature joints in a full CMU skeleton (ASF or BVH naming)."""
    names = _require_cmu(skeleton)
    return np.array([names.index(n) for n in FEATURE_JOINTS])


def feature_positions(motion: Motion) -> np.ndarray:
    """(T, 19, 3) meters: the feature joints' world positions, by FK on the full CMU skeleton."""
    return fk_positions(motion)[:, feature_indices(motion.skeleton)]


def export_skeleton_from(skeleton: Skeleton) -> Skeleton:
    """The 23-joint export skeleton with a CMU subject's own proportions.

    Each export joint keeps its rest *world* position from the full skeleton; offsets are differences
    of those positions along the export hierarchy (e.g. LeftUpLeg hangs from Hips by the lhipjoint
    vector, which has no DOF).
    """
    names = _require_cmu(skeleton)
    rest = skeleton.rest_positions()
    rest = rest - rest[0]
    world = np.array([rest[names.index(n)] for n in EXPORT_JOINTS])
    parents = np.array([-1 if p is None else EXPORT_JOINTS.index(p) for _, p in EXPORT_HIERARCHY])
    offsets = np.zeros_like(world)
    offsets[1:] = world[1:] - world[parents[1:]]
    return Skeleton(EXPORT_JOINTS, parents, offsets)


def feature_skeleton_from(export_skel: Skeleton) -> Skeleton:
    """The 19-joint skeleton of a PositionBatch: each feature joint hangs from its nearest feature ancestor."""
    if export_skel.names != EXPORT_JOINTS:
        raise ValidationError("expected the 23-joint export skeleton")
    rest = export_skel.rest_positions()
    parents = []
    for n in FEATURE_JOINTS:
        p = dict(EXPORT_HIERARCHY)[n]
        while p is not None and p not in FEATURE_JOINTS:
            p = dict(EXPORT_HIERARCHY)[p]
        parents.append(-1 if p is None else FEATURE_JOINTS.index(p))
    parents = np.array(parents)
    world = rest[FEATURE_IN_EXPORT]
    offsets = np.zeros_like(world)
    offsets[1:] = world[1:] - world[parents[1:]]
    return Skeleton(FEATURE_JOINTS, parents, offsets)


def mean_export_skeleton(skeletons: list[Skeleton]) -> Skeleton:
    """Mean rest offsets over several subjects' export skeletons (docs/architecture.md §4's default)."""
    if not skeletons:
        raise ValidationError("need at least one skeleton to average")
    exports = [s if s.names == EXPORT_JOINTS else export_skeleton_from(s) for s in skeletons]
    return exports[0].with_offsets(np.mean([s.offsets for s in exports], axis=0))


def default_export_skeleton() -> Skeleton:
    """The shipped mean export skeleton (mean over the CMU subjects in the training data)."""
    text = resources.files("motiongen.mocap").joinpath("mean_skeleton.json").read_text()
    return Skeleton.from_dict(json.loads(text)["skeleton"])


def default_feature_skeleton() -> Skeleton:
    return feature_skeleton_from(default_export_skeleton())


#: the joints whose world rotation is a hand's orientation: the CMU hand bone (ASF ``lhand``, the BVH conversion's
#: ``LeftFingerBase``), whose turn orients the palm; the wrist joint (``lwrist`` = LeftHand) only twists
HAND_JOINTS = (("lhand", "LeftFingerBase"), ("rhand", "RightFingerBase"))


def hand_world_rotations(motion: Motion) -> np.ndarray:
    """(T, 2, 4) xyzw world rotations of the left and right hand bones of a CMU motion (the palm's orientation;
    rest frames are the world's), by forward kinematics on its full skeleton; the wrist's where a file has no
    hand bone."""
    from motiongen.core.kinematics import forward

    names = list(motion.skeleton.names)
    G, _ = forward(motion.skeleton.parents, motion.rotations, motion.local_translations())
    out = []
    for (asf, bvh), wrist in zip(HAND_JOINTS, ("LeftHand", "RightHand")):
        j = next((names.index(n) for n in (asf, bvh, wrist, "lwrist" if wrist == "LeftHand" else "rwrist") if n in names), None)
        out.append(R.identity((motion.num_frames,)) if j is None else G[:, j])
    return np.stack(out, axis=1)


def mirror_hand_rotations(q: np.ndarray) -> np.ndarray:
    """Left-right mirror of hand rotations (..., 2, 4) to go with :func:`mirror_feature_positions` (x -> -x:
    xyzw -> (x, -y, -z, w); left and right swapped)."""
    m = np.array(q, dtype=np.float64, copy=True) * np.array([1.0, -1.0, -1.0, 1.0])
    return m[..., ::-1, :]


def mirror_feature_positions(positions: np.ndarray) -> np.ndarray:
    """Left-right mirror of feature positions (..., 19, 3): x -> -x and left/right joints swapped."""
    p = np.array(positions, dtype=np.float64, copy=True)
    p[..., 0] *= -1.0
    return p[..., FEATURE_MIRROR, :]


# The CMU BVH conversion puts Neck, LeftShoulder and RightShoulder at the Spine1 joint (their OFFSET
# is 0: the ASF thorax length is missing), so upper-body proportions of BVH-only trials differ from
# the ASF ones. ``repair_cmu_bvh_offsets`` restores a thorax vector.
_THORAX_CHILDREN = ("Neck", "LeftShoulder", "RightShoulder")


def repair_cmu_bvh_offsets(motion: Motion, reference: Skeleton | None = None) -> Motion:
    """Give a CMU BVH motion the thorax length its conversion dropped.

    The three joints at the thorax's far end get the reference export skeleton's Spine1→Neck offset,
    scaled by the subject's Spine→Spine1 length over the reference's (subjects differ in size).
    Motions that are not CMU BVH conversions, or already have the offsets, are returned unchanged.
    """
    names = list(motion.skeleton.names)
    if not all(n in names for n in _THORAX_CHILDREN + ("Spine", "Spine1")):
        return motion
    idx = [names.index(n) for n in _THORAX_CHILDREN]
    if np.max(np.abs(motion.skeleton.offsets[idx])) > 1e-9:
        return motion
    ref = default_export_skeleton() if reference is None else reference
    ref_thorax = ref.offsets[ref.index("Neck")]
    ref_spine = np.linalg.norm(ref.offsets[ref.index("Spine1")])
    own_spine = np.linalg.norm(motion.skeleton.offsets[names.index("Spine1")])
    offsets = np.array(motion.skeleton.offsets)
    offsets[idx] = ref_thorax * (own_spine / ref_spine if ref_spine > 0 else 1.0)
    meta = dict(motion.meta)
    meta["repaired_thorax_offset_m"] = offsets[idx[0]].tolist()
    return motion.replace(skeleton=motion.skeleton.with_offsets(offsets), meta=meta)
