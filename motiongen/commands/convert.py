"""``motiongen convert IN OUT``: any mocap file (BVH, ASF/AMC) to USD, glTF or BVH."""

from __future__ import annotations

from pathlib import Path

import click

from motiongen.errors import MotiongenError
from motiongen.registry import CHOICES


@click.command(name="convert")
@click.argument("source", metavar="IN", type=click.Path(exists=True, dir_okay=False, path_type=Path))
@click.argument("dest", metavar="OUT", type=click.Path(dir_okay=False, path_type=Path))
@click.option("--fps", type=click.FloatRange(0, 1000, min_open=True), default=None,
              help="Frame rate of the written asset (resampled with slerp); default: the source's.")
@click.option("--source-fps", type=click.FloatRange(0, 1000, min_open=True), default=None,
              help="True capture rate of IN when its header is wrong or absent (AMC default 120).")
@click.option("--start", type=click.IntRange(0), default=0, show_default=True,
              help="First source frame to keep (0-based, after a dropped CMU T-pose frame).")
@click.option("--end", type=click.IntRange(1), default=None,
              help="One past the last source frame to keep (exclusive, like a Python slice); default: all.")
@click.option("--scale", type=click.FloatRange(0, None, min_open=True), default=None,
              help="Meters per unit of IN. Default: CMU files (ASF units, the CMU BVH conversion) are "
                   "recognised and scaled by 0.056444; other BVH files are read as centimeters.")
@click.option("--asf", "--skeleton", "asf", type=click.Path(exists=True, dir_okay=False, path_type=Path), default=None,
              help="Skeleton file (.asf) of an AMC motion (default: the sibling <subject>.asf); --skeleton is the same option.")
@click.option("--format", "fmt", type=click.Choice(list(CHOICES), case_sensitive=False), default=None,
              help="Output format; default: from OUT's extension.")
@click.option("--bvh-scale", type=click.FloatRange(0, None, min_open=True), default=None,
              help="Meters per unit of a BVH OUT (default: centimeters, CMU units for CMU skeletons).")
@click.option("--canonical", is_flag=True,
              help="Retarget a CMU motion onto the 23-joint export skeleton by IK (needs motiongen.ik).")
@click.option("--rig", type=click.Path(exists=True, dir_okay=False, path_type=Path), default=None,
              help="Put the motion on this character: a skinned glTF/glb, a UsdSkel USD file or a BVH; OUT gets exactly "
                   "its skeleton (and, in its own format, its mesh and materials). IN may be any humanoid take: a CMU file, a BVH of "
                   "another convention (Mixamo, Biovision, MotionBuilder, Rigify, Z-up files...) or an animated glTF/USD character.")
@click.option("--rig-map", type=click.Path(exists=True, dir_okay=False, path_type=Path), default=None,
              help="Map file for a rig whose joint names are not recognised (schema: motiongen schema rig-map).")
@click.option("--no-mesh", is_flag=True, help="Write the skeleton without the skinned body mesh.")
@click.option("--overwrite", is_flag=True, help="Replace OUT if it exists.")
def command(source, dest, fps, source_fps, start, end, scale, asf, fmt, bvh_scale, canonical, rig, rig_map, no_mesh, overwrite):
    """Convert the mocap file IN (.bvh, or .amc with its .asf) to OUT (.usda/.usdc/.usd/.usdz,
    .gltf/.glb or .bvh).

    \b
    Frames are cut (--start/--end, in source frames) before resampling (--fps).
    The asset is in meters, +Y up, with the source's joint names and hierarchy
    (or the 23-joint export skeleton with --canonical).

    \b
    Examples:
      motiongen convert 02_03.bvh 02_03.usda
      motiongen convert 02_03.amc walk.glb --fps 30 --start 120 --end 600
      motiongen convert take.bvh take.usdz --scale 0.01 --no-mesh
      motiongen convert 02_03.bvh hero_run.glb --rig hero.glb        # real mocap on the studio's character
      motiongen convert studio_take.bvh hero.glb --rig hero.glb     # any humanoid BVH convention
      motiongen convert bought_clip.glb hero.usda --rig hero.usda   # a character's own animation onto another
    """
    from motiongen.exporters import export, format_for_path, get_format

    spec = get_format(fmt) if fmt else format_for_path(dest)  # fail on a bad OUT before reading IN
    if not overwrite and dest.exists():
        raise MotiongenError(f"{dest} already exists; pass --overwrite to replace it")
    if end is not None and end <= start:
        raise click.BadParameter(f"--end ({end}) must be greater than --start ({start})", param_hint="--end")

    animated_rig = source.suffix.lower() in (".glb", ".gltf", ".usd", ".usda", ".usdc", ".usdz", ".fbx")
    if animated_rig and not (canonical or rig is not None):
        raise click.BadParameter(f"{source.name} is an animated character: give --rig (or --canonical) to convert its motion",
                                 param_hint="IN")
    facts = {}
    if animated_rig:
        from motiongen.clips.takes import source_motion

        motion, facts = source_motion(source)   # any humanoid take: mapped as a rig, solved onto the export skeleton
    else:
        motion = _load(source, fps=source_fps, scale=scale, asf=asf)
    n = motion.num_frames
    stop = n if end is None else end
    if start >= n or stop > n:
        raise MotiongenError(f"frames {start}:{stop} are outside {source.name}, which has {n} frames (0:{n})")
    if start > 0 or stop < n:
        motion = motion.slice(start, stop)
    if fps is not None and abs(fps - motion.fps) > 1e-9:
        motion = _resample(motion, fps)
    if rig_map is not None and rig is None:
        raise click.BadParameter("--rig-map needs --rig", param_hint="--rig-map")
    target = None
    if rig is not None:
        from motiongen.commands._common import load_rig_target

        target = load_rig_target(rig, rig_map)   # an unmappable rig fails before the motion is converted
        click.echo(target.mapping.summary(target.rig))
    if (canonical or rig is not None) and not animated_rig:
        from motiongen.mocap.canonical import is_cmu_skeleton

        if is_cmu_skeleton(motion.skeleton):
            motion = _canonical(motion)      # CMU: exact, no IK residual
        else:                                 # any other humanoid convention: mapped as a rig, solved by IK
            from motiongen.clips.takes import source_motion

            motion, facts = source_motion(source)
            if start > 0 or stop < n:
                motion = motion.slice(start, stop)
            if fps is not None and abs(fps - motion.fps) > 1e-9:
                motion = _resample(motion, fps)
    if facts:
        click.echo(f"source {source.name}: mapped by names ({', '.join(f'{c}={n}' for c, n in facts['source_mapping'].items())}); "
                   f"solved onto the export skeleton (IK max {facts['ik_max_m'] * 1000:.0f} mm)")
    if target is not None:
        from motiongen.exporters.rig import what_is_written
        from motiongen.retarget import retarget

        anim = retarget(motion, target.rig, target.mapping)
        path = export(anim, dest, format=spec.name, metadata={"source_file": str(source), "source_frames": f"{start}:{stop}"},
                      overwrite=overwrite)
        click.echo(f"wrote {path}: {anim.num_frames} frames at {anim.fps:g} fps on {target.rig.num_joints} joints of {rig.name}, "
                   f"{what_is_written(target.rig, path)}")
        return

    options = {}
    if spec.name == "bvh":
        options["scale"] = bvh_scale
    elif bvh_scale is not None:
        raise click.BadParameter("--bvh-scale applies only to BVH output", param_hint="--bvh-scale")
    metadata = {
        "source_file": str(source),
        "source_units": f"{motion.meta.get('scale_m_per_unit', scale or 1.0):g} m per unit",
        "source_frames": f"{start}:{stop}",
    }
    path = export(motion, dest, format=spec.name, mesh=None if no_mesh else "default", overwrite=overwrite,
                  metadata=metadata, **options)
    click.echo(f"wrote {path} ({spec.name}): {motion.num_frames} frames at {motion.fps:g} fps, "
               f"{motion.skeleton.num_joints} joints")


def _load(source: Path, *, fps, scale, asf):
    try:
        from motiongen.mocap import load
    except ImportError as e:  # pragma: no cover - the readers ship with motiongen
        raise MotiongenError(f"reading mocap files needs motiongen.mocap ({e})") from None
    return load(source, fps=fps, asf=asf, scale=scale)


def _resample(motion, fps: float):
    try:
        from motiongen.mocap.resample import resample
    except ImportError:
        raise MotiongenError(
            f"--fps {fps:g} differs from the source's {motion.fps:g} fps and resampling (motiongen.mocap.resample) "
            "is not available in this build; leave --fps out to keep the source rate"
        ) from None
    return resample(motion, fps)


def _canonical(motion):
    """The motion on its subject's 23-joint export skeleton (docs/architecture.md §4).

    Uses ``motiongen.ik.reference.export_motion``: each export joint keeps its world rotation from the
    full CMU skeleton (the dropped joints carry no DOF or are leaves), so the export joints' positions
    are exactly the source's; no IK residual.
    """
    try:
        from motiongen.ik.reference import export_motion
    except ImportError:
        raise MotiongenError("--canonical requires motiongen.ik (inverse kinematics), which is not available in this build") from None
    from motiongen.mocap.canonical import is_cmu_skeleton

    if not is_cmu_skeleton(motion.skeleton):
        raise MotiongenError("--canonical needs a CMU skeleton (ASF bone names or the CMU BVH names)")
    result = export_motion(motion)
    meta = dict(result.meta)
    meta["canonical"] = "23-joint export skeleton"
    return result.replace(name=motion.name, meta=meta)
