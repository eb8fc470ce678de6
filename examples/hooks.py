"""Example hooks for motiongen jobs (use them as ``examples.hooks:NAME`` with the repo on sys.path).

Each hook takes the stage's value first and returns the value to pass on. Hooks run the code they
name, with your permissions: run only job files you trust.

    hooks:
      before_export:
        - hook: examples.hooks:ground_feet
        - hook: examples.hooks:rename_joints
          kwargs: {prefix: "mg_", style: snake}
      on_document:
        - hook: examples.hooks:stamp_document
          kwargs: {studio: "ACME", project: "crowd"}
      after_export:
        - hook: examples.hooks:add_metadata
          kwargs: {department: "anim"}
"""

from __future__ import annotations

import re

import numpy as np

from motiongen.core import Motion, Skeleton, positions


def rename_joints(motion: Motion, *, prefix: str = "", style: str = "keep", mapping: dict | None = None) -> Motion:
    """Rename joints to a studio convention: an explicit ``mapping``, then ``style`` (snake|keep), then ``prefix``.

    ``LeftUpLeg`` -> ``mg_left_up_leg`` with prefix "mg_" and style "snake".
    """
    names = []
    for n in motion.skeleton.names:
        n = (mapping or {}).get(n, n)
        if style == "snake":
            n = re.sub(r"(?<=[a-z0-9])(?=[A-Z])", "_", n).lower()
        elif style != "keep":
            raise ValueError(f"style must be 'snake' or 'keep', got {style!r}")
        names.append(prefix + n)
    skel = Skeleton(tuple(names), motion.skeleton.parents, motion.skeleton.offsets)
    return motion.replace(skeleton=skel)


def ground_feet(motion: Motion, *, foot_joints=("LeftToeBase", "RightToeBase", "LeftFoot", "RightFoot"), clearance_m: float = 0.0) -> Motion:
    """Shift the whole clip vertically so its lowest foot point over the clip rests on y = clearance_m."""
    p = positions(motion)
    idx = [motion.skeleton.names.index(n) for n in foot_joints if n in motion.skeleton.names]
    if not idx:
        raise ValueError(f"none of the foot joints {foot_joints} is in the skeleton")
    lowest = float(np.min(p[:, idx, 1]))
    root = np.array(motion.root_positions)
    root[:, 1] += clearance_m - lowest
    meta = dict(motion.meta)
    meta["grounded_shift_m"] = clearance_m - lowest
    return motion.replace(root_positions=root, meta=meta)


def add_metadata(asset: dict, **fields) -> dict:
    """Add fields to the asset's manifest record (they land under ``extra``)."""
    asset = dict(asset)
    extra = dict(asset.get("extra", {}))
    extra.update(fields)
    asset["extra"] = extra
    return asset


def stamp_document(doc, *, studio: str = "", project: str = ""):
    """Write studio/project into the native document (USD layer customData or glTF asset.extras)."""
    info = {"studio": studio, "project": project}
    if hasattr(doc, "GetRootLayer"):  # Usd.Stage
        layer = doc.GetRootLayer()
        data = dict(layer.customLayerData)
        data.update(info)
        layer.customLayerData = data
    elif hasattr(doc, "asset"):  # pygltflib.GLTF2
        extras = dict(doc.asset.extras or {})
        extras.update(info)
        doc.asset.extras = extras
    return doc


def fail_always(value, *, message: str = "this hook always fails"):
    """A hook that raises (for testing on_error handling)."""
    raise RuntimeError(message)
