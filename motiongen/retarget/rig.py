"""A user's character rig, read from a skinned glTF/glb, a UsdSkel USD file or a BVH hierarchy.

A :class:`Rig` is the skeleton exactly as the file has it — joint names, parents, each joint's rest
transform in its parent's frame (translation, rotation, scale: any rest pose, T, A or other) and the
transform of whatever sits above the skeleton's root (an armature node with a scale of 0.01 and a
90° turn, a SkelRoot's xform) — plus the loaded document, which the writers reuse so that the
character's own mesh, skin weights and materials go into the asset unchanged.

Conventions (docs/architecture.md §2): meters, +Y up, quaternions xyzw, matrices for column vectors. A rig's own
units come in through its transforms (a centimetre rig has a 0.01 scale above its root, or
centimetre offsets: :attr:`Rig.unit_scale` says which).

A rig is untrusted input, like a mocap file: :func:`load_rig` checks, before anything else uses it,
everything the retargeting and the writers rely on, and refuses a file that fails with a one-line
:class:`~motiongen.errors.MotionFormatError` naming it (what was expected, what was found):

* size: at most :data:`MAX_FILE_BYTES` per file (external buffers and USD layers included);
* the hierarchy: indices in range, one parent per node, no cycles, depth at most :data:`MAX_DEPTH`,
  at most :data:`MAX_JOINTS` joints, one root joint, unique names;
* numbers: finite TRS and matrices within ±:data:`MAX_ABS_VALUE`, unit rotations, affine and
  non-singular rest, bind and inverse bind matrices, joint transforms without shear;
* glTF: the container (magic, version, declared length, chunks), the JSON (no NaN/Infinity) against
  the core schema (types, enums, every index), every accessor inside its bufferView and every view
  inside its buffer, accessor types as the spec requires (inverse bind matrices MAT4 float;
  JOINTS_n VEC4 unsigned byte/short; WEIGHTS_n VEC4 float or normalized unsigned byte/short), the
  skinned meshes' data (finite, joint and vertex indices in range), external buffers and images
  inside the rig's folder; compressed geometry (Draco, meshopt) is refused: decompress it first;
* USD: before the stage is composed, every layer it would load (sublayers, references, payloads,
  recursively), value clips and asset-valued attributes must resolve inside the rig's folder, exist
  and be USD; a rig with a binary layer (usdc, usdz) is loaded first in a child process with memory
  and time limits (:data:`PROBE_BYTES`: USD's crate reader allocates what a file declares); the stage
  must compose without errors (USD's own warnings are trapped, not printed) and flatten; then the
  Skeleton (inside a SkelRoot; attribute types, counts, unique joint paths), its transforms, the
  stage's units and the skinned meshes' points, faces and joint influences;
* BVH: the reader's own checks (:mod:`motiongen.mocap.bvh`), and the joint count and depth limits.

What the loaders change in a glTF document, so that the writers (which keep it) write a valid file:
joints given by a matrix get it as translation, rotation and scale (animated nodes may not have a
matrix); several buffers, a data URI or an external .bin become one binary blob; an accessor without
a bufferView loses its byteOffset. The document is built from the checked JSON directly
(:func:`gltf_document`: pygltflib's own decoder takes seconds for a character with many clips).
"""

from __future__ import annotations

import json
import math
import re
import struct
import typing
from dataclasses import dataclass, field, fields, is_dataclass
from pathlib import Path
from typing import Any

import numpy as np

from motiongen.core import rotations as R
from motiongen.errors import MotionFormatError
from motiongen.mocap.asfamc import MAX_ABS_VALUE, MAX_FILE_BYTES

#: most joints a rig may have (real characters have 20-500; fingers, face and twist bones included)
MAX_JOINTS = 10_000
#: deepest node/joint hierarchy accepted (a real rig is under 100 deep)
MAX_DEPTH = 512
#: most entries in any one glTF array (nodes, accessors, ...)
MAX_GLTF_ITEMS = 100_000
#: most USD layers a rig may compose (its root layer, sublayers, references and payloads)
MAX_USD_LAYERS = 256
#: tolerance of "unit" quaternions and of "no shear" (the cosine between a matrix's axes)
_TOL = 1e-3
#: a matrix whose smallest singular value is below this fraction of its largest is singular
_SINGULAR = 1e-6
_CONTROL = re.compile(r"[\x00-\x1f\x7f]")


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
    """The rig of a skinned glTF/glb, a USD file with a UsdSkel Skeleton, a BVH file (checked: see the module
    doc) or an FBX character (read by Blender's FBX importer, then as its glTF); raises MotionFormatError naming
    the file."""
    path = Path(path)
    if not path.is_file():
        raise MotionFormatError("no such rig file", path)
    ext = path.suffix.lower()
    if ext not in (".glb", ".gltf", ".usd", ".usda", ".usdc", ".usdz", ".bvh", ".fbx"):
        raise MotionFormatError(f"a rig must be a glTF/glb, USD, BVH or FBX file, not {ext or 'a file without extension'}", path)
    _check_size(path, path)
    with np.errstate(all="ignore"):   # bad numbers are found and refused, not warned about
        if ext in (".glb", ".gltf"):
            rig = _load_gltf(path)
        elif ext == ".bvh":
            rig = _load_bvh(path)
        elif ext == ".fbx":   # through Blender's FBX importer, as a glTF rig (motiongen/retarget/fbx.py)
            from motiongen.retarget.fbx import load_fbx

            rig = load_fbx(path, _load_gltf)
        else:
            rig = _load_usd(path)
        _check_rest(rig)
        _rest_from_bind(rig)
    return rig


#: a joint whose node rest turns more than this (degrees) from its bind pose makes the bind pose the rig's reference
BIND_POSE_TURN_DEG = 1.0
#: ... provided every bone keeps its length between the two (relative tolerance): a pose of the same skeleton
BIND_POSE_LENGTH_TOL = 0.01


def bind_world(rig: Rig) -> np.ndarray | None:
    """(J, 4, 4) the joints' bind pose (column vectors, in the skeleton's own space: a constant transform from the
    rig's world, which cancels in joint-to-joint transforms), or None where the file gives none for every joint:
    glTF's first skin's inverse bind matrices inverted, USD's ``bindTransforms``."""
    if rig.format == "usd":
        return rig.extra.get("bind_world")
    if rig.format != "gltf" or rig.doc is None or not rig.doc.skins or rig.doc.skins[0].inverseBindMatrices is None:
        return None
    from motiongen.mocap.gltf import gltf_accessor

    ibm = gltf_accessor(rig.doc, rig.doc.skins[0].inverseBindMatrices, rig.path).astype(np.float64)
    ibm = ibm.reshape(-1, 4, 4).transpose(0, 2, 1)[:len(rig.doc.skins[0].joints)]
    slot = {n: k for k, n in enumerate(rig.doc.skins[0].joints)}
    return np.linalg.inv(ibm[[slot[n] for n in rig.joint_nodes]])


def _rest_from_bind(rig: Rig) -> None:
    """Make the bind pose the rig's rest where the file's node rest is another pose of the same skeleton.

    The bind pose is the one the mesh was modelled in; the node rest is whatever pose the joints were left in
    when the file was written — Blender's USD exporter writes the current frame as ``restTransforms``, so a rig
    exported mid-walk rests with a knee bent and a foot 8 cm up, and the retargeting, which takes the rest for
    the character's standing pose and its flat feet, bent its leg 15° on every planted frame. The root keeps
    its own rest (its placement in the file); each other joint gets its transform relative to its parent in the
    bind pose. Nothing changes unless some joint turns more than :data:`BIND_POSE_TURN_DEG` and every bone keeps
    its length within :data:`BIND_POSE_LENGTH_TOL` (bind matrices of another skeleton are not a pose of this
    one; the root's children may move, as a hips joint under a root bone carries the root motion). Records
    ``extra["reference_pose"] = "bind pose"``."""
    B = bind_world(rig)
    if B is None or len(B) != rig.num_joints or not np.isfinite(B).all():
        return
    child = np.nonzero(rig.parents >= 0)[0]
    try:
        local = np.linalg.inv(B[rig.parents[child]]) @ B[child]
    except np.linalg.LinAlgError:
        return
    t, q, s = decompose(local)
    # bones keep their lengths; the root's children may not (the hips under a root bone carry the root motion)
    rigid = rig.parents[rig.parents[child]] >= 0
    rest_len = np.linalg.norm(rig.rest_t[child], axis=-1)[rigid]
    bind_len = np.linalg.norm(t, axis=-1)[rigid]
    if not np.all(np.abs(bind_len - rest_len) <= BIND_POSE_LENGTH_TOL * np.maximum(rest_len, 1e-9) + 1e-9):
        return
    turn = np.degrees(2 * np.arccos(np.clip(np.abs(np.sum(q * rig.rest_q[child], axis=-1)), 0.0, 1.0)))
    if turn.max(initial=0.0) <= BIND_POSE_TURN_DEG:
        return
    rig.rest_t, rig.rest_q, rig.rest_s = rig.rest_t.copy(), rig.rest_q.copy(), rig.rest_s.copy()
    rig.rest_t[child], rig.rest_q[child], rig.rest_s[child] = t, q, s
    for key in ("_rest_world", "_body_mesh"):
        rig.extra.pop(key, None)
    rig.extra["reference_pose"] = "bind pose"
    _check_rest(rig)


# ---- checks every format shares ---------------------------------------------------------------------

def _check_size(file: Path, source: Path) -> int:
    try:
        size = file.stat().st_size
    except OSError as e:
        raise MotionFormatError(f"cannot read {file.name}: {e.strerror}", source) from None
    if size > MAX_FILE_BYTES:
        raise MotionFormatError(f"{'the file' if file == source else file.name} is {size / 2**20:.0f} MiB; a rig may be "
                                f"at most {MAX_FILE_BYTES // 2**20} MiB", source)
    return size


def _read(file: Path, source: Path) -> bytes:
    _check_size(file, source)
    try:
        return file.read_bytes()
    except OSError as e:
        raise MotionFormatError(f"cannot read {file.name}: {e.strerror}", source) from None


def _check_tree(parents: list[int] | np.ndarray, path: Path, label) -> np.ndarray:
    """Depth of each node of a forest given by ``parents`` (-1: a root); refuses cycles and depths over
    MAX_DEPTH. ``label(i)`` names node i in messages."""
    n = len(parents)
    depth = np.full(n, -1, dtype=np.int64)
    for start in range(n):
        if depth[start] >= 0:
            continue
        chain = []
        i = start
        while i >= 0 and depth[i] < 0:
            if depth[i] == -2:
                raise MotionFormatError(f"the hierarchy has a cycle through {label(i)}; each node needs one parent and a "
                                        "path to a root", path)
            depth[i] = -2
            chain.append(i)
            i = parents[i]
        d = -1 if i < 0 else depth[i]
        for k in reversed(chain):
            d += 1
            depth[k] = d
        if d > MAX_DEPTH:
            raise MotionFormatError(f"the hierarchy is {d} deep at {label(chain[0])}; a rig may be at most {MAX_DEPTH} deep",
                                    path)
    return depth


def _matrix_problem(m: np.ndarray, *, shear: bool = False, singular: bool = True) -> tuple[int, str] | None:
    """(index, reason) of the first bad matrix in (N, 4, 4) (column vectors), or None."""
    m = np.asarray(m, dtype=np.float64)
    if not m.size:
        return None
    bad = ~np.isfinite(m).all(axis=(1, 2))
    if bad.any():
        return int(np.argmax(bad)), "is not finite (NaN or inf)"
    bad = (np.abs(m) > MAX_ABS_VALUE).any(axis=(1, 2))
    if bad.any():
        return int(np.argmax(bad)), f"has a value beyond ±{MAX_ABS_VALUE:g}"
    bad = np.abs(m[:, 3] - np.array([0.0, 0.0, 0.0, 1.0])).max(axis=1) > 1e-5
    if bad.any():
        row = np.round(m[int(np.argmax(bad)), 3], 6).tolist()
        return int(np.argmax(bad)), f"is not affine (its last row is {row}, not [0, 0, 0, 1])"
    a = m[:, :3, :3]
    if singular:
        sv = np.linalg.svd(a, compute_uv=False)
        bad = ~((sv[:, 0] > 0) & (sv[:, 2] > _SINGULAR * sv[:, 0]))
        if bad.any():
            return int(np.argmax(bad)), "is singular (a zero or vanishing scale; it cannot be inverted)"
    if shear:
        g = np.einsum("nki,nkj->nij", a, a)
        d = np.sqrt(np.maximum(np.einsum("nii->ni", g), 1e-300))
        cos = np.abs(g) / (d[:, :, None] * d[:, None, :])
        cos[:, [0, 1, 2], [0, 1, 2]] = 0.0
        bad = cos.max(axis=(1, 2)) > _TOL
        if bad.any():
            return int(np.argmax(bad)), "shears (it is not a translation, rotation and scale)"
    return None


def _check_rest(rig: Rig) -> None:
    """What every format's rig must satisfy for the retargeting: the joint count, a valid tree with one
    root, parents first, finite rest transforms and a rest world that can be inverted."""
    J = rig.num_joints
    if not 1 <= J <= MAX_JOINTS:
        raise MotionFormatError(f"the rig has {J} joints; a rig needs 1 to {MAX_JOINTS}", rig.path)
    parents = np.asarray(rig.parents)
    if (parents < 0).sum() != 1 or parents[0] >= 0 or np.any(parents >= np.arange(J)):
        raise MotionFormatError("a rig needs one root joint, listed first, and parents listed before children", rig.path)
    if len(set(rig.names)) != J:
        raise MotionFormatError("joint names repeat; a rig needs unique joint names", rig.path)
    odd = next((n for n in rig.names if not n or _CONTROL.search(n)), None)
    if odd is not None:
        raise MotionFormatError(f"joint name {odd[:80]!r} is empty or has control characters (a line break, a tab, ...)",
                                rig.path)
    for name, v in (("rest translation", rig.rest_t), ("rest rotation", rig.rest_q), ("rest scale", rig.rest_s)):
        bad = ~np.isfinite(v).all(axis=1) | (np.abs(v) > MAX_ABS_VALUE).any(axis=1)
        if bad.any():
            raise MotionFormatError(f"joint {rig.names[int(np.argmax(bad))]!r}: its {name} is not finite or beyond "
                                    f"±{MAX_ABS_VALUE:g}", rig.path)
    problem = _matrix_problem(rig.above[None])
    if problem:
        raise MotionFormatError(f"the transform above the root joint {problem[1]}", rig.path)
    problem = _matrix_problem(rig.rest_world())
    if problem:
        raise MotionFormatError(f"joint {rig.names[problem[0]]!r}: its rest world transform {problem[1]}", rig.path)


# ---- glTF: container and JSON -------------------------------------------------------------------------

def _glb_chunks(data: bytes, path: Path) -> tuple[bytes, bytes | None]:
    """(JSON chunk, BIN chunk or None) of a .glb, its header and chunk lengths checked."""
    if len(data) < 20:
        raise MotionFormatError(f"truncated .glb: {len(data)} bytes, less than the 12-byte header and a chunk header", path)
    magic, version, length = struct.unpack_from("<4sII", data)
    if magic != b"glTF":
        raise MotionFormatError("not a binary glTF (a .glb starts with the magic 'glTF')", path)
    if version != 2:
        raise MotionFormatError(f"binary glTF version {version}; only version 2 is supported", path)
    if length != len(data):
        raise MotionFormatError(f"the .glb header declares {length} bytes but the file has {len(data)}"
                                f"{' (truncated file?)' if length > len(data) else ''}", path)
    offset, chunks = 12, []
    while offset < length:
        if offset + 8 > length:
            raise MotionFormatError(f"chunk {len(chunks)} of the .glb is cut off at byte {offset}", path)
        size, kind = struct.unpack_from("<I4s", data, offset)
        if offset + 8 + size > length:
            raise MotionFormatError(f"chunk {len(chunks)} of the .glb declares {size} bytes, past the end of the file "
                                    "(truncated file?)", path)
        chunks.append((kind, data[offset + 8:offset + 8 + size]))
        offset += 8 + size
    if not chunks or chunks[0][0] != b"JSON":
        raise MotionFormatError("a .glb's first chunk must be its JSON", path)
    bins = [c for k, c in chunks[1:] if k == b"BIN\x00"]
    if len(bins) > 1 or (bins and chunks[1][0] != b"BIN\x00"):
        raise MotionFormatError("a .glb has at most one binary chunk, right after the JSON", path)
    return chunks[0][1], (bins[0] if bins else None)


def _finite_float(text: str) -> float:
    v = float(text)
    if not math.isfinite(v):
        raise ValueError(f"number {text[:40]} overflows")
    return v


def _no_constant(name: str):
    raise ValueError(f"{name} is not a JSON number")


def _parse_json(text: bytes, path: Path) -> dict:
    try:
        doc = json.loads(text.decode("utf-8").lstrip("\ufeff"), parse_float=_finite_float, parse_constant=_no_constant)
    except UnicodeDecodeError as e:
        raise MotionFormatError(f"the glTF JSON is not UTF-8 text (byte {e.start})", path) from None
    except json.JSONDecodeError as e:
        raise MotionFormatError(f"the glTF JSON is malformed at line {e.lineno} column {e.colno}: {e.msg}", path) from None
    except (ValueError, RecursionError) as e:
        raise MotionFormatError(f"the glTF JSON is malformed: {str(e)[:120] or 'nested too deeply'}", path) from None
    if not isinstance(doc, dict):
        raise MotionFormatError("the glTF JSON must be an object", path)
    return doc


# ---- glTF: the core schema --------------------------------------------------------------------------
#
# One line per property the loader or the writers read: (kind, argument, required). Kinds: int (argument:
# (lo, hi) inclusive), num (lo, hi), bool, str, nums (a list of numbers; argument: its length), ref (an
# index into a top-level array), refs (a list of unique indices), enum (a set), obj / list (a nested
# object or a list of them, by schema name), attrs (a primitive's attribute -> accessor map), dict.
# Unknown properties are ignored (pygltflib drops them); "extensions" must be an object.

_INF = float("inf")
_SCHEMA: dict[str, dict[str, tuple]] = {
    "asset": {"version": ("str", None, True), "minVersion": ("str", None, False), "generator": ("str", None, False),
              "copyright": ("str", None, False)},
    "accessors": {"bufferView": ("ref", "bufferViews", False), "byteOffset": ("int", (0, _INF), False),
                  "componentType": ("enum", set(), True), "normalized": ("bool", None, False),
                  "count": ("int", (1, _INF), True), "type": ("enum", set(), True), "max": ("nums", None, False),
                  "min": ("nums", None, False), "sparse": ("obj", "sparse", False), "name": ("str", None, False)},
    "sparse": {"count": ("int", (1, _INF), True), "indices": ("obj", "sparse_indices", True),
               "values": ("obj", "sparse_values", True)},
    "sparse_indices": {"bufferView": ("ref", "bufferViews", True), "byteOffset": ("int", (0, _INF), False),
                       "componentType": ("enum", {5121, 5123, 5125}, True)},
    "sparse_values": {"bufferView": ("ref", "bufferViews", True), "byteOffset": ("int", (0, _INF), False)},
    "animations": {"channels": ("list", "channel", True), "samplers": ("list", "anim_sampler", True),
                   "name": ("str", None, False)},
    "channel": {"sampler": ("int", (0, _INF), True), "target": ("obj", "target", True)},
    "target": {"node": ("ref", "nodes", False), "path": ("enum", {"translation", "rotation", "scale", "weights"}, True)},
    "anim_sampler": {"input": ("ref", "accessors", True), "output": ("ref", "accessors", True),
                     "interpolation": ("enum", {"LINEAR", "STEP", "CUBICSPLINE"}, False)},
    "buffers": {"uri": ("str", None, False), "byteLength": ("int", (1, _INF), True), "name": ("str", None, False)},
    "bufferViews": {"buffer": ("ref", "buffers", True), "byteOffset": ("int", (0, _INF), False),
                    "byteLength": ("int", (1, _INF), True), "byteStride": ("int", (4, 252), False),
                    "target": ("enum", {34962, 34963}, False), "name": ("str", None, False)},
    "cameras": {"type": ("enum", {"perspective", "orthographic"}, True), "perspective": ("obj", "perspective", False),
                "orthographic": ("obj", "orthographic", False), "name": ("str", None, False)},
    "perspective": {"aspectRatio": ("num", (0, _INF), False), "yfov": ("num", (0, _INF), True),
                    "zfar": ("num", (0, _INF), False), "znear": ("num", (0, _INF), True)},
    "orthographic": {"xmag": ("num", None, True), "ymag": ("num", None, True), "zfar": ("num", (0, _INF), True),
                     "znear": ("num", (0, _INF), True)},
    "images": {"uri": ("str", None, False), "mimeType": ("str", None, False), "bufferView": ("ref", "bufferViews", False),
               "name": ("str", None, False)},
    "materials": {"name": ("str", None, False), "pbrMetallicRoughness": ("obj", "pbr", False),
                  "normalTexture": ("obj", "texture_info", False), "occlusionTexture": ("obj", "texture_info", False),
                  "emissiveTexture": ("obj", "texture_info", False), "emissiveFactor": ("nums", 3, False),
                  "alphaMode": ("enum", {"OPAQUE", "MASK", "BLEND"}, False), "alphaCutoff": ("num", (0, _INF), False),
                  "doubleSided": ("bool", None, False)},
    "pbr": {"baseColorFactor": ("nums", 4, False), "baseColorTexture": ("obj", "texture_info", False),
            "metallicFactor": ("num", (0, 1), False), "roughnessFactor": ("num", (0, 1), False),
            "metallicRoughnessTexture": ("obj", "texture_info", False)},
    "texture_info": {"index": ("ref", "textures", True), "texCoord": ("int", (0, _INF), False), "scale": ("num", None, False),
                     "strength": ("num", (0, 1), False)},
    "meshes": {"primitives": ("list", "primitive", True), "weights": ("nums", None, False), "name": ("str", None, False)},
    "primitive": {"attributes": ("attrs", None, True), "indices": ("ref", "accessors", False),
                  "material": ("ref", "materials", False), "mode": ("int", (0, 6), False),
                  "targets": ("list_attrs", None, False)},
    "nodes": {"camera": ("ref", "cameras", False), "children": ("refs", "nodes", False), "skin": ("ref", "skins", False),
              "matrix": ("nums", 16, False), "mesh": ("ref", "meshes", False), "rotation": ("nums", 4, False),
              "scale": ("nums", 3, False), "translation": ("nums", 3, False), "weights": ("nums", None, False),
              "name": ("str", None, False)},
    "samplers": {"magFilter": ("enum", {9728, 9729}, False), "minFilter": ("enum", {9728, 9729, 9984, 9985, 9986, 9987}, False),
                 "wrapS": ("enum", {33071, 33648, 10497}, False), "wrapT": ("enum", {33071, 33648, 10497}, False),
                 "name": ("str", None, False)},
    "scenes": {"nodes": ("refs", "nodes", False), "name": ("str", None, False)},
    "skins": {"inverseBindMatrices": ("ref", "accessors", False), "skeleton": ("ref", "nodes", False),
              "joints": ("refs", "nodes", True), "name": ("str", None, False)},
    "textures": {"sampler": ("ref", "samplers", False), "source": ("ref", "images", False), "name": ("str", None, False)},
}
_TOP_ARRAYS = ("accessors", "animations", "buffers", "bufferViews", "cameras", "images", "materials", "meshes", "nodes",
               "samplers", "scenes", "skins", "textures")
#: required extensions whose data motiongen cannot read (the geometry is not in the accessors)
_UNSUPPORTED = {"KHR_draco_mesh_compression": "Draco-compressed", "EXT_meshopt_compression": "meshopt-compressed"}


def _is_int(v) -> bool:
    return isinstance(v, int) and not isinstance(v, bool)


def _is_num(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


class _Schema:
    """Checks a glTF JSON document against :data:`_SCHEMA`; raises MotionFormatError at the first problem."""

    def __init__(self, doc: dict, path: Path):
        from motiongen.mocap.gltf import COMPONENTS, WIDTH

        self.doc, self.path = doc, path
        self.sizes = {k: len(doc.get(k) or []) if isinstance(doc.get(k), list) else 0 for k in _TOP_ARRAYS}
        self.enums = {("accessors", "componentType"): set(COMPONENTS), ("accessors", "type"): set(WIDTH)}

    def fail(self, where: str, what: str):
        raise MotionFormatError(f"{where}: {what}", self.path)

    def run(self) -> None:
        doc = self.doc
        if not isinstance(doc.get("asset"), dict):
            self.fail("asset", "required (an object with the glTF version)")
        self.obj(doc["asset"], "asset", "asset")
        if not str(doc["asset"]["version"]).startswith("2."):
            self.fail("asset.version", f"glTF {doc['asset']['version']!r}; only glTF 2.x is supported")
        for key in _TOP_ARRAYS:
            items = doc.get(key)
            if items is None:
                continue
            if not isinstance(items, list):
                self.fail(key, "must be an array")
            if len(items) > MAX_GLTF_ITEMS:
                self.fail(key, f"{len(items):,} entries; a rig may have at most {MAX_GLTF_ITEMS:,}")
            for i, item in enumerate(items):
                self.obj(item, key, f"{key}[{i}]")
        if "scene" in doc and doc["scene"] is not None:
            self.value(doc["scene"], ("ref", "scenes", True), "scene", "scene")
        for key in ("extensionsUsed", "extensionsRequired"):
            v = doc.get(key)
            if v is not None and (not isinstance(v, list) or not all(isinstance(x, str) for x in v)):
                self.fail(key, "must be an array of extension names")
        if "KHR_mesh_quantization" in (doc.get("extensionsUsed") or []) and \
                "KHR_mesh_quantization" not in (doc.get("extensionsRequired") or []):
            self.fail("extensionsUsed", "KHR_mesh_quantization changes how accessors are read: it must be in extensionsRequired")
        for name in doc.get("extensionsRequired") or []:
            if name not in (doc.get("extensionsUsed") or []):
                self.fail("extensionsRequired", f"{name!r} is required but not in extensionsUsed")
            if name in _UNSUPPORTED:
                self.fail("extensionsRequired", f"the file is {_UNSUPPORTED[name]} ({name}); motiongen reads plain glTF "
                          "buffers: decompress it first (for example with glTF-Transform)")
        if doc.get("extensions") is not None and not isinstance(doc["extensions"], dict):
            self.fail("extensions", "must be an object")

    def obj(self, item, schema: str, where: str) -> None:
        if not isinstance(item, dict):
            self.fail(where, "must be an object")
        for key, spec in _SCHEMA[schema].items():
            if key not in item or item[key] is None:
                if spec[2]:
                    self.fail(where, f"'{key}' is required")
                continue
            self.value(item[key], spec, f"{where}.{key}", (schema, key))
        ext = item.get("extensions")
        if ext is not None and not isinstance(ext, dict):
            self.fail(f"{where}.extensions", "must be an object")

    def value(self, v, spec, where: str, key) -> None:
        kind, arg = spec[0], spec[1]
        if kind == "int":
            if not _is_int(v) or not arg[0] <= v <= arg[1]:
                self.fail(where, f"expected an integer {_range(arg)}, found {_show(v)}")
        elif kind == "num":
            if not _is_num(v) or (arg is not None and not arg[0] <= v <= arg[1]):
                self.fail(where, f"expected a number{' ' + _range(arg) if arg else ''}, found {_show(v)}")
        elif kind == "bool":
            if not isinstance(v, bool):
                self.fail(where, f"expected true or false, found {_show(v)}")
        elif kind == "str":
            if not isinstance(v, str):
                self.fail(where, f"expected a string, found {_show(v)}")
        elif kind == "nums":
            if not isinstance(v, list) or not all(_is_num(x) for x in v) or (arg is not None and len(v) != arg):
                self.fail(where, f"expected {'an array of ' + str(arg) if arg else 'an array of'} numbers, found {_show(v)}")
        elif kind == "enum":
            allowed = arg or self.enums[key]
            numeric = any(isinstance(a, int) for a in allowed)
            if isinstance(v, (list, dict, bool)) or v not in allowed or (numeric and not _is_int(v)):
                self.fail(where, f"expected one of {sorted(allowed, key=str)}, found {_show(v)}")
        elif kind == "ref":
            n = self.sizes[arg]
            if not _is_int(v) or not 0 <= v < n:
                self.fail(where, f"{arg} index {_show(v)} does not exist (the file has {n} {arg})")
        elif kind == "refs":
            n = self.sizes[arg]
            if not isinstance(v, list):
                self.fail(where, f"expected an array of {arg} indices, found {_show(v)}")
            for k, x in enumerate(v):
                if not _is_int(x) or not 0 <= x < n:
                    self.fail(f"{where}[{k}]", f"{arg} index {_show(x)} does not exist (the file has {n} {arg})")
            if len(set(v)) != len(v):
                self.fail(where, f"an index repeats ({_show(v)})")
        elif kind in ("obj", "list"):
            if kind == "obj":
                self.obj(v, arg, where)
            else:
                if not isinstance(v, list) or not v:
                    self.fail(where, "expected a non-empty array of objects")
                for k, x in enumerate(v):
                    self.obj(x, arg, f"{where}[{k}]")
        elif kind in ("attrs", "list_attrs"):
            for k, attrs in enumerate(v if kind == "list_attrs" else [v]):
                w = f"{where}[{k}]" if kind == "list_attrs" else where
                if not isinstance(attrs, dict) or (kind == "attrs" and not attrs):
                    self.fail(w, "expected an object of attribute -> accessor index")
                for name, x in attrs.items():
                    self.value(x, ("ref", "accessors", True), f"{w}.{name}", key)


def _range(arg) -> str:
    lo, hi = arg
    return f"≥ {lo:g}" if hi == _INF else f"from {lo:g} to {hi:g}"


def _show(v) -> str:
    text = json.dumps(v) if not isinstance(v, float) else repr(v)
    return text if len(text) <= 60 else text[:57] + "..."


# ---- glTF: data -------------------------------------------------------------------------------------------

class _GltfData:
    """The semantic checks of a schema-valid glTF document: buffers, views and accessors in bounds,
    images, meshes, the node tree, skins. ``blobs``: each buffer's bytes."""

    def __init__(self, doc: dict, path: Path, bin_chunk: bytes | None):
        self.doc, self.path, self.bin = doc, path, bin_chunk
        self.arr = {k: doc.get(k) or [] for k in _TOP_ARRAYS}
        self.blobs: list[bytes] = []
        self.external = 0

    def fail(self, where: str, what: str):
        raise MotionFormatError(f"{where}: {what}", self.path)

    def run(self) -> None:
        self.buffers()
        self.views()
        self.accessors()
        self.images()
        self.meshes()
        self.strides()
        self.parent = self.nodes()
        self.scenes()
        self.skins()
        self.animations()

    def _external(self, uri: str, where: str) -> bytes:
        from motiongen.mocap.gltf import external_file

        f = external_file(uri, self.path.parent, where, self.path)
        self.external += _check_size(f, self.path)
        if self.external > MAX_FILE_BYTES:
            self.fail(where, f"the rig's external files exceed {MAX_FILE_BYTES // 2**20} MiB together")
        return _read(f, self.path)

    def buffers(self) -> None:
        from motiongen.mocap.gltf import data_uri_bytes

        for i, b in enumerate(self.arr["buffers"]):
            where, uri = f"buffers[{i}]", b.get("uri")
            if uri is None:
                if "EXT_meshopt_compression" in (b.get("extensions") or {}):
                    self.fail(where, "a meshopt fallback buffer without data (EXT_meshopt_compression); decompress the "
                              "file first (for example with glTF-Transform)")
                if i != 0 or self.bin is None:
                    self.fail(where, "has no uri, so it must be the binary chunk of a .glb (buffer 0), and the file has none")
                data, source = self.bin, "the .glb's binary chunk"
            elif uri.startswith("data:"):
                try:
                    data = data_uri_bytes(uri)
                except ValueError as e:
                    self.fail(where + ".uri", str(e))
                source = "its data URI"
            else:
                data, source = self._external(uri, where + ".uri"), repr(uri[:60])
            if len(data) < b["byteLength"]:
                self.fail(where, f"byteLength is {b['byteLength']} but {source} holds {len(data)} bytes (truncated file?)")
            self.blobs.append(data)

    def views(self) -> None:
        for i, v in enumerate(self.arr["bufferViews"]):
            start, length = v.get("byteOffset") or 0, v["byteLength"]
            size = self.arr["buffers"][v["buffer"]]["byteLength"]
            if start + length > size:
                self.fail(f"bufferViews[{i}]", f"bytes {start} to {start + length} run past the end of buffer {v['buffer']} "
                          f"({size} bytes)")
            stride = v.get("byteStride")
            if stride is not None and stride % 4:
                self.fail(f"bufferViews[{i}].byteStride", f"must be a multiple of 4, found {stride}")

    def accessors(self) -> None:
        from motiongen.mocap.gltf import COMPONENTS, WIDTH, element_size

        for i, a in enumerate(self.arr["accessors"]):
            where = f"accessors[{i}]"
            comp, kind, count = a["componentType"], a["type"], a["count"]
            itemsize = np.dtype(COMPONENTS[comp]).itemsize
            if a.get("normalized") and comp in (5125, 5126):
                self.fail(where + ".normalized", "only byte and short components can be normalized")
            for key in ("min", "max"):
                if a.get(key) is not None and len(a[key]) != WIDTH[kind]:
                    self.fail(f"{where}.{key}", f"a {kind} accessor needs {WIDTH[kind]} numbers, found {len(a[key])}")
            size = element_size(comp, kind)
            if a.get("bufferView") is not None:
                self._extent(where, a["bufferView"], a.get("byteOffset") or 0, count, size, itemsize, vertex=True)
            elif a.get("byteOffset"):
                self.fail(where + ".byteOffset", "an accessor without a bufferView has no byteOffset")
            sp = a.get("sparse")
            if sp is not None:
                if sp["count"] > count:
                    self.fail(where + ".sparse.count", f"{sp['count']} is more than the accessor's count {count}")
                idx = sp["indices"]
                self._extent(where + ".sparse.indices", idx["bufferView"], idx.get("byteOffset") or 0, sp["count"],
                             np.dtype(COMPONENTS[idx["componentType"]]).itemsize,
                             np.dtype(COMPONENTS[idx["componentType"]]).itemsize, vertex=False)
                val = sp["values"]
                self._extent(where + ".sparse.values", val["bufferView"], val.get("byteOffset") or 0, sp["count"], size,
                             itemsize, vertex=False)

    def _extent(self, where: str, view_index: int, offset: int, count: int, size: int, itemsize: int, *, vertex: bool) -> None:
        view = self.arr["bufferViews"][view_index]
        stride = (view.get("byteStride") if vertex else None) or size
        if offset % itemsize or ((view.get("byteOffset") or 0) + offset) % itemsize:
            self.fail(where, f"byteOffset {offset} (in a view at {view.get('byteOffset') or 0}) is not a multiple of its "
                      f"component size {itemsize}")
        if stride < size or stride % itemsize:
            self.fail(where, f"bufferView {view_index}'s byteStride {stride} is smaller than an element ({size} bytes) or not "
                      f"a multiple of its component size")
        end = offset + stride * (count - 1) + size
        if end > view["byteLength"]:
            self.fail(where, f"{count} elements of {size} bytes from offset {offset} (stride {stride}) need {end} bytes, but "
                      f"bufferView {view_index} has {view['byteLength']} (the accessor claims more data than its buffer holds)")

    def images(self) -> None:
        from motiongen.mocap.gltf import data_uri_bytes

        for i, im in enumerate(self.arr["images"]):
            where = f"images[{i}]"
            uri, view = im.get("uri"), im.get("bufferView")
            if (uri is None) == (view is None):
                self.fail(where, "needs exactly one of uri and bufferView")
            if view is not None and not im.get("mimeType"):
                self.fail(where, "an image in a bufferView needs a mimeType")
            if uri is not None and uri.startswith("data:"):
                try:
                    data = data_uri_bytes(uri)
                except ValueError as e:
                    self.fail(where + ".uri", str(e))
            elif uri is not None:
                data = self._external(uri, where + ".uri")
            else:
                v = self.arr["bufferViews"][view]
                data = self.blobs[v["buffer"]][(v.get("byteOffset") or 0):(v.get("byteOffset") or 0) + v["byteLength"]]
            webp = data[:4] == b"RIFF" and data[8:12] == b"WEBP"
            if not any(data.startswith(magic) for magic in _IMAGE_MAGIC) and not webp:
                self.fail(where, f"is not a PNG, JPEG, WebP or KTX2 image (it starts with {data[:8]!r})")

    def meshes(self) -> None:
        accessors = self.arr["accessors"]
        for m, mesh in enumerate(self.arr["meshes"]):
            for p, prim in enumerate(mesh["primitives"]):
                where = f"meshes[{m}].primitives[{p}]"
                counts = {}
                for name, a in prim["attributes"].items():
                    acc = accessors[a]
                    counts[name] = acc["count"]
                    need = _ATTRIBUTE_TYPES.get(name.split("_")[0] if name[:1] != "_" else "_")
                    if need is not None and not self._quantized() and (
                            acc["type"] not in need[0] or acc["componentType"] not in need[1]
                            or bool(acc.get("normalized")) != need[2] and acc["componentType"] != 5126):
                        norm = " normalized" if acc.get("normalized") else ""
                        self.fail(f"{where}.attributes.{name}", f"accessor {a} is {acc['type']} of component type "
                                  f"{acc['componentType']}{norm}; {name} must be {need[3]}")
                if len(set(counts.values())) > 1:
                    self.fail(where + ".attributes", f"attributes have different counts ({counts})")
                if prim.get("indices") is not None:
                    acc = accessors[prim["indices"]]
                    if acc["type"] != "SCALAR" or acc["componentType"] not in (5121, 5123, 5125) or acc.get("normalized"):
                        self.fail(where + ".indices", f"accessor {prim['indices']} must be SCALAR unsigned byte, short or int")
                material = self.arr["materials"][prim["material"]] if prim.get("material") is not None else {}
                for key, info in _texture_infos(material):
                    if f"TEXCOORD_{info.get('texCoord') or 0}" not in counts:
                        self.fail(where, f"its material's {key} reads TEXCOORD_{info.get('texCoord') or 0}, which the "
                                  "primitive does not have")
                joints = sorted(k for k in counts if k.startswith("JOINTS_"))
                weights = sorted(k for k in counts if k.startswith("WEIGHTS_"))
                if [k[7:] for k in joints] != [k[8:] for k in weights]:
                    self.fail(where + ".attributes", f"JOINTS_n and WEIGHTS_n come in pairs, found {joints + weights}")

    def strides(self) -> None:
        """A bufferView with a byteStride holds vertex attributes only (glTF 2.0 §3.6.2.4)."""
        accessors, views = self.arr["accessors"], self.arr["bufferViews"]
        other = {}
        for m, mesh in enumerate(self.arr["meshes"]):
            for p, prim in enumerate(mesh["primitives"]):
                if prim.get("indices") is not None:
                    other[prim["indices"]] = f"meshes[{m}].primitives[{p}].indices"
        for s, skin in enumerate(self.arr["skins"]):
            if skin.get("inverseBindMatrices") is not None:
                other[skin["inverseBindMatrices"]] = f"skins[{s}].inverseBindMatrices"
        for a, anim in enumerate(self.arr["animations"]):
            for k, sampler in enumerate(anim["samplers"]):
                other[sampler["input"]] = other[sampler["output"]] = f"animations[{a}].samplers[{k}]"
        for i, acc in other.items():
            view = accessors[i].get("bufferView")
            if view is not None and views[view].get("byteStride") is not None:
                self.fail(f"bufferViews[{view}].byteStride", f"only vertex attributes may be strided, and {acc} (accessor {i}) "
                          "reads this view")
        for i, im in enumerate(self.arr["images"]):
            if im.get("bufferView") is not None and views[im["bufferView"]].get("byteStride") is not None:
                self.fail(f"bufferViews[{im['bufferView']}].byteStride", f"images[{i}] reads this view; it may not be strided")

    def _quantized(self) -> bool:
        return "KHR_mesh_quantization" in (self.doc.get("extensionsRequired") or [])

    def nodes(self) -> list[int]:
        nodes = self.arr["nodes"]
        parent = [-1] * len(nodes)
        for i, n in enumerate(nodes):
            for c in n.get("children") or []:
                if c == i:
                    self.fail(f"nodes[{i}].children", "a node cannot be its own child")
                if parent[c] >= 0:
                    self.fail(f"nodes[{i}].children", f"node {c} is already a child of node {parent[c]}; a node has one parent")
                parent[c] = i
            where = f"nodes[{i}]"
            if n.get("skin") is not None and n.get("mesh") is None:
                self.fail(where, "a node with a skin needs a mesh")
            if n.get("matrix") is not None:
                if any(n.get(k) is not None for k in ("translation", "rotation", "scale")):
                    self.fail(where, "has both a matrix and translation/rotation/scale; a node has one or the other")
                problem = _matrix_problem(np.asarray(n["matrix"], dtype=np.float64).reshape(1, 4, 4).transpose(0, 2, 1),
                                          shear=True, singular=False)
                if problem:
                    self.fail(where + ".matrix", problem[1])
            for key in ("translation", "scale"):
                if n.get(key) is not None and max(abs(x) for x in n[key]) > MAX_ABS_VALUE:
                    self.fail(f"{where}.{key}", f"a value beyond ±{MAX_ABS_VALUE:g}")
            if n.get("rotation") is not None and abs(math.sqrt(sum(x * x for x in n["rotation"])) - 1.0) > _TOL:
                self.fail(where + ".rotation", f"expected a unit quaternion (x, y, z, w), found {_show(n['rotation'])}")
        self.depth = _check_tree(parent, self.path, lambda i: f"node {i}")
        return parent

    def scenes(self) -> None:
        for s, scene in enumerate(self.arr["scenes"]):
            for n in scene.get("nodes") or []:
                if self.parent[n] >= 0:
                    self.fail(f"scenes[{s}].nodes", f"node {n} is a child of node {self.parent[n]}; a scene lists root nodes")

    def skins(self) -> None:
        accessors = self.arr["accessors"]
        for s, skin in enumerate(self.arr["skins"]):
            where = f"skins[{s}]"
            joints = skin["joints"]
            if not joints:
                self.fail(where + ".joints", "a skin needs joints")
            if len(joints) > MAX_JOINTS:
                self.fail(where + ".joints", f"{len(joints):,} joints; a rig may have at most {MAX_JOINTS:,}")
            ibm = skin.get("inverseBindMatrices")
            if ibm is not None:
                acc = accessors[ibm]
                if acc["type"] != "MAT4" or acc["componentType"] != 5126:
                    self.fail(where + ".inverseBindMatrices", f"accessor {ibm} is {acc['type']} of component type "
                              f"{acc['componentType']}; inverse bind matrices must be MAT4 float (5126)")
                if acc["count"] < len(joints):
                    self.fail(where + ".inverseBindMatrices", f"accessor {ibm} has {acc['count']} matrices for "
                              f"{len(joints)} joints")

    def animations(self) -> None:
        """Channels and samplers (a rig's clips are not written back, but a take read as a rig is read)."""
        accessors = self.arr["accessors"]
        for a, anim in enumerate(self.arr["animations"]):
            for c, ch in enumerate(anim["channels"]):
                where = f"animations[{a}].channels[{c}]"
                if ch["sampler"] >= len(anim["samplers"]):
                    self.fail(where + ".sampler", f"sampler {ch['sampler']} does not exist (the animation has "
                              f"{len(anim['samplers'])})")
                sampler = anim["samplers"][ch["sampler"]]
                inp, out = accessors[sampler["input"]], accessors[sampler["output"]]
                if inp["type"] != "SCALAR" or inp["componentType"] != 5126:
                    self.fail(where, f"its sampler's input (accessor {sampler['input']}) must be SCALAR float key times")
                prop = ch["target"]["path"]
                if prop == "weights":
                    continue
                need = {"translation": ("VEC3", {5126}), "scale": ("VEC3", {5126}),
                        "rotation": ("VEC4", {5126, 5120, 5121, 5122, 5123})}[prop]
                keys = inp["count"] * (3 if sampler.get("interpolation") == "CUBICSPLINE" else 1)
                if out["type"] != need[0] or out["componentType"] not in need[1] or out["count"] != keys:
                    self.fail(where, f"its {prop} sampler's output (accessor {sampler['output']}) must be {need[0]} with "
                              f"{keys} values for {inp['count']} key times")


_IMAGE_MAGIC = (b"\x89PNG\r\n\x1a\n", b"\xff\xd8\xff", b"\xabKTX 20\xbb\r\n\x1a\n")


def _texture_infos(material: dict):
    """(name, textureInfo) of a material's core textures."""
    pbr = material.get("pbrMetallicRoughness") or {}
    for key, info in (("baseColorTexture", pbr.get("baseColorTexture")),
                      ("metallicRoughnessTexture", pbr.get("metallicRoughnessTexture")),
                      ("normalTexture", material.get("normalTexture")), ("occlusionTexture", material.get("occlusionTexture")),
                      ("emissiveTexture", material.get("emissiveTexture"))):
        if info is not None:
            yield key, info


#: attribute prefix -> (types, component types, normalized, what the spec says) (KHR_mesh_quantization relaxes them)
_ATTRIBUTE_TYPES = {
    "POSITION": ({"VEC3"}, {5126}, False, "VEC3 float"),
    "NORMAL": ({"VEC3"}, {5126}, False, "VEC3 float"),
    "TANGENT": ({"VEC4"}, {5126}, False, "VEC4 float"),
    "JOINTS": ({"VEC4"}, {5121, 5123}, False, "VEC4 unsigned byte or short (not normalized)"),
    "WEIGHTS": ({"VEC4"}, {5126, 5121, 5123}, True, "VEC4 float, or normalized unsigned byte or short"),
    "TEXCOORD": ({"VEC2"}, {5126, 5121, 5123}, True, "VEC2 float, or normalized unsigned byte or short"),
    "COLOR": ({"VEC3", "VEC4"}, {5126, 5121, 5123}, True, "VEC3/VEC4 float, or normalized unsigned byte or short"),
}


# ---- glTF: a fast pygltflib document ----------------------------------------------------------------------
#
# pygltflib decodes JSON through dataclasses_json, about 3 ms per accessor (3 s for a character with 24
# clips); the loader builds the same dataclasses directly: the same values (unknown keys dropped, missing
# ones at their defaults, attributes as ``Attributes``, the ints of float fields as floats), so the
# writers' bytes do not change (a test compares both documents' JSON).

_PLANS: dict[type, dict[str, tuple[str, Any]]] = {}


def _plan(cls) -> dict[str, tuple[str, Any]]:
    if cls not in _PLANS:
        import pygltflib

        hints = typing.get_type_hints(cls)
        plan = {}
        for f in fields(cls):
            t = hints[f.name]
            args = [a for a in typing.get_args(t) if a is not type(None)] if typing.get_origin(t) is typing.Union else [t]
            t = args[0] if len(args) == 1 else t
            if t is pygltflib.Attributes:
                plan[f.name] = ("attrs", None)
            elif t is float:
                plan[f.name] = ("float", None)
            elif typing.get_origin(t) in (list, typing.List) and typing.get_args(t) == (float,):
                plan[f.name] = ("floats", None)
            elif is_dataclass(t):
                plan[f.name] = ("obj", t)
            elif typing.get_origin(t) in (list, typing.List) and typing.get_args(t) and is_dataclass(typing.get_args(t)[0]):
                plan[f.name] = ("list", typing.get_args(t)[0])
            else:
                plan[f.name] = ("raw", None)
        _PLANS[cls] = plan
    return _PLANS[cls]


def _build(cls, d: dict):
    import pygltflib

    kwargs = {}
    for name, (kind, sub) in _plan(cls).items():
        if name not in d:
            continue
        v = d[name]
        if v is None or kind == "raw":
            kwargs[name] = v
        elif kind == "float":   # dataclasses_json turns the ints of float fields into floats (1 -> 1.0)
            kwargs[name] = float(v) if _is_int(v) else v
        elif kind == "floats":
            kwargs[name] = [float(x) if _is_int(x) else x for x in v] if isinstance(v, list) else v
        elif kind == "attrs":
            kwargs[name] = pygltflib.Attributes(**v)
        elif kind == "obj":
            kwargs[name] = _build(sub, v)
        else:
            kwargs[name] = [_build(sub, x) for x in v]
    return cls(**kwargs)


def gltf_document(doc: dict):
    """A ``pygltflib.GLTF2`` of a (checked) glTF JSON dict, as ``GLTF2.from_json`` builds it."""
    import pygltflib

    return _build(pygltflib.GLTF2, doc)


# ---- glTF: the rig ------------------------------------------------------------------------------------------

def _node_trs(node) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    if node.matrix is not None and any(abs(v - e) > 0 for v, e in zip(node.matrix, np.eye(4).T.ravel())):
        return decompose(np.asarray(node.matrix, dtype=np.float64).reshape(4, 4).T)
    t = np.asarray(node.translation if node.translation is not None else [0, 0, 0], dtype=np.float64)
    q = np.asarray(node.rotation if node.rotation is not None else [0, 0, 0, 1], dtype=np.float64)
    s = np.asarray(node.scale if node.scale is not None else [1, 1, 1], dtype=np.float64)
    return t, R.normalize(q), s


def _load_gltf(path: Path) -> Rig:
    data = _read(path, path)
    if data[:4] == b"glTF" or path.suffix.lower() == ".glb":
        text, bin_chunk = _glb_chunks(data, path)
    else:
        text, bin_chunk = data, None
    doc = _parse_json(text, path)
    _Schema(doc, path).run()
    if not doc.get("skins"):
        raise MotionFormatError("the glTF has no skin; a rig needs a skinned skeleton (skins[0])", path)
    checked = _GltfData(doc, path, bin_chunk)
    checked.run()
    gltf = gltf_document(doc)
    gltf._path, gltf._name = path.parent, path.name
    for acc in gltf.accessors:
        if acc.bufferView is None:
            acc.byteOffset = None   # pygltflib would write its default 0, which needs a bufferView (glTF 2.0 §5.1.1)
    _one_buffer(gltf, checked.blobs)
    parent_of = checked.parent

    joints = list(gltf.skins[0].joints)
    jset = set(joints)
    depth = checked.depth
    position = {n: k for k, n in enumerate(joints)}
    # joints in parents-before-children order; a joint's parent is its nearest ancestor that is a joint
    order = sorted(joints, key=lambda n: (depth[n], position[n]))
    index = {n: i for i, n in enumerate(order)}
    parents, roots = [], []
    for n in order:
        p = parent_of[n]
        while p >= 0 and p not in jset:
            p = parent_of[p]
        if p < 0:
            roots.append(n)
        elif parent_of[n] != p:
            raise MotionFormatError(f"joint node {n} ({gltf.nodes[n].name!r}) has a non-joint node between it and its parent "
                                    "joint; rigs whose joints are not one node tree are not supported", path)
        parents.append(-1 if p < 0 else index[p])
    if len(roots) != 1:
        raise MotionFormatError(f"the skin's joints form {len(roots)} trees (roots: nodes {roots[:5]}); a rig has one "
                                "root joint", path)
    skel = gltf.skins[0].skeleton
    if skel is not None and skel != roots[0] and skel not in _ancestors(parent_of, roots[0]):
        raise MotionFormatError(f"skins[0].skeleton: node {skel} is not the root joint {roots[0]} or above it", path)
    for n in order + _ancestors(parent_of, roots[0]):   # joints and what is above them must be invertible
        if gltf.nodes[n].matrix is not None:
            problem = _matrix_problem(np.asarray(gltf.nodes[n].matrix, dtype=np.float64).reshape(1, 4, 4).transpose(0, 2, 1))
            if problem:
                raise MotionFormatError(f"nodes[{n}].matrix: {problem[1]}", path)
    _joints_as_trs(gltf, order, path)
    ts, qs, ss = zip(*(_node_trs(gltf.nodes[n]) for n in order))
    above = np.eye(4)
    for n in reversed(_ancestors(parent_of, roots[0])):
        above = above @ trs_matrix(*_node_trs(gltf.nodes[n]))
    names = [gltf.nodes[n].name or f"joint{n}" for n in order]
    if len(set(names)) != len(names):
        dup = next(x for x in names if names.count(x) > 1)
        raise MotionFormatError(f"joint name {dup!r} repeats; a rig needs unique joint names", path)
    _check_gltf_data(gltf, path)
    return Rig(tuple(names), np.array(parents), np.array(ts), np.array(qs), np.array(ss), above, "gltf", path, gltf, order)


def _ancestors(parent_of, n: int) -> list[int]:
    out = []
    n = parent_of[n]
    while n >= 0:
        out.append(n)
        n = parent_of[n]
    return out


def _one_buffer(gltf, blobs: list[bytes]) -> None:
    """Every buffer's bytes in one binary blob (buffer 0), views moved to match: the writers embed and
    repack the document's data from buffer 0 (pygltflib merges one buffer only, and reads external files
    without percent-decoding their names). A .glb's own single buffer is left as it is."""
    import pygltflib

    if len(gltf.buffers) == 1:   # a .glb's chunk, or one data URI or external file as pygltflib would embed it
        gltf.set_binary_blob(blobs[0])
        gltf.buffers[0].uri = None
        return
    starts, chunks, offset = [], [], 0
    for b, data in zip(gltf.buffers, blobs):
        starts.append(offset)
        chunk = data[:b.byteLength]
        chunk += b"\0" * (-len(chunk) % 16)
        chunks.append(chunk)
        offset += len(chunk)
    for v in gltf.bufferViews:
        v.byteOffset = starts[v.buffer] + (v.byteOffset or 0)
        v.buffer = 0
    gltf.buffers = [pygltflib.Buffer(byteLength=offset)]
    gltf.set_binary_blob(b"".join(chunks))


def _joints_as_trs(gltf, order: list[int], path: Path) -> None:
    """Joint nodes given by a matrix get it as translation, rotation and scale in the document: the
    writers animate joints, and an animated node may not have a matrix (glTF 2.0 §3.5.3)."""
    for n in order:
        node = gltf.nodes[n]
        if node.matrix is None:
            continue
        t, q, s = decompose(np.asarray(node.matrix, dtype=np.float64).reshape(4, 4).T)
        node.matrix = None
        node.translation, node.rotation, node.scale = t.tolist(), q.tolist(), s.tolist()


def _check_gltf_data(gltf, path: Path) -> None:
    """The binary data the rig code reads: inverse bind matrices (finite, affine, invertible) and the
    skinned meshes (finite points and normals, vertex and joint indices in range, finite weights ≥ 0)."""
    from motiongen.mocap.gltf import gltf_accessor

    cache = {0: gltf.binary_blob()}

    def read(index, where):
        return gltf_accessor(gltf, index, path, cache)

    for a, anim in enumerate(gltf.animations):
        for k in {s.input for s in anim.samplers}:
            t = read(k, f"animations[{a}]")[:, 0]
            if not np.isfinite(t).all() or np.any(np.diff(t) <= 0) or t.min(initial=0) < 0:
                raise MotionFormatError(f"animations[{a}]: the key times of accessor {k} must be finite, ≥ 0 and increasing",
                                        path)

    for s, skin in enumerate(gltf.skins):
        if skin.inverseBindMatrices is not None:
            ibm = read(skin.inverseBindMatrices, f"skins[{s}]").astype(np.float64)[:len(skin.joints)]
            problem = _matrix_problem(ibm.reshape(-1, 4, 4).transpose(0, 2, 1))
            if problem:
                raise MotionFormatError(f"skins[{s}].inverseBindMatrices: the matrix of joint {problem[0]} "
                                        f"(node {skin.joints[problem[0]]}) {problem[1]}", path)
    skinned = {}
    for node in gltf.nodes:
        if node.mesh is not None and node.skin is not None:
            skinned.setdefault(node.mesh, set()).add(node.skin)
    for m, skins in skinned.items():
        slots = min(len(gltf.skins[s].joints) for s in skins)
        for p, prim in enumerate(gltf.meshes[m].primitives):
            where = f"meshes[{m}].primitives[{p}]"
            a = prim.attributes
            if a.POSITION is None:
                continue
            pos = read(a.POSITION, where)
            if pos.dtype.kind == "f" and (not np.isfinite(pos).all() or np.abs(pos).max(initial=0) > MAX_ABS_VALUE):
                raise MotionFormatError(f"{where}: POSITION (accessor {a.POSITION}) has values that are not finite or "
                                        f"beyond ±{MAX_ABS_VALUE:g}", path)
            if a.NORMAL is not None and not np.isfinite(read(a.NORMAL, where)).all():
                raise MotionFormatError(f"{where}: NORMAL (accessor {a.NORMAL}) has values that are not finite", path)
            for k in range(8):
                ji, wi = getattr(a, f"JOINTS_{k}", None), getattr(a, f"WEIGHTS_{k}", None)
                if ji is None or wi is None:
                    break
                j, w = read(ji, where), read(wi, where)
                if j.max(initial=0) >= slots:
                    raise MotionFormatError(f"{where}: JOINTS_{k} (accessor {ji}) names joint {int(j.max())}, but the skin "
                                            f"has {slots} joints", path)
                if w.dtype.kind == "f" and (not np.isfinite(w).all() or w.min(initial=0) < 0):
                    raise MotionFormatError(f"{where}: WEIGHTS_{k} (accessor {wi}) has weights that are negative or not "
                                            "finite", path)
            if prim.indices is not None:
                idx = read(prim.indices, where)
                if idx.max(initial=0) >= len(pos):
                    raise MotionFormatError(f"{where}: indices (accessor {prim.indices}) name vertex {int(idx.max())}, but "
                                            f"the primitive has {len(pos)}", path)
                if prim.mode in (None, 4) and idx.size % 3:
                    raise MotionFormatError(f"{where}: {idx.size} indices do not make whole triangles", path)
            elif prim.mode in (None, 4) and len(pos) % 3:
                raise MotionFormatError(f"{where}: {len(pos)} vertices without indices do not make whole triangles", path)


# ---- USD ------------------------------------------------------------------------------------------

_USD_EXTENSIONS = (".usd", ".usda", ".usdc", ".usdz")


def _inside(resolved: str, folder: Path) -> bool:
    outer = resolved.split("[", 1)[0]   # a package-relative path: "/dir/rig.usdz[textures/a.png]"
    try:
        target = Path(outer).resolve()
    except (OSError, RuntimeError):
        return False
    return Path(outer).is_absolute() and (target == folder or folder in target.parents)


#: a USD rig with a binary layer (a crate file, or a usdz package) is first loaded in a child process with
#: this much address space (plus 16 bytes per byte of the file) and time: USD's crate reader allocates
#: what a file declares, so a 10-kB file can ask for 16 GB and minutes; the child runs out instead, and
#: the rig is refused
PROBE_BYTES = 3 * 2**30
PROBE_SECONDS = 30.0
_PROBE_ENV = "MOTIONGEN_RIG_PROBE"
_PROBED: dict[tuple, str | None] = {}
_PROBE = r"""
import sys
try:
    import resource
    resource.setrlimit(resource.RLIMIT_AS, (int(sys.argv[2]), int(sys.argv[2])))
except (ImportError, ValueError, OSError):   # no address-space limit here (Windows, macOS): the time limit stays
    pass
try:
    from motiongen.errors import MotionFormatError
    from motiongen.retarget.rig import load_rig
    load_rig(sys.argv[1])
except MotionFormatError as e:
    print(e.reason, flush=True)
    sys.exit(2)
except MemoryError:
    print("it needs more memory than a rig may use", flush=True)
    sys.exit(3)
except BaseException as e:
    print(f"{type(e).__name__}: {' '.join(str(e).split())[-300:]}", flush=True)
    sys.exit(4)
"""


class _BinaryLayer(Exception):
    """Raised while scanning a rig's layers in this process when one is binary (see PROBE_BYTES)."""


def _probe_usd(path: Path) -> None:
    """Loads the USD rig ``path`` in a child process limited to PROBE_BYTES and PROBE_SECONDS; refuses
    it with the child's reason when that fails (results kept per file version)."""
    import os
    import subprocess
    import sys

    st = path.stat()
    key = (str(path.resolve()), st.st_size, st.st_mtime_ns)
    if key not in _PROBED:
        env = dict(os.environ, **{_PROBE_ENV: "1", "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"})
        env["PYTHONPATH"] = os.pathsep.join([str(Path(__file__).resolve().parents[2]), env.get("PYTHONPATH", "")])   # motiongen
        try:
            run = subprocess.run([sys.executable, "-c", _PROBE, str(path), str(PROBE_BYTES + 16 * st.st_size)],
                                 capture_output=True, text=True, timeout=PROBE_SECONDS, env=env)
            lines = run.stdout.strip().splitlines()
            if run.returncode == 0:
                _PROBED[key] = None
            elif run.returncode in (2, 3) and lines:
                _PROBED[key] = lines[-1]
            elif run.returncode == 4 and lines:
                _PROBED[key] = f"not a readable USD file ({lines[-1][:200]})"
            else:
                _PROBED[key] = f"not a readable USD file (the USD reader crashed on it: exit {run.returncode})"
        except subprocess.TimeoutExpired:
            _PROBED[key] = f"not a readable USD file (reading it takes more than {PROBE_SECONDS:g} s)"
    if _PROBED[key] is not None:
        raise MotionFormatError(_PROBED[key], path)


def _is_binary_usd(file: Path) -> bool:
    try:
        with open(file, "rb") as f:
            head = f.read(8)
    except OSError:
        return False
    return head == b"PXR-USDC" or head[:4] == b"PK\x03\x04"


def _usd_layers(path: Path, probe: bool):
    """The rig's root layer, after every layer it would compose (sublayers, references, payloads,
    recursively), value clips and asset-valued attributes were checked to resolve inside its folder and
    every layer to exist, be USD and fit the size limit. Nothing is composed."""
    from pxr import Sdf, Tf

    folder = path.resolve().parent

    def open_layer(file: str, via: str):
        if probe and _is_binary_usd(Path(file.split("[", 1)[0])):
            raise _BinaryLayer(file)
        try:
            layer = Sdf.Layer.Find(file)
            if layer is not None:
                layer.Reload()
            else:
                layer = Sdf.Layer.FindOrOpen(file)
        except Tf.ErrorException as e:
            raise MotionFormatError(f"{via}not a readable USD file ({_tf_message(e, path)})", path) from None
        if layer is None:
            raise MotionFormatError(f"{via}not a readable USD file", path)
        return layer

    def check(asset: str, layer, what: str, *, arc: bool) -> str | None:
        if not asset:
            return None
        where = f"{what} @{asset[:80]}@"
        if asset.startswith("`") or "${" in asset:
            raise MotionFormatError(f"{where}: asset path expressions are not accepted in a rig", path)
        if re.match(r"^[A-Za-z][A-Za-z0-9+.-]*:", asset):
            raise MotionFormatError(f"{where}: a URL or drive path; a rig's files must sit inside its folder", path)
        resolved = layer.ComputeAbsolutePath(asset)
        if resolved and not Path(resolved.split("[", 1)[0]).is_absolute():   # a search path found nothing
            resolved = str(Path(layer.realPath.split("[", 1)[0]).parent / asset)
        if not resolved or not _inside(resolved, folder):
            raise MotionFormatError(f"{where} resolves outside the rig's folder ({folder}); a rig's files must sit "
                                    "inside it", path)
        if not arc:
            return None
        outer = resolved.split("[", 1)[0]
        if not Path(outer).is_file():
            raise MotionFormatError(f"{where}: no such file ({resolved})", path)
        if Path(outer).suffix.lower() not in _USD_EXTENSIONS:
            raise MotionFormatError(f"{where}: composition arcs of a rig must name USD files", path)
        _check_size(Path(outer), path)
        return resolved

    root = open_layer(str(path), "")
    seen, todo = {root.identifier}, [root]
    layers = []
    while todo:
        layer = todo.pop()
        layers.append(layer)
        via = "" if layer is root else f"{Path(layer.identifier.split('[', 1)[0]).name}: "
        deps = []
        for asset in layer.GetCompositionAssetDependencies():
            resolved = check(asset, layer, f"{via}the layer's sublayer, reference or payload", arc=True)
            if resolved and resolved not in seen:
                deps.append(resolved)
        _check_layer_assets(layer, lambda a, what: check(a, layer, via + what, arc=False))
        for resolved in deps:
            seen.add(resolved)
            if len(seen) > MAX_USD_LAYERS:
                raise MotionFormatError(f"the rig composes more than {MAX_USD_LAYERS} layers", path)
            todo.append(open_layer(resolved, f"{Path(resolved.split('[', 1)[0]).name}: "))
    return root, layers


def _check_layer_assets(layer, check) -> None:
    """Calls ``check(asset path, what)`` for value clips and asset-valued attributes of every spec."""
    from pxr import Sdf

    asset_types = (Sdf.ValueTypeNames.Asset, Sdf.ValueTypeNames.AssetArray)

    def assets(value):
        if isinstance(value, Sdf.AssetPath):
            yield value.path
        elif isinstance(value, (Sdf.AssetPathArray, list, tuple)):
            for v in value:
                yield from assets(v)
        elif isinstance(value, dict):
            for v in value.values():
                yield from assets(v)

    def visit(spec_path):
        if spec_path.IsPropertyPath():
            attr = layer.GetAttributeAtPath(spec_path)
            if attr is None or attr.typeName not in asset_types:
                return
            values = [attr.default] if attr.HasDefaultValue() else []
            values += [layer.QueryTimeSample(spec_path, t) for t in layer.ListTimeSamplesForPath(spec_path)]
            for a in (a for v in values for a in assets(v)):
                check(a, f"attribute {spec_path}")
        elif spec_path.IsPrimPath() or spec_path.IsPrimVariantSelectionPath():
            prim = layer.GetPrimAtPath(spec_path)
            if prim is None:
                return
            for key in ("clips", "clipAssetPaths", "clipManifestAssetPath"):
                if prim.HasInfo(key):
                    for a in assets(prim.GetInfo(key)):
                        check(a, f"value clip of {spec_path}")

    layer.Traverse(Sdf.Path.absoluteRootPath, visit)


def _tf_message(e, path: Path | None = None) -> str:
    """The gist of a Tf.ErrorException on one line (the rig's folder left out of the paths it quotes)."""
    text = re.sub(r"pxrInternal_v\d+_\d+_\d+__pxrReserved__::", "", _tf_gist(e))
    if path is not None:
        text = text.replace(str(path.resolve().parent) + "/", "").replace(str(path.parent) + "/", "")
        text = re.sub(re.escape(path.name) + r":(\d+):(\d+): ", r"line \1, column \2: ", text)
    return text


def _tf_gist(e) -> str:
    parts = []
    for arg in e.args:
        try:
            parts.append(str(arg))
        except UnicodeDecodeError:   # USD quotes the offending bytes of a file that is not UTF-8
            return "the file has bytes that are not UTF-8 text"
    text = " ".join(" ".join(parts).split())
    m = re.search(r"[^:]*: '(.*)'$", text) or re.search(r"at line \d+ in file \S+ : (.*)$", text)
    return (m.group(1) if m else text)[:200]


def _usd_array(attr, type_name, what: str, path: Path):
    """An attribute's default value, refusing other value types."""
    if not attr or not attr.HasAuthoredValue():
        return None
    if attr.GetTypeName() != type_name:
        raise MotionFormatError(f"{what} is {attr.GetTypeName()}; expected {type_name}", path)
    return attr.Get()


def _load_usd(path: Path) -> Rig:
    """USD's own warnings (composition errors, schema complaints) are trapped, not printed: a rig that
    does not compose is refused in one line, and one that does loads quietly."""
    from pxr import Tf

    import os

    with Tf.DiagnosticTrap() as trap:
        try:
            try:
                return _load_usd_quietly(path, trap, probe=not os.environ.get(_PROBE_ENV))
            except _BinaryLayer:
                _probe_usd(path)
                return _load_usd_quietly(path, trap, probe=False)
        except UnicodeDecodeError:
            raise MotionFormatError("the file has text that is not UTF-8", path) from None
        except Tf.ErrorException as e:   # USD reads some values lazily: a corrupt one raises where it is read
            raise MotionFormatError(f"not a readable USD file ({_tf_message(e, path)})", path) from None
        finally:
            trap.Clear()


def _load_usd_quietly(path: Path, trap, probe: bool) -> Rig:
    from pxr import Sdf, Tf, Usd, UsdGeom, UsdSkel

    root_layer, _ = _usd_layers(path, probe)
    try:
        stage = Usd.Stage.Open(root_layer, Usd.Stage.LoadAll)
    except Tf.ErrorException as e:
        raise MotionFormatError(f"not a readable USD file ({_tf_message(e, path)})", path) from None
    if stage is None:
        raise MotionFormatError("not a readable USD file", path)
    trap.Clear()
    # what the USD writer does: flatten the stage and write it out. A list edit, field or value that cannot be
    # copied fails here, a value USD reads lazily (crate files) is read, and text that is not UTF-8 is found.
    stage.Flatten().ExportToString()
    warnings = [" ".join(w.commentary.split()) for w in trap.GetWarnings()]
    if warnings:
        raise MotionFormatError(f"the stage does not flatten cleanly ({warnings[0][:200]})", path)
    errors = stage.GetCompositionErrors()
    if errors:
        text = " ".join(str(errors[0]).split()).replace(str(path.resolve().parent) + "/", "")
        raise MotionFormatError(f"the stage does not compose ({len(errors)} composition error{'s' if len(errors) > 1 else ''}; "
                                f"the first: {text[:200]})", path)
    skel = next((UsdSkel.Skeleton(p) for p in stage.Traverse() if p.IsA(UsdSkel.Skeleton)), None)
    if skel is None:
        raise MotionFormatError("no UsdSkel Skeleton in the stage; a rig needs one", path)
    where = f"Skeleton {skel.GetPath()}"
    if not UsdSkel.Root.Find(skel.GetPrim()):
        raise MotionFormatError(f"{where} is not inside a SkelRoot; UsdSkel animates and skins only skeletons inside one", path)
    joints = [str(j) for j in _usd_array(skel.GetJointsAttr(), Sdf.ValueTypeNames.TokenArray, where + ".joints", path) or []]
    if not 1 <= len(joints) <= MAX_JOINTS:
        raise MotionFormatError(f"{where} has {len(joints):,} joints; a rig needs 1 to {MAX_JOINTS:,}", path)
    index = {}
    for j in joints:
        parts = j.split("/")
        if not all(parts) or any(c.isspace() for c in j):
            raise MotionFormatError(f"{where}: joint {j[:80]!r} is not a joint path (names separated by '/')", path)
        if len(parts) > MAX_DEPTH:
            raise MotionFormatError(f"{where}: joint {j[:80]!r}... is {len(parts)} deep; a rig may be at most {MAX_DEPTH} "
                                    "deep", path)
        if j in index:
            raise MotionFormatError(f"{where}: joint {j[:80]!r} is listed twice", path)
        index[j] = len(index)
    parents = []
    for j in joints:
        parent = j.rsplit("/", 1)[0] if "/" in j else None
        if parent is not None and parent not in index:
            raise MotionFormatError(f"{where}: joint {j[:80]!r} has no parent joint {parent[:80]!r} in the joint list", path)
        parents.append(-1 if parent is None else index[parent])
    if sum(p < 0 for p in parents) != 1 or any(p >= i for i, p in enumerate(parents)):
        raise MotionFormatError(f"{where}: a rig needs one root joint and parents listed before children", path)
    rest = _usd_array(skel.GetRestTransformsAttr(), Sdf.ValueTypeNames.Matrix4dArray, where + ".restTransforms", path)
    if rest is None or len(rest) != len(joints):
        raise MotionFormatError(f"{where} needs one restTransform per joint ({len(joints)}), found "
                                f"{0 if rest is None else len(rest)}", path)
    bind = _usd_array(skel.GetBindTransformsAttr(), Sdf.ValueTypeNames.Matrix4dArray, where + ".bindTransforms", path)
    if bind is not None and len(bind) != len(joints):
        raise MotionFormatError(f"{where} has {len(bind)} bindTransforms for {len(joints)} joints", path)
    local = np.array(rest, dtype=np.float64).transpose(0, 2, 1)   # Gf row-vector matrices -> column vectors
    problem = _matrix_problem(local)
    if problem:
        raise MotionFormatError(f"{where}.restTransforms: the matrix of joint {joints[problem[0]][:80]!r} {problem[1]}", path)
    if bind is not None:
        problem = _matrix_problem(np.array(bind, dtype=np.float64).transpose(0, 2, 1))
        if problem:
            raise MotionFormatError(f"{where}.bindTransforms: the matrix of joint {joints[problem[0]][:80]!r} {problem[1]}",
                                    path)
    t, q, s = decompose(local)
    try:
        xf = UsdGeom.Xformable(skel.GetPrim()).ComputeLocalToWorldTransform(Usd.TimeCode.Default())
    except Tf.ErrorException as e:
        raise MotionFormatError(f"{where}: its transform cannot be computed ({_tf_message(e, path)})", path) from None
    above = np.array(xf, dtype=np.float64).T
    mpu = UsdGeom.GetStageMetersPerUnit(stage)
    if not (math.isfinite(mpu) and 1e-9 <= mpu <= 1e9):
        raise MotionFormatError(f"metersPerUnit is {mpu}; expected a positive number", path)
    up = UsdGeom.GetStageUpAxis(stage)
    if up not in (UsdGeom.Tokens.y, UsdGeom.Tokens.z):
        raise MotionFormatError(f"upAxis is {up!r}; expected Y or Z", path)
    if up == UsdGeom.Tokens.z:      # a Z-up stage: turn it to +Y up (x, y, z) -> (x, z, -y)
        above = np.array([[1, 0, 0, 0], [0, 0, 1, 0], [0, -1, 0, 0], [0, 0, 0, 1]], dtype=np.float64) @ above
    above = np.diag([mpu, mpu, mpu, 1.0]) @ above
    names = [j.rsplit("/", 1)[-1] for j in joints]
    if len(set(names)) != len(names):
        names = joints   # leaf names repeat: keep the full joint paths as names
    _check_usd_meshes(stage, skel, joints, path)
    extra = {"skeleton_path": str(skel.GetPath())}
    if bind is not None:
        extra["bind_world"] = np.array(bind, dtype=np.float64).transpose(0, 2, 1)
    return Rig(tuple(names), np.array(parents), t, q, s, above, "usd", path, stage, joints, extra)


def _check_usd_meshes(stage, skel, joints: list[str], path: Path) -> None:
    """The meshes skinned in the stage: points finite, faces inside the points, joint influences as
    UsdSkel requires them (count, element size, joints in range, finite weights ≥ 0), finite and
    invertible geomBindTransform."""
    from pxr import Sdf, Usd, UsdGeom, UsdSkel

    known = set(joints)
    for prim in stage.Traverse(Usd.TraverseInstanceProxies()):
        if not prim.IsA(UsdGeom.Mesh):
            continue
        binding = UsdSkel.BindingAPI(prim)
        ji_pv, jw_pv = binding.GetJointIndicesPrimvar(), binding.GetJointWeightsPrimvar()
        skinned = ji_pv and ji_pv.HasAuthoredValue()
        if not skinned:
            continue
        where = f"mesh {prim.GetPath()}"
        mesh = UsdGeom.Mesh(prim)
        points = _usd_array(mesh.GetPointsAttr(), Sdf.ValueTypeNames.Point3fArray, where + ".points", path)
        if points is None:
            continue
        p = np.array(points, dtype=np.float64).reshape(-1, 3)
        if not np.isfinite(p).all() or np.abs(p).max(initial=0) > MAX_ABS_VALUE:
            raise MotionFormatError(f"{where}: points are not finite or beyond ±{MAX_ABS_VALUE:g}", path)
        counts = _usd_array(mesh.GetFaceVertexCountsAttr(), Sdf.ValueTypeNames.IntArray, where + ".faceVertexCounts", path)
        indices = _usd_array(mesh.GetFaceVertexIndicesAttr(), Sdf.ValueTypeNames.IntArray, where + ".faceVertexIndices", path)
        c = np.array(counts if counts is not None else [], dtype=np.int64)
        f = np.array(indices if indices is not None else [], dtype=np.int64)
        if c.size and (c.min() < 0 or c.sum() != f.size):
            raise MotionFormatError(f"{where}: faceVertexCounts (sum {int(c.sum())}) do not match its {f.size} "
                                    "faceVertexIndices", path)
        if f.size and (f.min() < 0 or f.max() >= len(p)):
            raise MotionFormatError(f"{where}: faceVertexIndices name points outside its {len(p)} points", path)
        normals = _usd_array(mesh.GetNormalsAttr(), Sdf.ValueTypeNames.Normal3fArray, where + ".normals", path)
        if normals is not None and not np.isfinite(np.array(normals, dtype=np.float64)).all():
            raise MotionFormatError(f"{where}: normals are not finite", path)
        order = _usd_array(binding.GetJointsAttr(), Sdf.ValueTypeNames.TokenArray, where + ".skel:joints", path)
        if order is not None:
            order = [str(j) for j in order]
            unknown = [j for j in order if j not in known]
            if unknown or len(set(order)) != len(order):
                raise MotionFormatError(f"{where}: skel:joints must be unique joints of the skeleton, found "
                                        f"{(unknown or order)[0][:80]!r}", path)
        slots = len(order) if order is not None else len(joints)
        ji = _usd_array(ji_pv.GetAttr(), Sdf.ValueTypeNames.IntArray, where + ".jointIndices", path)
        jw = _usd_array(jw_pv.GetAttr(), Sdf.ValueTypeNames.FloatArray, where + ".jointWeights", path) if jw_pv else None
        ji, jw = np.array(ji or [], dtype=np.int64), np.array(jw or [], dtype=np.float64)
        k = ji_pv.GetElementSize()
        expected = k * (1 if ji_pv.GetInterpolation() == UsdGeom.Tokens.constant else len(p))
        if k < 1 or ji.size != expected or jw.size != expected:
            raise MotionFormatError(f"{where}: joint influences need {k} per point ({expected} indices and weights), found "
                                    f"{ji.size} and {jw.size}", path)
        if ji.size and (ji.min() < 0 or ji.max() >= slots):
            raise MotionFormatError(f"{where}: jointIndices name joint {int(ji.max() if ji.max() >= slots else ji.min())}, "
                                    f"but it is bound to {slots} joints", path)
        if not np.isfinite(jw).all() or jw.min(initial=0) < 0:
            raise MotionFormatError(f"{where}: jointWeights are negative or not finite", path)
        gb = binding.GetGeomBindTransformAttr()
        if gb and gb.HasAuthoredValue():
            problem = _matrix_problem(np.array(_usd_array(gb, Sdf.ValueTypeNames.Matrix4d, where + ".geomBindTransform", path),
                                               dtype=np.float64).T[None])
            if problem:
                raise MotionFormatError(f"{where}: geomBindTransform {problem[1]}", path)


# ---- BVH ------------------------------------------------------------------------------------------

_BVH_JOINT = re.compile(rb"(?:^|\s)(?:ROOT|JOINT)\s", re.IGNORECASE)


def _load_bvh(path: Path) -> Rig:
    from motiongen.mocap.bvh import read_bvh

    data = _read(path, path)
    end = re.search(rb"^\s*MOTION\s*$", data, re.MULTILINE)
    head = data[:end.start()] if end else data
    count = len(_BVH_JOINT.findall(head))
    if count > MAX_JOINTS:
        raise MotionFormatError(f"the hierarchy has {count:,} joints; a rig may have at most {MAX_JOINTS:,}", path)
    motion = read_bvh(path, data=data)
    sk = motion.skeleton
    J = sk.num_joints
    _check_tree(list(sk.parents), path, lambda i: f"joint {sk.names[i]!r}")
    t = np.array(sk.offsets, dtype=np.float64)
    t[0] = 0.0   # the root's rest position: the animation gives it
    return Rig(sk.names, np.array(sk.parents), t, np.tile([0.0, 0.0, 0.0, 1.0], (J, 1)), np.ones((J, 3)), np.eye(4),
               "bvh", path, motion, list(range(J)))
