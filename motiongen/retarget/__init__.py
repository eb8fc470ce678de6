"""Retargeting onto a user's rig: motion on the export skeleton -> the studio's own character.

    from motiongen.retarget import load_rig, map_joints, retarget
    from motiongen.exporters import export
    rig = load_rig("hero.glb")                    # skinned glTF/glb, UsdSkel USD, or BVH
    mapping = map_joints(rig)                     # by name (Mixamo, Unreal, CC, Rigify, ...), or map_file=
    anim = retarget(motion, rig, mapping)         # motion: a Motion on the 23-joint export skeleton
    export(anim, "hero_walk.glb")                 # the rig's own file: its skeleton, mesh and materials

:mod:`~motiongen.retarget.rig` reads rigs, :mod:`~motiongen.retarget.mapping` maps joints,
:mod:`~motiongen.retarget.solve` transfers the motion; :mod:`motiongen.exporters` writes it.
"""

from motiongen.retarget.mapping import JointMap, map_joints
from motiongen.retarget.rig import Rig, load_rig
from motiongen.retarget.solve import RigAnimation, retarget

__all__ = ["Rig", "load_rig", "JointMap", "map_joints", "RigAnimation", "retarget"]
