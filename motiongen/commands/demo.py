"""``motiongen demo``: the main job on the shipped default model, checked by the official validators."""

from __future__ import annotations

from pathlib import Path

import click


@click.command(name="demo")
@click.option("--out", default="demo-out", show_default=True, type=click.Path(file_okay=False, path_type=Path), help="Output folder.")
@click.option("--count", default=8, show_default=True, type=click.IntRange(1, 1000), help="Clips per format.")
@click.option("--seconds", default=4.0, show_default=True, type=click.FloatRange(0, 60, min_open=True), help="Clip length.")
@click.option("--seed", default=0, show_default=True, type=click.IntRange(0), help="Seed of the first clip.")
def command(out, count, seconds, seed):
    """Generate clips with the shipped model as USD and glb, validate them, and draw a preview.

    \b
    Equivalent to:
      motiongen export --format usd --out demo-out/usd
      motiongen export --format glb --out demo-out/glb
    followed by usd-core's UsdValidation validators, the Khronos glTF validator,
    `motiongen preview` and `motiongen gallery demo-out/glb` (the review page).
    """
    from motiongen.pipeline.run import run_job
    from motiongen.pipeline.validate import gltf_validator_dir, validate_gltf, validate_usd
    from motiongen.schemas.job import AssetGroup, Job

    results = {}
    for fmt in ("usd", "glb"):
        job = Job(output=str(out / fmt), assets=[AssetGroup(count=count, seconds=seconds, seed=seed, formats=[fmt])])
        click.echo(f"== motiongen export --format {fmt} --count {count} --seconds {seconds:g} --seed {seed} --out {out / fmt}")
        summary = run_job(job, out=out / fmt, progress=True)
        click.echo(summary.table())
        results[fmt] = [summary.out_dir / r.path for r in sorted(summary.written, key=lambda r: r.index)] or \
            sorted((out / fmt).glob(f"*.{fmt}"))
    usd_problems = {str(p): validate_usd(p) for p in results["usd"]}
    n_bad = sum(1 for v in usd_problems.values() if v)
    click.echo(f"USD validators (pxr.UsdValidation): {len(usd_problems) - n_bad}/{len(usd_problems)} files clean")
    for p, issues in usd_problems.items():
        for i in issues:
            click.echo(f"  {p}: {i}")
    if gltf_validator_dir() is None:
        click.echo("Khronos glTF validator: not installed (npm install gltf-validator), skipped")
        gltf_bad = 0
    else:
        report = validate_gltf(results["glb"])
        gltf_bad = sum(1 for r in report.values() if r["errors"] or r["warnings"])
        click.echo(f"Khronos glTF validator: {len(report) - gltf_bad}/{len(report)} files with 0 errors, 0 warnings")
        for p, r in report.items():
            for m in r["messages"]:
                click.echo(f"  {p}: {m}")
    try:
        from motiongen.eval.sources import preview_assets

        preview = out / "preview.png"
        preview_assets(results["glb"], preview)
        click.echo(f"preview: {preview}")
    except ImportError:
        pass
    from motiongen.gallery import write_gallery

    gallery = write_gallery(out / "glb")
    click.echo(f"review page (offline; motiongen gallery): {gallery.page}")
    if n_bad or gltf_bad:
        raise click.ClickException("some assets did not validate (see above)")
    click.echo(f"done: open {results['usd'][0]} in usdview or Blender, {results['glb'][0]} in any glTF viewer, "
               f"{gallery.page} in a browser")
