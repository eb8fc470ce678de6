"""A user's character rig, read from a skinned glTF/glb, a UsdSkel USD file or a BVH hierarchy.

A :class:`Rig` is the skeleton exactly as the file has it — joint names, parents, each joint's rest
transform in its parent's frame (translation, rotation, scale: any rest pose, T, A or other) and the
transform of whatever sits above the skeleton's root (an armature node with a scale of 0.01 and a
90° turn, a SkelRoot's xform) — plus the loaded document, which the writers reuse so that the
character's own mesh, skin weights and materials go into the asset unchanged.

Conventions (docs/architecture.md §2): meters, +Y up, quaternions xyzw, matrices for column vectors. A rig's own
units come in through its transforms (a centimetre rig has a 0.01 scale above its root, or
centimetre offsets: :attr:`Rig.unit_scale` says which).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from motiongen.core import rotations as R
from motiongen.errors import MotionFormatError


def trs_matrix(t, q, s) -> np.ndarray:
    """(..., 4, 4) from translation (..., 3), rotation xyzw (..., 4), scale (..., 3)."""
    t, q, s = (np.asarray(x, dtype=np.float64) for x in (t, q, s))
    m = np.zeros(np.broadcast_shapes(t.shape[:-1], q.shape[:-1], s.shape[:-1]) + (4, 4))
    m[..., :3, :3] = R.to_matrix(q) * s[..., None, :]
    m[..., :3, 3] = t
    m[..., 3, 3] = 1.0
    return m


def decompose(m: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(..., 4, 4) without shear -> translation, rotation xyzw, scale (a negative determinant flips x)."""
    m = np.asarray(m, dtype=np.float64)
    t = m[..., :3, 3]
    s = np.linalg.norm(m[..., :3, :3], axis=-2)
    rot = m[..., :3, :3] / np.maximum(s[..., None, :], 1e-12)
    flip = np.linalg.det(rot) < 0
    s = np.where(flip[..., None], s * np.array([-1.0, 1.0, 1.0]), s)
    rot = np.where(flip[..., None, None], rot * np.array([-1.0, 1.0, 1.0])[None, :], rot)
    return t, R.normalize(R.from_matrix(rot)), s


@dataclass(eq=False)
class Rig:
    """A character's skeleton as its file has it (see the module doc).

    names (J,), parents (J,) (-1 for the root; parents before children), rest_t (J, 3), rest_q (J, 4)
    xyzw, rest_s (J, 3): each joint's rest transform in its parent's frame (the root's in ``above``'s);
    ``above`` (4, 4): the world transform of what sits above the root (identity if nothing);
    ``format``: "gltf", "usd" or "bvh"; ``path``; ``doc``: the loader's document (the writers reuse it);
    ``joint_nodes`` (glTF: the node index of each joint; USD: the joint paths).
    """

    names: tuple[str, ...]
    parents: np.ndarray
    rest_t: np.ndarray
    rest_q: np.ndarray
    rest_s: np.ndarray
    above: np.ndarray
    format: str
    path: Path
    doc: Any = None
    joint_nodes: list = field(default_factory=list)
    extra: dict = field(default_factory=dict)

    @property
    def num_joints(self) -> int:
        return len(self.names)

    def rest_local(self) -> np.ndarray:
        return trs_matrix(self.rest_t, self.rest_q, self.rest_s)

    def rest_world(self) -> np.ndarray:
        """(J, 4, 4) rest world transforms (``above`` included; computed once: a rig's rest does not change)."""
        if "_rest_world" not in self.extra:
            local = self.rest_local()
            out = np.empty_like(local)
            for j, p in enumerate(self.parents):
                out[j] = (self.above if p < 0 else out[p]) @ local[j]
            out.setflags(write=False)
            self.extra["_rest_world"] = out
        return self.extra["_rest_world"]

    def rest_positions(self) -> np.ndarray:
        return self.rest_world()[:, :3, 3]

    @property
    def unit_scale(self) -> float:
        """Meters per rig unit at the root (the uniform scale of ``above``)."""
        return float(np.cbrt(abs(np.linalg.det(self.above[:3, :3]))))

    def children(self, j: int) -> list[int]:
        return [k for k, p in enumerate(self.parents) if p == j]


def load_rig(path: str | Path) -> Rig:
    """The rig of a skinned glTF/glb, a USD file with a UsdSkel Skeleton, or a BVH file."""
    path = Path(path)
    if not path.is_file():
        raise MotionFormatError(f"{path}: no such rig file", path)
    ext = path.suffix.lower()
    if ext in (".glb", ".gltf"):
        return _load_gltf(path)
    if ext in (".usd", ".usda", ".usdc", ".usdz"):
        return _load_usd(path)
    if ext == ".bvh":
        return _load_bvh(path)
    if ext == ".fbx":   # through Blender's FBX importer, as a glTF rig (motiongen/retarget/fbx.py)
        from motiongen.retarget.fbx import load_fbx
        return load_fbx(path, _load_gltf)
    raise MotionFormatError(f"{path}: a rig must be a glTF/glb, USD or BVH file, not {ext or 'a file without extension'}", path)


# ---- glTF ----------------------------------------------------------------------------------------

def _node_trs(node) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    if node.matrix is not None and any(abs(v - e) > 0 for v, e in zip(node.matrix, np.eye(4).T.ravel())):
        return decompose(np.asarray(node.matrix, dtype=np.float64).reshape(4, 4).T)
    t = np.asarray(node.translation if node.translation is not None else [0, 0, 0], dtype=np.float64)
    q = np.asarray(node.rotation if node.rotation is not None else [0, 0, 0, 1], dtype=np.float64)
    s = np.asarray(node.scale if node.scale is not None else [1, 1, 1], dtype=np.float64)
    return t, R.normalize(q), s


def _load_gltf(path: Path) -> Rig:
    import pygltflib

    try:
        gltf = pygltflib.GLTF2().load(str(path))
    except Exception as e:  # pygltflib raises many kinds on bad files
        raise MotionFormatError(f"{path}: not a readable glTF file ({type(e).__name__}: {str(e)[:200]})", path) from None
    if not gltf.skins:
        raise MotionFormatError(f"{path}: the glTF has no skin; a rig needs a skinned skeleton (skins[0])", path)
    joints = list(gltf.skins[0].joints)
    parent_of = {c: i for i, n in enumerate(gltf.nodes) for c in (n.children or [])}
    jset = set(joints)
    # joints in parents-before-children order; a joint's parent is its nearest ancestor that is a joint
    def depth(n):
        d = 0
        while n in parent_of:
            n, d = parent_of[n], d + 1
        return d

    order = sorted(joints, key=lambda n: (depth(n), joints.index(n)))
    index = {n: i for i, n in enumerate(order)}
    parents, ts, qs, ss = [], [], [], []
    roots = []
    for n in order:
        p = parent_of.get(n)
        while p is not None and p not in jset:
            p = parent_of.get(p)
        if p is None:
            roots.append(n)
        elif parent_of.get(n) != p:
            raise MotionFormatError(f"{path}: joint node {n} ({gltf.nodes[n].name!r}) has a non-joint node between it and "
                                    "its parent joint; rigs whose joints are not one node tree are not supported", path)
        parents.append(-1 if p is None else index[p])
        t, q, s = _node_trs(gltf.nodes[n])
        ts.append(t), qs.append(q), ss.append(s)
    if len(roots) != 1:
        raise MotionFormatError(f"{path}: the skin's joints form {len(roots)} trees; a rig has one root joint", path)
    above = np.eye(4)
    n = parent_of.get(roots[0])
    chain = []
    while n is not None:
        chain.append(n)
        n = parent_of.get(n)
    for n in reversed(chain):
        above = above @ trs_matrix(*_node_trs(gltf.nodes[n]))
    names = [gltf.nodes[n].name or f"joint{n}" for n in order]
    if len(set(names)) != len(names):
        raise MotionFormatError(f"{path}: joint names repeat; a rig needs unique joint names", path)
    return Rig(tuple(names), np.array(parents), np.array(ts), np.array(qs), np.array(ss), above, "gltf", path, gltf, order)


# ---- USD ------------------------------------------------------------------------------------------

def _load_usd(path: Path) -> Rig:
    from pxr import Usd, UsdGeom, UsdSkel

    stage = Usd.Stage.Open(str(path))
    if stage is None:
        raise MotionFormatError(f"{path}: not a readable USD file", path)
    skel = next((UsdSkel.Skeleton(p) for p in stage.Traverse() if p.IsA(UsdSkel.Skeleton)), None)
    if skel is None:
        raise MotionFormatError(f"{path}: no UsdSkel Skeleton in the stage; a rig needs one", path)
    joints = [str(j) for j in skel.GetJointsAttr().Get() or []]
    rest = skel.GetRestTransformsAttr().Get()
    if not joints or rest is None or len(rest) != len(joints):
        raise MotionFormatError(f"{path}: the Skeleton {skel.GetPath()} needs joints and one restTransform per joint", path)
    index = {j: i for i, j in enumerate(joints)}
    parents = []
    for j in joints:
        parent = j.rsplit("/", 1)[0] if "/" in j else None
        if parent is not None and parent not in index:
            raise MotionFormatError(f"{path}: joint {j!r} has no parent joint {parent!r} in the joint list", path)
        parents.append(-1 if parent is None else index[parent])
    if sum(p < 0 for p in parents) != 1 or any(p >= i for i, p in enumerate(parents)):
        raise MotionFormatError(f"{path}: a rig needs one root joint and parents listed before children", path)
    local = np.array([np.array(m, dtype=np.float64).T for m in rest])   # Gf row-vector matrices -> column vectors
    t, q, s = decompose(local)
    xf = UsdGeom.Xformable(skel.GetPrim()).ComputeLocalToWorldTransform(Usd.TimeCode.Default())
    above = np.array(xf, dtype=np.float64).T
    mpu = UsdGeom.GetStageMetersPerUnit(stage) or 1.0
    up = UsdGeom.GetStageUpAxis(stage)
    if up == UsdGeom.Tokens.z:      # a Z-up stage: turn it to +Y up (x, y, z) -> (x, z, -y)
        above = np.array([[1, 0, 0, 0], [0, 0, 1, 0], [0, -1, 0, 0], [0, 0, 0, 1]], dtype=np.float64) @ above
    above = np.diag([mpu, mpu, mpu, 1.0]) @ above
    names = [j.rsplit("/", 1)[-1] for j in joints]
    if len(set(names)) != len(names):
        names = joints   # leaf names repeat: keep the full joint paths as names
    return Rig(tuple(names), np.array(parents), t, q, s, above, "usd", path, stage, joints,
               {"skeleton_path": str(skel.GetPath())})


# ---- BVH ------------------------------------------------------------------------------------------

def _load_bvh(path: Path) -> Rig:
    from motiongen.mocap.bvh import read_bvh

    motion = read_bvh(path)
    sk = motion.skeleton
    J = sk.num_joints
    t = np.array(sk.offsets, dtype=np.float64)
    t[0] = 0.0   # the root's rest position: the animation gives it
    return Rig(sk.names, np.array(sk.parents), t, np.tile([0.0, 0.0, 0.0, 1.0], (J, 1)), np.ones((J, 3)), np.eye(4),
               "bvh", path, motion, list(range(J)))
