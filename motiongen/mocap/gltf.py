"""Reading glTF 2.0 binary data: an accessor's elements from its bufferView and buffer (numpy only;
the document itself is a ``pygltflib.GLTF2`` the caller loaded).

Used by the rig loader, the rig body that crosses formats and the exporters' read-back: one reader.
Every offset, length, stride and index is checked against what it points into before a byte is read
(an accessor that claims more than its buffer holds raises :class:`~motiongen.errors.MotionFormatError`
naming the file, never reads past the data or returns a short array); sparse accessors are applied;
an external buffer must be a file inside the glTF's own folder.
"""

from __future__ import annotations

import base64
import binascii
import os
from pathlib import Path
from urllib.parse import unquote

import numpy as np

from motiongen.errors import MotionFormatError

COMPONENTS = {5120: np.int8, 5121: np.uint8, 5122: np.int16, 5123: np.uint16, 5125: np.uint32, 5126: np.float32}
WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}
_COLUMNS = {"MAT2": (2, 2), "MAT3": (3, 3), "MAT4": (4, 4)}
_SPARSE_INDEX = {5121, 5123, 5125}


def element_size(component_type: int, type_: str) -> int:
    """Bytes of one element as stored: matrix columns of 1- and 2-byte components start on 4-byte
    boundaries (glTF 2.0 §3.6.2.4), so a MAT3 of bytes takes 12 bytes, not 9."""
    size = np.dtype(COMPONENTS[component_type]).itemsize
    if type_ in _COLUMNS and size < 4:
        rows, cols = _COLUMNS[type_]
        return cols * (-(-rows * size // 4) * 4)
    return size * WIDTH[type_]


def data_uri_bytes(uri: str) -> bytes:
    """The bytes of a base64 ``data:`` URI (any media type); ValueError when it is not one."""
    head, sep, payload = uri.partition(",")
    if not sep or not head.startswith("data:") or not head.endswith(";base64"):
        raise ValueError("a data URI must be 'data:<media type>;base64,<data>'")
    try:
        return base64.b64decode(payload, validate=True)
    except (binascii.Error, ValueError):
        raise ValueError("the data URI's base64 payload is malformed") from None


def external_file(uri: str, folder: Path, what: str, source) -> Path:
    """The file a relative URI names inside ``folder`` (percent-decoded, symlinks followed); refuses
    absolute paths, URLs and anything that resolves outside ``folder``, naming ``source``."""
    name = unquote(uri)
    if "\x00" in name or not name.strip():
        raise MotionFormatError(f"{what}: {uri[:80]!r} is not a file name", source)
    scheme = name.split("/", 1)[0]
    if ":" in scheme or name.startswith(("/", "\\")) or os.path.isabs(name):
        raise MotionFormatError(f"{what}: {uri[:80]!r} is not a path relative to the file's folder; external data "
                                "must sit beside the file, inside its folder", source)
    base = Path(folder).resolve()
    try:
        target = (base / name).resolve()
    except (OSError, RuntimeError):
        raise MotionFormatError(f"{what}: cannot resolve {uri[:80]!r}", source) from None
    if target != base and base not in target.parents:
        raise MotionFormatError(f"{what}: {uri[:80]!r} points outside the file's folder ({base}); external data must "
                                "sit inside it", source)
    # the name as the system opens it (``missing/../x`` resolves above, but cannot be opened)
    if not target.is_file() or not (Path(folder) / name).is_file():
        raise MotionFormatError(f"{what}: {uri[:80]!r} is not a file next to it", source)
    return target


def _buffer_bytes(gltf, index: int, path: Path) -> bytes:
    if not 0 <= index < len(gltf.buffers or []):
        raise MotionFormatError(f"buffer {index} does not exist (the file has {len(gltf.buffers or [])})", path)
    buf = gltf.buffers[index]
    if buf.uri is None:
        blob = gltf.binary_blob()
        if blob is None or index != 0:
            raise MotionFormatError(f"buffer {index} has no uri and is not the binary chunk of a .glb", path)
        return blob
    if buf.uri.startswith("data:"):
        try:
            return data_uri_bytes(buf.uri)
        except ValueError as e:
            raise MotionFormatError(f"buffer {index}: {e}", path) from None
    folder = path.parent if path.suffix else path
    return external_file(buf.uri, folder, f"buffer {index}", path).read_bytes()


def _view_bytes(gltf, view_index: int, path: Path, buffers, what: str) -> tuple[bytes, int, int, int | None]:
    """(the buffer's bytes, the view's start, its length, its stride) after checking the view lies inside."""
    views = gltf.bufferViews or []
    if not isinstance(view_index, int) or not 0 <= view_index < len(views):
        raise MotionFormatError(f"{what}: bufferView {view_index} does not exist (the file has {len(views)})", path)
    view = views[view_index]
    if buffers is not None and view.buffer in buffers:
        data = buffers[view.buffer]
    else:
        data = _buffer_bytes(gltf, view.buffer, path)
        if buffers is not None:
            buffers[view.buffer] = data
    start, length = view.byteOffset or 0, view.byteLength
    if not isinstance(start, int) or not isinstance(length, int) or start < 0 or length < 0 or start + length > len(data):
        raise MotionFormatError(f"{what}: bufferView {view_index} (offset {start}, length {length}) runs past the end of "
                                f"buffer {view.buffer} ({len(data)} bytes)", path)
    return data, start, length, view.byteStride


def _strided(data: bytes, start: int, length: int, stride: int, offset: int, count: int, size: int, what: str,
             path) -> np.ndarray:
    """(count, size) bytes of ``count`` elements at ``offset`` inside a view of ``length`` bytes at ``start``."""
    if offset < 0 or count < 0 or stride < size or (count and offset + stride * (count - 1) + size > length):
        raise MotionFormatError(f"{what}: {count} elements of {size} bytes at offset {offset} (stride {stride}) do not fit "
                                f"in its bufferView of {length} bytes", path)
    if count == 0:
        return np.zeros((0, size), np.uint8)
    base = np.frombuffer(data, np.uint8, count=length, offset=start)
    return np.lib.stride_tricks.as_strided(base[offset:], shape=(count, size), strides=(stride, 1))


def gltf_accessor(gltf, index: int, path: str | os.PathLike = ".", buffers: dict | None = None) -> np.ndarray:
    """The data of accessor ``index`` as (count, width) (MAT4: (count, 16), column-major as stored).

    ``path``: the glTF file (external buffers are looked up in its folder). ``buffers``: an optional
    dict {buffer index: bytes} used as a cache of resolved buffers. Raises MotionFormatError naming
    ``path`` when the accessor, its bufferView or its buffer is malformed or too short.
    """
    path = Path(path)
    accessors = gltf.accessors or []
    if not isinstance(index, int) or not 0 <= index < len(accessors):
        raise MotionFormatError(f"accessor {index} does not exist (the file has {len(accessors)})", path)
    acc = accessors[index]
    what = f"accessor {index}"
    if acc.componentType not in COMPONENTS or acc.type not in WIDTH:
        raise MotionFormatError(f"{what}: unknown componentType {acc.componentType!r} or type {acc.type!r}", path)
    if not isinstance(acc.count, int) or acc.count < 1:
        raise MotionFormatError(f"{what}: count must be a positive integer, found {acc.count!r}", path)
    width = WIDTH[acc.type]
    dtype = np.dtype(COMPONENTS[acc.componentType]).newbyteorder("<")
    size = element_size(acc.componentType, acc.type)
    if acc.bufferView is None:
        out = np.zeros((acc.count, width), dtype)
    else:
        data, start, length, stride = _view_bytes(gltf, acc.bufferView, path, buffers, what)
        rows = _strided(data, start, length, stride or size, acc.byteOffset or 0, acc.count, size, what, path)
        out = _unpack(rows, acc.componentType, acc.type, dtype)
    if acc.sparse is not None:
        out = _apply_sparse(gltf, acc, out, path, buffers, what)
    return out


def _unpack(rows: np.ndarray, component_type: int, type_: str, dtype) -> np.ndarray:
    """(count, bytes per element) -> (count, width) values (matrix column padding dropped)."""
    count = rows.shape[0]
    itemsize = dtype.itemsize
    if type_ in _COLUMNS and itemsize < 4:
        r, c = _COLUMNS[type_]
        col_bytes = rows.shape[1] // c
        rows = np.ascontiguousarray(rows).reshape(count, c, col_bytes)[:, :, :r * itemsize]
    values = np.frombuffer(np.ascontiguousarray(rows).tobytes(), dtype).reshape(count, WIDTH[type_])
    return values.astype(dtype.newbyteorder("="))


def _apply_sparse(gltf, acc, out: np.ndarray, path: Path, buffers, what: str) -> np.ndarray:
    sp = acc.sparse
    count = sp.count
    if not isinstance(count, int) or not 1 <= count <= acc.count or sp.indices is None or sp.values is None:
        raise MotionFormatError(f"{what}: sparse needs a count from 1 to the accessor's {acc.count}, indices and values", path)
    if sp.indices.componentType not in _SPARSE_INDEX:
        raise MotionFormatError(f"{what}: sparse indices must be unsigned byte, short or int", path)
    idx_dtype = np.dtype(COMPONENTS[sp.indices.componentType]).newbyteorder("<")
    data, start, length, _ = _view_bytes(gltf, sp.indices.bufferView, path, buffers, what + " sparse indices")
    raw = _strided(data, start, length, idx_dtype.itemsize, sp.indices.byteOffset or 0, count, idx_dtype.itemsize,
                   what + " sparse indices", path)
    idx = np.frombuffer(np.ascontiguousarray(raw).tobytes(), idx_dtype).astype(np.int64)
    if idx.size and (idx.max() >= acc.count or np.any(np.diff(idx) <= 0)):
        raise MotionFormatError(f"{what}: sparse indices must increase strictly and stay below count {acc.count}", path)
    size = element_size(acc.componentType, acc.type)
    data, start, length, _ = _view_bytes(gltf, sp.values.bufferView, path, buffers, what + " sparse values")
    rows = _strided(data, start, length, size, sp.values.byteOffset or 0, count, size, what + " sparse values", path)
    out = np.array(out, copy=True)
    out[idx] = _unpack(rows, acc.componentType, acc.type, np.dtype(COMPONENTS[acc.componentType]).newbyteorder("<"))
    return out
