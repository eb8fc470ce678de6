"""A folder of the user's own mocap as the eval's held-out set (``motiongen eval --holdout DIR``).

Every ``.bvh`` and ``.amc`` file under the folder (recursively, in path order) becomes one take of
feature-joint positions (T, 19, 3) m, world +Y up, at :data:`~motiongen.core.TRAIN_FPS`:

* a CMU skeleton (ASF/AMC with its sibling ``.asf``, or a BVH with the CMU joint names) is read as the
  prepared datasets read it (:func:`motiongen.mocap.load`, a BVH's thorax restored by
  :func:`~motiongen.mocap.canonical.repair_cmu_bvh_offsets`, resampled to 30 fps,
  :func:`~motiongen.mocap.canonical.feature_positions`): its own proportions, as captured;
* any other humanoid BVH is put on the export skeleton by :func:`motiongen.clips.takes.source_motion`
  (its joints mapped by name and hierarchy, scaled to the export skeleton's leg length, on the floor,
  the take's proportions kept), resampled to 30 fps, and its feature joints read by forward kinematics.

A file that cannot be read is skipped and named in the returned list (with the reason); a folder with
no readable take raises :class:`~motiongen.errors.ValidationError`. Takes shorter than one 4-s window
add nothing to the windows but are returned.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from motiongen.core import TRAIN_FPS
from motiongen.errors import MotiongenError, ValidationError

EXTENSIONS = (".bvh", ".amc")


def take_feature_positions(path: str | Path) -> np.ndarray:
    """(T, 19, 3) m at 30 fps: the feature-joint positions of one mocap file (see the module doc)."""
    from motiongen.mocap import load, resample
    from motiongen.mocap.canonical import feature_positions, is_cmu_skeleton

    path = Path(path)
    motion = load(path)
    if is_cmu_skeleton(motion.skeleton):
        if path.suffix.lower() == ".bvh":   # the thorax the CMU BVH conversion drops, restored as data prepare does
            from motiongen.mocap.canonical import repair_cmu_bvh_offsets

            motion = repair_cmu_bvh_offsets(motion)
        return feature_positions(resample(motion, TRAIN_FPS)).astype(np.float64)
    if path.suffix.lower() != ".bvh":
        raise ValidationError(f"{path}: not a CMU skeleton; only BVH files of other skeletons can be mapped")
    from motiongen.clips.takes import source_motion
    from motiongen.core.kinematics import positions as fk
    from motiongen.mocap.canonical import FEATURE_IN_EXPORT

    on_export, _ = source_motion(path)
    return fk(resample(on_export, TRAIN_FPS))[:, FEATURE_IN_EXPORT].astype(np.float64)


def read_holdout(folder: str | Path) -> tuple[list[tuple[str, np.ndarray]], list[str]]:
    """([(relative path, positions (T, 19, 3))], ["path: why skipped", ...]) of the mocap files under ``folder``."""
    folder = Path(folder)
    if not folder.is_dir():
        raise ValidationError(f"--holdout {folder}: not a folder")
    files = sorted(p for p in folder.rglob("*") if p.is_file() and p.suffix.lower() in EXTENSIONS)
    takes, skipped = [], []
    for path in files:
        name = str(path.relative_to(folder))
        try:
            P = take_feature_positions(path)
        except (MotiongenError, ValueError, KeyError, IndexError) as e:
            skipped.append(f"{name}: {e}")
            continue
        if P.shape[0] < 3 or not np.all(np.isfinite(P)):
            skipped.append(f"{name}: fewer than 3 frames or non-finite positions")
            continue
        takes.append((name, P))
    if not takes:
        first = f"; first error: {skipped[0]}" if skipped else ""
        raise ValidationError(f"--holdout {folder}: no readable .bvh or .amc take ({len(files)} files){first}")
    return takes, skipped
