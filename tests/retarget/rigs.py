"""Test rigs of the common conventions, built from scratch: skeletons as BVH, glTF with a skinned mesh
(pygltflib + trimesh), USD with UsdSkel. Each is the export skeleton's geometry renamed, re-proportioned,
posed (T or A) and given extra joints, arbitrary rest rotations and a transform above its root."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from motiongen.core import rotations as R
from motiongen.mocap.canonical import default_export_skeleton
from motiongen.retarget.rig import trs_matrix

CANON = default_export_skeleton()
CI = {n: i for i, n in enumerate(CANON.names)}


@dataclass
class RigSpec:
    """A rig to build: canonical joint -> name (None: drop it), extra joints (name, parent name, offset
    in world-aligned rest m), proportions, pose, rest rotations, the transform above the root."""

    names: dict[str, str | None]
    extra: list[tuple[str, str, tuple[float, float, float]]] = field(default_factory=list)
    leg_scale: float = 1.0
    arm_scale: float = 1.0
    overall: float = 1.0
    a_pose_deg: float = 0.0                    # arms turned down from the export skeleton's rest by this much
    random_rest: bool = False                  # arbitrary joint frames at rest (glTF/USD)
    above: np.ndarray = field(default_factory=lambda: np.eye(4))   # world transform above the root joint
    root_above_hips: str | None = None        # name of a separate root joint at the floor
    units: float = 1.0                         # meters per file unit (BVH)


def build(spec: RigSpec):
    """(names, parents, world rest positions (J, 3) m, world rest rotations (J, 4)) of a spec."""
    _, P0 = _canon_rest()
    P = P0.copy()
    # proportions: scale each limb chain about its first joint
    for side in ("Left", "Right"):
        legs = [CI[side + n] for n in ("UpLeg", "Leg", "Foot", "ToeBase")]
        base = P[legs[0]].copy()
        P[legs] = base + (P[legs] - base) * spec.leg_scale
        arms = [CI[side + n] for n in ("Arm", "ForeArm", "Hand")]
        base = P[arms[0]].copy()
        turn = R.from_axis_angle(np.array([0.0, 0.0, 1.0 if side == "Left" else -1.0]), np.radians(-spec.a_pose_deg))
        P[arms] = base + R.apply(turn, (P[arms] - base) * spec.arm_scale)
    # stand on the floor: feet at their original height
    P[:, 1] += P0[CI["LeftFoot"], 1] - P[CI["LeftFoot"], 1]
    P *= spec.overall
    names, parents, pos = [], [], []
    index = {}
    if spec.root_above_hips:
        names.append(spec.root_above_hips), parents.append(-1), pos.append(np.array([P[0, 0], 0.0, P[0, 2]]))
        index["__root__"] = 0
    for j, c in enumerate(CANON.names):
        name = spec.names.get(c, c)
        if name is None:
            continue
        p = CANON.parents[j]
        while p >= 0 and spec.names.get(CANON.names[p], CANON.names[p]) is None:
            p = CANON.parents[p]
        parent = index[CANON.names[p]] if p >= 0 else index.get("__root__", -1)
        index[c] = len(names)
        names.append(name), parents.append(parent), pos.append(P[j])
    for name, parent, off in spec.extra:
        k = names.index(parent)
        names.append(name), parents.append(k), pos.append(pos[k] + np.asarray(off) * spec.overall)
    J = len(names)
    rng = np.random.default_rng(len(names))
    Qw = R.normalize(rng.normal(size=(J, 4))) if spec.random_rest else R.identity((J,))
    return names, np.array(parents), np.array(pos), Qw


def _canon_rest():
    from motiongen.core.kinematics import forward_skeleton

    rot, pos = forward_skeleton(CANON, R.identity((CANON.num_joints,)), np.zeros(3))
    pos = pos - np.array([0.0, pos[:, 1].min() - 0.042, 0.0])   # toes at their planted height
    return rot, pos


def local_rest(names, parents, P, Qw, above):
    """Local (t, q, s) per joint for world rest positions/rotations under ``above``; joints carry the
    uniform scale of ``above`` in their world matrices (W, the bind transforms), so locals have none."""
    J = len(names)
    k = float(np.cbrt(abs(np.linalg.det(above[:3, :3]))))
    W = np.stack([trs_matrix(P[j], Qw[j], np.full(3, k)) for j in range(J)])
    t, q = np.zeros((J, 3)), np.zeros((J, 4))
    for j, p in enumerate(parents):
        m = np.linalg.inv(above if p < 0 else W[p]) @ W[j]
        t[j] = m[:3, 3]
        q[j] = R.normalize(R.from_matrix(m[:3, :3] / np.linalg.norm(m[:3, :3], axis=0)))
    return t, q, np.ones((J, 3)), W


def _mesh(names, parents, P):
    """Boxes along each bone, 8 vertices each, weights shared 0.75 / 0.25 with the parent (sum 1)."""
    import trimesh

    verts, faces, joints, weights = [], [], [], []
    for j, p in enumerate(parents):
        if p < 0:
            continue
        a, b = P[p], P[j]
        length = float(np.linalg.norm(b - a))
        if length < 1e-6:
            continue
        box = trimesh.creation.box(extents=[0.04, 0.04, length])
        z = (b - a) / length
        rot = R.to_matrix(R.between_vectors(np.array([0.0, 0.0, 1.0]), z))
        v = box.vertices @ rot.T + (a + b) / 2
        faces.append(box.faces + sum(len(x) for x in verts))
        verts.append(v)
        joints.append(np.tile([p, j, 0, 0], (len(v), 1)))
        weights.append(np.tile([0.75, 0.25, 0.0, 0.0], (len(v), 1)))
    return np.concatenate(verts), np.concatenate(faces), np.concatenate(joints), np.concatenate(weights)


def write_gltf(spec: RigSpec, path: Path) -> Path:
    import pygltflib

    from motiongen.exporters.gltf import FLOAT, BufferBuilder, gather_accessor, gltf_bytes

    names, parents, P, Qw = build(spec)
    t, q, s, W = local_rest(names, parents, P, Qw, spec.above)
    gltf = pygltflib.GLTF2(asset=pygltflib.Asset(version="2.0", generator="motiongen tests"))
    builder = BufferBuilder(gltf)
    gltf.buffers = [pygltflib.Buffer(byteLength=0)]
    from motiongen.retarget.rig import decompose

    at, aq, asc = decompose(spec.above)
    armature = pygltflib.Node(name="Armature", translation=at.tolist(), rotation=aq.tolist(), scale=asc.tolist(), children=[])
    nodes = [armature]
    offset = 1
    for j in range(len(names)):
        nodes.append(pygltflib.Node(name=names[j], translation=t[j].tolist(), rotation=q[j].tolist(), children=[]))
    for j, p in enumerate(parents):
        (armature if p < 0 else nodes[p + offset]).children.append(j + offset)
    V, F, JI, WT = _mesh(names, parents, P)
    world_v = V   # mesh in world at rest; the mesh node sits at the scene root (glTF skins ignore the mesh node's transform)
    pos_acc = gather_accessor(builder, world_v.astype(np.float32), FLOAT, target=34962, minmax=True)
    idx_acc = gather_accessor(builder, F.reshape(-1).astype(np.uint32), 5125, target=34963)
    j_acc = gather_accessor(builder, JI.astype(np.uint16), 5123, target=34962)
    w_acc = gather_accessor(builder, WT.astype(np.float32), FLOAT, target=34962)
    ibm = np.stack([np.linalg.inv(w).T.reshape(-1) for w in W]).astype(np.float32)   # column-major
    ibm_acc = gather_accessor(builder, ibm, FLOAT, width=16)
    gltf.accessors[ibm_acc].type = "MAT4"
    gltf.materials = [pygltflib.Material(name="Skin", pbrMetallicRoughness=pygltflib.PbrMetallicRoughness(baseColorFactor=[0.8, 0.6, 0.5, 1.0]))]
    gltf.meshes = [pygltflib.Mesh(name="Body", primitives=[pygltflib.Primitive(
        attributes=pygltflib.Attributes(POSITION=pos_acc, JOINTS_0=j_acc, WEIGHTS_0=w_acc), indices=idx_acc, material=0)])]
    nodes.append(pygltflib.Node(name="BodyMesh", mesh=0, skin=0))
    gltf.nodes = nodes
    gltf.skins = [pygltflib.Skin(joints=list(range(1, len(names) + 1)), inverseBindMatrices=ibm_acc, skeleton=1)]
    gltf.scenes = [pygltflib.Scene(nodes=[0, len(nodes) - 1])]
    gltf.scene = 0
    gltf.set_binary_blob(builder.blob())
    gltf.buffers[0].byteLength = len(builder.blob())
    path.write_bytes(gltf_bytes(gltf, binary=path.suffix == ".glb"))
    return path


def write_usd(spec: RigSpec, path: Path) -> Path:
    from pxr import Gf, Usd, UsdGeom, UsdSkel, Vt

    names, parents, P, Qw = build(spec)
    t, q, s, W = local_rest(names, parents, P, Qw, np.eye(4))
    stage = Usd.Stage.CreateNew(str(path))
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.y)
    UsdGeom.SetStageMetersPerUnit(stage, 1.0)
    root = UsdSkel.Root.Define(stage, "/Character")
    stage.SetDefaultPrim(root.GetPrim())
    skel = UsdSkel.Skeleton.Define(stage, "/Character/Skeleton")
    paths = []
    for j, n in enumerate(names):
        paths.append(n if parents[j] < 0 else paths[parents[j]] + "/" + n)
    skel.CreateJointsAttr().Set(Vt.TokenArray(paths))
    local = [trs_matrix(t[j], q[j], np.ones(3)) for j in range(len(names))]
    skel.CreateRestTransformsAttr().Set(Vt.Matrix4dArray([Gf.Matrix4d(*m.T.reshape(-1).tolist()) for m in local]))
    skel.CreateBindTransformsAttr().Set(Vt.Matrix4dArray([Gf.Matrix4d(*w.T.reshape(-1).tolist()) for w in W]))
    V, F, JI, WT = _mesh(names, parents, P)
    mesh = UsdGeom.Mesh.Define(stage, "/Character/Body")
    mesh.CreatePointsAttr().Set(Vt.Vec3fArray([Gf.Vec3f(*map(float, v)) for v in V]))
    mesh.CreateFaceVertexCountsAttr().Set(Vt.IntArray([3] * len(F)))
    mesh.CreateFaceVertexIndicesAttr().Set(Vt.IntArray(F.reshape(-1).tolist()))
    binding = UsdSkel.BindingAPI.Apply(mesh.GetPrim())
    binding.CreateSkeletonRel().SetTargets([skel.GetPath()])
    binding.CreateJointIndicesPrimvar(False, 4).Set(Vt.IntArray(JI.reshape(-1).tolist()))
    binding.CreateJointWeightsPrimvar(False, 4).Set(Vt.FloatArray(WT.reshape(-1).tolist()))
    binding.CreateGeomBindTransformAttr().Set(Gf.Matrix4d(1.0))
    UsdSkel.BindingAPI.Apply(root.GetPrim()).CreateSkeletonRel().SetTargets([skel.GetPath()])
    stage.GetRootLayer().Save()
    return path


def write_bvh(spec: RigSpec, path: Path) -> Path:
    from motiongen.core.motion import Motion
    from motiongen.core.skeleton import Skeleton
    from motiongen.exporters import export

    names, parents, P, _ = build(spec)
    offsets = np.array([P[j] - (P[p] if p >= 0 else 0) for j, p in enumerate(parents)])
    offsets[0] = P[0]
    sk = Skeleton(tuple(names), parents, offsets)
    m = Motion(sk, 30.0, R.identity((2, len(names))), np.tile(P[0], (2, 1)), "rig")
    export(m, path, scale=spec.units)
    return path


MIXAMO = RigSpec(
    names={**{n: "mixamorig:" + n for n in CANON.names}, "LowerBack": None, "Neck1": None, "Neck": "mixamorig:Neck",
           "Spine": "mixamorig:Spine", "Spine1": "mixamorig:Spine1"},
    extra=[("mixamorig:LeftHandIndex1", "mixamorig:LeftHand", (0.08, 0.0, 0.0)), ("mixamorig:RightHandIndex1", "mixamorig:RightHand", (-0.08, 0.0, 0.0)),
           ("mixamorig:HeadTop_End", "mixamorig:Head", (0.0, 0.18, 0.0))],
    a_pose_deg=40.0, random_rest=True,
    # Mixamo's armature: centimetres under a 0.01 scale, turned (a glTF from Blender keeps the armature's transform)
    above=trs_matrix(np.array([0.0, 0.0, 0.0]), R.from_axis_angle(np.array([0.0, 1.0, 0.0]), np.pi / 2), np.full(3, 0.01)),
)

UNREAL = RigSpec(
    names={"Hips": "pelvis", "LowerBack": None, "Spine": "spine_01", "Spine1": "spine_02", "Neck": "neck_01", "Neck1": None, "Head": "head",
           **{s + n: v.format(c) for s, c in (("Left", "l"), ("Right", "r")) for n, v in
              (("UpLeg", "thigh_{}"), ("Leg", "calf_{}"), ("Foot", "foot_{}"), ("ToeBase", "ball_{}"), ("Shoulder", "clavicle_{}"),
               ("Arm", "upperarm_{}"), ("ForeArm", "lowerarm_{}"), ("Hand", "hand_{}"))}},
    extra=[("upperarm_twist_01_l", "upperarm_l", (0.1, 0.0, 0.0)), ("calf_twist_01_r", "calf_r", (0.0, -0.1, 0.0)),
           ("ik_foot_root", "root", (0.0, 0.0, 0.0))],
    root_above_hips="root", random_rest=True, leg_scale=0.8,
)

CC = RigSpec(
    names={"Hips": "CC_Base_Hip", "LowerBack": None, "Spine": "CC_Base_Waist", "Spine1": "CC_Base_Spine02", "Neck": "CC_Base_NeckTwist01",
           "Neck1": None, "Head": "CC_Base_Head",
           **{s + n: f"CC_Base_{c}_{v}" for s, c in (("Left", "L"), ("Right", "R")) for n, v in
              (("UpLeg", "Thigh"), ("Leg", "Calf"), ("Foot", "Foot"), ("ToeBase", "ToeBase"), ("Shoulder", "Clavicle"),
               ("Arm", "Upperarm"), ("ForeArm", "Forearm"), ("Hand", "Hand"))}},
    extra=[("CC_Base_L_Index1", "CC_Base_L_Hand", (0.08, 0.0, 0.0))], random_rest=True, arm_scale=1.2,
)

RIGIFY = RigSpec(
    names={"Hips": "DEF-spine", "LowerBack": None, "Spine": "DEF-spine.001", "Spine1": "DEF-spine.002", "Neck": "DEF-spine.004",
           "Neck1": "DEF-spine.005", "Head": "DEF-spine.006",
           **{s + n: f"DEF-{v}.{c}" for s, c in (("Left", "L"), ("Right", "R")) for n, v in
              (("UpLeg", "thigh"), ("Leg", "shin"), ("Foot", "foot"), ("ToeBase", "toe"), ("Shoulder", "shoulder"),
               ("Arm", "upper_arm"), ("ForeArm", "forearm"), ("Hand", "hand"))}},
    extra=[("DEF-thigh.L.001", "DEF-thigh.L", (0.0, -0.2, 0.0))], units=0.01,
)

BIOVISION = RigSpec(
    names={"Hips": "Hips", "LowerBack": "ToSpine", "Spine": "Spine", "Spine1": "Chest", "Neck": "Neck", "Neck1": None, "Head": "Head",
           **{s + n: (None if v is None else s + v) for s in ("Left", "Right") for n, v in
              (("UpLeg", "UpLeg"), ("Leg", "LowLeg"), ("Foot", "Foot"), ("ToeBase", None), ("Shoulder", "Collar"),
               ("Arm", "UpArm"), ("ForeArm", "LowArm"), ("Hand", "Hand"))}},
    arm_scale=1.2, units=0.01,
)
