"""BVH writer, the counterpart of the BVH reader (``motiongen.mocap.bvh``).

Units: ``scale`` is meters per file unit. By default (``scale=None``) the file is written in
**centimeters** (0.01, the unit most BVH tools and data sets — MotionBuilder, LAFAN1, Mixamo
conversions — use and the reader's default for non-CMU files), except for skeletons with the CMU
conversion's joint names (which the reader recognises and reads in CMU units, 0.056444 m): those are
written in CMU units, so that every file we write reads back in meters with the reader's defaults.
Pass ``scale=`` to choose (``1.0`` for meters) and give the reader the same ``scale``. Angles are
degrees.

Layout:

* ``HIERARCHY``: one ``JOINT`` per skeleton joint in the skeleton's (depth-first compatible) order;
  ``OFFSET`` is the rest offset in file units (the root's is ``offsets[0]``, normally 0); the root
  has ``CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation``; every other joint
  ``CHANNELS 3 Zrotation Yrotation Xrotation``, or 6 channels with positions first when the Motion's
  ``joint_translations`` move it away from its rest offset in some frame. Each leaf gets an
  ``End Site``: the one the reader kept in ``motion.meta["end_sites"]`` (meters) when there is one,
  else along its bone (half the bone's length, at least 5 cm), since a BVH joint has no length of
  its own.
* ``MOTION``: ``Frames: T``, ``Frame Time: 1/fps`` seconds, one line per frame. The root's position
  channels hold its world position (absolute, not added to OFFSET); position channels of other
  joints hold their translation in the parent frame. Rotations are intrinsic ZYX Euler angles,
  ``R = Rz(rz) Ry(ry) Rx(rx)`` (docs/architecture.md §2), computed from the rotation matrices with
  :func:`motiongen.core.rotations.matrix_to_euler` and made continuous over time with
  :func:`~motiongen.core.rotations.unwrap_euler` (no ±180° jumps between frames).

BVH has no place for asset metadata; ``metadata`` is accepted and ignored. The document handed to
``on_document`` is a :class:`BVHDocument`.
"""

from __future__ import annotations

import io
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from motiongen.core import rotations as R
from motiongen.core.motion import Motion
from motiongen.core.skeleton import Skeleton
from motiongen.errors import ExportError, MotionFormatError

#: default length unit of written files: meters per file unit (centimeters).
DEFAULT_SCALE = 0.01
#: CMU's BVH unit (the reader's factor for files it recognises as CMU conversions).
# Joint names by which the BVH reader recognises a CMU conversion: one source, the reader's.
from motiongen.mocap.bvh import CMU_BVH_MARKERS as CMU_MARKERS  # noqa: E402
from motiongen.mocap.bvh import CMU_SCALE  # noqa: E402
ROOT_CHANNELS = ("Xposition", "Yposition", "Zposition", "Zrotation", "Yrotation", "Xrotation")
ROTATION_CHANNELS = ("Zrotation", "Yrotation", "Xrotation")
_NAME_OK = re.compile(r"^\S+$")


@dataclass
class BVHJoint:
    """One ``ROOT``/``JOINT`` of a BVH hierarchy (all lengths in file units).

    Attributes:
        name: joint name (no whitespace).
        parent: index of the parent joint in :attr:`BVHDocument.joints`; -1 for the root.
        offset: (3,) rest offset from the parent, file units.
        channels: channel names in file order, e.g. ``["Zrotation", "Yrotation", "Xrotation"]``.
        end_site: (3,) offset of the leaf's ``End Site`` in file units, or None for inner joints.
    """

    name: str
    parent: int
    offset: np.ndarray
    channels: list[str]
    end_site: np.ndarray | None = None


@dataclass
class BVHDocument:
    """A BVH file in memory: hierarchy, frame time and the channel values of every frame.

    Attributes:
        joints: the hierarchy, parents before children (depth-first order when written).
        frame_time: seconds per frame.
        frames: (T, C) float64, all channels of all joints in hierarchy order; positions in file
            units, rotations in degrees.
        scale: meters per file unit (not stored in the file; used to interpret it).
    """

    joints: list[BVHJoint]
    frame_time: float
    frames: np.ndarray
    scale: float = DEFAULT_SCALE
    comments: list[str] = field(default_factory=list)

    @property
    def num_channels(self) -> int:
        return sum(len(j.channels) for j in self.joints)

    def channel_slices(self) -> list[slice]:
        """The columns of :attr:`frames` that hold each joint's channels."""
        out, start = [], 0
        for j in self.joints:
            out.append(slice(start, start + len(j.channels)))
            start += len(j.channels)
        return out

    def to_text(self, *, decimals: int = 6) -> str:
        """The BVH text (LF line endings, tab indentation)."""
        frames = np.asarray(self.frames, dtype=np.float64)
        if frames.ndim != 2 or frames.shape[1] != self.num_channels:
            raise ExportError(f"BVH frames must have shape (T, {self.num_channels}), got {frames.shape}")
        if not np.all(np.isfinite(frames)):
            raise ExportError("BVH frames contain NaN or inf")
        children: dict[int, list[int]] = {i: [] for i in range(-1, len(self.joints))}
        for i, j in enumerate(self.joints):
            if i > 0 and not 0 <= j.parent < i:
                raise ExportError(f"BVH joint {j.name!r} must come after its parent")
            children[j.parent].append(i)
        if children[-1] != [0]:
            raise ExportError("a BVH hierarchy needs exactly one root, the first joint")
        order: list[int] = []  # depth-first order, the order the channels appear in the file
        out = io.StringIO()
        out.write("HIERARCHY\n")
        fmt = f"%.{decimals}f"

        def vec(v) -> str:
            return " ".join(fmt % x for x in np.asarray(v, dtype=np.float64))

        def write(i: int, depth: int) -> None:
            j = self.joints[i]
            if not _NAME_OK.match(j.name):
                raise ExportError(f"BVH joint names must not contain whitespace: {j.name!r}")
            pad = "\t" * depth
            order.append(i)
            out.write(f"{pad}{'ROOT' if i == 0 else 'JOINT'} {j.name}\n{pad}{{\n")
            out.write(f"{pad}\tOFFSET {vec(j.offset)}\n")
            out.write(f"{pad}\tCHANNELS {' '.join([str(len(j.channels))] + list(j.channels))}\n")
            for c in children[i]:
                write(c, depth + 1)
            if j.end_site is not None:
                out.write(f"{pad}\tEnd Site\n{pad}\t{{\n{pad}\t\tOFFSET {vec(j.end_site)}\n{pad}\t}}\n")
            out.write(f"{pad}}}\n")

        write(0, 0)
        slices = self.channel_slices()
        columns = np.concatenate([np.arange(slices[i].start, slices[i].stop) for i in order]).astype(np.int64)
        out.write(f"MOTION\nFrames: {frames.shape[0]}\nFrame Time: {self.frame_time:.10g}\n")
        np.savetxt(out, frames[:, columns] if columns.size else frames, fmt=fmt, delimiter=" ")
        return out.getvalue()

    @classmethod
    def parse(cls, text: str, *, scale: float = DEFAULT_SCALE, path: str | None = None) -> "BVHDocument":
        """A minimal BVH parser (the read-back of :meth:`to_text`; the full reader is motiongen.mocap).

        Joints come out in file (depth-first) order, so :attr:`frames` columns keep the file order.
        Raises MotionFormatError with the line number on malformed input.
        """
        lines = text.splitlines()
        tokens: list[tuple[str, int]] = []
        motion_line = None
        for n, line in enumerate(lines, 1):
            if line.strip().upper() == "MOTION":
                motion_line = n
                break
            tokens.extend((t, n) for t in line.split())
        if motion_line is None:
            raise MotionFormatError("no MOTION section", path)
        joints: list[BVHJoint] = []
        stack: list[int] = []
        k = 0

        def take(expect: str | None = None) -> tuple[str, int]:
            nonlocal k
            if k >= len(tokens):
                raise MotionFormatError("unexpected end of HIERARCHY", path, tokens[-1][1] if tokens else None)
            tok = tokens[k]
            k += 1
            if expect is not None and tok[0] != expect:
                raise MotionFormatError(f"expected {expect!r}, found {tok[0]!r}", path, tok[1])
            return tok

        def floats(count: int) -> np.ndarray:
            vals = []
            for _ in range(count):
                t, n = take()
                try:
                    vals.append(float(t))
                except ValueError:
                    raise MotionFormatError(f"expected a number, found {t!r}", path, n) from None
            return np.array(vals)

        take("HIERARCHY")
        while k < len(tokens):
            tok, n = take()
            if tok in ("ROOT", "JOINT"):
                name, _ = take()
                take("{")
                take("OFFSET")
                offset = floats(3)
                take("CHANNELS")
                count = int(take()[0])
                channels = [take()[0] for _ in range(count)]
                joints.append(BVHJoint(name, stack[-1] if stack else -1, offset, channels))
                stack.append(len(joints) - 1)
            elif tok == "End":
                take("Site")
                take("{")
                take("OFFSET")
                joints[stack[-1]].end_site = floats(3)
                take("}")
            elif tok == "}":
                if not stack:
                    raise MotionFormatError("unbalanced '}'", path, n)
                stack.pop()
            else:
                raise MotionFormatError(f"unexpected {tok!r} in HIERARCHY", path, n)
        rest = lines[motion_line:]
        try:
            num = int(rest[0].split(":")[1])
            frame_time = float(rest[1].split(":")[1])
        except (IndexError, ValueError):
            raise MotionFormatError("expected 'Frames: N' and 'Frame Time: t'", path, motion_line + 1) from None
        data = [ln.split() for ln in rest[2:2 + num] if ln.strip()]
        C = sum(len(j.channels) for j in joints)
        frames = np.array(data, dtype=np.float64).reshape(len(data), C) if data else np.zeros((0, C))
        if frames.shape[0] != num:
            raise MotionFormatError(f"header says {num} frames, found {frames.shape[0]}", path, motion_line + 1)
        return cls(joints, frame_time, frames, scale)


# --------------------------------------------------------------------------------------------------
# entry point


def gather(motion: Motion, *, mesh: Any = "default", metadata: dict | None = None, scale: float | None = None) -> "BVHDocument":
    """The BVH document of ``motion`` (``scale`` meters per file unit, None: :func:`default_scale`;
    ``mesh`` and ``metadata`` do not apply to BVH)."""
    return gather_document(motion, scale=scale)


def gather_rig(anim, *, metadata: dict) -> "BVHDocument":
    """A BVH rig's own hierarchy with this animation (a :class:`~motiongen.retarget.RigAnimation`): the file's
    OFFSETs, units and axes, and the animation's local channels as they are — a BVH joint's rotation is its local
    rotation, whatever pose the retargeting took as the rig's reference (the OFFSETs, or the first frame when they
    do not stand) and whatever turn it put above the root for a Z-up file (the root's translation and rotation are
    in the file's own frame). ``metadata`` does not apply to BVH."""
    import numpy as np

    from motiongen.core.motion import Motion
    from motiongen.core.skeleton import Skeleton

    rig = anim.rig
    root = int(np.nonzero(rig.parents < 0)[0][0])
    offsets = np.array(rig.doc.skeleton.offsets, dtype=np.float64)   # the file's own OFFSETs (meters)
    skeleton = Skeleton(rig.names, rig.parents, offsets)
    moving = [j for j in anim.moving if j != root]
    joint_t = None
    if moving:
        joint_t = np.broadcast_to(offsets, anim.translations.shape).copy()
        joint_t[:, moving] = anim.translations[:, moving]
    root_positions = anim.translations[:, root]   # the root position channels (they replace its OFFSET)
    motion = Motion(skeleton, anim.fps, R.make_continuous(R.normalize(anim.rotations), axis=0), root_positions, anim.name,
                    {}, joint_t)
    return gather_document(motion, scale=float(rig.doc.meta.get("scale_m_per_unit", 1.0)))


def write(doc: "BVHDocument", tmp: Path, path: Path) -> None:
    """Write the document's text into the temp file ``tmp`` for ``path``."""
    tmp.write_text(doc.to_text(), encoding="ascii", newline="\n")


# --------------------------------------------------------------------------------------------------
# gather


def default_scale(skeleton: Skeleton) -> float:
    """Meters per file unit written when no ``scale`` is given: CMU units for skeletons the reader
    recognises as CMU conversions (by joint names), else centimeters."""
    return CMU_SCALE if CMU_MARKERS <= set(gather_names(skeleton)) else DEFAULT_SCALE


def gather_document(motion: Motion, *, scale: float | None = None) -> BVHDocument:
    """The BVHDocument of ``motion`` in file units of ``scale`` meters (None: :func:`default_scale`)."""
    scale = default_scale(motion.skeleton) if scale is None else float(scale)
    if not np.isfinite(scale) or scale <= 0:
        raise ExportError(f"scale (meters per BVH unit) must be a positive number, got {scale}")
    skeleton = motion.skeleton
    moving = translated_joints(motion)
    joints = gather_hierarchy(skeleton, moving, scale, end_sites=motion.meta.get("end_sites"))
    frames = gather_frames(motion, joints, scale)
    return BVHDocument(joints, 1.0 / motion.fps, frames, scale)


def translated_joints(motion: Motion, tol: float = 1e-9) -> np.ndarray:
    """(J,) bool: the non-root joints whose ``joint_translations`` leave their rest offset (meters)."""
    J = motion.skeleton.num_joints
    if motion.joint_translations is None:
        return np.zeros(J, bool)
    dev = np.abs(motion.joint_translations - motion.skeleton.offsets[None]).max(axis=(0, 2))
    out = dev > tol
    out[0] = False
    return out


def gather_hierarchy(skeleton: Skeleton, translated: np.ndarray, scale: float,
                     end_sites: dict | None = None) -> list[BVHJoint]:
    """Joints with offsets in file units, channels and End Sites (leaves).

    ``end_sites`` maps joint names to End Site offsets in meters (the reader's ``meta["end_sites"]``).
    """
    names = gather_names(skeleton)
    end_sites = end_sites if isinstance(end_sites, dict) else {}
    joints = []
    for j in range(skeleton.num_joints):
        if j == 0:
            channels = list(ROOT_CHANNELS)
        elif translated[j]:
            channels = list(ROOT_CHANNELS)
        else:
            channels = list(ROTATION_CHANNELS)
        end = gather_end_site(skeleton, j, scale, end_sites.get(skeleton.names[j])) if not skeleton.children(j) else None
        joints.append(BVHJoint(names[j], int(skeleton.parents[j]), skeleton.offsets[j] / scale, channels, end))
    return joints


def gather_names(skeleton: Skeleton) -> list[str]:
    """Joint names with whitespace replaced by ``_`` (BVH names are single tokens), kept unique."""
    out: list[str] = []
    for name in skeleton.names:
        base = re.sub(r"\s+", "_", name.strip()) or "joint"
        candidate, n = base, 1
        while candidate in out:
            candidate, n = f"{base}_{n}", n + 1
        out.append(candidate)
    return out


def gather_end_site(skeleton: Skeleton, j: int, scale: float, known=None) -> np.ndarray:
    """End Site offset of leaf ``j`` in file units: ``known`` (meters) when given and valid, else
    along its bone, half the bone's length but at least 5 cm."""
    if known is not None:
        try:
            v = np.asarray(known, dtype=np.float64).reshape(3)
            if np.all(np.isfinite(v)):
                return v / scale
        except (TypeError, ValueError):
            pass
    offset = skeleton.offsets[j]
    length = float(np.linalg.norm(offset)) if j > 0 else 0.0
    direction = offset / length if length > 1e-9 else np.array([0.0, 1.0, 0.0])
    return direction * max(0.5 * length, 0.05) / scale


def gather_frames(motion: Motion, joints: list[BVHJoint], scale: float) -> np.ndarray:
    """(T, C) channel values: positions in file units, continuous ZYX Euler angles in degrees."""
    euler = gather_euler(motion)  # (T, J, 3) radians (rz, ry, rx)
    translations = motion.local_translations() / scale  # (T, J, 3) file units
    cols = []
    for j, joint in enumerate(joints):
        if len(joint.channels) == 6:
            cols.append(translations[:, j])
        cols.append(np.degrees(euler[:, j]))
    return np.concatenate(cols, axis=1)


def gather_euler(motion: Motion) -> np.ndarray:
    """(T, J, 3) intrinsic ZYX angles (rz, ry, rx), radians, continuous over time.

    Converted from the rotation matrices (not from the quaternions' components), then unwrapped so
    that consecutive frames differ by less than 180° per angle.
    """
    m = R.to_matrix(motion.rotations)
    return R.unwrap_euler(R.matrix_to_euler(m, "ZYX", intrinsic=True))


# --------------------------------------------------------------------------------------------------
# read-back (FK of a parsed document; the full reader lives in motiongen.mocap)


def document_world_positions(doc: BVHDocument) -> np.ndarray:
    """(T, J, 3) world joint positions in meters from a BVHDocument (any rotation channel order)."""
    from motiongen.core.kinematics import forward

    T, J = doc.frames.shape[0], len(doc.joints)
    rot = R.identity((T, J))
    tr = np.empty((T, J, 3))
    for j, (joint, sl) in enumerate(zip(doc.joints, doc.channel_slices())):
        values = doc.frames[:, sl]
        tr[:, j] = joint.offset
        pos_axes = [(k, c[0]) for k, c in enumerate(joint.channels) if c.endswith("position")]
        for k, axis in pos_axes:
            tr[:, j, "XYZ".index(axis.upper())] = values[:, k]
        rot_idx = [k for k, c in enumerate(joint.channels) if c.endswith("rotation")]
        if rot_idx:
            order = "".join(joint.channels[k][0].upper() for k in rot_idx)
            rot[:, j] = R.from_euler(np.radians(values[:, rot_idx]), order, intrinsic=True)
    parents = np.array([j.parent for j in doc.joints])
    return forward(parents, rot, tr * doc.scale)[1]
