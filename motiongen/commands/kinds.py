"""``motiongen kinds``: the kinds of motion genmm can be asked for, with the minutes of data of each."""

from __future__ import annotations

import click


@click.command(name="kinds")
@click.option("--model", default="genmm", show_default=True, help="'genmm' (the shipped bank) or a genmm checkpoint path.")
def command(model):
    """List the kinds of motion (--kind on export, sample and in jobs), with how much of each the bank holds.

    \b
    Kinds group the CMU subset's tags (motiongen/mocap/kinds.py documents the mapping). A kind with
    under 30 s of motion is refused: its clips would be copies of its few takes. This is a keyword
    grouping of the dataset's tags, not a classifier.

    \b
    Example:
      motiongen kinds
      motiongen export --format glb --kind walk --kind run --count 40
    """
    import numpy as np

    from motiongen.mocap.kinds import KINDS, MIN_KIND_SECONDS, kinds_of
    from motiongen.models import load

    gen = load(model)
    tags = gen.meta.get("trial_tags") or []
    ids = gen.meta.get("trial_ids") or []
    lengths = np.diff(gen.net.offsets.cpu().numpy()) / gen.fps
    click.echo(f"{'kind':14s} {'minutes':>8s} {'takes':>6s}  tags -> takes (e.g.)")
    for kind, kind_tags in KINDS.items():
        sel = [i for i, t in enumerate(tags) if kind in kinds_of(t)]
        seconds = float(lengths[sel].sum()) if sel else 0.0
        note = "" if seconds >= MIN_KIND_SECONDS else "  (too little to generate from)"
        example = ", ".join(ids[i] for i in sel[:4]) + (" ..." if len(sel) > 4 else "")
        click.echo(f"{kind:14s} {seconds / 60:8.2f} {len(sel):6d}  {'+'.join(kind_tags)} -> {example}{note}")
