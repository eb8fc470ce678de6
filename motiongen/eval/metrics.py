"""Motion-quality metrics on feature-joint positions (numpy only).

All functions take positions ``(N, T, 19, 3)`` meters, world frame, +Y up, at ``fps`` frames per
second (the feature joints of :data:`motiongen.mocap.canonical.FEATURE_JOINTS`), or feature vectors
``(N, D)`` for the distribution metrics.
"""

from __future__ import annotations

import numpy as np

from motiongen.errors import ValidationError
from motiongen.mocap.canonical import FEATURE_JOINTS, default_feature_skeleton

from motiongen.represent.feet import FOOT_INDEX, SKATE_HEIGHT_M, SKATE_SPEED_MPS, TOE_INDEX, skating_ratio  # noqa: E402

FOOT_JOINTS = tuple(int(i) for i in FOOT_INDEX)  # indices in the feature joints
SKATE_SPEED_MS = SKATE_SPEED_MPS


# ------------------------------------------------------------------------------------------------
# Physical plausibility


def foot_skating_ratio(positions: np.ndarray, fps: float, *, height_m: float = SKATE_HEIGHT_M, speed_ms: float = SKATE_SPEED_MS) -> float:
    """Foot skating (:func:`motiongen.represent.feet.skating_ratio`) of clips (N, T, 19, 3)."""
    return skating_ratio(np.asarray(positions)[:, :, FOOT_INDEX], fps, height_m=height_m, speed_mps=speed_ms)


def foot_penetration_m(positions: np.ndarray) -> float:
    """Mean depth (m) below the floor of the lowest foot joint, over frames (0 when above)."""
    p = np.asarray(positions, dtype=np.float64)
    lowest = p[:, :, FOOT_JOINTS, 1].min(axis=-1)
    return float(np.mean(np.maximum(0.0, -lowest)))


def foot_floating_m(positions: np.ndarray) -> float:
    """Mean height (m) of the lowest foot joint over each clip's lowest 10 % of frames.

    Real walking keeps this near the toe/ankle height; a clip whose feet never come down floats.
    """
    p = np.asarray(positions, dtype=np.float64)
    lowest = p[:, :, FOOT_JOINTS, 1].min(axis=-1)  # (N, T)
    k = max(1, lowest.shape[1] // 10)
    return float(np.mean(np.sort(lowest, axis=1)[:, :k]))


def bone_length_std_m(positions: np.ndarray, parents=None) -> float:
    """Mean over clips and bones of the standard deviation of each bone's length over time (m)."""
    p = np.asarray(positions, dtype=np.float64)
    parents = default_feature_skeleton().parents if parents is None else np.asarray(parents)
    child = np.arange(1, len(parents))
    lengths = np.linalg.norm(p[:, :, child] - p[:, :, parents[child]], axis=-1)  # (N, T, J-1)
    return float(lengths.std(axis=1).mean())


def mean_joint_speed_ms(positions: np.ndarray, fps: float) -> float:
    """Mean speed (m/s) of all joints over all frames."""
    p = np.asarray(positions, dtype=np.float64)
    return float(np.linalg.norm(np.diff(p, axis=1), axis=-1).mean() * fps)


# ------------------------------------------------------------------------------------------------
# Diversity and memorisation


def apd_m(positions: np.ndarray, *, pairs: int = 2000, seed: int = 0) -> float:
    """Average pairwise distance in joint space: mean over random clip pairs of the mean per-frame,
    per-joint distance between the root-relative poses (m)."""
    p = np.asarray(positions, dtype=np.float64)
    rel = p - p[:, :, :1]
    n = rel.shape[0]
    if n < 2:
        raise ValidationError("APD needs at least two clips")
    rng = np.random.default_rng(seed)
    a = rng.integers(0, n, pairs)
    b = (a + rng.integers(1, n, pairs)) % n
    return float(np.linalg.norm(rel[a] - rel[b], axis=-1).mean())


def diversity(features: np.ndarray, *, pairs: int = 2000, seed: int = 0) -> float:
    """Mean Euclidean distance between random pairs of feature vectors (N, D)."""
    f = np.asarray(features, dtype=np.float64)
    rng = np.random.default_rng(seed)
    a = rng.integers(0, len(f), pairs)
    b = (a + rng.integers(1, len(f), pairs)) % len(f)
    return float(np.linalg.norm(f[a] - f[b], axis=-1).mean())


from motiongen.represent.similarity import pose_sequence_vectors  # noqa: E402 - one definition, shared with genmm


def nearest_distances(queries: np.ndarray, references: np.ndarray, *, exclude_self: bool = False) -> np.ndarray:
    """(Nq,) Euclidean distance of each query vector to its nearest reference vector."""
    q = np.asarray(queries, dtype=np.float64)
    r = np.asarray(references, dtype=np.float64)
    out = np.empty(len(q))
    rr = np.sum(r * r, axis=1)
    for start in range(0, len(q), 256):
        qq = q[start:start + 256]
        d2 = np.sum(qq * qq, axis=1)[:, None] + rr[None, :] - 2 * qq @ r.T
        if exclude_self:
            d2[d2 <= 1e-12] = np.inf
        out[start:start + 256] = np.sqrt(np.maximum(d2.min(axis=1), 0.0))
    return out


# ------------------------------------------------------------------------------------------------
# Distribution metrics


def fid(a: np.ndarray, b: np.ndarray) -> float:
    """Fréchet distance between Gaussians fitted to feature sets a (N, D) and b (M, D).

    tr((Ca Cb)^½) is computed as Σ √λ of the symmetric PSD matrix Ca^½ Cb Ca^½ (eigendecompositions),
    which stays stable where scipy's general sqrtm returns garbage for near-singular covariances.
    """
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    mu_a, mu_b = a.mean(0), b.mean(0)
    ca, cb = np.atleast_2d(np.cov(a, rowvar=False)), np.atleast_2d(np.cov(b, rowvar=False))
    w, v = np.linalg.eigh(ca)
    sqrt_ca = (v * np.sqrt(np.maximum(w, 0.0))) @ v.T
    m = sqrt_ca @ cb @ sqrt_ca
    tr_covmean = float(np.sum(np.sqrt(np.maximum(np.linalg.eigvalsh((m + m.T) / 2), 0.0))))
    return float(max(0.0, np.sum((mu_a - mu_b) ** 2) + np.trace(ca) + np.trace(cb) - 2 * tr_covmean))


def kid(a: np.ndarray, b: np.ndarray, *, subsets: int = 20, subset_size: int = 200, seed: int = 0) -> float:
    """Kernel Inception Distance: unbiased MMD² with the cubic polynomial kernel, averaged over subsets."""
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    d = a.shape[1]
    m = min(subset_size, len(a), len(b))
    if m < 2:
        raise ValidationError("KID needs at least two samples per set")
    rng = np.random.default_rng(seed)
    vals = []
    for _ in range(subsets):
        x = a[rng.choice(len(a), m, replace=False)]
        y = b[rng.choice(len(b), m, replace=False)]
        kxx = (x @ x.T / d + 1) ** 3
        kyy = (y @ y.T / d + 1) ** 3
        kxy = (x @ y.T / d + 1) ** 3
        vals.append((kxx.sum() - np.trace(kxx)) / (m * (m - 1)) + (kyy.sum() - np.trace(kyy)) / (m * (m - 1)) - 2 * kxy.mean())
    return float(np.mean(vals))


def precision_recall(real: np.ndarray, fake: np.ndarray, *, k: int = 3) -> tuple[float, float]:
    """Improved precision and recall (Kynkäänniemi et al. 2019) with k-nearest-neighbour manifolds.

    Precision: share of fake samples inside the real manifold (a ball around some real sample of
    radius = its k-th neighbour distance); recall: share of real samples inside the fake manifold.
    """
    real = np.asarray(real, dtype=np.float64)
    fake = np.asarray(fake, dtype=np.float64)

    def radii(x):
        d = np.sqrt(np.maximum(np.sum(x * x, 1)[:, None] + np.sum(x * x, 1)[None] - 2 * x @ x.T, 0))
        return np.sort(d, axis=1)[:, min(k, len(x) - 1)]

    def inside(queries, refs, r):
        d = np.sqrt(np.maximum(np.sum(queries ** 2, 1)[:, None] + np.sum(refs ** 2, 1)[None] - 2 * queries @ refs.T, 0))
        return float(np.mean(np.any(d <= r[None, :], axis=1)))

    return inside(fake, real, radii(real)), inside(real, fake, radii(fake))


# ------------------------------------------------------------------------------------------------
# Hand-crafted features (the extractor-free cross-check)


def kinetic_geometric_features(positions: np.ndarray, fps: float) -> np.ndarray:
    """(N, 2·19 + 6) hand-crafted features: per-joint mean speed and mean root-relative height, plus
    root speed, yaw rate, pose extent and foot-contact share (after Onuma et al.'s kinetic features)."""
    from motiongen.represent.features import heading_angles

    p = np.asarray(positions, dtype=np.float64)
    vel = np.linalg.norm(np.diff(p, axis=1), axis=-1) * fps  # (N, T-1, J)
    rel = p - p[:, :, :1]
    feats = [vel.mean(axis=1), rel[..., 1].mean(axis=1)]
    root_speed = np.linalg.norm(np.diff(p[:, :, 0, [0, 2]], axis=1), axis=-1).mean(axis=1) * fps
    yaw = []
    for clip in p:
        th = np.unwrap(heading_angles(clip))
        yaw.append(np.abs(np.diff(th)).mean() * fps)
    extent = (rel.max(axis=2) - rel.min(axis=2)).mean(axis=1)  # (N, 3)
    contact = (p[:, :, FOOT_JOINTS, 1] < SKATE_HEIGHT_M).mean(axis=(1, 2))
    return np.concatenate([feats[0], feats[1], root_speed[:, None], np.array(yaw)[:, None], extent, contact[:, None]], axis=1)


# ------------------------------------------------------------------------------------------------
# Smoothness and contact (the figures an animator sees first)


def mean_joint_acceleration(positions: np.ndarray, fps: float) -> float:
    """Mean over clips, frames and joints of |second difference| · fps² (m/s²): the jitter figure."""
    p = np.asarray(positions, dtype=np.float64)
    return float(np.linalg.norm(np.diff(p, n=2, axis=1), axis=-1).mean() * fps ** 2)


def mean_joint_jerk(positions: np.ndarray, fps: float) -> float:
    """Mean |third difference| · fps³ (m/s³)."""
    p = np.asarray(positions, dtype=np.float64)
    return float(np.linalg.norm(np.diff(p, n=3, axis=1), axis=-1).mean() * fps ** 3)


TOE_JOINTS = tuple(int(i) for i in TOE_INDEX)


def toe_contact_share(positions: np.ndarray, *, height_m: float = SKATE_HEIGHT_M) -> float:
    """Share of toe-joint frames (LeftToeBase, RightToeBase) below ``height_m``: how often feet are down."""
    p = np.asarray(positions, dtype=np.float64)
    return float((p[:, :, TOE_JOINTS, 1] < height_m).mean())


# ------------------------------------------------------------------------------------------------
# Copying: runs taken verbatim from one training trial


VERBATIM_TOLERANCE_M = 0.03


def local_poses(positions: np.ndarray, fps: float) -> np.ndarray:
    """(N, T, 55) heading-frame, floor-projected-root-relative poses (the 58-D frame's pose block)."""
    from motiongen.represent.features import SEED_LAYOUT, encode

    return np.stack([encode(clip, fps)[:, SEED_LAYOUT.slice("local_positions")] for clip in np.asarray(positions, dtype=np.float64)])


def longest_verbatim_runs(poses: np.ndarray, ref_poses: np.ndarray, ref_trial: np.ndarray, ref_frame: np.ndarray, *,
                          tolerance_m: float = VERBATIM_TOLERANCE_M, chunk: int = 4096) -> np.ndarray:
    """(N,) frames of each clip's longest run taken verbatim from one training trial.

    ``poses`` (N, T, 55) clips and ``ref_poses`` (R, 55) training frames (:func:`local_poses`), with
    each reference frame's trial (R,) and frame index (R,). A clip frame is *taken* from its nearest
    training frame when their RMS per-joint distance is below ``tolerance_m``; consecutive clip
    frames continue a run when they are taken from the same trial 0 to 2 frames apart (a copy may
    stall or skip a frame). A clip that takes no frame has run 0.
    """
    import torch

    q = torch.from_numpy(np.asarray(poses, dtype=np.float32).reshape(-1, poses.shape[-1]))
    r = torch.from_numpy(np.asarray(ref_poses, dtype=np.float32))
    r2 = (r * r).sum(1)
    idx = np.empty(q.shape[0], dtype=np.int64)
    dist = np.empty(q.shape[0])
    for s in range(0, q.shape[0], chunk):
        qq = q[s:s + chunk]
        d2 = (qq * qq).sum(1)[:, None] + r2[None, :] - 2.0 * qq @ r.T
        v, i = d2.min(dim=1)
        idx[s:s + chunk] = i.numpy()
        dist[s:s + chunk] = np.sqrt(np.maximum(v.numpy().astype(np.float64), 0.0) / (poses.shape[-1] / 3.0))
    N, T = poses.shape[:2]
    idx, dist = idx.reshape(N, T), dist.reshape(N, T)
    taken = dist < tolerance_m
    trial, frame = ref_trial[idx], ref_frame[idx]
    step = frame[:, 1:] - frame[:, :-1]
    cont = taken[:, 1:] & taken[:, :-1] & (trial[:, 1:] == trial[:, :-1]) & (step >= 0) & (step <= 2)
    pos = np.arange(1, T)[None, :]
    last_break = np.maximum.accumulate(np.where(cont, 0, pos), axis=1)
    run = np.where(cont, pos - last_break, 0)
    return np.where(taken.any(axis=1), run.max(axis=1) + 1, 0)


# ------------------------------------------------------------------------------------------------
# Kinetics: timing and speed profiles (issue 23)

#: the feature joints the hips-line (pelvis) facing is read from
_LEFT_HIP, _RIGHT_HIP = FEATURE_JOINTS.index("LeftUpLeg"), FEATURE_JOINTS.index("RightUpLeg")
#: frames of the centred difference that gives the root's velocity (0.3 s at 30 fps: about half a run
#: stride, so the sideways sway of a gait averages out and a run's flight phases are kept)
PACE_SPAN_FRAMES = 9
#: root speed (m/s) above which a frame counts as travelling, for the facing-vs-travel angle
MOVING_MPS = 0.5
#: mean joint speed (m/s) under which a frame counts as held (the long-clip benchmark's "still")
HOLD_MPS = 0.1


def kinetic_features(positions: np.ndarray, fps: float) -> np.ndarray:
    """(N, 3·J + 4) kinetic features of clips (N, T, J, 3) m (J = 19 feature joints, T ≥ 3), after Onuma
    et al.'s kinetic features: per joint the mean and std of its speed (m/s, world) and its mean
    |acceleration| (m/s², second differences); the root's (Hips') horizontal speed, mean and std (m/s);
    the heading's yaw rate, mean |rate| and std (rad/s). No poses: only how fast things move and change."""
    from motiongen.represent.features import heading_angles

    p = np.asarray(positions, dtype=np.float64)
    if p.ndim != 4 or p.shape[1] < 3:
        raise ValidationError(f"kinetic features need clips (N, T >= 3, J, 3), got shape {p.shape}")
    speed = np.linalg.norm(np.diff(p, axis=1), axis=-1) * fps                 # (N, T-1, J)
    accel = np.linalg.norm(np.diff(p, n=2, axis=1), axis=-1) * fps ** 2       # (N, T-2, J)
    root = np.linalg.norm(np.diff(p[:, :, 0, [0, 2]], axis=1), axis=-1) * fps  # (N, T-1)
    yaw = np.stack([np.diff(np.unwrap(heading_angles(clip))) * fps for clip in p])   # (N, T-1)
    return np.concatenate([speed.mean(axis=1), speed.std(axis=1), accel.mean(axis=1),
                           np.stack([root.mean(axis=1), root.std(axis=1), np.abs(yaw).mean(axis=1), yaw.std(axis=1)], axis=1)],
                          axis=1)


def root_velocity_xz(positions: np.ndarray, fps: float, *, span: int = PACE_SPAN_FRAMES) -> np.ndarray:
    """(N, T - span + 1, 2) the Hips' horizontal (x, z) velocity, m/s, of clips (N, T, 19, 3): the
    displacement over ``span`` frames (a centred difference; value k is at frame k + (span - 1) / 2)."""
    p = np.asarray(positions, dtype=np.float64)
    if p.shape[1] < span:
        raise ValidationError(f"root velocity over {span} frames needs clips of at least {span} frames, got {p.shape[1]}")
    root = p[:, :, 0, :][..., [0, 2]]
    return (root[:, span - 1:] - root[:, :p.shape[1] - span + 1]) * fps / (span - 1)


def pelvis_facing_xz(positions: np.ndarray) -> np.ndarray:
    """(N, T, 2) unit horizontal (x, z) direction the pelvis faces: up × (RightUpLeg → LeftUpLeg)
    (at rest the hips line is +X, the character's left, and it faces +Z)."""
    p = np.asarray(positions, dtype=np.float64)
    across = p[:, :, _LEFT_HIP] - p[:, :, _RIGHT_HIP]
    f = np.stack([-across[..., 2], across[..., 0]], axis=-1)
    return f / np.maximum(np.linalg.norm(f, axis=-1, keepdims=True), 1e-9)


def pace_and_facing(positions: np.ndarray, fps: float, *, span: int = PACE_SPAN_FRAMES,
                    moving_mps: float = MOVING_MPS) -> tuple[np.ndarray, np.ndarray]:
    """Per frame of clips (N, T, 19, 3): (root speed (N, T'), m/s; angle between the pelvis facing and
    the direction of travel (N, T'), degrees in [0, 180], NaN where the root moves slower than
    ``moving_mps``), T' = T - span + 1 (see :func:`root_velocity_xz`). 0° walks forward, 90° sideways
    (crab-like), 180° backwards."""
    v = root_velocity_xz(positions, fps, span=span)
    speed = np.linalg.norm(v, axis=-1)
    h = (span - 1) // 2
    facing = pelvis_facing_xz(positions)[:, h:h + v.shape[1]]
    cos = np.sum(facing * v, axis=-1) / np.maximum(speed, 1e-9)
    angle = np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))
    return speed, np.where(speed > moving_mps, angle, np.nan)


def longest_hold_frames(positions: np.ndarray, fps: float, *, speed_mps: float = HOLD_MPS) -> np.ndarray:
    """(N,) frames of each clip's (N, T, J, 3) longest frozen hold: consecutive frame steps whose mean
    joint speed (m/s, world) stays under ``speed_mps`` (a run of k such steps spans k + 1 frames; 0
    when there is none)."""
    p = np.asarray(positions, dtype=np.float64)
    still = np.linalg.norm(np.diff(p, axis=1), axis=-1).mean(axis=2) * fps < speed_mps    # (N, T-1)
    out = np.zeros(len(p), dtype=np.int64)
    for n, row in enumerate(still):
        best = run = 0
        for s in row:
            run = run + 1 if s else 0
            best = max(best, run)
        out[n] = best + 1 if best else 0
    return out


# ------------------------------------------------------------------------------------------------
# Loop seams, per joint


#: a seam's change may exceed the p95 by this much (m) and pass: rounding, for joints that do not move
SEAM_TOLERANCE_M = 1e-6


def loop_seam(positions: np.ndarray, travel=None) -> dict:
    """The seam of one loop (T, J, 3) m world (frames 0..T-1 are a cycle: frame T would be frame 0 moved
    by ``travel`` (3,) m, the root's move per cycle, as in :mod:`motiongen.ik.loop`), per joint:

    * ``pose`` (J,): the position change of the seam step (last frame -> first frame + travel), m/frame;
    * ``velocity`` (J,): the larger of the two velocity changes (|second difference|, m/frame²) at the
      frames either side of the seam;
    * ``pose_p95``, ``velocity_p95`` (J,): the 95th percentile of the same changes over the clip's
      other frames (its own ordinary frame-to-frame changes);
    * ``ordinary_pose``, ``ordinary_velocity`` (J,): the same two figures at the middle frame (an
      ordinary frame measured as the seam is: how often an ordinary frame passes the same test);
    * ``within``, ``ordinary_within`` (bool): both changes within the p95 at every joint (to
      :data:`SEAM_TOLERANCE_M`).

    A perfect loop can fail this: a seam that falls where the motion is fastest (or turns hardest) is in
    the clip's top 5 % by construction; the ordinary frame's figure is the base rate.
    """
    P = np.asarray(positions, dtype=np.float64)
    if P.ndim != 3 or P.shape[0] < 8:
        raise ValidationError(f"a loop seam needs positions (T >= 8, J, 3), got shape {P.shape}")
    T = P.shape[0]
    off = np.zeros(3) if travel is None else np.asarray(travel, dtype=np.float64).reshape(3)
    Q = np.concatenate([P, P[:1] + off])                                       # (T+1): step t is frame t -> t+1
    step = np.linalg.norm(np.diff(Q, axis=0), axis=-1)                         # (T, J); step T-1 is the seam
    R = np.concatenate([P[-1:] - off, P, P[:1] + off])                         # (T+2)
    acc = np.linalg.norm(R[2:] - 2 * R[1:-1] + R[:-2], axis=-1)                # (T, J): at frame t
    pose_p95 = np.percentile(step[:T - 1], 95, axis=0)
    vel_p95 = np.percentile(acc[1:T - 1], 95, axis=0)
    seam_pose, seam_vel = step[T - 1], np.maximum(acc[0], acc[T - 1])
    m = T // 2
    ord_pose, ord_vel = step[m], np.maximum(acc[m], acc[m + 1])
    tol = SEAM_TOLERANCE_M
    return {"pose": seam_pose, "velocity": seam_vel, "pose_p95": pose_p95, "velocity_p95": vel_p95,
            "ordinary_pose": ord_pose, "ordinary_velocity": ord_vel,
            "within": bool(np.all(seam_pose <= pose_p95 + tol) and np.all(seam_vel <= vel_p95 + tol)),
            "ordinary_within": bool(np.all(ord_pose <= pose_p95 + tol) and np.all(ord_vel <= vel_p95 + tol))}
