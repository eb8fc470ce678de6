"""Clip health against real takes of the same kind (issue 23): pace and facing, loop seams, opening
states, frozen holds and IK errors per frame.

Clips are made as every asset is: ``build_request(AssetGroup(...))`` then ``make_clips`` (the generator the
registry loads for the model reference, IK onto the export skeleton, loops as rings), and measured on the
Motion the writers get (30 fps). Real takes of a kind are a prepared dataset's trials by their tags
(:func:`real_takes`), scaled to the export skeleton's leg length — what retargeting onto it does to
their heights and speeds — so both sides are on one body size. Every figure is in meters, seconds and
degrees; positions are (T, 19, 3) feature joints (or (T, 23, 3) export joints for the seams).

* :func:`pace_facing` — per kind, the median root (Hips) horizontal speed and the median angle between
  the pelvis facing and the direction of travel (:func:`motiongen.eval.metrics.pace_and_facing`, on
  frames moving faster than :data:`~motiongen.eval.metrics.MOVING_MPS`), generated against real.
* :func:`seam_health` — per loop, whether the seam's per-joint position and velocity change stay within
  the clip's own 95th percentile at every joint (:func:`motiongen.eval.metrics.loop_seam`).
* :func:`opening_thresholds` / :func:`opening_flags` — implausible first frames, with thresholds read off
  the real takes of the kind (see :class:`OpeningThresholds`).
* :func:`longest_holds_s` — frozen holds (:func:`motiongen.eval.metrics.longest_hold_frames`).
* :func:`ik_frame_errors` — the IK's largest joint error per frame (``clip.result.position_error_m``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from motiongen.core import TRAIN_FPS as FPS
from motiongen.eval import metrics as M
from motiongen.mocap.canonical import FEATURE_JOINTS

#: kinds whose clips may open in the air (no "mid-air" flag for them)
JUMPING_KINDS = ("jump", "acrobatics")
#: kinds that travel: their clips should open moving (a run runs unless asked to start)
TRAVELLING_KINDS = ("walk", "run")
#: the opening: the first half second (frames at 30 fps)
OPENING_FRAMES = 15
#: the acceptance's "kinds with at least 2 min of data"
ACCEPTANCE_KIND_SECONDS = 120.0
_FOOT = [FEATURE_JOINTS.index(n) for n in ("LeftFoot", "LeftToeBase", "RightFoot", "RightToeBase")]
_F = {n: i for i, n in enumerate(FEATURE_JOINTS)}


# ---- making clips and reading real takes -----------------------------------------------------------

def make_kind_clips(kind: str | None, n: int, seconds: float, seed: int = 0, *, loop: bool = False, model: str = "default",
                    chunk: int = 16) -> list:
    """``n`` clips (:class:`~motiongen.clips.Clip`) of ``kind`` (None: any motion), seeds ``seed .. seed + n - 1``,
    made as assets are (``build_request(AssetGroup(kind=[kind], seconds=, loop=))`` + ``make_clips``), in
    chunks of ``chunk`` seeds."""
    from motiongen.clips import build_request, make_clips
    from motiongen.schemas.job import AssetGroup

    request = build_request(AssetGroup(model=model, kind=[kind] if kind else None, seconds=seconds, loop=loop))
    out = []
    for s in range(0, n, chunk):
        seeds = list(range(seed + s, seed + min(n, s + chunk)))
        out += make_clips(request, seeds, indices=[x - seed for x in seeds])
    return out


def clip_feature_positions(clip) -> np.ndarray:
    """(T, 19, 3) m: the feature joints of a clip's Motion (export skeleton, forward kinematics)."""
    from motiongen.core.kinematics import positions as fk
    from motiongen.mocap.canonical import FEATURE_IN_EXPORT

    return fk(clip.motion)[:, FEATURE_IN_EXPORT]


def export_leg_length() -> float:
    """Mean thigh + shin length (m) of the shipped export skeleton."""
    from motiongen.mocap.canonical import default_export_skeleton

    sk = default_export_skeleton()
    o = sk.offsets
    return float(np.mean([np.linalg.norm(o[sk.index(s + "Leg")]) + np.linalg.norm(o[sk.index(s + "Foot")]) for s in ("Left", "Right")]))


def leg_length(positions: np.ndarray) -> float:
    """Mean thigh + shin length (m) of feature positions (T, 19, 3), left and right averaged."""
    P = np.asarray(positions, dtype=np.float64)
    return float(np.mean([np.linalg.norm(P[:, _F[s + "Leg"]] - P[:, _F[s + "UpLeg"]], axis=-1).mean()
                          + np.linalg.norm(P[:, _F[s + "Foot"]] - P[:, _F[s + "Leg"]], axis=-1).mean() for s in ("Left", "Right")]))


def real_takes(dataset, kind: str | None, *, splits=(0, 1, 2), scaled: bool = True, min_frames: int = OPENING_FRAMES + 1
               ) -> list[tuple[str, np.ndarray]]:
    """(trial id, positions (T, 19, 3) m) of a dataset's non-mirrored trials of ``kind`` (None: all) in
    ``splits``; ``scaled``: about the world origin by the export skeleton's leg length over the trial's
    (the floor stays at y = 0; heights, strides and speeds as on the export skeleton)."""
    from motiongen.eval.evaluate import trial_positions

    legs = export_leg_length() if scaled else 1.0
    out = []
    for k, P in trial_positions(dataset, tuple(splits), kind):
        if len(P) >= min_frames:
            out.append((str(dataset["trial_ids"][k]), P * (legs / leg_length(P)) if scaled else P))
    return out


def bank_kind_seconds(model: str = "default") -> dict[str, float]:
    """{kind: seconds of the model's bank's takes of the kind} (empty when its checkpoint records no tags)."""
    from motiongen.clips.request import generator_for
    from motiongen.mocap.kinds import KINDS, kinds_of

    gen = generator_for(model)
    tags = gen.meta.get("trial_tags") or []
    offs = getattr(getattr(gen, "net", None), "offsets", None)
    if offs is None or len(tags) != len(offs) - 1:
        return {}
    lengths = np.diff(np.asarray(offs.cpu().numpy() if hasattr(offs, "cpu") else offs)) / gen.fps
    return {k: float(sum(L for L, t in zip(lengths, tags) if k in kinds_of(t))) for k in KINDS}


# ---- pace and facing ---------------------------------------------------------------------------------

@dataclass
class PaceFacing:
    """Pooled per-frame figures of a set of clips or takes: root speed (m/s) of every frame, the
    facing-vs-travel angle (degrees) of the moving frames, and each clip's (take's) median speed."""

    speed: np.ndarray
    angle: np.ndarray
    clip_median_speed: np.ndarray

    @property
    def median_speed(self) -> float:
        return float(np.median(self.speed)) if self.speed.size else float("nan")

    @property
    def median_angle(self) -> float:
        return float(np.median(self.angle)) if self.angle.size else float("nan")

    def angle_quartiles(self) -> tuple[float, float]:
        return tuple(float(x) for x in np.percentile(self.angle, [25, 75])) if self.angle.size else (float("nan"),) * 2

    def clip_quartiles(self) -> tuple[float, float]:
        c = self.clip_median_speed
        return tuple(float(x) for x in np.percentile(c, [25, 75])) if c.size else (float("nan"),) * 2

    @property
    def moving_share(self) -> float:
        return float(self.angle.size / self.speed.size) if self.speed.size else float("nan")


def pace_facing(takes: list[np.ndarray], fps: float = FPS) -> PaceFacing:
    """:class:`PaceFacing` of clips or takes, each (T, 19, 3) m (any lengths of at least
    :data:`~motiongen.eval.metrics.PACE_SPAN_FRAMES` frames; shorter ones are left out)."""
    speeds, angles, medians = [], [], []
    for P in takes:
        if len(P) < M.PACE_SPAN_FRAMES:
            continue
        s, a = M.pace_and_facing(np.asarray(P)[None], fps)
        speeds.append(s[0])
        angles.append(a[0][np.isfinite(a[0])])
        medians.append(float(np.median(s[0])))
    cat = (lambda x: np.concatenate(x) if x else np.zeros(0))
    return PaceFacing(cat(speeds), cat(angles), np.array(medians))


# ---- loop seams --------------------------------------------------------------------------------------

def seam_health(clips) -> list[dict]:
    """:func:`motiongen.eval.metrics.loop_seam` of each loop clip, on its 23 export joints (world, m), the
    root travel per cycle from the clip's loop record taken out; plus ``worst_pose``/``worst_velocity``
    (max over joints of seam / p95) and the joints named ``worst_joint``."""
    from motiongen.clips.engine import loop_travel
    from motiongen.core.kinematics import positions as fk

    out = []
    for clip in clips:
        loop = clip.motion.meta.get("loop")
        travel = loop_travel(loop) if isinstance(loop, dict) else None
        r = M.loop_seam(fk(clip.motion), travel)
        rp = r["pose"] / np.maximum(r["pose_p95"], 1e-9)
        rv = r["velocity"] / np.maximum(r["velocity_p95"], 1e-9)
        names = clip.motion.skeleton.names
        r.update(worst_pose=float(rp.max()), worst_velocity=float(rv.max()),
                 worst_joint=names[int(np.argmax(np.maximum(rp, rv)))], travel_m=float(np.linalg.norm(np.asarray(travel)[[0, 2]])) if travel is not None else 0.0)
        out.append(r)
    return out


# ---- openings ------------------------------------------------------------------------------------------

@dataclass
class OpeningThresholds:
    """What an opening is measured against, from the real takes of a kind (scaled, all their frames):

    * ``hips_high_m``: the 99th percentile of the Hips' height — a clip whose frame 0 is above it opens
      with the hips higher than the kind's real motion has them 99 % of the time;
    * ``feet_off_m``: the 99th percentile of the lowest foot joint's height (both feet off the floor);
    * ``crouch_m``: the 1st percentile of the Hips' mean height over a half second (any 15 frames of a
      take) — a clip whose first half second is lower opens crouched;
    * ``slow_mps``: half the kind's median root speed — a travelling kind's clip whose first half second is
      slower opens standing (None for kinds that do not travel)."""

    kind: str | None
    hips_high_m: float
    feet_off_m: float
    crouch_m: float
    slow_mps: float | None
    real_frames: int


def _rolling_mean(x: np.ndarray, w: int) -> np.ndarray:
    c = np.concatenate([[0.0], np.cumsum(x)])
    return (c[w:] - c[:-w]) / w


def opening_thresholds(takes: list[np.ndarray], kind: str | None) -> OpeningThresholds:
    """:class:`OpeningThresholds` of a kind's real takes (T, 19, 3) m (scaled to the export skeleton)."""
    hips = np.concatenate([P[:, 0, 1] for P in takes])
    feet = np.concatenate([P[:, _FOOT, 1].min(axis=1) for P in takes])
    crouch = np.concatenate([_rolling_mean(P[:, 0, 1], OPENING_FRAMES) for P in takes if len(P) >= OPENING_FRAMES])
    slow = None
    if kind in TRAVELLING_KINDS:
        slow = 0.5 * pace_facing(takes).median_speed
    return OpeningThresholds(kind, float(np.percentile(hips, 99)), float(np.percentile(feet, 99)), float(np.percentile(crouch, 1)),
                             slow, int(hips.size))


def opening_flags(P: np.ndarray, th: OpeningThresholds, start: int = 0, fps: float = FPS) -> dict[str, bool]:
    """Flags of the opening at frame ``start`` of positions (T, 19, 3) m: ``hips_high``, ``feet_off``
    (frame ``start``), ``crouched`` (the half second from it), ``slow`` (its mean root speed, travelling
    kinds), and ``implausible``: any of them that applies to the kind (mid-air ones not for jumping kinds)."""
    f0 = P[start]
    first = P[start:start + OPENING_FRAMES]
    flags = {"hips_high": bool(f0[0, 1] > th.hips_high_m), "feet_off": bool(f0[_FOOT, 1].min() > th.feet_off_m),
             "crouched": bool(first[:, 0, 1].mean() < th.crouch_m), "slow": False}
    if th.slow_mps is not None and len(first) >= 2:
        step = np.linalg.norm(np.diff(first[:, 0, :][:, [0, 2]], axis=0), axis=-1).mean() * fps
        flags["slow"] = bool(step < th.slow_mps)
    airborne = (flags["hips_high"] or flags["feet_off"]) and th.kind not in JUMPING_KINDS
    flags["implausible"] = bool(airborne or flags["crouched"] or flags["slow"])
    return flags


def real_opening_rates(takes: list[np.ndarray], th: OpeningThresholds, hop: int = 5) -> tuple[dict[str, float], dict[str, float]]:
    """({flag: share} of the real takes' own first frames, {flag: share} over openings at every ``hop``-th
    frame of them): what a clip would show if it opened where a real take does, or anywhere in one."""
    firsts = [opening_flags(P, th) for P in takes if len(P) > OPENING_FRAMES]
    anywhere = [opening_flags(P, th, s) for P in takes for s in range(0, len(P) - OPENING_FRAMES, hop)]
    share = (lambda rows: {k: float(np.mean([r[k] for r in rows])) if rows else float("nan")
                           for k in ("hips_high", "feet_off", "crouched", "slow", "implausible")})
    return share(firsts), share(anywhere)


# ---- holds and IK --------------------------------------------------------------------------------------

def longest_holds_s(takes: list[np.ndarray], fps: float = FPS) -> np.ndarray:
    """(K,) seconds of each clip's or take's longest frozen hold (:func:`~motiongen.eval.metrics.longest_hold_frames`)."""
    return np.array([M.longest_hold_frames(np.asarray(P)[None], fps)[0] / fps for P in takes])


def ik_frame_errors(clips) -> np.ndarray:
    """(sum of T,) m: each frame's largest feature-joint IK error (``clip.result.position_error_m``, (T, 19))."""
    return np.concatenate([np.asarray(c.result.position_error_m, dtype=np.float64).reshape(len(c.result.position_error_m), -1).max(axis=1)
                           for c in clips])
