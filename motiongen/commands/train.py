"""``motiongen train {genmm,wgan-gp,vrnn}``: build or train a generator on a prepared dataset."""

from __future__ import annotations

from pathlib import Path

import click

from motiongen.registry import MODELS


@click.command(name="train")
@click.argument("model", type=click.Choice(list(MODELS)))
@click.option("--data", required=True, type=click.Path(exists=True, dir_okay=False, path_type=Path),
              help="Prepared dataset (.npz from `motiongen data prepare`).")
@click.option("--out", required=True, type=click.Path(file_okay=False, path_type=Path),
              help="Run folder: checkpoint.pt, model.pt, metrics.csv, loss.png.")
@click.option("--epochs", type=click.IntRange(min=1), default=None, help="Total epochs (default: the model's, 200 / 2000).")
@click.option("--batch-size", type=click.IntRange(min=1), default=None, help="Windows per batch (default: 100 / 1600).")
@click.option("--lr", type=float, default=None, help="Adam learning rate (default: 1e-4 / 1e-3).")
@click.option("--seed", type=click.IntRange(min=0), default=0, show_default=True, help="Seed of all training randomness.")
@click.option("--device", default="auto", show_default=True, help="auto, cpu or cuda[:k].")
@click.option("--checkpoint-every", type=click.IntRange(min=1), default=10, show_default=True,
              help="Write checkpoint.pt and model.pt every N epochs (and after the last).")
@click.option("--resume", is_flag=True, help="Continue the run in --out from its checkpoint.pt (exactly).")
@click.option("--config-override", "overrides", multiple=True, metavar="KEY=VALUE",
              help="Change a config value (JSON values: lr=3e-4, critic_channels=[32,64]); repeatable.")
@click.option("--threads", type=click.IntRange(min=1), default=None, help="torch CPU threads (default: torch's choice).")
@click.option("--progress/--no-progress", default=True, show_default=True, help="Show the progress bar.")
def command(model, data, out, epochs, batch_size, lr, seed, device, checkpoint_every, resume, overrides, threads, progress):
    """Train MODEL on DATA, writing checkpoints, metrics and loss curves to OUT.

    \b
    genmm has no network: "training" builds its exemplar bank (the training split retargeted onto
    the export skeleton, with foot-contact labels) in seconds and writes OUT/model.pt and
    OUT/bank.json; the epoch options do not apply to it.
    \b
    Each epoch is followed by validation on the dataset's validation split; metrics go to
    OUT/metrics.csv and OUT/loss.png. OUT/model.pt is the shippable checkpoint (load it with
    `motiongen sample OUT/model.pt`); OUT/checkpoint.pt adds optimizer and RNG states for --resume,
    which continues bit-exactly (pass a larger --epochs to train further).

    \b
    Examples:
      motiongen train genmm --data data/cmu30.npz --out runs/genmm
      motiongen train wgan-gp --data data/cmu30.npz --out runs/wgan-gp --threads 1
      motiongen train vrnn --data data/cmu30.npz --out runs/vrnn --epochs 2000
      motiongen train vrnn --data data/cmu30.npz --out runs/vrnn --resume --epochs 3000
    """
    from motiongen.models import train

    summary = train(model, data=data, out=out, epochs=epochs, batch_size=batch_size, lr=lr, seed=seed, device=device,
                    checkpoint_every=checkpoint_every, resume=resume, overrides=tuple(overrides), threads=threads,
                    progress=progress, log=lambda m: click.echo(m, err=True))
    final = ", ".join(f"{k}={v:.4g}" for k, v in summary["final"].items() if isinstance(v, float))
    if summary["model"] == summary["checkpoint"]:  # genmm: a bank, no training state
        click.echo(f"{model}: bank built in {summary['wall_s']:.1f} s; {final}")
        click.echo(f"wrote {summary['model']} (load it with `motiongen sample {summary['model']}`)")
        return
    click.echo(f"{model}: {summary['epochs']} epochs in {summary['wall_s']:.0f} s; {final}")
    click.echo(f"wrote {summary['model']} and {summary['checkpoint']}")
