"""Stick-figure filmstrips of joint positions (like the report's Figures 4 and 10), as one PNG grid.

Side view: the horizontal axis is world +Z (where a clip sampled from the origin faces at its first
frame), the vertical axis is +Y (up). Each clip is one strip of ``frames_per_strip`` evenly spaced
frames drawn left to right; each figure is drawn relative to its hips' Z so the figures do not
overlap, colours going from light (early) to dark (late). The ground (y = 0) is a thin line.
"""

from __future__ import annotations

import io
import math
from pathlib import Path

import numpy as np

from motiongen.errors import ValidationError

from motiongen.fileio import atomic_write_bytes  # noqa: E402

SPACING_M = 0.9


def _atomic_write(path: Path, data: bytes):
    atomic_write_bytes(path, data)


def filmstrip_grid(positions, parents, path, *, rows: int | None = None, frames_per_strip: int = 8,
                   title: str | None = None, labels: list[str] | None = None, dpi: int = 80) -> Path:
    """Draw clips (N, T, J, 3) meters as a grid of side-view filmstrips; writes ``path`` (PNG) atomically.

    ``parents`` (J,) is the joint hierarchy (-1 for the root, which is joint 0 and gives each figure's
    horizontal anchor). ``rows``: grid rows (default: about twice as many rows as columns);
    ``labels``: one caption per clip (e.g. its seed). Returns the path.
    """
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib.collections import LineCollection
    from matplotlib.figure import Figure

    P = np.asarray(positions, dtype=np.float64)
    if P.ndim == 3:
        P = P[None]
    if P.ndim != 4 or P.shape[-1] != 3 or P.shape[0] == 0 or P.shape[1] == 0:
        raise ValidationError(f"positions must have shape (N, T, J, 3), got {P.shape}")
    N, T, J, _ = P.shape
    par = np.asarray(parents, dtype=np.int64).reshape(-1)
    if par.shape != (J,) or par[0] != -1 or np.any(par[1:] < 0) or np.any(par[1:] >= np.arange(1, J)):
        raise ValidationError(f"parents must be ({J},) with parents[0] == -1 and parents[j] < j, got {par.tolist()}")
    if not np.all(np.isfinite(P)):
        raise ValidationError("positions contain NaN or inf")
    if frames_per_strip < 1:
        raise ValidationError("frames_per_strip must be >= 1")
    if labels is not None and len(labels) != N:
        raise ValidationError(f"labels must have {N} entries, got {len(labels)}")
    if rows is None:
        cols = max(1, math.ceil(math.sqrt(N / 2)))
        rows = math.ceil(N / cols)
    rows = max(1, min(int(rows), N))
    cols = math.ceil(N / rows)
    K = min(frames_per_strip, T)
    idx = np.unique(np.linspace(0, T - 1, K).round().astype(int))
    bones = [(j, int(par[j])) for j in range(1, J)]
    top = max(1.9, float(np.percentile(P[..., 1], 99.5)) + 0.1)
    bottom = min(-0.05, float(P[..., 1].min()) - 0.05)
    width = SPACING_M * len(idx)
    fig = Figure(figsize=(cols * max(2.4, 0.42 * len(idx)), rows * 1.05 + (0.4 if title else 0)), dpi=dpi)
    for n in range(N):
        ax = fig.add_subplot(rows, cols, n + 1)
        segs, colors = [], []
        for k, t in enumerate(idx):
            p = P[n, t]
            x = p[:, 2] - p[0, 2] + (k + 0.5) * SPACING_M
            shade = 0.75 - 0.6 * (k / max(1, len(idx) - 1))
            for j, q in bones:
                segs.append([(x[q], p[q, 1]), (x[j], p[j, 1])])
                colors.append((shade * 0.4, shade * 0.6, 0.35 + 0.5 * shade))
        ax.add_collection(LineCollection(segs, colors=colors, linewidths=1.1))
        ax.axhline(0.0, color="0.6", lw=0.6)
        ax.set_xlim(0, width)
        ax.set_ylim(bottom, top)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
        for s in ax.spines.values():
            s.set_visible(False)
        if labels is not None:
            ax.text(0.01, 0.98, str(labels[n]), transform=ax.transAxes, fontsize=6, va="top", color="0.3")
    if title:
        fig.suptitle(title, fontsize=10)
    fig.subplots_adjust(left=0.01, right=0.99, bottom=0.01, top=0.95 if title else 0.99, wspace=0.03, hspace=0.05)
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    path = Path(path)
    _atomic_write(path, buf.getvalue())
    return path
