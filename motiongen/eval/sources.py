"""Reading joint positions from any motion source, for previews and evaluation.

Sources: a samples file (``motiongen sample`` npz: ``positions`` (N,T,J,3)), a positions npz with
(T,J,3), a prepared dataset (``DATASET.npz:train`` / ``:val`` / ``:test`` -> its 120-frame windows),
a mocap file (``.bvh``, ``.amc``) and exported assets read back through their own libraries
(``.usda/.usdc/.usd/.usdz`` via pxr.UsdSkel, ``.gltf/.glb`` via pygltflib).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from motiongen.errors import MotionFormatError, ValidationError



@dataclass
class PositionSource:
    """Clips of world joint positions: positions (N, T, J, 3) meters, parents (J,), names, fps."""

    positions: np.ndarray
    parents: np.ndarray
    names: tuple[str, ...]
    fps: float
    label: str


def read_positions(source: str | Path) -> PositionSource:
    """Positions of any supported source; raises ValidationError / MotionFormatError naming it."""
    text = str(source)
    split = None
    if ".npz:" in text:
        text, split = text.rsplit(":", 1)
    path = Path(text)
    if not path.exists():
        raise ValidationError(f"{path}: no such file")
    ext = path.suffix.lower()
    if ext == ".npz":
        with np.load(path, allow_pickle=False) as z:
            files = set(z.files)
            if "trial_splits" in files:
                from motiongen.mocap.canonical import default_feature_skeleton
                from motiongen.represent.dataset import Dataset

                ds = Dataset(path)
                pos = ds.window_positions("w120", split or "test")
                skel = default_feature_skeleton()
                return PositionSource(pos.astype(np.float64), skel.parents, skel.names, ds.fps, f"{path.name}:{split or 'test'}")
            if "positions" not in files:
                raise ValidationError(f"{path}: expected an array 'positions' (N,T,J,3) or (T,J,3); found {sorted(files)}")
            pos = np.asarray(z["positions"], dtype=np.float64)
            fps = float(z["fps"]) if "fps" in files else 30.0
            if pos.ndim == 3:
                pos = pos[None]
            if pos.ndim != 4 or pos.shape[-1] != 3:
                raise ValidationError(f"{path}: 'positions' must be (N,T,J,3) or (T,J,3), got {pos.shape}")
            if "parents" in files:
                parents = np.asarray(z["parents"])
            else:
                from motiongen.mocap.canonical import default_feature_skeleton

                if pos.shape[2] != 19:
                    raise ValidationError(f"{path}: no 'parents' array and not the 19 feature joints")
                parents = default_feature_skeleton().parents
            names = tuple(str(n) for n in z["joint_names"]) if "joint_names" in files else tuple(f"j{i}" for i in range(pos.shape[2]))
            return PositionSource(pos, parents, names, fps, path.name)
    if ext in (".bvh", ".amc"):
        from motiongen.core import positions as fk
        from motiongen.mocap import load

        m = load(path)
        return PositionSource(fk(m)[None], m.skeleton.parents, m.skeleton.names, m.fps, path.name)
    from motiongen.registry import known_extensions, spec_for_extension

    spec = spec_for_extension(ext)  # an exported asset, read back through its format's own library
    if spec is not None:
        rb = spec.read(path)
        return PositionSource(rb.positions[None], rb.parents, rb.names, rb.fps, path.name)
    raise MotionFormatError(f"cannot preview {ext or 'a file without extension'}; expected .npz, .amc or an asset "
                            f"({', '.join(known_extensions())})", path)


def read_many(sources: list[str | Path]) -> PositionSource:
    """Several single-clip sources of the same skeleton as one multi-clip source (cut to the shortest)."""
    parts = [read_positions(s) for s in sources]
    if not parts:
        raise ValidationError("no sources to read")
    if len(parts) == 1:
        return parts[0]
    J = parts[0].positions.shape[2]
    if any(p.positions.shape[2] != J for p in parts):
        raise ValidationError("sources have different joint counts; preview them separately")
    T = min(p.positions.shape[1] for p in parts)
    pos = np.concatenate([p.positions[:, :T] for p in parts])
    return PositionSource(pos, parts[0].parents, parts[0].names, parts[0].fps, f"{len(parts)} files")


def write_preview(src: PositionSource, out: Path, *, max_clips=16, frames_per_strip=8, stride=2, title=None) -> Path:
    """Draw a source: ``.png`` a filmstrip grid, ``.gif``/``.mp4`` an animation."""
    out = Path(out)
    if out.suffix.lower() == ".png":
        from motiongen.eval.preview import filmstrip_grid

        filmstrip_grid(src.positions[:max_clips], src.parents, out, frames_per_strip=frames_per_strip, title=title)
    else:
        from motiongen.eval.animate import animate

        animate(src.positions, src.parents, out, fps=src.fps, max_clips=max_clips, stride=stride, title=title)
    return out


def preview_assets(paths: list[str | Path], out: str | Path, **options) -> Path:
    """Preview written assets (read back through their own libraries) as a PNG grid or animation."""
    src = read_many([str(p) for p in paths])
    write_preview(src, Path(out), **options)
    return Path(out)
