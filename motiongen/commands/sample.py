"""``motiongen sample``: sample joint-position clips from a model, or interpolate between two seeds."""

from __future__ import annotations

from pathlib import Path

import click

from motiongen.commands._common import EXPLAIN_HELP, KIND_HELP, PROJECT_HELP, PROMPT_HELP


def write_samples_npz(path: Path, batch, **extra) -> Path:
    """positions (N, T, J, 3) m, fps, seeds, parents, joint_names, generator, checkpoint_sha256, contacts
    (N, T, 4) and hands (N, T, 2, 4) xyzw (LeftHand, RightHand local turns) when the generator gives them, ``loop_root_travel_m`` (N, 3) for loops and ``segments`` (JSON)
    for sequences (+ extra); atomic."""
    import numpy as np

    arrays = {
        "positions": batch.positions.astype(np.float32), "fps": np.array(batch.fps), "seeds": batch.seeds,
        "parents": batch.skeleton.parents, "joint_names": np.array(batch.skeleton.names),
        "offsets": batch.skeleton.offsets, "generator": np.array(batch.generator),
        "checkpoint_sha256": np.array(str(batch.meta.get("checkpoint_sha256") or "")),
    }
    if batch.contacts is not None:
        arrays["contacts"] = batch.contacts
    if batch.hands is not None:
        arrays["hands"] = batch.hands.astype(np.float32)
    if batch.meta.get("loop") and batch.meta.get("loop_root_travel_m") is not None:
        arrays["loop_root_travel_m"] = np.asarray(batch.meta["loop_root_travel_m"], dtype=np.float64)   # (N, 3) per cycle
    if batch.meta.get("segments"):
        import json

        arrays["segments"] = np.array(json.dumps(batch.meta["segments"]))
    arrays.update({k: np.asarray(v) for k, v in extra.items()})
    path = Path(path)
    from motiongen.fileio import atomic_output

    with atomic_output(path, suffix=".npz") as tmp:
        np.savez(tmp, **arrays)
    return path


@click.command(name="sample")
@click.argument("model_or_ckpt")
@click.option("--n", "n", type=click.IntRange(min=1), default=64, show_default=True, help="Number of clips.")
@click.option("--seconds", type=float, default=None,
              help="Clip length (30 fps); at most 600 s, as for export  [default: 4; a --sequence sets it; a --prompt's "
                   "parts share it].")
@click.option("--seed", type=click.IntRange(min=0), default=0, show_default=True, help="Clip i uses seed SEED + i.")
@click.option("--out", type=click.Path(dir_okay=False, path_type=Path), default=Path("samples.npz"), show_default=True,
              help="Output .npz (positions, fps, seeds, parents, joint_names, ...).")
@click.option("--preview", type=click.Path(dir_okay=False, path_type=Path), default=None, help="Also draw a filmstrip grid PNG.")
@click.option("--interpolate", "interp", type=click.IntRange(min=0), nargs=2, default=None, metavar="A B",
              help="Latent interpolation between the clips of seeds A and B (replaces --n/--seed).")
@click.option("--steps", type=click.IntRange(min=2), default=8, show_default=True, help="Clips of the interpolation (ends included).")
@click.option("--kind", "kinds", multiple=True, metavar="KIND",
              help=KIND_HELP)
@click.option("--sequence", default=None, metavar="TEXT", help="segments 'KIND:SECONDS', e.g. 'walk:4,run:6' (sets the length).")
@click.option("--prompt", default=None, metavar="TEXT", help=PROMPT_HELP)
@click.option("--explain", is_flag=True, help=EXPLAIN_HELP)
@click.option("--loop", is_flag=True, help="seamless cyclic clips (root travel per cycle in loop_root_travel_m).")
@click.option("--project/--no-project", default=True, show_default=True,
              help=PROJECT_HELP)
@click.option("--device", default="cpu", show_default=True, help="cpu, cuda[:k] or auto.")
def command(model_or_ckpt, n, seconds, seed, out, preview, interp, steps, kinds, sequence, prompt, explain, loop, project, device):
    """Sample clips from MODEL_OR_CKPT ("genmm", "wgan-gp", "vrnn" or a checkpoint path) into an .npz.

    \b
    Clips start at the origin facing +Z. With --interpolate A B the output holds --steps clips
    whose latents go linearly from seed A's to seed B's (wgan-gp: the 512-D uniform latent, at most
    one 4 s window; vrnn: the per-frame prior noise, variance-preserving); the ends equal the
    clips `--seed A --n 1` and `--seed B --n 1` sample. Interpolated clips have seed -1 in `seeds`
    and their mixing weights in `alphas`. genmm (example-based) has no latent space to interpolate.

    \b
    By default the seed models' clips are projected onto real motion (--project): the genmm
    matching starts from each clip, so the model directs the motion and captured patches give it
    its detail, contacts and feet; --no-project keeps the network's raw output.

    \b
    Examples:
      motiongen sample genmm --n 16 --seconds 4 --seed 0 --out samples.npz --preview grid.png
      motiongen sample genmm --kind dance --n 8 --out dance.npz
      motiongen sample genmm --sequence "walk:4,run:4" --n 4 --out seq.npz
      motiongen sample genmm --prompt "a character climbs stairs, then waves" --explain --n 4 --out stairs.npz
      motiongen sample genmm --kind walk --loop --seconds 3 --n 4 --out loops.npz
      motiongen sample vrnn --n 16 --seconds 4 --seed 0 --out samples.npz --preview grid.png
      motiongen sample wgan-gp --interpolate 3 7 --steps 8 --out interp.npz --preview interp.png
    """
    extra = {}
    if explain and (prompt is None or interp is not None):
        from motiongen.errors import JobError

        raise JobError("--explain: explains how a --prompt was read; give one (and no --interpolate)")
    if interp is not None:
        from motiongen.models import load

        gen = load(model_or_ckpt, device=device)
        a, b = interp
        batch = gen.interpolate_seeds(a, b, steps, 4.0 if seconds is None else seconds, device=device)
        extra = {"alphas": batch.meta["alphas"], "interpolate": [a, b]}
        labels = [f"{a}->{b} {t:.2f}" for t in batch.meta["alphas"]]
        title = f"{gen.name}: seed {a} -> seed {b}"
        name, sha = gen.name, gen.sha256
    else:
        from motiongen.clips import build_request, sample_batch
        from motiongen.commands._common import option_error
        from motiongen.schemas.job import AssetGroup

        with option_error():   # checked once, as a job's group is
            request = build_request(AssetGroup(model=model_or_ckpt, kind=list(kinds) or None, sequence=sequence, prompt=prompt,
                                               loop=loop, project=project, count=n, seed=seed, seconds=seconds), device=device)
        if explain:
            from motiongen.text import explain as explain_plan

            click.echo(explain_plan(request.plan))
        batch = sample_batch(request, [seed + i for i in range(n)])
        labels = [str(s) for s in batch.seeds]
        title = f"{request.generator}: seeds {seed}..{seed + n - 1}, {batch.num_frames / batch.fps:g} s" + \
            (" (projected)" if request.project else "")
        name, sha = request.generator, request.checkpoint_sha256
    write_samples_npz(out, batch, **extra)
    click.echo(f"wrote {out}: {len(batch)} clips x {batch.num_frames} frames at {batch.fps:g} fps ({name}, "
               f"checkpoint {str(sha)[:12]})")
    if preview is not None:
        from motiongen.eval.preview import filmstrip_grid

        filmstrip_grid(batch.positions, batch.skeleton.parents, preview, title=title, labels=labels)
        click.echo(f"wrote {preview}")
