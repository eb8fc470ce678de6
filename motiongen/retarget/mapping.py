"""Which joint of a user's rig is which joint of ours: automatic by name, checked by geometry, or a map file.

The canonical joints are those of the 23-joint export skeleton (docs/architecture.md §4). A rig maps when every
**required** one is placed — Hips; UpLeg, Leg, Foot and Arm, ForeArm, Hand on both sides; at least
one spine joint; Head — and may also place ToeBase, Shoulder (clavicle), Neck and more spine joints.
Anything else on the rig (fingers, twist and roll bones, face, props, a root above the hips) keeps its
rest pose relative to its parent.

**By name.** A joint name is normalised — namespace (``mixamorig:``), known prefixes (``CC_Base_``,
``DEF-``, ``Bip01``/``Bip001``, ``b_``, ``j_``), case and separators removed — and its side is read
from ``Left``/``Right``, ``L``/``R`` and ``_l``/``.L``-style markers; what remains is matched against
body-part words (:data:`PARTS`, most specific first: "forearm" before "arm", "upleg" before "leg").
That covers CMU/cgspeed BVH, Mixamo, the Unreal Mannequin (``pelvis``, ``spine_01``, ``thigh_l``,
``calf_l``, ``foot_l``, ``ball_l``, ``clavicle_l``, ``upperarm_l``, ``lowerarm_l``), Character
Creator (``CC_Base_L_Thigh``), Rigify (``DEF-thigh.L``, ``DEF-spine.003``), Biovision/ACCAD
(``LeftUpArm``, ``LeftLowLeg``, ``LeftCollar``, ``ToSpine``) and similar. Where a part appears more than
once in a limb (Rigify's ``DEF-thigh.L.001`` twist segment) the one nearest the body is taken. The
spine is the rig's joint path from the hips to the head: its spine-like joints between hips and neck
are the spine, in order, and the first spine-named joint past the neck (Rigify's ``spine.006``) may be
the head.

**By geometry.** Names are not enough (four-legged rigs often carry biped names), so a mapping is
accepted only if the rest pose is humanoid: legs go down from the hips, the spine goes up, the head
is above the hips, arms leave the upper spine sideways on opposite sides. A map file skips the name
search but not these checks unless it says ``trust_geometry: true``.

**Map file** (``--rig-map map.yaml``; schema: ``motiongen schema rig-map``)::

    joints:          # canonical name -> the rig's joint name
      Hips: pelvis_jnt
      LeftUpLeg: l_thigh_jnt
      ...
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np

from motiongen.core import rotations as R
from motiongen.errors import ValidationError
from motiongen.retarget.rig import Rig

SIDES = ("Left", "Right")
LIMB_PARTS = ("UpLeg", "Leg", "Foot", "ToeBase", "Shoulder", "Arm", "ForeArm", "Hand")
REQUIRED = ("Hips", *(s + p for s in SIDES for p in ("UpLeg", "Leg", "Foot", "Arm", "ForeArm", "Hand")), "Head")
OPTIONAL = (*(s + p for s in SIDES for p in ("ToeBase", "Shoulder")), "Neck")
#: body-part words (normalised: lower case, no separators), most specific first
PARTS: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("ForeArm", ("forearm", "lowerarm", "lowarm", "elbow", "radius")),
    ("Arm", ("upperarm", "uparm", "humerus", "arm")),
    ("UpLeg", ("upleg", "upperleg", "thigh", "femur")),
    ("ToeBase", ("toebase", "toes", "toe", "ball")),
    ("Leg", ("lowerleg", "lowleg", "calf", "shin", "knee", "tibia", "leg")),
    ("Foot", ("foot", "ankle")),
    ("Shoulder", ("clavicle", "collar", "shoulder")),
    ("Hand", ("hand", "wrist", "palm")),
)
CENTRE_PARTS: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("Hips", ("hips", "pelvis", "hip")),
    ("Head", ("head",)),
    ("Neck", ("neck",)),
    ("Spine", ("spine", "chest", "upperchest", "torso", "abdomen", "waist", "lowerback", "back", "tospine", "body")),
)
#: parts of a name that make a joint a helper, not a body joint (matched on the normalised name)
HELPER_WORDS = ("twist", "roll", "thumb", "index", "middle", "ring", "pinky", "finger", "end", "nub", "tip", "ik", "pole",
                "target", "ctrl", "mch", "org", "eye", "jaw", "toebase2", "bend", "helper", "share", "corrective", "prop")
_PREFIXES = ("mixamorig", "ccbase", "def", "bip001", "bip01", "bip", "bn", "jnt", "b", "j")


@dataclass(frozen=True)
class JointMap:
    """canonical joint name -> rig joint index (only the placed ones), how it was found, what was skipped."""

    joints: dict[str, int]
    source: str                  # "names" or the map file
    unmapped: tuple[str, ...]    # rig joints that keep their rest pose

    def names(self, rig: Rig) -> dict[str, str]:
        return {c: rig.names[j] for c, j in self.joints.items()}

    def summary(self, rig: Rig) -> str:
        pairs = ", ".join(f"{c}={rig.names[j]}" for c, j in self.joints.items())
        return f"rig {rig.path.name}: {len(self.joints)} joints mapped by {self.source} ({pairs}); {len(self.unmapped)} keep their rest pose"


def normalise(name: str) -> tuple[str | None, str]:
    """(side "Left"/"Right"/None, the remaining lower-case word) of a joint name."""
    n = name.split(":")[-1].split("|")[-1]
    # split camel case and separators into words
    words = re.findall(r"[A-Z]+(?![a-z])|[A-Z]?[a-z]+|\d+", n)
    words = [w.lower() for w in words]
    while words and words[0] in _PREFIXES and len(words) > 1:
        words = words[1:]
    if len(words) > 1 and words[0] == "cc" and words[1] == "base":
        words = words[2:]
    side = None
    for i, w in enumerate(list(words)):
        if w in ("left", "l", "lf", "lft"):
            side = "Left"
        elif w in ("right", "r", "rt", "rgt"):
            side = "Right"
        else:
            continue
        words = words[:i] + words[i + 1:]
        break
    if side is None:  # glued markers: "lthigh", "leftupleg" split wrongly, "thighl"
        joined = "".join(words)
        for prefix, s in (("left", "Left"), ("right", "Right")):
            if joined.startswith(prefix) and len(joined) > len(prefix):
                side, words = s, [joined[len(prefix):]]
                break
    return side, "".join(w for w in words if not w.isdigit())


def _part(word: str, side: str | None) -> str | None:
    if any(h in word for h in HELPER_WORDS) and not word.startswith("neck"):
        return None
    table = PARTS if side else CENTRE_PARTS
    for part, keys in table:
        if any(k in word for k in keys):
            return part
    return None


def _path_to_root(rig: Rig, j: int) -> list[int]:
    out = [j]
    while rig.parents[out[-1]] >= 0:
        out.append(int(rig.parents[out[-1]]))
    return out


def map_by_name(rig: Rig) -> dict[str, int]:
    """canonical name -> rig joint by the naming conventions (the module doc); may be incomplete."""
    found: dict[str, list[int]] = {}
    for j, name in enumerate(rig.names):
        side, word = normalise(name)
        part = _part(word, side)
        if part is None:
            continue
        key = (side or "") + part if side else part
        found.setdefault(key, []).append(j)
    joints: dict[str, int] = {}
    # the hips: prefer "hips"/"pelvis" over a root above them; the highest in the hierarchy that has legs below
    if "Hips" in found:
        joints["Hips"] = min(found["Hips"], key=lambda j: len(_path_to_root(rig, j)))
    elif found.get("Spine"):
        # Rigify: the first spine bone ("DEF-spine") starts at the hips, the thighs hang from it
        legs = found.get("LeftUpLeg", []) + found.get("RightUpLeg", [])
        above_legs = [j for j in found["Spine"] if any(j in _path_to_root(rig, leg)[1:] for leg in legs)]
        if above_legs:
            joints["Hips"] = max(above_legs, key=lambda j: len(_path_to_root(rig, j)))
            found["Spine"] = [j for j in found["Spine"] if j != joints["Hips"]]
    for side in SIDES:
        for part in LIMB_PARTS:
            cands = found.get(side + part, [])
            if cands:  # nearest the body (shallowest); a twist segment of the same part lies below it
                joints[side + part] = min(cands, key=lambda j: len(_path_to_root(rig, j)))
    # the limbs by the hierarchy from hands and feet (names disagree between conventions; the order does not)
    _refine_limbs(rig, joints, found)
    heads = found.get("Head", [])
    necks = found.get("Neck", [])
    spines = found.get("Spine", [])
    if heads:
        joints["Head"] = min(heads, key=lambda j: len(_path_to_root(rig, j)))
    _refine_hips(rig, joints)
    for key in [k for k in joints if k.startswith("Spine")]:   # the spine is found below, on the hips..head path
        del joints[key]
    if "Hips" in joints and "Head" in joints:
        path = _path_to_root(rig, joints["Head"])[::-1]          # root ... head
        if joints["Hips"] in path:
            path = path[path.index(joints["Hips"]) + 1:-1]       # strictly between hips and head
            neck_on_path = [j for j in path if j in necks]
            if neck_on_path:
                joints["Neck"] = neck_on_path[0]
                upto = path[:path.index(neck_on_path[0])]
            else:
                upto = path
            spine_on_path = [j for j in upto if j in spines]
            for i, j in enumerate(spine_on_path):
                joints[f"Spine{i}"] = j
    elif "Hips" in joints and spines and not heads:
        # Rigify: DEF-spine ... DEF-spine.006, the last one the head
        chain = sorted(spines, key=lambda j: len(_path_to_root(rig, j)))
        if len(chain) >= 3:
            joints["Head"] = chain[-1]
            for i, j in enumerate(chain[:-1]):
                joints[f"Spine{i}"] = j
    return joints


def _is_helper(rig: Rig, j: int) -> bool:
    name = rig.names[j]
    side, word = normalise(name)
    return name.lstrip(":|").startswith("__") or (any(h in word for h in HELPER_WORDS) and not word.startswith("neck"))


def _chain_up(rig: Rig, j: int, P: np.ndarray) -> list[int]:
    """The joints above ``j`` up to (not including) the first one without a side — the limb's chain from its end
    towards the body, nearest first — without helpers, zero-length joints (on top of the next one down the
    chain) and twist segments (a joint with the same body-part word as the one below it, along the same line)."""
    out, below = [], j
    k = int(rig.parents[j])
    while k >= 0 and normalise(rig.names[k])[0] is not None:
        if not _is_helper(rig, k) and np.linalg.norm(P[below] - P[k]) > 1e-4:
            if out:
                w_k, w_prev = normalise(rig.names[k])[1], normalise(rig.names[out[-1]])[1]
                d1, d2 = P[out[-1]] - P[k], P[below] - P[out[-1]]
                colinear = float(np.dot(d1, d2)) > 0.97 * float(np.linalg.norm(d1) * np.linalg.norm(d2))
                if w_k == w_prev and colinear:
                    out[-1] = k          # a twist segment: the part is the joint nearer the body
                    below = k
                    k = int(rig.parents[k])
                    continue
            out.append(k)
            below = k
        k = int(rig.parents[k])
    return out


def _refine_limbs(rig: Rig, joints: dict[str, int], found: dict[str, list[int]]) -> None:
    """Place the limb joints by the hierarchy, from the hands and feet up: the forearm is the hand's parent, the
    upper arm its parent, the clavicle the next (when it still has a side), and the shin, thigh likewise above the
    foot. Names alone disagree between conventions (Biovision's ``LeftShoulder`` is the upper arm where Mixamo's is
    the clavicle; CMU variants call the thigh ``LeftHip``); the order of the joints does not."""
    P = rig.rest_positions()
    for side in SIDES:
        hand = joints.get(side + "Hand")
        if hand is None and side + "ForeArm" in joints:     # no hand-named joint: the forearm's first non-helper child
            kids = [c for c in rig.children(joints[side + "ForeArm"]) if not _is_helper(rig, c)]
            if kids:
                hand = joints[side + "Hand"] = kids[0]
        if hand is not None:
            chain = _chain_up(rig, hand, P)
            for part, j in zip(("ForeArm", "Arm", "Shoulder"), chain):
                joints[side + part] = j
            if len(chain) < 3:
                joints.pop(side + "Shoulder", None) if len(chain) < 3 and joints.get(side + "Shoulder") in chain[:2] else None
        foot = joints.get(side + "Foot")
        if foot is None and side + "Leg" in joints:
            kids = [c for c in rig.children(joints[side + "Leg"]) if not _is_helper(rig, c)]
            if kids:
                foot = joints[side + "Foot"] = kids[0]
        if foot is not None:
            chain = _chain_up(rig, foot, P)
            for part, j in zip(("Leg", "UpLeg"), chain):
                joints[side + part] = j
            toes = [c for c in rig.children(foot) if not _is_helper(rig, c)]
            named = [c for c in toes if c in found.get(side + "ToeBase", [])]
            if named or toes:
                joints[side + "ToeBase"] = (named or toes)[0]


def _refine_hips(rig: Rig, joints: dict[str, int]) -> None:
    """The hips: the joint both thighs hang from (their nearest common ancestor) when the name pass found none or
    one that is not above both thighs; when the spine does not go through it (the hips a sibling of the spine), the
    common ancestor of thighs and head."""
    if "LeftUpLeg" not in joints or "RightUpLeg" not in joints:
        return
    a, b = _path_to_root(rig, joints["LeftUpLeg"])[1:], _path_to_root(rig, joints["RightUpLeg"])[1:]
    common = [j for j in a if j in b]
    if not common:
        return
    h = joints.get("Hips")
    if h is None or h not in common:
        h = common[0]
    if "Head" in joints and h not in _path_to_root(rig, joints["Head"]):
        up = _path_to_root(rig, joints["Head"])
        shared = [j for j in common if j in up]
        if shared:
            h = shared[0]
    joints["Hips"] = h


def spine_joints(joints: dict[str, int]) -> list[int]:
    return [joints[k] for k in sorted((k for k in joints if re.fullmatch(r"Spine\d+", k)), key=lambda k: int(k[5:]))]


def missing(joints: dict[str, int]) -> list[str]:
    out = [c for c in REQUIRED if c not in joints]
    if not spine_joints(joints):
        out.insert(1, "Spine (at least one joint between Hips and Head)")
    return out


def _up_of(P: np.ndarray, joints: dict[str, int]) -> np.ndarray | None:
    """The body's up direction in a pose (head minus the feet's mean), or None when it has no length."""
    v = P[joints["Head"]] - 0.5 * (P[joints["LeftFoot"]] + P[joints["RightFoot"]])
    n = float(np.linalg.norm(v))
    return v / n if n > 1e-6 else None


def settle_bvh_rig(rig: Rig, joints: dict[str, int]) -> None:
    """A BVH file says nothing of its up axis, and its OFFSETs need not spell a standing pose (a line along +X, a
    figure lying on its side, every offset zero): in place, take the rig's up axis and reference pose from the
    rig itself. The up axis is the body's in the first frame (head over feet: the motion lives in the world's
    axes), snapped to the nearest of the file's own axes (a body that is merely tilted, like a four-legged rest
    pose with its head forward of its feet, is judged as it stands). The reference pose is the rest (OFFSETs)
    when it stands humanoid along that axis, else the first of up to 40 frames spread over the take that does. A
    rig whose up is not +Y gets the turn onto +Y above its root (``Rig.above``): its animation comes out in the
    file's own axes again (the BVH writer writes the rig's local channels as they are)."""
    from motiongen.core.kinematics import positions

    motion = rig.doc
    if motion is None or not getattr(motion, "num_frames", 0) or any(c not in joints for c in ("Head", "LeftFoot", "RightFoot")):
        return
    up0 = _up_of(positions(motion.slice(0, 1))[0], joints)
    if up0 is None:
        return
    axes = np.vstack([np.eye(3), -np.eye(3)])
    axis = axes[int(np.argmax(axes @ up0))]
    if float(np.dot(axis, up0)) < np.cos(np.radians(30)):
        axis = np.array([0.0, 1.0, 0.0])          # not near one of the file's axes: judged as it stands (+Y)
    if check_geometry(rig, joints, up=axis):
        rest_q, rest_t = rig.rest_q, rig.rest_t
        frames = np.unique(np.linspace(0, motion.num_frames - 1, min(40, motion.num_frames)).astype(int))
        best = None
        for f in frames:
            rig.rest_q = np.array(motion.rotations[f], dtype=np.float64)
            if motion.joint_translations is not None:
                t = np.array(motion.joint_translations[f], dtype=np.float64)
                t[0] = 0.0
                rig.rest_t = t
            rig.extra.clear()
            n = len(check_geometry(rig, joints, up=axis))
            if best is None or n < best[0]:
                best = (n, int(f), rig.rest_q, rig.rest_t)
            if n == 0:
                break
        if best[0] < len(check_geometry(Rig(rig.names, rig.parents, rest_t, rest_q, rig.rest_s, rig.above, rig.format, rig.path),
                                            joints, up=axis)):
            rig.rest_q, rig.rest_t = best[2], best[3]
            rig.extra.clear()
            rig.extra["reference_pose"] = f"frame {best[1]}"
        else:
            rig.rest_q, rig.rest_t = rest_q, rest_t
            rig.extra.clear()
    if axis[1] < 0.5:
        fix = np.eye(4)
        fix[:3, :3] = R.to_matrix(R.between_vectors(axis, np.array([0.0, 1.0, 0.0])))
        rig.above = fix @ rig.above
        ref = rig.extra.get("reference_pose")
        rig.extra.clear()
        if ref:
            rig.extra["reference_pose"] = ref
        rig.extra["up_axis_turn"] = True
    _stand_on_the_floor(rig, joints)


def _stand_on_the_floor(rig: Rig, joints: dict[str, int]) -> None:
    """In place: a BVH's root OFFSET is replaced by its position channels, so the rest pose has its hips at the
    origin and its feet a leg's length under the floor; the retargeting measures the floor from the rest pose
    (as a glTF/USD character's rest stands on it). Lift the rest root so the lower rest ankle stands at the planted
    ankle height, scaled to the rig's legs (the animation's root channels stay absolute in the file's frame)."""
    from motiongen.ik import IKConfig
    from motiongen.mocap.canonical import default_export_skeleton
    from motiongen.core.kinematics import forward_skeleton

    P = rig.rest_positions()
    ex = default_export_skeleton()
    _, Pe = forward_skeleton(ex, R.identity((ex.num_joints,)), np.zeros(3))
    ei = {n: i for i, n in enumerate(ex.names)}

    def leg(X, up, knee, foot):
        return np.linalg.norm(X[knee] - X[up]) + np.linalg.norm(X[foot] - X[knee])

    rig_leg = np.mean([leg(P, joints[s + "UpLeg"], joints[s + "Leg"], joints[s + "Foot"]) for s in SIDES])
    ex_leg = np.mean([leg(Pe, ei[s + "UpLeg"], ei[s + "Leg"], ei[s + "Foot"]) for s in SIDES])
    want = IKConfig().planted_height_m[0] * rig_leg / max(ex_leg, 1e-12)
    lift = want - min(P[joints["LeftFoot"], 1], P[joints["RightFoot"], 1])
    root = int(np.nonzero(rig.parents < 0)[0][0])
    keep = {k: v for k, v in rig.extra.items() if k in ("reference_pose", "up_axis_turn")}
    rig.rest_t = np.array(rig.rest_t, dtype=np.float64, copy=True)
    rig.rest_t[root] += np.linalg.solve(rig.above[:3, :3], np.array([0.0, lift, 0.0]))
    rig.extra.clear()
    rig.extra.update(keep)


def check_geometry(rig: Rig, joints: dict[str, int], up: np.ndarray | None = None) -> list[str]:
    """What makes the rest pose not humanoid under this mapping (empty: humanoid)."""
    P = rig.rest_positions()
    up = np.array([0.0, 1.0, 0.0]) if up is None else np.asarray(up, dtype=np.float64)
    problems = []
    hips, head = P[joints["Hips"]], P[joints["Head"]]
    height = float(np.dot(head - hips, up))
    if height <= 0:
        problems.append("the head is not above the hips")
        return problems
    for side in SIDES:
        foot = P[joints[side + "Foot"]]
        if np.dot(foot - hips, up) > -0.5 * height:
            problems.append(f"the {side.lower()} foot is not well below the hips")
        arm = P[joints[side + "Arm"]]
        if np.dot(arm - hips, up) < 0.5 * height:
            problems.append(f"the {side.lower()} arm does not leave the upper body")
    spine_dir = head - hips
    if np.dot(spine_dir / np.linalg.norm(spine_dir), up) < 0.8:
        problems.append("the spine is not upright")
    across = P[joints["LeftArm"]] - P[joints["RightArm"]]
    legs = P[joints["LeftUpLeg"]] - P[joints["RightUpLeg"]]
    if np.dot(across, legs) <= 0:
        problems.append("the left and right sides of arms and legs disagree")
    # four legs: the 'arm' hands reach the floor as low as the feet
    for side in SIDES:
        if np.dot(P[joints[side + "Hand"]] - hips, up) < -0.8 * height:
            problems.append(f"the {side.lower()} hand is down at the feet (a four-legged rest pose?)")
    return problems


def map_joints(rig: Rig, map_file=None) -> JointMap:
    """The rig's :class:`JointMap` from its names, or from ``map_file`` (a path or a dict); raises
    ValidationError listing the canonical joints it could not place, or why the rest pose is not
    humanoid, and how to write a map file."""
    trust = False
    if map_file is not None:
        joints, source, trust = _from_map_file(rig, map_file)
    else:
        joints, source = map_by_name(rig), "names"
    lost = missing(joints)
    if lost:
        raise ValidationError(
            f"rig {rig.path.name}: could not place {', '.join(lost)} among its {rig.num_joints} joints "
            f"({', '.join(rig.names[:12])}{' ...' if rig.num_joints > 12 else ''}); write a map file "
            "(--rig-map map.yaml with 'joints: {Hips: <rig joint>, LeftUpLeg: ..., Spine0: ..., Head: ...}', "
            "schema: motiongen schema rig-map)")
    if rig.format == "bvh":
        settle_bvh_rig(rig, joints)
    if not trust:
        problems = check_geometry(rig, joints)
        if problems:
            raise ValidationError(f"rig {rig.path.name}: the rest pose is not humanoid under this mapping ({'; '.join(problems)}); "
                                  "motiongen retargets biped humans only (a map file with 'trust_geometry: true' overrides this)")
    _check_bone_lengths(rig, joints)
    used = set(joints.values())
    return JointMap(joints, source, tuple(n for j, n in enumerate(rig.names) if j not in used))


#: the limb bones the retarget aims and solves (a canonical joint and the one it points at)
_LIMB_BONES = (("UpLeg", "Leg", "thigh"), ("Leg", "Foot", "shin"), ("Arm", "ForeArm", "upper arm"), ("ForeArm", "Hand", "forearm"))


def _check_bone_lengths(rig: Rig, joints: dict[str, int]) -> None:
    """In place: a toe joint on top of its foot (a BVH toe with OFFSET 0 0 0) is left unmapped (the rig is retargeted
    as one without toes); a limb bone with no length (a knee on its hip joint) cannot be aimed and is refused."""
    P = rig.rest_positions()
    size = max(float(np.linalg.norm(P[joints["Head"]] - P[joints["Hips"]])), 1e-12)
    for side in SIDES:
        toe = joints.get(side + "ToeBase")
        if toe is not None and np.linalg.norm(P[toe] - P[joints[side + "Foot"]]) < 1e-4 * size:
            del joints[side + "ToeBase"]
        for a, b, word in _LIMB_BONES:
            if np.linalg.norm(P[joints[side + b]] - P[joints[side + a]]) < 1e-4 * size:
                raise ValidationError(f"rig {rig.path.name}: the {side.lower()} {word} ({rig.names[joints[side + a]]} to "
                                      f"{rig.names[joints[side + b]]}) has no length at rest; a limb needs its joints apart")


def _from_map_file(rig: Rig, map_file) -> tuple[dict[str, int], str, bool]:
    from motiongen.schemas.rig_map import load_rig_map

    spec, label = load_rig_map(map_file)
    index = {n: i for i, n in enumerate(rig.names)}
    joints = {}
    for canonical, rig_name in spec.joints.items():
        if rig_name not in index:
            raise ValidationError(f"{label}: joints.{canonical}: the rig has no joint {rig_name!r}")
        joints["Spine0" if canonical == "Spine" else canonical] = index[rig_name]
    return joints, str(label), spec.trust_geometry
