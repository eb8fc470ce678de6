"""Acclaim ASF (skeleton) and AMC (motion) readers, as CMU distributes them.

The ASF gives each bone a ``direction`` (unit, world frame at rest), a ``length`` (file units), an
``axis`` (Euler angles and order of the bone's local frame C in the world) and its ``dof``. An AMC
frame gives each bone's Euler angles ``M`` in its local frame C, so the bone's rotation in a frame
aligned with the world at rest is ``C M C^-1`` (the axis is *conjugated away*, docs/architecture.md §2).

Joints of the returned Motion are the *proximal ends* of the ASF bones, named after the bones, with
the root first: joint ``b`` rotates by bone b's rotation, and its children sit at bone b's far end
(offset ``length * direction``). Lengths and translations are converted to meters with
``scale = 0.0254 / units.length`` meters per file unit (CMU: ``length 0.45`` -> 0.056444, the CMU FAQ's
factor) unless the caller passes ``scale``.
"""

from __future__ import annotations


from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from motiongen.core import rotations as R
from motiongen.core.motion import Motion
from motiongen.core.skeleton import Skeleton
from motiongen.errors import MotionFormatError

DEFAULT_AMC_FPS = 120.0
# Numbers beyond this magnitude (file units or degrees) are rejected: no mocap file means them, and
# they would overflow to inf in forward kinematics.
MAX_ABS_VALUE = 1e9
# Largest mocap file a reader accepts. Parsing holds about 20x the file size in memory (tokens and
# arrays), so this keeps a read under ~6 GB; the largest CMU trial is 4 MiB (14_02.amc).
MAX_FILE_BYTES = 256 * 2**20


def read_bytes_limited(path, data=None) -> bytes | str:
    """The file's content (or ``data``), refusing files over MAX_FILE_BYTES before reading them."""
    if data is None:
        try:
            size = Path(path).stat().st_size
        except OSError as e:
            raise MotionFormatError(f"cannot read file: {e.strerror}", path) from None
        if size > MAX_FILE_BYTES:
            raise MotionFormatError(f"file is {size / 2**20:.0f} MiB; the readers accept at most {MAX_FILE_BYTES // 2**20} MiB", path)
        try:
            return Path(path).read_bytes()
        except OSError as e:
            raise MotionFormatError(f"cannot read file: {e.strerror}", path) from None
    if len(data) > MAX_FILE_BYTES:
        raise MotionFormatError(f"content is {len(data) / 2**20:.0f} MiB; the readers accept at most {MAX_FILE_BYTES // 2**20} MiB", path)
    return data
_ROT_DOFS = {"rx": "X", "ry": "Y", "rz": "Z"}
_TRANS_DOFS = {"tx": 0, "ty": 1, "tz": 2}


@dataclass
class AsfBone:
    name: str
    direction: np.ndarray  # (3,) unit, world frame at rest
    length: float  # file units
    axis_angles: np.ndarray  # (3,) radians
    axis_order: str  # e.g. "XYZ"
    dof: list[str] = field(default_factory=list)  # e.g. ["rx", "ry", "rz"]
    line: int = 0


@dataclass
class AsfSkeleton:
    """A parsed ASF: bones, hierarchy, units and the derived :class:`Skeleton` (meters)."""

    path: str
    name: str
    bones: dict[str, AsfBone]
    root_order: list[str]  # AMC root channel order, e.g. ["tx","ty","tz","rx","ry","rz"]
    root_axis: str  # rotation order of the root orientation
    root_orientation: np.ndarray  # (3,) radians
    root_position: np.ndarray  # (3,) file units
    angle_unit: str  # "deg" or "rad"
    length_unit: float  # the ASF ``length`` value
    scale: float  # meters per file unit
    skeleton: Skeleton  # joints: "root" then bones in depth-first order
    joint_bones: list[str]  # joint index -> bone name ("root" for 0)

    def bone_axis_rotation(self, name: str) -> np.ndarray:
        """Quaternion C of a bone's local frame in the world (xyzw)."""
        if name == "root":
            return R.from_euler(self.root_orientation, self.root_axis, intrinsic=False)
        b = self.bones[name]
        return R.from_euler(b.axis_angles, b.axis_order, intrinsic=False)


def _read_text(path: str | Path, data: bytes | str | None) -> str:
    data = read_bytes_limited(path, data)
    if isinstance(data, bytes):
        if b"\x00" in data[:4096]:
            raise MotionFormatError("binary data where a text mocap file was expected", path)
        data = data.decode("utf-8", errors="replace")
    return data


def _floats(tokens: list[str], n: int, path, line: int, what: str) -> np.ndarray:
    if len(tokens) < n:
        raise MotionFormatError(f"{what}: expected {n} numbers, found {len(tokens)}", path, line)
    try:
        vals = np.array([float(t) for t in tokens[:n]])
    except ValueError:
        raise MotionFormatError(f"{what}: expected numbers, found {' '.join(tokens[:n])!r}", path, line) from None
    if not np.all(np.isfinite(vals)):
        raise MotionFormatError(f"{what}: values must be finite, found {' '.join(tokens[:n])!r}", path, line)
    if np.any(np.abs(vals) > MAX_ABS_VALUE):
        raise MotionFormatError(f"{what}: implausibly large value in {' '.join(tokens[:n])!r} (limit ±{MAX_ABS_VALUE:g})", path, line)
    return vals


def _order_token(token: str, path, line: int) -> str:
    order = token.upper()
    if not 1 <= len(order) <= 3 or any(c not in "XYZ" for c in order) or len(set(order)) != len(order):
        raise MotionFormatError(f"expected an axis order such as XYZ, found {token!r}", path, line)
    return order


def read_asf(path: str | Path, *, scale: float | None = None, data: bytes | str | None = None) -> AsfSkeleton:
    """Parse an ASF file. ``scale`` (meters per file unit) overrides the one implied by ``:units``.

    ``data`` may hold the file's content (e.g. read from a zip member); ``path`` then only names it.
    Raises MotionFormatError with file and line on malformed input.

    Steps: :func:`_asf_sections` (units, root, bones, hierarchy lines) -> :func:`_asf_order` (parents
    before children, no cycles) -> the Skeleton in meters.
    """
    name, units, root, bones, hierarchy = _asf_sections(_read_text(path, data), path)
    order, parent_of = _asf_order(bones, hierarchy, path)
    angle_scale = np.pi / 180.0 if units["angle"] == "deg" else 1.0
    for b in bones.values():
        b.axis_angles = b.axis_angles * angle_scale
    meters = 0.0254 / units["length"] if scale is None else float(scale)
    index = {b: i for i, b in enumerate(order)}
    parents = np.array([-1] + [index[parent_of[b]] for b in order[1:]])
    offsets = np.zeros((len(order), 3))
    offsets[0] = root["position"] * meters
    for i, b in enumerate(order[1:], start=1):
        p = parent_of[b]
        if p != "root":
            offsets[i] = bones[p].direction * bones[p].length * meters
    skel = Skeleton(tuple(order), parents, offsets)
    return AsfSkeleton(str(path), name, bones, root["order"], root["axis"], root["orientation"] * angle_scale,
                       root["position"], units["angle"], units["length"], meters, skel, order)


def _asf_sections(text: str, path):
    """(name, units, root, bones, hierarchy lines) of an ASF text."""
    lines = text.splitlines()
    section = None
    units = {"length": 1.0, "angle": "deg"}
    root = {"order": ["tx", "ty", "tz", "rx", "ry", "rz"], "axis": "XYZ", "position": np.zeros(3), "orientation": np.zeros(3)}
    bones: dict[str, AsfBone] = {}
    hierarchy: list[tuple[str, list[str], int]] = []
    name = Path(str(path)).stem
    cur: dict | None = None
    for lineno, raw in enumerate(lines, start=1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        tokens = line.split()
        key = tokens[0].lower()
        if key.startswith(":"):
            section = key[1:]
            if section == "name" and len(tokens) > 1:
                name = tokens[1]
            continue
        if section == "units":
            _asf_unit(units, key, tokens, line, path, lineno)
        elif section == "root":
            _asf_root(root, key, tokens, line, path, lineno)
        elif section == "bonedata":
            cur = _asf_bone_line(cur, bones, key, tokens, line, path, lineno)
        elif section == "hierarchy":
            if key in ("begin", "end"):
                continue
            hierarchy.append((tokens[0], tokens[1:], lineno))
    if cur is not None:
        raise MotionFormatError("file ends inside a bone ('begin' without 'end')", path, cur["line"])
    if not bones:
        raise MotionFormatError("no :bonedata bones found", path)
    if not hierarchy:
        raise MotionFormatError("no :hierarchy section found", path)
    return name, units, root, bones, hierarchy


def _asf_unit(units: dict, key, tokens, line, path, lineno) -> None:
    """One line of :units (length, angle)."""
    if key == "length":
        units["length"] = float(_floats(tokens[1:], 1, path, lineno, "units length")[0])
        if units["length"] <= 0:
            raise MotionFormatError("units length must be positive", path, lineno)
    elif key == "angle":
        if len(tokens) < 2 or tokens[1].lower() not in ("deg", "rad"):
            raise MotionFormatError(f"angle unit must be deg or rad, found {line!r}", path, lineno)
        units["angle"] = tokens[1].lower()


def _asf_root(root: dict, key, tokens, line, path, lineno) -> None:
    """One line of :root (order, axis, position, orientation)."""
    if key == "order":
        order = [t.lower() for t in tokens[1:]]
        bad = [t for t in order if t not in _ROT_DOFS and t not in _TRANS_DOFS]
        if bad or not order:
            raise MotionFormatError(f"root order must list tx ty tz rx ry rz channels, found {line!r}", path, lineno)
        root["order"] = order
    elif key == "axis":
        root["axis"] = _order_token(tokens[1] if len(tokens) > 1 else "", path, lineno)
    elif key == "position":
        root["position"] = _floats(tokens[1:], 3, path, lineno, "root position")
    elif key == "orientation":
        root["orientation"] = _floats(tokens[1:], 3, path, lineno, "root orientation")


def _asf_bone_line(cur: dict | None, bones: dict, key, tokens, line, path, lineno) -> dict | None:
    """One line of :bonedata: updates the bone being read (``cur``) or completes it into ``bones``;
    returns the bone being read after this line (None between bones)."""
    if key == "begin":
        if cur is not None:
            raise MotionFormatError("'begin' inside a bone that has no 'end'", path, lineno)
        cur = {"line": lineno, "dof": []}
    elif key == "end":
        if cur is None:
            raise MotionFormatError("'end' without 'begin'", path, lineno)
        for req in ("name", "direction", "length"):
            if req not in cur:
                raise MotionFormatError(f"bone is missing '{req}'", path, cur["line"])
        if cur["name"] in bones or cur["name"] == "root":
            raise MotionFormatError(f"bone name {cur['name']!r} is used twice", path, cur["line"])
        direction = cur["direction"]
        n = np.linalg.norm(direction)
        direction = direction / n if n > 1e-12 else direction
        bones[cur["name"]] = AsfBone(cur["name"], direction, cur["length"], cur.get("axis", np.zeros(3)),
                                     cur.get("axis_order", "XYZ"), cur["dof"], cur["line"])
        cur = None
    elif cur is None:
        raise MotionFormatError(f"bone data outside 'begin'/'end': {line!r}", path, lineno)
    elif key == "name":
        if len(tokens) < 2:
            raise MotionFormatError("bone 'name' needs a value", path, lineno)
        cur["name"] = tokens[1]
    elif key == "direction":
        cur["direction"] = _floats(tokens[1:], 3, path, lineno, "bone direction")
    elif key == "length":
        cur["length"] = float(_floats(tokens[1:], 1, path, lineno, "bone length")[0])
        if cur["length"] < 0:
            raise MotionFormatError("bone length must not be negative", path, lineno)
    elif key == "axis":
        cur["axis"] = _floats(tokens[1:], 3, path, lineno, "bone axis")
        cur["axis_order"] = _order_token(tokens[4] if len(tokens) > 4 else "XYZ", path, lineno)
    elif key == "dof":
        dof = [t.lower() for t in tokens[1:]]
        for t in dof:
            if t in _TRANS_DOFS or t == "l":
                raise MotionFormatError(f"dof {t!r} (bone translation/stretch) is not supported; only rx ry rz", path, lineno)
            if t not in _ROT_DOFS:
                raise MotionFormatError(f"unknown dof {t!r}; expected rx, ry or rz", path, lineno)
        if len(set(dof)) != len(dof):
            raise MotionFormatError(f"repeated dof in {line!r}", path, lineno)
        cur["dof"] = dof
    # id, limits (and their continuation lines) and unknown keywords (bodymass, cofmass) are not used
    return cur


def _asf_order(bones: dict, hierarchy, path) -> tuple[list[str], dict[str, str]]:
    """(bones depth-first from the root, parents before children; each bone's parent); errors for unknown
    bones, two parents, cycles and bones not connected to the root."""
    children: dict[str, list[str]] = {}
    parent_of: dict[str, str] = {}
    for parent, kids, lineno in hierarchy:
        if parent != "root" and parent not in bones:
            raise MotionFormatError(f"hierarchy names unknown bone {parent!r}", path, lineno)
        for k in kids:
            if k not in bones:
                raise MotionFormatError(f"hierarchy names unknown bone {k!r}", path, lineno)
            if k in parent_of:
                raise MotionFormatError(f"bone {k!r} has two parents in the hierarchy", path, lineno)
            parent_of[k] = parent
            children.setdefault(parent, []).append(k)
    # Depth-first order from the root, parents before children; detect cycles/unreachable bones.
    order = ["root"]
    stack = list(reversed(children.get("root", [])))
    seen = {"root"}
    while stack:
        b = stack.pop()
        if b in seen:
            raise MotionFormatError(f"the hierarchy has a cycle through {b!r}", path)
        seen.add(b)
        order.append(b)
        stack.extend(reversed(children.get(b, [])))
    unreachable = [b for b in bones if b not in seen]
    if unreachable:
        raise MotionFormatError(f"bones not connected to the root: {unreachable}", path)
    return order, parent_of


def read_amc(path: str | Path, asf: AsfSkeleton, *, fps: float | None = None, data: bytes | str | None = None,
             name: str | None = None) -> Motion:
    """Parse an AMC file against its ASF skeleton -> Motion (meters, world-aligned joint frames).

    ``fps`` is the capture rate (CMU: 120, the default, unless the trial index says otherwise).
    Every bone with a dof must appear once in every frame. Raises MotionFormatError with file and line.

    Steps: :func:`_amc_header` (angle unit) -> :func:`_amc_lines` (bone lines grouped in frames) ->
    :func:`_amc_table` (the values, checked against the ASF's dofs) -> :func:`_amc_rotations`.
    """
    text = _read_text(path, data)
    fps_source = "default" if fps is None else "caller"
    fps = DEFAULT_AMC_FPS if fps is None else float(fps)
    if not np.isfinite(fps) or fps <= 0:
        raise MotionFormatError(f"fps must be positive, got {fps}", path)
    lines = text.splitlines()
    angle_scale, header_end = _amc_header(lines)
    # Expected channels per bone in a frame.
    dof_bones = {"root": len(asf.root_order)}
    for bname, b in asf.bones.items():
        if b.dof:
            dof_bones[bname] = len(b.dof)
    frame_starts, names, values, counts, line_of = _amc_lines(lines, header_end, path)
    table, first = _amc_table(path, asf, lines, dof_bones, frame_starts, names, values, counts, line_of)
    rot, root_pos = _amc_rotations(asf, table, first, dof_bones, angle_scale)
    meta = {"source": str(path), "format": "amc", "asf": asf.path, "scale_m_per_unit": asf.scale, "fps_source": fps_source}
    return Motion(asf.skeleton, fps, rot, root_pos, name or Path(str(path)).stem, meta)


def _amc_header(lines: list[str]) -> tuple[float, int]:
    """(radians per file angle unit, index of the first line after the header)."""
    angle_scale = np.pi / 180.0
    i = 0
    while i < len(lines):
        s = lines[i].strip()
        if s == "" or s.startswith("#") or s.startswith(":"):
            if s.upper().startswith(":RADIANS"):
                angle_scale = 1.0
            elif s.upper().startswith(":DEGREES"):
                angle_scale = np.pi / 180.0
            i += 1
            continue
        break
    return angle_scale, i


def _amc_lines(lines: list[str], header_end: int, path):
    """(frame_starts, bone names, values (strings), value counts, line numbers): every bone line of every frame."""
    frame_starts: list[int] = []
    names: list[str] = []
    values: list[str] = []
    counts: list[int] = []
    line_of: list[int] = []
    for k in range(header_end, len(lines)):
        parts = lines[k].split()
        if not parts:
            continue
        if len(parts) == 1 and parts[0].isdigit():
            frame_starts.append(len(names))
            continue
        if not frame_starts:
            raise MotionFormatError(f"expected a frame number, found {lines[k].strip()[:40]!r}", path, k + 1)
        names.append(parts[0])
        counts.append(len(parts) - 1)
        values.extend(parts[1:])
        line_of.append(k + 1)
    if not frame_starts:
        raise MotionFormatError("the motion has no frames", path)
    frame_starts.append(len(names))
    return frame_starts, names, values, counts, line_of


def _amc_table(path, asf: AsfSkeleton, lines, dof_bones, frame_starts, names, values, counts, line_of):
    """(table (frames, channels) of finite, plausible values, bones in the frames' order)."""
    num_frames = len(frame_starts) - 1
    index = {b: n for n, b in enumerate(dof_bones)}
    # Fast path: every frame lists the same bones in the same order; verify it and count channels.
    first = names[frame_starts[0]:frame_starts[1]]
    for n in first:
        if n not in index:
            raise MotionFormatError(f"unknown bone {n!r} (not in the ASF {Path(asf.path).name} or has no dof)", path,
                                    line_of[names.index(n)])
    per_frame = len(first)
    uniform = len(names) == per_frame * num_frames and all(
        frame_starts[f] == f * per_frame for f in range(num_frames + 1)
    ) and names == first * num_frames
    if not uniform or len(set(first)) != len(first) or set(first) != set(dof_bones):
        _check_frames(path, names, counts, line_of, frame_starts, dof_bones)
    expected_counts = [dof_bones[n] for n in first] * num_frames
    if counts != expected_counts:
        for n, c, ln in zip(names, counts, line_of):
            if c != dof_bones[n]:
                raise MotionFormatError(f"bone {n!r} needs {dof_bones[n]} values, found {c}", path, ln)
    try:
        flat = np.array(values, dtype=np.float64)
    except ValueError:
        _locate_bad_number(path, lines, line_of)
        raise
    width = sum(dof_bones[n] for n in first)
    table = flat.reshape(num_frames, width)
    if not np.all(np.isfinite(table)):
        row, col = np.argwhere(~np.isfinite(table))[0]
        bone_idx = int(np.searchsorted(np.cumsum([dof_bones[n] for n in first]), col, side="right"))
        raise MotionFormatError("values must be finite (found NaN or inf)", path, line_of[row * per_frame + bone_idx])
    if np.any(np.abs(table) > MAX_ABS_VALUE):
        row = int(np.argwhere(np.abs(table) > MAX_ABS_VALUE)[0][0])
        raise MotionFormatError(f"implausibly large value (limit ±{MAX_ABS_VALUE:g})", path, line_of[row * per_frame])
    return table, first


def _amc_rotations(asf: AsfSkeleton, table: np.ndarray, first: list[str], dof_bones, angle_scale: float):
    """(rotations (T, J, 4) xyzw in world-aligned joint frames, root positions (T, 3) m) of the table:
    extrinsic Euler angles in the dof order, conjugated by each bone's ASF axis."""
    cols: dict[str, slice] = {}
    c0 = 0
    for n in first:
        cols[n] = slice(c0, c0 + dof_bones[n])
        c0 += dof_bones[n]
    num_frames = table.shape[0]
    rot = R.identity((num_frames, asf.skeleton.num_joints))
    root_pos = np.tile(asf.root_position * asf.scale, (num_frames, 1))
    # Root: translations and rotations in the order of :root order.
    root_vals = table[:, cols["root"]]
    rot_axes = ""
    rot_cols = []
    for ci, ch in enumerate(asf.root_order):
        if ch in _TRANS_DOFS:
            root_pos[:, _TRANS_DOFS[ch]] = root_vals[:, ci] * asf.scale
        else:
            rot_axes += _ROT_DOFS[ch]
            rot_cols.append(ci)
    if rot_axes:
        m = R.from_euler(root_vals[:, rot_cols] * angle_scale, rot_axes, intrinsic=False)
        c = asf.bone_axis_rotation("root")
        rot[:, 0] = R.multiply(R.multiply(c, m), R.inverse(c))
    for j, bname in enumerate(asf.joint_bones[1:], start=1):
        b = asf.bones[bname]
        if not b.dof:
            continue
        axes = "".join(_ROT_DOFS[d] for d in b.dof)
        m = R.from_euler(table[:, cols[bname]] * angle_scale, axes, intrinsic=False)
        c = asf.bone_axis_rotation(bname)
        rot[:, j] = R.multiply(R.multiply(c, m), R.inverse(c))
    return R.make_continuous(rot, axis=0), root_pos

def _check_frames(path, names, counts, line_of, frame_starts, dof_bones):
    """Slow path: find the first frame whose bones are not exactly the dof bones, once each."""
    expected = set(dof_bones)
    for f in range(len(frame_starts) - 1):
        seg = names[frame_starts[f]:frame_starts[f + 1]]
        lines_f = line_of[frame_starts[f]:frame_starts[f + 1]]
        seen = set()
        for n, ln in zip(seg, lines_f):
            if n not in dof_bones:
                raise MotionFormatError(f"unknown bone {n!r} (not in the ASF or has no dof)", path, ln)
            if n in seen:
                raise MotionFormatError(f"bone {n!r} appears twice in frame {f + 1}", path, ln)
            seen.add(n)
        missing = expected - seen
        if missing:
            ln = lines_f[-1] if lines_f else (line_of[frame_starts[f] - 1] if frame_starts[f] else 1)
            raise MotionFormatError(f"frame {f + 1} is missing bones {sorted(missing)} (truncated file?)", path, ln)
    # Same sets but different orders per frame: supported via reordering is not needed for CMU; reject clearly.
    raise MotionFormatError("frames list their bones in different orders; expected the same order in every frame", path)


def _locate_bad_number(path, lines, line_of):
    for ln in line_of:
        for t in lines[ln - 1].split()[1:]:
            try:
                float(t)
            except ValueError:
                raise MotionFormatError(f"expected a number, found {t!r}", path, ln) from None


def load_asfamc(amc_path: str | Path, asf_path: str | Path | None = None, *, fps: float | None = None,
                scale: float | None = None) -> Motion:
    """Read an AMC with its ASF; without ``asf_path`` the CMU sibling ``<subject>.asf`` is used."""
    amc_path = Path(amc_path)
    if asf_path is None:
        asf_path = find_sibling_asf(amc_path)
    asf = read_asf(asf_path, scale=scale)
    return read_amc(amc_path, asf, fps=fps)


def find_sibling_asf(amc_path: str | Path) -> Path:
    """The ASF beside a CMU AMC (``02_03.amc`` -> ``02.asf``), or MotionFormatError naming what was tried."""
    amc_path = Path(amc_path)
    subject = amc_path.stem.split("_")[0]
    tried = [amc_path.with_name(subject + ".asf"), amc_path.with_suffix(".asf")]
    tried += sorted(amc_path.parent.glob("*.asf"))[:1]
    for cand in tried:
        if cand.is_file():
            return cand
    raise MotionFormatError(
        f"no ASF skeleton found for this AMC (tried {', '.join(str(t.name) for t in tried[:2])}); pass the skeleton file explicitly",
        amc_path,
    )
