"""The evaluation feature extractor: a temporal-conv tag classifier over 4-second CMU windows.

FID/KID/precision/recall need a feature space in which real motions of different kinds sit apart.
This network is trained to predict the coarse motion tags of ``subset.tsv`` (walk, run, jump, dance,
...; multi-label) from 120-frame windows of the 58-D frame, z-scored with the dataset's statistics;
its 64-D penultimate activations are the features. It ships as ``motiongen/weights/extractor.pt``
(a ``weights_only`` checkpoint) and is retrained with ``motiongen eval train-extractor``.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from motiongen.errors import CheckpointError, ValidationError

EXTRACTOR_FORMAT = "motiongen-extractor-1"
WINDOW = 120


@dataclass
class ExtractorConfig:
    width: int = 64
    embed: int = 64
    epochs: int = 60
    batch_size: int = 64
    lr: float = 1e-3
    seed: int = 0


def _network(num_features: int, num_tags: int, cfg: ExtractorConfig):
    import torch.nn as nn

    class TagNet(nn.Module):
        """(B, T, F) z-scored features -> (embedding (B, E), tag logits (B, K))."""

        def __init__(self):
            super().__init__()
            w = cfg.width
            self.body = nn.Sequential(
                nn.Conv1d(num_features, w, 7, padding=3), nn.ReLU(),
                nn.Conv1d(w, w, 7, stride=2, padding=3), nn.ReLU(),
                nn.Conv1d(w, 2 * w, 7, stride=2, padding=3), nn.ReLU(),
            )
            self.embed = nn.Linear(2 * w * 2, cfg.embed)  # mean and max over time
            self.head = nn.Linear(cfg.embed, num_tags)

        def forward(self, x):
            h = self.body(x.transpose(1, 2))
            h = torch_cat(h.mean(dim=2), h.amax(dim=2))
            e = self.embed(h).relu()
            return e, self.head(e)

    def torch_cat(a, b):
        import torch

        return torch.cat([a, b], dim=1)

    return TagNet()


class FeatureExtractor:
    """Loaded extractor: ``features(windows (N, 120, 58) raw) -> (N, 64)``."""

    def __init__(self, state: dict):
        import torch

        self.tags = list(state["tags"])
        self.cfg = ExtractorConfig(**state["config"])
        self.mean = np.asarray(state["mean"], dtype=np.float64)
        self.std = np.asarray(state["std"], dtype=np.float64)
        self.net = _network(len(self.mean), len(self.tags), self.cfg)
        self.net.load_state_dict(state["weights"])
        self.net.eval()
        self.sha256 = state.get("sha256", "")
        self._torch = torch

    def features(self, windows: np.ndarray, batch: int = 256) -> np.ndarray:
        w = np.asarray(windows, dtype=np.float64)
        if w.ndim != 3 or w.shape[1] != WINDOW or w.shape[2] != len(self.mean):
            raise ValidationError(f"extractor expects windows (N, {WINDOW}, {len(self.mean)}), got {w.shape}")
        z = ((w - self.mean) / self.std).astype(np.float32)
        out = []
        with self._torch.no_grad():
            for s in range(0, len(z), batch):
                e, _ = self.net(self._torch.from_numpy(z[s:s + batch]))
                out.append(e.numpy())
        return np.concatenate(out).astype(np.float64)


def load_extractor(path: str | Path | None = None) -> FeatureExtractor:
    import torch

    if path is None:
        from importlib import resources

        path = Path(str(resources.files("motiongen.weights").joinpath("extractor.pt")))
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"{path}: no feature extractor there; train one with `motiongen eval train-extractor`")
    raw = path.read_bytes()
    try:
        state = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as e:
        raise CheckpointError(f"{path}: not a loadable weights-only checkpoint ({type(e).__name__}: {str(e)[:200]})") from None
    if not isinstance(state, dict) or state.get("format") != EXTRACTOR_FORMAT:
        raise CheckpointError(f"{path}: not a motiongen feature extractor (format {state.get('format') if isinstance(state, dict) else type(state).__name__!r})")
    state["sha256"] = hashlib.sha256(raw).hexdigest()
    return FeatureExtractor(state)


def train_extractor(dataset_path: str | Path, out: str | Path, cfg: ExtractorConfig = ExtractorConfig(), progress: bool = True) -> dict:
    """Train the tag classifier on the train split's 120-frame windows; report val accuracy."""
    import torch

    from motiongen.represent.dataset import Dataset

    ds = Dataset(dataset_path)
    tags_per_trial = [t.split(",") if t else [] for t in ds["trial_tags"]]
    vocab = sorted({t for ts in tags_per_trial for t in ts})
    if not vocab:
        raise ValidationError(f"{dataset_path}: no trial tags; prepare the dataset with an index (subset.tsv)")
    labels = np.zeros((len(tags_per_trial), len(vocab)), dtype=np.float32)
    for i, ts in enumerate(tags_per_trial):
        for t in ts:
            labels[i, vocab.index(t)] = 1.0
    windows = ds["w120_windows"].astype(np.float64)
    split = ds["w120_split"]
    y = labels[ds["w120_trial"]]
    z = ((windows - ds.normalizer.mean) / ds.normalizer.std).astype(np.float32)
    xtr, ytr = torch.from_numpy(z[split == 0]), torch.from_numpy(y[split == 0])
    xva, yva = torch.from_numpy(z[split == 1]), torch.from_numpy(y[split == 1])
    gen = torch.Generator().manual_seed(cfg.seed)
    torch.manual_seed(cfg.seed)
    net = _network(z.shape[2], len(vocab), cfg)
    opt = torch.optim.Adam(net.parameters(), lr=cfg.lr)
    lossf = torch.nn.BCEWithLogitsLoss()
    from tqdm import tqdm

    history = []
    for epoch in tqdm(range(cfg.epochs), desc="extractor", disable=not progress):
        net.train()
        perm = torch.randperm(len(xtr), generator=gen)
        for s in range(0, len(xtr), cfg.batch_size):
            idx = perm[s:s + cfg.batch_size]
            _, logits = net(xtr[idx])
            loss = lossf(logits, ytr[idx])
            opt.zero_grad()
            loss.backward()
            opt.step()
        net.eval()
        with torch.no_grad():
            _, lv = net(xva)
            acc = float(((lv > 0).float() == yva).float().mean())
        history.append({"epoch": epoch + 1, "train_loss": loss.item(), "val_tag_accuracy": acc})
    state = {
        "format": EXTRACTOR_FORMAT, "tags": vocab, "config": asdict(cfg),
        "mean": ds.normalizer.mean.tolist(), "std": ds.normalizer.std.tolist(),
        "weights": {k: v.detach().clone() for k, v in net.state_dict().items()},
        "history": json.dumps(history),
    }
    from motiongen.fileio import atomic_output

    with atomic_output(out) as tmp:
        torch.save(state, tmp)
    return history[-1]
