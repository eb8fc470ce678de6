"""``motiongen eval``: the evaluation table (and ``eval train-extractor``)."""

from __future__ import annotations

import time
from pathlib import Path

import click

from motiongen.registry import MODELS


@click.group(name="eval", invoke_without_command=True)
@click.option("--models", "models", multiple=True, default=tuple(MODELS), show_default=True,
              help="Models to evaluate (names or checkpoint paths); repeat the option.")
@click.option("--projection", type=click.Choice(["both", "on", "off"]), default="both", show_default=True,
              help="Generators that are not example-based: rows without and/or with projection onto real motion.")
@click.option("--data", type=click.Path(dir_okay=False, path_type=Path), default=Path("data/cmu30.npz"), show_default=True,
              help="Prepared dataset (motiongen data prepare) with the real train/test windows.")
@click.option("--n", default=1000, show_default=True, type=click.IntRange(10), help="Clips per model per repeat.")
@click.option("--repeats", default=10, show_default=True, type=click.IntRange(1), help="Repeats for the 95 % intervals.")
@click.option("--seed", default=0, show_default=True, help="Seed of the first repeat.")
@click.option("--out", type=click.Path(dir_okay=False, path_type=Path), default=None, help="Write the table (Markdown) here.")
@click.pass_context
def command(ctx, models, data, n, repeats, seed, projection, out):
    """Measure generated motion, as exported, against real CMU motion: FID, KID, precision/recall,
    diversity, APD, hand-crafted FID; jitter and jerk, foot skating, toe contact, penetration,
    floating, bone-length std, IK residual; distance to the training set, near copies and the
    longest run taken verbatim from one training trial.

    \b
    Example:
      motiongen eval --data data/cmu30.npz --n 1000 --repeats 10 --out EVALUATION.md
    """
    if ctx.invoked_subcommand is not None:
        return
    if not data.is_file():
        raise click.ClickException(f"{data} not found; create it with: motiongen data prepare --source CMU_FOLDER_OR_ZIP --out {data}")
    from motiongen.eval.evaluate import evaluate, table_markdown

    t0 = time.perf_counter()
    modes = {"both": (False, True), "on": (True,), "off": (False,)}[projection]
    rows, info = evaluate(list(models), data, n=n, repeats=repeats, seed=seed, projection=modes)
    table = table_markdown(rows)
    wall = time.perf_counter() - t0
    cmd = (f"motiongen eval --data {data} --n {n} --repeats {repeats} --seed {seed} --projection {projection}"
           + "".join(f" --models {m}" for m in models))
    text = (f"{table}\n\n_{cmd}_ — {info['test_windows']} real test windows (hop 15), {info['train_windows']} training windows, "
            f"near-copy threshold {info['copy_threshold_m']:.2f} m over {info['copy_windows']} retargeted training windows, "
            f"extractor sha256 {info['extractor_sha256'][:12]}, {wall:.0f} s.\n")
    click.echo(text)
    if out is not None:
        from motiongen.eval.report import write_table

        write_table(out, text)
        click.echo(f"wrote {out}")


@command.command("train-extractor")
@click.option("--data", required=True, type=click.Path(exists=True, dir_okay=False, path_type=Path), help="Prepared dataset with tags.")
@click.option("--out", type=click.Path(dir_okay=False, path_type=Path), default=Path("motiongen/weights/extractor.pt"), show_default=True)
@click.option("--epochs", default=60, show_default=True)
@click.option("--seed", default=0, show_default=True)
def train_extractor_cmd(data, out, epochs, seed):
    """Train the evaluation feature extractor (a tag classifier over 4-s windows)."""
    from motiongen.eval.extractor import ExtractorConfig, train_extractor

    last = train_extractor(data, out, ExtractorConfig(epochs=epochs, seed=seed))
    click.echo(f"wrote {out}: {last}")


@command.command("kinds")
@click.option("--data", type=click.Path(dir_okay=False, path_type=Path), default=Path("data/cmu30.npz"), show_default=True,
              help="Prepared dataset (motiongen data prepare).")
@click.option("--n", default=100, show_default=True, type=click.IntRange(10), help="Clips per kind.")
@click.option("--seed", default=0, show_default=True, help="Seed of the first clip.")
@click.option("--sequence", default="walk:4,run:4,jump:4", show_default=True, help="Sequence checked per segment (4 s each).")
@click.option("--out", type=click.Path(dir_okay=False, path_type=Path), default=None, help="Write the tables (Markdown) here.")
def kinds_cmd(data, n, seed, sequence, out):
    """Per kind (walk, run, jump, dance, boxing): genmm clips asked for that kind against the real held-out
    windows of the kind (hand-crafted FID vs the kind's Real row; the tag classifier's labels and
    confusion table), and a sequence's segments and transitions.

    \b
    Example:
      motiongen eval kinds --data data/cmu30.npz --n 100
    """
    if not data.is_file():
        raise click.ClickException(f"{data} not found; create it with: motiongen data prepare --source CMU_FOLDER_OR_ZIP --out {data}")
    from motiongen.eval.kinds import confusion_markdown, evaluate_kinds, kinds_markdown, sequence_check
    from motiongen.models import load

    t0 = time.perf_counter()
    rows, info, classifier = evaluate_kinds(data, n=n, seed=seed, log=click.echo)
    seq = sequence_check(load("genmm"), classifier, sequence, n=max(10, n // 2), seed=seed)
    acc = ", ".join(f"{a:.0%}" for a in seq["segment_accuracy"])
    text = (f"{kinds_markdown(rows)}\n\nConfusion (share of the generated 4-s clips, or of the real held-out takes in pieces of up to 4 s, by the classifier's label):\n\n{confusion_markdown(rows)}\n\n"
            f"Sequence `{seq['sequence']}`, {seq['n']} clips: segments labelled as requested {acc}; all in order "
            f"{seq['all_in_order']:.0%}; boundary frame change / the clip's 99th percentile: median {seq['boundary_ratio_median']:.2f}, "
            f"max {seq['boundary_ratio_max']:.2f}, over 1 at {seq['boundary_over_p99']:.0%} of boundaries.\n\n"
            f"_motiongen eval kinds --data {data} --n {n} --seed {seed}_ — kind classifier on {info['classifier_windows']} training windows, "
            f"{time.perf_counter() - t0:.0f} s.\n")
    click.echo(text)
    if out is not None:
        from motiongen.eval.report import write_table

        write_table(out, text, "motiongen eval kinds table")
        click.echo(f"wrote {out}")
