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
  when the rig is a BVH), with joint frames aligned with the world at rest as those formats expect.
  A glTF rig written as USD or a USD rig as glTF carries the rig's own skinned body across
  (:mod:`motiongen.retarget.mesh`: vertices, triangles, normals, up to four joint influences per
  vertex; materials, UVs and textures stay with the rig's own format); a BVH rig has no mesh.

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
    return Motion(skeleton, anim.fps, R.make_continuous(R.normalize(local), axis=0), P[:, root], anim.name, _rig_meta(anim), tr)


def _rig_meta(anim: RigAnimation) -> dict:
    """The Motion meta of :func:`rig_motion` (a loop's ``loop`` record added), without its FK."""
    meta = dict(anim.meta or {})
    if meta.get("loop_travel_m") is not None:   # a loop: motiongen's writers add the glTF closing key from this
        x, y, z = meta["loop_travel_m"]
        meta["loop"] = {"cyclic": True, "frames": anim.num_frames, "root_travel_m": {"x": x, "y": y, "z": z}}
    return meta


def what_is_written(rig, path: str | Path) -> str:
    """A few words on what an asset of ``rig`` at ``path`` carries besides the animated skeleton (for messages)."""
    ext = Path(path).suffix.lower()
    native = (rig.format == "gltf" and ext in (".glb", ".gltf")) or (rig.format == "usd" and ext in (".usd", ".usda", ".usdc", ".usdz"))
    if native:
        return "with the rig's own meshes, skin and materials"
    if ext == ".bvh" or rig.format == "bvh":
        return "skeleton only (BVH has no mesh)" if ext == ".bvh" else "skeleton only (a BVH rig has no mesh)"
    from motiongen.retarget.mesh import rig_body_mesh

    body = rig_body_mesh(rig)
    return "skeleton only (the rig has no skinned mesh)" if body is None else \
        f"with the rig's body ({body.num_vertices} vertices; its materials stay in its own format)"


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

    from motiongen.retarget.mesh import rig_body_mesh

    motion = rig_motion(anim)

    options = {}
    if ext == ".bvh" and rig.format == "bvh":
        options["scale"] = float(rig.doc.meta.get("scale_m_per_unit", 1.0))
    # a glTF rig written as USD, or a USD rig as glTF: the rig's own skinned body crosses over (motiongen.retarget.mesh)
    export(motion, path, mesh=None if ext == ".bvh" else rig_body_mesh(rig), overwrite=True,
           metadata={k: v for k, v in meta.items() if k not in motion.meta}, on_document=on_document, **options)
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
    """(times (K,) float32 seconds, keyed channels ``(node, "translation" | "rotation", values)`` in file
    order) of the rig's joints: per joint, its translation when it moves, then its rotation (xyzw, local,
    the rig's units). A loop gets the closing key (:func:`motiongen.exporters.gltf.with_closing_key`): at
    T/fps, the first pose, the root moved by the travel per cycle in the root's parent frame (see
    motiongen.ik.loop and the README's loop convention), so players looping over the keys' range never pop."""
    from motiongen.exporters.gltf import key_times, with_closing_key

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

    times, keyed = _animation_keys(anim)
    inp = gather_accessor(builder, times, FLOAT, minmax=True)
    for node, prop, values in keyed:
        channel(node, prop, values)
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
    """What every clip's glb of a glTF rig shares, worked out once per rig (cached in ``rig.extra``):
    the document template, the rig's packed bufferViews and accessors
    (:func:`motiongen.exporters.gltf.pack_static`) and its asset block."""
    cache = rig.extra.get("_glb_base")
    if cache is None:
        from motiongen.exporters.gltf import document_template, pack_static

        gltf = _embedded_doc(rig)
        static = pack_static(gltf)
        asset = copy.deepcopy(gltf.asset)
        cache = rig.extra["_glb_base"] = (document_template(gltf), static, asset)
    return cache


def _fast_glb_bytes(anim: RigAnimation, meta: dict) -> bytes:
    """The .glb that the pygltflib path of :func:`_write_gltf` writes (byte for byte; a test compares
    them), assembled from :func:`_glb_base` and this clip's animation alone
    (:func:`motiongen.exporters.gltf.assemble_glb`)."""
    from motiongen.exporters.gltf import assemble_glb

    doc, static, base_asset = _glb_base(anim.rig)
    times, keyed = _animation_keys(anim)
    asset = copy.copy(base_asset)
    extras = dict(asset.extras or {}) if isinstance(asset.extras, dict) else {}
    extras["motiongen"] = meta
    asset.extras = extras
    return assemble_glb(doc, static, asset, anim.name, times, keyed)


# ---- USD -----------------------------------------------------------------------------------------

def _write_usd(anim: RigAnimation, path: Path, meta: dict, on_document=None) -> Path:
    from pxr import Gf, Usd, UsdSkel, Vt

    from motiongen.exporters.usd import _vt_dict, quatf_array
    from motiongen.exporters.usd import write as usd_write
    from motiongen.fileio import atomic_output

    rig = anim.rig
    stage = Usd.Stage.CreateInMemory()
    stage.GetRootLayer().TransferContent(rig.doc.Flatten())   # the rig's composed stage as one editable layer
    # Flatten() documents the layer as "Generated from Composed Stage of root layer <absolute path>": the
    # rig's folder would change the asset's bytes. Keep the rig's own documentation instead.
    stage.GetRootLayer().documentation = rig.doc.GetRootLayer().documentation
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
