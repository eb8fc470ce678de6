"""``motiongen gallery OUT_DIR``: write the offline review page of an output folder."""

from __future__ import annotations

from pathlib import Path

import click


@click.command(name="gallery")
@click.argument("out_dir", type=click.Path(exists=True, file_okay=False, path_type=Path))
@click.option("--title", default=None, help="Page title  [default: the folder's name and clip count].")
@click.option("--quiet", is_flag=True, help="No progress bar.")
def command(out_dir, title, quiet):
    """Write OUT_DIR/index.html: every clip of the folder's manifest as a playing tile.

    \b
    The page works offline, from file:// or any static server: three.js (0.182.0) and the
    viewer are copied into OUT_DIR/gallery/, and each clip's data travels in a script beside
    it (the glb's own bytes; USD and BVH clips as joint positions read back from the file).
    Tiles show name, model, kind, seed, length and the manifest's IK residual and foot skating;
    sort and filter them; click one for a large view with play/pause, scrubbing and the root's
    path. Mark clips "reject", save review.json, and remake them with new seeds:

    \b
      motiongen run job.yaml --gallery
      open out/index.html                      # review, then "save review.json"
      motiongen run job.yaml --redo review.json --gallery
    """
    from motiongen.gallery import write_gallery

    result = write_gallery(out_dir, title=title, progress=not quiet)
    click.echo(result.summary())
