"""An FBX read by a reader that is not Blender: Assimp (Debian's ``assimp-utils``), through its command line.

``assimp export IN.fbx OUT.assjson`` writes Assimp's own scene (its FBX importer's node tree, node
transforms, animation channels in ticks, meshes and bones) as JSON; the joint world positions are then
the forward kinematics of that tree at every key, computed here (numpy), independently of Blender and of
motiongen's writers.
"""

from __future__ import annotations

import json
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path

import numpy as np


def assimp_command() -> str | None:
    return shutil.which("assimp")


@dataclass
class AssimpScene:
    names: list[str]               # every node, depth first
    parents: np.ndarray
    world: np.ndarray              # (T, N, 4, 4) at each key
    times: np.ndarray              # seconds
    fps: float                     # ticks per second
    meshes: list[dict]             # name, vertices (count), bones (names)
    metadata: dict

    def positions(self, names) -> np.ndarray:
        index = {n: i for i, n in enumerate(self.names)}
        return self.world[:, [index[n] for n in names]][..., :3, 3]


def _quat_wxyz_to_matrix(q):
    w, x, y, z = q / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def _at(keys, t, rotation=False):
    """Value of a key list [[time, value], ...] at time t (linear; quaternions normalised)."""
    times = np.array([k[0] for k in keys], dtype=np.float64)
    values = np.array([k[1] for k in keys], dtype=np.float64)
    i = int(np.searchsorted(times, t, side="right") - 1)
    if i < 0:
        return values[0]
    if i >= len(times) - 1:
        return values[-1]
    a = (t - times[i]) / max(times[i + 1] - times[i], 1e-12)
    v0, v1 = values[i], values[i + 1]
    if rotation and np.dot(v0, v1) < 0:
        v1 = -v1
    return (1 - a) * v0 + a * v1


def read(path: str | Path, workdir: str | Path) -> AssimpScene:
    exe = assimp_command()
    out = Path(workdir) / (Path(path).stem + ".assjson")
    proc = subprocess.run([exe, "export", str(path), str(out), "-fassjson"], capture_output=True, text=True, timeout=120)
    if proc.returncode != 0 or not out.is_file():
        raise RuntimeError(f"assimp could not read {path}: {proc.stdout[-500:]} {proc.stderr[-500:]}")
    doc = json.loads(out.read_text())
    names, parents, local = [], [], []

    def walk(node, parent):
        i = len(names)
        names.append(node["name"])
        parents.append(parent)
        local.append(np.array(node["transformation"], dtype=np.float64).reshape(4, 4))   # aiMatrix4x4: row-major
        for c in node.get("children", []):
            walk(c, i)

    walk(doc["rootnode"], -1)
    anims = doc.get("animations") or []
    channels, fps, times = {}, 0.0, np.zeros(1)
    if anims:
        a = anims[0]
        fps = float(a.get("tickspersecond") or 0.0)
        ticks = sorted({k[0] for ch in a["channels"] for kind in ("positionkeys", "rotationkeys", "scalingkeys")
                        for k in ch.get(kind, [])})
        times = np.array(ticks, dtype=np.float64)
        channels = {ch["name"]: ch for ch in a["channels"]}
    N = len(names)
    world = np.zeros((len(times), N, 4, 4))
    for k, t in enumerate(times):
        for i in range(N):
            m = local[i]
            ch = channels.get(names[i])
            if ch is not None:
                m = np.eye(4)
                s = _at(ch["scalingkeys"], t) if ch.get("scalingkeys") else np.ones(3)
                r = _quat_wxyz_to_matrix(_at(ch["rotationkeys"], t, rotation=True)) if ch.get("rotationkeys") else np.eye(3)
                m[:3, :3] = r * s[None, :]
                m[:3, 3] = _at(ch["positionkeys"], t) if ch.get("positionkeys") else local[i][:3, 3]
            world[k, i] = m if parents[i] < 0 else world[k, parents[i]] @ m
    meshes = [{"name": m.get("name"), "vertices": len(m.get("vertices", [])) // 3,
               "bones": [b["name"] for b in m.get("bones", [])]} for m in doc.get("meshes", [])]
    return AssimpScene(names, np.array(parents), world, times / fps if fps else times, fps, meshes,
                       doc.get("__metadata__") or {})
