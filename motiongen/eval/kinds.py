"""``motiongen eval kinds``: does asking for a kind, a sequence or a loop give what was asked for?

CMU's takes of running last 1–2 s (one run take in the subset reaches 4 s), so the per-kind eval
compares **1-s windows** (30 frames), where every kind has real held-out motion:

* **held-out takes** per kind (walk, run, jump, dance, boxing): the validation and test splits' takes
  of the kind (neither is in the bank) where they hold at least :data:`MIN_HELD_OUT_S` in takes of 1 s
  or more; a kind they lack (boxing: its 3 takes are all training takes) holds out one training take
  (the middle one by length) and its clips come from a bank built without it
  (``train genmm`` with ``exclude_trials``, ~20 s);
* **hand-crafted FID** (the main table's kinetic-geometric features) of ``n`` generated 4-s clips of
  the kind, *as exported*, cut into 1-s windows, and of the kind's Real row (the windows of its bank
  takes), both against the held-out windows; target: generated ≤ 2 × Real;
* **kind classifier**: a small temporal-conv classifier over the 58-D frame (the same
  design as the FID extractor), trained on the training split's takes labelled with their kind —
  held-out takes left out — on windows of 1, 2 and 4 s, for :data:`CLASSIFIER_EPOCHS` epochs (~1 min,
  seeded); it labels a whole 4-s clip, and the real held-out takes in pieces of up to 4 s, whose labels
  (in the confusion table too) show what the classifier itself gets right.

Sequences: clips of ``"walk:4,run:4,jump:4"``, each 4-s segment labelled on its own; the frame-to-
frame pose change (mean joint displacement) within ±2 frames of each boundary against the clip's own
99th percentile.
"""

from __future__ import annotations

import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from motiongen.core import TRAIN_FPS as FPS
from motiongen.eval import metrics as M
from motiongen.eval.evaluate import _floored_std, cut_windows, exported
from motiongen.mocap.kinds import KINDS, kinds_of

EVAL_KINDS = ("walk", "run", "jump", "dance", "boxing")
KIND_WINDOW = 30      # frames (1 s) per window of the kind eval's real held-out and bank windows
TRAIN_LENGTHS = (30, 60, 120)   # window lengths (frames) the kind classifier is trained on
MIN_HELD_OUT_S = 10.0
HELD_OUT_HOP = 5      # frames between held-out windows (few takes: overlapping windows)
REAL_HOP = 15
CLIP_HOP = 15         # a 4-s clip gives 1-s windows every 0.5 s (for the hand-crafted FID)
CLASSIFIER_EPOCHS = 12


class KindClassifier:
    """Kinds (of :data:`KINDS`) of motion windows of 1 to 4 s, trained on labelled takes.

    A temporal-conv net over the 58-D frame with average pooling over time, so one network takes any
    length: it is trained on windows of :data:`TRAIN_LENGTHS` frames cut from every take long enough
    (runs are short takes, so they are seen mostly at 1 s), and labels a 4-s clip whole."""

    def __init__(self, dataset, exclude: set[int], *, seed: int = 0, epochs: int = CLASSIFIER_EPOCHS):
        import torch

        from motiongen.represent.features import encode

        self.kinds = list(KINDS)
        groups: dict[int, tuple[list, list]] = {L: ([], []) for L in TRAIN_LENGTHS}
        offs = dataset["trial_frame_offsets"]
        for k, (tags, split) in enumerate(zip(dataset["trial_tags"], dataset["trial_splits"])):
            ks = [kk for kk in self.kinds if kk in kinds_of(str(tags))]
            if int(split) != 0 or k in exclude or not ks:
                continue
            F = dataset["features"][offs[k]:offs[k + 1]].astype(np.float32)
            for L in TRAIN_LENGTHS:
                for s in range(0, len(F) - L + 1, max(HELD_OUT_HOP, L // 6)):
                    groups[L][0].append(F[s:s + L])
                    groups[L][1].append(self.kinds.index(ks[0]))
        flat = np.concatenate([np.concatenate(x) for x, _ in groups.values() if x])
        self.mean, self.std = flat.mean(axis=0), flat.std(axis=0) + 1e-6
        self._encode = encode
        self._torch = torch
        torch.manual_seed(seed)
        K, w = len(self.kinds), 64
        nn = torch.nn
        self.net = nn.Sequential(nn.Conv1d(flat.shape[-1], w, 7, padding=3), nn.ReLU(), nn.Conv1d(w, w, 7, stride=2, padding=3), nn.ReLU(),
                                 nn.Conv1d(w, 2 * w, 7, stride=2, padding=3), nn.ReLU(), nn.AdaptiveAvgPool1d(1), nn.Flatten(),
                                 nn.Dropout(0.3), nn.Linear(2 * w, K))
        y_all = np.concatenate([np.array(y) for _, y in groups.values() if y])
        counts = np.bincount(y_all, minlength=K).astype(np.float64)
        weight = np.where(counts > 0, len(y_all) / (K * np.maximum(counts, 1.0)), 0.0)   # balanced: few runs, many everyday
        lossf = nn.CrossEntropyLoss(weight=torch.tensor(weight, dtype=torch.float32))
        opt = torch.optim.Adam(self.net.parameters(), 1e-3, weight_decay=1e-4)
        batches = []   # (length, x, y): one window length per batch
        for L, (x, y) in groups.items():
            if x:
                batches.append((torch.from_numpy(((np.stack(x) - self.mean) / self.std).astype(np.float32)).transpose(1, 2),
                                torch.from_numpy(np.array(y))))
        gen = torch.Generator().manual_seed(seed)
        for _ in range(epochs):
            self.net.train()
            order = []
            for b, (xt, _) in enumerate(batches):
                perm = torch.randperm(len(xt), generator=gen)
                order += [(b, perm[s:s + 128]) for s in range(0, len(xt), 128)]
            for j in torch.randperm(len(order), generator=gen).tolist():
                b, i = order[j]
                xt, yt = batches[b]
                loss = lossf(self.net(xt[i]), yt[i])
                opt.zero_grad()
                loss.backward()
                opt.step()
        self.net.eval()
        self.train_windows = int(len(y_all))

    def probabilities(self, positions: np.ndarray) -> np.ndarray:
        """Feature positions (N, T, 19, 3), T of 30 to 120 frames -> (N, K) kind probabilities."""
        F = np.stack([self._encode(p, FPS) for p in positions]).astype(np.float32)
        x = self._torch.from_numpy(((F - self.mean) / self.std).astype(np.float32)).transpose(1, 2)
        with self._torch.no_grad():
            return self._torch.softmax(self.net(x), dim=1).numpy().astype(np.float64)

    def label_windows(self, positions: np.ndarray) -> list[str]:
        return [self.kinds[i] for i in np.argmax(self.probabilities(positions), axis=1)]

    label_clips = label_windows

    def label_takes(self, takes: list[np.ndarray]) -> list[str]:
        """Real takes (T_k, 19, 3) -> a label per piece of up to 4 s (takes cut into 4-s pieces; a shorter
        take, or remainder of at least 1 s, is one piece), as the generated 4-s clips are labelled."""
        out = []
        for t in takes:
            pieces = [t[s:s + 120] for s in range(0, len(t), 120) if len(t[s:s + 120]) >= KIND_WINDOW]
            for piece in pieces:
                out += self.label_windows(piece[None])
        return out


@dataclass
class KindRow:
    kind: str
    held_out: list[str]
    held_out_windows: int
    fid_hand: float
    fid_hand_real: float
    labels: list[str] = field(default_factory=list)
    real_labels: list[str] = field(default_factory=list)
    bank: str = "shipped"

    @property
    def ratio(self) -> float:
        return self.fid_hand / self.fid_hand_real

    @property
    def accuracy(self) -> float:
        return float(np.mean([x == self.kind for x in self.labels]))

    @property
    def real_accuracy(self) -> float:
        return float(np.mean([x == self.kind for x in self.real_labels]))


def _trials(dataset, kind: str) -> dict[int, list[int]]:
    """Non-mirrored takes of ``kind`` per split: {split: [trial index]}."""
    out: dict[int, list[int]] = {0: [], 1: [], 2: []}
    for k, (tags, split) in enumerate(zip(dataset["trial_tags"], dataset["trial_splits"])):
        if kind in kinds_of(str(tags)) and not bool(dataset["trial_mirrored"][k]):
            out[int(split)].append(k)
    return out


def _positions(dataset, k: int) -> np.ndarray:
    offs = dataset["trial_frame_offsets"]
    return dataset["positions"][offs[k]:offs[k + 1]].astype(np.float64)


def held_out_takes(dataset, kind: str) -> tuple[list[int], list[int], bool]:
    """(held-out take indices, the kind's bank takes, whether a training take had to be held out)."""
    by_split = _trials(dataset, kind)
    usable = [k for k in by_split[1] + by_split[2] if len(_positions(dataset, k)) >= KIND_WINDOW]
    seconds = sum(len(_positions(dataset, k)) for k in usable) / FPS
    if seconds >= MIN_HELD_OUT_S:
        return usable, by_split[0], False
    train = sorted((k for k in by_split[0] if len(_positions(dataset, k)) >= KIND_WINDOW),
                   key=lambda k: (len(_positions(dataset, k)), str(dataset["trial_ids"][k])))
    if len(train) < 2:
        raise ValueError(f"kind {kind}: too few takes to hold one out")
    middle = train[len(train) // 2]
    return [middle], [k for k in by_split[0] if k != middle], True


def _windows(trials: list[np.ndarray], hop: int) -> np.ndarray:
    return cut_windows([t for t in trials if len(t) >= KIND_WINDOW], hop, KIND_WINDOW)


def evaluate_kinds(data: str | Path, *, n: int = 100, seed: int = 0, kinds=EVAL_KINDS, progress: bool = True,
                   log=print) -> tuple[list[KindRow], dict, KindClassifier]:
    """The per-kind rows, an info dict, and the kind classifier (see the module doc)."""
    from motiongen.models import load as load_model
    from motiongen.models.genmm.train import build_checkpoint
    from motiongen.represent.dataset import Dataset

    ds = Dataset(data)
    t0 = time.perf_counter()
    plans = {kind: held_out_takes(ds, kind) for kind in kinds}
    held_all = {k for held, _, _ in plans.values() for k in held}
    classifier = KindClassifier(ds, held_all, seed=seed)
    log(f"kind classifier: {classifier.train_windows} training windows, {time.perf_counter() - t0:.0f} s")
    shipped = load_model("genmm")
    # hand-crafted features z-scored with every real training window, as in the main table
    train_all = _windows([_positions(ds, k) for k, s in enumerate(ds["trial_splits"]) if s == 0 and not ds["trial_mirrored"][k]], 30)
    hand = M.kinetic_geometric_features(train_all, FPS)
    h_mean, h_std = hand.mean(axis=0), _floored_std(hand)

    def hand_of(pos):
        return (M.kinetic_geometric_features(pos, FPS) - h_mean) / h_std

    rows = []
    with tempfile.TemporaryDirectory(prefix="motiongen-kind-bank-") as tmp:
        for kind in kinds:
            t0 = time.perf_counter()
            held, bank_takes, special = plans[kind]
            gen = shipped
            if special:
                ids = tuple(str(ds["trial_ids"][k]) for k in held)
                build_checkpoint(data=data, out=Path(tmp) / kind, progress=False, log=lambda *_: None, exclude_trials=ids)
                gen = load_model(str(Path(tmp) / kind / "model.pt"))
            test = _windows([_positions(ds, k) for k in held], HELD_OUT_HOP)
            real = _windows([_positions(ds, k) for k in bank_takes], REAL_HOP)
            batch = gen.sample(n, 4.0, seed, kinds=[kind])
            clips = exported(batch.positions, batch.contacts).positions
            clip_windows = np.concatenate([clips[:, s:s + KIND_WINDOW] for s in range(0, clips.shape[1] - KIND_WINDOW + 1, CLIP_HOP)])
            test_h = hand_of(test)
            row = KindRow(kind, [str(ds["trial_ids"][k]) for k in held], len(test), M.fid(hand_of(clip_windows), test_h),
                          M.fid(hand_of(real), test_h), classifier.label_clips(clips),
                          classifier.label_takes([_positions(ds, k) for k in held]),
                          "without " + ", ".join(str(ds["trial_ids"][k]) for k in held) if special else "shipped")
            rows.append(row)
            log(f"{kind}: {row.held_out_windows} held-out windows, hand FID {row.fid_hand:.2f} vs real {row.fid_hand_real:.2f} "
                f"({row.ratio:.2f} x), labelled {kind}: {row.accuracy:.0%} (real held-out {row.real_accuracy:.0%}), "
                f"{time.perf_counter() - t0:.0f} s")
    return rows, {"n": n, "seed": seed, "classifier_windows": classifier.train_windows}, classifier


def confusion_markdown(rows: list[KindRow]) -> str:
    """Rows: requested kind (and its real held-out windows); columns: the classifier's labels."""
    cols = [k for k in KINDS if any(k in r.labels or k in r.real_labels for r in rows)]
    lines = ["| requested | " + " | ".join(cols) + " |", "|---" * (len(cols) + 1) + "|"]
    for r in rows:
        for name, labels in ((f"**{r.kind}** (generated)", r.labels), (f"{r.kind} (real held-out)", r.real_labels)):
            lines.append(f"| {name} | " + " | ".join(f"{labels.count(c) / len(labels):.0%}" if labels.count(c) else "·" for c in cols) + " |")
    return "\n".join(lines)


def kinds_markdown(rows: list[KindRow]) -> str:
    lines = ["| kind | held-out takes | held-out windows | bank | hand FID generated | hand FID real | ratio (≤ 2) | "
             "labelled as the kind (≥ 80 %) | real held-out labelled |", "|---" * 9 + "|"]
    for r in rows:
        lines.append(f"| {r.kind} | {', '.join(r.held_out)} | {r.held_out_windows} | {r.bank} | {r.fid_hand:.2f} | "
                     f"{r.fid_hand_real:.2f} | {r.ratio:.2f} | {r.accuracy:.0%} | {r.real_accuracy:.0%} |")
    return "\n".join(lines)


def sequence_check(gen, classifier: KindClassifier, sequence: str = "walk:4,run:4,jump:4", *, n: int = 50, seed: int = 0) -> dict:
    """Clips of a sequence, as exported: per-segment labels (share labelled as requested, per position)
    and boundary jumps against each clip's 99th percentile of frame changes."""
    from motiongen.mocap.kinds import parse_sequence, segment_bounds

    segments = parse_sequence(sequence)
    if any(s.seconds * FPS < KIND_WINDOW for s in segments):
        raise ValueError(f"sequence_check labels segments of at least {KIND_WINDOW / FPS:g} s")
    batch = gen.sample(n, None, seed, sequence=segments)
    clips = exported(batch.positions, batch.contacts).positions
    bounds = [(int(round(a * FPS)), int(round(b * FPS))) for a, b in segment_bounds(segments)]
    correct = np.zeros((n, len(segments)), dtype=bool)
    for i, (s, (a, b)) in enumerate(zip(segments, bounds)):
        labels = classifier.label_clips(clips[:, a:b])
        correct[:, i] = [lab in s.kinds for lab in labels]
    step = np.linalg.norm(np.diff(clips, axis=1), axis=-1).mean(axis=2)       # (n, T-1) m per frame
    p99 = np.percentile(step, 99, axis=1)
    worst = np.stack([step[:, a - 3:a + 2].max(axis=1) / p99 for a, _ in bounds[1:]], axis=1)   # (n, boundaries)
    return {"sequence": sequence, "n": n, "segment_accuracy": correct.mean(axis=0).tolist(), "all_in_order": float(correct.all(axis=1).mean()),
            "boundary_over_p99": float((worst > 1.0).mean()), "boundary_ratio_median": float(np.median(worst)),
            "boundary_ratio_max": float(worst.max())}
