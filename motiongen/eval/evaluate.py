"""``motiongen eval``: real motion and every model, as exported, on the same tables.

Rows:

* **Real (train vs test)**: real training windows against the real test windows — the floor any
  model is measured against.
* **Real, as exported**: the same training windows after the export path (IK onto the mean export
  skeleton, foot cleanup): what the pipeline itself changes.
* one row per model and projection setting: ``n`` generated 4-s clips per repeat (seeds
  ``seed + repeat·n + i``), **as exported** (IK onto the mean export skeleton with the foot cleanup
  and grounding that ``motiongen export`` applies, then forward kinematics back to the 19 feature
  joints), against the same real test windows. Seed models (wgan-gp, vrnn) get a row without and
  one with projection onto the genmm bank (``→ genmm``).

Each cell is the mean ± a 95 % interval (1.96 standard errors) over ``repeats``. Copying figures
compare with the training trials retargeted onto the mean skeleton (the space exported clips live
in); see :func:`copy_reference` and the columns' notes in EVALUATION.md.

**The held-out set** (:class:`HeldOut`): a dataset's test split (a dataset split by trial: the same
subjects are on both sides), its validation and test splits together (``"val+test"``, the default for a
dataset split by subject: ``data prepare --split-by subject`` holds out whole people, and the shared
subset's 5 test subjects alone are few), or a folder of the user's own mocap (``holdout_dir``: BVH and
AMC files, :mod:`motiongen.eval.holdout`). An example-based generator whose bank holds a held-out take
(or, split by subject, a held-out subject's take) is rebuilt from the dataset's training split through
its registered training module first (seconds: :func:`generator_for_split`); a network's weights are used
as shipped and the caption says what they were trained on.

**Kinetic FID** (:func:`motiongen.eval.metrics.kinetic_features`: per-joint speed and acceleration
statistics per 4-s window, root speed and yaw rate) next to the learned and hand-crafted ones, and its
ratio to the Real row's (the real train-vs-held-out floor), per repeat.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from motiongen.errors import ValidationError
from motiongen.eval import metrics as M

WINDOW = 120
from motiongen.core import TRAIN_FPS as FPS  # noqa: E402 - the one 30-fps constant
COPY_HOP = 3          # reference windows for the near-copy test: every 3rd frame of the training trials
VERBATIM_CLIPS = 200  # clips per row (first repeat) for the per-frame verbatim-run search

TABLES = {
    "Distribution (learned and hand-crafted features)": [
        ("fid", "FID ↓", "{:.2f}"), ("kid", "KID ↓", "{:.3f}"), ("precision", "precision ↑", "{:.2f}"),
        ("recall", "recall ↑", "{:.2f}"), ("diversity", "diversity", "{:.2f}"), ("apd", "APD (m)", "{:.3f}"),
        ("fid_hand", "FID hand-crafted ↓", "{:.2f}"), ("fid_kinetic", "FID kinetic ↓", "{:.2f}"),
        ("fid_kinetic_ratio", "kinetic FID / floor ↓", "{:.2f}"),
    ],
    "Motion and feet": [
        ("jitter", "jitter (accel. / real)", "{:.2f}"), ("jerk", "jerk / real", "{:.2f}"),
        ("skating", "foot skating ↓", "{:.3f}"), ("toe_contact", "toe contact share", "{:.2f}"),
        ("penetration", "penetration (mm) ↓", "{:.1f}"), ("floating", "floating (mm)", "{:.1f}"),
        ("bone_std_raw", "bone-length std before IK (mm)", "{:.2f}"), ("bone_std", "bone-length std as exported (mm)", "{:.2f}"),
        ("ik_residual", "IK residual (mm) ↓", "{:.2f}"), ("speed", "mean joint speed (m/s)", "{:.2f}"),
    ],
    "Copying (against the retargeted training trials)": [
        ("nn_dist", "NN dist. to train (m)", "{:.2f}"), ("near_copies", "near copies ↓", "{:.3f}"),
        ("verbatim_median", "longest verbatim run, median (s)", "{:.2f}"),
        ("verbatim_max", "longest verbatim run, max (s)", "{:.2f}"),
    ],
}
METRICS = [m for cols in TABLES.values() for m in cols]
SCALE = {"penetration": 1000.0, "floating": 1000.0, "bone_std": 1000.0, "bone_std_raw": 1000.0, "ik_residual": 1000.0}


@dataclass
class RowResult:
    name: str
    values: dict[str, list[float]] = field(default_factory=dict)
    seconds: float = 0.0

    def add(self, key, value):
        self.values.setdefault(key, []).append(float(value))

    def mean(self, key) -> float:
        return float(np.mean(self.values[key])) if self.values.get(key) else float("nan")

    def cell(self, key, fmt) -> str:
        v = np.array(self.values.get(key, []), dtype=np.float64) * SCALE.get(key, 1.0)
        if v.size == 0:
            return "–"
        mean = v.mean()
        if v.size == 1:
            return fmt.format(mean)
        half = 1.96 * v.std(ddof=1) / np.sqrt(v.size)
        return f"{fmt.format(mean)} ± {fmt.format(half)}"


def _floored_std(x: np.ndarray) -> np.ndarray:
    """Per-dimension std, floored at 1 % of the largest: a ReLU unit that is never active on real
    windows (std 0) must not turn a generated clip's small activation into a huge z-score."""
    std = x.std(axis=0)
    return np.maximum(std, 0.01 * float(std.max()) + 1e-12)


def trial_positions(dataset, split: int | tuple[int, ...], kind: str | None = None) -> list[tuple[int, np.ndarray]]:
    """(trial index, positions (T, 19, 3)) of a split's (or splits') non-mirrored trials, of ``kind``
    only when given (:func:`motiongen.mocap.kinds.kinds_of` of the trial's tags)."""
    from motiongen.mocap.kinds import kinds_of

    splits = (split,) if isinstance(split, (int, np.integer)) else tuple(split)
    pos = dataset["positions"]
    offs = dataset["trial_frame_offsets"]
    tags = dataset["trial_tags"] if kind is not None else None
    return [(k, pos[offs[k]:offs[k + 1]].astype(np.float64)) for k, s in enumerate(dataset["trial_splits"])
            if int(s) in splits and not bool(dataset["trial_mirrored"][k]) and (kind is None or kind in kinds_of(str(tags[k])))]


HELD_OUT_CHOICES = ("auto", "test", "val+test")


def split_by(dataset) -> str:
    """How a prepared dataset was split: "trial" or "subject" (datasets from before the option: trial)."""
    return str(dataset["split_by"]) if "split_by" in dataset else "trial"


@dataclass
class HeldOut:
    """The real motion an eval holds out: ``takes`` (name, positions (T, 19, 3) m at 30 fps), what it is
    (``label``), and for a dataset's splits the trial ids and subjects (empty for a folder)."""

    label: str
    takes: list[tuple[str, np.ndarray]]
    trial_ids: tuple[str, ...] = ()
    subjects: tuple[str, ...] = ()
    splits: tuple[int, ...] = ()
    skipped: tuple[str, ...] = ()


def held_out_splits(dataset, held_out: str = "auto") -> tuple[int, ...]:
    """The split indices held out: "test" (2,), "val+test" (1, 2), "auto": val+test for a dataset split by
    subject, else test."""
    if held_out not in HELD_OUT_CHOICES:
        raise ValidationError(f"held_out must be one of {', '.join(HELD_OUT_CHOICES)}, got {held_out!r}")
    if held_out == "auto":
        held_out = "val+test" if split_by(dataset) == "subject" else "test"
    return (2,) if held_out == "test" else (1, 2)


def held_out_of(dataset, held_out: str = "auto", *, holdout_dir: str | Path | None = None, kind: str | None = None) -> HeldOut:
    """The :class:`HeldOut` set: a folder's takes (``holdout_dir``), else the dataset's held-out splits."""
    if holdout_dir is not None:
        from motiongen.eval.holdout import read_holdout

        takes, skipped = read_holdout(holdout_dir)
        if kind is not None:
            raise ValidationError("a kind cannot be picked from a folder of takes (they carry no tags); leave --kind out")
        return HeldOut(f"{Path(holdout_dir).name}/ ({len(takes)} takes)", takes, skipped=tuple(skipped))
    splits = held_out_splits(dataset, held_out)
    trials = trial_positions(dataset, splits, kind)
    ids, subj = dataset["trial_ids"], dataset["trial_subjects"]
    names = {1: "val", 2: "test"}
    label = "+".join(names[s] for s in splits) + f" split{'s' if len(splits) > 1 else ''}"
    return HeldOut(label, [(str(ids[k]), p) for k, p in trials], tuple(str(ids[k]) for k, _ in trials),
                   tuple(sorted({str(subj[k]) for k, _ in trial_positions(dataset, splits)})), splits)


def cut_windows(trials: list[np.ndarray], hop: int, length: int = WINDOW) -> np.ndarray:
    out = [t[s:s + length] for t in trials for s in range(0, len(t) - length + 1, hop)]
    if not out:
        raise ValidationError(f"no {length}-frame windows in these trials")
    return np.stack(out)


def real_windows(dataset, split: int, hop: int) -> np.ndarray:
    """Feature positions (N, 120, 19, 3) of every window of a split's (non-mirrored) trials at ``hop``."""
    return cut_windows([p for _, p in trial_positions(dataset, split)], hop)


def windows_to_features(positions: np.ndarray) -> np.ndarray:
    from motiongen.represent.features import encode

    return np.stack([encode(p, FPS) for p in positions])


@dataclass
class Exported:
    """Clips as ``motiongen export`` writes them: feature positions (N, T, 19, 3), each clip's mean IK
    residual (N,) m, and the bone-length std of the written 23-joint skeleton (m; 0 = rigid)."""

    positions: np.ndarray
    residual_m: np.ndarray
    bone_std_m: float


def exported(positions: np.ndarray, contacts: np.ndarray | None = None, config=None) -> Exported:
    """What ``motiongen export`` writes, back as feature positions (see :class:`Exported`).

    IK onto the shipped mean export skeleton with the default foot cleanup (contacts as the
    generator gave them, else detected) and grounding, then forward kinematics.
    """
    from motiongen.core.kinematics import positions as fk
    from motiongen.ik import IKConfig, solve
    from motiongen.mocap.canonical import FEATURE_IN_EXPORT, default_export_skeleton

    skel = default_export_skeleton()
    cfg = IKConfig(clean_feet=True) if config is None else config
    out, res, bones = [], [], []
    child = np.arange(1, skel.num_joints)
    for k, p in enumerate(positions):
        r = solve(p, skel, FPS, cfg, contacts=None if contacts is None else contacts[k])
        X = fk(r.motion)
        out.append(X[:, FEATURE_IN_EXPORT])
        res.append(float(np.mean(r.position_error_m)))
        bones.append(float(np.linalg.norm(X[:, child] - X[:, skel.parents[child]], axis=-1).std(axis=0).mean()))
    return Exported(np.stack(out), np.array(res), float(np.mean(bones)))


@dataclass
class CopyReference:
    """The training trials retargeted onto the mean export skeleton, as windows and as frames.

    ``threshold_m`` is the near-copy distance in use: ``held_out_threshold_m`` (the 5th percentile of the
    retargeted held-out windows' distance to their nearest training window: how near held-out takes of
    the *same* people come) where the held-out set shares the training subjects (a dataset split by
    trial), else ``loo_threshold_m`` (the 5th percentile of training windows' distance to the nearest
    window of *another* training trial, the bank's own leave-one-trial-out figure): held-out people come
    much farther than any copy guard means (see EVALUATION.md, held-out subjects)."""

    window_vectors: np.ndarray     # (W, D) pose_sequence_vectors of every COPY_HOP-th window
    frame_poses: np.ndarray        # (R, 55) local poses of every training frame
    frame_trial: np.ndarray        # (R,)
    frame_index: np.ndarray        # (R,)
    threshold_m: float             # the near-copy distance in use (see the class doc)
    test_windows: np.ndarray       # retargeted held-out windows (hop 15), for the Real rows
    held_out_threshold_m: float = float("nan")
    loo_threshold_m: float = float("nan")
    threshold_source: str = "held-out"


LOO_QUERY_HOP = 5   # leave-one-trial-out threshold: every 5th reference window (hop 15 frames) as a query


def leave_one_trial_out_distances(vectors: np.ndarray, trial: np.ndarray, *, every: int = LOO_QUERY_HOP, chunk: int = 256) -> np.ndarray:
    """(ceil(W / every),) distance of every ``every``-th window vector (W, D) to its nearest vector of another trial."""
    import torch

    r = torch.from_numpy(np.asarray(vectors, dtype=np.float32))
    r2 = (r * r).sum(1)
    qi = np.arange(0, len(vectors), every)
    out = np.empty(len(qi))
    trial_t = torch.from_numpy(np.asarray(trial))
    for s in range(0, len(qi), chunk):
        idx = torch.from_numpy(qi[s:s + chunk])
        q = r[idx]
        d2 = (q * q).sum(1)[:, None] + r2[None, :] - 2.0 * q @ r.T
        d2[trial_t[idx][:, None] == trial_t[None, :]] = float("inf")
        out[s:s + chunk] = np.sqrt(np.maximum(d2.min(dim=1).values.double().numpy(), 0.0))
    return out


def copy_reference(dataset, held_out: list[np.ndarray] | None = None, *, threshold: str = "held-out") -> CopyReference:
    """The training trials retargeted, and the near-copy thresholds (see :class:`CopyReference`) from
    ``held_out`` takes (T, 19, 3) (default: the test split's trials) retargeted the same way;
    ``threshold``: "held-out" or "leave-one-trial-out", the one in use."""
    from motiongen.mocap.canonical import default_export_skeleton
    from motiongen.models.genmm.bank import retarget

    skel = default_export_skeleton()
    train = [retarget(p, skel, FPS)[0] for _, p in trial_positions(dataset, 0)]
    held = [p for _, p in trial_positions(dataset, 2)] if held_out is None else held_out
    test = [retarget(p, skel, FPS)[0] for p in held if len(p) >= WINDOW]
    vec = M.pose_sequence_vectors(cut_windows(train, COPY_HOP))
    win_trial = np.concatenate([np.full(len(range(0, len(t) - WINDOW + 1, COPY_HOP)), i) for i, t in enumerate(train) if len(t) >= WINDOW])
    poses = np.concatenate([M.local_poses(t[None], FPS)[0] for t in train])
    trial = np.concatenate([np.full(len(t), i) for i, t in enumerate(train)])
    index = np.concatenate([np.arange(len(t)) for t in train])
    test_w = cut_windows(test, 15)
    d = M.nearest_distances(M.pose_sequence_vectors(test_w), vec)
    held_t = float(np.percentile(d, 5))
    loo_t = float(np.percentile(leave_one_trial_out_distances(vec, win_trial), 5)) if threshold != "held-out" else float("nan")
    used = held_t if threshold == "held-out" else loo_t
    return CopyReference(vec, poses, trial, index, used, test_w, held_t, loo_t, threshold)


class Scorer:
    """The real references of a dataset, and :meth:`score` for one set of clips (every table column)."""

    def __init__(self, data: str | Path, *, seed: int = 0, held_out: str = "auto", holdout_dir: str | Path | None = None,
                 kind: str | None = None, reference: CopyReference | None = None):
        """``held_out``/``holdout_dir``: the held-out set (:func:`held_out_of`); ``kind``: real windows of
        that kind only (train and held-out); ``reference``: a :class:`CopyReference` of the same held-out
        set computed before (it costs a retarget of every training trial)."""
        from motiongen.eval.extractor import load_extractor
        from motiongen.represent.dataset import Dataset

        self.dataset = ds = Dataset(data)
        self.seed = seed
        self.kind = kind
        self.held_out = held_out_of(ds, held_out, holdout_dir=holdout_dir, kind=kind)
        self.extractor = load_extractor()
        self.test_pos = cut_windows([p for _, p in self.held_out.takes], 15)
        all_train = cut_windows([p for _, p in trial_positions(ds, 0)], 60)
        # the Real row's sample: every training window (hop 60), or a kind's (hop 15: a kind has few)
        self.train_pos = all_train if kind is None else cut_windows([p for _, p in trial_positions(ds, 0, kind)], 15)
        # Extractor features are z-scored with the real training windows' statistics (all of them, whatever
        # the kind), so every feature dimension counts alike in FID/KID/precision-recall and the numbers
        # have a readable scale.
        raw_train = self.extractor.features(windows_to_features(all_train))
        self.f_mean, self.f_std = raw_train.mean(axis=0), _floored_std(raw_train)
        self.test_feat = self.features_of(self.test_pos)
        hand_train = M.kinetic_geometric_features(all_train, FPS)
        self.h_mean, self.h_std = hand_train.mean(axis=0), _floored_std(hand_train)
        self.test_hand = self.hand_of(self.test_pos)
        self.accel_real = M.mean_joint_acceleration(self.test_pos, FPS)
        self.jerk_real = M.mean_joint_jerk(self.test_pos, FPS)
        kin_train = M.kinetic_features(all_train, FPS)
        self.k_mean, self.k_std = kin_train.mean(axis=0), _floored_std(kin_train)
        self.test_kin = self.kinetic_of(self.test_pos)
        if reference is None:   # the near-copy threshold: from the whole held-out set, whatever the kind
            whole = self.held_out if kind is None else held_out_of(ds, held_out, holdout_dir=holdout_dir)
            same_people = holdout_dir is None and split_by(ds) == "trial"
            reference = copy_reference(ds, [p for _, p in whole.takes], threshold="held-out" if same_people else "leave-one-trial-out")
        self.ref = reference

    def features_of(self, pos):
        return (self.extractor.features(windows_to_features(pos)) - self.f_mean) / self.f_std

    def hand_of(self, pos):
        return (M.kinetic_geometric_features(pos, FPS) - self.h_mean) / self.h_std

    def kinetic_of(self, pos):
        """Kinetic features (:func:`~motiongen.eval.metrics.kinetic_features`) z-scored with the real training windows'."""
        return (M.kinetic_features(pos, FPS) - self.k_mean) / self.k_std

    def verbatim_runs_s(self, pos: np.ndarray) -> np.ndarray:
        ref = self.ref
        return M.longest_verbatim_runs(M.local_poses(pos, FPS), ref.frame_poses, ref.frame_trial, ref.frame_index) / FPS

    def score(self, row: RowResult, clips, *, raw=None, verbatim: bool = False):
        """Add every metric of ``clips`` to ``row``: an :class:`Exported` (clips as written) or positions
        (N, 120, 19, 3); ``raw``: the clips before IK."""
        seed = self.seed
        pos = clips.positions if isinstance(clips, Exported) else clips
        feat = self.features_of(pos)
        row.add("fid", M.fid(feat, self.test_feat))
        row.add("kid", M.kid(feat, self.test_feat, seed=seed))
        p, r = M.precision_recall(self.test_feat, feat)
        row.add("precision", p)
        row.add("recall", r)
        row.add("diversity", M.diversity(feat, seed=seed))
        row.add("apd", M.apd_m(pos, seed=seed))
        row.add("fid_hand", M.fid(self.hand_of(pos), self.test_hand))
        row.add("fid_kinetic", M.fid(self.kinetic_of(pos), self.test_kin))
        row.add("speed", M.mean_joint_speed_ms(pos, FPS))
        row.add("jitter", M.mean_joint_acceleration(pos, FPS) / self.accel_real)
        row.add("jerk", M.mean_joint_jerk(pos, FPS) / self.jerk_real)
        row.add("skating", M.foot_skating_ratio(pos, FPS))
        row.add("toe_contact", M.toe_contact_share(pos))
        row.add("penetration", M.foot_penetration_m(pos))
        row.add("floating", M.foot_floating_m(pos))
        if isinstance(clips, Exported):  # the bones of the written 23-joint skeleton, and the IK residual
            row.add("bone_std", clips.bone_std_m)
            row.add("ik_residual", float(np.mean(clips.residual_m)))
        if raw is not None:
            row.add("bone_std_raw", M.bone_length_std_m(raw))
        dist = M.nearest_distances(M.pose_sequence_vectors(pos), self.ref.window_vectors)
        row.add("nn_dist", float(np.median(dist)))
        row.add("near_copies", float(np.mean(dist < self.ref.threshold_m)))
        if verbatim:
            runs = self.verbatim_runs_s(pos[:VERBATIM_CLIPS])
            row.add("verbatim_median", float(np.median(runs)))
            row.add("verbatim_max", float(np.max(runs)))

    def real_rows(self, n: int, repeats: int, progress: bool = False) -> list[RowResult]:
        """The two Real rows (see the module doc)."""
        from tqdm import tqdm

        rng = np.random.default_rng(self.seed)
        real = RowResult("Real (train vs test)")
        t0 = time.perf_counter()
        m = min(n, len(self.train_pos))
        for _ in tqdm(range(repeats), desc="Real", disable=not progress):
            idx = rng.choice(len(self.train_pos), m, replace=False)
            self.score(real, self.train_pos[idx], raw=self.train_pos[idx])
        # Copying of real motion: the held-out test windows (retargeted like the reference) against the training trials.
        for key in ("nn_dist", "near_copies"):
            real.values.pop(key, None)
        d = M.nearest_distances(M.pose_sequence_vectors(self.ref.test_windows), self.ref.window_vectors)
        real.add("nn_dist", float(np.median(d)))
        real.add("near_copies", float(np.mean(d < self.ref.threshold_m)))
        runs = self.verbatim_runs_s(self.ref.test_windows)
        real.add("verbatim_median", float(np.median(runs)))
        real.add("verbatim_max", float(np.max(runs)))
        real.seconds = time.perf_counter() - t0
        t0 = time.perf_counter()
        real_x = RowResult("Real, as exported")
        self.score(real_x, exported(self.train_pos), raw=self.train_pos, verbatim=True)
        real_x.seconds = time.perf_counter() - t0
        return [real, real_x]


def generator_for_split(name: str, data: str | Path, held: HeldOut, workdir: str | Path, *, log=print):
    """(generator, note) of a model reference for an eval whose held-out set is ``held``.

    An example-based generator whose bank (its checkpoint's ``meta["trial_ids"]`` / ``["trial_subjects"]``)
    holds a held-out take — or, for a dataset split by subject, any take of a held-out subject — is
    rebuilt from ``data``'s training split through its registered training module
    (``build_checkpoint(data=, out=)``, into ``workdir``), so the eval never scores a bank against motion
    it holds. A network is used as given; the note says what it was trained on when that is not
    ``data`` (it may have seen the held-out subjects)."""
    from motiongen.models import load as load_model
    from motiongen.models import training_module

    gen = load_model(name)
    if not held.splits:          # a folder of the user's own takes: nothing to rebuild from; say if the bank holds them by name
        from pathlib import PurePath

        named = {PurePath(n).stem for n, _ in held.takes} & {str(t) for t in (gen.meta.get("trial_ids") or [])}
        return gen, (f"{name}: its bank holds {len(named)} of the folder's takes by name ({', '.join(sorted(named)[:5])}"
                     f"{', ...' if len(named) > 5 else ''}): not held out from it" if named else "")
    from motiongen.represent.dataset import Dataset

    bank_ids = {str(t) for t in (gen.meta.get("trial_ids") or [])}
    bank_subjects = {str(t) for t in (gen.meta.get("trial_subjects") or [])}
    overlap = bank_ids & set(held.trial_ids)
    people = bank_subjects & set(held.subjects) if split_by(Dataset(data)) == "subject" else set()
    if gen.example_based and (overlap or people):
        out = Path(workdir) / f"{gen.name}-bank"
        t0 = time.perf_counter()
        if not (out / "model.pt").is_file():
            training_module(gen.name).build_checkpoint(data=data, out=out, progress=False, log=lambda *_: None)
        rebuilt = load_model(str(out / "model.pt"))
        why = f"{len(overlap)} held-out takes" if overlap else f"takes of {len(people)} held-out subjects"
        log(f"{name}: its bank holds {why}; rebuilt from {data}'s training split ({time.perf_counter() - t0:.0f} s)")
        return rebuilt, f"{name}: bank rebuilt from {Path(data).name}'s training split (the shipped one holds {why})"
    trained = gen.meta.get("data")
    if not gen.example_based and trained and Path(str(trained)).name != Path(str(data)).name:
        return gen, f"{name}: weights as shipped, trained on {trained} (they may have seen the held-out subjects)"
    return gen, ""


RATIO_KEYS = {"fid_kinetic": "fid_kinetic_ratio", "fid_hand": "fid_hand_ratio", "skating": "skating_ratio"}


def add_ratios(rows: list[RowResult]) -> None:
    """Each row's figures of :data:`RATIO_KEYS` divided, repeat by repeat, by the first (Real) row's mean:
    the floor ratios (kinetic FID / floor, hand-crafted FID / floor, foot skating / real)."""
    floor = rows[0]
    for row in rows:
        for key, ratio in RATIO_KEYS.items():
            base = floor.mean(key)
            if row.values.get(key) and base > 0:
                row.values[ratio] = [v / base for v in row.values[key]]


def evaluate(models: list[str], data: str | Path, *, n: int = 1000, repeats: int = 10, seed: int = 0,
             projection: tuple[bool, ...] = (False, True), progress: bool = True, held_out: str = "auto",
             holdout_dir: str | Path | None = None, kind: str | None = None, log=None,
             reference: CopyReference | None = None, workdir: str | Path | None = None) -> tuple[list[RowResult], dict]:
    """The evaluation rows (see the module doc) and an info dict for the caption.

    ``held_out``/``holdout_dir``: the held-out set (:func:`held_out_of`); ``kind``: clips asked for that
    kind (generators that support kinds) against the real windows of that kind; ``reference``: a
    :class:`CopyReference` of the same held-out set from an earlier call (``info["reference"]``);
    ``workdir``: where rebuilt banks go (kept for the next call with the same data; default a temporary
    folder)."""
    import tempfile

    from tqdm import tqdm

    from motiongen.clips.request import PROJECTOR_MODEL

    log = log or (lambda *_: None)
    scorer = Scorer(data, seed=seed, held_out=held_out, holdout_dir=holdout_dir, kind=kind, reference=reference)
    ref = scorer.ref
    held = scorer.held_out
    info = {"test_windows": len(scorer.test_pos), "train_windows": len(scorer.train_pos),
            "extractor_sha256": scorer.extractor.sha256, "n": n, "repeats": repeats,
            "copy_threshold_m": ref.threshold_m, "copy_windows": len(ref.window_vectors), "held_out": held.label,
            "held_out_takes": len(held.takes), "held_out_subjects": list(held.subjects), "skipped": list(held.skipped),
            "split_by": split_by(scorer.dataset), "kind": kind, "notes": [], "reference": ref}
    rows = scorer.real_rows(n, repeats, progress)
    if held.splits != (2,):
        rows[0].name = "Real (train vs held-out)"
    with tempfile.TemporaryDirectory(prefix="motiongen-eval-") as scratch:
        tmp = Path(workdir) / Path(data).stem if workdir is not None else Path(scratch)
        projector = None
        for name in models:
            gen, note = generator_for_split(name, data, held, tmp, log=log)
            if note:
                info["notes"].append(note)
            settings = (False,) if gen.example_based else projection
            for project in settings:
                if project and projector is None:
                    projector, note = generator_for_split(PROJECTOR_MODEL, data, held, tmp, log=log)
                    if note and note not in info["notes"]:
                        info["notes"].append(note)
                row = RowResult(f"{name} → {PROJECTOR_MODEL}" if project else name)
                t0 = time.perf_counter()
                for r in tqdm(range(repeats), desc=row.name, disable=not progress):
                    if kind is not None and gen.supports_kinds:
                        batch = gen.sample(n, WINDOW / FPS, seed=seed + r * n, kinds=[kind])
                    else:
                        batch = gen.sample(n, WINDOW / FPS, seed=seed + r * n)
                    if project:
                        batch = projector.project(batch)
                    if not np.all(np.isfinite(batch.positions)):
                        raise ValidationError(f"model {name} produced NaN positions")
                    scorer.score(row, exported(batch.positions, batch.contacts), raw=batch.positions, verbatim=(r == 0))
                row.seconds = time.perf_counter() - t0
                rows.append(row)
    add_ratios(rows)
    return rows, info


ACCEPTANCE = (("fid_kinetic_ratio", "kinetic FID / floor", "≤ 1.3", lambda v: v <= 1.3, "{:.2f}"),
              ("skating_ratio", "foot skating / real", "≤ 1.1", lambda v: v <= 1.1, "{:.2f}"),
              ("jitter", "jitter", "0.8–1.2", lambda v: 0.8 <= v <= 1.2, "{:.2f}"),
              ("near_copies", "near copies", "≤ 5 %", lambda v: v <= 0.05, "{:.1%}"))


def acceptance_markdown(rows: list[RowResult], label: str = "") -> str:
    """One line per model row: issue 23's held-out acceptance figures (the means) and whether each is met."""
    head = "| " + (label or "row") + " | " + " | ".join(f"{t} ({target})" for _, t, target, _, _ in ACCEPTANCE) + " |"
    lines = [head, "|---" * (len(ACCEPTANCE) + 1) + "|"]
    for row in rows:
        cells = []
        for key, _, _, ok, fmt in ACCEPTANCE:
            v = row.mean(key)
            cells.append("–" if not np.isfinite(v) else fmt.format(v) + ("" if row is rows[0] else (" met" if ok(v) else " **not met**")))
        lines.append(f"| {row.name} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def table_markdown(rows: list[RowResult]) -> str:
    parts = []
    for title, cols in TABLES.items():
        head = "| | " + " | ".join(label for _, label, _ in cols) + " |"
        sep = "|---" * (len(cols) + 1) + "|"
        lines = [f"**{title}**", "", head, sep]
        for row in rows:
            lines.append(f"| **{row.name}** | " + " | ".join(row.cell(k, fmt) for k, _, fmt in cols) + " |")
        parts.append("\n".join(lines))
    return "\n\n".join(parts)
