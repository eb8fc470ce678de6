"""Foot contacts: detection, the foot-skating figure, and cleanup (pin feet during contact, re-solve legs).

* **Contact** (per foot joint: LeftFoot, LeftToeBase, RightFoot, RightToeBase): the joint is low and
  slow. It starts when the height is below ``contact_height_m`` (ankle, toe) and the horizontal speed
  below ``contact_speed_mps``, and lasts until height or speed exceed those thresholds times
  ``contact_hysteresis`` (so a contact does not flicker at the threshold); contacts shorter than
  ``contact_min_frames`` are dropped. The floor is y = 0 (docs/architecture.md §2: +Y up; CMU's floor is at 0).
* **Foot skating** (the figure :func:`foot_skating` reports): the project's one definition,
  :func:`motiongen.represent.feet.skating_ratio` (the share of low foot-joint frame pairs that slide).
* **Given contacts**: a generator that knows its contacts (the example-based one takes them from the
  real patches it blends) passes them in; they are used instead of the detection (contacts shorter
  than ``contact_min_frames`` still dropped, wandering ones still split).
* **Grounding** (``ground=True``): the whole clip is shifted vertically so that the contact frames'
  foot joints sit at the heights real planted feet have on the export skeleton
  (``planted_height_m``: ankle, toe; the medians over the contact frames of the CMU training
  motion retargeted onto the mean skeleton, ``benchmarks/planted_heights.py``). A generated clip
  whose feet float or sink as a whole lands on the floor; the shift is limited to
  ``ground_max_shift_m`` and reported as ``ground_offset_m``.
* **Floor** (``floor_min_m``: ankle, toe): after grounding, no foot joint may go below the lowest
  height real planted feet reach (about the 5th percentiles of the same contact frames); frames that dip
  under are lifted to it by the same leg re-solve (``floored_frames`` counts them).
* **Cleanup** (:func:`clean_feet`): during each contact the joint's target is its mean contact
  position; the target blends from the solved position to the pin over ``contact_blend_s`` at both
  ends of the contact (inside it, so the motion outside contacts is untouched: no pops). A pinned toe also moves the ankle target onto the sphere the foot bone
  can reach around it. Each leg is then re-solved in closed form: two-bone analytic IK on hip, knee,
  ankle (law of cosines, the knee kept in its bend plane), the foot aiming at the toe target.
"""

from __future__ import annotations

import numpy as np

from motiongen.core import rotations as R
from motiongen.core.kinematics import global_transforms
from motiongen.core.motion import Motion
from motiongen.ik import _geometry as g
from motiongen.ik.limbs import JOINT as _J, aim as _aim, hinge as _hinge, runs

from motiongen.mocap.canonical import FOOT_JOINTS  # noqa: E402,F401 - the one list (re-exported)
from motiongen.represent.feet import skating_ratio  # noqa: E402


def horizontal_speed(positions: np.ndarray, fps: float) -> np.ndarray:
    """(T, K) horizontal speed (m/s) of positions (T, K, 3); the last frame repeats the one before."""
    if positions.shape[0] < 2:
        return np.zeros(positions.shape[:2])
    v = np.linalg.norm(np.diff(positions[..., [0, 2]], axis=0), axis=-1) * fps
    return np.concatenate([v, v[-1:]], axis=0)


def foot_skating(positions: np.ndarray, fps: float, height_m: float = 0.05, speed_mps: float = 0.5) -> float:
    """Foot skating of foot-joint positions (T, K, 3): :func:`motiongen.represent.feet.skating_ratio`."""
    return skating_ratio(positions, fps, height_m=height_m, speed_mps=speed_mps)


def detect_contacts(positions: np.ndarray, fps: float, heights, speed_mps: float, hysteresis: float = 1.25,
                    min_frames: int = 3, max_drift_m: float | None = None, smooth_frames: int = 0) -> np.ndarray:
    """(T, K) bool contacts of foot joints ``positions`` (T, K, 3), thresholds per joint ``heights`` (K,).

    Hysteresis without a loop over frames: frames that satisfy the strict "on" test set the state, frames
    past the loose "off" test clear it, and the frames between keep the last decided state. A contact
    whose joint wanders more than ``max_drift_m`` from where it started is split there (one frame off),
    so a slow shuffle becomes several pins rather than one far from most of its frames. With
    ``smooth_frames`` > 0 the tests run on positions averaged over +-smooth_frames frames (noisy targets).
    """
    T, K = positions.shape[:2]
    if smooth_frames > 0 and T > 2 * smooth_frames + 1:
        positions = _box_smooth(positions, smooth_frames)
    h = positions[..., 1]
    v = horizontal_speed(positions, fps)
    heights = np.broadcast_to(np.asarray(heights, float), (K,))
    on = (h < heights) & (v < speed_mps)
    off = (h > heights * hysteresis) | (v > speed_mps * hysteresis)
    state = np.where(on, 1, np.where(off, 0, -1))  # -1: undecided, keep previous
    idx = np.where(state >= 0, np.arange(T)[:, None], -1)
    idx = np.maximum.accumulate(idx, axis=0)
    contact = np.where(idx >= 0, np.take_along_axis(state, np.maximum(idx, 0), axis=0), 0) == 1
    if max_drift_m is not None:
        for k in range(K):
            contact[:, k] = _split_drifting(contact[:, k], positions[:, k], max_drift_m)
    if min_frames > 1:
        for k in range(K):
            starts, ends = runs(contact[:, k])
            for s, e in zip(starts, ends):
                if e - s + 1 < min_frames:
                    contact[s:e + 1, k] = False
    return contact


def _box_smooth(x: np.ndarray, r: int) -> np.ndarray:
    """Centered moving average over 2r+1 frames (axis 0), edges padded by repetition."""
    pad = np.concatenate([np.repeat(x[:1], r, axis=0), x, np.repeat(x[-1:], r, axis=0)], axis=0)
    c = np.cumsum(pad, axis=0)
    c = np.concatenate([np.zeros_like(c[:1]), c], axis=0)
    return (c[2 * r + 1:] - c[:-2 * r - 1]) / (2 * r + 1)


def _split_drifting(contact: np.ndarray, pos: np.ndarray, max_drift: float) -> np.ndarray:
    contact = contact.copy()
    starts, ends = runs(contact)
    for s, e in zip(starts, ends):
        while e - s > 1:
            drift = np.linalg.norm(pos[s:e + 1, [0, 2]] - pos[s, [0, 2]], axis=-1)
            over = np.nonzero(drift > max_drift)[0]
            if over.size == 0:
                break
            cut = s + int(over[0])
            contact[cut] = False
            s = cut + 1
    return contact


def pinned_targets(positions: np.ndarray, contact: np.ndarray, blend_frames: int) -> tuple[np.ndarray, np.ndarray]:
    """(targets (T, K, 3), weights (T, K)): each contact's mean position as the target, with weights
    ramping linearly from 0 (the contact's first and last frame) to 1 over ``blend_frames`` frames
    *inside* the contact, so the foot meets and leaves the solved motion exactly at the contact's ends
    (no pops, and an airborne foot is never dragged towards a future pin)."""
    T, K = contact.shape
    targets = positions.copy()
    weights = np.zeros((T, K))
    for k in range(K):
        starts, ends = runs(contact[:, k])
        for s, e in zip(starts, ends):
            t = np.arange(s, e + 1)
            # no ramp where the contact runs to the clip's start or end (nothing to blend with there)
            d_in = t - s if s > 0 else np.full(t.shape, blend_frames)
            d_out = e - t if e < T - 1 else np.full(t.shape, blend_frames)
            w = np.clip(np.minimum(d_in, d_out) / float(max(blend_frames, 1)), 0.0, 1.0)
            pin = positions[s:e + 1, k].mean(axis=0)
            weights[s:e + 1, k] = w
            targets[s:e + 1, k] = (1.0 - w[:, None]) * positions[s:e + 1, k] + w[:, None] * pin
    return targets, weights


def given_contacts(contacts: np.ndarray, feet: np.ndarray, config) -> np.ndarray:
    """Contacts a generator supplied (T, 4), with the detection's cleanup: wandering contacts split,
    short ones dropped."""
    contact = np.array(contacts, dtype=bool, copy=True)
    if contact.shape != feet.shape[:2]:
        raise ValueError(f"contacts must have shape {feet.shape[:2]}, got {contact.shape}")
    for k in range(contact.shape[1]):
        if config.contact_max_drift_m is not None:
            contact[:, k] = _split_drifting(contact[:, k], feet[:, k], config.contact_max_drift_m)
        starts, ends = runs(contact[:, k])
        for s, e in zip(starts, ends):
            if e - s + 1 < config.contact_min_frames:
                contact[s:e + 1, k] = False
    return contact


def ground_offset(feet: np.ndarray, contact: np.ndarray, config) -> float:
    """Vertical shift (m) that puts the contact frames' foot joints (T, 4, 3) at ``planted_height_m``."""
    h_ankle, h_toe = config.planted_height_m
    target = np.array([h_ankle, h_toe, h_ankle, h_toe])
    if not contact.any():
        return 0.0
    gap = (target[None, :] - feet[..., 1])[contact]
    return float(np.clip(np.median(gap), -config.ground_max_shift_m, config.ground_max_shift_m))


#: soft-IK zone (m) below a straight leg where the foot cleanup eases the pin's change of reach (0: off)
SOFT_REACH_M = 0.03


def _soft_reach(D: np.ndarray, L: float) -> np.ndarray:
    """Reach D (m) eased within SOFT_REACH_M of the leg's length L: unchanged below, approaching L without reaching it."""
    s = SOFT_REACH_M
    a = L - s
    return np.where(D > a, a + s * (1.0 - np.exp(-(D - a) / s)), D)


#: the farthest (m) the leg re-solve moves a knee from where the solved motion had it, unless the ankle then misses its
#: pin by more (0: off). Near a straight leg a few mm less reach swing the knee far (a bend of height h over the
#: hip-ankle line needs sqrt(l * dD)): a 6 mm lift from the floor moved a knee 45 mm, 22 mm of a pin at a clip's first
#: frame 87 mm (issue 23: 0.5 % of default frames over 3 cm, nine in ten of them knees). The reach is then taken
#: only as far as keeps the knee within this, or within the ankle's remaining miss where that is larger (the max of
#: the two as small as it can be): a foot 1-2 cm off its pin for a frame or two instead of a knee popping 5-9 cm.
#: A foot the floor lifts by more than FLOOR_FULL_M is still lifted in full.
KNEE_MOVE_M = 0.025
#: a foot target more than this (m) under the floor minimum (the lowest real planted heights) is lifted in full even
#: where the knee must swing for it: that far down it would go into the floor; nearer, it is within real feet's spread
FLOOR_FULL_M = 0.03


def _knee_at(hip: np.ndarray, u: np.ndarray, perp: np.ndarray, D: np.ndarray, l1: float, l2: float) -> np.ndarray:
    """(T, 3) the knee of a two-bone leg from ``hip`` (T, 3) along unit ``u`` (T, 3) to reach D (T,) m, bent towards
    unit ``perp`` (T, 3) (perpendicular to u): the law of cosines, thigh l1 and shin l2 (m)."""
    cos_a = np.clip((l1 * l1 + D * D - l2 * l2) / (2 * l1 * D), -1.0, 1.0)
    return hip + l1 * (cos_a[:, None] * u + np.sqrt(1 - cos_a**2)[:, None] * perp)


def _capped_reach(hip, knee, u, perp, D_from, D_to, l1, l2, cap: float, iterations: int = 24) -> np.ndarray:
    """(T,) the reach on the way from ``D_from`` (the leg's own) to ``D_to`` (what the pin asks) nearest D_to at
    which the re-solved knee (:func:`_knee_at`) lies within max(``cap``, |D_to - reach|) of ``knee`` (T, 3), the
    knee before the cleanup. The knee's move grows and the ankle's miss shrinks along the way, so the frames that
    can be met within the cap are met exactly and the rest found by bisection (vectorised, deterministic)."""
    def fits(D):
        return np.linalg.norm(_knee_at(hip, u, perp, D, l1, l2) - knee, axis=-1) <= np.maximum(cap, np.abs(D_to - D))

    lo, hi = np.zeros(len(D_to)), np.ones(len(D_to))
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        ok = fits(D_from + mid * (D_to - D_from))
        lo, hi = np.where(ok, mid, lo), np.where(ok, hi, mid)
    return np.where(fits(D_to), D_to, D_from + lo * (D_to - D_from))


def clean_feet(motion: Motion, config, contacts: np.ndarray | None = None) -> tuple[Motion, dict]:
    """Pin the feet of an export-skeleton motion during contacts and re-solve the legs (see module doc).

    ``contacts`` (T, 4) bool in FOOT_JOINTS order, when the generator knows them; else detected.
    """
    sk = motion.skeleton
    fps = motion.fps
    g_rot, X = global_transforms(motion)
    idx = [_J[n] for n in FOOT_JOINTS]
    feet = X[:, idx]
    if contacts is not None:
        contact = given_contacts(contacts, feet, config)
    else:
        h_ankle, h_toe = config.contact_height_m
        contact = detect_contacts(feet, fps, [h_ankle, h_toe, h_ankle, h_toe], config.contact_speed_mps,
                                  config.contact_hysteresis, config.contact_min_frames, config.contact_max_drift_m,
                                  int(round(config.contact_smooth_s * fps / 2)))
    feet_before = feet
    shift = ground_offset(feet, contact, config) if config.ground else 0.0
    if shift != 0.0:
        root = np.array(motion.root_positions)
        root[:, 1] += shift
        motion = motion.replace(root_positions=root)
        X = X + np.array([0.0, shift, 0.0])
        feet = X[:, idx]
    blend = max(1, int(round(config.contact_blend_s * fps)))
    targets, weights = pinned_targets(feet, contact, blend)
    floored = 0
    deep = np.zeros(targets.shape[:2], dtype=bool)
    if config.floor_min_m is not None:
        # no foot joint below the floor: where one dips under its lowest real planted height, its target
        # is lifted to it (the leg re-solve below then keeps it there)
        h_ankle, h_toe = config.floor_min_m
        low = np.array([h_ankle, h_toe, h_ankle, h_toe])
        under = targets[..., 1] < low[None, :]
        deep = targets[..., 1] < low[None, :] - FLOOR_FULL_M
        floored = int(under.any(axis=1).sum())
        targets[..., 1] = np.maximum(targets[..., 1], low[None, :])
        weights = np.where(under, 1.0, weights)
    rot = np.array(motion.rotations)
    o = sk.offsets
    Gh = g.soa(R.to_matrix(g_rot[:, 0]))
    straight_rad = np.radians(config.straight_limb_deg)
    for side, (a_k, t_k) in (("Left", (0, 1)), ("Right", (2, 3))):
        upl, leg, foot, toe = (_J[side + n] for n in ("UpLeg", "Leg", "Foot", "ToeBase"))
        w_any = np.maximum(weights[:, a_k], weights[:, t_k])
        if not np.any(w_any > 0):
            continue
        l1, l2, l3 = (float(np.linalg.norm(o[k])) for k in (leg, foot, toe))
        hip, knee = X[:, upl], X[:, leg]
        toe_t = targets[:, t_k]
        ankle_t = targets[:, a_k]
        # a pinned toe holds the ankle on the foot-length sphere around it
        away = ankle_t - toe_t
        on_sphere = toe_t + l3 * away / np.maximum(np.linalg.norm(away, axis=-1, keepdims=True), 1e-9)
        wt = weights[:, t_k][:, None]
        ankle_t = (1 - wt) * ankle_t + wt * on_sphere
        # two-bone analytic IK, knee kept in its bend plane
        reach = ankle_t - hip
        D = np.linalg.norm(reach, axis=-1)
        if SOFT_REACH_M > 0:
            # near a straight leg the knee swings far for a few mm more reach: a pin that pulls the ankle farther
            # from the hip has that increase eased there (soft IK on the increment, so a frame whose pin does not
            # move the ankle keeps its knee); a pin that brings it nearer (the floor lifting a foot) is met in full
            D0 = np.linalg.norm(X[:, foot] - hip, axis=-1)
            D = np.where(D > D0, D0 + _soft_reach(D, l1 + l2) - _soft_reach(D0, l1 + l2), D)
        lo_reach, hi_reach = abs(l1 - l2) + 1e-6, (l1 + l2) * (1 - 1e-9)
        D_c = np.clip(D, lo_reach, hi_reach)
        u = reach / np.maximum(np.linalg.norm(reach, axis=-1), 1e-9)[:, None]
        kv = knee - hip
        perp = kv - np.sum(kv * u, axis=-1, keepdims=True) * u
        pn = np.linalg.norm(perp, axis=-1, keepdims=True)
        flex_world = R.apply(g_rot[:, 0], np.array(config.knee_flexion))
        fallback = flex_world - np.sum(flex_world * u, axis=-1, keepdims=True) * u
        perp = np.where(pn > 1e-6, perp / np.maximum(pn, 1e-12), fallback / np.maximum(np.linalg.norm(fallback, axis=-1, keepdims=True), 1e-12))
        if KNEE_MOVE_M > 0:
            D_own = np.clip(np.linalg.norm(X[:, foot] - hip, axis=-1), lo_reach, hi_reach)
            # a foot the floor lifts is lifted in full (a foot in the floor is worse than a knee that bends for it)
            D_c = np.where(deep[:, a_k] | deep[:, t_k], D_c, _capped_reach(hip, knee, u, perp, D_own, D_c, l1, l2, KNEE_MOVE_M))
        knee_t = _knee_at(hip, u, perp, D_c, l1, l2)
        ankle_c = hip + D_c[:, None] * u
        L1, L2, _, X2, _, _ = _hinge(Gh, g.soa(hip), g.soa(knee_t), g.soa(ankle_c), o[leg], o[foot],
                                     config.knee_flexion, straight_rad, config.hinge_tolerance_m, config.eps_m)
        G_leg = g.matmul(g.matmul(Gh, L1), L2)
        L3, _ = _aim(G_leg, X2, g.soa(toe_t), o[toe], config.eps_m)
        new = {upl: L1, leg: L2, foot: L3}
        sel = w_any > 0
        for k, m in new.items():
            q = g.aos(g.to_quat(m))
            rot[sel, k] = q[sel]
    rot = R.make_continuous(rot / np.linalg.norm(rot, axis=-1, keepdims=True), axis=0)
    cleaned = motion.replace(rotations=rot, meta={**motion.meta, "feet": "cleaned"})
    after = global_transforms(cleaned)[1][:, idx]
    stats = {
        "ground_offset_m": shift,
        "floored_frames": floored,
        "contacts_given": contacts is not None,
        "foot_skating_before": foot_skating(feet_before, fps, config.skate_height_m, config.skate_speed_mps),
        "foot_skating_after": foot_skating(after, fps, config.skate_height_m, config.skate_speed_mps),
        "contact_fraction": {n: float(contact[:, k].mean()) for k, n in enumerate(FOOT_JOINTS)},
        "foot_pin_error_m": float(np.max(np.linalg.norm(after - targets, axis=-1) * (weights >= 1.0))) if weights.size else 0.0,
    }
    return cleaned, stats
