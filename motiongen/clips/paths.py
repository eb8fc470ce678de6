"""Reading the root path a request follows (issue 24): a JSON file or a curve in a USD stage.

A path reference is either

* ``PATH.json``: ``{"points": [[x, z], ...], "speed": m/s (optional)}``, metres on the floor (+Y up);
* ``STAGE.usd[a|c|z]:/Prim/Path``: a ``UsdGeom.BasisCurves`` prim (its first curve) or any prim with a
  ``points`` attribute, in the stage's own ``metersPerUnit`` and ``upAxis`` (a Z-up stage's floor is
  its XY plane), the prim's world transform applied; the points' height is dropped. An optional
  ``motiongen:speed`` attribute (m/s) is read as the JSON's ``speed``.

:func:`load_path` returns a :class:`~motiongen.core.path.RootPath`; every problem is one
:class:`PathFileError` line naming the file (and the prim) and the field.
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

from motiongen.core.path import RootPath
from motiongen.errors import ValidationError

#: "stage.usda:/World/Paths/hero": a stage file, then the prim path
_USD_REF = re.compile(r"^(?P<file>.+\.(?:usd|usda|usdc|usdz)):(?P<prim>/.*)$", re.IGNORECASE)


class PathFileError(ValidationError):
    """A path file (or USD prim) that cannot be read as a path: the message names the file and the field."""


def split_reference(ref: str) -> tuple[str, str | None]:
    """(file, prim path or None) of a path reference."""
    m = _USD_REF.match(str(ref))
    return (m.group("file"), m.group("prim")) if m else (str(ref), None)


def resolve_reference(ref: str, base_dir: str | Path) -> str:
    """The reference with its file made absolute (a relative one is relative to ``base_dir``: a job
    file's folder), the prim path kept."""
    file, prim = split_reference(ref)
    absolute = str((Path(base_dir) / file).resolve())
    return absolute if prim is None else f"{absolute}:{prim}"


def load_path(ref) -> RootPath:
    """The :class:`RootPath` of a path reference (see the module doc), or of a path given inline as the JSON
    file's mapping (a job's ``path: {points: [...]}``, the API's dict); :class:`PathFileError` otherwise."""
    if isinstance(ref, RootPath):
        return ref
    if isinstance(ref, dict):
        return path_from_data(ref, "path")
    file, prim = split_reference(str(ref))
    if prim is not None:
        return _load_usd(file, prim)
    if Path(file).suffix.lower() in (".usd", ".usda", ".usdc", ".usdz"):
        raise PathFileError(f"{file}: a USD path needs the curve's prim path after the file, e.g. {file}:/World/Paths/hero")
    return _load_json(file)


def _load_json(file: str) -> RootPath:
    try:
        text = Path(file).read_text(encoding="utf-8")
    except OSError as e:
        raise PathFileError(f"{file}: cannot read the path file: {e.strerror}") from None
    except UnicodeDecodeError:
        raise PathFileError(f"{file}: not a UTF-8 text file") from None
    try:
        data = json.loads(text)
    except json.JSONDecodeError as e:
        raise PathFileError(f"{file}: not valid JSON: {e.msg} (line {e.lineno})") from None
    return path_from_data(data, file)


def path_from_data(data, file: str) -> RootPath:
    """The RootPath of a path file's parsed JSON ``data``; ``file`` names it in messages."""
    if not isinstance(data, dict):
        raise PathFileError(f"{file}: a path file is an object {{\"points\": [[x, z], ...]}}, got {type(data).__name__}")
    unknown = sorted(set(data) - {"points", "speed"})
    if unknown:
        raise PathFileError(f"{file}: {unknown[0]}: unknown field (a path file has 'points' and optional 'speed')")
    if "points" not in data:
        raise PathFileError(f"{file}: points: missing (a list of [x, z] in metres)")
    points = data["points"]
    if not isinstance(points, list):
        raise PathFileError(f"{file}: points: must be a list of [x, z] pairs, got {type(points).__name__}")
    rows = []
    for i, p in enumerate(points):
        if not isinstance(p, list) or len(p) != 2:
            raise PathFileError(f"{file}: points[{i}]: must be a pair [x, z] (metres on the floor), got {json.dumps(p)[:40]}")
        for j, v in enumerate(p):
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                raise PathFileError(f"{file}: points[{i}][{j}]: not a number: {json.dumps(v)[:40]}")
            if not math.isfinite(v):   # json reads NaN and Infinity
                raise PathFileError(f"{file}: points[{i}][{j}]: must be finite, got {v}")
        rows.append([float(p[0]), float(p[1])])
    speed = data.get("speed")
    if speed is not None and (isinstance(speed, bool) or not isinstance(speed, (int, float)) or not math.isfinite(speed)
                              or speed <= 0):
        raise PathFileError(f"{file}: speed: must be a positive number of m/s, got {json.dumps(speed)[:40]}")
    # the record names the file by its name only (an absolute path would make the assets' bytes depend on the checkout)
    return _checked(rows, None if speed is None else float(speed), Path(file).name, f"{file}: points")


def _checked(rows: list, speed: float | None, source: str, where: str) -> RootPath:
    """A RootPath of (x, z) rows, with the point-count and zero-length problems named at ``where``."""
    import numpy as np

    if len(rows) < 2:
        raise PathFileError(f"{where}: a path needs at least 2 points, got {len(rows)}")
    P = np.asarray(rows, dtype=np.float64)
    steps = np.linalg.norm(np.diff(P, axis=0), axis=1)
    if steps.sum() < 1e-3:
        raise PathFileError(f"{where}: the path has zero length (all points at the same place)")
    repeat = np.nonzero(steps < 1e-6)[0]
    if repeat.size:   # a repeated point has no direction: drop it (a curve's authoring often doubles a vertex)
        P = np.delete(P, repeat + 1, axis=0)
    return RootPath(P, speed=speed, source=source)


def _load_usd(file: str, prim_path: str) -> RootPath:
    import numpy as np

    try:
        from pxr import Usd, UsdGeom
    except ImportError:
        from motiongen.errors import MissingDependencyError

        raise MissingDependencyError("usd-core", "a path from a USD stage", extra="usd") from None
    where = f"{file}:{prim_path}"
    if not Path(file).is_file():
        raise PathFileError(f"{file}: no such file")
    try:
        stage = Usd.Stage.Open(file)
    except Exception as e:   # pxr raises Tf.ErrorException for a malformed layer
        first = str(e).strip().splitlines()[0] if str(e).strip() else type(e).__name__
        raise PathFileError(f"{file}: cannot open the stage: {first[:200]}") from None
    if stage is None:
        raise PathFileError(f"{file}: cannot open the stage")
    try:
        prim = stage.GetPrimAtPath(prim_path)
    except Exception:
        prim = None
    if prim is None or not prim.IsValid():
        raise PathFileError(f"{where}: no such prim in the stage")
    attr = prim.GetAttribute("points")
    value = attr.Get(Usd.TimeCode.Default()) if attr and attr.IsValid() else None
    if value is None:
        raise PathFileError(f"{where}: points: the prim has no points (a BasisCurves or any prim with a 'points' attribute)")
    pts = np.asarray(value, dtype=np.float64)
    if pts.ndim != 2 or pts.shape[1] != 3:
        raise PathFileError(f"{where}: points: expected 3-D points, got shape {pts.shape}")
    if prim.IsA(UsdGeom.BasisCurves) or prim.IsA(UsdGeom.Curves):
        counts = UsdGeom.Curves(prim).GetCurveVertexCountsAttr().Get()
        if counts is not None and len(counts) > 1:   # several curves: the first is the path
            pts = pts[:int(counts[0])]
    if not np.all(np.isfinite(pts)):
        raise PathFileError(f"{where}: points: must be finite")
    world = np.array(UsdGeom.Xformable(prim).ComputeLocalToWorldTransform(Usd.TimeCode.Default()), dtype=np.float64) \
        if prim.IsA(UsdGeom.Xformable) else np.eye(4)
    # Gf matrices act on row vectors: p_world = [p, 1] @ M
    pts = (np.concatenate([pts, np.ones((len(pts), 1))], axis=1) @ world)[:, :3]
    mpu = UsdGeom.GetStageMetersPerUnit(stage)
    if not (math.isfinite(mpu) and mpu > 0):
        raise PathFileError(f"{file}: metersPerUnit is {mpu}; expected a positive number")
    pts = pts * mpu
    up = UsdGeom.GetStageUpAxis(stage)
    # the floor's (x, z) in motiongen's +Y-up frame: a Z-up stage's (x, y, z) is (x, z, -y) here
    floor = pts[:, [0, 2]] if up == UsdGeom.Tokens.y else np.stack([pts[:, 0], -pts[:, 1]], axis=1)
    speed_attr = prim.GetAttribute("motiongen:speed")
    speed = speed_attr.Get() if speed_attr and speed_attr.IsValid() else None
    if speed is not None and not (math.isfinite(float(speed)) and float(speed) > 0):
        raise PathFileError(f"{where}: motiongen:speed: must be a positive number of m/s, got {speed}")
    return _checked(floor.tolist(), None if speed is None else float(speed), f"{Path(file).name}:{prim_path}", f"{where}: points")


__all__ = ["load_path", "path_from_data", "resolve_reference", "split_reference", "PathFileError"]
