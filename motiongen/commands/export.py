"""``motiongen export``: generate motions with the shipped model and write them as assets."""

from __future__ import annotations

from pathlib import Path

import click

from motiongen.commands._common import EXPLAIN_HELP, FORMAT_HELP, KIND_HELP, MODEL_HELP, PROJECT_HELP, PROMPT_HELP
from motiongen.core.length import MAX_CLIP_SECONDS  # stdlib only (--help imports neither torch nor pxr)
from motiongen.registry import CHOICES


@click.command(name="export")
@click.option("--format", "formats", type=click.Choice(list(CHOICES), case_sensitive=False), multiple=True, default=("usd",),
              show_default=True, help=FORMAT_HELP)
@click.option("--model", default="default", show_default=True, help=MODEL_HELP)
@click.option("--project/--no-project", default=True, show_default=True,
              help=PROJECT_HELP)
@click.option("--kind", "kinds", multiple=True, metavar="KIND",
              help=KIND_HELP)
@click.option("--sequence", default=None, metavar="TEXT",
              help="one clip of segments, 'KIND:SECONDS' comma-separated, e.g. 'walk:4,run:6,slow walk:2' "
                   "(the clip lasts their total; boundaries are in the asset and the manifest).")
@click.option("--prompt", default=None, metavar="TEXT", help=PROMPT_HELP)
@click.option("--explain", is_flag=True, help=EXPLAIN_HELP)
@click.option("--path", "path", default=None, metavar="PATH.json|STAGE.usda:/PRIM",
              help="Follow a root path: a JSON file {\"points\": [[x, z], ...], \"speed\": m/s (optional)} in metres on the "
                   "floor, or a curve in a USD stage (BasisCurves or any prim with points; the stage's units and up axis). "
                   "The clip starts at the first point facing the second; without --seconds it lasts what the kind's natural "
                   "pace needs, then stops; with --seconds it paces itself to arrive then.")
@click.option("--loop", is_flag=True, help="seamless cyclic clips (the last frame leads into the first).")
@click.option("--in-place", is_flag=True, help="With --loop: remove the root's travel (a treadmill cycle).")
@click.option("--rig", type=click.Path(exists=True, dir_okay=False), default=None,
              help="Put the motion on this character: a skinned glTF/glb, a UsdSkel USD file or a BVH. The assets get exactly "
                   "its skeleton (names, hierarchy, rest pose), and in its own format its mesh, skin and materials.")
@click.option("--rig-map", type=click.Path(exists=True, dir_okay=False), default=None,
              help="Map file for a rig whose joint names are not recognised (schema: motiongen schema rig-map).")
@click.option("--count", default=8, show_default=True, type=click.IntRange(1, 1_000_000), help="Number of clips.")
@click.option("--seconds", default=None, type=float,
              help=f"Length of each clip, up to {MAX_CLIP_SECONDS:g} s  [default: 4; a --sequence sets it; a --prompt's "
                   "parts share it].")
@click.option("--seed", default=0, show_default=True, type=click.IntRange(0), help="Seed of clip 0; clip i uses seed + i.")
@click.option("--out", default="motiongen-out", show_default=True, type=click.Path(file_okay=False, path_type=Path), help="Output folder.")
@click.option("--name", default="{model}_{seed}_{index:04d}", show_default=True, help="File name template (fields: model, seed, index, group, format).")
@click.option("--fps", default=30.0, show_default=True, type=click.FloatRange(0, 240, min_open=True), help="Frame rate of the assets.")
@click.option("--mesh/--no-mesh", default=True, show_default=True, help="Include the skinned body mesh.")
@click.option("--clean-feet/--no-clean-feet", default=True, show_default=True, help="Pin feet during ground contacts (removes foot skating).")
@click.option("--refine/--no-refine", default=False, show_default=True, help="Run the IK optimisation stage after the closed form.")
@click.option("--on-change", type=click.Choice(["redo", "refuse"]), default="redo", show_default=True,
              help="Assets the folder already holds that were made with other options (model, seconds, fps, mesh, IK, "
                   "projection, hooks, version): remake them, or stop before any work.")
@click.option("--overwrite", is_flag=True, help="Redo assets even if the folder already holds complete ones.")
@click.option("--workers", default=1, show_default=True, type=click.IntRange(1, 256), help="Local worker processes.")
@click.option("--shard", default=None, metavar="I/N",
              help="Run only shard I of N, I 0-based (0..N-1), for farm schedulers; chunks are dealt round-robin, so shards differ by at most one chunk.")
@click.option("--executor", type=click.Choice(["local", "ray"]), default="local", show_default=True, help="Where chunks run.")
@click.option("--ray-address", default=None, help="Address of an existing Ray cluster (with --executor ray).")
@click.option("--preview", type=click.Path(dir_okay=False, path_type=Path), default=None, help="Also write a PNG filmstrip grid of the clips.")
@click.option("--gallery", is_flag=True, help="Also write the review page OUT/index.html (see `motiongen gallery --help`).")
@click.option("--quiet", is_flag=True, help="No progress bar.")
def command(formats, model, kinds, sequence, prompt, explain, path, loop, in_place, rig, rig_map, project, count, seconds, seed, out, name, fps, mesh, clean_feet, refine, on_change, overwrite, workers, shard,
            executor, ray_address, preview, gallery, quiet):
    """Generate COUNT clips and write them as USD, glTF or BVH assets, with a manifest.

    \b
    The flow is sample -> IK -> export; every asset is validated-format output that
    usdview, Blender, game engines and three.js open directly. A rerun skips assets that are
    already complete (verified against manifest.json), so an interrupted batch resumes.

    \b
    Examples:
      motiongen export --format usd
      motiongen export --format glb --kind walk --kind run --count 40 --seconds 6
      motiongen export --format glb --kind walk --loop --seconds 3 --count 10   # seamless walk cycles
      motiongen export --format usd --sequence "walk:4,run:6,jump:2"
      motiongen export --format glb --prompt "a person walks slowly, then climbs stairs" --explain
      motiongen export --format glb --kind walk --rig hero.glb --count 20   # on the studio's character
      motiongen export --format glb --kind walk --path examples/paths/l_turn.json --count 4
      motiongen export --format usd --kind run --path layout.usda:/World/Paths/hero --seconds 4
      motiongen export --format glb --format usdz --count 64 --seconds 6 --seed 100 --out clips/
      motiongen export --format bvh --model wgan-gp --no-project   # the network's raw output
      motiongen export --format glb --count 2000 --shard 3/8     # one of 8 farm tasks
      motiongen export --format glb --count 24 --gallery         # and a review page, out/index.html
    """
    from motiongen.commands._common import explain_prompt, interrupted_exit_code, option_error
    from motiongen.pipeline.plan import parse_shard
    from motiongen.pipeline.run import run_job
    from motiongen.schemas.job import AssetGroup, IKOptions, Job

    with option_error():   # a bad value names its command-line option
        from motiongen.clips.paths import resolve_reference

        group = AssetGroup(model=model, kind=list(kinds) or None, sequence=sequence, prompt=prompt, loop=loop, in_place=in_place,
                           path=None if path is None else resolve_reference(path, "."),
                           rig=None if rig is None else str(Path(rig).resolve()),
                           rig_map=None if rig_map is None else str(Path(rig_map).resolve()),
                           project=project, count=count, seed=seed, formats=[f.lower() for f in formats], seconds=seconds,
                           name=name, fps=fps, mesh=mesh, ik=IKOptions(refine=refine, clean_feet=clean_feet))
        job = Job(output=str(out), assets=[group])
        if explain:
            explain_prompt(group)
        if group.rig is not None:   # the mapping, as convert prints it (loaded once: the run reuses it)
            from motiongen.commands._common import load_rig_target

            target = load_rig_target(group.rig, group.rig_map)
            click.echo(target.mapping.summary(target.rig))
        if overwrite:
            for p in Path(out).glob("manifest*.json"):
                p.unlink()
        summary = run_job(job, out=out, shard=parse_shard(shard), workers=workers, executor=executor, ray_address=ray_address,
                          progress=not quiet, on_change=on_change)
    click.echo(summary.table())
    if summary.interrupted:
        raise SystemExit(interrupted_exit_code(summary.stop_signal))   # 130 for Ctrl-C, 143 for SIGTERM: rerun to resume
    if preview is not None:
        _preview(summary, preview)
    if gallery:
        from motiongen.gallery import write_gallery

        click.echo(write_gallery(summary.out_dir, progress=not quiet).summary())


def _preview(summary, path: Path):
    from motiongen.eval.sources import preview_assets

    preview_assets([summary.out_dir / r.path for r in summary.written], path)
    click.echo(f"preview: {path}")
