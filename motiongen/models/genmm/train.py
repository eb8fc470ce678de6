"""``motiongen train genmm``: build the exemplar bank (seconds, no epochs) and write the checkpoint.

The run folder gets ``model.pt`` (the shippable bank, loadable with ``motiongen sample RUN/model.pt``)
and ``bank.json`` (what went in: trials, their retarget scale and residual, frames, contact shares); a bank
searched by lists (over ``synthesis.EXHAUSTIVE_MAX`` coarse patches, about 3x the shipped half hour) also gets
``model.index.npz``, its built search index (:mod:`motiongen.models.genmm.stored_index`).
"""

from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np
import torch

from motiongen.errors import ValidationError
from motiongen.models.genmm.config import GenMMConfig

NAME = "genmm"
CONFIG = GenMMConfig


def build_checkpoint(*, data: str | Path, out: str | Path, overrides: tuple[str, ...] = (), progress: bool = True,
                     log=print, exclude_trials: tuple[str, ...] = (), **ignored) -> dict:
    """Build the bank of dataset ``data`` into ``out/model.pt`` (``exclude_trials``: training trial ids left
    out); returns a summary like the trained models'."""
    from motiongen.mocap.canonical import default_export_skeleton, feature_skeleton_from
    from motiongen.models.checkpoint import save_checkpoint
    from motiongen.models.genmm.bank import BANK_LAYOUT, CONTACT_BLOCK, build_bank, fit_normalizer, matching_weights
    from motiongen.models.genmm.synthesis import EXHAUSTIVE_MAX, build_level, fit_basis, level_factors
    from motiongen.represent.dataset import Dataset
    from motiongen.fileio import atomic_write_bytes

    epoch_flags = {k: v for k, v in ignored.items() if v not in (None, False, 0, "auto") and k in ("epochs", "batch_size", "lr", "resume")}
    if epoch_flags:
        raise ValidationError(f"genmm has no training epochs: {', '.join('--' + k.replace('_', '-') for k in epoch_flags)} "
                              "do not apply (it builds an exemplar bank)")
    t0 = time.perf_counter()
    config = GenMMConfig().with_overrides(list(overrides))
    ds = Dataset(data)
    bank = build_bank(ds, config, progress=progress, exclude=tuple(exclude_trials))
    norm = fit_normalizer(bank)
    weights = matching_weights(config, BANK_LAYOUT)
    trials = [norm.normalize(t) * weights for t in bank.trials()]
    factors = level_factors(config.coarse_ratio, config.pyramid_factor)
    coarse = build_level(trials, factors[0], config.patch_size)
    mean, basis = fit_basis(coarse, config.code_dims)
    from motiongen.models.genmm.novelty import NoveltyIndex
    from motiongen.represent.features import decode

    index = NoveltyIndex([decode(t[:, :BANK_LAYOUT.slice(CONTACT_BLOCK).start].astype(np.float64), ds.fps) for t in bank.trials()])
    novelty_threshold = index.leave_one_trial_out(5.0)
    state = {"features": torch.from_numpy(bank.features), "offsets": torch.from_numpy(bank.offsets),
             "coarse_mean": torch.from_numpy(mean), "coarse_basis": torch.from_numpy(np.ascontiguousarray(basis)),
             "novelty_mean": torch.from_numpy(index.mean.astype(np.float32)),
             "novelty_basis": torch.from_numpy(np.ascontiguousarray(index.basis, dtype=np.float32))}
    wall = time.perf_counter() - t0
    contacts = bank.features[:, BANK_LAYOUT.slice(CONTACT_BLOCK)]
    meta = {"fps": ds.fps, "data": str(data), "trials": len(bank.trial_ids), "frames": int(bank.features.shape[0]),
            "trial_ids": bank.trial_ids, "trial_subjects": bank.subjects, "trial_tags": bank.tags,
            "trial_descriptions": bank.descriptions, "wall_s": wall, "torch": torch.__version__,
            "novelty_threshold_m": novelty_threshold}
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    model = out / "model.pt"
    save_checkpoint(model, generator=NAME, config=config.to_dict(), skeleton=feature_skeleton_from(default_export_skeleton()).to_dict(),
                    layout=BANK_LAYOUT.to_dict(), normalizer=norm.to_dict(), state_dict=state, meta=meta)
    stored = None
    if coarse.num_patches > EXHAUSTIVE_MAX:   # searched by lists: store its index, so a process starts in seconds
        from motiongen.models import load

        t1 = time.perf_counter()
        stored = load(model).write_index()
        log(f"genmm: stored the search index of {coarse.num_patches:,} coarse patches in {time.perf_counter() - t1:.1f} s"
            + (f" ({stored.name})" if stored else " (not written: the folder is read-only)"))
    report = {"trials": [{"id": t, "subject": s, "tags": g, "frames": int(b - a), "retarget_scale": float(sc),
                          "retarget_residual_mm": float(e) * 1000}
                         for t, s, g, a, b, sc, e in zip(bank.trial_ids, bank.subjects, bank.tags, bank.offsets[:-1],
                                                         bank.offsets[1:], bank.retarget_scale, bank.retarget_error_m)],
              "contact_share": {n: float(contacts[:, i].mean()) for i, n in enumerate(("LeftFoot", "LeftToeBase", "RightFoot", "RightToeBase"))},
              "frames": int(bank.features.shape[0]), "seconds": float(bank.features.shape[0] / ds.fps), "build_s": wall,
              "novelty_threshold_m": novelty_threshold}
    atomic_write_bytes(out / "bank.json", (json.dumps(report, indent=1) + "\n").encode())
    log(f"genmm: bank of {len(bank.trial_ids)} trials, {bank.features.shape[0]} frames ({bank.features.shape[0] / ds.fps / 60:.1f} min) "
        f"in {wall:.1f} s; mean retarget residual {np.mean(bank.retarget_error_m) * 1000:.1f} mm; "
        f"novelty threshold {novelty_threshold:.2f} m")
    return {"generator": NAME, "epochs": 0, "final": {"frames": float(bank.features.shape[0]), "build_s": wall},
            "checkpoint": str(model), "model": str(model), "wall_s": wall}
