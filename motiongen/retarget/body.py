"""A glTF or USD rig's own skinned mesh as a :class:`~motiongen.core.mesh.BodyMesh`, so that a
rig's character can go into the *other* format (a Mixamo glb's body in a UsdSkel asset, a UsdSkel
character's body in a glb).

Every skinned mesh bound to the rig's skeleton is posed at the rig's rest pose with its own skinning —
``p = sum_k w_k * RestWorld[j_k] * Bind_k * p_mesh``, where ``Bind`` is the glTF skin's inverse bind
matrix, or UsdSkel's ``inverse(bindTransform) * geomBindTransform`` — which puts it in the world, in
meters, +Y up, exactly where the rig's viewer shows it at rest: the bind pose of the skeleton
:func:`motiongen.exporters.rig.rig_motion` gives motiongen's writers (its root at the rig's rest
position). The meshes are merged into one.

What crosses: vertices, triangles (polygons fanned), vertex normals (the file's, turned with the
skinning; computed from the faces where the file has none), and joint influences, the four largest
per vertex renormalised to sum to 1 (glTF's JOINTS_0/WEIGHTS_0 convention; a vertex with no weight
follows the root joint). What does not: materials, UVs and textures, blend shapes, meshes that are not
skinned — those stay with the rig's own format, where the writer keeps its document whole.
"""

from __future__ import annotations

import numpy as np

from motiongen.errors import ExportError

INFLUENCES = 4   # joint influences per vertex that motiongen's writers store


def rig_body_mesh(rig):
    """The rig's skinned meshes as one :class:`BodyMesh` on the rig's joints (see the module doc), or None
    when the rig has none (a BVH rig, a skeleton-only file). Computed once per rig."""
    if "_body_mesh" not in rig.extra:
        if rig.format == "gltf":
            parts = _gltf_parts(rig)
        elif rig.format == "usd":
            parts = _usd_parts(rig)
        else:
            parts = []
        rig.extra["_body_mesh"] = _merge(rig, parts) if parts else None
    return rig.extra["_body_mesh"]


def _pose(rig, points: np.ndarray, joints: np.ndarray, weights: np.ndarray, bind: np.ndarray,
          normals: np.ndarray | None) -> tuple[np.ndarray, np.ndarray | None]:
    """Points (V, 3) skinned at the rig's rest: joints (V, K) rig joint indices, weights (V, K), bind
    (V, K, 4, 4) each influence's bind matrix (column vectors). Returns world points and normals."""
    rest = rig.rest_world()                                   # (J, 4, 4), meters, +Y up
    M = np.einsum("vk,vkij->vij", weights, rest[joints] @ bind)  # blended skinning matrix per vertex
    p = np.einsum("vij,vj->vi", M[:, :3, :3], points) + M[:, :3, 3]
    n = None
    if normals is not None:
        n = np.einsum("vji,vj->vi", np.linalg.inv(M[:, :3, :3]), normals)   # inverse transpose
        n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
    return p, n


def _top_influences(joints: np.ndarray, weights: np.ndarray, root: int) -> tuple[np.ndarray, np.ndarray]:
    """(V, K) influences -> the INFLUENCES largest per vertex, renormalised; a vertex without weight
    follows the root."""
    V, K = weights.shape
    weights = np.array(weights, dtype=np.float64, copy=True)
    # one joint named twice on a vertex (legal in UsdSkel) is one influence: its weights summed
    for a in range(K):
        for b in range(a + 1, K):
            same = (joints[:, a] == joints[:, b]) & (weights[:, b] != 0)
            weights[same, a] += weights[same, b]
            weights[same, b] = 0.0
    if K < INFLUENCES:
        joints = np.concatenate([joints, np.zeros((V, INFLUENCES - K), dtype=joints.dtype)], axis=1)
        weights = np.concatenate([weights, np.zeros((V, INFLUENCES - K))], axis=1)
    order = np.argsort(-weights, axis=1, kind="stable")[:, :INFLUENCES]
    j = np.take_along_axis(joints, order, axis=1)
    w = np.clip(np.take_along_axis(weights, order, axis=1), 0.0, None)
    total = w.sum(axis=1, keepdims=True)
    none = total[:, 0] <= 1e-12
    w = np.where(none[:, None], np.array([1.0, 0.0, 0.0, 0.0]), w / np.maximum(total, 1e-12))
    j = np.where(none[:, None], root, j)
    j = np.where(w > 0, j, 0)
    return j.astype(np.int64), w


def _merge(rig, parts):
    import trimesh

    from motiongen.core.mesh import BodyMesh

    root = int(np.nonzero(rig.parents < 0)[0][0])
    verts, faces, normals, joints, weights = [], [], [], [], []
    base = 0
    for p, f, n, j, w in parts:
        if n is None:
            n = trimesh.Trimesh(p, f, process=False).vertex_normals
        j, w = _top_influences(j, w, root)
        verts.append(p)
        faces.append(f + base)
        normals.append(n)
        joints.append(j)
        weights.append(w)
        base += len(p)
    n = np.concatenate(normals)    # unit already (turned and normalised, or trimesh's)
    bad = ~np.isfinite(n).all(axis=1) | (np.linalg.norm(n, axis=1) < 0.5)
    n[bad] = [0.0, 1.0, 0.0]   # a degenerate vertex (no area around it) gets an arbitrary unit normal
    return BodyMesh(np.concatenate(verts), n, np.concatenate(faces), np.concatenate(joints), np.concatenate(weights))


# ---- glTF ----------------------------------------------------------------------------------------

def _gltf_parts(rig) -> list:
    from motiongen.mocap.gltf import gltf_accessor

    gltf = rig.doc
    where = rig.path
    node_to_joint = {n: i for i, n in enumerate(rig.joint_nodes)}
    parts = []
    for node in gltf.nodes:
        if node.mesh is None or node.skin is None:
            continue
        skin = gltf.skins[node.skin]
        slots = [node_to_joint.get(n) for n in skin.joints]
        if any(s is None for s in slots):
            continue   # skinned to another skeleton than the rig's
        slots = np.array(slots)
        if skin.inverseBindMatrices is not None:
            ibm = gltf_accessor(gltf, skin.inverseBindMatrices, where).astype(np.float64).reshape(-1, 4, 4).transpose(0, 2, 1)
        else:
            ibm = np.tile(np.eye(4), (len(slots), 1, 1))
        for prim in gltf.meshes[node.mesh].primitives:
            if prim.mode not in (None, 4):
                continue   # points, lines, strips: not a surface motiongen's writers carry
            a = prim.attributes
            if a.POSITION is None or a.JOINTS_0 is None or a.WEIGHTS_0 is None:
                continue
            try:
                p = _floats(gltf, a.POSITION, where)
                j = gltf_accessor(gltf, a.JOINTS_0, where).astype(np.int64)
                w = _weights(gltf, a.WEIGHTS_0, where)
                if getattr(a, "JOINTS_1", None) is not None and getattr(a, "WEIGHTS_1", None) is not None:
                    j = np.concatenate([j, gltf_accessor(gltf, a.JOINTS_1, where).astype(np.int64)], axis=1)
                    w = np.concatenate([w, _weights(gltf, a.WEIGHTS_1, where)], axis=1)
                n = _floats(gltf, a.NORMAL, where) if a.NORMAL is not None else None
                f = (gltf_accessor(gltf, prim.indices, where).reshape(-1) if prim.indices is not None
                     else np.arange(len(p))).astype(np.int64).reshape(-1, 3)
            except Exception as e:
                raise ExportError(f"{rig.path}: cannot read mesh {gltf.meshes[node.mesh].name!r} of the rig "
                                  f"({type(e).__name__}: {e})") from None
            if j.max(initial=0) >= len(slots):
                raise ExportError(f"{rig.path}: mesh {gltf.meshes[node.mesh].name!r} names joint slot {int(j.max())}, but its "
                                  f"skin has {len(slots)} joints")
            joints = slots[j]
            posed, normals = _pose(rig, p, joints, w, ibm[j], n)
            parts.append((posed, f, normals, joints, w))
    return parts


def _weights(gltf, index: int, where) -> np.ndarray:
    """A WEIGHTS_n accessor as floats (normalized unsigned byte/short weights scaled to 0..1)."""
    from motiongen.mocap.gltf import gltf_accessor

    raw = gltf_accessor(gltf, index, where)
    if raw.dtype == np.uint8:
        return raw / 255.0
    if raw.dtype == np.uint16:
        return raw / 65535.0
    return raw.astype(np.float64)


def _floats(gltf, index: int, where) -> np.ndarray:
    """A POSITION/NORMAL accessor as floats: normalized integers (KHR_mesh_quantization) mapped to [-1, 1] or
    [0, 1] as the glTF spec says, other integers as their values."""
    from motiongen.mocap.gltf import gltf_accessor

    raw = gltf_accessor(gltf, index, where)
    if raw.dtype.kind in "iu" and gltf.accessors[index].normalized:
        return np.maximum(raw.astype(np.float64) / float(np.iinfo(raw.dtype).max), -1.0)
    return raw.astype(np.float64)


# ---- USD ------------------------------------------------------------------------------------------

def _usd_parts(rig) -> list:
    """The skinned meshes UsdSkel itself binds to the rig's skeleton (``UsdSkel.Cache``: skinning queries
    resolve inherited bindings, joint orders and rigid influences as usdview does); meshes outside a
    SkelRoot are not skinned in USD, so they are not the character's body either."""
    from pxr import Usd, UsdGeom, UsdSkel

    stage = rig.doc
    skel_prim = stage.GetPrimAtPath(rig.extra["skeleton_path"])
    root = UsdSkel.Root.Find(skel_prim)
    skel = UsdSkel.Skeleton(skel_prim)
    bind = skel.GetBindTransformsAttr().Get()
    if not root or bind is None or len(bind) != rig.num_joints:
        return []   # no SkelRoot or no bind pose: nothing is skinned to this skeleton
    inv_bind = np.linalg.inv(np.array([np.array(m, dtype=np.float64).T for m in bind]))   # Gf row vectors -> columns
    joint_index = {j: i for i, j in enumerate(rig.joint_nodes)}
    # the rig's rest world is (up, meters) @ skeleton's local-to-world @ skeleton space; bind transforms and
    # geomBindTransform live in the skeleton's space, so p_world = RestWorld[j] @ inv(bind[j]) @ geomBind @ p
    cache = UsdSkel.Cache()
    predicate = Usd.TraverseInstanceProxies()
    cache.Populate(root, predicate)
    parts = []
    for binding in cache.ComputeSkelBindings(root, predicate):
        if binding.GetSkeleton().GetPrim().GetPath() != skel_prim.GetPath():
            continue
        for query in binding.GetSkinningTargets():
            prim = query.GetPrim()
            if not prim.IsA(UsdGeom.Mesh) or not query.HasJointInfluences():
                continue
            mesh = UsdGeom.Mesh(prim)
            points = mesh.GetPointsAttr().Get(Usd.TimeCode.EarliestTime())
            counts = mesh.GetFaceVertexCountsAttr().Get()
            indices = mesh.GetFaceVertexIndicesAttr().Get()
            if points is None or counts is None or indices is None:
                continue
            p = np.array(points, dtype=np.float64)
            influences = query.ComputeVaryingJointInfluences(len(p))   # rigid bindings expanded to every point
            if not influences:
                raise ExportError(f"{rig.path}: mesh {prim.GetPath()}: its joint influences do not fit its {len(p)} points")
            k = query.GetNumInfluencesPerComponent()
            ji = np.array(influences[0], dtype=np.int64).reshape(len(p), k)
            jw = np.array(influences[1], dtype=np.float64).reshape(len(p), k)
            order = query.GetJointOrder()
            if order:   # the mesh's own joint order: map to the skeleton's
                try:
                    slots = np.array([joint_index[str(j)] for j in order])
                except KeyError as e:
                    raise ExportError(f"{rig.path}: mesh {prim.GetPath()} is bound to joint {e.args[0]!r}, not one of "
                                      "the skeleton's") from None
            else:
                slots = np.arange(rig.num_joints)
            if ji.max(initial=0) >= len(slots):
                raise ExportError(f"{rig.path}: mesh {prim.GetPath()} names joint {int(ji.max())}, but it is bound to "
                                  f"{len(slots)} joints")
            joints = slots[ji]
            geom_bind = np.array(query.GetGeomBindTransform(), dtype=np.float64).T
            normals_attr = mesh.GetNormalsAttr().Get()
            n = None
            if normals_attr is not None and len(normals_attr) == len(p) and mesh.GetNormalsInterpolation() in (
                    UsdGeom.Tokens.vertex, UsdGeom.Tokens.varying):
                n = np.array(normals_attr, dtype=np.float64)
            posed, normals = _pose(rig, p, joints, jw, inv_bind[joints] @ geom_bind, n)
            faces = _fan(np.array(counts, dtype=np.int64), np.array(indices, dtype=np.int64))
            if mesh.GetOrientationAttr().Get() == UsdGeom.Tokens.leftHanded:
                faces = faces[:, ::-1]   # glTF and motiongen's writers wind counter-clockwise
            parts.append((posed, faces, normals, joints, jw))
    return parts


def _fan(counts: np.ndarray, indices: np.ndarray) -> np.ndarray:
    """Polygons (face vertex counts, indices) -> triangles (F, 3), each polygon fanned from its first vertex."""
    starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
    tris = [np.stack([np.full(c - 2, s), s + np.arange(1, c - 1), s + np.arange(2, c)], axis=1)
            for s, c in zip(starts, counts) if c >= 3]
    if not tris:
        return np.zeros((0, 3), dtype=np.int64)
    return indices[np.concatenate(tris)]
