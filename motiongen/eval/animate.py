"""Animated stick-figure previews (GIF always, MP4 where ffmpeg is installed), with floor grid and trajectory.

The figure draws each clip in 3-D (matplotlib, Agg backend) from a fixed three-quarter view: bones
as lines, a floor grid at y = 0 and the root's trajectory projected on the floor. Axes: +Y up.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np

from motiongen.errors import ValidationError


def _axes_limits(p: np.ndarray, margin: float = 0.3):
    lo = p.reshape(-1, 3).min(axis=0) - margin
    hi = p.reshape(-1, 3).max(axis=0) + margin
    span = float(np.max(hi - lo))
    mid = (lo + hi) / 2
    return mid, span


def animate(positions: np.ndarray, parents, path: str | Path, *, fps: float = 30.0, columns: int | None = None,
            size_px: int = 240, max_clips: int = 16, stride: int = 1, title: str | None = None) -> Path:
    """Write an animation of clips ``positions (N, T, J, 3)`` (meters, +Y up) to ``.gif`` or ``.mp4``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib import animation

    path = Path(path)
    ext = path.suffix.lower()
    if ext not in (".gif", ".mp4"):
        raise ValidationError(f"{path}: animated previews are .gif or .mp4")
    if ext == ".mp4" and shutil.which("ffmpeg") is None:
        raise ValidationError(f"{path}: MP4 needs ffmpeg on PATH (apt-get install ffmpeg); write a .gif instead")
    p = np.asarray(positions, dtype=np.float64)
    if p.ndim == 3:
        p = p[None]
    p = p[:max_clips, ::stride]
    N, T, J, _ = p.shape
    parents = np.asarray(parents)
    cols = columns or int(np.ceil(np.sqrt(N)))
    rows = int(np.ceil(N / cols))
    dpi = 80
    fig = plt.figure(figsize=(cols * size_px / dpi, rows * size_px / dpi), dpi=dpi)
    lines, trails = [], []
    for i in range(N):
        ax = fig.add_subplot(rows, cols, i + 1, projection="3d")
        clip = p[i]
        mid, span = _axes_limits(clip)
        # Display axes: x -> x, z -> depth, y (up) -> vertical.
        ax.set_xlim(mid[0] - span / 2, mid[0] + span / 2)
        ax.set_ylim(mid[2] - span / 2, mid[2] + span / 2)
        ax.set_zlim(0, span)
        ax.view_init(elev=15, azim=-60)
        ax.set_axis_off()
        g = np.linspace(-span / 2, span / 2, 7)
        for v in g:
            ax.plot([mid[0] + v] * 2, [mid[2] - span / 2, mid[2] + span / 2], [0, 0], color="0.85", lw=0.6)
            ax.plot([mid[0] - span / 2, mid[0] + span / 2], [mid[2] + v] * 2, [0, 0], color="0.85", lw=0.6)
        ax.plot(clip[:, 0, 0], clip[:, 0, 2], np.zeros(T), color="tab:orange", lw=1.0)
        bone_lines = [ax.plot([], [], [], color="tab:blue", lw=2)[0] for _ in range(J - 1)]
        lines.append((bone_lines, clip))
        trails.append(ax)
    if title:
        fig.suptitle(title)

    def draw(t):
        artists = []
        for bone_lines, clip in lines:
            for k, j in enumerate(range(1, J)):
                a, b = clip[t, j], clip[t, parents[j]]
                bone_lines[k].set_data_3d([a[0], b[0]], [a[2], b[2]], [a[1], b[1]])
                artists.append(bone_lines[k])
        return artists

    anim = animation.FuncAnimation(fig, draw, frames=T, interval=1000 * stride / fps, blit=False)
    from motiongen.fileio import atomic_output

    try:
        writer = animation.PillowWriter(fps=fps / stride) if ext == ".gif" else animation.FFMpegWriter(fps=fps / stride)
        with atomic_output(path, suffix=ext) as tmp:
            anim.save(tmp, writer=writer)
    finally:
        plt.close(fig)
    return path
