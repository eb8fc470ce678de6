"""The training loop shared by both models: run folder, resume, metrics, curves, checkpoints.

Each model's ``train.py`` supplies a *trainer* (``build(config, data, device)``) with

* ``train_epoch(epoch) -> dict`` (float metrics), ``validate() -> dict``,
* ``state_dict() / load_state_dict(d)``: networks, optimizers and counters,
* ``generator() -> Generator`` for the shippable ``model.pt``.

Randomness: the loop runs inside ``torch.random.fork_rng`` seeded with ``--seed``, so the caller's
global RNG is left as it was; every random draw of training (shuffles, latents, dropout, GP mixing,
reparameterisation noise) comes from that forked state, which the training checkpoint stores
(``torch.get_rng_state()`` and, on CUDA, ``torch.cuda.get_rng_state()``). ``--resume`` restores it
with the optimizer states, so "4 epochs" and "2 epochs + resume 2" give bit-identical weights on the
same device. Validation draws from its own fixed-seed generators and never touches that state.

Run folder: ``checkpoint.pt`` (training state), ``model.pt`` (shippable), ``metrics.csv`` (one row per
epoch), ``loss.png`` (curves), all written atomically.
"""

from __future__ import annotations

import csv
import io
import json
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from motiongen.errors import CheckpointError, ValidationError
from motiongen.models.base import resolve_device
from motiongen.models.checkpoint import load_checkpoint, save_checkpoint


@dataclass
class TrainData:
    """Z-scored training and validation windows as float32 tensors (N, L, F) plus what checkpoints need."""

    train: torch.Tensor
    val: torch.Tensor
    normalizer: object
    layout: object
    skeleton: object
    fps: float
    source: str

    @classmethod
    def from_dataset(cls, path, setting: str, window: int) -> "TrainData":
        from motiongen.mocap.canonical import feature_skeleton_from
        from motiongen.represent.dataset import Dataset
        from motiongen.represent.features import FeatureLayout

        ds = Dataset(path)
        raw = {s: ds.windows(setting, s) for s in ("train", "val")}
        if raw["train"].shape[0] == 0:
            raise ValidationError(f"{path}: no training windows in setting {setting!r}")
        if raw["train"].shape[1] < window:
            raise ValidationError(f"{path}: windows of {setting!r} have {raw['train'].shape[1]} frames, the model needs {window}")
        layout = FeatureLayout.from_dict(json.loads(str(ds["layout"]))) if "layout" in ds else None
        norm = ds.normalizer
        t = {s: torch.as_tensor(norm.normalize(raw[s][:, :window]), dtype=torch.float32) for s in raw}
        from motiongen.represent.features import SEED_LAYOUT

        return cls(t["train"], t["val"], norm, layout or SEED_LAYOUT, feature_skeleton_from(ds.export_skeleton()),
                   ds.fps, str(Path(path)))


def _atomic_write_bytes(path: Path, data: bytes):
    from motiongen.fileio import atomic_write_bytes

    atomic_write_bytes(path, data)


def write_metrics_csv(path: Path, rows: list[dict]):
    keys: list[str] = []
    for r in rows:
        keys += [k for k in r if k not in keys]
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=keys, lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})
    _atomic_write_bytes(path, buf.getvalue().encode())


def plot_curves(path: Path, rows: list[dict], title: str, groups: list[tuple[str, list[str]]]):
    """One panel per (panel title, metric names) group, metric vs epoch; atomic PNG."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib.figure import Figure

    fig = Figure(figsize=(4.2 * len(groups), 3.4), dpi=100)
    ep = [r["epoch"] for r in rows]
    for i, (panel, names) in enumerate(groups):
        ax = fig.add_subplot(1, len(groups), i + 1)
        for n in names:
            ys = [r.get(n, np.nan) for r in rows]
            ax.plot(ep, ys, label=n, lw=1)
        ax.set_xlabel("epoch")
        ax.set_title(panel, fontsize=9)
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    _atomic_write_bytes(path, buf.getvalue())


def _rng_state(device: torch.device) -> dict:
    st = {"torch": torch.get_rng_state()}
    if device.type == "cuda":
        st["cuda"] = torch.cuda.get_rng_state(device)
    return st


def _set_rng_state(st: dict, device: torch.device):
    torch.set_rng_state(st["torch"])
    if device.type == "cuda" and "cuda" in st:
        torch.cuda.set_rng_state(st["cuda"], device)


def run_training(module, *, data: str | Path, out: str | Path, epochs: int | None = None, batch_size: int | None = None,
                 lr: float | None = None, seed: int = 0, device: str = "auto", checkpoint_every: int = 10,
                 resume: bool = False, overrides: tuple[str, ...] = (), threads: int | None = None,
                 progress: bool = True, log=print) -> dict:
    """Train the model of ``module`` (``motiongen.models.wgan_gp.train`` or ``...vrnn.train``).

    Returns a summary dict (epochs run, final metrics, paths, wall time).
    """
    from tqdm import tqdm

    if threads:
        torch.set_num_threads(int(threads))
    dev = resolve_device(device)
    out = Path(out)
    ckpt_path, model_path = out / "checkpoint.pt", out / "model.pt"
    name = module.NAME
    if checkpoint_every < 1:
        raise ValidationError("--checkpoint-every must be >= 1")
    state = None
    if resume:
        if not ckpt_path.is_file():
            raise CheckpointError(f"{ckpt_path}: nothing to resume (no training checkpoint in {out})")
        state = load_checkpoint(ckpt_path, expect_generator=name)
        if "training" not in state:
            raise CheckpointError(f"{ckpt_path}: not a training checkpoint (no optimizer/RNG state)")
        config = module.CONFIG.from_dict(state["config"])
        changed = [k for k, v in (("batch_size", batch_size), ("lr", lr)) if v is not None and v != getattr(config, k)]
        if overrides or changed:
            raise ValidationError(f"--resume continues the saved config; it cannot change {changed + list(overrides)}")
        if epochs is not None:
            config = config.replace(epochs=int(epochs))
        if int(state["meta"].get("seed", seed)) != int(seed) and seed != 0:
            raise ValidationError("--resume continues with the saved seed; do not pass a different --seed")
        seed = int(state["meta"].get("seed", seed))
    else:
        config = module.CONFIG().with_overrides(list(overrides))
        changes = {k: v for k, v in (("epochs", epochs), ("batch_size", batch_size), ("lr", lr)) if v is not None}
        config = config.replace(**changes)
        if ckpt_path.exists():
            raise ValidationError(f"{out} already holds a training run; pass --resume to continue it or choose another --out")
    td = TrainData.from_dataset(data, config.data_setting, config.window)
    out.mkdir(parents=True, exist_ok=True)
    devices = [dev.index or 0] if dev.type == "cuda" else []
    t_start = time.perf_counter()
    with torch.random.fork_rng(devices=devices):
        torch.manual_seed(int(seed))
        trainer = module.build(config, td, dev)
        rows: list[dict] = []
        start_epoch = 0
        wall_before = 0.0
        if state is not None:
            trainer.load_state_dict(state["training"]["trainer"])
            _set_rng_state(state["training"]["rng"], dev)
            rows = [dict(r) for r in state["training"]["metrics"]]
            start_epoch = int(state["training"]["epoch"])
            wall_before = float(state["meta"].get("wall_s", 0.0))
            log(f"resuming {name} from epoch {start_epoch} of {config.epochs} ({ckpt_path})")
        meta = {"seed": int(seed), "data": td.source, "fps": td.fps, "train_windows": int(td.train.shape[0]),
                "val_windows": int(td.val.shape[0]), "device": str(dev), "torch": torch.__version__,
                "threads": torch.get_num_threads()}

        def save(epoch: int):
            wall = wall_before + time.perf_counter() - t_start
            m = {**meta, "epoch": epoch, "wall_s": wall, "final": rows[-1] if rows else {}}
            gen = trainer.generator()
            common = dict(generator=name, config=config.to_dict(), skeleton=td.skeleton.to_dict(), layout=td.layout.to_dict(),
                          normalizer=td.normalizer.to_dict(), state_dict=gen.net.state_dict())
            save_checkpoint(ckpt_path, **common, meta=m,
                            training={"trainer": trainer.state_dict(), "rng": _rng_state(dev), "epoch": epoch, "metrics": rows})
            save_checkpoint(model_path, **common, meta=m)
            write_metrics_csv(out / "metrics.csv", rows)
            try:
                plot_curves(out / "loss.png", rows, f"{name} ({td.train.shape[0]} train windows)", module.CURVES)
            except Exception as e:  # noqa: BLE001 - a plotting problem must not stop training
                log(f"warning: could not draw {out / 'loss.png'}: {e}")

        bar = tqdm(range(start_epoch, config.epochs), desc=f"train {name}", unit="epoch", disable=not progress,
                   initial=start_epoch, total=config.epochs)
        epoch = start_epoch
        for epoch_index in bar:
            epoch = epoch_index + 1
            t0 = time.perf_counter()
            row = {"epoch": epoch}
            row.update({f"train_{k}": float(v) for k, v in trainer.train_epoch(epoch).items()})
            row.update({f"val_{k}": float(v) for k, v in trainer.validate().items()})
            row["epoch_s"] = time.perf_counter() - t0
            bad = [k for k, v in row.items() if isinstance(v, float) and not np.isfinite(v)]
            rows.append(row)
            bar.set_postfix({k: f"{row[k]:.3g}" for k in module.POSTFIX if k in row})
            if bad:
                save(epoch)
                raise ValidationError(f"training diverged at epoch {epoch}: {bad} not finite (state saved to {ckpt_path})")
            if epoch % checkpoint_every == 0 or epoch == config.epochs:
                save(epoch)
        bar.close()
        if epoch == start_epoch and rows:  # nothing to do: already at the requested epoch count
            log(f"{name}: already trained {start_epoch} epochs (>= --epochs {config.epochs}); nothing to do")
    return {"generator": name, "epochs": epoch, "final": rows[-1] if rows else {}, "checkpoint": str(ckpt_path),
            "model": str(model_path), "wall_s": wall_before + time.perf_counter() - t_start}
