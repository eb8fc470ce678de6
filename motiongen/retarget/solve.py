"""Motion on the export skeleton -> the same motion on a user's rig (joint rotations in the rig's frames).

Per frame, vectorised over frames (source: a Motion on the 23-joint export skeleton, whose rest pose
has every joint frame aligned with the world, facing +Z):

1. **Facing.** The rig's rest body frame (up = hips to head, left = left minus right hips and arms,
   forward = left × up) is turned onto the source's rest body frame, measured the same way: ``A``. Any rest pose works —
   T, A or other — because everything below aligns *bones*, not rest poses.
2. **Each mapped joint's world rotation** = the source joint's world rotation (its turn from its rest)
   applied to the rig joint's facing-aligned rest rotation, then the shortest swing that puts the rig
   bone (the joint to its mapped child) exactly along the source bone: the twist comes from the source,
   the direction is the source's. The hips take the source pelvis's turn and put the rig's hip line
   along the source's. The rig's spine — any number of joints from the hips to the head — follows the source's
   spine curve (hips, Spine, Spine1, neck base, Neck1, head) by arc length, anchored at the neck when
   both have one.
3. **Unmapped joints** (fingers, twist bones, face, a root above the hips) keep their rest rotation
   relative to their parent.
4. **Root path** scaled by the ratio of leg lengths (hips to ankle, rest): the hips go where the scaled
   source's do, lifted so that the source standing at rest (ankles at their real planted height,
   0.079 m) puts the rig standing at rest; a separate root above the hips follows them on the floor.
5. **Planted feet**: where the source's feet are in contact (given, or detected), each rig ankle is
   pinned at its mean floor position (x, z; the height stays the transferred one) over the contact by a
   two-bone IK of thigh and shin, the knee kept in
   the bend plane of step 2 (no knee flips), ramped in and out inside the contact over ``blend_s``
   (:data:`PIN_BLEND_S`, 2 frames):
   legs of other proportions than the source's (a hip width that does not scale with them) would
   otherwise slide a little, and the pin changes their directions only that much. A foot that is down
   takes the source's pitch measured from each skeleton's own flat foot, level and, with heel and toe in
   contact, at a held heading. At push-off (heel up, ball down) the ball is held and the ankle goes where
   the rig's own foot, at the source's pitch, puts it from the ball, as far as the leg keeps within
   :data:`PUSH_OFF_BEND_DEG` of the source's directions; the foot is then aimed at the ball.

Scales of the rig's joints are kept (uniform scales assumed in rotations' composition).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from motiongen.core import rotations as R
from motiongen.core.motion import Motion
from motiongen.errors import ValidationError
from motiongen.retarget.mapping import JointMap, spine_joints
from motiongen.retarget.rig import Rig, decompose, trs_matrix

#: seconds over which an ankle pin ramps in and out, inside the contact (2 frames at 30 fps: longer ramps let
#: the rig's foot slide at the ends of contacts where its proportions differ from the source's)
PIN_BLEND_S = 0.067
#: a source foot joint within this of its planted height, in contact, is on the floor (m)
FLOOR_TOLERANCE_M = 0.01
#: (canonical joint, the canonical child it aims at) for the limbs
# (the foot is not aimed at the toe: it takes the source foot's turn from its own rest, so a flat foot stays flat on a
# rig whose rest foot has another pitch; see _plant_feet)
LIMB_AIMS = tuple((s + a, s + b) for s in ("Left", "Right")
                  for a, b in (("UpLeg", "Leg"), ("Leg", "Foot"), ("Shoulder", "Arm"),
                               ("Arm", "ForeArm"), ("ForeArm", "Hand")))
#: the source's spine curve, hips to head, on the export skeleton (Neck is the neck's base at the thorax)
SOURCE_SPINE = ("Hips", "Spine", "Spine1", "Neck", "Neck1", "Head")
#: which source joint's twist a rig spine point between two curve points takes
SOURCE_SPINE_TWIST = ("LowerBack", "Spine", "Spine1", "Neck", "Neck1")


@dataclass(eq=False)
class RigAnimation:
    """Frames of a rig: local rotations (T, J, 4) xyzw, local translations (T, J, 3) in the rig's units
    (the rest ones except ``moving`` joints), the rig's rest scales, fps; ``moving``: joints whose
    translation is animated (the root, and the hips when a root sits above them)."""

    rig: Rig
    rotations: np.ndarray
    translations: np.ndarray
    fps: float
    moving: tuple[int, ...]
    name: str = "retargeted"
    meta: dict | None = None

    @property
    def num_frames(self) -> int:
        return self.rotations.shape[0]

    def world(self) -> np.ndarray:
        """(T, J, 4, 4) world transforms (the rig's ``above`` included), meters."""
        rig = self.rig
        local = trs_matrix(self.translations, self.rotations, np.broadcast_to(rig.rest_s, self.translations.shape))
        out = np.empty_like(local)
        for j, p in enumerate(rig.parents):
            out[:, j] = (rig.above @ local[:, j]) if p < 0 else out[:, p] @ local[:, j]
        return out

    def positions(self) -> np.ndarray:
        return self.world()[..., :3, 3]


def world_scales(rig: Rig) -> np.ndarray:
    """(J,) uniform world scale of each joint's frame at rest (``above``'s and the joints' own scales)."""
    s_above = float(np.cbrt(abs(np.linalg.det(rig.above[:3, :3]))))
    out = np.empty(rig.num_joints)
    for j, p in enumerate(rig.parents):
        out[j] = (s_above if p < 0 else out[p]) * float(np.cbrt(abs(np.prod(rig.rest_s[j]))))
    return out


def depth_levels(rig: Rig) -> list[np.ndarray]:
    """Joint indices grouped by depth in the hierarchy (roots first): each group's parents are in earlier ones."""
    if "_levels" in rig.extra:
        return rig.extra["_levels"]
    depth = np.zeros(rig.num_joints, dtype=np.int64)
    for j, p in enumerate(rig.parents):
        depth[j] = 0 if p < 0 else depth[p] + 1
    rig.extra["_levels"] = [np.nonzero(depth == d)[0] for d in range(int(depth.max()) + 1)]
    return rig.extra["_levels"]


def fk_positions(rig: Rig, Qw: np.ndarray, translations: np.ndarray, scales: np.ndarray) -> np.ndarray:
    """(T, J, 3) world positions from world rotations (T, J, 4) and local translations (T, J, 3)."""
    T, J = Qw.shape[:2]
    P = np.empty((T, J, 3))
    A = rig.above
    for level in depth_levels(rig):
        par = rig.parents[level]
        if (par < 0).all():
            P[:, level] = _affine(A, translations[:, level])
            continue
        P[:, level] = P[:, par] + R.apply(Qw[:, par], translations[:, level]) * scales[par][None, :, None]
    return P


def _world_rotations(rig: Rig) -> np.ndarray:
    """(J, 4) rest world rotations (scale removed)."""
    return decompose(rig.rest_world())[1]


def _leg_length(P: np.ndarray, up: int, leg: int, foot: int) -> float:
    return float(np.linalg.norm(P[leg] - P[up]) + np.linalg.norm(P[foot] - P[leg]))


def body_frame(P: np.ndarray, hips: int, head: int, lhip: int, rhip: int, larm: int, rarm: int) -> np.ndarray:
    """(3, 3) columns left, up, forward of a rest pose: up = hips to head, left = left minus right hips and
    arms (made orthogonal to up), forward = left x up."""
    left = (P[lhip] - P[rhip]) + (P[larm] - P[rarm])
    up = P[head] - P[hips]
    up = up / np.linalg.norm(up)
    left = left - np.dot(left, up) * up
    left = left / np.linalg.norm(left)
    return np.stack([left, up, np.cross(left, up)], axis=1)


def facing_alignment(rig: Rig, joints: dict[str, int], source_rest: np.ndarray, source_index: dict[str, int]) -> np.ndarray:
    """(4,) the turn about the vertical that faces the rig's rest body frame where the source's faces (both by
    :func:`body_frame`). Only a turn about +Y: both stand upright on their floors, and a lean of either's rest
    spine must not tilt the joints that are not aimed at a child (feet, toes, hands, head) off the floor."""
    names = ("Hips", "Head", "LeftUpLeg", "RightUpLeg", "LeftArm", "RightArm")
    f_rig = body_frame(rig.rest_positions(), *(joints[n] for n in names))[:, 2]
    f_src = body_frame(source_rest, *(source_index[n] for n in names))[:, 2]
    angle = np.arctan2(f_rig[2] * f_src[0] - f_rig[0] * f_src[2], f_rig[0] * f_src[0] + f_rig[2] * f_src[2])
    return R.normalize(R.from_axis_angle(np.array([0.0, 1.0, 0.0]), angle))


def _polyline_points(P: np.ndarray, fractions: np.ndarray, rest_cum: np.ndarray) -> np.ndarray:
    """Points (T, K, 3) at arc-length ``fractions`` (K,) along polylines P (T, M, 3) with rest cumulative
    fractions ``rest_cum`` (M,) (the bones are rigid: the fraction of each vertex is fixed)."""
    seg = np.clip(np.searchsorted(rest_cum, fractions, side="right") - 1, 0, len(rest_cum) - 2)
    w = (fractions - rest_cum[seg]) / np.maximum(rest_cum[seg + 1] - rest_cum[seg], 1e-12)
    return P[:, seg] * (1 - w)[None, :, None] + P[:, seg + 1] * w[None, :, None]


def _constants(rig: Rig, mapping: JointMap, src) -> tuple:
    """What depends on the rig, the mapping and the source skeleton only (cached on the rig): rest
    positions and world rotations, the source's rest positions, the facing alignment and the aligned
    rest rotations, the scale and the lift (see the module doc)."""
    from motiongen.core.kinematics import forward_skeleton
    from motiongen.ik import IKConfig

    key = (id(mapping), src.names, src.offsets.tobytes())
    cache = rig.extra.setdefault("_retarget_constants", {})
    if key in cache:
        return cache[key]
    jm = mapping.joints
    si = {n: i for i, n in enumerate(src.names)}
    P_rest = rig.rest_positions()
    Q_rest = _world_rotations(rig)
    _, src_rest = forward_skeleton(src, R.identity((src.num_joints,)), np.zeros(3))
    A = facing_alignment(rig, jm, src_rest, si)
    Q_aligned = R.multiply(A[None], Q_rest)          # the rig's rest, turned to face as the source's rest
    # scale: leg lengths
    s_src = np.mean([_leg_length(src_rest, si[f"{s}UpLeg"], si[f"{s}Leg"], si[f"{s}Foot"]) for s in ("Left", "Right")])
    s_rig = np.mean([_leg_length(P_rest, jm[f"{s}UpLeg"], jm[f"{s}Leg"], jm[f"{s}Foot"]) for s in ("Left", "Right")])
    scale = s_rig / s_src
    # height: the source standing at rest (ankles at their real planted height) puts the rig standing at rest
    src_ankles = np.mean([src_rest[si[f"{s}Foot"], 1] for s in ("Left", "Right")])
    src_stand = src_rest[si["Hips"], 1] - src_ankles + IKConfig().planted_height_m[0]
    lift = float(P_rest[jm["Hips"], 1] - scale * src_stand)
    cache[key] = out = (P_rest, Q_rest, src_rest, A, Q_aligned, scale, lift)
    cache["_mapping_keepalive_" + str(id(mapping))] = mapping   # the id stays unique while cached
    return out


def retarget(motion: Motion, rig: Rig, mapping: JointMap, *, contacts: np.ndarray | None = None,
             blend_s: float = PIN_BLEND_S) -> RigAnimation:
    """The motion (on the 23-joint export skeleton) on ``rig`` (see the module doc). ``contacts`` (T, 4)
    bool (LeftFoot, LeftToeBase, RightFoot, RightToeBase) where the source's feet are planted; detected
    from the motion when None."""
    return retarget_many([(motion, contacts)], rig, mapping, blend_s=blend_s)[0]


def retarget_many(items, rig: Rig, mapping: JointMap, *, blend_s: float = PIN_BLEND_S) -> list[RigAnimation]:
    """:func:`retarget` of several clips ``[(motion, contacts or None), ...]`` (one fps) in one pass: the
    per-frame work runs on all their frames together, contacts, pins and quaternion signs per clip, so
    each result equals the clip's own :func:`retarget` bit for bit (no BLAS product whose rounding could
    depend on the batch)."""
    from motiongen.core.kinematics import forward
    from motiongen.mocap.canonical import FOOT_JOINTS

    items = list(items)
    if not items:
        return []
    motion = items[0][0]
    src = motion.skeleton
    si = {n: i for i, n in enumerate(src.names)}
    missing = [n for n in ("Hips", "LeftUpLeg", "LeftLeg", "LeftFoot", "Spine", "Spine1", "Neck", "Neck1", "Head") if n not in si]
    if missing:
        raise ValidationError(f"retarget takes motion on the export skeleton; this one lacks {', '.join(missing)}")
    if any(m.skeleton is not src and (m.skeleton.names != src.names or not np.array_equal(m.skeleton.offsets, src.offsets))
           or abs(m.fps - motion.fps) > 1e-9 for m, _ in items):
        raise ValidationError("retarget_many takes clips on one skeleton at one fps")
    lengths = [m.num_frames for m, _ in items]
    bounds = np.concatenate([[0], np.cumsum(lengths)])
    G, X = forward(src.parents, np.concatenate([m.rotations for m, _ in items]),
                   np.concatenate([m.local_translations() for m, _ in items]))   # rest frames are the world's
    T = int(bounds[-1])
    J = rig.num_joints
    jm = mapping.joints
    P_rest, Q_rest, src_rest, A, Q_aligned, scale, lift = _constants(rig, mapping, src)

    Qw = np.zeros((T, J, 4))
    done = np.zeros(J, dtype=bool)

    swings: list[tuple[int, str, int, np.ndarray]] = []   # (rig joint, source joint, rig child, wanted direction (T, 3))

    def bone_swing(j_rig: int, c_src: str, child_rig: int, want: np.ndarray) -> None:
        swings.append((j_rig, c_src, child_rig, want))
        done[j_rig] = True

    def solve_swings() -> None:
        """All queued bones at once: the source turn on the aligned rest, then the swing onto the wanted direction."""
        if not swings:
            return
        js = np.array([x[0] for x in swings])
        cs = np.array([si[x[1]] for x in swings])
        kids = np.array([x[2] for x in swings])
        want = np.stack([x[3] for x in swings], axis=1)                       # (T, K, 3)
        q0 = R.multiply(G[:, cs], Q_aligned[None, js])
        rest_dir = R.apply(A, P_rest[kids] - P_rest[js])                     # (K, 3)
        now = R.apply(G[:, cs], np.broadcast_to(rest_dir, (T,) + rest_dir.shape))
        # a zero-length bone (a joint on top of its child) takes the turn only
        zero = (np.linalg.norm(rest_dir, axis=-1) < 1e-6)[None] | (np.linalg.norm(want, axis=-1) < 1e-9)
        now = np.where(zero[..., None], want + (np.linalg.norm(want, axis=-1, keepdims=True) < 1e-9), now)
        want = np.where(zero[..., None], now, want)
        Qw[:, js] = R.multiply(R.between_vectors(now, want), q0)
        swings.clear()

    # hips: the source pelvis's turn, then the swing that puts the rig's hip line exactly along the source's
    # (the source's spine starts at LowerBack, a joint of its own: its direction is the spine's business)
    h = jm["Hips"]
    q0 = R.multiply(G[:, si["Hips"]], Q_aligned[None, h])
    a_rest = R.apply(A, P_rest[jm["LeftUpLeg"]] - P_rest[jm["RightUpLeg"]])
    a_now = R.apply(G[:, si["Hips"]], np.broadcast_to(a_rest, (T, 3)))
    a_want = X[:, si["LeftUpLeg"]] - X[:, si["RightUpLeg"]]
    Qw[:, h] = R.multiply(R.between_vectors(a_now, a_want), q0)
    done[h] = True
    spines = spine_joints(jm)

    # spine: the rig's hips..head path along the source's curve, by arc length (anchored at the necks)
    head = jm["Head"]
    path = [h, *spines, *([jm["Neck"]] if "Neck" in jm else []), head]
    src_curve = X[:, [si[n] for n in SOURCE_SPINE]]
    src_len = np.linalg.norm(np.diff(src_rest[[si[n] for n in SOURCE_SPINE]], axis=0), axis=-1)
    src_cum = np.concatenate([[0.0], np.cumsum(src_len)]) / src_len.sum()
    rig_len = np.linalg.norm(np.diff(P_rest[path], axis=0), axis=-1)
    rig_cum = np.concatenate([[0.0], np.cumsum(rig_len)]) / max(rig_len.sum(), 1e-12)
    if "Neck" in jm:   # piecewise: hips..neck base onto hips..Neck, neck base..head onto Neck..Head
        k = path.index(jm["Neck"])
        f_neck = src_cum[SOURCE_SPINE.index("Neck")]
        r_neck = rig_cum[k]
        rig_cum = np.where(np.arange(len(path)) <= k, rig_cum / max(r_neck, 1e-12) * f_neck,
                           f_neck + (rig_cum - r_neck) / max(1 - r_neck, 1e-12) * (1 - f_neck))
    pts = _polyline_points(src_curve, rig_cum, src_cum)            # (T, len(path), 3)
    # Each bone along its chord of the source curve, then the whole chain above the hips' own bone turned so that
    # the head lies where the source's does from the hips: the chords of a bent spine added up at the rig's bone
    # lengths swing a rig with a long chest bone's head 10-12 degrees off the source's (hips->head) where the capture
    # bends its thorax one way and its neck the other. (Positions relative to the hips, in the rig's metres.)
    chords = [pts[:, i + 1] - pts[:, i] for i in range(1, len(path) - 1)]
    first = R.apply(R.multiply(Qw[:, h], R.inverse(Q_rest[h])[None]), np.broadcast_to(P_rest[path[1]] - P_rest[h], (T, 3)))
    head_at = first + sum(rig_len[i] * c / np.maximum(np.linalg.norm(c, axis=-1, keepdims=True), 1e-12)
                          for i, c in enumerate(chords, start=1))
    size = rig_len.sum() / np.maximum(np.linalg.norm(np.diff(pts, axis=1), axis=-1).sum(axis=1), 1e-12)   # (T,)
    turn = R.between_vectors(head_at - first, size[:, None] * (pts[:, -1] - pts[:, 0]) - first)
    for i, chord in enumerate(chords, start=1):
        seg = int(np.clip(np.searchsorted(src_cum, rig_cum[i], side="right") - 1, 0, len(SOURCE_SPINE_TWIST) - 1))
        bone_swing(path[i], SOURCE_SPINE_TWIST[seg], path[i + 1], R.apply(turn, chord))
    # the head: the source head's turn
    Qw[:, head] = R.multiply(G[:, si["Head"]], Q_aligned[None, head])
    done[head] = True

    # limbs
    for c, child in LIMB_AIMS:
        if c in jm and child in jm:
            bone_swing(jm[c], c, jm[child], X[:, si[child]] - X[:, si[c]])
    solve_swings()
    # the hands: the source's wrist turn (hand relative to forearm), expressed in the rig's forearm frame as it stands
    # in the source's rest pose, on top of the rig's own rest wrist. (The source hand's world turn on the rig's rest
    # hand, as the toes take it, bent an A-pose rig's wrists by its arm angle, 34-40 degrees, on every frame.)
    for side in ("Left", "Right"):
        fa, hand = side + "ForeArm", side + "Hand"
        if fa in jm and hand in jm and done[jm[fa]]:
            j_fa, j_hand = jm[fa], jm[hand]
            swing = R.between_vectors(R.apply(A, P_rest[j_hand] - P_rest[j_fa]), src_rest[si[hand]] - src_rest[si[fa]])
            frame = R.multiply(swing, Q_aligned[j_fa])                            # the rig's forearm in the source's rest
            turn = R.multiply(R.inverse(G[:, si[fa]]), G[:, si[hand]])          # (T, 4) the source's wrist
            in_rig = R.multiply(R.multiply(R.inverse(frame)[None], turn), frame[None])
            Qw[:, j_hand] = R.multiply(R.multiply(Qw[:, j_fa], in_rig), R.multiply(R.inverse(Q_rest[j_fa]), Q_rest[j_hand])[None])
            done[j_hand] = True
    for c in ("LeftToeBase", "RightToeBase", "LeftHand", "RightHand", "LeftFoot", "RightFoot"):
        if c in jm and not done[jm[c]]:
            Qw[:, jm[c]] = R.multiply(G[:, si[c]], Q_aligned[None, jm[c]])
            done[jm[c]] = True

    # the source's foot contacts (given, or detected), cleaned as the export's own foot cleanup does
    from motiongen.ik import IKConfig
    from motiongen.ik.feet import given_contacts

    feet_src = X[:, [si[n] for n in FOOT_JOINTS]]
    per_clip = []
    for (m, c), a, b in zip(items, bounds[:-1], bounds[1:]):
        c = _detect_contacts(feet_src[a:b], m.fps) if c is None else np.asarray(c, dtype=bool)
        if c.shape != (b - a, 4):
            raise ValidationError(f"contacts must have shape ({b - a}, 4), got {c.shape}")
        # where the source itself stays put: contacts that wander more than RIG_CONTACT_DRIFT_M are split, short ones
        # dropped, so a pin never drags the rig's foot after a sliding source. (Looser than the export's own 2 cm: a
        # split gives two holds back to back, each the mean of the rig's own path over its part, and a rig of other
        # proportions, whose planted ankle drifts more than the source's as its knees bend, stepped 5 cm in a frame.)
        per_clip.append(given_contacts(c, feet_src[a:b], replace(IKConfig(), contact_max_drift_m=RIG_CONTACT_DRIFT_M)))
    contacts_all = np.concatenate(per_clip)
    # a foot that is down lies level on the floor: its turn keeps the source's direction (pitch and heading) but
    # not the source's roll about the foot's length, which IK cannot observe and which would dip a sole's edge
    # into the floor (faded in and out around the contacts)
    down = np.where(contacts_all[:, [0, 2]] | contacts_all[:, [1, 3]], 0.0, np.nan)
    _, level_w = floor_ramp(down, np.zeros_like(down), pin_blend_frames(blend_s, motion.fps), bounds)
    # the source foot's pitch from its flat foot on the floor: that of its ankle->toe line, the foot as IK sees it
    # (source_foot_pitch)
    pitch = {side: _flat_relative_pitch(source_foot_pitch(X[:, si[side + "ToeBase"]] - X[:, si[side + "Foot"]],
                                                          src_rest[si[side + "ToeBase"]] - src_rest[si[side + "Foot"]]),
                                        contacts_all[:, [2 * k, 2 * k + 1]], bounds)
             for k, side in enumerate(("Left", "Right"))}
    # flat: heel and toe both on the floor (in contact and at their planted heights: a heel still "in contact"
    # but rising is a foot rolling onto its ball, not a flat one)
    flat = on_floor_frames(feet_src, contacts_all, 0) & on_floor_frames(feet_src, contacts_all, 1)
    # heel and toe both in contact (heights aside): the foot does not turn about the vertical. (A generated clip's
    # planted foot may yaw 35 degrees about a point of its own while its ankle slides; the rig's ankle is pinned, so
    # following that yaw swept its ball 5 cm over the floor: 0.5 m/s against the source's 0.08.)
    both = contacts_all[:, [0, 2]] & contacts_all[:, [1, 3]]
    _level_feet(rig, jm, Qw, level_w, pitch, flat, pin_blend_frames(blend_s, motion.fps), bounds, both)

    # local rotations; unmapped joints keep their rest rotation relative to their parent
    above_q = decompose(rig.above)[1]
    local = np.zeros((T, J, 4))
    for level in depth_levels(rig):                       # joints of one depth together: parents are done
        par = rig.parents[level]
        parent_w = np.where((par < 0)[None, :, None], above_q, Qw[:, np.maximum(par, 0)])
        mapped = done[level]
        if mapped.any():
            js = level[mapped]
            local[:, js] = R.multiply(R.inverse(parent_w[:, mapped]), Qw[:, js])
        if (~mapped).any():
            js = level[~mapped]
            local[:, js] = np.broadcast_to(rig.rest_q[js], (T, len(js), 4))
            Qw[:, js] = R.multiply(parent_w[:, ~mapped], local[:, js])

    # root path: the hips where the scaled source's are
    trans = np.broadcast_to(rig.rest_t, (T, J, 3)).copy()
    root = int(np.nonzero(rig.parents < 0)[0][0])
    hips_target = scale * X[:, si["Hips"]] + np.array([0.0, lift, 0.0])
    moving = [root] if root == h else [root, h]
    scales = world_scales(rig)

    def place(hips_target):
        if root == h:
            trans[:, root] = _to_parent_frame(rig.above, hips_target)
            return
        # a root above the hips follows them on the floor; the hips' translation (in their parent's frame) does the rest
        root_w = fk_positions(rig, Qw, trans, scales)[:, root]
        target_root = root_w.copy()
        target_root[:, [0, 2]] = hips_target[:, [0, 2]]
        trans[:, root] = _to_parent_frame(rig.above, target_root)
        parent = int(rig.parents[h])
        P_parent = fk_positions(rig, Qw, trans, scales)[:, parent]
        trans[:, h] = R.apply(R.inverse(Qw[:, parent]), hips_target - P_parent) / scales[parent]

    place(hips_target)
    # Height: the rig's hip joints (thighs) where the scaled source's are above its planted ankle height, put
    # over the rig's rest ankle height, so that legs with the source's directions put the ankles where the
    # source's are. (Placing the pelvis joint instead would carry the rest poses' own leg geometry along: CMU's
    # rest legs are splayed, a game rig's straight, and its hip joints may sit above its pelvis joint.)
    thighs = [jm["LeftUpLeg"], jm["RightUpLeg"]]
    P_now = fk_positions(rig, Qw, trans, scales)
    thigh_offset = P_now[:, thighs, 1].mean(axis=1) - P_now[:, h, 1]                    # (T,) rig hips -> thighs
    planted_ankle = IKConfig().planted_height_m[0]
    src_thighs = X[:, [si["LeftUpLeg"], si["RightUpLeg"]], 1].mean(axis=1)
    rest_ankle = P_rest[[jm["LeftFoot"], jm["RightFoot"]], 1].mean()
    hips_target = hips_target.copy()
    hips_target[:, 1] = rest_ankle + scale * (src_thighs - planted_ankle) - thigh_offset
    place(hips_target)
    # The body over its planted feet: the scaled source path puts a rig of other proportions (hip width, thigh to
    # shin) with its stance ankles drifting a few centimetres over a contact; moving the hips by the drift (smoothed)
    # lets the legs keep the source's directions where pinning the ankles alone would bend them.
    # Where the source has a heel (ankle) or toe on the floor, the rig's is at its rest height plus the source's
    # offset from its planted height, scaled down for a smaller rig but never up (a planted foot's centimetre of
    # noise is no bigger on a bigger character): the transferred leg directions alone leave the rig's foot up
    # to 2 cm off the floor, its proportions not being the source's. (T, 2) m per joint, NaN off the floor.
    planted = IKConfig().planted_height_m
    shrink = min(float(scale), 1.0)
    toe_rest = np.array([P_rest[jm[f"{s}ToeBase"], 1] if f"{s}ToeBase" in jm else np.nan for s in ("Left", "Right")])
    ankle_rest = P_rest[[jm["LeftFoot"], jm["RightFoot"]], 1]
    ankle_heights, toe_heights = (
        np.where(on_floor_frames(feet_src, contacts_all, i),
                 rest[None] + shrink * np.maximum(feet_src[:, [i, 2 + i], 1] - planted[i], 0.0), np.nan)
        for i, rest in ((0, ankle_rest), (1, toe_rest)))
    ankles = fk_positions(rig, Qw, trans, scales)[:, [jm["LeftFoot"], jm["RightFoot"]]]
    # ... and up and down: a rig whose thigh-to-shin ratio is not the source's puts a bent leg's ankle higher or
    # lower than the source's (a crouch, a landing); the hips take the difference so the legs keep their directions
    shift = _stance_shift(ankles, contacts_all[:, [0, 2]], bounds, motion.fps, ankle_heights)
    place(hips_target + shift)   # (every clip takes the same steps: its bits must not depend on its batch)
    anim = RigAnimation(rig, local, trans, motion.fps, tuple(moving), motion.name, {})

    # planted feet: two-bone IK of the rig's legs onto the scaled source ankles
    _plant_feet(anim, Qw, scales, jm, contacts_all, pin_blend_frames(blend_s, motion.fps), bounds, toe_heights, ankle_heights,
                scale * feet_src[:, [1, 3]], scale * feet_src[:, [0, 2]],
                np.stack([np.stack([X[:, si[s + "Leg"]] - X[:, si[s + "UpLeg"]], X[:, si[s + "Foot"]] - X[:, si[s + "Leg"]]], axis=1)
                          for s in ("Left", "Right")], axis=1))
    meta = {"scale": float(scale), "lift_m": float(lift), "mapping": mapping.names(rig)}
    return [RigAnimation(rig, anim.rotations[a:b], anim.translations[a:b], m.fps, tuple(moving), m.name, dict(meta))
            for (m, _), a, b in zip(items, bounds[:-1], bounds[1:])]


def on_floor_frames(feet: np.ndarray, contacts: np.ndarray, joint: int) -> np.ndarray:
    """(T, 2) bool, left and right: the frames where the source has foot joint ``joint`` (0 ankle, 1 toe) on the
    floor — in contact and within :data:`FLOOR_TOLERANCE_M` of its planted height. ``feet`` (T, 4, 3) and
    ``contacts`` (T, 4) in FOOT_JOINTS order (left ankle, left toe, right ankle, right toe)."""
    from motiongen.ik import IKConfig

    cols = [joint, 2 + joint]
    planted = IKConfig().planted_height_m[joint]
    return contacts[:, cols] & (np.abs(feet[:, cols, 1] - planted) <= FLOOR_TOLERANCE_M)


def pin_blend_frames(blend_s: float, fps: float) -> int:
    """Frames over which pins and floor corrections blend in and out (at least one)."""
    return max(1, int(round(blend_s * fps)))


def _affine(M: np.ndarray, p: np.ndarray) -> np.ndarray:
    """M (4, 4) applied to points p (..., 3), written out elementwise: unlike a BLAS product, the result
    of a frame does not depend on how many frames are transformed together."""
    return p[..., 0:1] * M[:3, 0] + p[..., 1:2] * M[:3, 1] + p[..., 2:3] * M[:3, 2] + M[:3, 3]


def _to_parent_frame(above: np.ndarray, p_world: np.ndarray) -> np.ndarray:
    return _affine(np.linalg.inv(above), p_world)


def _detect_contacts(feet: np.ndarray, fps: float) -> np.ndarray:
    from motiongen.ik import IKConfig
    from motiongen.ik.feet import detect_contacts

    cfg = IKConfig()
    h_ankle, h_toe = cfg.contact_height_m
    return detect_contacts(feet, fps, [h_ankle, h_toe, h_ankle, h_toe], cfg.contact_speed_mps, cfg.contact_hysteresis,
                           cfg.contact_min_frames, cfg.contact_max_drift_m, int(round(cfg.contact_smooth_s * fps / 2)))


def floor_ramp(heights: np.ndarray, current: np.ndarray, blend: int, bounds: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Height targets (T, K) m for foot joints at ``current`` heights (T, K) that must be on the floor at
    ``heights`` (T, K; NaN where they need not): exactly ``heights`` on every such frame (a planted foot's
    first and last frames included), and on the ``blend`` frames before and after, the nearest such frame's
    correction (its target minus its current height) fading linearly to 0, so the foot meets and leaves
    the transferred motion without a pop. Returns (targets, weights (T, K): 1 on the floor, the fade
    around it, 0 elsewhere). Fades never cross the clips' ``bounds``."""
    T, K = heights.shape
    on = np.isfinite(heights)
    weights = np.zeros((T, K))
    targets = np.array(current, dtype=np.float64, copy=True)
    for a, b in zip(bounds[:-1], bounds[1:]):
        o = on[a:b]
        if not o.any():
            continue
        t = np.arange(b - a)[:, None]
        last = np.maximum.accumulate(np.where(o, t, -(1 << 30)), axis=0)                 # latest on-frame <= t
        nxt = np.flip(np.minimum.accumulate(np.flip(np.where(o, t, 1 << 30), axis=0), axis=0), axis=0)   # next >= t
        near = np.clip(np.where(t - last <= nxt - t, last, nxt), 0, b - a - 1)
        cols = np.broadcast_to(np.arange(K), o.shape)
        # a column with no planted frame in this clip has no correction (its "nearest" is a clamped sentinel)
        w = np.where(o[near, cols], np.clip(1.0 - np.abs(near - t) / float(blend + 1), 0.0, 1.0), 0.0)
        delta = np.nan_to_num(heights[a:b][near, cols] - current[a:b][near, cols])
        weights[a:b] = w
        targets[a:b] = current[a:b] + w * delta
    return targets, weights


def _reach_drop(reach: np.ndarray, length: np.ndarray, active: np.ndarray, blend: int, bounds: np.ndarray) -> np.ndarray:
    """(T,) m the hips must come down so that every active leg (``active`` (T, 2)) reaches its target:
    ``reach`` (T, 2, 3) hip-to-target vectors, ``length`` (2,) the legs' reach. Where a target lies beyond
    a leg's reach below the hip, the drop is what brings it within; spread over ``blend`` frames either
    side (a running maximum, then a mean of the same width, which never falls below the need) so the body
    eases down and up instead of stepping."""
    horizontal = reach[..., 0] ** 2 + reach[..., 2] ** 2
    room = np.sqrt(np.maximum(length[None, :] ** 2 - horizontal, 0.0))
    need = np.where(active & (horizontal < length[None, :] ** 2), np.maximum(-reach[..., 1] - room, 0.0), 0.0).max(axis=1)
    return _eased_need(need, blend, bounds)


def _eased_need(need: np.ndarray, blend: int, bounds: np.ndarray) -> np.ndarray:
    """(T,) a per-frame need (m, ≥ 0) spread over ``blend`` frames either side, per clip: a running maximum, then a
    mean of the same width, which never falls below the need, so the body eases into and out of it."""
    out = np.zeros_like(need)
    for a, b in zip(bounds[:-1], bounds[1:]):
        x = need[a:b]
        if not x.any():
            continue
        pad = np.pad(x, blend)
        widest = np.max(np.stack([pad[k:k + len(x)] for k in range(2 * blend + 1)]), axis=0)
        pad = np.pad(widest, blend)
        out[a:b] = np.mean(np.stack([pad[k:k + len(x)] for k in range(2 * blend + 1)]), axis=0)
    return out


def _affine_vector(M: np.ndarray, v: np.ndarray) -> np.ndarray:
    """The linear part of M (4, 4) applied to vectors v (..., 3), elementwise (see :func:`_affine`)."""
    return v[..., 0:1] * M[:3, 0] + v[..., 1:2] * M[:3, 1] + v[..., 2:3] * M[:3, 2]


def _plant_feet(anim: RigAnimation, Qw: np.ndarray, scales: np.ndarray, jm, contacts: np.ndarray, blend: int,
                bounds: np.ndarray, toe_heights: np.ndarray, ankle_heights: np.ndarray, src_ball: np.ndarray,
                src_ankle: np.ndarray, source_legs: np.ndarray) -> None:
    """Pin each planted ankle at its mean floor position (x, z) over the contact (two-bone IK of thigh and shin, the
    knee in the transferred bend plane; the foot keeps its world turn), ramped in and out over ``blend``
    frames inside the contact: the legs' directions change only as much as stopping the slide needs.
    Where the source's heel is down (``ankle_heights`` (T, 2) m, NaN elsewhere), the ankle is put at that
    height on every such frame (:func:`floor_ramp`); where a leg cannot reach its target the body comes
    down as far as needed (:func:`_reach_drop`). Both legs at once, every frame (weight 0 leaves a frame
    as it is). ``Qw`` (T, J, 4): world rotations; ``src_ball`` (T, 2, 3) m: the source's balls (toe joints), scaled
    to the rig; ``src_ankle`` (T, 2, 3) m: the source's ankles, scaled; ``source_legs`` (T, 2, 2, 3): the source's thigh and shin directions (left, right; world);
    ``bounds``: the clips' first frames and the end (contacts and signs never run across clips).
    Where the heel is up and the ball down (push-off), the foot keeps the source's pitch about its held ball and the
    ankle follows from the rig's own foot, as far as :data:`PUSH_OFF_BEND_DEG` lets the leg go."""
    rig = anim.rig
    P_rest = rig.rest_positions()
    ups = np.array([jm["LeftUpLeg"], jm["RightUpLeg"]])
    legs = np.array([jm["LeftLeg"], jm["RightLeg"]])
    feet = np.array([jm["LeftFoot"], jm["RightFoot"]])
    ankle_contact = contacts[:, [0, 2]]    # the ankles' own contacts (heel down); a toe-only contact rolls the ankle
    # No shortcut for a batch without contacts: a clip's bits must not depend on the clips it is solved with
    # (retarget_many), so every frame takes the same path and frames of weight 0 are left exactly as they are.
    P_all = fk_positions(rig, Qw, anim.translations, scales)
    hip, knee, ankle = P_all[:, ups], P_all[:, legs], P_all[:, feet]            # (T, 2, 3)
    # Over each heel contact the ankle is held at its mean floor position on every frame of the contact, the
    # correction fading in and out over ``blend`` frames around it (:func:`floor_ramp`): a ramp inside the
    # contact would let the rig's foot slide on its first and last frames, where its proportions put its free
    # path elsewhere than the source's.
    target = ankle.copy()
    hold = _contact_means(ankle, ankle_contact, bounds)                        # (T, 2, 3), NaN off contacts
    target[..., 0], w = floor_ramp(hold[..., 0], ankle[..., 0], blend, bounds)
    target[..., 2], _ = floor_ramp(hold[..., 2], ankle[..., 2], blend, bounds)
    w = np.where(w > 0, 1.0, 0.0)   # the fade is in the targets: solve those frames fully
    # pinned over the floor; the height stays the transferred one (a heel that rises, rises) except where the
    # source's heel is down: there it is ``ankle_heights`` (T, 2) m, faded in and out around those frames
    target[..., 1], wh = floor_ramp(ankle_heights, ankle[..., 1], blend, bounds)
    w = np.where(wh > 0, 1.0, w)   # the fade is in the target already: solve those frames fully (a linear fade)
    toes = np.array([jm["LeftToeBase"], jm["RightToeBase"]]) if ("LeftToeBase" in jm and "RightToeBase" in jm) else None
    l1 = np.linalg.norm(P_rest[legs] - P_rest[ups], axis=-1)                   # (2,) thigh and shin lengths, m
    l2 = np.linalg.norm(P_rest[feet] - P_rest[legs], axis=-1)
    if toes is not None:
        # The ball of the foot: the foot's rest ankle->ball vector carried by the foot's world turn (the foot keeps
        # the source's turn, measured from each skeleton's own flat foot). While the heel is up and the ball down
        # (push-off), the ball is held where the flat foot put it, and the ankle goes where the held ball and the
        # foot's turn put it: the ball does not slide and the heel rises without a pop.
        Q_rest = _world_rotations(rig)
        foot_vec = R.apply(R.multiply(Qw[:, feet], R.inverse(Q_rest[feet])[None]), np.broadcast_to(P_rest[toes] - P_rest[feet], ankle.shape))
        # the heel is "down" where the source's ankle is on the floor (finite height target), not merely in contact
        ball_t, ball_w = _ball_targets(target + foot_vec, ankle + foot_vec, w, np.isfinite(ankle_heights), contacts[:, [1, 3]],
                                       toe_heights, blend, bounds, src_ball)
        ball_t, ball_w = _fill_short_gaps(ball_t, ball_w, bounds, BALL_GAP_FRAMES)
        held = ball_w > 0
        # Push-off: the foot keeps the source's pitch, measured from each skeleton's own flat foot (set by _level_feet,
        # kept by the leg IK), and pivots on the held ball: the ankle goes where the rig's own foot puts it from the
        # ball (ball - foot vector), not where the source's heel height does. A rig foot shorter, longer or steeper at
        # rest than the scaled source's would otherwise pitch by whatever angle bridges the heel height (Rigify's run:
        # -55 degrees against the source's -26). The leg takes that move only while its thigh and shin stay within
        # PUSH_OFF_BEND_DEG of the source's directions (or as far off as they are already); what it cannot take, the
        # foot's pitch gives (the foot is aimed at the ball from wherever the ankle got, after the leg IK).
        # (The move starts from the ankle's target as the pins and floor heights set it, not from the transferred ankle:
        # a share of the move then leaves the ankle where the pin has it, and the heel coming down mid-contact does not
        # step from one to the other — 3 cm in a frame on a synthetic rig's jump.)
        pull = (ball_t - foot_vec) - target
        rows = np.nonzero(held.any(axis=1))[0]          # the bisection only where a ball is held (elementwise: the
        share = np.ones(held.shape)                     # frames' bits do not depend on which others are solved)
        share[rows] = _pull_within_bend(hip[rows], knee[rows], target[rows], pull[rows], l1, l2, source_legs[rows],
                                        np.radians(PUSH_OFF_BEND_DEG))
        pull = pull * share[..., None]
        # While the source's heel is still in contact (rising), the rig's ankle leaves its pin along the floor no
        # further than the source's ankle leaves its own mean place over the contact: the ankle skates no more than
        # the source's. (A jump's shuffling ball drifts the held ball 6 cm; the pinned ankle stepped back 3 cm in a
        # frame when the heel came down again: 1.31x the source's ankle speed on a synthetic rig.)
        # What the rig's own foot needs (the ankle over the ball as the heel rises, the ball held without drift) is
        # allowed on top: a foot steeper or longer at rest than the source's must move its ankle further.
        still_ball, _ = _ball_targets(target + foot_vec, ankle + foot_vec, w, np.isfinite(ankle_heights), contacts[:, [1, 3]],
                                      toe_heights, blend, bounds, np.zeros_like(src_ball))
        own = np.linalg.norm(((still_ball - foot_vec) - target)[..., [0, 2]], axis=-1)
        src_off = src_ankle - _contact_means(src_ankle, ankle_contact, bounds)
        room = own + np.linalg.norm(np.nan_to_num(src_off[..., [0, 2]]), axis=-1)
        along = np.linalg.norm(pull[..., [0, 2]], axis=-1)
        cut = np.where(ankle_contact, np.minimum(1.0, room / np.maximum(along, 1e-12)), 1.0)
        pull = pull * np.stack([cut, np.ones_like(cut), cut], axis=-1)
        target = np.where(held[..., None], target + pull, target)
        w = np.where(held, ball_w, w)
    drop = _reach_drop(target - hip, (l1 + l2) * (1 - 1e-4), w > 0, blend, bounds)
    if drop.any():
        # a leg too short for its planted foot (a heel strike on a straight leg, other proportions): the body
        # comes down by the few millimetres it needs instead of the foot floating — at the hips (a separate root
        # above them stays on the floor), only on the frames that need it (+0.0 elsewhere could turn a -0.0 and
        # break the bit-identity of retarget_many with retarget)
        _raise_hips(anim, Qw, scales, jm["Hips"], -drop)
        down = drop[:, None, None] * np.array([0.0, 1.0, 0.0])
        hip, knee, ankle = hip - down, knee - down, ankle - down     # the legs as they are now (targets stay)
    _leg_ik(anim, Qw, ups, legs, feet, hip, knee, ankle, target, w, l1, l2)
    if toes is not None:
        _aim_feet(anim, Qw, scales, ups, legs, feet, toes, ball_t, ball_w)
    if toes is not None:
        _bend_toes(anim, Qw, scales, feet, toes)
    # heel strike and the frames before it: the source's toe not in contact (by contact alone: a generated heel
    # strike's ankle may sit more than FLOOR_TOLERANCE_M under its planted height)
    strike = ~contacts[:, [1, 3]]
    _keep_soles_up(anim, Qw, scales, jm, ups, legs, feet, toes, l1, l2, bounds, strike)
    rot = R.normalize(anim.rotations)
    for a, b in zip(bounds[:-1], bounds[1:]):
        rot[a:b] = R.make_continuous(rot[a:b], axis=0)
    anim.rotations = rot


def _pitch(v: np.ndarray) -> np.ndarray:
    """Elevation (radians) of vectors (..., 3) above the floor plane."""
    return np.arctan2(v[..., 1], np.linalg.norm(v[..., [0, 2]], axis=-1))


def foot_pitch(turn: np.ndarray, rest_foot: np.ndarray) -> np.ndarray:
    """(...,) radians, toe up positive: how far a foot is turned about its own lateral axis from its rest — the
    elevation of its rest heading (the horizontal part of ``rest_foot`` (3,), its rest ankle->toe vector) carried by
    ``turn`` (..., 4) xyzw, the foot's world rotation from its rest. Yaw and roll about the foot's length leave it
    unchanged. The elevation of the ankle->toe line itself is not this: it folds where that line passes the
    vertical, so on a rig whose toe joint lies far below its ankle (CesiumMan's, at -64 degrees) a heel raised by
    more than 26 degrees read as less, and pointed back the other way."""
    h = np.array([rest_foot[0], 0.0, rest_foot[2]], dtype=np.float64)
    n = float(np.linalg.norm(h))
    if n < 1e-9:
        raise ValidationError("a foot whose toe joint lies straight below its ankle has no heading to pitch")
    return _pitch(R.apply(turn, np.broadcast_to(h / n, turn.shape[:-1] + (3,))))


#: how far (m) the source's foot may wander over one contact before it counts as two (see retarget_many)
RIG_CONTACT_DRIFT_M = 0.05

#: seconds over which the stance shift of the hips (:func:`_stance_shift`) is smoothed
STANCE_SMOOTH_S = 0.2


def _stance_shift(ankles: np.ndarray, heel: np.ndarray, bounds: np.ndarray, fps: float,
                  heights: np.ndarray | None = None) -> np.ndarray:
    """(T, 3) m: how far to move the hips so that the planted ankles (``ankles`` (T, 2, 3), ``heel`` (T, 2) their
    contacts) stay where they are on average over each contact — the mean over the planted feet of (contact mean
    - ankle), interpolated between contacts, smoothed over :data:`STANCE_SMOOTH_S`; per clip. With ``heights``
    (T, 2) m (the ankles' floor heights where the heel is down, NaN elsewhere) the shift is vertical too: the mean
    over the feet down of (height - ankle height), downwards only; without, it is horizontal only."""
    hold = _contact_means(ankles, heel, bounds)
    err = np.where(heel[..., None], hold - ankles, np.nan)
    err[..., 1] = np.nan if heights is None else heights - ankles[..., 1]
    out = np.zeros((len(ankles), 3))
    half = max(1, int(round(STANCE_SMOOTH_S * fps / 2)))
    for a, b in zip(bounds[:-1], bounds[1:]):
        e = err[a:b]
        t = np.arange(b - a)
        for d in (0, 1, 2):
            n = np.sum(np.isfinite(e[..., d]), axis=1)
            have = n > 0
            if not have.any():
                continue
            mean = np.nansum(np.nan_to_num(e[..., d], nan=0.0), axis=1) / np.maximum(n, 1)
            filled = np.interp(t, t[have], mean[have])
            pad = np.pad(filled, half, mode="edge")
            out[a:b, d] = np.convolve(pad, np.ones(2 * half + 1) / (2 * half + 1), mode="valid")
    # the body may come down to its planted ankles, never up: raised hips would lift a foot on its toes (push-off)
    # off the floor, where the heel heights say nothing
    out[:, 1] = np.minimum(out[:, 1], 0.0)
    return out


def _contact_means(x: np.ndarray, contact: np.ndarray, bounds: np.ndarray) -> np.ndarray:
    """(T, K, D): on each frame of a contact run (``contact`` (T, K)), the mean of ``x`` (T, K, D) over that run;
    NaN off contacts. Runs never cross the clips' ``bounds``."""
    from motiongen.ik.feet import runs

    out = np.full(x.shape, np.nan)
    for a, b in zip(bounds[:-1], bounds[1:]):
        for k in range(contact.shape[1]):
            starts, ends = runs(contact[a:b, k])
            for s0, e0 in zip(starts + a, ends + a):
                out[s0:e0 + 1, k] = x[s0:e0 + 1, k].mean(axis=0)
    return out


def source_foot_pitch(foot: np.ndarray, rest_foot: np.ndarray) -> np.ndarray:
    """(T,) radians, toe up positive: the source foot's pitch from its rest — the elevation of its ankle->toe line
    ``foot`` (T, 3) less that of its rest line ``rest_foot`` (3,). On the export skeleton the foot is that line
    (IK aims the foot at the toe; its roll is not observed), and it rests 20 degrees down, so the line's angle
    does not fold at the vertical within any pitch a foot takes (it would past 70 degrees toe-down); the
    rotation-based :func:`foot_pitch` is for rigs, whose feet the solver turns without roll."""
    return _pitch(foot) - _pitch(rest_foot)


def _flat_relative_pitch(p: np.ndarray, contacts: np.ndarray, bounds: np.ndarray) -> np.ndarray:
    """(T,) radians: the source foot's pitch from its rest (``p`` (T,), :func:`foot_pitch`) against the pitch it has
    lying flat — per clip, its median over the frames with heel and toe both down (``contacts`` (T, 2)), else its
    rest (0). The source's rest foot is not exactly its flat foot (CMU's planted feet sit a few degrees more
    toe-down than the mean skeleton's rest), and a flat source foot must give a flat rig foot."""
    out = np.empty_like(p)
    for a, b in zip(bounds[:-1], bounds[1:]):
        flat = contacts[a:b, 0] & contacts[a:b, 1]
        out[a:b] = p[a:b] - (float(np.median(p[a:b][flat])) if flat.any() else 0.0)
    return out


def _level_feet(rig: Rig, jm: dict[str, int], Qw: np.ndarray, weight: np.ndarray, pitch: dict[str, np.ndarray],
                flat: np.ndarray | None = None, blend: int = 2, bounds: np.ndarray | None = None,
                planted: np.ndarray | None = None) -> None:
    """Level each foot that is down (``weight`` (T, 2): 1 while it is, faded around; ``Qw`` (T, J, 4) world
    rotations, in place): the foot's turn from its rest becomes a turn about the vertical (the heading of its
    turned rest heading) and then a turn about its own lateral axis by the source foot's pitch from its flat foot
    (``pitch[side]`` (T,) radians, :func:`foot_pitch`), its lateral axis horizontal, as at rest — no roll about
    the foot's length, which IK cannot observe and which would dip a sole's edge into the floor. Measured from
    each skeleton's own flat foot, a flat source foot is a flat rig foot whatever the two rests' pitches. (Built
    from the rest heading, not the ankle->toe line: that line passes the vertical on a rig whose toe joint lies
    far below its ankle — CesiumMan's, 64 degrees down — and a level frame built on it turned the foot round.)
    The toe (at its rest bend) turns with it.
    ``flat`` (T, 2) bool: heel and toe on the floor — the foot's pitch is its rest pitch and its heading held;
    ``planted`` (T, 2) bool: heel and toe in contact — the heading is held (the pitch may still roll onto the ball)."""
    P_rest = rig.rest_positions()
    Q_rest = _world_rotations(rig)
    up = np.array([0.0, 1.0, 0.0])

    def frame(h, p):   # (..., 3, 3) columns: forward, lateral (horizontal), up of a foot of heading h, pitch p
        lat = np.cross(np.broadcast_to(up, h.shape), h)
        lat = lat / np.maximum(np.linalg.norm(lat, axis=-1, keepdims=True), 1e-12)
        f = h * np.cos(p)[..., None] + np.sin(p)[..., None] * up
        return np.stack([f, lat, np.cross(f, lat)], axis=-1)

    for k, side in enumerate(("Left", "Right")):
        foot, toe = jm[side + "Foot"], jm.get(side + "ToeBase")
        if toe is None or not (weight[:, k] > 0).any():
            continue
        u_rest = P_rest[toe] - P_rest[foot]
        h_rest = np.array([u_rest[0], 0.0, u_rest[2]]) / max(float(np.hypot(u_rest[0], u_rest[2])), 1e-12)
        turn = R.multiply(Qw[:, foot], R.inverse(Q_rest[foot])[None])                   # (T, 4) the foot's turn from rest
        # the heading: that of the turned ankle->toe line (the foot as the source's turn carries it), pointed the way
        # the turned rest heading faces — a steep rest line (CesiumMan's) turned past the vertical points backwards
        u = R.apply(turn, np.broadcast_to(u_rest, (len(turn), 3)))
        h = R.apply(turn, np.broadcast_to(h_rest, (len(turn), 3)))
        back = (u[:, 0] * h[:, 0] + u[:, 2] * h[:, 2]) < 0
        u[back] = -u[back]
        psi = np.arctan2(u[:, 0], u[:, 2])                                              # heading about +Y
        # unwrapped clip by clip: across a batch the turns of the clips before would add 2*pi*k to this clip's
        # headings, and its bits would depend on the clips it is solved with
        for a, b in zip(*(((0,), (len(psi),)) if bounds is None else (bounds[:-1], bounds[1:]))):
            psi[a:b] = np.unwrap(psi[a:b])
        p = np.array(pitch[side], dtype=np.float64, copy=True)                         # from the rest (flat) foot
        if flat is not None:
            # flat on the floor (heel and toe down): the foot does not turn at all — its heading held at its mean
            # over the contact (over the whole stretch with heel and toe in contact, where ``planted`` is given), its
            # pitch its rest pitch — so neither heel nor ball slides; faded in and out
            still = flat[:, k] if planted is None else planted[:, k] | flat[:, k]
            hold = _contact_means(psi[:, None, None], still[:, None], bounds)[:, 0, 0]
            psi, _ = floor_ramp(hold[:, None], psi[:, None], blend, bounds)
            psi = psi[:, 0]
            p, _ = floor_ramp(np.where(flat[:, k], 0.0, np.nan)[:, None], p[:, None], blend, bounds)
            p = p[:, 0]
        heading = np.stack([np.sin(psi), np.zeros_like(psi), np.cos(psi)], axis=-1)
        level = R.from_matrix(frame(heading, p) @ np.swapaxes(frame(h_rest, np.zeros(())), -1, -2))   # the level turn
        level = R.multiply(level, Q_rest[foot][None])
        w = weight[:, k]
        new = np.where((w > 0)[:, None], R.slerp(Qw[:, foot], level, w), Qw[:, foot])
        toe_turn = R.multiply(new, R.inverse(Qw[:, foot]))
        Qw[:, toe] = np.where((w > 0)[:, None], R.multiply(toe_turn, Qw[:, toe]), Qw[:, toe])
        Qw[:, foot] = new


#: a held ball let go for at most this many frames between two holds is held through them (:func:`_fill_short_gaps`;
#: 2 filled a boxer's shuffles too, and their balls skated 1.2x the source's)
BALL_GAP_FRAMES = 1


def _fill_short_gaps(targets: np.ndarray, weights: np.ndarray, bounds: np.ndarray, max_gap: int) -> tuple[np.ndarray, np.ndarray]:
    """Targets (T, K, 3) and weights (T, K) of holds with every gap of at most ``max_gap`` frames between two held
    frames (weight > 0) of one clip filled: the weight the lower of its two sides', the target linear between them.
    A heel hovering at its floor tolerance (8.8-9.1 cm against 8.9) flips "heel down" every frame, and the foot
    aimed at its held ball on one frame and not the next popped the ball 4 cm out and back (a jump on the superhero)."""
    t_out, w_out = np.array(targets, copy=True), np.array(weights, copy=True)
    for a, b in zip(bounds[:-1], bounds[1:]):
        for k in range(weights.shape[1]):
            on = np.nonzero(weights[a:b, k] > 0)[0]
            for i0, i1 in zip(on[:-1], on[1:]):
                if 1 < i1 - i0 <= max_gap + 1:
                    f0, f1 = a + i0, a + i1
                    u = (np.arange(f0 + 1, f1) - f0)[:, None] / float(f1 - f0)
                    t_out[f0 + 1:f1, k] = (1.0 - u) * targets[f0, k] + u * targets[f1, k]
                    w_out[f0 + 1:f1, k] = min(weights[f0, k], weights[f1, k])
    return t_out, w_out


def _aim_feet(anim: RigAnimation, Qw: np.ndarray, scales, ups, legs, feet, toes, ball: np.ndarray, weight: np.ndarray) -> None:
    """Turn each foot about its ankle (the shortest swing) so its ball points at ``ball`` (T, 2, 3), by ``weight``
    (T, 2) (in place): a foot pivoting on its held ball at push-off. The toes turn with the foot."""
    rig = anim.rig
    P = fk_positions(rig, Qw, anim.translations, scales)
    swing = R.between_vectors(P[:, toes] - P[:, feet], ball - P[:, feet])                # (T, 2, 4)
    new_foot = R.multiply(swing, Qw[:, feet])
    par = Qw[:, legs]
    on = (weight > 0)[..., None]
    local = R.multiply(R.inverse(par), new_foot)
    anim.rotations[:, feet] = np.where(on, R.slerp(anim.rotations[:, feet], local, weight), anim.rotations[:, feet])
    now = R.multiply(par, anim.rotations[:, feet])
    turn = R.multiply(now, R.inverse(Qw[:, feet]))
    Qw[:, toes] = np.where(on, R.multiply(turn, Qw[:, toes]), Qw[:, toes])   # the toes turn with the foot
    Qw[:, feet] = np.where(on, now, Qw[:, feet])


def _two_bone(hip: np.ndarray, knee: np.ndarray, target: np.ndarray, l1: np.ndarray, l2: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Where two-bone IK puts the knee and the ankle (both (T, 2, 3) m, world) for legs from ``hip`` with the knee
    now at ``knee`` (T, 2, 3) reaching for ``target`` (T, 2, 3): the knee stays in the plane of the leg's current
    bend (no flips), the ankle on the hip->target line within the legs' reach (``l1``, ``l2`` (2,): thigh and shin)."""
    reach = target - hip
    dist = np.linalg.norm(reach, axis=-1)
    D = np.clip(dist, np.abs(l1 - l2) + 1e-6, (l1 + l2) * (1 - 1e-6))
    u = reach / np.maximum(dist, 1e-12)[..., None]
    kv = knee - hip
    perp = kv - np.sum(kv * u, -1, keepdims=True) * u                             # the bend plane of the transferred leg
    perp = perp / np.maximum(np.linalg.norm(perp, axis=-1, keepdims=True), 1e-12)
    cos_a = np.clip((l1 * l1 + D * D - l2 * l2) / np.maximum(2 * l1 * D, 1e-12), -1.0, 1.0)
    knee_t = hip + l1[None, :, None] * (cos_a[..., None] * u + np.sqrt(1 - cos_a ** 2)[..., None] * perp)
    return knee_t, hip + D[..., None] * u


def _angle(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Angles (radians) between vectors a and b (..., 3)."""
    cos = np.sum(a * b, -1) / np.maximum(np.linalg.norm(a, axis=-1) * np.linalg.norm(b, axis=-1), 1e-12)
    return np.arccos(np.clip(cos, -1.0, 1.0))


def _pull_within_bend(hip: np.ndarray, knee: np.ndarray, ankle: np.ndarray, pull: np.ndarray, l1: np.ndarray,
                      l2: np.ndarray, source_legs: np.ndarray, budget: float) -> np.ndarray:
    """(T, 2) the largest share s in [0, 1] of ``pull`` (T, 2, 3) m by which each ankle may move from ``ankle`` with
    the thigh and the shin, put by two-bone IK (:func:`_two_bone`), both within ``budget`` radians of the source's
    (``source_legs`` (T, 2, 2, 3): the source's thigh and shin directions), or no further off than they are now
    (``hip``, ``knee``, ``ankle`` (T, 2, 3)). How much a centimetre of the ankle costs depends on the knee's bend —
    a straight leg turns fast — which a fixed share of the leg's length cannot say; a bisection on s finds it."""
    def off(s):
        k, a = _two_bone(hip, knee, ankle + s[..., None] * pull, l1, l2)
        return np.maximum(_angle(k - hip, source_legs[:, :, 0]), _angle(a - k, source_legs[:, :, 1]))

    zero, full = np.zeros(pull.shape[:-1]), np.ones(pull.shape[:-1])
    allowed = np.maximum(off(zero), budget)
    lo, hi = zero, full
    for _ in range(12):                       # 2^-12 of the pull: well under a millimetre
        mid = 0.5 * (lo + hi)
        good = off(mid) <= allowed
        lo, hi = np.where(good, mid, lo), np.where(good, hi, mid)
    return np.where(off(full) <= allowed, 1.0, lo)


def _leg_ik(anim: RigAnimation, Qw: np.ndarray, ups, legs, feet, hip, knee, ankle, target, w, l1, l2) -> None:
    """Two-bone IK of both legs (in place): thigh and shin turned so the ankle reaches ``target`` (T, 2, 3) by weight
    ``w`` (T, 2), the knee kept in the transferred leg's bend plane (no knee flips); the foot keeps its world turn.
    ``hip``, ``knee``, ``ankle`` (T, 2, 3): the joints as they are; ``l1``, ``l2`` (2,): thigh and shin lengths."""
    rig = anim.rig
    knee_t, ankle_t = _two_bone(hip, knee, target, l1, l2)
    # world rotations: swing the thigh onto hip->knee_t, the shin onto knee_t->ankle_t; the foot keeps its world turn
    Qw_up, Qw_leg, Qw_foot = Qw[:, ups], Qw[:, legs], Qw[:, feet]
    new_up = R.multiply(R.between_vectors(knee - hip, knee_t - hip), Qw_up)
    turn = R.multiply(new_up, R.inverse(Qw_up))
    new_leg = R.multiply(R.between_vectors(R.apply(turn, ankle - knee), ankle_t - knee_t), R.multiply(turn, Qw_leg))
    par = rig.parents[ups]
    above_q = R.normalize(decompose(rig.above)[1])
    parent_w = np.where((par < 0)[None, :, None], above_q, Qw[:, np.maximum(par, 0)])
    moved = (w > 0)[..., None]
    for js, q in ((ups, R.multiply(R.inverse(parent_w), new_up)), (legs, R.multiply(R.inverse(new_up), new_leg)),
                  (feet, R.multiply(R.inverse(new_leg), Qw_foot))):
        anim.rotations[:, js] = np.where(moved, R.slerp(anim.rotations[:, js], q, w), anim.rotations[:, js])
    Qw[:, ups] = R.multiply(parent_w, anim.rotations[:, ups])
    Qw[:, legs] = R.multiply(Qw[:, ups], anim.rotations[:, legs])
    Qw[:, feet] = R.multiply(Qw[:, legs], anim.rotations[:, feet])


#: how far (degrees) the thigh or shin may turn off the source's direction so that the ankle goes where the source's
#: foot pitch and the held ball put it at push-off (see _plant_feet; a foot raised by _keep_soles_up may bend its leg
#: LIFT_BEND_DEG more, and the issue's bound on limbs is 10 degrees)
PUSH_OFF_BEND_DEG = 4.0
#: how far under the floor (m) the rig's skinned sole may go before its foot is raised (the mesh's own rest
#: pose has its lowest vertex on the floor; a foot turning on its ball dips its sole a little)
SOLE_TOLERANCE_M = 0.005


#: how much of a toe-up pitch (degrees) a foot at heel strike whose heel would dip under the floor gives up before its
#: ankle is raised (the issue's bound on the foot's pitch against the source's is 20 degrees)
PITCH_GIVE_DEG = 15.0


def _give_toe_up_pitch(anim: RigAnimation, Qw: np.ndarray, P: np.ndarray, legs, feet, toes, chains, depth: np.ndarray,
                       strike: np.ndarray, sole_depths) -> None:
    """Heel strike (in place): a foot pitched toe-up from its rest (the source's pitch) turns about its ankle, and a
    rig whose heel lies well below and behind its ankle (CesiumMan's: 8.6 cm under it) dips its heel mesh into the
    floor; raising the ankle instead bends a straight leg fast (5 mm took ~15 degrees at CesiumMan's knee) while the
    other foot, planted, keeps the body down. So on the frames of ``strike`` (T, 2) bool (the source's toe not in
    contact: heel strike and the swing just before it; the foot's pitch off the floor is not the acceptance's) the foot first gives back up to :data:`PITCH_GIVE_DEG` of its toe-up pitch, about the ankle (the toes
    turning with it): half of that give where that brings its sole (``sole_depths(P, Qw)`` (T', 2) m) out of the
    floor, else all of it; the ankle's rise takes what is left. ``depth`` (T, 2) m: the dip now, updated on the
    frames turned; ``P``, ``Qw`` (T, J, 3 / 4): world positions and rotations (the foot turns about its ankle, so
    hips, knees and ankles stay put); ``chains``: each foot's joints (foot, toe, the toe's children)."""
    rig = anim.rig
    P_rest = rig.rest_positions()
    up = np.array([0.0, 1.0, 0.0])
    u = P[:, toes] - P[:, feet]                                                     # (T, 2, 3)
    toe_up = _pitch(u) - _pitch(P_rest[toes] - P_rest[feet])[None]                  # radians above the rest pitch
    most = np.where(strike & (depth > 0) & (toe_up > 0), np.minimum(np.radians(PITCH_GIVE_DEG), toe_up), 0.0)
    rows = np.nonzero(most.any(axis=1))[0]
    if not len(rows):
        return
    P, Q, most = P[rows], Qw[rows], most[rows]
    fwd = u[rows] * np.array([1.0, 0.0, 1.0])
    axis = np.cross(np.broadcast_to(up, fwd.shape), fwd)                            # turning about it: toe down
    axis = axis / np.maximum(np.linalg.norm(axis, axis=-1, keepdims=True), 1e-12)

    def turned(angle):   # (P, Qw) of the rows with each foot's chain turned toe-down by angle (T', 2) about its ankle
        P2, Q2 = P.copy(), Q.copy()
        for k, chain in enumerate(chains):
            rot = R.from_axis_angle(axis[:, k], angle[:, k])
            for j in chain:
                P2[:, j] = P[:, feet[k]] + R.apply(rot, P[:, j] - P[:, feet[k]])
                Q2[:, j] = R.multiply(rot, Q[:, j])
        return P2, Q2

    half = sole_depths(*turned(0.5 * most))           # half of the give where that lifts the sole out (one try: the
    ok = half <= 0                                     # skinning is the cost)
    give = np.where(ok, 0.5 * most, most)
    P2, Q2 = turned(give)
    depth[rows] = np.where(ok, half, sole_depths(P2, Q2))
    for k, chain in enumerate(chains):
        moved = give[:, k] > 0
        for j in chain:
            Qw[rows[moved], j] = Q2[moved, j]
    # the feet's local turns (the toes' stay: they turned with the feet)
    local = R.multiply(R.inverse(Qw[rows][:, legs]), Qw[rows][:, feet])
    moved = (give > 0)[..., None]
    anim.rotations[rows[:, None], feet[None, :]] = np.where(moved, local, anim.rotations[rows[:, None], feet[None, :]])


def _keep_soles_up(anim: RigAnimation, Qw: np.ndarray, scales, jm, ups, legs, feet, toes, l1, l2, bounds,
                   strike: np.ndarray | None = None) -> None:
    """Raise each foot (by leg IK of its ankle) on the frames where the rig's own skinned body would put its sole
    or toes more than :data:`SOLE_TOLERANCE_M` under the floor (the floor: the rest pose's lowest vertex). A foot
    turning on its ball, with its toes bent flat, blends the two joints' turns in the crease and dips the mesh
    there by a centimetre or more; joints alone never show it. Rigs without a skinned body are left as they are."""
    from motiongen.retarget.body import rig_body_mesh

    rig = anim.rig
    body = rig_body_mesh(rig) if rig.format in ("gltf", "usd") else None
    if body is None:
        return
    floor = float(body.vertices[:, 1].min())
    P = fk_positions(rig, Qw, anim.translations, scales)
    Q_rest = _world_rotations(rig)
    rest_w = rig.rest_world()
    chains = [[int(feet[k])] + ([int(toes[k])] + rig.children(int(toes[k])) if toes is not None else []) for k in range(2)]

    def sole_depths(P: np.ndarray, Qw: np.ndarray) -> np.ndarray:
        """(T', 2) m: how far each foot's skinned vertices (those its chain moves) go under the floor's tolerance,
        for world positions and rotations P, Qw (T', J, 3 / 4)."""
        depth = np.zeros((len(P), 2))
        for k, chain in enumerate(chains):
            sel = np.isin(body.joint_indices, chain) & (body.joint_weights > 0)
            idx = np.nonzero(sel.any(axis=1))[0]
            if len(idx) == 0:
                continue
            v = body.vertices[idx].astype(np.float64)
            ji, wts = body.joint_indices[idx], body.joint_weights[idx].astype(np.float64)
            low = np.zeros((len(P), len(idx)))
            for m in range(ji.shape[1]):
                j = ji[:, m]
                turn = R.multiply(Qw[:, j], R.inverse(Q_rest[j])[None])                      # (T, n, 4)
                scale = (scales[j] / np.maximum(np.cbrt(np.abs(np.linalg.det(rest_w[j, :3, :3]))), 1e-12))[None, :, None]
                low += wts[None, :, m] * (P[:, j, 1] + (R.apply(turn, np.broadcast_to(v - rest_w[j, :3, 3], turn.shape[:-1] + (3,))) * scale)[..., 1])
            depth[:, k] = np.maximum(floor - SOLE_TOLERANCE_M - low.min(axis=1), 0.0)
        return depth

    depth = sole_depths(P, Qw)
    if toes is not None and strike is not None and (depth > 0).any():
        # (in place: the feet's turns, Qw, and the dips of the frames it turned; the hips, knees and ankles stay put)
        _give_toe_up_pitch(anim, Qw, P, legs, feet, toes, chains, depth, strike, sole_depths)
    for a, b in zip(bounds[:-1], bounds[1:]):   # a little spread in time: the foot rises and settles smoothly
        for k in range(2):
            d = depth[a:b, k]
            pad = np.pad(d, 1, mode="edge")
            depth[a:b, k] = np.maximum(d, np.maximum(pad[:-2], pad[2:]) * 0.5)
    hip, knee, ankle = P[:, ups], P[:, legs], P[:, feet]
    target = ankle + depth[..., None] * np.array([0.0, 1.0, 0.0])
    # A straight leg cannot lift its foot by bending: 5 mm at the ankle takes some 15 degrees at the knee (a heel
    # strike on CesiumMan bent its leg 17 degrees off the source's). Where a foot that must rise hangs from a near
    # straight leg, the body rises instead (smoothed like the drop of :func:`_reach_drop`), and both legs reach
    # the feet's targets from the raised hips: the feet stay where they were, raised by their own depth only.
    # (The lift a leg may give: what bends it by at most LIFT_BEND_DEG more at the hip, as if its bones were equal.)
    reach = np.clip(np.linalg.norm(ankle - hip, axis=-1) / (l1 + l2)[None], 0.0, 1.0)
    bent = np.cos(np.minimum(np.arccos(reach) + np.radians(LIFT_BEND_DEG), np.pi / 2))
    need = np.where(depth > 0, np.maximum(depth - (reach - bent) * (l1 + l2)[None], 0.0), 0.0).max(axis=1)
    # ... no higher than the other leg can follow: a straight leg under a raised body would leave its foot in the air
    slack = np.where(depth > 0, np.inf, np.maximum(1.0 - 1e-4 - reach, 0.0) * (l1 + l2)[None]).min(axis=1)
    rise = np.minimum(_eased_need(need, 2, bounds), slack)
    weight = (depth > 0).astype(np.float64)
    if rise.any():
        _raise_hips(anim, Qw, scales, jm["Hips"], rise)
        up = rise[:, None, None] * np.array([0.0, 1.0, 0.0])
        hip, knee, ankle = hip + up, knee + up, ankle + up          # the legs as they are now; the targets stay
        weight = np.where(rise[:, None] > 0, 1.0, weight)
    _leg_ik(anim, Qw, ups, legs, feet, hip, knee, ankle, target, weight, l1, l2)


#: the most a foot kept out of the floor may bend its leg (degrees at the hip); beyond, the body rises with it
LIFT_BEND_DEG = 5.0


def _raise_hips(anim: RigAnimation, Qw: np.ndarray, scales: np.ndarray, hips: int, dy: np.ndarray) -> None:
    """Move the hips joint up by ``dy`` (T,) m (down where negative) on the frames where it is not 0, through its
    translation (in its parent's frame, or above the root's); ``Qw`` holds only rotations and does not change.
    Frames with 0 are not touched (+0.0 could turn a -0.0 and break retarget_many's bit-identity with retarget)."""
    rig = anim.rig
    rows = np.nonzero(dy != 0)[0]
    if not len(rows):
        return
    parent = int(rig.parents[hips])
    lift = dy[rows, None] * np.array([0.0, 1.0, 0.0])
    if parent < 0:
        anim.translations[rows, hips] += _affine_vector(np.linalg.inv(rig.above), lift)
    else:
        anim.translations[rows, hips] += R.apply(R.inverse(Qw[rows, parent]), lift) / scales[parent]


def _ball_targets(anchor: np.ndarray, ball: np.ndarray, heel_w: np.ndarray, heel: np.ndarray, toe: np.ndarray,
                  toe_heights: np.ndarray, blend: int, bounds: np.ndarray, src_ball: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Where the ball of each foot is held while its heel is up: (targets (T, 2, 3) m, weights (T, 2)).

    ``anchor`` (T, 2, 3): the ball where the pinned ankle puts it (the heel pins' targets plus the foot
    vector); ``ball`` (T, 2, 3): the ball as transferred; ``heel_w`` (T, 2): the heel pins' weights; ``heel``,
    ``toe`` (T, 2) bool: the source's contacts; ``toe_heights`` (T, 2) m: the ball's height on the floor (NaN
    off it). In each toe contact, the frames with the heel up hold the ball where the flat foot left it (the
    anchor at the last heel frame), or, in a contact with no heel down at all (a toe strike, tiptoe), at
    its mean position over the contact, on the floor; the hold fades out over ``blend`` frames after
    the toe leaves the floor (and in over ``blend`` frames inside a contact that starts on the toe). The held
    ball drifts as the source's ball does (``src_ball`` (T, 2, 3), scaled to the rig) from that moment: the rig's
    ball rolls no more than the source's, and its legs keep the source's directions."""
    from motiongen.ik.feet import runs

    T = ball.shape[0]
    targets = ball.copy()
    weights = np.zeros((T, 2))
    for a, b in zip(bounds[:-1], bounds[1:]):
        for k in range(2):
            starts, ends = runs(toe[a:b, k])
            for s, e in zip(starts + a, ends + a):
                up = np.nonzero(~heel[s:e + 1, k])[0] + s        # the contact's frames with the heel up
                if len(up) == 0:
                    continue
                planted = np.nonzero(heel[s:e + 1, k] & (heel_w[s:e + 1, k] > 0))[0] + s
                if len(planted):
                    # where the flat foot leaves the ball (or, a toe strike, where it will put it): the heel frame
                    # nearest the heel-up frames
                    near = planted[np.argmin(np.abs(planted[:, None] - up[None, :]).min(axis=1))]
                    hold = anchor[near, k]
                    ramp_in = False
                else:
                    near = s
                    hold = ball[s:e + 1, k].mean(axis=0)
                    h = toe_heights[s:e + 1, k]
                    if np.isfinite(h).any():
                        hold = hold.copy()
                        hold[1] = float(np.nanmean(h))
                    ramp_in = s > a
                frames = np.arange(up[0], min(e + blend + 1, b))
                w = np.where(frames <= e, 1.0, 1.0 - (frames - e) / float(blend + 1))
                if ramp_in:
                    w = np.minimum(w, np.clip((frames - s + 1) / float(blend + 1), 0.0, 1.0))
                w = np.where((frames <= e) & heel[np.minimum(frames, b - 1), k], 0.0, w)   # the heel pin rules where the heel is down
                # the ball rolls as the source's does (scaled; its horizontal drift while the heel is up), never more
                drift = (src_ball[frames, k] - src_ball[near, k]) * np.array([1.0, 0.0, 1.0])
                targets[frames, k] = hold + drift
                # on the floor: at the ball's floor height wherever the source's toe is on it
                h = toe_heights[frames, k]
                targets[frames, k, 1] = np.where(np.isfinite(h), h, targets[frames, k, 1])
                weights[frames, k] = np.maximum(weights[frames, k], w)
    return targets, weights


def _bend_toes(anim: RigAnimation, Qw: np.ndarray, scales: np.ndarray, feet: np.ndarray, toes: np.ndarray) -> None:
    """Bend each toe up where its tip would go under the floor (push-off: the heel up, the ball down), just as
    far as puts the tip on the floor: the toes lie flat instead of sinking; elsewhere they keep their rest
    bend relative to the foot (the source's skeleton has no toe tip to follow). The floor is each tip's
    rest height (the rest pose stands on the floor)."""
    rig = anim.rig
    P_rest = rig.rest_positions()
    Q_rest = _world_rotations(rig)
    tips = toe_tip_vectors(rig, feet, toes)                        # (2, 3) rest world, toe joint -> tip
    floor = P_rest[toes, 1] + tips[:, 1]
    P = fk_positions(rig, Qw, anim.translations, scales)[:, toes]   # (T, 2, 3)
    v = R.apply(R.multiply(Qw[:, toes], R.inverse(Q_rest[toes])[None]), np.broadcast_to(tips, P.shape))
    L = np.linalg.norm(tips, axis=-1)[None]
    need = np.clip(floor[None] - P[..., 1], -0.99 * L, 0.99 * L)   # the tip's height above the toe joint that reaches the floor
    bend = v[..., 1] < need - 1e-6
    flat = v * np.array([1.0, 0.0, 1.0])
    n = np.linalg.norm(flat, axis=-1, keepdims=True)
    want = flat / np.maximum(n, 1e-12) * np.sqrt(np.maximum(L * L - need * need, 0.0))[..., None]
    want[..., 1] = need
    bend &= n[..., 0] > 1e-6
    new_toe = R.multiply(R.between_vectors(v, np.where(bend[..., None], want, v)), Qw[:, toes])
    local = R.multiply(R.inverse(Qw[:, feet]), new_toe)
    anim.rotations[:, toes] = np.where(bend[..., None], local, anim.rotations[:, toes])
    Qw[:, toes] = np.where(bend[..., None], new_toe, Qw[:, toes])


def toe_tip_vectors(rig: Rig, feet: np.ndarray, toes: np.ndarray) -> np.ndarray:
    """(2, 3) m, rest world: from each toe joint to its tip — its first child joint (a Toe_End, ball_leaf), else
    the farthest point of the skinned mesh the toe moves, else half the foot's length along the foot."""
    cache = rig.extra.setdefault("_toe_tips", {})
    key = (tuple(feet), tuple(toes))
    if key in cache:
        return cache[key]
    P = rig.rest_positions()
    out = np.zeros((2, 3))
    body = None
    for k, (f, t) in enumerate(zip(feet, toes)):
        kids = rig.children(int(t))
        along = P[t] - P[f]
        along = along / max(float(np.linalg.norm(along)), 1e-9)
        if kids:
            out[k] = P[kids[0]] - P[t]
            continue
        if body is None:
            from motiongen.retarget.body import rig_body_mesh

            body = rig_body_mesh(rig) if rig.format in ("gltf", "usd") else False
        if body:
            moved = (body.joint_indices == t) & (body.joint_weights > 0.5)
            verts = body.vertices[moved.any(axis=1)].astype(np.float64)
            if len(verts):
                out[k] = verts[np.argmax((verts - P[t]) @ along)] - P[t]
                continue
        out[k] = along * 0.5 * float(np.linalg.norm(P[t] - P[f]))
    cache[key] = out
    return out


def bone_angles_deg(motion: Motion, anim: RigAnimation, mapping: JointMap) -> dict[str, np.ndarray]:
    """Per mapped bone (a limb segment, and the whole spine hips->head), the angle (T,) in degrees
    between the source's bone direction and the rig's: how faithfully the rig follows the motion."""
    from motiongen.core.kinematics import positions

    X = positions(motion)
    si = {n: i for i, n in enumerate(motion.skeleton.names)}
    P = anim.positions()
    jm = mapping.joints
    out = {}
    pairs = [(a, b) for a, b in LIMB_AIMS if a in jm and b in jm] + [("Hips", "Head")]
    for a, b in pairs:
        src = X[:, si[b]] - X[:, si[a]]
        rig = P[:, jm[b]] - P[:, jm[a]]
        cos = np.sum(src * rig, -1) / np.maximum(np.linalg.norm(src, axis=-1) * np.linalg.norm(rig, axis=-1), 1e-12)
        out[f"{a}->{b}"] = np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))
    return out


def fidelity(motion: Motion, anim: RigAnimation, mapping: JointMap, contacts: np.ndarray | None = None) -> dict:
    """How well the rig follows the source (the acceptance figures): bone angles (median, max, degrees),
    foot skating of source and rig (mean horizontal speed of the planted ankles, m/s, the rig's divided by
    the scale), and where the source has a foot on the floor (in contact, at its planted height within
    1 cm) the rig's lowest such foot joint's height above its rest height (m: max |.|, median)."""
    from motiongen.core.kinematics import positions
    from motiongen.mocap.canonical import FOOT_JOINTS

    from motiongen.ik import IKConfig
    from motiongen.ik.feet import given_contacts

    X = positions(motion)
    si = {n: i for i, n in enumerate(motion.skeleton.names)}
    feet_src = X[:, [si[n] for n in FOOT_JOINTS]]
    if contacts is None:
        contacts = _detect_contacts(feet_src, motion.fps)
    contacts = given_contacts(np.asarray(contacts, dtype=bool), feet_src, IKConfig())   # the frames the source is planted on
    P = anim.positions()
    P_rest = anim.rig.rest_positions()
    jm = mapping.joints
    ang = np.concatenate(list(bone_angles_deg(motion, anim, mapping).values()))
    skate_src, skate_rig, floor = [], [], []
    on_floor = [on_floor_frames(feet_src, contacts, i) for i in range(2)]    # ankles, toes: (T, 2) each
    for k, side in enumerate(("Left", "Right")):
        c = contacts[:-1, 2 * k] & contacts[1:, 2 * k]
        a_src = X[:, si[side + "Foot"]][:, [0, 2]]
        a_rig = P[:, jm[side + "Foot"]][:, [0, 2]]
        skate_src.append(np.linalg.norm(np.diff(a_src, axis=0), axis=-1)[c] * motion.fps)
        skate_rig.append(np.linalg.norm(np.diff(a_rig, axis=0), axis=-1)[c] * motion.fps / anim.meta["scale"])
        # frames where the source has this foot joint on the floor: the rig's lowest such joint, against its
        # own rest height
        rises = [np.where(on_floor[i][:, k], P[:, jm[side + n], 1] - P_rest[jm[side + n], 1], np.inf)
                 for i, n in enumerate(("Foot", "ToeBase")) if side + n in jm]
        rise = np.min(rises, axis=0)
        floor.append(rise[np.isfinite(rise)])
    floor = np.concatenate(floor)
    planted = IKConfig().planted_height_m
    own = np.concatenate([feet_src[on_floor[i % 2][:, i // 2], i, 1] - planted[i % 2] for i in range(4)])
    return {"angle_median_deg": float(np.median(ang)), "angle_max_deg": float(ang.max()),
            "contact_floor_p95_m": float(np.percentile(np.abs(floor), 95)) if floor.size else 0.0,
            "source_floor_p95_m": float(np.percentile(np.abs(own), 95)) if own.size else 0.0,
            "source_floor_max_m": float(np.abs(own).max()) if own.size else 0.0,
            "skating_source_mps": float(np.mean(np.concatenate(skate_src))) if sum(map(len, skate_src)) else 0.0,
            "skating_rig_mps": float(np.mean(np.concatenate(skate_rig))) if sum(map(len, skate_rig)) else 0.0,
            "contact_floor_max_m": float(np.abs(floor).max()) if floor.size else 0.0,
            "contact_floor_median_m": float(np.median(floor)) if floor.size else 0.0}


def retarget_loop(motion: Motion, rig: Rig, mapping: JointMap, travel, *, contacts: np.ndarray | None = None,
                  margin: int | None = None, blend_s: float = PIN_BLEND_S) -> RigAnimation:
    """:func:`retarget` of a seamless loop (T frames; frame T would be frame 0 with the root moved by
    ``travel`` (3,) m): retargeted as a ring — the cycle extended by ``margin`` frames on each side, so a
    contact that crosses the seam is pinned as one — and cut back to its T frames. The result's
    ``meta["loop_travel_local"]`` is the travel in the frame of the root's parent (the rig's units), which
    the glTF writer uses for the closing key."""
    from motiongen.ik.loop import LOOP_MARGIN, cycle_extend

    T = motion.num_frames
    if margin is None:
        # the foot corrections reach 3 x blend frames (floor_ramp's fade, _reach_drop's easing): the ring's
        # margin must cover them at any fps, so the cut-back cycle is periodic at its seam
        margin = max(LOOP_MARGIN, 3 * pin_blend_frames(blend_s, motion.fps) + 2)
    m = min(int(margin), T)
    travel = np.asarray(travel, dtype=np.float64).reshape(3)
    rot = cycle_extend(np.asarray(motion.rotations), m)
    root = cycle_extend(np.asarray(motion.root_positions), m, travel)
    tr = None if motion.joint_translations is None else cycle_extend(np.asarray(motion.joint_translations), m)
    ext = Motion(motion.skeleton, motion.fps, R.make_continuous(rot, axis=0), root, motion.name, motion.meta, tr)
    c_ext = None if contacts is None else cycle_extend(np.asarray(contacts, dtype=bool), m)
    anim = retarget(ext, rig, mapping, contacts=c_ext, blend_s=blend_s)
    rig_travel = anim.meta["scale"] * travel
    inv = np.linalg.inv(rig.above)
    out = RigAnimation(rig, R.make_continuous(anim.rotations[m:m + T], axis=0), anim.translations[m:m + T].copy(), anim.fps,
                       anim.moving, anim.name, {**anim.meta, "loop_travel_m": rig_travel.tolist(),
                                                "loop_travel_local": (inv[:3, :3] @ rig_travel).tolist()})
    return out
