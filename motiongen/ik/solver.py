"""Closed-form inverse kinematics: 19 feature-joint positions -> rotations on the 23-joint export skeleton.

See :func:`solve` for the method, its preconditions and what it cannot recover.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from motiongen.core.motion import Motion
from motiongen.core.skeleton import Skeleton
from motiongen.errors import IKError
from motiongen.ik import _geometry as g
from motiongen.mocap.canonical import EXPORT_HIERARCHY, EXPORT_JOINTS, FEATURE_IN_EXPORT, FEATURE_JOINTS

from motiongen.ik.limbs import FEATURE as _F, JOINT as _J, aim as _aim, hinge as _hinge  # noqa: E402
_EXPORT_PARENTS = np.array([-1 if p is None else EXPORT_JOINTS.index(p) for _, p in EXPORT_HIERARCHY])
# Feature joints whose export parent is also a feature joint: their distance to it is a rigid bone.
_RIGID_FEATURE_BONES = tuple(
    (_F[n], _F[EXPORT_JOINTS[_EXPORT_PARENTS[_J[n]]]]) for n in FEATURE_JOINTS[1:]
    if EXPORT_JOINTS[_EXPORT_PARENTS[_J[n]]] in _F
)
# Bones whose rest offset must not be zero (the solver aims them at targets).
_AIMED = ("LeftUpLeg", "RightUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase", "RightLeg", "RightFoot", "RightToeBase",
          "Spine", "Spine1", "Neck1", "Head", "LeftArm", "LeftForeArm", "LeftHand", "RightArm", "RightForeArm",
          "RightHand")


@dataclass(frozen=True)
class IKConfig:
    """Settings of :func:`solve` (defaults suit CMU-like targets at any fps).

    Closed form:
        hips_spine_weight: weight of the Hips->Spine direction in the pelvis fit, next to the two hip
            vectors (weight 1 each). 0 (default) fits the pelvis to the hip vectors alone: they are rigid
            (CMU's lhipjoint has no DOF) and not parallel, so they fix it exactly, and LowerBack takes the
            whole back bend. >0 trades exactness for less pelvis jitter on noisy targets (SVD path, slower).
        spine_twist_split: shares of the twist about the spine that LowerBack and Spine take (Spine1 keeps
            the rest). Positions do not determine it; an even split keeps each joint close to rest.
        straight_limb_deg: knees and elbows bent less than this are "nearly straight": their bend plane
            (hence the thigh's / upper arm's twist) comes from the neighbouring bent frames.
        hinge_tolerance_m: how far (meters, at the ankle / wrist) a nearly straight limb may miss its target
            to keep the interpolated bend plane (5e-5: exact targets stay exact to 0.05 mm).
        noise_factor, hinge_smooth_frames: on noisy targets the tolerance rises to ``noise_factor`` times
            the targets' estimated noise (median scatter of the rigid bones' lengths, 0 for FK targets), and
            the bend plane's twist is averaged over +-``hinge_smooth_frames``, so noisy, nearly straight
            limbs do not twist-jitter or flip.
        knee_flexion, elbow_flexion: rest-pose direction the foot / hand moves when the knee / elbow
            flexes (CMU: knees bend backward; elbows forward and 30 degrees up, the CMU ASF hinge axes).
        thorax_iterations, thorax_damping, thorax_noise_damping, thorax_linear_damping: placing the thorax
            (Spine1's rotation) so the rigid neck and clavicle bones reach Neck1 and both arms: a damped
            linear solve for the thorax point (``thorax_linear_damping * noise^2``) and Gauss-Newton steps
            (damping ``thorax_damping + thorax_noise_damping * noise^2``, m^2 per rad^2) that keep it near
            the best fit where the targets leave it free. Where Spine1 lies in the plane of Neck1 and both
            arms the linear solve cannot tell the thorax point's forward lean, and the steps start far off: six
            reach the exact fit there (two left the neck and shoulders up to 0.2 m off in such a frame). Each
            step is kept only where it lowers the frame's cost (Levenberg-Marquardt, :func:`_thorax`): where the
            arms' targets are wider apart than the clavicles reach (real takes on the mean skeleton) plain
            steps overshot and the head and arms jittered, more with every step.
        eps_m: joints closer than this are coincident (no direction): see :func:`solve`.
        nan_policy: "raise" (IKError naming frames and joints) or "interpolate" (linear in time per joint;
            a joint with no finite frame at all still raises).
    Refinement (``refine=True``, torch; see :mod:`motiongen.ik.refine`):
        refine_iterations (L-BFGS), refine_smoothness, refine_prior, refine_device ("auto": CUDA if
        available, else CPU).
    Foot cleanup (``clean_feet=True``, see :mod:`motiongen.ik.feet`):
        contact_height_m (ankle, toe), contact_speed_mps, contact_hysteresis, contact_min_frames,
        contact_max_drift_m (split a contact that wanders), contact_smooth_s (detection on smoothed
        positions), contact_blend_s; ground (shift the clip so planted feet sit at planted_height_m:
        ankle, toe; at most ground_max_shift_m); floor_min_m (ankle, toe: no foot joint lower; None: off);
        skating is measured with skate_height_m / skate_speed_mps.
    """

    hips_spine_weight: float = 0.0
    spine_twist_split: tuple[float, float] = (1.0 / 3.0, 1.0 / 3.0)
    straight_limb_deg: float = 15.0
    hinge_tolerance_m: float = 5e-5
    noise_factor: float = 3.0
    hinge_smooth_frames: int = 3
    knee_flexion: tuple[float, float, float] = (0.0, 0.0, -1.0)
    elbow_flexion: tuple[float, float, float] = (0.0, 0.5, 0.8660254037844386)
    thorax_iterations: int = 6   # 2 left a frame whose Spine1 lies in the plane of Neck1 and the arms 0.2 m off (issue 23)
    thorax_damping: float = 1e-7
    thorax_noise_damping: float = 10.0
    thorax_linear_damping: float = 100.0
    eps_m: float = 1e-6
    nan_policy: str = "raise"

    refine: bool = False
    refine_iterations: int = 25
    refine_smoothness: float = 0.05
    refine_prior: float = 1e-3
    refine_device: str = "auto"

    clean_feet: bool = False
    contact_height_m: tuple[float, float] = (0.10, 0.06)
    contact_speed_mps: float = 0.6
    contact_hysteresis: float = 1.25
    contact_min_frames: int = 3
    contact_max_drift_m: float = 0.02
    contact_smooth_s: float = 0.1
    contact_blend_s: float = 0.1
    ground: bool = True
    planted_height_m: tuple[float, float] = (0.079, 0.042)
    ground_max_shift_m: float = 0.15
    floor_min_m: tuple[float, float] | None = (0.060, 0.030)
    skate_height_m: float = 0.05
    skate_speed_mps: float = 0.5

    def __post_init__(self):
        if self.nan_policy not in ("raise", "interpolate"):
            raise IKError(f"nan_policy must be 'raise' or 'interpolate', got {self.nan_policy!r}")
        if len(self.spine_twist_split) != 2 or sum(self.spine_twist_split) > 1.0 + 1e-9 or min(self.spine_twist_split) < 0:
            raise IKError(f"spine_twist_split must be two non-negative shares summing to at most 1, got {self.spine_twist_split}")

    def replace(self, **changes) -> "IKConfig":
        return replace(self, **changes)


@dataclass(frozen=True, eq=False)
class IKResult:
    """What :func:`solve` returns.

    Attributes:
        motion: the rotations on the given export skeleton (root_positions = the Hips targets).
        position_error_m: (T, 19) distance of each solved feature joint from its target, meters (targets
            shifted by ``stats['ground_offset_m']`` when the foot cleanup grounded the clip).
        bone_length_error_m: (19,) mean over frames of how far each target lies from the sphere its rigid
            bone can reach (| |target - solved parent| - bone length |); 0 for the root. The part of the
            position error that no rotation can remove.
        stats: figures: ``max_position_error_m``, ``mean_position_error_m``, ``noise_m`` (estimated target
            noise), ``straight_fraction`` per limb, ``coincident_frames`` per joint, and with the options
            ``foot_skating_before/after``, ``contact_fraction``, ``refine_*``.
    """

    motion: Motion
    position_error_m: np.ndarray
    bone_length_error_m: np.ndarray
    stats: dict[str, Any] = field(default_factory=dict)

    def summary(self) -> str:
        s = self.stats
        text = (f"position error max {s['max_position_error_m'] * 1000:.4g} mm, mean {s['mean_position_error_m'] * 1000:.4g} mm; "
                f"bone length error max {float(np.max(self.bone_length_error_m)) * 1000:.4g} mm")
        if "foot_skating_before" in s:
            text += f"; foot skating {s['foot_skating_before']:.3f} -> {s['foot_skating_after']:.3f}"
        return text


# ----------------------------------------------------------------------------------------------------
# input checks


def _check_skeleton(skeleton: Skeleton) -> None:
    if not isinstance(skeleton, Skeleton):
        raise IKError(f"skeleton must be a Skeleton, got {type(skeleton).__name__}")
    if skeleton.names != EXPORT_JOINTS or not np.array_equal(skeleton.parents, _EXPORT_PARENTS):
        raise IKError(
            "IK solves onto the 23-joint export skeleton (names and parents of motiongen.mocap.canonical.EXPORT_JOINTS); "
            f"got joints {list(skeleton.names)[:6]}... — use export_skeleton_from(subject) or default_export_skeleton()"
        )
    short = [n for n in _AIMED if np.linalg.norm(skeleton.offsets[_J[n]]) < 1e-6]
    if short:
        raise IKError(f"the export skeleton has zero-length bones {short}; IK needs their rest directions")


def _check_targets(targets, config: IKConfig) -> np.ndarray:
    try:
        P = np.array(targets, dtype=np.float64)
    except (TypeError, ValueError):
        raise IKError("targets must be a numeric array of shape (T, 19, 3)") from None
    if P.ndim != 3 or P.shape[1:] != (len(FEATURE_JOINTS), 3) or P.shape[0] == 0:
        raise IKError(f"targets must have shape (T, {len(FEATURE_JOINTS)}, 3) in FEATURE_JOINTS order, got {P.shape}")
    if np.isfinite(P.sum()):
        return P
    bad = ~np.all(np.isfinite(P), axis=-1)
    if bad.any():
        if config.nan_policy == "interpolate":
            P = _interpolate_missing(P, bad)
        else:
            frames, joints = np.nonzero(bad)
            names = sorted({FEATURE_JOINTS[j] for j in joints}, key=FEATURE_JOINTS.index)
            shown = ", ".join(str(f) for f in np.unique(frames)[:10])
            more = "" if np.unique(frames).size <= 10 else f" (and {np.unique(frames).size - 10} more)"
            raise IKError(
                f"targets contain NaN or inf at {bad.sum()} joint positions: frames {shown}{more}; joints {names} "
                "(pass IKConfig(nan_policy='interpolate') to fill gaps linearly in time)"
            )
    return P


def _interpolate_missing(P: np.ndarray, bad: np.ndarray) -> np.ndarray:
    P = P.copy()
    t = np.arange(P.shape[0])
    for j in range(P.shape[1]):
        ok = ~bad[:, j]
        if not ok.any():
            raise IKError(f"targets of joint {FEATURE_JOINTS[j]} are NaN in every frame; nothing to interpolate from")
        if ok.all():
            continue
        for k in range(3):
            P[~ok, j, k] = np.interp(t[~ok], t[ok], P[ok, j, k])
    return P


def estimate_noise(P: np.ndarray, skeleton: Skeleton) -> float:
    """Median scatter (m) of the rigid feature bones' target lengths around the skeleton's rest lengths.

    ``P`` is (T, 19, 3). 0 for targets made by FK on the same skeleton; about the noise level otherwise.
    """
    lengths = skeleton.bone_lengths()
    if P.shape[0] > 2000:  # a median over 2000 evenly spread frames is plenty
        P = P[np.linspace(0, P.shape[0] - 1, 2000).astype(int)]
    errs = [np.abs(np.linalg.norm(P[:, c] - P[:, p], axis=-1) - lengths[FEATURE_IN_EXPORT[c]]) for c, p in _RIGID_FEATURE_BONES]
    return float(np.median(np.stack(errs)))


# ----------------------------------------------------------------------------------------------------
# per-joint pieces; batches are component-major (vectors (3, T), matrices (3, 3, T)), see _geometry


def _thorax(G_init, X_s1, offsets, targets, lengths, iterations, damping):
    """Spine1's global rotation (3, 3, T): damped Gauss-Newton on the rigid in-between bones, near ``G_init``,
    each step kept only where it lowers the frame's cost (Levenberg-Marquardt).

    The cost of a frame is ``sum_i (|X_s1 + G o_i - c_i| - r_i)^2 + damping * |omega|^2`` (m^2): the in-between
    joints (Neck, clavicles; offsets ``o_i``, m) at their bone lengths ``r_i`` (m) from their children's targets
    ``c_i`` (3, T) m world, and the prior on ``omega`` (3, T) rad, the summed steps from ``G_init`` (holds what
    the residuals do not see: twist about the neck, the second-order forward lean). ``damping`` in m^2 per rad^2.

    Why the step control: where the targets disagree with the rigid bones (real takes on the mean skeleton)
    the residuals stay large and the plain Gauss-Newton step, which neglects them, overshoots: it swung the
    thorax 20-50 degrees every step, a different way every frame, and the more steps the more of the arms and
    head that jitter reached (real CMU windows as exported, 6 steps: acceleration of Neck1 2.15x, Head 1.8x
    the takes' own). A rejected step raises the frame's extra damping ``mu`` (shorter, steeper steps); an
    accepted one lowers it, so consistent targets still converge in a few steps.
    """
    def cost(G, omega):
        c = damping * g.dot(omega, omega)
        for o, t, r in zip(offsets, targets, lengths):
            c = c + (g.norm(X_s1 + g.matvec(G, o) - t) - r) ** 2
        return c

    G = G_init
    T = X_s1.shape[1]
    omega = np.zeros((3, T))
    mu = np.zeros(T)              # extra damping per frame (m^2 per rad^2), raised where a step was rejected
    current = cost(G, omega)
    for _ in range(iterations):
        A = g.eye(T) * damping
        b = -damping * omega
        for o, c, r in zip(offsets, targets, lengths):
            y = g.matvec(G, o)
            e = X_s1 + y - c
            dist = g.norm(e)
            Jr = g.cross(y, e / np.maximum(dist, 1e-12))
            A = A + Jr[:, None] * Jr[None, :]
            b = b - Jr * (dist - r)
        delta = g.solve3(A + g.eye(T) * mu, b)
        ang = g.norm(delta)
        G_new = g.matmul(g.axis_angle(delta / np.maximum(ang, 1e-300), ang), G)
        trial = cost(G_new, omega + delta)
        ok = trial <= current
        G = np.where(ok, G_new, G)
        omega = np.where(ok, omega + delta, omega)
        current = np.where(ok, trial, current)
        # on a rejected step: at least a tenth of the Gauss-Newton curvature (the trace / 3 of A), then 4x
        mu = np.where(ok, 0.25 * mu, np.maximum(4.0 * mu, 0.1 * (A[0, 0] + A[1, 1] + A[2, 2]) / 3.0))
    return G


def _thorax_point(X_s1, y_prior, targets, radii, mu):
    """The point ``radii[0]`` from Spine1 and ``radii[1:]`` from ``targets`` (Neck1 and the arms).

    Subtracting the sphere equations ``|X - c_i|^2 = r_i^2`` from Spine1's leaves three linear equations
    in X, exact for consistent targets. The four centres are nearly coplanar (the thorax point's forward
    lean is a second-order effect on the distances), so they are solved with Tikhonov damping ``mu``
    (m^2, raised with the targets' noise) towards the best-fit prior ``X_s1 + y_prior``.
    """
    cs = [c - X_s1 for c in targets]
    r0 = radii[0]
    A = np.stack([2.0 * c for c in cs], axis=0)  # (3 rows, 3, T): 2 c_i . x = |c_i|^2 - r_i^2 + r0^2
    b = np.array([g.dot(c, c) - r * r + r0 * r0 for c, r in zip(cs, radii[1:])])
    AtA = g.tmatmul(A, A) + mu * g.EYE[:, :, None]
    Atb = g.tmatvec(A, b) + mu * y_prior
    return X_s1 + g.solve3(AtA, Atb)


def _twist_angle(M, axis) -> np.ndarray:
    """Twist (radians, (-pi, pi]) of rotations M (3, 3, T) about unit ``axis`` (swing-twist split)."""
    q = g.to_quat(M)
    return 2.0 * np.arctan2(q[0] * axis[0] + q[1] * axis[1] + q[2] * axis[2], q[3])


# ----------------------------------------------------------------------------------------------------


def solve(targets, skeleton: Skeleton, fps: float, config: IKConfig | None = None, *, contacts=None) -> IKResult:
    """Joint rotations on the 23-joint export skeleton that put its 19 feature joints at ``targets``.

    Args:
        targets: (T, 19, 3) meters, world frame (+Y up), FEATURE_JOINTS order — e.g. a PositionBatch clip
            or ``feature_positions(motion)``.
        skeleton: the 23-joint export skeleton (``export_skeleton_from(subject)`` for a CMU subject's own
            proportions, ``default_export_skeleton()`` for generated clips).
        fps: frames per second of the targets (used by foot cleanup and refinement; the result's fps).
        config: :class:`IKConfig`.
        contacts: optional (T, 4) bool foot contacts (LeftFoot, LeftToeBase, RightFoot, RightToeBase) for
            the foot cleanup, where the generator knows them; detected from the solved motion otherwise.

    Method (closed form, vectorised over frames, top-down over the 23 joints; every joint aims at targets
    from its *solved* position, so errors do not accumulate):

    * Hips: root translation = the Hips target; rotation = the optimal rotation of the two rest hip vectors
      (Hips->LeftUpLeg, Hips->RightUpLeg) onto the targets' (two-vector Wahba problem in closed form;
      with ``hips_spine_weight`` > 0 the Hips->Spine direction joins, SVD). Any facing works.
    * Back: LowerBack aims its Spine offset at the Spine target, Spine its Spine1 offset at Spine1, each
      with minimal swing; the twist about the spine that positions cannot see is then spread over
      LowerBack, Spine and Spine1 (``spine_twist_split``).
    * Spine1 (thorax): best-fit rotation of the shoulder line and the neck direction (closed form); then
      the thorax point where Neck and both clavicles start is placed at the rigid distances from Spine1,
      Neck1 and both arm targets (four spheres, a damped linear solve: exact for consistent targets) and
      Spine1 turned minimally to point at it, polished by damped Gauss-Newton steps that never raise a frame's cost; Neck and the
      clavicles then aim at Neck1 / the arms (minimal twist): that is where neck bends and shrugs go.
    * Legs and arms: the upper joint aims at the knee / elbow; its twist is fixed by the bend plane, and the
      knee / elbow is a hinge about one rest axis (upper bone x flexion direction), bent by the signed
      angle. Runs of frames that bend past ``straight_limb_deg`` are flexion (positive angle); through
      nearly straight frames the bend normal's sign is followed continuously (so slight hyperextension is
      read as such, not as a 180-degree twist), and where even the normal is unreliable the twist is
      interpolated in time relative to the hinge axis parallel-transported along the upper bone's path;
      the axis is turned away from the exact bend normal only as far as the hinge tolerance allows.
    * Feet aim at the toes, Neck1 at the Head (minimal twist); leaves (toes, head, hands) keep identity.
    * Quaternion signs are made continuous over time.

    Preconditions:
        targets finite (or ``nan_policy='interpolate'``); the skeleton is the export skeleton with non-zero
        aimed bones; targets roughly consistent with the skeleton's bone lengths (errors are reported, not
        hidden); the character is a CMU-like biped (flexion directions of ``IKConfig``).

    What cannot be recovered (positions do not determine it):
        twist of the forearms, shins, feet and neck about their bones; rotations of the leaves (toes, head,
        hands keep identity); how back twist is shared between LowerBack, Spine and Spine1; the upper
        arm's / thigh's twist on frames where that limb is straight (interpolated from bent frames);
        Spine1's forward lean versus the clavicles' and neck's (second order in the positions: exact for
        consistent targets, held near the best fit when noisy); knee or elbow hyperextension beyond
        ``straight_limb_deg`` (read as flexion with the thigh / upper arm turned 180 degrees).

    Degenerate input:
        NaN/inf targets raise :class:`~motiongen.errors.IKError` naming the frames and joints (or are
        interpolated, see ``nan_policy``). A joint whose child target coincides with it (closer than
        ``eps_m``) has no direction: it keeps the rotation of the last frame where it had one (the next such
        frame at the start of a clip, identity if none); ``stats['coincident_frames']`` counts these.
        Unreachable targets (bones too short or long) give the closest aim, never NaN.

    Returns:
        :class:`IKResult` with the motion, per-joint residuals and stats.
    """
    config = IKConfig() if config is None else config
    if not isinstance(config, IKConfig):
        raise IKError(f"config must be an IKConfig, got {type(config).__name__}")
    _check_skeleton(skeleton)
    P = _check_targets(targets, config)
    try:
        fps = float(fps)
    except (TypeError, ValueError):
        raise IKError(f"fps must be a number, got {fps!r}") from None
    if not np.isfinite(fps) or fps <= 0:
        raise IKError(f"fps must be positive, got {fps}")

    noise = estimate_noise(P, skeleton)
    X, Q, info = closed_form(P, skeleton, config, noise)
    stats: dict[str, Any] = {"noise_m": noise, **info}
    motion = Motion(skeleton, fps, Q, P[:, 0], name="ik", meta={"ik": "closed-form"})
    if not (config.refine or config.clean_feet):
        return _result(motion, P, skeleton, stats, X)
    if config.refine:
        from motiongen.ik.refine import refine

        motion, refine_stats = refine(motion, P, config, noise)
        stats.update(refine_stats)
    if config.clean_feet:
        from motiongen.ik.feet import clean_feet

        motion, feet_stats = clean_feet(motion, config, contacts)
        stats.update(feet_stats)
    return _result(motion, P + np.array([0.0, stats.get("ground_offset_m", 0.0), 0.0]), skeleton, stats)


def _result(motion: Motion, P: np.ndarray, skeleton: Skeleton, stats: dict, X: np.ndarray | None = None) -> IKResult:
    """Residuals of a motion against the targets; ``X`` (3, 23, T) are its joint positions if known."""
    if X is None:
        from motiongen.core.kinematics import positions

        X = g.soa(positions(motion)).transpose(1, 0, 2)
    Ps = g.soa(P).transpose(1, 0, 2)  # (19, 3, T)
    diff = X[:, FEATURE_IN_EXPORT] - Ps
    err = np.sqrt((diff * diff).sum(axis=0)).T  # (T, 19)
    stats = dict(stats)
    stats["max_position_error_m"] = float(err.max())
    stats["mean_position_error_m"] = float(err.mean())
    return IKResult(motion, err, _bone_length_error(Ps, X, skeleton), stats)


def bone_length_error(P: np.ndarray, X: np.ndarray, skeleton: Skeleton) -> np.ndarray:
    """(19,) mean over frames of | |target_j - solved parent_j| - rest length_j | (0 for the root).

    ``P`` (T, 19, 3) targets, ``X`` (T, 23, 3) solved export-joint positions."""
    return _bone_length_error(g.soa(P).transpose(1, 0, 2), g.soa(X).transpose(1, 0, 2), skeleton)


def _bone_length_error(Ps: np.ndarray, Xs: np.ndarray, skeleton: Skeleton) -> np.ndarray:
    lengths = skeleton.bone_lengths()
    j = FEATURE_IN_EXPORT[1:]
    diff = Ps[:, 1:] - Xs[:, _EXPORT_PARENTS[j]]
    d = np.sqrt((diff * diff).sum(axis=0))  # (18, T)
    return np.concatenate([[0.0], np.mean(np.abs(d - lengths[j][:, None]), axis=1)])


def closed_form(P: np.ndarray, skeleton: Skeleton, config: IKConfig, noise: float = 0.0):
    """The closed-form solve without checks: (positions (3, 23, T), rotations (T, 23, 4), info dict).

    ``P`` (T, 19, 3) must be finite; see :func:`solve` for the method.
    """
    T = P.shape[0]
    o = skeleton.offsets
    eps = config.eps_m
    Ps = g.soa(P)  # (19, 3, T)
    tp = {n: Ps[_F[n]] for n in FEATURE_JOINTS}
    j = _J
    X: list = [None] * 23
    L: list = [None] * 23
    coincident: dict[str, int] = {}
    straight: dict[str, float] = {}

    def aim(name, parent_G, child):
        Lj, okj = _aim(parent_G, X[j[name]], tp[child], o[j[child]], eps)
        if not okj.all():
            coincident[name] = coincident.get(name, 0) + int((~okj).sum())
        return Lj

    # Hips
    X[0] = tp["Hips"]
    uL = tp["LeftUpLeg"] - X[0]
    uR = tp["RightUpLeg"] - X[0]
    # hip joints on one line through the pelvis joint (Mixamo's, Biovision's) leave the two-vector fit undetermined:
    # the spine direction joins the fit there
    vL, vR = o[j["LeftUpLeg"]], o[j["RightUpLeg"]]
    collinear = np.linalg.norm(np.cross(vL, vR)) < 1e-3 * np.linalg.norm(vL) * np.linalg.norm(vR)
    if config.hips_spine_weight > 0 or collinear:
        vs = [vL, vR, o[j["LowerBack"]] + o[j["Spine"]]]
        Gh = g.kabsch(vs, np.stack([uL, uR, tp["Spine"] - X[0]]), [1.0, 1.0, config.hips_spine_weight or 1.0])
        ok = g.norm(g.cross(uL - uR, tp["Spine"] - X[0])) > eps * eps     # the hip line and the spine fix it
    else:
        Gh, ok = g.fit_two(o[j["LeftUpLeg"]], o[j["RightUpLeg"]], uL, uR, eps=eps)
    if not ok.all():
        if ok.any():
            Gh = g.fill_invalid(Gh, ok, g.EYE)
        else:  # no frame with usable hip vectors: face the spine direction (else rest)
            Gh = _aim(g.eye(T), X[0], tp["Spine"], o[j["LowerBack"]] + o[j["Spine"]], eps)[0]
        coincident["Hips"] = int((~ok).sum())
    L[0] = Gh

    # Back: swings first.
    X[j["LowerBack"]] = X[0] + g.matvec(Gh, o[j["LowerBack"]])
    L_lb0 = aim("LowerBack", Gh, "Spine")
    G_lb0 = g.matmul(Gh, L_lb0)
    X[j["Spine"]] = X[j["LowerBack"]] + g.matvec(G_lb0, o[j["Spine"]])
    G_sp0 = g.matmul(G_lb0, aim("Spine", G_lb0, "Spine1"))
    X_s1 = X[j["Spine1"]] = X[j["Spine"]] + g.matvec(G_sp0, o[j["Spine1"]])

    # Thorax: best fit of the shoulder line and the neck direction ...
    ib = ("Neck", "LeftShoulder", "RightShoulder")
    kids = ("Neck1", "LeftArm", "RightArm")
    rest_to = {k: o[j[i]] + o[j[k]] for i, k in zip(ib, kids)}
    G_k, okk = g.fit_two(rest_to["LeftArm"] - rest_to["RightArm"],
                         rest_to["Neck1"] - 0.5 * (rest_to["LeftArm"] + rest_to["RightArm"]),
                         tp["LeftArm"] - tp["RightArm"], tp["Neck1"] - 0.5 * (tp["LeftArm"] + tp["RightArm"]), eps=eps)
    if not okk.all():
        G_k = g.fill_invalid(G_k, okk, g.EYE) if okk.any() else G_sp0.copy()
        coincident["Spine1"] = int((~okk).sum())
    # ... then placed so that the rigid Neck and clavicle bones reach Neck1 and the arms.
    o_ib = np.array([o[j[i]] for i in ib])
    kid_len = [float(np.linalg.norm(o[j[k]])) for k in kids]
    if np.linalg.norm(o_ib[0]) > 1e-6 and np.abs(o_ib - o_ib[0]).max() < 1e-6:
        # Neck and clavicles start at one thorax point: place it (4 spheres, linear) and turn the best fit
        # minimally so that Spine1's bone points at it.
        y_k = g.matvec(G_k, o_ib[0])
        Xc = _thorax_point(X_s1, y_k, [tp[k] for k in kids], [float(np.linalg.norm(o_ib[0]))] + kid_len,
                           config.thorax_linear_damping * noise**2 + 1e-14)
        y_c, okc = g.unit(Xc - X_s1)
        y_k = y_k / g.norm(y_k)
        G_k = g.matmul(g.swing(y_k, np.where(okc, y_c, y_k)), G_k)
    lam = config.thorax_damping + config.thorax_noise_damping * noise**2
    G_s1 = _thorax(G_k, X_s1, list(o_ib), [tp[k] for k in kids], kid_len, config.thorax_iterations, lam)

    # Spread the twist about the spine (unobservable) over LowerBack, Spine and Spine1.
    up = o[j["Neck"]] if np.linalg.norm(o[j["Neck"]]) > 1e-9 else o[j["Spine1"]]
    up = up / np.linalg.norm(up)
    tau = _twist_angle(g.tmatmul(G_sp0, G_s1), up)
    f_lb, f_sp = config.spine_twist_split
    d_sp = o[j["Spine"]] / np.linalg.norm(o[j["Spine"]])
    d_s1 = o[j["Spine1"]] / np.linalg.norm(o[j["Spine1"]])
    L_lb = g.matmul(L_lb0, g.axis_angle(d_sp, f_lb * tau))
    G_lb = g.matmul(Gh, L_lb)
    L_sp = g.matmul(_aim(G_lb, X[j["Spine"]], tp["Spine1"], o[j["Spine1"]], eps)[0], g.axis_angle(d_s1, f_sp * tau))
    G_sp = g.matmul(G_lb, L_sp)
    L[j["LowerBack"]], L[j["Spine"]] = L_lb, L_sp
    L[j["Spine1"]] = g.tmatmul(G_sp, G_s1)

    # Neck, head.
    X[j["Neck"]] = X_s1 + g.matvec(G_s1, o[j["Neck"]])
    L[j["Neck"]] = aim("Neck", G_s1, "Neck1")
    G_n = g.matmul(G_s1, L[j["Neck"]])
    X[j["Neck1"]] = X[j["Neck"]] + g.matvec(G_n, o[j["Neck1"]])
    L[j["Neck1"]] = aim("Neck1", G_n, "Head")
    X[j["Head"]] = X[j["Neck1"]] + g.matvec(G_n, g.matvec(L[j["Neck1"]], o[j["Head"]]))

    straight_rad = np.radians(config.straight_limb_deg)
    tol = max(config.hinge_tolerance_m, config.noise_factor * noise)
    smooth = config.hinge_smooth_frames if tol > config.hinge_tolerance_m else 0
    for side in ("Left", "Right"):
        sh, arm, fa, hand = (side + n for n in ("Shoulder", "Arm", "ForeArm", "Hand"))
        X[j[sh]] = X_s1 + g.matvec(G_s1, o[j[sh]])
        L[j[sh]] = aim(sh, G_s1, arm)
        G_sh = g.matmul(G_s1, L[j[sh]])
        X[j[arm]] = X[j[sh]] + g.matvec(G_sh, o[j[arm]])
        L[j[arm]], L[j[fa]], X[j[fa]], X[j[hand]], st, ok1 = _hinge(
            G_sh, X[j[arm]], tp[fa], tp[hand], o[j[fa]], o[j[hand]], config.elbow_flexion, straight_rad, tol, eps, smooth)
        straight[fa] = float(st.mean())
        if not ok1.all():
            coincident[arm] = int((~ok1).sum())
    for side in ("Left", "Right"):
        upl, leg, foot, toe = (side + n for n in ("UpLeg", "Leg", "Foot", "ToeBase"))
        X[j[upl]] = X[0] + g.matvec(Gh, o[j[upl]])
        L[j[upl]], L[j[leg]], X[j[leg]], X[j[foot]], st, ok1 = _hinge(
            Gh, X[j[upl]], tp[leg], tp[foot], o[j[leg]], o[j[foot]], config.knee_flexion, straight_rad, tol, eps, smooth)
        straight[leg] = float(st.mean())
        if not ok1.all():
            coincident[upl] = int((~ok1).sum())
        G_leg = g.matmul(g.matmul(Gh, L[j[upl]]), L[j[leg]])
        L[j[foot]] = aim(foot, G_leg, toe)
        X[j[toe]] = X[j[foot]] + g.matvec(G_leg, g.matvec(L[j[foot]], o[j[toe]]))

    solved = [k for k, m in enumerate(L) if m is not None]  # leaves keep identity
    Q = np.zeros((4, 23, T))
    Q[3] = 1.0
    Q[:, solved] = g.to_quat(np.stack([L[k] for k in solved], axis=2))
    Q = g.continuous(Q)  # (4, 23, T)
    Xs = np.stack(X, axis=1)  # (3, 23, T)
    return Xs, np.ascontiguousarray(np.moveaxis(Q, 0, -1).transpose(1, 0, 2)), {
        "coincident_frames": coincident, "straight_fraction": straight, "hinge_tolerance_m": tol}
