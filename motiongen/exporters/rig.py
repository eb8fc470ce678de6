"""A :class:`~motiongen.retarget.RigAnimation` through the writers: the rig's own file, animated, or its
skeleton in another format.

:func:`motiongen.exporters.export` sends a RigAnimation here. A format whose :class:`FormatSpec` names
the rig's own format (``rig_format``) writes it natively with its module's ``gather_rig`` — the glTF
writer keeps a glTF rig's document (every node, mesh, skin, material and texture, its animations
replaced by one), the USD writer a USD rig's flattened stage with a ``SkelAnimation`` bound to its
Skeleton, the BVH writer a BVH rig's hierarchy in its own units. Any other pairing goes through
:func:`rig_motion`: the rig's skeleton as a Motion (its joint names, hierarchy and rest positions in
meters, joint frames aligned with the world at rest as motiongen's writers expect) with the rig's own
skinned body carried across (:mod:`motiongen.retarget.body`). So a new format writes rigs with no
code of its own.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from motiongen.core import rotations as R
from motiongen.core.motion import Motion
from motiongen.core.skeleton import Skeleton
from motiongen.retarget.rig import decompose
from motiongen.retarget.solve import RigAnimation


def rig_motion(anim: RigAnimation) -> Motion:
    """The animation as a Motion on the rig's joints with world-aligned rest frames (meters): offsets are
    the rest positions' differences (the root's: its rest position), rotations the turn of each joint
    from its rest."""
    rig = anim.rig
    rest_w = rig.rest_world()
    P_rest = rest_w[:, :3, 3]
    Q_rest = decompose(rest_w)[1]
    W = anim.world()
    Qw = decompose(W)[1]
    P = W[..., :3, 3]
    D = R.multiply(Qw, R.inverse(Q_rest)[None])          # turn from rest, world frame
    J = rig.num_joints
    local = np.empty_like(D)
    offsets = np.zeros((J, 3))
    for j, p in enumerate(rig.parents):
        if p < 0:
            local[:, j] = D[:, j]
        else:
            local[:, j] = R.multiply(R.inverse(D[:, p]), D[:, j])
            offsets[j] = P_rest[j] - P_rest[p]
    moving_children = [j for j in anim.moving if rig.parents[j] >= 0]
    tr = None
    if moving_children:
        tr = np.broadcast_to(offsets, P.shape).copy()
        for j in moving_children:
            p = int(rig.parents[j])
            tr[:, j] = R.apply(R.inverse(D[:, p]), P[:, j] - P[:, p])
    root = int(np.nonzero(rig.parents < 0)[0][0])
    offsets[root] = P_rest[root]   # the rest pose stands where the rig's does (a BVH rig's root rest is the origin)
    skeleton = Skeleton(rig.names, rig.parents, offsets)
    return Motion(skeleton, anim.fps, R.make_continuous(R.normalize(local), axis=0), P[:, root], anim.name, rig_meta(anim), tr)


def rig_meta(anim: RigAnimation) -> dict:
    """The Motion meta of :func:`rig_motion` (a loop's ``loop`` record added), without its FK."""
    meta = dict(anim.meta or {})
    if meta.get("loop_travel_m") is not None:   # a loop: motiongen's writers add the glTF closing key from this
        x, y, z = meta["loop_travel_m"]
        meta["loop"] = {"cyclic": True, "frames": anim.num_frames, "root_travel_m": {"x": x, "y": y, "z": z}}
    return meta


class MetaOnly:
    """What :func:`motiongen.exporters._io.asset_metadata` reads of a Motion, for a RigAnimation."""

    def __init__(self, anim: RigAnimation):
        self.name, self.fps, self.num_frames, self.meta = anim.name, anim.fps, anim.num_frames, rig_meta(anim)


def rig_asset_metadata(anim: RigAnimation, metadata: dict | None) -> dict:
    """The metadata a rig's asset carries: motiongen's keys, the animation's meta, ``metadata``, the rig's
    file name and the joint mapping."""
    from motiongen.exporters._io import asset_metadata

    return asset_metadata(MetaOnly(anim), {**(metadata or {}), "rig": str(anim.rig.path.name),
                                          "rig_mapping": (anim.meta or {}).get("mapping", {})})


def writes_natively(spec, rig) -> bool:
    """Whether ``spec``'s writer keeps ``rig``'s own document (the rig came from that format)."""
    return spec.rig_format is not None and spec.rig_format == rig.format


def what_is_written(rig, path: str | Path) -> str:
    """A few words on what an asset of ``rig`` at ``path`` carries besides the animated skeleton (for messages)."""
    from motiongen.retarget.body import rig_body_mesh
    from motiongen.registry import spec_for_path

    spec = spec_for_path(path)
    if not spec.supports_mesh:
        return f"skeleton only ({spec.name.upper()} has no mesh)"
    if writes_natively(spec, rig):
        return "with the rig's own meshes, skin and materials"
    body = rig_body_mesh(rig)
    if body is None:
        return "skeleton only (the rig has no skinned mesh)" if rig.format != "bvh" else "skeleton only (a BVH rig has no mesh)"
    return f"with the rig's body ({body.num_vertices} vertices; its materials stay in its own format)"
