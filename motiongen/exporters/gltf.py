"""glTF 2.0 writer (pygltflib): ``.glb`` (binary container) and ``.gltf`` (JSON, buffer embedded).

A ``.gltf`` file carries its one buffer **embedded** as a base64 ``data:`` URI, so every asset is a
single self-contained file (one path, one SHA-256 in the manifest, one atomic rename); use ``.glb``
for the compact binary form (about 25% smaller).

The document (:func:`gather_gltf`), one function per spec object:

* nodes ``0 .. J-1`` are the joints in the skeleton's order (node ``j`` = joint ``j``), named after
  them, with ``translation`` = the rest offset (the root's: ``offsets[0]``) and identity rotation:
  TRS nodes, meters, +Y up, facing +Z (glTF's own convention, DESIGN §2);
* node ``J`` (when there is a mesh) is the skinned body, a scene root without a transform;
* ``skins[0]``: ``joints = [0 .. J-1]``, ``skeleton = 0``, ``inverseBindMatrices`` = the inverses of
  the joints' world rest transforms, float MAT4 stored column-major (the 16 numbers of Mᵀ of our
  column-vector matrices);
* ``animations[0]`` (named after the motion): one ``rotation`` channel per joint (xyzw, as ours) and
  ``translation`` channels for the root (its world position) and for joints moved by
  ``joint_translations``; ``LINEAR`` samplers sharing one input accessor, ``arange(T) / fps``
  seconds with min/max;
* the mesh primitive: ``POSITION`` (with min/max), ``NORMAL``, ``JOINTS_0`` (UNSIGNED_BYTE, or
  UNSIGNED_SHORT beyond 256 joints), ``WEIGHTS_0`` (float, rows sum to 1), triangle ``indices``;
* ``asset.generator = "motiongen <version>"``, ``asset.extras`` = the asset metadata.

A skin needs a mesh, so ``mesh=None`` writes the joint nodes and their animation without a skin.
The binary data lives in ``gltf.binary_blob()`` (buffer 0) while the document is in memory; the
``.gltf`` writer turns it into the data URI. The files pass the Khronos glTF-Validator with no errors
and no warnings (tests/exporters).
"""

from __future__ import annotations

import base64
from pathlib import Path
from typing import Any

import numpy as np

from motiongen.core.motion import Motion
from motiongen.core.skeleton import Skeleton
import pygltflib  # a required dependency; imported only when a glTF format is used
from pygltflib import GLTF2

from motiongen.errors import ExportError
from motiongen.exporters import _io

GLTF_EXTENSIONS = (".gltf", ".glb")

# componentType and target codes (glTF 2.0 §3.6)
FLOAT, UNSIGNED_BYTE, UNSIGNED_SHORT, UNSIGNED_INT = 5126, 5121, 5123, 5125
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963
_NUMPY = {FLOAT: np.float32, UNSIGNED_BYTE: np.uint8, UNSIGNED_SHORT: np.uint16, UNSIGNED_INT: np.uint32}
_TYPES = {1: "SCALAR", 2: "VEC2", 3: "VEC3", 4: "VEC4", 16: "MAT4"}


# --------------------------------------------------------------------------------------------------
# entry point


def gather(motion: Motion, *, mesh: Any = "default", metadata: dict | None = None) -> "GLTF2":
    """The glTF document of ``motion`` (what :func:`motiongen.exporters.export` hands the
    ``on_document`` hook, then to :func:`write`)."""
    return gather_gltf(motion, mesh=mesh, metadata=metadata)


# --------------------------------------------------------------------------------------------------
# gather


class BufferBuilder:
    """Accumulates binary data, bufferViews and accessors of the single buffer (4-byte aligned)."""

    def __init__(self, gltf: "GLTF2"):
        self.gltf = gltf
        self.chunks: list[bytes] = []
        self.size = 0

    def add_view(self, data: bytes, target: int | None = None) -> int:
        pad = (-self.size) % 4
        if pad:
            self.chunks.append(b"\0" * pad)
            self.size += pad
        view = pygltflib.BufferView(buffer=0, byteOffset=self.size, byteLength=len(data))
        if target is not None:
            view.target = target
        self.chunks.append(data)
        self.size += len(data)
        self.gltf.bufferViews.append(view)
        return len(self.gltf.bufferViews) - 1

    def blob(self) -> bytes:
        data = b"".join(self.chunks)
        return data + b"\0" * ((-len(data)) % 4)


def gather_accessor(builder: BufferBuilder, array: np.ndarray, component_type: int, *,
                    target: int | None = None, minmax: bool = False, width: int | None = None) -> int:
    """Store ``array`` (N, width) (or (N,) scalars) as a new bufferView + accessor; returns its index.

    ``minmax`` records per-component min and max (required for POSITION and animation inputs).
    """
    arr = np.ascontiguousarray(array, dtype=_NUMPY[component_type])
    n = arr.shape[0]
    width = width or (1 if arr.ndim == 1 else int(np.prod(arr.shape[1:])))
    flat = arr.reshape(n, width)
    view = builder.add_view(flat.tobytes(), target)
    acc = pygltflib.Accessor(bufferView=view, byteOffset=0, componentType=component_type, count=n,
                             type=_TYPES[width])
    if minmax:
        cast = float if component_type == FLOAT else int
        acc.min = [cast(x) for x in flat.min(axis=0)]
        acc.max = [cast(x) for x in flat.max(axis=0)]
    builder.gltf.accessors.append(acc)
    return len(builder.gltf.accessors) - 1


def gather_gltf(motion: Motion, *, mesh: Any = "default", metadata: dict | None = None) -> "GLTF2":
    """The complete GLTF2 document of ``motion`` with its binary blob attached."""
    from motiongen.exporters.mesh import BodyMesh, body_mesh

    gltf = GLTF2()
    gltf.asset = gather_asset(motion, metadata)
    builder = BufferBuilder(gltf)
    gather_joint_nodes(gltf, motion.skeleton)
    roots = [0]
    if mesh is not None:
        body = body_mesh(motion.skeleton) if isinstance(mesh, str) else mesh
        if not isinstance(body, BodyMesh):
            raise ExportError(f"mesh must be 'default', None or a BodyMesh, got {type(mesh).__name__}")
        body.check_skeleton(motion.skeleton)
        mesh_index = gather_mesh(gltf, builder, body, motion.skeleton.num_joints)
        skin_index = gather_skin(gltf, builder, motion.skeleton)
        gltf.nodes.append(pygltflib.Node(name="Body", mesh=mesh_index, skin=skin_index))
        roots.append(len(gltf.nodes) - 1)
    gather_animation(gltf, builder, motion)
    gltf.scenes.append(pygltflib.Scene(name=motion.name, nodes=roots))
    gltf.scene = 0
    blob = builder.blob()
    gltf.buffers.append(pygltflib.Buffer(byteLength=len(blob)))
    gltf.set_binary_blob(blob)
    return gltf


def gather_asset(motion: Motion, metadata: dict | None) -> "pygltflib.Asset":
    """``asset``: version 2.0, generator, metadata in ``extras``."""
    from motiongen import __version__

    return pygltflib.Asset(version="2.0", generator=f"motiongen {__version__}",
                           extras=_io.asset_metadata(motion, metadata))


def gather_joint_nodes(gltf: "GLTF2", skeleton: Skeleton) -> None:
    """Nodes 0..J-1: one per joint, translation = rest offset, children = child joints."""
    for j in range(skeleton.num_joints):
        node = pygltflib.Node(name=skeleton.names[j], translation=[float(x) for x in skeleton.offsets[j]])
        children = skeleton.children(j)
        if children:
            node.children = children
        gltf.nodes.append(node)


def gather_skin(gltf: "GLTF2", builder: BufferBuilder, skeleton: Skeleton) -> int:
    """The skin: joints 0..J-1, skeleton root 0, inverse bind matrices (column-major MAT4)."""
    ibm = inverse_bind_matrices(skeleton)  # (J, 4, 4) column-vector convention
    acc = gather_accessor(builder, np.transpose(ibm, (0, 2, 1)).reshape(-1, 16), FLOAT, width=16)
    gltf.skins.append(pygltflib.Skin(name="Skeleton", joints=list(range(skeleton.num_joints)), skeleton=0,
                                     inverseBindMatrices=acc))
    return len(gltf.skins) - 1


def inverse_bind_matrices(skeleton: Skeleton) -> np.ndarray:
    """(J, 4, 4) inverses of the joints' world rest transforms (pure translations: joint frames are
    aligned with the world at rest), column-vector convention."""
    m = np.tile(np.eye(4), (skeleton.num_joints, 1, 1))
    m[:, :3, 3] = -skeleton.rest_positions()
    return m


def gather_mesh(gltf: "GLTF2", builder: BufferBuilder, body, num_joints: int) -> int:
    """The body mesh: one triangle primitive with POSITION, NORMAL, JOINTS_0, WEIGHTS_0, indices."""
    attrs = pygltflib.Attributes()
    attrs.POSITION = gather_accessor(builder, body.vertices, FLOAT, target=ARRAY_BUFFER, minmax=True)
    attrs.NORMAL = gather_accessor(builder, body.normals, FLOAT, target=ARRAY_BUFFER)
    joint_type = UNSIGNED_BYTE if num_joints <= 256 else UNSIGNED_SHORT
    joints = np.where(body.joint_weights > 0, body.joint_indices, 0)  # unused slots point at joint 0
    attrs.JOINTS_0 = gather_accessor(builder, joints, joint_type, target=ARRAY_BUFFER)
    attrs.WEIGHTS_0 = gather_accessor(builder, gather_weights(body.joint_weights), FLOAT, target=ARRAY_BUFFER)
    index_type = UNSIGNED_SHORT if body.num_vertices < 65535 else UNSIGNED_INT
    indices = gather_accessor(builder, body.faces.reshape(-1), index_type, target=ELEMENT_ARRAY_BUFFER)
    prim = pygltflib.Primitive(attributes=attrs, indices=indices, mode=4)
    gltf.meshes.append(pygltflib.Mesh(name="Body", primitives=[prim]))
    return len(gltf.meshes) - 1


def gather_weights(weights: np.ndarray) -> np.ndarray:
    """(V, 4) float32 weights renormalised in float32 so that each row sums to 1 within 2e-7."""
    w = np.asarray(weights, np.float32)
    w = w / w.sum(axis=1, keepdims=True, dtype=np.float32)
    # put the float32 rounding remainder on the largest weight
    rows = np.arange(len(w))
    big = np.argmax(w, axis=1)
    w[rows, big] += np.float32(1.0) - w.sum(axis=1, dtype=np.float32)
    return w


def gather_animation(gltf: "GLTF2", builder: BufferBuilder, motion: Motion) -> int:
    """One animation: per-joint rotation channels, translation channels for the root (world) and for
    joints with animated translations; LINEAR, input ``arange(T) / fps`` seconds (a loop: ``arange(T + 1)``,
    the closing key being the first pose again)."""
    from motiongen.exporters.bvh import translated_joints

    translations = motion.local_translations()
    q = motion.rotations.astype(np.float32)
    q /= np.linalg.norm(q, axis=-1, keepdims=True)
    loop = motion.meta.get("loop")
    keys = motion.num_frames
    if isinstance(loop, dict) and loop.get("cyclic"):
        # a loop's closing key at T/fps: the first pose (sign-continuous with the last), the root moved by
        # the travel per cycle, so a player looping over the keys' range never skips or repeats a frame
        t = loop["root_travel_m"]
        closing = translations[:1].copy()
        closing[0, 0] += np.array([t["x"], t["y"], t["z"]])
        translations = np.concatenate([translations, closing])
        first = q[:1] * np.where(np.sum(q[:1] * q[-1:], axis=-1, keepdims=True) < 0, -1.0, 1.0).astype(np.float32)
        q = np.concatenate([q, first])
        keys += 1
    times = np.arange(keys, dtype=np.float64) / motion.fps
    inp = gather_accessor(builder, times.astype(np.float32), FLOAT, minmax=True)
    moving = translated_joints(motion)
    moving[0] = True
    samplers, channels = [], []

    def channel(node: int, prop: str, values: np.ndarray) -> None:
        out = gather_accessor(builder, values, FLOAT)
        samplers.append(pygltflib.AnimationSampler(input=inp, output=out, interpolation="LINEAR"))
        channels.append(pygltflib.AnimationChannel(
            sampler=len(samplers) - 1, target=pygltflib.AnimationChannelTarget(node=node, path=prop)))

    for j in range(motion.skeleton.num_joints):
        if moving[j]:
            channel(j, "translation", translations[:, j])
        channel(j, "rotation", q[:, j])
    gltf.animations.append(pygltflib.Animation(name=motion.name, samplers=samplers, channels=channels))
    return len(gltf.animations) - 1


# --------------------------------------------------------------------------------------------------
# write


def write(gltf: "GLTF2", tmp: Path, path: Path) -> None:
    """Write ``gltf`` into the temp file ``tmp`` for ``path``: ``.glb`` a binary container, ``.gltf``
    JSON with the blob embedded."""
    tmp.write_bytes(gltf_bytes(gltf, binary=path.suffix.lower() == ".glb"))


def gltf_bytes(gltf: "GLTF2", *, binary: bool) -> bytes:
    """The file contents: GLB bytes, or UTF-8 JSON with buffer 0 as a base64 data URI."""
    blob = gltf.binary_blob()
    if binary:
        if blob is not None and gltf.buffers and gltf.buffers[0].uri is None:
            gltf.buffers[0].byteLength = len(blob)
        return b"".join(gltf.save_to_bytes())
    if blob is None or not gltf.buffers or gltf.buffers[0].uri is not None:
        return gltf.gltf_to_json().encode("utf-8")
    buf = gltf.buffers[0]
    saved = (buf.uri, buf.byteLength)
    buf.uri = "data:application/octet-stream;base64," + base64.b64encode(blob).decode("ascii")
    buf.byteLength = len(blob)
    try:
        return gltf.gltf_to_json().encode("utf-8")
    finally:  # leave the caller's document as it was (blob attached, no URI)
        buf.uri, buf.byteLength = saved
