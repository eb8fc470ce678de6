"""``motiongen run JOB``: run a batch job file."""

from __future__ import annotations

from pathlib import Path

import click


@click.command(name="run")
@click.argument("job_file", type=click.Path(exists=True, dir_okay=False, path_type=Path))
@click.option("--out", type=click.Path(file_okay=False, path_type=Path), default=None, help="Override the job's output folder.")
@click.option("--workers", default=1, show_default=True, type=click.IntRange(1, 256), help="Local worker processes.")
@click.option("--shard", default=None, metavar="I/N",
              help="Run only shard I of N, I 0-based (0..N-1); chunks are dealt round-robin, so shards differ by at most one chunk.")
@click.option("--executor", type=click.Choice(["local", "ray"]), default="local", show_default=True, help="Where chunks run.")
@click.option("--ray-address", default=None, help="Address of an existing Ray cluster (ray.init(address=...)).")
@click.option("--on-change", type=click.Choice(["redo", "refuse"]), default="redo", show_default=True,
              help="Assets the folder already holds that were made with other options (model, seconds, fps, mesh, IK, "
                   "projection, hooks, version): remake them, or stop before any work.")
@click.option("--redo", type=click.Path(exists=True, dir_okay=False, path_type=Path), default=None, metavar="REVIEW.JSON",
              help="Remake the clips rejected in the gallery's review.json with new seeds (the folder remembers them in "
                   "redo-seeds.json; the rejected files are removed).")
@click.option("--gallery", is_flag=True, help="Also write the review page OUT/index.html (see `motiongen gallery --help`).")
@click.option("--check", is_flag=True, help="Only validate the job (schema, paths, hooks) and print the plan.")
@click.option("--quiet", is_flag=True, help="No progress bar.")
def command(job_file, out, workers, shard, executor, ray_address, on_change, redo, gallery, check, quiet):
    """Run a YAML or JSON job file: several asset groups, formats, seeds, naming, IK options, hooks.

    \b
    The job is validated before any work (unknown keys, wrong types, paths that escape the
    output folder, hooks that do not import). See `motiongen schema job` for every field.
    Hooks run the code they name: run only job files you trust.

    \b
    Example job.yaml:
      output: out/
      assets:
        - group: walks
          model: genmm
          count: 100
          seconds: 6
          seed: 1000
          formats: [glb, usdz]
          name: "{group}/{model}_{index:04d}"
      hooks:
        before_export:
          - hook: examples.hooks:ground_feet

    
    Review loop:
      motiongen run job.yaml --gallery                      # then open out/index.html
      motiongen run job.yaml --redo review.json --gallery   # the rejected clips, new seeds
    """
    from motiongen.commands._common import interrupted_exit_code
    from motiongen.pipeline.hooks import load_hooks
    from motiongen.pipeline.plan import parse_shard, plan, resolve_rig_paths, select_shard
    from motiongen.pipeline.run import load_job, run_job

    job = load_job(job_file)
    base = job_file.parent
    if check:
        job = resolve_rig_paths(job, base)
        load_hooks(job.hooks)
        out_dir = out if out is not None else base / job.output
        chunks = select_shard(plan(job, out_dir), parse_shard(shard))
        n = sum(len(clip) for c in chunks for clip in c.assets)
        click.echo(f"{job_file}: valid; {len(chunks)} chunks, {n} assets -> {out_dir}")
        return
    summary = run_job(job, base_dir=base, out=out, shard=parse_shard(shard), workers=workers, executor=executor,
                      ray_address=ray_address, progress=not quiet, on_change=on_change, redo=redo)
    click.echo(summary.table())
    if summary.interrupted:
        raise SystemExit(interrupted_exit_code(summary.stop_signal))   # 130 for Ctrl-C, 143 for SIGTERM: rerun to resume
    if gallery:
        from motiongen.gallery import write_gallery

        click.echo(write_gallery(summary.out_dir, progress=not quiet).summary())
    if summary.failed:
        for f in summary.failed:
            click.echo(f"warning: {f}", err=True)
