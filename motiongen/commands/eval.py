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
@click.option("--data", "datas", multiple=True, type=click.Path(dir_okay=False, path_type=Path), default=(Path("data/cmu30.npz"),),
              show_default=True, help="Prepared dataset (motiongen data prepare) with the real train and held-out windows; "
              "repeat it for one set of tables per dataset (e.g. the trial split and a --split-by subject one).")
@click.option("--held-out", "held_out", type=click.Choice(["auto", "test", "val+test"]), default="auto", show_default=True,
              help="The held-out splits: auto = val+test for a dataset split by subject (few test subjects), else test.")
@click.option("--holdout", "holdout_dir", type=click.Path(exists=True, file_okay=False, path_type=Path), default=None,
              help="A folder of your own mocap (.bvh, .amc, recursively) as the held-out set, against the (first) --data's "
                   "training split, instead of the dataset's held-out splits.")
@click.option("--kind", "kinds", multiple=True, help="Tables of clips asked for this kind against the real windows of the kind, "
              "instead of the overall ones (repeat it: one set per kind and dataset).")
@click.option("--n", default=1000, show_default=True, type=click.IntRange(10), help="Clips per model per repeat.")
@click.option("--repeats", default=10, show_default=True, type=click.IntRange(1), help="Repeats for the 95 % intervals.")
@click.option("--seed", default=0, show_default=True, help="Seed of the first repeat.")
@click.option("--out", type=click.Path(dir_okay=False, path_type=Path), default=None, help="Write the table (Markdown) here.")
@click.option("--marker", default="motiongen eval table", show_default=True,
              help="With --out: the tables go between the '<!-- MARKER: begin/end -->' lines of the file.")
@click.pass_context
def command(ctx, models, datas, held_out, holdout_dir, kinds, n, repeats, seed, projection, out, marker):
    """Measure generated motion, as exported, against real CMU motion: FID, KID, precision/recall,
    diversity, APD, hand-crafted and kinetic FID (and its ratio to the real floor); jitter and jerk, foot
    skating, toe contact, penetration, floating, bone-length std, IK residual, mean joint speed; distance to
    the training set, near copies and the longest run taken verbatim from one training trial.

    A dataset split by subject (data prepare --split-by subject) holds out people: its val and test
    subjects together by default, and an example-based model whose bank holds them is rebuilt from the
    dataset's training split first.

    \b
    Examples:
      motiongen eval --data data/cmu30.npz --n 1000 --repeats 10 --out EVALUATION.md
      motiongen eval --data data/cmu30.npz --data data/cmu30_subjects.npz --models genmm --n 300 --repeats 3
      motiongen eval --data data/cmu30.npz --holdout my_takes/ --models genmm
    """
    if ctx.invoked_subcommand is not None:
        return
    for data in datas:
        if not data.is_file():
            raise click.ClickException(f"{data} not found; create it with: motiongen data prepare --source CMU_FOLDER_OR_ZIP --out {data}")
    import tempfile

    from motiongen.errors import ValidationError
    from motiongen.eval.evaluate import acceptance_markdown, evaluate, table_markdown
    from motiongen.mocap.kinds import check_kinds

    try:
        kinds = check_kinds(list(kinds))
    except ValueError as e:
        raise click.BadParameter(str(e), param_hint="--kind") from None

    t_all = time.perf_counter()
    modes = {"both": (False, True), "on": (True,), "off": (False,)}[projection]
    plain = len(datas) == 1 and holdout_dir is None and not kinds and held_out == "auto"
    if holdout_dir is not None:     # the folder is the held-out set; the (first) dataset gives the training windows
        if kinds:
            raise click.BadParameter("a folder of takes carries no kinds; leave --kind out", param_hint="--holdout")
        runs = [(datas[0], holdout_dir, None)]
    elif kinds:
        runs = [(d, None, k) for d in datas for k in kinds]
    else:
        runs = [(d, None, None) for d in datas]
    parts = []
    references = {}
    with tempfile.TemporaryDirectory(prefix="motiongen-eval-banks-") as banks:
        for data, folder, kind in runs:
            t0 = time.perf_counter()
            key = (str(data), str(folder))
            try:
                rows, info = evaluate(list(models), data, n=n, repeats=repeats, seed=seed, projection=modes, held_out=held_out,
                                      holdout_dir=folder, kind=kind, log=click.echo, reference=references.get(key), workdir=banks)
            except ValidationError as e:
                if kind is None:
                    raise
                parts.append(f"#### {data}, kind {kind}: not measured ({e})\n")   # e.g. no held-out window of the kind
                continue
            references[key] = info["reference"]
            wall = time.perf_counter() - t0
            parts.append(_tables_text(rows, info, data, folder, kind, wall, plain, acceptance_markdown, table_markdown))
    cmd = ("motiongen eval" + "".join(f" --data {d}" for d in datas) + (f" --holdout {holdout_dir}" if holdout_dir else "")
           + "".join(f" --kind {k}" for k in kinds) + f" --n {n} --repeats {repeats} --seed {seed} --projection {projection}"
           + ("" if held_out == "auto" else f" --held-out {held_out}") + "".join(f" --models {m}" for m in models))
    text = "\n\n".join(parts) if plain else "\n\n".join(parts) + f"\n\n_{cmd}_ — {time.perf_counter() - t_all:.0f} s in all.\n"
    if plain:
        text = text.replace("_CMD_", f"_{cmd}_")
    click.echo(text)
    if out is not None:
        from motiongen.eval.report import write_table

        write_table(out, text, marker)
        click.echo(f"wrote {out}")


def _tables_text(rows, info, data, folder, kind, wall, plain, acceptance_markdown, table_markdown) -> str:
    """One dataset's (or folder's, or kind's) tables and caption."""
    table = table_markdown(rows)
    ref = info["reference"]
    if ref.threshold_source == "held-out":
        copy = f"near-copy threshold {ref.threshold_m:.2f} m (held-out windows' 5th percentile)"
    else:
        copy = (f"near-copy threshold {ref.threshold_m:.2f} m (training windows' leave-one-trial-out 5th percentile; the held-out "
                f"windows' own would be {ref.held_out_threshold_m:.2f} m)")
    caption = (f"{info['test_windows']} real held-out windows (hop 15), {info['train_windows']} training windows, "
               f"{copy} over {info['copy_windows']} retargeted training windows, "
               f"extractor sha256 {info['extractor_sha256'][:12]}, {wall:.0f} s.")
    notes = "".join(f" {x}." for x in info["notes"])
    if info["skipped"]:
        notes += f" Skipped {len(info['skipped'])} files: " + "; ".join(info["skipped"][:5]) + "."
    if plain:
        return f"{table}\n\n_CMD_ — {caption}{notes}\n"
    if folder is not None:
        title = f"Held out: the folder {folder} ({info['held_out_takes']} takes), against {data}'s training split"
    else:
        people = info["held_out_subjects"]
        title = (f"Split by {info['split_by']} ({data}) — held out: {info['held_out']} ({info['held_out_takes']} takes"
                 + (f", subjects {', '.join(people)}" if info["split_by"] == "subject" else "") + ")")
    if kind is not None:
        title += f" — clips asked for kind {kind}, real windows of the kind"
    few = " **Few windows for a 61-D Gaussian: read the FIDs as rough.**" if info["test_windows"] < 150 else ""
    return (f"#### {title}\n\n{table}\n\n**Acceptance (issue 23)**\n\n{acceptance_markdown(rows)}\n\n"
            f"_{caption}{notes}{few}_\n")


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
