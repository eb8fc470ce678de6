"""BVH reader for any skeleton.

* Any rotation order per joint: channels ``Zrotation Yrotation Xrotation`` mean
  ``R = Rz @ Ry @ Rx`` (intrinsic, in the order written), see :mod:`motiongen.core.rotations`.
* Position channels on any joint *replace* that joint's OFFSET for the frame (the root's give its
  world position; other joints' go to ``Motion.joint_translations``).
* ``End Site`` blocks are kept in ``meta["end_sites"]`` (joint name -> offset in meters) but are not
  joints (they have no channels).
* CRLF, tabs and arbitrary whitespace are accepted; errors carry file and line.
* Units: ``scale`` meters per file unit. CMU conversions (recognised by their joint names) use the
  CMU factor 0.056444. A BVH does not say its unit, and exporters differ (Blender writes meters,
  MotionBuilder and most mocap tools centimeters, MakeHuman decimeters, Biovision inches, CMU data
  under other names CMU's unit): for any other file the unit is read from the figure's size — of
  meters, decimeters, CMU's unit, inches, centimeters and millimeters, the one that makes the longest chain of bones from the root (hips to fingertip or toe,
  pose-independent) nearest 1.1 m (:func:`guess_scale`). The unit used is recorded in
  ``meta["scale_m_per_unit"]``; pass ``scale`` when it is known.
* The CMU conversions start with a synthetic T-pose frame; ``drop_tpose="auto"`` detects and drops
  it in files recognised as CMU conversions (``meta["dropped_tpose"]``); other files keep frame 0.
* Frame rate: ``fps`` from the caller (or the trial index) wins over the header's ``Frame Time``,
  which is sometimes wrong; ``meta["header_fps"]`` keeps the header's value.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from motiongen.core import rotations as R
from motiongen.core.motion import Motion
from motiongen.core.skeleton import Skeleton
from motiongen.errors import MotionFormatError
from motiongen.mocap.asfamc import MAX_ABS_VALUE, read_bytes_limited

CMU_SCALE = 0.056444
DEFAULT_BVH_SCALE = 0.01  # centimeters, for BVH files that are not recognised as CMU and have no bones to measure
#: the units :func:`guess_scale` chooses among (meters per file unit): m, dm, CMU's, inch, cm, mm
BVH_UNITS = (1.0, 0.1, CMU_SCALE, 0.0254, 0.01, 0.001)
#: a human's longest chain of bones from the hips (to a fingertip or a toe), meters: what the guess aims at
HUMAN_CHAIN_M = 1.1


def guess_scale(parents, offsets) -> float:
    """Meters per file unit of a non-CMU BVH (see the module doc): the unit of :data:`BVH_UNITS` that puts the
    longest root-to-leaf chain of bone lengths (the root's own OFFSET excluded) nearest :data:`HUMAN_CHAIN_M`
    on a log scale; :data:`DEFAULT_BVH_SCALE` when the bones have no length."""
    parents = np.asarray(parents)
    lengths = np.linalg.norm(np.asarray(offsets, dtype=np.float64), axis=-1)
    chain = np.zeros(len(parents))
    for j, p in enumerate(parents):   # parents come before their children
        chain[j] = 0.0 if p < 0 else chain[p] + lengths[j]
    longest = float(chain.max(initial=0.0))
    if not np.isfinite(longest) or longest <= 0:
        return DEFAULT_BVH_SCALE
    return float(min(BVH_UNITS, key=lambda u: abs(np.log(longest * u / HUMAN_CHAIN_M))))
CMU_BVH_MARKERS = {"LHipJoint", "RHipJoint", "LowerBack", "Spine1", "Neck1", "LeftFingerBase"}
_CHANNELS = {"xposition", "yposition", "zposition", "xrotation", "yrotation", "zrotation"}
_TOKEN = re.compile(r"\S+")


def _tokens_with_lines(text: str, end: int):
    """Yield (token, line) for the hierarchy part of the file (up to character ``end``)."""
    line = 1
    pos = 0
    for m in _TOKEN.finditer(text, 0, end):
        line += text.count("\n", pos, m.start())
        pos = m.start()
        yield m.group(0), line


@dataclass
class _Hierarchy:
    """The HIERARCHY section: joints in file order (parents before children), in file units."""

    names: list[str]
    parents: list[int]
    offsets: list[np.ndarray]
    channels: list[list[str]]
    end_sites: dict[str, list[float]]


def read_bvh(path: str | Path, *, fps: float | None = None, scale: float | None = None, drop_tpose="auto",
             data: bytes | str | None = None, name: str | None = None) -> Motion:
    """Parse a BVH file -> Motion (meters, joint frames aligned with the world at rest).

    Args:
        path: the file (or just its name when ``data`` holds the content).
        fps: the true frame rate if known (overrides the header).
        scale: meters per file unit (default: CMU factor for CMU conversions, else :func:`guess_scale`).
        drop_tpose: "auto" (drop a detected synthetic T-pose first frame), True (always drop frame 0)
            or False (keep every frame).

    Steps: :func:`_bvh_text` (size limit, binary check) -> :func:`_parse_hierarchy` ->
    :func:`_parse_motion` (the value table, checked) -> :func:`_channels_to_motion` (Euler angles and
    position channels to rotations and translations) -> synthetic lead frames dropped.
    """
    text = _bvh_text(path, data)
    m_motion = re.search(r"^\s*MOTION\s*$", text, re.MULTILINE)
    h = _parse_hierarchy(text, path, m_motion.start() if m_motion is not None else len(text))
    if m_motion is None:
        raise MotionFormatError("no MOTION section (truncated file?)", path, text.count("\n") + 1)
    table, frame_time, first_line = _parse_motion(text, m_motion.end(), h, path)
    is_cmu = is_cmu_bvh_names(h.names)
    if scale is None:
        scale = CMU_SCALE if is_cmu else guess_scale(h.parents, h.offsets)
    scale = float(scale)
    header_fps = 1.0 / frame_time
    rounded = round(header_fps)
    if abs(header_fps - rounded) < 1e-3 * max(1.0, rounded):
        header_fps = float(rounded)
    rot, root_pos, translations = _channels_to_motion(table, h, scale)
    # Only the CMU conversions add a synthetic T-pose (some also an all-zero rest frame after it);
    # other files keep their first frame.
    dropped = 1 if drop_tpose is True else (_synthetic_lead_frames(table, h.channels) if drop_tpose == "auto" and is_cmu else 0)
    if dropped:
        if table.shape[0] <= dropped:
            raise MotionFormatError("the motion has only its T-pose frame", path, first_line)
        rot, root_pos = rot[dropped:], root_pos[dropped:]
        translations = None if translations is None else translations[dropped:]
    rot = R.make_continuous(rot, axis=0)
    skel = Skeleton(tuple(h.names), np.array(h.parents), np.asarray(h.offsets) * scale)
    meta = {
        "source": str(path), "format": "bvh", "scale_m_per_unit": scale, "header_fps": header_fps,
        "fps_source": "caller" if fps is not None else "header", "dropped_tpose": bool(dropped),
        "dropped_lead_frames": int(dropped),
        "end_sites": {n: (np.asarray(v) * scale).tolist() for n, v in h.end_sites.items()}, "cmu": is_cmu,
    }
    return Motion(skel, header_fps if fps is None else float(fps), rot, root_pos, name or Path(str(path)).stem, meta, translations)


def _bvh_text(path, data) -> str:
    """The file's text (size-limited read; binary content refused)."""
    data = read_bytes_limited(path, data)
    if isinstance(data, bytes):
        if b"\x00" in data[:4096]:
            raise MotionFormatError("binary data where a BVH text file was expected", path)
        return data.decode("utf-8", errors="replace")
    return data


def _parse_hierarchy(text: str, path, stop: int) -> _Hierarchy:
    """The HIERARCHY section (up to character ``stop``: the MOTION line, or the end of a file without
    one: an error in the hierarchy is then the more precise report)."""
    if not re.match(r"\s*HIERARCHY\b", text):
        raise MotionFormatError("expected 'HIERARCHY' at the start of a BVH file", path, 1)
    names: list[str] = []
    seen: set[str] = set()   # the names so far, for the repeat check (a list scan is quadratic in the joints)
    parents: list[int] = []
    offsets: list[np.ndarray] = []
    channels: list[list[str]] = []
    end_sites: dict[str, list[float]] = {}
    toks = list(_tokens_with_lines(text, stop))
    i = 1  # after HIERARCHY
    stack: list[int] = []  # joint indices; -2 marks an End Site block
    pending: tuple[str, int, int] | None = None  # (kind, parent, line) awaiting '{'
    last_line = toks[-1][1] if toks else 1

    def need(k: int, what: str) -> tuple[str, int]:
        if k >= len(toks):
            raise MotionFormatError(f"unexpected end of hierarchy: expected {what}", path, last_line)
        return toks[k]

    def number(k: int, what: str) -> float:
        tok, ln = need(k, what)
        try:
            v = float(tok)
        except ValueError:
            raise MotionFormatError(f"{what}: expected a number, found {tok!r}", path, ln) from None
        if not np.isfinite(v):
            raise MotionFormatError(f"{what}: values must be finite, found {tok!r}", path, ln)
        if abs(v) > MAX_ABS_VALUE:
            raise MotionFormatError(f"{what}: implausibly large value {tok!r} (limit ±{MAX_ABS_VALUE:g})", path, ln)
        return v

    seen_root = False
    while i < len(toks):
        tok, ln = toks[i]
        key = tok.upper()
        if key in ("ROOT", "JOINT"):
            if key == "ROOT":
                if seen_root or stack:
                    raise MotionFormatError("only one ROOT is supported, at the top of the hierarchy", path, ln)
                seen_root = True
            elif not stack or stack[-1] < 0:
                raise MotionFormatError("JOINT outside a joint block", path, ln)
            jname, _ = need(i + 1, "a joint name")
            if jname in seen:
                raise MotionFormatError(f"joint name {jname!r} is used twice", path, ln)
            names.append(jname)
            seen.add(jname)
            parents.append(stack[-1] if stack else -1)
            offsets.append(np.zeros(3))
            channels.append([])
            pending = ("joint", len(names) - 1, ln)
            i += 2
        elif key == "END":
            site, _ = need(i + 1, "'Site'")
            if site.upper() != "SITE":
                raise MotionFormatError(f"expected 'End Site', found 'End {site}'", path, ln)
            if not stack or stack[-1] < 0:
                raise MotionFormatError("End Site outside a joint block", path, ln)
            pending = ("end", stack[-1], ln)
            i += 2
        elif tok == "{":
            if pending is None:
                raise MotionFormatError("'{' without a joint or End Site before it", path, ln)
            stack.append(pending[1] if pending[0] == "joint" else -2 - pending[1])
            pending = None
            i += 1
        elif tok == "}":
            if not stack:
                raise MotionFormatError("unbalanced '}'", path, ln)
            stack.pop()
            i += 1
        elif key == "OFFSET":
            if not stack:
                raise MotionFormatError("OFFSET outside a joint block", path, ln)
            vals = np.array([number(i + k, "OFFSET") for k in (1, 2, 3)])
            if stack[-1] >= 0:
                offsets[stack[-1]] = vals
            else:
                end_sites[names[-2 - stack[-1]]] = vals.tolist()
            i += 4
        elif key == "CHANNELS":
            if not stack or stack[-1] < 0:
                raise MotionFormatError("CHANNELS outside a joint block", path, ln)
            ctok, cln = need(i + 1, "a channel count")
            if not ctok.isdigit():
                raise MotionFormatError(f"expected a channel count, found {ctok!r}", path, cln)
            n = int(ctok)
            if n > 64:
                raise MotionFormatError(f"implausible channel count {n}", path, cln)
            chans = []
            for k in range(n):
                c, cl = need(i + 2 + k, f"{n} channel names")
                if c.lower() not in _CHANNELS:
                    raise MotionFormatError(f"unknown channel {c!r}; expected X/Y/Z position/rotation (wrong channel count?)", path, cl)
                chans.append(c.lower())
            if len(set(chans)) != len(chans):
                raise MotionFormatError(f"repeated channel in {' '.join(chans)}", path, ln)
            channels[stack[-1]] = chans
            i += 2 + n
        else:
            raise MotionFormatError(f"unexpected token {tok!r} in the hierarchy", path, ln)
    if stack or pending is not None:
        raise MotionFormatError("hierarchy ends with an unclosed block (missing '}')", path, last_line)
    if not names:
        raise MotionFormatError("the hierarchy has no joints", path, 1)
    return _Hierarchy(names, parents, offsets, channels, end_sites)


def _parse_motion(text: str, start: int, h: _Hierarchy, path) -> tuple[np.ndarray, float, int]:
    """The MOTION section after character ``start``: (table (frames, channels) in file units and
    degrees, frame time s, line of the first frame). Nothing is allocated from the header's count."""
    body = text[start:]
    base_line = text.count("\n", 0, start) + 1
    body_lines = body.split("\n")
    k = 0
    while k < len(body_lines) and not body_lines[k].strip():
        k += 1

    def header(kw: str) -> str:
        nonlocal k
        if k >= len(body_lines):
            raise MotionFormatError(f"expected '{kw}' after MOTION (truncated file?)", path, base_line + k)
        s = body_lines[k].strip()
        if not s.lower().startswith(kw.lower()):
            raise MotionFormatError(f"expected '{kw}', found {s[:40]!r}", path, base_line + k)
        k += 1
        return s[len(kw):].strip()

    frames_txt = header("Frames:")
    try:
        declared = int(frames_txt)
    except ValueError:
        raise MotionFormatError(f"Frames: expected an integer, found {frames_txt!r}", path, base_line + k - 1) from None
    if declared < 0:
        raise MotionFormatError(f"Frames: must not be negative, found {declared}", path, base_line + k - 1)
    ft_txt = header("Frame Time:")
    try:
        frame_time = float(ft_txt)
    except ValueError:
        raise MotionFormatError(f"Frame Time: expected a number, found {ft_txt!r}", path, base_line + k - 1) from None
    if not np.isfinite(frame_time) or frame_time <= 0:
        raise MotionFormatError(f"Frame Time: must be positive, found {ft_txt!r}", path, base_line + k - 1)
    data_lines = [ln for ln in body_lines[k:]]
    while data_lines and not data_lines[-1].strip():
        data_lines.pop()
    width = sum(len(c) for c in h.channels)
    if declared == 0 or not data_lines:
        raise MotionFormatError("the motion has no frames", path, base_line + k)
    if len(data_lines) < declared:
        raise MotionFormatError(f"header declares {declared} frames but the file has {len(data_lines)} (truncated file?)",
                                path, base_line + k + len(data_lines) - 1)
    if len(data_lines) > declared:
        extra = data_lines[declared:]
        if any(s.strip() for s in extra):
            raise MotionFormatError(f"header declares {declared} frames but the file has more lines", path, base_line + k + declared)
        data_lines = data_lines[:declared]
    flat_text = " ".join(data_lines)
    try:
        flat = np.array(flat_text.split(), dtype=np.float64)
    except ValueError:
        for r, s in enumerate(data_lines):
            for t in s.split():
                try:
                    float(t)
                except ValueError:
                    raise MotionFormatError(f"expected a number, found {t!r}", path, base_line + k + r) from None
        raise
    if flat.size != declared * width:
        for r, s in enumerate(data_lines):
            n = len(s.split())
            if n != width:
                raise MotionFormatError(f"frame {r} has {n} values; the hierarchy declares {width} channels", path, base_line + k + r)
    table = flat.reshape(declared, width)
    if not np.all(np.isfinite(table)):
        r = int(np.argwhere(~np.isfinite(table))[0][0])
        raise MotionFormatError("values must be finite (found NaN or inf)", path, base_line + k + r)
    if np.any(np.abs(table) > MAX_ABS_VALUE):
        r = int(np.argwhere(np.abs(table) > MAX_ABS_VALUE)[0][0])
        raise MotionFormatError(f"implausibly large value (limit ±{MAX_ABS_VALUE:g})", path, base_line + k + r)
    return table, frame_time, base_line + k


def _channels_to_motion(table: np.ndarray, h: _Hierarchy, scale: float):
    """(rotations (T, J, 4) xyzw, root positions (T, 3) m, joint translations (T, J, 3) m or None) of the
    table: each joint's rotation channels are intrinsic Euler angles in the file's order; position
    channels of the root move it, those of other joints replace their offsets."""
    T, J = table.shape[0], len(h.names)
    rot = R.identity((T, J))
    root_pos = np.tile(h.offsets[0] * scale, (T, 1))
    translations = None
    col = 0
    for j, chans in enumerate(h.channels):
        rot_axes = ""
        rot_cols = []
        pos_cols = {}
        for c in chans:
            if c.endswith("rotation"):
                rot_axes += c[0].upper()
                rot_cols.append(col)
            else:
                pos_cols["xyz".index(c[0])] = col
            col += 1
        if rot_axes:
            rot[:, j] = R.from_euler(np.deg2rad(table[:, rot_cols]), rot_axes, intrinsic=True)
        if pos_cols:
            if j == 0:
                for axis, c in pos_cols.items():
                    root_pos[:, axis] = table[:, c] * scale
            else:
                if translations is None:
                    translations = np.tile(np.asarray(h.offsets) * scale, (T, 1, 1))
                for axis, c in pos_cols.items():
                    translations[:, j, axis] = table[:, c] * scale
    return rot, root_pos, translations


def is_cmu_bvh_names(names) -> bool:
    """True for the joint names of the CMU BVH conversion (cgspeed/Hahne), used to pick units and T-pose handling."""
    return CMU_BVH_MARKERS <= set(names)


def _rotation_columns(channels: list[list[str]]) -> tuple[list[int], list[int], list[int]]:
    """(rotation columns, root rotation columns, root position columns) of the motion table."""
    rot_cols, root_rot, root_pos = [], [], []
    col = 0
    for j, chans in enumerate(channels):
        for c in chans:
            if c.endswith("rotation"):
                rot_cols.append(col)
                if j == 0:
                    root_rot.append(col)
            elif j == 0 and c.endswith("position"):
                root_pos.append(col)
            col += 1
    return rot_cols, root_rot, root_pos


def _synthetic_lead_frames(table: np.ndarray, channels: list[list[str]]) -> int:
    """How many leading frames of a CMU conversion are synthetic: the T-pose (see
    :func:`_looks_like_tpose`), and after it an all-zero rest frame (every rotation 0, the root at
    the origin) that some conversions add. 0 when frame 0 is real capture."""
    T = table.shape[0]
    if T >= 3:
        rot_cols, _, root_pos = _rotation_columns(channels)
        zero_rest = np.all(table[1, rot_cols] == 0.0) and np.all(table[1, root_pos] == 0.0)
        if zero_rest and _looks_like_tpose(np.delete(table, 1, axis=0), channels):
            return 2
    return 1 if _looks_like_tpose(table, channels) else 0


def _looks_like_tpose(table: np.ndarray, channels: list[list[str]]) -> bool:
    """True when frame 0 is the synthetic T-pose of the CMU conversions.

    That frame has whole-degree rotation values (a hand-made pose: 0 except a few like ±21, ±16, ±8),
    a zero root rotation, and differs visibly from frame 1, while real capture has fractional values.
    """
    if table.shape[0] < 2:
        return False
    rot_cols, root_rot_cols, _ = _rotation_columns(channels)
    if not rot_cols:
        return False
    f0 = table[0, rot_cols]
    integral = np.all(np.abs(f0 - np.round(f0)) < 1e-6)
    root_zero = np.all(table[0, root_rot_cols] == 0.0)
    differs = np.max(np.abs(table[0, rot_cols] - table[1, rot_cols])) > 1.0
    frame1_integral = np.all(np.abs(table[1, rot_cols] - np.round(table[1, rot_cols])) < 1e-6)
    return bool(integral and root_zero and differs and not frame1_integral)
