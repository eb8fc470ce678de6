"""UsdSkel writer: ``.usda`` (text), ``.usdc``/``.usd`` (binary crate) and ``.usdz`` (package).

The stage (``Usd.Stage.CreateInMemory``) is gathered with one function per spec object:

``/<Name>``                      ``SkelRoot`` (defaultPrim), ``SkelBindingAPI``, customData["motiongen"]
``/<Name>/Skeleton``             ``Skeleton``: ``joints`` (path tokens in topological order, e.g.
                                 ``"Hips/LeftUpLeg/LeftLeg"``), ``jointNames`` (the original names),
                                 ``bindTransforms`` (world rest), ``restTransforms`` (local rest);
                                 ``SkelBindingAPI`` with ``skel:animationSource`` -> the animation
``/<Name>/Skeleton/Animation``   ``SkelAnimation``: ``translations``, ``rotations``, ``scales``, all
                                 time samples, frame ``i`` at time code ``i``
``/<Name>/Body``                 ``Mesh`` (optional): ``SkelBindingAPI`` with ``skel:skeleton``,
                                 ``primvars:skel:jointIndices``/``jointWeights`` (vertex, elementSize
                                 4), ``primvars:skel:geomBindTransform`` = identity (the mesh is
                                 authored in the rest pose, world frame)

Stage metadata: ``upAxis = "Y"``, ``metersPerUnit = 1``, ``timeCodesPerSecond = framesPerSecond =
fps``, ``startTimeCode = 0``, ``endTimeCode = T - 1``, ``customLayerData["motiongen"]`` = the asset
metadata (generator, seed, checkpoint hash, motiongen version, source units, ...).

Conventions at the boundary (docs/architecture.md §2): our quaternions are xyzw; ``Gf.Quatf`` is real-first in its
constructor but stores ``(imaginary, real)`` in memory, so the xyzw numpy buffer is handed over as is
(:func:`quatf_array` checks this once and falls back to element-wise construction otherwise). Our
matrices are column-vector; ``Gf.Matrix4d`` is row-vector, so we hand over the 16 numbers of Mᵀ.
"""

from __future__ import annotations

import tempfile
from pathlib import Path
from typing import Any

import numpy as np

from motiongen.core.motion import Motion
from motiongen.core.skeleton import Skeleton
# a required dependency; the module is imported only when a USD format is used (motiongen.exporters stays light)
from pxr import Gf, Sdf, Tf, Usd, UsdGeom, UsdSkel, UsdUtils, Vt

from motiongen.errors import ExportError
from motiongen.exporters import _io

USD_EXTENSIONS = (".usda", ".usdc", ".usd", ".usdz")


# --------------------------------------------------------------------------------------------------
# entry point


def gather(motion: Motion, *, mesh: Any = "default", metadata: dict | None = None) -> "Usd.Stage":
    """The UsdSkel stage of ``motion`` in memory (what :func:`motiongen.exporters.export` hands the
    ``on_document`` hook, then to :func:`write`)."""
    return gather_stage(motion, mesh=mesh, metadata=metadata)


# --------------------------------------------------------------------------------------------------
# gather


def gather_stage(motion: Motion, *, mesh: Any = "default", metadata: dict | None = None) -> "Usd.Stage":
    """The complete in-memory stage of ``motion`` (nothing is written to disk)."""
    from motiongen.exporters.mesh import BodyMesh, body_mesh

    meta = _io.asset_metadata(motion, metadata)
    stage = Usd.Stage.CreateInMemory()
    gather_stage_metadata(stage, motion, meta)
    root = gather_skel_root(stage, motion, meta)
    joints = joint_tokens(motion.skeleton)
    skel = gather_skeleton(stage, root.GetPath().AppendChild("Skeleton"), motion.skeleton, joints)
    anim = gather_animation(stage, skel.GetPath().AppendChild("Animation"), motion, joints)
    gather_animation_binding(skel, anim)
    if mesh is not None:
        body = body_mesh(motion.skeleton) if isinstance(mesh, str) else mesh
        if not isinstance(body, BodyMesh):
            raise ExportError(f"mesh must be 'default', None or a BodyMesh, got {type(mesh).__name__}")
        body.check_skeleton(motion.skeleton)
        gather_mesh(stage, root.GetPath().AppendChild("Body"), body, skel)
    return stage


def gather_stage_metadata(stage: "Usd.Stage", motion: Motion, meta: dict) -> None:
    """upAxis Y, metersPerUnit 1, time codes = frames at ``fps``, start 0, end ``T - 1``, layer data."""
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.y)
    UsdGeom.SetStageMetersPerUnit(stage, 1.0)
    stage.SetTimeCodesPerSecond(motion.fps)
    stage.SetFramesPerSecond(motion.fps)
    stage.SetStartTimeCode(0)
    stage.SetEndTimeCode(motion.num_frames - 1)
    layer = stage.GetRootLayer()
    layer.documentation = f"{motion.name}: {motion.num_frames} frames at {motion.fps:g} fps, written by motiongen"
    layer.customLayerData = {"motiongen": _vt_dict(meta)}


def gather_skel_root(stage: "Usd.Stage", motion: Motion, meta: dict) -> "UsdSkel.Root":
    """The SkelRoot (the stage's defaultPrim), named after the motion, with the metadata."""
    name = motion.name.strip() or "Character"
    name = Tf.MakeValidIdentifier("_" + name if name[:1].isdigit() else name)
    root = UsdSkel.Root.Define(stage, Sdf.Path.absoluteRootPath.AppendChild(name))
    prim = root.GetPrim()
    UsdSkel.BindingAPI.Apply(prim)
    prim.SetCustomDataByKey("motiongen", _vt_dict(meta))
    prim.SetAssetInfoByKey("name", name)
    stage.SetDefaultPrim(prim)
    return root


def joint_tokens(skeleton: Skeleton) -> list[str]:
    """UsdSkel joint paths, e.g. ``"Hips/LeftUpLeg/LeftLeg"``, in the skeleton's (topological) order.

    Each name becomes a valid identifier (``Tf.MakeValidIdentifier``, with a ``_`` put before a
    leading digit so that it is kept; the originals go to ``jointNames``), made unique among its
    siblings with a ``_<n>`` suffix.
    """
    tokens: list[str] = []
    used: set[str] = set()
    for j, name in enumerate(skeleton.names):
        ident = Tf.MakeValidIdentifier("_" + name if name[:1].isdigit() else name)
        p = int(skeleton.parents[j])
        prefix = "" if p < 0 else tokens[p] + "/"
        candidate, n = prefix + ident, 1
        while candidate in used:
            candidate, n = f"{prefix}{ident}_{n}", n + 1
        used.add(candidate)
        tokens.append(candidate)
    return tokens


def gather_skeleton(stage: "Usd.Stage", path: "Sdf.Path", skeleton: Skeleton, joints: list[str]) -> "UsdSkel.Skeleton":
    """Skeleton prim: joints, jointNames, bindTransforms (world rest) and restTransforms (local rest)."""
    skel = UsdSkel.Skeleton.Define(stage, path)
    skel.CreateJointsAttr(Vt.TokenArray(joints))
    skel.CreateJointNamesAttr(Vt.TokenArray(list(skeleton.names)))
    skel.CreateBindTransformsAttr(matrix4d_array(_translation_matrices(skeleton.rest_positions())))
    skel.CreateRestTransformsAttr(matrix4d_array(_translation_matrices(skeleton.offsets)))
    return skel


def gather_animation(stage: "Usd.Stage", path: "Sdf.Path", motion: Motion, joints: list[str]) -> "UsdSkel.Animation":
    """SkelAnimation with translations (m), rotations (Gf.Quatf) and scales (1) at time codes 0..T-1.

    Translations are the joints' local translations (root: its world position; other joints: rest
    offsets or ``motion.joint_translations``); rotations are ``motion.rotations`` (local, xyzw).
    Samples are written through the Sdf layer inside one ``Sdf.ChangeBlock``.
    """
    anim = UsdSkel.Animation.Define(stage, path)
    anim.CreateJointsAttr(Vt.TokenArray(joints))
    attrs = (anim.CreateTranslationsAttr(), anim.CreateRotationsAttr(), anim.CreateScalesAttr())
    translations = np.ascontiguousarray(motion.local_translations(), dtype=np.float32)
    rotations = np.ascontiguousarray(motion.rotations, dtype=np.float32)
    scales = Vt.Vec3hArray.FromNumpy(np.ones((motion.skeleton.num_joints, 3), np.float16))
    layer = stage.GetEditTarget().GetLayer()
    paths = [a.GetPath() for a in attrs]
    with Sdf.ChangeBlock():
        for i in range(motion.num_frames):
            t = float(i)
            layer.SetTimeSample(paths[0], t, Vt.Vec3fArray.FromNumpy(translations[i]))
            layer.SetTimeSample(paths[1], t, quatf_array(rotations[i]))
            layer.SetTimeSample(paths[2], t, scales)
    return anim


def gather_animation_binding(skel: "UsdSkel.Skeleton", anim: "UsdSkel.Animation") -> None:
    """``SkelBindingAPI`` on the Skeleton with ``skel:animationSource`` -> the SkelAnimation."""
    binding = UsdSkel.BindingAPI.Apply(skel.GetPrim())
    binding.CreateAnimationSourceRel().SetTargets([anim.GetPath()])


def gather_mesh(stage: "Usd.Stage", path: "Sdf.Path", body, skel: "UsdSkel.Skeleton") -> "UsdGeom.Mesh":
    """The skinned body Mesh (rest pose, world): points, normals, extent and the skinning primvars."""
    mesh = UsdGeom.Mesh.Define(stage, path)
    mesh.CreatePointsAttr(Vt.Vec3fArray.FromNumpy(np.ascontiguousarray(body.vertices, np.float32)))
    mesh.CreateFaceVertexCountsAttr(Vt.IntArray.FromNumpy(np.full(len(body.faces), 3, np.int32)))
    mesh.CreateFaceVertexIndicesAttr(Vt.IntArray.FromNumpy(np.ascontiguousarray(body.faces.reshape(-1), np.int32)))
    mesh.CreateNormalsAttr(Vt.Vec3fArray.FromNumpy(np.ascontiguousarray(body.normals, np.float32)))
    mesh.SetNormalsInterpolation(UsdGeom.Tokens.vertex)
    mesh.CreateSubdivisionSchemeAttr(UsdGeom.Tokens.none)
    mesh.CreateOrientationAttr(UsdGeom.Tokens.rightHanded)
    mesh.CreateExtentAttr(Vt.Vec3fArray.FromNumpy(np.ascontiguousarray(body.extent(), np.float32)))
    mesh.CreateDisplayColorPrimvar(UsdGeom.Tokens.constant).Set(Vt.Vec3fArray([Gf.Vec3f(0.72, 0.72, 0.76)]))
    gather_skinning(mesh, body, skel)
    return mesh


def gather_skinning(mesh: "UsdGeom.Mesh", body, skel: "UsdSkel.Skeleton") -> None:
    """``SkelBindingAPI`` on the mesh: skel:skeleton, joint indices/weights (elementSize 4), geomBind."""
    binding = UsdSkel.BindingAPI.Apply(mesh.GetPrim())
    binding.CreateSkeletonRel().SetTargets([skel.GetPath()])
    binding.CreateJointIndicesPrimvar(False, 4).Set(
        Vt.IntArray.FromNumpy(np.ascontiguousarray(body.joint_indices.reshape(-1), np.int32)))
    binding.CreateJointWeightsPrimvar(False, 4).Set(
        Vt.FloatArray.FromNumpy(np.ascontiguousarray(body.joint_weights.reshape(-1), np.float32)))
    binding.CreateGeomBindTransformAttr(Gf.Matrix4d(1.0))


# --------------------------------------------------------------------------------------------------
# write


def write(stage: "Usd.Stage", tmp: Path, path: Path) -> None:
    """Write ``stage``'s root layer into the temp file ``tmp`` for ``path`` (its extension picks usda /
    usdc / usd (crate) / usdz: a crate file packaged)."""
    if path.suffix.lower() == ".usdz":
        _write_usdz(stage, path, tmp)
    else:
        _export_layer(stage, tmp)


def _export_layer(stage: "Usd.Stage", tmp: Path) -> None:
    try:
        ok = stage.GetRootLayer().Export(str(tmp))
    except Tf.ErrorException as e:
        raise ExportError(f"USD could not write {tmp}: {e}") from None
    if not ok:
        raise ExportError(f"USD could not write {tmp}")


def _write_usdz(stage: "Usd.Stage", path: Path, tmp: Path) -> None:
    with tempfile.TemporaryDirectory(prefix="motiongen-usdz-") as d:
        inner = Path(d) / (Tf.MakeValidIdentifier(path.stem) + ".usdc")
        _export_layer(stage, inner)
        tmp.unlink()  # CreateNewUsdzPackage creates the archive itself
        try:
            ok = UsdUtils.CreateNewUsdzPackage(Sdf.AssetPath(str(inner)), str(tmp))
        except Tf.ErrorException as e:
            raise ExportError(f"could not package {path}: {e}") from None
        if not ok:
            raise ExportError(f"could not package {path}")
    _fix_zip_times(tmp)


#: the DOS date and time every usdz member gets (1980-01-01 00:00, the earliest zip date)
_ZIP_DATE, _ZIP_TIME = (0 << 9) | (1 << 5) | 1, 0


def _fix_zip_times(path: Path) -> None:
    """Overwrite the modification times in a usdz archive with a fixed date, in place.

    USD's packager stamps each member with the time it was written, so the same clip packaged a
    minute later had other bytes; the same job must give byte-identical files however and whenever it
    runs. Patched in place (local and central headers, 4 bytes each) so the members keep the 64-byte
    data alignment that usdz requires."""
    import struct
    import zipfile

    with zipfile.ZipFile(path) as z:
        locals_ = [info.header_offset for info in z.infolist()]
        with open(path, "rb") as f:
            data = bytearray(f.read())
    stamp = struct.pack("<HH", _ZIP_TIME, _ZIP_DATE)
    for off in locals_:
        if data[off:off + 4] != b"PK\x03\x04":
            raise ExportError(f"{path}: unexpected usdz layout (no local header at {off})")
        data[off + 10:off + 14] = stamp
    end = data.rfind(b"PK\x05\x06")
    count, _, start = struct.unpack("<HII", data[end + 10:end + 20])
    off = start
    for _ in range(count):
        if data[off:off + 4] != b"PK\x01\x02":
            raise ExportError(f"{path}: unexpected usdz layout (no central header at {off})")
        data[off + 12:off + 16] = stamp
        n, m, k = struct.unpack("<HHH", data[off + 28:off + 34])
        off += 46 + n + m + k
    with open(path, "wb") as f:
        f.write(data)


# --------------------------------------------------------------------------------------------------
# conversions at the boundary

_QUAT_LAYOUT_OK: bool | None = None


def quatf_array(q_xyzw: np.ndarray) -> "Vt.QuatfArray":
    """(N, 4) xyzw quaternions -> ``Vt.QuatfArray`` (``Gf.Quatf(w, x, y, z)`` each).

    ``Gf.Quatf`` keeps ``(imaginary xyz, real w)`` in memory, so the xyzw buffer is passed to
    ``FromNumpy`` unchanged; the layout is verified once, with an element-wise fallback.
    """
    global _QUAT_LAYOUT_OK
    q = np.ascontiguousarray(q_xyzw, dtype=np.float32)
    if _QUAT_LAYOUT_OK is None:
        probe = Vt.QuatfArray.FromNumpy(np.array([[0.1, 0.2, 0.3, 0.9]], np.float32))[0]
        _QUAT_LAYOUT_OK = abs(probe.GetReal() - 0.9) < 1e-6 and abs(probe.GetImaginary()[0] - 0.1) < 1e-6
    if _QUAT_LAYOUT_OK:
        return Vt.QuatfArray.FromNumpy(q)
    return Vt.QuatfArray([Gf.Quatf(float(w), float(x), float(y), float(z)) for x, y, z, w in q])


def matrix4d_array(m: np.ndarray) -> "Vt.Matrix4dArray":
    """(N, 4, 4) column-vector matrices -> ``Vt.Matrix4dArray`` (row-vector: the transposes)."""
    return Vt.Matrix4dArray.FromNumpy(np.ascontiguousarray(np.transpose(m, (0, 2, 1)), dtype=np.float64))


def _translation_matrices(t: np.ndarray) -> np.ndarray:
    m = np.tile(np.eye(4), (len(t), 1, 1))
    m[:, :3, 3] = t
    return m


def _vt_dict(meta: dict) -> dict:
    """customData-safe copy (VtDictionary takes str/int/float/bool and nested dicts)."""
    out = {}
    for k, v in meta.items():
        if isinstance(v, dict):
            out[k] = _vt_dict(v)
        elif isinstance(v, bool) or isinstance(v, (float, str)):
            out[k] = v
        elif isinstance(v, int):
            out[k] = v if -(2**63) <= v < 2**63 else str(v)
        else:
            out[k] = str(v)
    return out


# --------------------------------------------------------------------------------------------------
# a USD rig's own stage, animated (motiongen.exporters.rig)


def gather_rig(anim, *, metadata: dict) -> "Usd.Stage":
    """The rig's stage flattened into one layer, with a ``SkelAnimation`` (translations, rotations, scales
    of every joint, in the rig's units) bound to its Skeleton; meshes, skin weights (primvars) and
    materials stay as they are; time codes 0..T-1. ``metadata`` goes into the default prim's
    ``customData["motiongen"]``."""
    from motiongen.core import rotations as R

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
    root_prim.SetCustomDataByKey("motiongen", _vt_dict(metadata))
    return stage
