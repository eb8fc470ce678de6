"""``motiongen preview``: stick-figure pictures of any motion source."""

from __future__ import annotations

from pathlib import Path

import click


@click.command(name="preview")
@click.argument("sources", nargs=-1, required=True)
@click.option("--out", required=True, type=click.Path(dir_okay=False, path_type=Path),
              help="Output: .png (filmstrip grid), .gif (animation) or .mp4 (animation; needs ffmpeg).")
@click.option("--max-clips", default=16, show_default=True, help="Draw at most this many clips.")
@click.option("--frames", "frames_per_strip", default=8, show_default=True, help="Frames per filmstrip (PNG).")
@click.option("--stride", default=2, show_default=True, help="Animate every k-th frame (GIF/MP4).")
@click.option("--title", default=None, help="Figure title.")
def command(sources, out, max_clips, frames_per_strip, stride, title):
    """Draw SOURCES (samples .npz, DATASET.npz:test, .bvh/.amc, exported .usd*/.glb/.gltf read back).

    \b
    Examples:
      motiongen preview samples.npz --out grid.png
      motiongen preview motiongen-out/*.glb --out clips.gif
      motiongen preview data/cmu30.npz:test --out real.png
    """
    from motiongen.eval.sources import read_many, write_preview

    src = read_many(list(sources))
    write_preview(src, out, max_clips=max_clips, frames_per_strip=frames_per_strip, stride=stride, title=title or src.label)
    click.echo(f"wrote {out} ({min(len(src.positions), max_clips)} clips of {src.positions.shape[1]} frames)")

