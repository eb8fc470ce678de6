"""How a retargeted clip looks on the character: measured with the rig's own skinned mesh, not only joints.

:func:`rig_quality` gives the acceptance figures of retargeting on a real character:

* ``angle_*``: limb and spine directions against the source's (:func:`~motiongen.retarget.solve.fidelity`);
* ``foot_pitch_*``: the foot's pitch against the source's, each measured from its own skeleton's flat foot
  (the rig's rest; the source's median pitch while heel and toe are down), over the frames the source's foot is
  down. The rig foot's pitch is its turn about its own lateral axis from its rest (``solve.foot_pitch``: the
  elevation of its rest heading, turned with it; signed, toe up positive), not the elevation of its ankle->toe
  line: that line's angle folds where it passes the vertical, so a rig whose toe joint lies far below its ankle
  (CesiumMan: 64 degrees down at rest) could not read a heel raised more than 26 degrees. The source's is its
  ankle->toe line's (``solve.source_foot_pitch``: the export skeleton's foot is that line, 20 degrees down at
  rest, which IK aims without observing roll);
* ``ball_skating_*``: the horizontal speed of the ball of the foot (the toe joint) while the source's toe
  is planted, the rig's divided by the scale (m/s, as the source's);
* ``mesh_*``: the lowest vertex of the rig's skinned body per frame, against the rig's floor (its rest
  pose's lowest vertex: a character stands on its own floor at rest): the share of frames more than 1 and
  2 cm under it, and the deepest.
"""

from __future__ import annotations

import numpy as np

from motiongen.core.motion import Motion
from motiongen.retarget.mapping import JointMap
from motiongen.retarget.solve import RigAnimation, fidelity, foot_pitch, source_foot_pitch


def skinned_points(anim: RigAnimation, body) -> np.ndarray:
    """(T, V, 3) m: the rig's body (a :class:`~motiongen.core.mesh.BodyMesh` posed at the rig's rest on its
    joints, :func:`motiongen.retarget.body.rig_body_mesh`) skinned by the animation (linear blend skinning:
    each vertex moves with its joints' turn from rest)."""
    rest_inv = np.linalg.inv(anim.rig.rest_world())
    M = anim.world() @ rest_inv[None]                                        # (T, J, 4, 4) from rest
    w = body.joint_weights.astype(np.float64)
    out = np.zeros((anim.num_frames, body.num_vertices, 3))
    v = body.vertices.astype(np.float64)
    for k in range(w.shape[1]):                                               # 4 influences, one at a time (memory)
        Mk = M[:, body.joint_indices[:, k]]                                   # (T, V, 4, 4)
        out += w[None, :, k, None] * (np.einsum("tvij,vj->tvi", Mk[..., :3, :3], v) + Mk[..., :3, 3])
    return out


def rig_quality(motion: Motion, anim: RigAnimation, mapping: JointMap, contacts: np.ndarray | None = None, body=None) -> dict:
    """The figures of the module doc for one clip (``body``: the rig's skinned body, or None for joints only)."""
    from motiongen.core.kinematics import forward_skeleton, positions
    from motiongen.retarget.rig import decompose
    from motiongen.retarget.solve import _world_rotations
    from motiongen.core import rotations as R
    from motiongen.ik import IKConfig
    from motiongen.ik.feet import given_contacts
    from motiongen.mocap.canonical import FOOT_JOINTS
    from motiongen.retarget.solve import _detect_contacts

    out = fidelity(motion, anim, mapping, contacts)
    X = positions(motion)
    si = {n: i for i, n in enumerate(motion.skeleton.names)}
    feet_src = X[:, [si[n] for n in FOOT_JOINTS]]
    c = _detect_contacts(feet_src, motion.fps) if contacts is None else np.asarray(contacts, dtype=bool)
    c = given_contacts(c, feet_src, IKConfig())
    _, src_rest = forward_skeleton(motion.skeleton, R.identity((motion.skeleton.num_joints,)), np.zeros(3))
    W = anim.world()
    P = W[..., :3, 3]
    rig_turn = R.multiply(decompose(W)[1], R.inverse(_world_rotations(anim.rig))[None])    # (T, J, 4) from the rig's rest
    P_rest = anim.rig.rest_positions()
    jm = mapping.joints
    pitch_err, ball_src, ball_rig = [], [], []
    for k, side in enumerate(("Left", "Right")):
        foot, toe = side + "Foot", side + "ToeBase"
        if toe not in jm:
            continue
        down = c[:, 2 * k] | c[:, 2 * k + 1]
        flat = c[:, 2 * k] & c[:, 2 * k + 1]
        src_pitch = np.degrees(source_foot_pitch(X[:, si[toe]] - X[:, si[foot]], src_rest[si[toe]] - src_rest[si[foot]]))
        # each skeleton's own flat foot: the rig's rest; the source's as it lies on the floor (its median pitch with
        # heel and toe down: CMU's planted feet sit a few degrees off the mean skeleton's rest pitch)
        src_flat = float(np.median(src_pitch[flat])) if flat.any() else 0.0
        src_p = src_pitch - src_flat
        rig_p = np.degrees(foot_pitch(rig_turn[:, jm[foot]], P_rest[jm[toe]] - P_rest[jm[foot]]))
        pitch_err.append(np.abs(rig_p - src_p)[down])
        held = c[:-1, 2 * k + 1] & c[1:, 2 * k + 1]
        ball_src.append(np.linalg.norm(np.diff(X[:, si[toe]][:, [0, 2]], axis=0), axis=-1)[held] * motion.fps)
        ball_rig.append(np.linalg.norm(np.diff(P[:, jm[toe]][:, [0, 2]], axis=0), axis=-1)[held] * motion.fps / anim.meta["scale"])
    if pitch_err:
        e = np.concatenate(pitch_err)
        out.update({"foot_pitch_median_deg": float(np.median(e)) if e.size else 0.0,
                    "foot_pitch_max_deg": float(e.max()) if e.size else 0.0})
        bs, br = np.concatenate(ball_src), np.concatenate(ball_rig)
        out.update({"ball_skating_source_mps": float(bs.mean()) if bs.size else 0.0,
                    "ball_skating_rig_mps": float(br.mean()) if br.size else 0.0})
    if body is not None:
        floor = float(body.vertices[:, 1].min())
        low = skinned_points(anim, body)[..., 1].min(axis=1) - floor
        out.update({"mesh_below_1cm_share": float(np.mean(low < -0.01)), "mesh_below_2cm_share": float(np.mean(low < -0.02)),
                    "mesh_lowest_m": float(low.min())})
    return out
