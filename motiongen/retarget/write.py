"""Writing a :class:`~motiongen.retarget.solve.RigAnimation`: the rig's own file, animated.

* glTF rig -> ``.glb``/``.gltf``: the rig's document as it is — every node, mesh, skin (inverse bind
  matrices), material and texture — with its animations replaced by one: a rotation channel per joint
  and a translation channel for the moving joints (the root, and the hips under a separate root), in
  the rig's own units and frames. Textures in external files are embedded, so the asset stands alone.
* USD rig -> ``.usd``/``.usda``/``.usdc``/``.usdz``: the rig's stage flattened into one layer, with a
  ``SkelAnimation`` (translations, rotations, scales of every joint, in the rig's units) bound to its
  Skeleton; meshes, skin weights (primvars) and materials stay as they are; time codes 0..T-1.
* anything else (a BVH rig, or another format than the rig's): the rig's skeleton through motiongen's
  own writers — its joint names, hierarchy and rest positions (in meters; BVH in the rig's own units
  when the rig is a BVH), with joint frames aligned with the world at rest as those formats expect,
  and no mesh (a BVH has none; a glTF/USD rig's mesh needs its own format).

Every writer goes through :func:`motiongen.fileio.atomic_output` (temp file, then rename).
"""

from __future__ import annotations

import copy
from pathlib import Path

import numpy as np

from motiongen.core import rotations as R
from motiongen.core.motion import Motion
from motiongen.core.skeleton import Skeleton
from motiongen.errors import ExportError
from motiongen.retarget.rig import decompose
from motiongen.retarget.solve import RigAnimation


def rig_motion(anim: RigAnimation) -> Motion:
    """The animation as a Motion on the rig's joints with world-aligned rest frames (meters): offsets are
    the rest positions' differences, rotations the turn of each joint from its rest."""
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
    skeleton = Skeleton(rig.names, rig.parents, offsets)
    return Motion(skeleton, anim.fps, R.make_continuous(R.normalize(local), axis=0), P[:, root], anim.name, _rig_meta(anim), tr)


def _rig_meta(anim: RigAnimation) -> dict:
    """The Motion meta of :func:`rig_motion` (a loop's ``loop`` record added), without its FK."""
    meta = dict(anim.meta or {})
    if meta.get("loop_travel_m") is not None:   # a loop: motiongen's writers add the glTF closing key from this
        x, y, z = meta["loop_travel_m"]
        meta["loop"] = {"cyclic": True, "frames": anim.num_frames, "root_travel_m": {"x": x, "y": y, "z": z}}
    return meta


class _MetaOnly:
    """What :func:`motiongen.exporters._io.asset_metadata` reads of a Motion, for a RigAnimation."""

    def __init__(self, anim: RigAnimation):
        self.name, self.fps, self.num_frames, self.meta = anim.name, anim.fps, anim.num_frames, _rig_meta(anim)


def write_rig_animation(anim: RigAnimation, path: str | Path, *, metadata: dict | None = None, overwrite: bool = True,
                        on_document=None) -> Path:
    """Write ``anim`` to ``path`` (format from the extension; see the module doc). ``on_document``: a
    callable given the native document before it is written (``pygltflib.GLTF2``, ``Usd.Stage`` or the BVH
    document) that returns it, a replacement of the same type, or None (the jobs' ``on_document`` hooks)."""
    from motiongen.exporters._io import asset_metadata, check_destination

    path = check_destination(path, overwrite)
    ext = path.suffix.lower()
    rig = anim.rig
    meta = asset_metadata(_MetaOnly(anim), {**(metadata or {}), "rig": str(rig.path.name),
                                            "rig_mapping": (anim.meta or {}).get("mapping", {})})
    if rig.format == "gltf" and ext in (".glb", ".gltf"):
        return _write_gltf(anim, path, meta, on_document)
    if rig.format == "usd" and ext in (".usd", ".usda", ".usdc", ".usdz"):
        return _write_usd(anim, path, meta, on_document)
    from motiongen.exporters import export

    motion = rig_motion(anim)

    options = {}
    if ext == ".bvh" and rig.format == "bvh":
        options["scale"] = float(rig.doc.meta.get("scale_m_per_unit", 1.0))
    export(motion, path, mesh=None, overwrite=True, metadata={k: v for k, v in meta.items() if k not in motion.meta},
           on_document=on_document, **options)
    return path


# ---- glTF ----------------------------------------------------------------------------------------

def _embedded_doc(rig):
    """A copy of the rig's glTF document with its images and buffers embedded (one binary blob)."""
    import pygltflib

    gltf = copy.deepcopy(rig.doc)
    gltf._path = rig.doc._path if hasattr(rig.doc, "_path") else rig.path.parent
    try:
        gltf.convert_images(pygltflib.ImageFormat.DATAURI)
        gltf.convert_buffers(pygltflib.BufferFormat.BINARYBLOB)
    except Exception as e:
        raise ExportError(f"{rig.path}: cannot embed the rig's buffers and images ({type(e).__name__}: {e})") from None
    return gltf


def _animation_keys(anim: RigAnimation):
    """(times (K,), rotations (K, J, 4), translations (K, J, 3)) of the keys, a loop's closing key included:
    at T/fps, the first pose, the root moved by the travel per cycle (see motiongen.ik.loop and the
    README's loop convention), so players looping over the keys' range never pop."""
    rig = anim.rig
    q = R.make_continuous(R.normalize(anim.rotations), axis=0)
    translations = anim.translations
    loop = (anim.meta or {}).get("loop_travel_local")
    if loop is not None:
        root = int(np.nonzero(rig.parents < 0)[0][0])
        closing = translations[:1].copy()
        closing[0, root] += np.asarray(loop)
        translations = np.concatenate([translations, closing])
        first = q[:1] * np.where(np.sum(q[:1] * q[-1:], axis=-1, keepdims=True) < 0, -1.0, 1.0)
        q = np.concatenate([q, first])
    times = (np.arange(len(q)) / anim.fps).astype(np.float32)
    return times, q, translations


def _write_gltf(anim: RigAnimation, path: Path, meta: dict, on_document=None) -> Path:
    import pygltflib

    from motiongen.exporters.gltf import FLOAT, BufferBuilder, gather_accessor, gltf_bytes
    from motiongen.fileio import atomic_output

    rig = anim.rig
    if on_document is None and path.suffix.lower() == ".glb":
        data = _fast_glb_bytes(anim, meta)   # the same bytes, without rebuilding the rig's document per clip
        with atomic_output(path) as tmp:
            Path(tmp).write_bytes(data)
        return path
    gltf = _embedded_doc(rig)
    blob = gltf.binary_blob() or b""
    if not gltf.buffers:
        gltf.buffers = [pygltflib.Buffer(byteLength=0)]
    builder = BufferBuilder(gltf)
    builder.chunks, builder.size = [blob], len(blob)
    gltf.animations = []
    samplers, channels = [], []

    def channel(node: int, prop: str, values: np.ndarray) -> None:
        out = gather_accessor(builder, values.astype(np.float32), FLOAT)
        samplers.append(pygltflib.AnimationSampler(input=inp, output=out, interpolation="LINEAR"))
        channels.append(pygltflib.AnimationChannel(sampler=len(samplers) - 1,
                                                   target=pygltflib.AnimationChannelTarget(node=node, path=prop)))

    times, q, translations = _animation_keys(anim)
    inp = gather_accessor(builder, times, FLOAT, minmax=True)
    for j, node in enumerate(rig.joint_nodes):
        if j in anim.moving:
            channel(node, "translation", translations[:, j])
        channel(node, "rotation", q[:, j])
    gltf.animations.append(pygltflib.Animation(name=anim.name, samplers=samplers, channels=channels))
    gltf.set_binary_blob(builder.blob())
    gltf.buffers[0].byteLength = len(builder.blob())
    gltf.buffers[0].uri = None
    extras = dict(gltf.asset.extras or {}) if isinstance(gltf.asset.extras, dict) else {}
    extras["motiongen"] = meta
    gltf.asset.extras = extras
    from motiongen.exporters import apply_hook

    gltf = apply_hook(gltf, on_document)
    with atomic_output(path) as tmp:
        Path(tmp).write_bytes(gltf_bytes(gltf, binary=path.suffix.lower() == ".glb"))
    return path


def _glb_base(rig):
    """What every clip's glb of a glTF rig shares, worked out once per rig (cached in ``rig.extra``): the
    document as pygltflib writes it (a dict in its key order, delete_empty_keys applied), the rig's
    bufferViews packed as ``GLTF2.buffers_to_binary_blob`` packs them (their bytes and their dicts: the
    rig's views always come first, so their offsets never change), its accessors and its asset block."""
    cache = rig.extra.get("_glb_base")
    if cache is not None:
        return cache
    import pygltflib
    from pygltflib import delete_empty_keys, gltf_asdict

    gltf = _embedded_doc(rig)
    blob = gltf.binary_blob() or b""
    alignment = gltf.required_alignment()
    packed, view_dicts, offset = [], [], 0
    for v in gltf.bufferViews:
        start = v.byteOffset or 0
        data = blob[start:start + v.byteLength]
        view = copy.copy(v)
        view.byteOffset, view.buffer = offset, 0
        view_dicts.append(delete_empty_keys(gltf_asdict(view)))
        pad = -len(data) % alignment
        packed.append(data + b"\0" * pad)
        offset += len(data) + pad
    accessors = [delete_empty_keys(gltf_asdict(a)) for a in gltf.accessors]
    asset = copy.deepcopy(gltf.asset)
    # the keys every clip fills in, present so the dict keeps pygltflib's key order
    gltf.animations = [pygltflib.Animation()]
    gltf.buffers = [pygltflib.Buffer(byteLength=1)]
    gltf.accessors = gltf.accessors or [pygltflib.Accessor()]
    gltf.bufferViews = gltf.bufferViews or [pygltflib.BufferView()]
    doc = delete_empty_keys(gltf_asdict(gltf))
    cache = rig.extra["_glb_base"] = (doc, b"".join(packed), view_dicts, accessors, asset, alignment)
    return cache


def _fast_glb_bytes(anim: RigAnimation, meta: dict) -> bytes:
    """The .glb that the pygltflib path of :func:`_write_gltf` writes (byte for byte; a test compares
    them), assembled from :func:`_glb_base` and this clip's animation alone. The pygltflib path copies,
    rebuilds and re-serialises the rig's whole document (mesh, skin, materials) for every clip; here
    only the animation's accessors, bufferViews and channels are new (as dicts in pygltflib's key order
    and with its empty keys left out), packed after the rig's views as ``GLTF2.save_to_bytes`` packs them."""
    import json
    import struct

    from pygltflib import JsonEncoder, delete_empty_keys, gltf_asdict, json_serial

    from motiongen.exporters.gltf import _TYPES, FLOAT

    rig = anim.rig
    doc, base_blob, base_views, base_accessors, base_asset, alignment = _glb_base(rig)
    chunks = [base_blob]
    offset = len(base_blob)
    views = list(base_views)
    accessors = list(base_accessors)
    samplers, channels = [], []

    def accessor(values: np.ndarray, minmax: bool = False) -> int:
        nonlocal offset
        flat = np.ascontiguousarray(values, dtype=np.float32)
        n = flat.shape[0]
        flat = flat.reshape(n, -1)
        data = flat.tobytes()
        views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(data)})
        pad = -len(data) % alignment
        chunks.append(data + b"\0" * pad)
        offset += len(data) + pad
        acc = {"bufferView": len(views) - 1, "byteOffset": 0, "componentType": FLOAT, "normalized": False, "count": n,
               "type": _TYPES[flat.shape[1]]}
        if minmax:
            acc["max"] = [float(x) for x in flat.max(axis=0)]
            acc["min"] = [float(x) for x in flat.min(axis=0)]
        accessors.append(acc)
        return len(accessors) - 1

    times, q, translations = _animation_keys(anim)
    inp = accessor(times, minmax=True)
    for j, node in enumerate(rig.joint_nodes):
        for prop, values in (("translation", translations[:, j]), ("rotation", q[:, j])):
            if prop == "translation" and j not in anim.moving:
                continue
            out = accessor(values)
            samplers.append({"input": inp, "interpolation": "LINEAR", "output": out})
            channels.append({"sampler": len(samplers) - 1, "target": {"node": node, "path": prop}})
    buffer_blob = b"".join(chunks)
    asset = copy.copy(base_asset)
    extras = dict(asset.extras or {}) if isinstance(asset.extras, dict) else {}
    extras["motiongen"] = meta
    asset.extras = extras
    animation = {"name": anim.name} if anim.name else {}
    if channels:
        animation["channels"] = channels
        animation["samplers"] = samplers
    data = dict(doc)
    data["asset"] = delete_empty_keys(gltf_asdict(asset))
    data["accessors"] = accessors
    data["bufferViews"] = views
    data["animations"] = [animation]
    data["buffers"] = [{"byteLength": len(buffer_blob)}]
    json_blob = json.dumps(data, cls=JsonEncoder, skipkeys=True, ensure_ascii=True, check_circular=True, allow_nan=False,
                           indent=None, separators=(",", ":"), default=json_serial).encode("utf-8")
    header_len = 12
    json_blob += b" " * (-(header_len + len(json_blob)) % alignment)
    length = header_len + 8 * 2 + len(json_blob) + len(buffer_blob)
    return b"".join([b"glTF", struct.pack("<I", 2), struct.pack("<I", length),
                     struct.pack("<I", len(json_blob)), b"JSON", json_blob,
                     struct.pack("<I", len(buffer_blob)), b"BIN\0", buffer_blob])


# ---- USD -----------------------------------------------------------------------------------------

def _write_usd(anim: RigAnimation, path: Path, meta: dict, on_document=None) -> Path:
    from pxr import Gf, Usd, UsdSkel, Vt

    from motiongen.exporters.usd import _vt_dict, quatf_array
    from motiongen.exporters.usd import write as usd_write
    from motiongen.fileio import atomic_output

    rig = anim.rig
    stage = Usd.Stage.CreateInMemory()
    stage.GetRootLayer().TransferContent(rig.doc.Flatten())   # the rig's composed stage as one editable layer
    skel = UsdSkel.Skeleton(stage.GetPrimAtPath(rig.extra["skeleton_path"]))
    root = skel.GetPrim().GetParent()
    anim_path = root.GetPath().AppendChild("MotiongenAnimation")
    sa = UsdSkel.Animation.Define(stage, anim_path)
    sa.CreateJointsAttr().Set(Vt.TokenArray(list(rig.joint_nodes)))
    T = anim.num_frames
    t_attr, r_attr, s_attr = sa.CreateTranslationsAttr(), sa.CreateRotationsAttr(), sa.CreateScalesAttr()
    q = R.make_continuous(R.normalize(anim.rotations), axis=0)
    for f in range(T):
        t_attr.Set(Vt.Vec3fArray([Gf.Vec3f(*map(float, v)) for v in anim.translations[f]]), f)
        r_attr.Set(quatf_array(q[f]), f)
    s_attr.Set(Vt.Vec3hArray([Gf.Vec3h(*map(float, v)) for v in rig.rest_s]))
    UsdSkel.BindingAPI.Apply(skel.GetPrim()).CreateAnimationSourceRel().SetTargets([anim_path])
    stage.SetStartTimeCode(0)
    stage.SetEndTimeCode(T - 1)
    stage.SetTimeCodesPerSecond(anim.fps)
    stage.SetFramesPerSecond(anim.fps)
    root_prim = stage.GetDefaultPrim() or root
    root_prim.SetCustomDataByKey("motiongen", _vt_dict(meta))
    from motiongen.exporters import apply_hook

    stage = apply_hook(stage, on_document)
    with atomic_output(path, suffix=path.suffix) as tmp:
        usd_write(stage, tmp, path)
    return path
