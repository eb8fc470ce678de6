"""glTF 2.0 writer (pygltflib): ``.glb`` (binary container) and ``.gltf`` (JSON, buffer embedded).

A ``.gltf`` file carries its one buffer **embedded** as a base64 ``data:`` URI, so every asset is a
single self-contained file (one path, one SHA-256 in the manifest, one atomic rename); use ``.glb``
for the compact binary form (about 25% smaller).

The document (:func:`gather_gltf`), one function per spec object:

* nodes ``0 .. J-1`` are the joints in the skeleton's order (node ``j`` = joint ``j``), named after
  them, with ``translation`` = the rest offset (the root's: ``offsets[0]``) and identity rotation:
  TRS nodes, meters, +Y up, facing +Z (glTF's own convention, docs/architecture.md §2);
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
import functools
from pathlib import Path
from typing import Any

import numpy as np

from motiongen.core.motion import Motion
from motiongen.core.skeleton import Skeleton
import pygltflib  # a required dependency; imported only when a glTF format is used
from pygltflib import GLTF2

from motiongen.errors import ExportError, MotionFormatError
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
    gltf = GLTF2()
    gltf.asset = gather_asset(motion, metadata)
    builder = BufferBuilder(gltf)
    gather_joint_nodes(gltf, motion.skeleton)
    roots = [0]
    body = body_for(motion, mesh)
    if body is not None:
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


def body_for(motion: Motion, mesh: Any):
    """The BodyMesh to write for ``mesh`` ("default": the skeleton's simple humanoid; None: none),
    checked against the motion's skeleton."""
    from motiongen.exporters.mesh import BodyMesh, body_mesh

    if mesh is None:
        return None
    body = body_mesh(motion.skeleton) if isinstance(mesh, str) else mesh
    if not isinstance(body, BodyMesh):
        raise ExportError(f"mesh must be 'default', None or a BodyMesh, got {type(mesh).__name__}")
    body.check_skeleton(motion.skeleton)
    return body


def gather_asset(motion: Motion, metadata: dict | None) -> "pygltflib.Asset":
    """``asset``: version 2.0, generator, metadata in ``extras``."""
    from motiongen._version import __version__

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


def key_times(keys: int, fps: float) -> np.ndarray:
    """(keys,) float32 key times in seconds, ``arange(keys) / fps`` (computed in float64)."""
    return (np.arange(keys, dtype=np.float64) / fps).astype(np.float32)


def with_closing_key(q: np.ndarray, translations: np.ndarray, root: int, travel) -> tuple[np.ndarray, np.ndarray]:
    """``(q, translations)`` — local rotations (K, J, 4) xyzw and translations (K, J, 3) — with a loop's
    closing key appended: the first pose, its quaternions sign-continuous with the last key's (in
    ``q``'s dtype), and joint ``root``'s translation moved by ``travel`` (x, y, z: the travel per cycle,
    in the translations' units and frame). Used for motiongen's skeletons (:func:`animation_keys`) and
    glTF rigs (:func:`fast_rig_bytes`)."""
    closing = translations[:1].copy()
    closing[0, root] += np.asarray(travel)
    first = q[:1] * np.where(np.sum(q[:1] * q[-1:], axis=-1, keepdims=True) < 0, -1.0, 1.0).astype(q.dtype)
    return np.concatenate([q, first]), np.concatenate([translations, closing])


def animation_keys(motion: Motion) -> tuple[np.ndarray, list[tuple[int, str, np.ndarray]]]:
    """The animation's keys: input times (K,) float32 seconds ``arange(K) / fps`` and the channels in
    file order, ``(node, "translation" | "rotation", values (K, 3 | 4) float32)`` — per joint, its
    translation (the root's world position, and joints with animated translations) then its rotation
    (xyzw). A loop gets a closing key at T/fps: the first pose (sign-continuous with the last), the
    root moved by the travel per cycle, so a player looping over the keys' range never skips or
    repeats a frame."""
    from motiongen.exporters.bvh import translated_joints

    translations = motion.local_translations()
    q = motion.rotations.astype(np.float32)
    q /= np.linalg.norm(q, axis=-1, keepdims=True)
    loop = motion.meta.get("loop")
    if isinstance(loop, dict) and loop.get("cyclic"):
        t = loop["root_travel_m"]
        q, translations = with_closing_key(q, translations, 0, [t["x"], t["y"], t["z"]])
    times = key_times(len(q), motion.fps)
    moving = translated_joints(motion)
    moving[0] = True
    channels = []
    for j in range(motion.skeleton.num_joints):
        if moving[j]:
            channels.append((j, "translation", np.asarray(translations[:, j], dtype=np.float32)))
        channels.append((j, "rotation", np.asarray(q[:, j], dtype=np.float32)))
    return times, channels


def gather_animation(gltf: "GLTF2", builder: BufferBuilder, motion: Motion) -> int:
    """One animation (:func:`animation_keys`): LINEAR samplers sharing one input accessor (with min/max)."""
    times, keyed = animation_keys(motion)
    inp = gather_accessor(builder, times, FLOAT, minmax=True)
    samplers, channels = [], []
    for node, prop, values in keyed:
        out = gather_accessor(builder, values, FLOAT)
        samplers.append(pygltflib.AnimationSampler(input=inp, output=out, interpolation="LINEAR"))
        channels.append(pygltflib.AnimationChannel(
            sampler=len(samplers) - 1, target=pygltflib.AnimationChannelTarget(node=node, path=prop)))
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


# --------------------------------------------------------------------------------------------------
# the same .glb, assembled without rebuilding the static part per clip
#
# pygltflib rebuilds and re-serialises the whole document for every file. When most of a document is
# the same for many files (motiongen's joint nodes, body mesh and skin per skeleton; a user rig's whole
# document), that part is turned into dicts and packed bytes once (:func:`pack_static`), and each file
# adds only its animation (:class:`GlbPacker`) and is written by :func:`glb_container` — the bytes
# ``GLTF2.save_to_bytes`` writes for the whole document (tests compare them).


def pack_static(gltf: "GLTF2") -> tuple[bytes, list[dict], list[dict], int]:
    """The bufferViews of ``gltf`` (buffer 0 as its binary blob) packed as
    ``GLTF2.buffers_to_binary_blob`` packs them — in order, each padded to the alignment — and the
    dicts pygltflib writes for them and for the accessors: (blob, view dicts, accessor dicts, alignment).
    Views added later come after these, so their offsets never change."""
    from pygltflib import delete_empty_keys, gltf_asdict

    blob = gltf.binary_blob() or b""
    alignment = gltf.required_alignment()
    packed, views, offset = [], [], 0
    for v in gltf.bufferViews:
        start = v.byteOffset or 0
        data = blob[start:start + v.byteLength]
        view = pygltflib.BufferView(**{**vars(v), "byteOffset": offset, "buffer": 0})
        views.append(delete_empty_keys(gltf_asdict(view)))
        pad = -len(data) % alignment
        packed.append(data + b"\0" * pad)
        offset += len(data) + pad
    accessors = [delete_empty_keys(gltf_asdict(a)) for a in gltf.accessors]
    return b"".join(packed), views, accessors, alignment


def document_template(gltf: "GLTF2") -> dict:
    """The dict pygltflib writes for ``gltf`` with placeholders for what each file fills in (asset,
    accessors, bufferViews, animations, scenes, buffers), so that the file's dict keeps pygltflib's key
    order. Changes ``gltf``: call it on a copy that is no longer needed."""
    from pygltflib import delete_empty_keys, gltf_asdict

    gltf.asset = gltf.asset or pygltflib.Asset(version="2.0")
    gltf.animations = [pygltflib.Animation()]
    gltf.buffers = [pygltflib.Buffer(byteLength=1)]
    gltf.accessors = gltf.accessors or [pygltflib.Accessor()]
    gltf.bufferViews = gltf.bufferViews or [pygltflib.BufferView()]
    return delete_empty_keys(gltf_asdict(gltf))


class GlbPacker:
    """One file's new float accessors and its animation, after a :func:`pack_static` part: accessor
    and bufferView dicts as pygltflib writes them, the bytes packed with the part's alignment."""

    def __init__(self, static_blob: bytes, static_views: list[dict], static_accessors: list[dict], alignment: int):
        self.chunks, self.offset = [static_blob], len(static_blob)
        self.views, self.accessors = list(static_views), list(static_accessors)
        self.alignment = alignment

    def accessor(self, values: np.ndarray, minmax: bool = False) -> int:
        """A float32 accessor of ``values`` (N,) or (N, width); its index."""
        flat = np.ascontiguousarray(values, dtype=np.float32)
        n = flat.shape[0]
        flat = flat.reshape(n, -1)
        data = flat.tobytes()
        self.views.append({"buffer": 0, "byteOffset": self.offset, "byteLength": len(data)})
        pad = -len(data) % self.alignment
        self.chunks.append(data + b"\0" * pad)
        self.offset += len(data) + pad
        acc = {"bufferView": len(self.views) - 1, "byteOffset": 0, "componentType": FLOAT, "normalized": False,
               "count": n, "type": _TYPES[flat.shape[1]]}
        if minmax:
            acc["max"] = [float(x) for x in flat.max(axis=0)]
            acc["min"] = [float(x) for x in flat.min(axis=0)]
        self.accessors.append(acc)
        return len(self.accessors) - 1

    def animation(self, name: str, times: np.ndarray, keyed) -> dict:
        """The animation dict of ``keyed`` channels ``(node, path, values)`` sharing the input ``times``
        (LINEAR samplers), in the order given."""
        inp = self.accessor(times, minmax=True)
        samplers, channels = [], []
        for node, prop, values in keyed:
            samplers.append({"input": inp, "interpolation": "LINEAR", "output": self.accessor(values)})
            channels.append({"sampler": len(samplers) - 1, "target": {"node": int(node), "path": prop}})
        out = {"name": name} if name else {}
        if channels:
            out.update({"channels": channels, "samplers": samplers})
        return out

    def blob(self) -> bytes:
        return b"".join(self.chunks)


def glb_container(data: dict, buffer_blob: bytes, alignment: int) -> bytes:
    """The .glb bytes of the document dict ``data`` (its ``buffers`` set to the blob's length here) and
    the packed ``buffer_blob``, as ``GLTF2.save_to_bytes`` lays them out."""
    import json
    import struct

    from pygltflib import JsonEncoder, json_serial

    data["buffers"] = [{"byteLength": len(buffer_blob)}]
    json_blob = json.dumps(data, cls=JsonEncoder, skipkeys=True, ensure_ascii=True, check_circular=True, allow_nan=False,
                           indent=None, separators=(",", ":"), default=json_serial).encode("utf-8")
    header_len = 12
    json_blob += b" " * (-(header_len + len(json_blob)) % alignment)
    length = header_len + 8 * 2 + len(json_blob) + len(buffer_blob)
    return b"".join([b"glTF", struct.pack("<I", 2), struct.pack("<I", length),
                     struct.pack("<I", len(json_blob)), b"JSON", json_blob,
                     struct.pack("<I", len(buffer_blob)), b"BIN\0", buffer_blob])


def assemble_glb(doc: dict, static: tuple, asset: "pygltflib.Asset", name: str, times: np.ndarray, keyed,
                 scenes: list | None = None) -> bytes:
    """The .glb bytes of a document template ``doc`` (:func:`document_template`) after its packed
    ``static`` part (:func:`pack_static`), with ``asset``, one animation ``name`` of the ``keyed`` channels
    ``(node, path, values)`` at ``times`` (:meth:`GlbPacker.animation`) and, when given, ``scenes``
    (pygltflib Scenes) in place of the template's — byte for byte what ``GLTF2.save_to_bytes`` writes for
    the whole document. Used by :func:`fast_bytes` and for glTF rigs (:func:`fast_rig_bytes`)."""
    from pygltflib import delete_empty_keys, gltf_asdict

    packer = GlbPacker(*static)
    data = dict(doc)   # the template's keys, so pygltflib's key order
    data["animations"] = [packer.animation(name, times, keyed)]
    data["asset"] = delete_empty_keys(gltf_asdict(asset))
    data["accessors"], data["bufferViews"] = packer.accessors, packer.views
    if scenes is not None:
        data["scenes"] = [delete_empty_keys(gltf_asdict(scene)) for scene in scenes]
    return glb_container(data, packer.blob(), packer.alignment)


def fast_bytes(motion: Motion, path: Path, *, mesh: Any = "default", metadata: dict | None = None) -> bytes | None:
    """The bytes :func:`write` gives ``gather(motion, mesh, metadata)`` for a ``.glb``, assembled from the
    joint nodes, body mesh and skin serialised once per (skeleton, mesh) (:func:`_static_part`) and this
    clip's asset block, animation and scene (:func:`assemble_glb`); None for a ``.gltf`` (the caller then
    takes the document path, as it does for exports with ``on_document`` hooks: the hook needs the document)."""
    if path.suffix.lower() != ".glb":
        return None
    doc, static, roots = _static_part(motion.skeleton, body_for(motion, mesh))
    times, keyed = animation_keys(motion)
    return assemble_glb(doc, static, gather_asset(motion, metadata), motion.name, times, keyed,
                        scenes=[pygltflib.Scene(name=motion.name, nodes=list(roots))])


@functools.lru_cache(maxsize=16)
def _static_part(skeleton: Skeleton, body):
    """(document template, :func:`pack_static` of the joint nodes + body mesh + skin, scene roots) of
    (skeleton, body mesh), cached by the skeleton's content (``Skeleton.__eq__``/``__hash__``) and the
    mesh object (a BodyMesh hashes by identity; the cache keeps it alive). Callers copy what they change."""
    gltf = GLTF2()
    builder = BufferBuilder(gltf)
    gather_joint_nodes(gltf, skeleton)
    roots = [0]
    if body is not None:
        mesh_index = gather_mesh(gltf, builder, body, skeleton.num_joints)
        skin_index = gather_skin(gltf, builder, skeleton)
        gltf.nodes.append(pygltflib.Node(name="Body", mesh=mesh_index, skin=skin_index))
        roots.append(len(gltf.nodes) - 1)
    gltf.set_binary_blob(builder.blob())
    static = pack_static(gltf)
    gltf.scenes = [pygltflib.Scene(nodes=[0])]
    gltf.scene = 0
    return document_template(gltf), static, tuple(roots)


# --------------------------------------------------------------------------------------------------
# a glTF rig's own document, animated (motiongen.exporters.rig)
#
# The rig's document as it is — every node, mesh, skin (inverse bind matrices), material and texture —
# with its animations replaced by one: a rotation channel per joint and a translation channel for the
# moving joints (the root, and the hips under a separate root), in the rig's own units and frames.
# Textures in external files are embedded, so the asset stands alone.


def _embedded_doc(rig) -> "GLTF2":
    """A copy of the rig's glTF document with its images and buffers embedded (one binary blob)."""
    import copy

    gltf = copy.deepcopy(rig.doc)
    gltf._path = rig.doc._path if hasattr(rig.doc, "_path") else rig.path.parent
    try:
        gltf.convert_buffers(pygltflib.BufferFormat.BINARYBLOB)
        builder = BufferBuilder(gltf)
        blob = gltf.binary_blob() or b""
        builder.chunks, builder.size = [blob], len(blob)
        _images_into_buffer(gltf, builder, rig.path)
        _normalized_skin_weights(gltf, builder, rig.path)
        if builder.size != len(blob):
            if not gltf.buffers:
                gltf.buffers = [pygltflib.Buffer(byteLength=0)]
            gltf.set_binary_blob(builder.blob())
            gltf.buffers[0].byteLength = len(builder.blob())
    except MotionFormatError:
        raise
    except Exception as e:
        raise ExportError(f"{rig.path}: cannot embed the rig's buffers and images ({type(e).__name__}: {e})") from None
    return gltf


#: image MIME types by file extension (an image in a bufferView must name its type)
_IMAGE_TYPES = {".png": "image/png", ".jpg": "image/jpeg", ".jpeg": "image/jpeg", ".webp": "image/webp",
                ".ktx2": "image/ktx2"}


def _images_into_buffer(gltf, builder: BufferBuilder, path: Path) -> None:
    """Images given by uri (a data URI or a file beside the rig) moved into bufferViews of the one buffer: a
    .glb stands alone that way, and the glTF validator warns on data URIs inside a GLB container."""
    from motiongen.mocap.gltf import data_uri_bytes, external_file

    for i, image in enumerate(gltf.images or []):
        uri = image.uri
        if not uri:
            continue
        if uri.startswith("data:"):
            data = data_uri_bytes(uri)
            mime = image.mimeType or uri[5:].split(";", 1)[0].split(",", 1)[0]
        else:
            f = external_file(uri, Path(path).parent, f"images[{i}].uri", path)
            data, mime = f.read_bytes(), image.mimeType or _IMAGE_TYPES.get(f.suffix.lower())
        if not mime:
            raise MotionFormatError(f"images[{i}]: cannot tell the image's type (give its mimeType)", path)
        image.bufferView, image.mimeType, image.uri = builder.add_view(data), mime, None


def _normalized_skin_weights(gltf, builder: BufferBuilder, path: Path) -> None:
    """Skin weights whose four (or eight) influences do not sum to 1, as the glTF spec requires (CesiumMan's sum
    to 0.57-1.0), renormalised into new float accessors — what three.js and Blender do on import, so the mesh
    deforms as it did, and the validator finds nothing. Rigs whose weights are fine keep their bytes."""
    from motiongen.mocap.gltf import gltf_accessor

    buffers = {0: gltf.binary_blob() or b""}
    done: dict[tuple[int, ...], tuple[int, ...]] = {}
    for mesh in gltf.meshes or []:
        for prim in mesh.primitives or []:
            attrs = prim.attributes
            names = [n for n in ("WEIGHTS_0", "WEIGHTS_1") if getattr(attrs, n, None) is not None]
            if not names:
                continue
            key = tuple(getattr(attrs, n) for n in names)
            if key not in done:
                sets = []
                for index in key:
                    w = gltf_accessor(gltf, index, path, buffers).astype(np.float64)
                    acc = gltf.accessors[index]
                    if acc.componentType != FLOAT:   # normalized integers
                        w = w / float(np.iinfo(_NUMPY[acc.componentType]).max)
                    sets.append(w)
                w = np.concatenate(sets, axis=1)
                total = w.sum(axis=1, keepdims=True)
                bad = (np.abs(total - 1.0) > 1e-5) & (total > 1e-9)
                if not bad.any():
                    done[key] = key
                else:
                    w = np.where(bad, w / np.maximum(total, 1e-12), w).astype(np.float32)
                    # float32 rounding: put what is left on each vertex's largest influence
                    big = np.argmax(w, axis=1)
                    w[np.arange(len(w)), big] += np.float32(1.0) - w.sum(axis=1, dtype=np.float32)
                    # weights no sum can mend (one of 1e30 beside ones of 1e-30: float32 keeps only the rounding
                    # error): the vertex follows its largest influence alone (found by benchmarks/rig_fuzz.py)
                    odd = bad[:, 0] & (np.abs(w.sum(axis=1, dtype=np.float64) - 1.0) > 1e-6)
                    if odd.any():
                        w[odd] = 0.0
                        w[np.nonzero(odd)[0], big[odd]] = 1.0
                    done[key] = tuple(gather_accessor(builder, w[:, 4 * k:4 * k + 4], FLOAT) for k in range(len(key)))
            for n, index in zip(names, done[key]):
                setattr(attrs, n, index)


def rig_animation_keys(anim) -> tuple[np.ndarray, list[tuple[int, str, np.ndarray]]]:
    """(times (K,) float32 seconds, keyed channels ``(node, "translation" | "rotation", values)`` in file
    order) of a rig's joints: per joint, its translation when it moves, then its rotation (xyzw, local,
    the rig's units). A loop gets the closing key (:func:`with_closing_key`): at T/fps, the first pose,
    the root moved by the travel per cycle in the root's parent frame (see motiongen.ik.loop and the
    README's loop convention), so players looping over the keys' range never pop."""
    from motiongen.core import rotations as R

    rig = anim.rig
    q = R.make_continuous(R.normalize(anim.rotations), axis=0)
    translations = anim.translations
    loop = (anim.meta or {}).get("loop_travel_local")
    if loop is not None:
        root = int(np.nonzero(rig.parents < 0)[0][0])
        q, translations = with_closing_key(q, translations, root, loop)
    keyed = []
    for j, node in enumerate(rig.joint_nodes):
        if j in anim.moving:
            keyed.append((node, "translation", translations[:, j]))
        keyed.append((node, "rotation", q[:, j]))
    return key_times(len(q), anim.fps), keyed


def gather_rig(anim, *, metadata: dict) -> "GLTF2":
    """The rig's document with this animation (see above); ``metadata`` goes into ``asset.extras["motiongen"]``."""
    gltf = _embedded_doc(anim.rig)
    blob = gltf.binary_blob() or b""
    if not gltf.buffers:
        gltf.buffers = [pygltflib.Buffer(byteLength=0)]
    builder = BufferBuilder(gltf)
    builder.chunks, builder.size = [blob], len(blob)
    gltf.animations = []
    samplers, channels = [], []
    times, keyed = rig_animation_keys(anim)
    inp = gather_accessor(builder, times, FLOAT, minmax=True)
    for node, prop, values in keyed:
        out = gather_accessor(builder, values.astype(np.float32), FLOAT)
        samplers.append(pygltflib.AnimationSampler(input=inp, output=out, interpolation="LINEAR"))
        channels.append(pygltflib.AnimationChannel(sampler=len(samplers) - 1,
                                                   target=pygltflib.AnimationChannelTarget(node=node, path=prop)))
    gltf.animations.append(pygltflib.Animation(name=anim.name, samplers=samplers, channels=channels))
    gltf.set_binary_blob(builder.blob())
    gltf.buffers[0].byteLength = len(builder.blob())
    gltf.buffers[0].uri = None
    extras = dict(gltf.asset.extras or {}) if isinstance(gltf.asset.extras, dict) else {}
    extras["motiongen"] = metadata
    gltf.asset.extras = extras
    return gltf


def _rig_glb_base(rig):
    """What every clip's glb of a glTF rig shares, worked out once per rig (cached in ``rig.extra``):
    the document template, the rig's packed bufferViews and accessors (:func:`pack_static`) and its
    asset block."""
    import copy

    cache = rig.extra.get("_glb_base")
    if cache is None:
        gltf = _embedded_doc(rig)
        static = pack_static(gltf)
        asset = copy.deepcopy(gltf.asset)
        cache = rig.extra["_glb_base"] = (document_template(gltf), static, asset)
    return cache


def fast_rig_bytes(anim, path: Path, *, metadata: dict) -> bytes | None:
    """The .glb that :func:`write` gives :func:`gather_rig` (byte for byte; a test compares them),
    assembled from :func:`_rig_glb_base` and this clip's animation alone (:func:`assemble_glb`); None
    for a ``.gltf``."""
    import copy

    if path.suffix.lower() != ".glb":
        return None
    doc, static, base_asset = _rig_glb_base(anim.rig)
    times, keyed = rig_animation_keys(anim)
    asset = copy.copy(base_asset)
    extras = dict(asset.extras or {}) if isinstance(asset.extras, dict) else {}
    extras["motiongen"] = metadata
    asset.extras = extras
    return assemble_glb(doc, static, asset, anim.name, times, keyed)
