"""``motiongen data``: prepare training data, download the CMU database, inspect a dataset."""

from __future__ import annotations

import json
from pathlib import Path

import click


@click.group(name="data")
def command():
    """Prepare training data from CMU mocap (prepare, download, skeleton, info)."""


@command.command("prepare")
@click.option("--source", required=True, type=click.Path(exists=True, path_type=Path),
              help="CMU folder or zip archive (e.g. cmu-mocap.zip or CMU's allasfamc.zip).")
@click.option("--out", required=True, type=click.Path(dir_okay=False, path_type=Path), help="Dataset file to write (.npz).")
@click.option("--index", type=click.Path(exists=True, dir_okay=False, path_type=Path), default=None,
              help="Trial index (subset.tsv) with fps, descriptions and tags; found beside the source if omitted.")
@click.option("--mirror/--no-mirror", default=False, show_default=True, help="Add left-right mirrored copies of training trials.")
@click.option("--split-seed", default=0, show_default=True, help="Seed of the deterministic split.")
@click.option("--split-by", type=click.Choice(["trial", "subject"]), default="trial", show_default=True,
              help="Deal trials, or whole subjects (people), to train/val/test: 'subject' holds out people the models never saw.")
@click.option("--prefer", type=click.Choice(["amc", "bvh"]), default="amc", show_default=True,
              help="Format to read when a trial exists in both.")
@click.option("--limit", type=int, default=None, help="Read only the first N trials (for quick tries).")
def prepare_cmd(source, out, index, mirror, split_seed, split_by, prefer, limit):
    """Read every CMU trial, resample to 30 fps, encode the 58-D frame, cut windows, write one .npz.

    \b
    Splits train/val/test 80/10/10 by trial (never by window), cuts windows of 120 frames hop 60
    (WGAN-GP) and 128 hop 64 (VRNN), and fits the z-score normalizer on the training split.
    A file that fails to parse is reported and skipped.

    \b
    Example:
      motiongen data prepare --source ../shared/data/cmu/cmu-mocap.zip --out data/cmu30.npz
    """
    from motiongen.represent.dataset import prepare

    report = prepare(source, out, index=index, mirror=mirror, split_seed=split_seed, prefer=prefer, limit=limit, split_by=split_by)
    click.echo(report.summary())
    click.echo(f"wrote {out}")


@command.command("skeleton")
@click.option("--source", required=True, type=click.Path(exists=True, path_type=Path), help="CMU folder or zip archive.")
@click.option("--out", required=True, type=click.Path(dir_okay=False, path_type=Path), help="JSON file to write.")
def skeleton_cmd(source, out):
    """Compute the mean 23-joint export skeleton over the ASF subjects of a source."""
    import numpy as np

    from motiongen.mocap.asfamc import read_asf
    from motiongen.mocap.canonical import mean_export_skeleton
    from motiongen.mocap.sources import Source

    src = Source(source)
    asfs = sorted(m for m in src.members if m.lower().endswith(".asf"))
    if not asfs:
        raise click.ClickException(f"no .asf files in {source}")
    mean = mean_export_skeleton([read_asf(src.label(a), data=src.read(a)).skeleton for a in asfs])
    doc = {
        "about": "Mean 23-joint export skeleton (docs/architecture.md §4): rest offsets in meters averaged over the CMU subjects with ASF "
                 "skeletons (BVH-only subjects are left out: the BVH conversion zeroes the thorax and clavicle offsets). "
                 "Regenerate with: motiongen data skeleton --source ../shared/data/cmu/cmu-mocap.zip --out motiongen/mocap/mean_skeleton.json",
        "subjects": [Path(a).stem for a in asfs],
        "skeleton": {"names": list(mean.names), "parents": mean.parents.tolist(), "offsets": np.round(mean.offsets, 6).tolist()},
    }
    Path(out).write_text(json.dumps(doc, indent=1))
    click.echo(f"wrote {out} (mean of {len(asfs)} subjects)")


@command.command("info")
@click.argument("dataset", type=click.Path(exists=True, dir_okay=False, path_type=Path))
def info_cmd(dataset):
    """Print a prepared dataset's trials, frames and window counts per split."""
    import numpy as np

    from motiongen.represent.dataset import SPLIT_NAMES, WINDOW_SETTINGS, Dataset

    ds = Dataset(dataset)
    splits = ds["trial_splits"]
    click.echo(f"{dataset}: {len(splits)} trials at {ds.fps:g} fps, {ds['features'].shape[0]} frames")
    for s, name in enumerate(SPLIT_NAMES):
        click.echo(f"  {name:5s}: {int(np.sum(splits == s))} trials")
    for w, (length, hop) in WINDOW_SETTINGS.items():
        counts = [int(np.sum(ds[f'{w}_split'] == s)) for s in range(3)]
        click.echo(f"  windows {length} hop {hop}: " + ", ".join(f"{n} {c}" for n, c in zip(SPLIT_NAMES, counts)))


@command.command("download")
@click.option("--to", "dest", required=True, type=click.Path(file_okay=False, path_type=Path), help="Folder to download into.")
@click.option("--url", default=None, help="Archive URL (default: CMU's allasfamc.zip on mocap.cs.cmu.edu).")
@click.option("--sha256", default=None, help="Expected SHA-256 of the archive; verified after download.")
def download_cmd(dest, url, sha256):
    """Download the CMU database archive (resumable, verified, with a progress bar)."""
    from motiongen.mocap.download import CMU_ALLASFAMC_URL, download

    path = download(url or CMU_ALLASFAMC_URL, dest, sha256=sha256)
    click.echo(f"downloaded {path}")
    click.echo(f"next: motiongen data prepare --source {path} --out data/cmu30.npz")
