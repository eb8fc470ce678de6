"""``motiongen ik``: solve joint rotations from a joint-positions file (debugging IK)."""

from __future__ import annotations

import json
from pathlib import Path

import click


def _load_skeleton(spec: str | None, data):
    """The export skeleton: --skeleton (``mean``, an ASF, or a skeleton JSON), else the file's, else mean."""
    from motiongen.core.skeleton import Skeleton
    from motiongen.errors import MotionFormatError
    from motiongen.mocap.canonical import EXPORT_JOINTS, default_export_skeleton, export_skeleton_from

    if spec is None and "skeleton" in data.files:
        try:
            return Skeleton.from_dict(json.loads(str(data["skeleton"])))
        except (ValueError, TypeError) as e:
            raise MotionFormatError(f"'skeleton' must be a JSON skeleton dict (Skeleton.to_dict): {e}") from None
    if spec is None and "skeleton_offsets" in data.files:
        base = default_export_skeleton()
        return base.with_offsets(data["skeleton_offsets"])
    if spec is None or spec == "mean":
        return default_export_skeleton()
    path = Path(spec)
    if not path.is_file():
        raise click.BadParameter(f"expected 'mean' or an existing .asf/.json file, got {spec!r}", param_hint="--skeleton")
    if path.suffix.lower() == ".asf":
        from motiongen.mocap.asfamc import read_asf

        return export_skeleton_from(read_asf(path).skeleton)
    if path.suffix.lower() == ".json":
        doc = json.loads(path.read_text())
        skel = Skeleton.from_dict(doc.get("skeleton", doc))
        return skel if skel.names == EXPORT_JOINTS else export_skeleton_from(skel)
    raise click.BadParameter(f"{spec}: expected an .asf or .json skeleton", param_hint="--skeleton")


@click.command(name="ik")
@click.argument("inp", metavar="IN.npz", type=click.Path(exists=True, dir_okay=False, path_type=Path))
@click.argument("out", metavar="OUT.npz", type=click.Path(dir_okay=False, path_type=Path))
@click.option("--skeleton", "skeleton_spec", default=None, metavar="mean|FILE.asf",
              help="Export skeleton: 'mean' (shipped mean), a CMU .asf (that subject's proportions) or a skeleton "
                   ".json. Default: the skeleton stored in IN, else mean.")
@click.option("--refine/--no-refine", default=False, show_default=True, help="Refine the closed form (torch L-BFGS).")
@click.option("--clean-feet/--no-clean-feet", default=False, show_default=True, help="Pin feet during contacts.")
@click.option("--device", default="auto", show_default=True, help="Refinement device: auto, cpu or cuda.")
@click.option("--fps", type=float, default=None, help="Frame rate, if IN has no 'fps'.")
@click.option("--rig", type=click.Path(exists=True, dir_okay=False, path_type=Path), default=None,
              help="Also retarget onto this character (skinned glTF/glb, UsdSkel USD, BVH): OUT gets rig_rotations, "
                   "rig_translations (the rig's local frames and units), rig_names and rig_parents.")
@click.option("--rig-map", type=click.Path(exists=True, dir_okay=False, path_type=Path), default=None,
              help="Map file for a rig whose joint names are not recognised.")
def command(inp, out, skeleton_spec, refine, clean_feet, device, fps, rig, rig_map):
    """Solve rotations on the 23-joint export skeleton from 19 feature-joint positions.

    \b
    IN.npz holds `positions` (T, 19, 3) or (N, T, 19, 3), meters, FEATURE_JOINTS order, and `fps`;
    optionally `skeleton` (JSON of Skeleton.to_dict) or `skeleton_offsets` (23, 3), `contacts` (..., T, 4)
    (pinned as given) and `hands` (..., T, 2, 4) xyzw (the hands' local turns; `motiongen sample` writes both).
    OUT.npz gets `rotations` (..., T, 23, 4) xyzw, `root_positions` (..., T, 3), `position_error_m`
    (..., T, 19), `bone_length_error_m` (..., 19), `fps`, `joint_names`, `parents`, `offsets`
    (and `foot_skating_before/after` with --clean-feet). Residuals are printed.

    \b
    Examples:
      motiongen ik clip_positions.npz clip_rotations.npz --clean-feet
      motiongen ik samples.npz solved.npz --clean-feet --rig hero.glb   # also on the studio's character
    """
    import numpy as np

    from motiongen.errors import MotionFormatError

    try:
        data = np.load(inp, allow_pickle=False)
    except (OSError, ValueError) as e:
        raise MotionFormatError(f"not a readable .npz file: {e}", inp) from None
    if "positions" not in data.files:
        raise MotionFormatError(f"missing array 'positions' (has {sorted(data.files)})", inp)
    positions = np.asarray(data["positions"], dtype=np.float64)
    if "fps" in data.files:
        fps = float(np.asarray(data["fps"]).reshape(-1)[0]) if fps is None else fps
    if fps is None:
        raise MotionFormatError("missing 'fps' (store it in the file or pass --fps)", inp)
    single = positions.ndim == 3
    if single:
        positions = positions[None]
    if positions.ndim != 4 or positions.shape[2:] != (19, 3):
        raise MotionFormatError(f"'positions' must have shape (T, 19, 3) or (N, T, 19, 3), got {data['positions'].shape}", inp)
    contacts = None
    if "contacts" in data.files:  # foot contacts a generator wrote (genmm, projected clips): pinned as given
        contacts = np.asarray(data["contacts"], dtype=bool)
        contacts = contacts[None] if single else contacts
        if contacts.shape != positions.shape[:2] + (4,):
            raise MotionFormatError(f"'contacts' must have shape {positions.shape[:2] + (4,)}, got {data['contacts'].shape}", inp)
    hands = None
    if "hands" in data.files:  # the hands' turns a generator wrote (genmm): set after IK (the positions end at the wrists)
        hands = np.asarray(data["hands"], dtype=np.float64)
        hands = hands[None] if single else hands
        if hands.shape != positions.shape[:2] + (2, 4):
            raise MotionFormatError(f"'hands' must have shape {positions.shape[:2] + (2, 4)}, got {data['hands'].shape}", inp)
        hands = hands / np.maximum(np.linalg.norm(hands, axis=-1, keepdims=True), 1e-12)
    skeleton = _load_skeleton(skeleton_spec, data)
    travel = None
    if "loop_root_travel_m" in data.files:  # loops from `sample --loop`: solved (and retargeted) as rings
        travel = np.asarray(data["loop_root_travel_m"], dtype=np.float64).reshape(-1, 3)
        if travel.shape[0] != positions.shape[0]:
            raise MotionFormatError(f"'loop_root_travel_m' must have one row per clip ({positions.shape[0]}), got {travel.shape[0]}", inp)
    from motiongen.clips import solve_batch
    from motiongen.clips.request import positions_request
    from motiongen.core.motion import PositionBatch
    from motiongen.mocap.canonical import default_feature_skeleton

    if rig_map is not None and rig is None:
        raise click.BadParameter("--rig-map needs --rig", param_hint="--rig-map")
    from motiongen.commands._common import load_rig_target

    target = None if rig is None else load_rig_target(rig, rig_map)
    if target is not None:
        click.echo(target.mapping.summary(target.rig))
    request = positions_request(positions.shape[1], fps, loop=travel is not None, refine=refine, clean_feet=clean_feet,
                                refine_device=device, rig=target)
    meta = {} if travel is None else {"loop": True, "loop_root_travel_m": travel.tolist()}
    batch = PositionBatch(positions, default_feature_skeleton(), fps, np.zeros(positions.shape[0], dtype=np.int64), "input", meta,
                          contacts=contacts, hands=hands)
    clips = solve_batch(request, batch, skeleton=skeleton)
    results = [c.result for c in clips]
    for n, res in enumerate(results):
        prefix = f"clip {n}: " if not single else ""
        click.echo(prefix + res.summary())
    if len(results) > 1:
        err = np.stack([r.position_error_m for r in results])
        click.echo(f"all {len(results)} clips: position error max {err.max() * 1000:.4g} mm, mean {err.mean() * 1000:.4g} mm; "
                   f"bone length error max {max(float(r.bone_length_error_m.max()) for r in results) * 1000:.4g} mm")

    def stack(get):
        arr = np.stack([get(r) for r in results])
        return arr[0] if single else arr

    arrays = {
        "rotations": np.stack([np.asarray(c.motion.rotations) for c in clips])[0 if single else slice(None)],
        "root_positions": np.stack([np.asarray(c.motion.root_positions) for c in clips])[0 if single else slice(None)],
        "position_error_m": stack(lambda r: r.position_error_m),
        "bone_length_error_m": stack(lambda r: r.bone_length_error_m),
        "fps": np.float64(fps),
        "joint_names": np.array(skeleton.names),
        "parents": skeleton.parents,
        "offsets": skeleton.offsets,
        "skeleton": np.array(json.dumps(skeleton.to_dict())),
    }
    if target is not None:
        anims = [c.anim for c in clips]
        pick = (lambda a: a[0]) if single else np.stack
        arrays.update({"rig_rotations": pick([a.rotations for a in anims]), "rig_translations": pick([a.translations for a in anims]),
                       "rig_names": np.array(target.rig.names), "rig_parents": target.rig.parents,
                       "rig_mapping": np.array(json.dumps(target.mapping.names(target.rig)))})
    if clean_feet:
        arrays["foot_skating_before"] = stack(lambda r: np.float64(r.stats["foot_skating_before"]))
        arrays["foot_skating_after"] = stack(lambda r: np.float64(r.stats["foot_skating_after"]))
    from motiongen.fileio import atomic_output

    with atomic_output(out, suffix=".npz") as tmp:
        np.savez(tmp, **arrays)
    click.echo(f"wrote {out}")
