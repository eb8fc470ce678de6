"""Read written assets back through their own libraries, for tests and previews.

Each reader returns a :class:`ReadBack`: joint names, key times (seconds) and world joint positions
(T, J, 3) in meters, computed by the format's own machinery, independently of the writer:

* USD: ``UsdSkel.Cache`` -> ``SkeletonQuery.ComputeJointWorldTransforms`` at every time code of the
  ``AnimQuery``; positions in the stage's units scaled to meters with ``metersPerUnit``.
* glTF: pygltflib parses the file; forward kinematics of the node TRS data at every sampler key
  (our own FK from node data, not the writer's arrays).
* BVH: :meth:`motiongen.exporters.bvh.BVHDocument.parse` and FK of the channels.
* FBX: Blender's FBX importer (:mod:`motiongen.blender`), the armature evaluated by Blender at every
  frame of its take: bone heads in the world, turned from Blender's Z up to +Y up.

Importing this module imports no optional library; each reader imports its own.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from motiongen.core import rotations as R


@dataclass(frozen=True)
class ReadBack:
    """What an asset says about its joints.

    Attributes:
        names: (J,) joint names in the file's joint order.
        times: (T,) seconds of the keys / time codes.
        positions: (T, J, 3) world joint positions, meters.
        fps: frames per second stated by the file (USD ``timeCodesPerSecond``, BVH ``1/Frame Time``,
            glTF ``asset.extras["fps"]`` or the key spacing).
        parents: (J,) int parent index of each joint in this joint order (-1 for roots), from the
            file's hierarchy (USD joint paths, glTF node children, BVH nesting).
    """

    names: tuple[str, ...]
    times: np.ndarray
    positions: np.ndarray
    fps: float
    parents: np.ndarray | None = None


# --------------------------------------------------------------------------------------------------
# USD


def read_usd(path: str | os.PathLike) -> ReadBack:
    """Joint world positions of the first Skeleton in a USD file (any of .usda/.usdc/.usd/.usdz)."""
    from pxr import Usd, UsdGeom, UsdSkel

    stage = Usd.Stage.Open(str(path))
    if stage is None:
        raise ValueError(f"USD could not open {path}")
    skel_prim = next((p for p in stage.Traverse() if p.IsA(UsdSkel.Skeleton)), None)
    if skel_prim is None:
        raise ValueError(f"{path} has no Skeleton prim")
    root = UsdSkel.Root.Find(skel_prim)
    cache = UsdSkel.Cache()
    cache.Populate(root, Usd.PrimDefaultPredicate)
    query = cache.GetSkelQuery(UsdSkel.Skeleton(skel_prim))
    anim = query.GetAnimQuery()
    codes = list(anim.GetJointTransformTimeSamples()) if anim else []
    if not codes:
        codes = [Usd.TimeCode.Default()]
    xf = UsdGeom.XformCache()
    out = []
    for code in codes:
        xf.SetTime(Usd.TimeCode(code) if not isinstance(code, Usd.TimeCode) else code)
        m = np.array(query.ComputeJointWorldTransforms(xf), dtype=np.float64)  # row-vector: t in row 3
        out.append(m[:, 3, :3])
    positions = np.stack(out) * UsdGeom.GetStageMetersPerUnit(stage)
    skel = UsdSkel.Skeleton(skel_prim)
    names = skel.GetJointNamesAttr().Get()
    if not names:
        names = [str(t).rsplit("/", 1)[-1] for t in query.GetJointOrder()]
    tcps = stage.GetTimeCodesPerSecond()
    times = np.array([0.0 if isinstance(c, Usd.TimeCode) else float(c) for c in codes]) / tcps
    tokens = [str(t) for t in query.GetJointOrder()]
    where = {t: i for i, t in enumerate(tokens)}
    parents = np.array([where.get(t.rsplit("/", 1)[0], -1) if "/" in t else -1 for t in tokens])
    return ReadBack(tuple(str(n) for n in names), times, positions, float(tcps), parents)


def usd_joint_world_positions(path: str | os.PathLike) -> np.ndarray:
    """(T, J, 3) world joint positions (meters) at every time code of the file's SkelAnimation."""
    return read_usd(path).positions


def usd_skinned_points(path: str | os.PathLike, time_code: float) -> np.ndarray:
    """(V, 3) world positions of the skinned body mesh at ``time_code``, skinned by UsdSkel itself."""
    from pxr import Usd, UsdGeom, UsdSkel

    stage = Usd.Stage.Open(str(path))
    skel_prim = next(p for p in stage.Traverse() if p.IsA(UsdSkel.Skeleton))
    root = UsdSkel.Root.Find(skel_prim)
    cache = UsdSkel.Cache()
    cache.Populate(root, Usd.PrimDefaultPredicate)
    query = cache.GetSkelQuery(UsdSkel.Skeleton(skel_prim))
    xf = UsdGeom.XformCache(time_code)
    skinning = query.ComputeSkinningTransforms(time_code)
    for binding in cache.ComputeSkelBindings(root, Usd.PrimDefaultPredicate):
        for sq in binding.GetSkinningTargets():
            mesh = UsdGeom.Mesh(sq.GetPrim())
            points = mesh.GetPointsAttr().Get(time_code)
            sq.ComputeSkinnedPoints(skinning, points, time_code)
            world = np.array(points, dtype=np.float64)
            m = np.array(xf.GetLocalToWorldTransform(skel_prim))  # skinned points are in skeleton space
            return world @ m[:3, :3] + m[3, :3]
    raise ValueError(f"{path} has no skinned mesh")


# --------------------------------------------------------------------------------------------------
# glTF

from motiongen.mocap.gltf import gltf_accessor  # noqa: E402 - the one accessor reader


def _gltf_load(path):
    import pygltflib

    return pygltflib.GLTF2.load(str(path))


def read_gltf(path: str | os.PathLike) -> ReadBack:
    """Joint world positions at every key of the first animation, by FK of the node TRS data.

    The joints are ``skins[0].joints`` when there is a skin, else every node without a mesh (in node
    order). Channels are evaluated at the union of their key times (LINEAR: component-wise
    interpolation, rotations renormalised; STEP: previous key). Nodes without a channel keep their
    static TRS (or ``matrix``).
    """
    path = Path(path)
    gltf = _gltf_load(path)
    times, world = _gltf_world(gltf, path)
    joints = _gltf_joints(gltf)
    positions = world[joints][:, :, :3, 3].transpose(1, 0, 2)
    extras = gltf.asset.extras or {}
    K = len(times)
    fps = float(extras.get("fps", 0.0)) or (1.0 / float(np.median(np.diff(times))) if K > 1 else 0.0)
    names = tuple(gltf.nodes[j].name or f"node{j}" for j in joints)
    node_parent = {c: i for i, n in enumerate(gltf.nodes) for c in (n.children or [])}
    where = {node: k for k, node in enumerate(joints)}
    parents = []
    for node in joints:  # nearest ancestor that is a joint
        p = node_parent.get(node)
        while p is not None and p not in where:
            p = node_parent.get(p)
        parents.append(-1 if p is None else where[p])
    return ReadBack(names, times, positions, fps, np.array(parents))


def gltf_skinned_points(path: str | os.PathLike, key: int) -> np.ndarray:
    """(V, 3) world positions of the skinned mesh of ``skins[0]`` at animation key ``key``.

    Linear blend skinning as the glTF spec defines it: ``sum_k w_k * (world(joint_k) @ IBM_k) @ v``,
    with the inverse bind matrices read from the file (column-major) and the joints' world matrices
    from node FK; the mesh node's own transform is ignored, as the spec requires.
    """
    path = Path(path)
    gltf = _gltf_load(path)
    if not gltf.skins:
        raise ValueError(f"{path} has no skin")
    _, world = _gltf_world(gltf, path)
    skin_index = 0
    node = next(n for n in gltf.nodes if n.skin == skin_index and n.mesh is not None)
    prim = gltf.meshes[node.mesh].primitives[0]
    skin = gltf.skins[skin_index]
    ibm = gltf_accessor(gltf, skin.inverseBindMatrices, path).astype(np.float64).reshape(-1, 4, 4).transpose(0, 2, 1)
    joint_world = world[list(skin.joints), key]  # (J, 4, 4)
    skinning = joint_world @ ibm
    v = gltf_accessor(gltf, prim.attributes.POSITION, path).astype(np.float64)
    ji = gltf_accessor(gltf, prim.attributes.JOINTS_0, path).astype(np.int64)
    jw = gltf_accessor(gltf, prim.attributes.WEIGHTS_0, path).astype(np.float64)
    vh = np.concatenate([v, np.ones((len(v), 1))], axis=1)
    out = np.zeros((len(v), 4))
    for k in range(4):
        out += jw[:, k:k + 1] * np.einsum("vab,vb->va", skinning[ji[:, k]], vh)
    return out[:, :3]


def _gltf_joints(gltf) -> list[int]:
    return list(gltf.skins[0].joints) if gltf.skins else [i for i, n in enumerate(gltf.nodes) if n.mesh is None]


def _gltf_world(gltf, path: Path) -> tuple[np.ndarray, np.ndarray]:
    """(key times (K,), world matrices (N, K, 4, 4) of every node, column-vector convention)."""
    N = len(gltf.nodes)
    parent = np.full(N, -1)
    for i, node in enumerate(gltf.nodes):
        for c in node.children or []:
            parent[c] = i
    anim = gltf.animations[0] if gltf.animations else None
    channels = []
    key_times: list[np.ndarray] = []
    if anim is not None:
        for ch in anim.channels:
            sampler = anim.samplers[ch.sampler]
            times = gltf_accessor(gltf, sampler.input, path)[:, 0].astype(np.float64)
            values = gltf_accessor(gltf, sampler.output, path).astype(np.float64)
            if sampler.interpolation == "CUBICSPLINE":
                raise ValueError("CUBICSPLINE samplers are not supported by this read-back")
            channels.append((ch.target.node, ch.target.path, times, values, sampler.interpolation or "LINEAR"))
            key_times.append(times)
    times = np.unique(np.concatenate(key_times)) if key_times else np.zeros(1)
    K = len(times)

    trs = {}
    for i, node in enumerate(gltf.nodes):
        if node.matrix is not None and list(node.matrix) != [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]:
            trs[i] = np.broadcast_to(np.array(node.matrix, np.float64).reshape(4, 4).T, (K, 4, 4)).copy()
            continue
        trs[i] = [
            np.tile(np.array(node.translation if node.translation is not None else [0, 0, 0], np.float64), (K, 1)),
            np.tile(np.array(node.rotation if node.rotation is not None else [0, 0, 0, 1], np.float64), (K, 1)),
            np.tile(np.array(node.scale if node.scale is not None else [1, 1, 1], np.float64), (K, 1)),
        ]
    slot = {"translation": 0, "rotation": 1, "scale": 2}
    for node, prop, t, v, interp in channels:
        if prop in slot and not isinstance(trs[node], np.ndarray):
            trs[node][slot[prop]] = _sample(t, v, times, interp, rotation=prop == "rotation")

    local = np.empty((N, K, 4, 4))
    for i in range(N):
        if isinstance(trs[i], np.ndarray):
            local[i] = trs[i]
            continue
        t, q, s = trs[i]
        m = np.zeros((K, 4, 4))
        m[:, :3, :3] = R.to_matrix(q / np.linalg.norm(q, axis=-1, keepdims=True)) * s[:, None, :]
        m[:, :3, 3] = t
        m[:, 3, 3] = 1.0
        local[i] = m
    world = np.empty_like(local)
    done = np.zeros(N, bool)

    def resolve(i: int) -> np.ndarray:
        if not done[i]:
            world[i] = local[i] if parent[i] < 0 else resolve(parent[i]) @ local[i]
            done[i] = True
        return world[i]

    for i in range(N):
        resolve(i)
    return times, world


def _sample(t: np.ndarray, v: np.ndarray, times: np.ndarray, interp: str, rotation: bool) -> np.ndarray:
    if len(t) == len(times) and np.array_equal(t, times):
        out = v.copy()
    elif interp == "STEP":
        out = v[np.clip(np.searchsorted(t, times, side="right") - 1, 0, len(t) - 1)]
    else:
        out = np.stack([np.interp(times, t, v[:, k]) for k in range(v.shape[1])], axis=1)
    if rotation:
        out /= np.linalg.norm(out, axis=-1, keepdims=True)
    return out


def gltf_joint_world_positions(path: str | os.PathLike) -> np.ndarray:
    """(T, J, 3) world joint positions (meters) at every animation key, FK of the glTF node data."""
    return read_gltf(path).positions


# --------------------------------------------------------------------------------------------------
# BVH


def read_bvh(path: str | os.PathLike, scale: float | None = None) -> ReadBack:
    """Joint world positions of a BVH file written in ``scale`` meters per unit (default: like the
    writer and the reader — CMU units for CMU joint names, else centimeters), through the minimal
    parser in :mod:`motiongen.exporters.bvh`."""
    from motiongen.exporters.bvh import CMU_MARKERS, CMU_SCALE, DEFAULT_SCALE, BVHDocument, document_world_positions

    doc = BVHDocument.parse(Path(path).read_text(), path=str(path))
    if scale is None:
        scale = CMU_SCALE if CMU_MARKERS <= {j.name for j in doc.joints} else DEFAULT_SCALE
    doc.scale = float(scale)
    positions = document_world_positions(doc)
    times = np.arange(doc.frames.shape[0]) * doc.frame_time
    return ReadBack(tuple(j.name for j in doc.joints), times, positions, 1.0 / doc.frame_time,
                    np.array([j.parent for j in doc.joints]))


def bvh_joint_world_positions(path: str | os.PathLike, scale: float | None = None) -> np.ndarray:
    """(T, J, 3) world joint positions (meters) of a BVH file, joints in file order."""
    return read_bvh(path, scale).positions


# --------------------------------------------------------------------------------------------------
# FBX


def read_fbx(path: str | os.PathLike) -> ReadBack:
    """Joint world positions of an FBX file's armature at every frame of its take, evaluated by Blender
    (its FBX importer, then ``scene.frame_set`` per frame); meters, +Y up; fps from the file's time mode.
    A file Blender cannot read raises MotionFormatError (one line)."""
    import tempfile

    from motiongen import blender
    from motiongen.errors import MotionFormatError

    with tempfile.TemporaryDirectory(prefix="motiongen-fbx-") as work:
        out = Path(work) / "positions.npy"
        try:
            info = blender.call("read_fbx", feature="reading FBX", fbx=str(Path(path).resolve()), out=str(out))
        except blender.BlenderMissing:
            raise
        except blender.BlenderError as e:
            raise MotionFormatError(str(e).removeprefix(f"{Path(path).resolve()}: "), path) from None
        positions = np.load(out)
    fps = float(info["fps"])
    times = np.arange(len(positions)) / fps
    return ReadBack(tuple(info["names"]), times, positions, fps, np.array(info["parents"]))


def read_asset(path: str | os.PathLike) -> ReadBack:
    """Read any asset the exporters write, by extension, with the reader the registry names for it."""
    from motiongen.errors import ExportError
    from motiongen.registry import spec_for_path

    spec = spec_for_path(path)
    if spec is None:
        raise ExportError(f"cannot tell the format of {os.fspath(path)!r} from its extension")
    return spec.read(path)
