"""Reading glTF 2.0 binary data: an accessor's elements from its bufferView and buffer (numpy only;
the document itself is a ``pygltflib.GLTF2`` the caller loaded).

Used by the rig loader, the rig body that crosses formats and the exporters' read-back: one reader.
"""

from __future__ import annotations

import base64
import os
from pathlib import Path

import numpy as np

_COMPONENTS = {5120: np.int8, 5121: np.uint8, 5122: np.int16, 5123: np.uint16, 5125: np.uint32, 5126: np.float32}
_WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}


def _buffer_bytes(gltf, index: int, path: Path) -> bytes:
    buf = gltf.buffers[index]
    if buf.uri is None:
        blob = gltf.binary_blob()
        if blob is None:
            raise ValueError(f"{path}: buffer {index} has no uri and the file has no binary chunk")
        return blob
    if buf.uri.startswith("data:"):
        return base64.b64decode(buf.uri.split(",", 1)[1])
    return (path.parent / buf.uri).read_bytes()


def gltf_accessor(gltf, index: int, path: str | os.PathLike = ".") -> np.ndarray:
    """The data of accessor ``index`` as (count, width) (MAT4: (count, 16), column-major as stored)."""
    acc = gltf.accessors[index]
    width = _WIDTH[acc.type]
    dtype = np.dtype(_COMPONENTS[acc.componentType])
    if acc.bufferView is None:
        return np.zeros((acc.count, width), dtype)
    view = gltf.bufferViews[acc.bufferView]
    data = _buffer_bytes(gltf, view.buffer, Path(path))
    start = (view.byteOffset or 0) + (acc.byteOffset or 0)
    stride = view.byteStride or dtype.itemsize * width
    rows = np.lib.stride_tricks.as_strided(
        np.frombuffer(data, np.uint8, offset=start), shape=(acc.count, dtype.itemsize * width), strides=(stride, 1))
    return np.frombuffer(rows.copy().tobytes(), dtype).reshape(acc.count, width)


