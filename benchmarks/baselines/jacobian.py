"""A damped-least-squares (DLS) Jacobian IK baseline, numpy, batched over frames.

The textbook iterative solver the closed form is measured against (``benchmarks/ik.py``): the same
targets, the same export skeleton and root (= the Hips target). Unknowns are the 18 non-leaf joints'
rotations as world-frame angular increments ``w_j``; the Jacobian of feature joint k's position is
``d x_k / d w_j = -[x_k - x_j]_x`` for k below j. Each iteration takes the damped step
``dw = J^T (J J^T + lambda^2 I)^-1 e`` (Buss 2004) for every unconverged frame at once and stops a frame
when its largest joint error is below ``tolerance_m``. Starting from the rest pose (no heading or
temporal prior), it has no notion of hinges or twist continuity: only positions.
"""

from __future__ import annotations

import numpy as np

from motiongen.core import rotations as R
from motiongen.core.motion import Motion
from motiongen.core.skeleton import Skeleton
from motiongen.ik import _geometry as g
from motiongen.mocap.canonical import FEATURE_IN_EXPORT

_LEAVES = ("LeftToeBase", "RightToeBase", "Head", "LeftHand", "RightHand")


def _skew_neg(d):
    """(..., 3) -> (..., 3, 3) matrices of ``v -> -d x v = v x d``, i.e. ``-[d]_x``."""
    x, y, z = d[..., 0], d[..., 1], d[..., 2]
    zero = np.zeros_like(x)
    return np.stack([zero, z, -y, -z, zero, x, y, -x, zero], axis=-1).reshape(d.shape[:-1] + (3, 3))


def _fk(parents, offsets, L, root):
    """Global rotation matrices (N, J, 3, 3) and positions (N, J, 3) from local matrices (N, J, 3, 3)."""
    N, J = L.shape[:2]
    G = np.empty_like(L)
    X = np.empty((N, J, 3))
    G[:, 0] = L[:, 0]
    X[:, 0] = root
    for j in range(1, J):
        p = parents[j]
        G[:, j] = G[:, p] @ L[:, j]
        X[:, j] = X[:, p] + G[:, p] @ offsets[j]
    return G, X


def solve_dls(targets: np.ndarray, skeleton: Skeleton, fps: float, *, tolerance_m: float = 1e-4,
              damping: float = 0.02, max_iterations: int = 200) -> tuple[Motion, dict]:
    """Iterative DLS IK on (T, 19, 3) targets; returns (motion, stats with iterations and errors)."""
    P = np.asarray(targets, dtype=np.float64)
    T = P.shape[0]
    parents = skeleton.parents
    offsets = skeleton.offsets
    J = skeleton.num_joints
    opt = np.array([j for j, n in enumerate(skeleton.names) if n not in _LEAVES])
    # ancestor[k, j]: joint j is joint k itself or above it
    anc = np.zeros((J, J), dtype=bool)
    for k in range(J):
        j = k
        while j >= 0:
            anc[k, j] = True
            j = parents[j]
    feat = FEATURE_IN_EXPORT[1:]  # the root's target is met by construction
    mask = anc[feat][:, opt]  # (18 features, 18 joints)
    L = np.broadcast_to(np.eye(3), (T, J, 3, 3)).copy()
    root = P[:, 0]
    active = np.arange(T)
    iters = np.zeros(T, dtype=int)
    lam2 = damping**2
    n_res = 3 * feat.size
    eye = np.eye(n_res)
    for it in range(max_iterations):
        if active.size == 0:
            break
        La = L[active]
        G, X = _fk(parents, offsets, La, root[active])
        e = P[active][:, 1:] - X[:, feat]  # (N, 18, 3)
        err = np.linalg.norm(e, axis=-1).max(axis=1)
        done = err < tolerance_m
        if done.any():
            active, La, G, X, e = active[~done], La[~done], G[~done], X[~done], e[~done]
            if active.size == 0:
                break
        iters[active] += 1
        N = active.size
        d = X[:, feat][:, :, None, :] - X[:, opt][:, None, :, :]  # (N, 18f, 18j, 3)
        blocks = _skew_neg(d) * mask[None, :, :, None, None]  # d x_k / d w_j = -[x_k - x_j]_x
        Jm = blocks.transpose(0, 1, 3, 2, 4).reshape(N, n_res, 3 * opt.size)
        JJt = Jm @ np.swapaxes(Jm, 1, 2) + lam2 * eye
        y = np.linalg.solve(JJt, e.reshape(N, n_res, 1))
        dw = (np.swapaxes(Jm, 1, 2) @ y)[..., 0].reshape(N, opt.size, 3)
        # world-frame increment of joint j's rotation, children's locals unchanged:
        # L_j <- G_p^T exp(dw) G_p L_j  (root: L_0 <- exp(dw) L_0)
        Rw = np.moveaxis(g.axis_angle(np.moveaxis(_safe_axis(dw), -1, 0), np.linalg.norm(dw, axis=-1)), (0, 1), (-2, -1))
        for col, j in enumerate(opt):
            if j == 0:
                La[:, 0] = Rw[:, col] @ La[:, 0]
            else:
                Gp = G[:, parents[j]]
                La[:, j] = np.swapaxes(Gp, 1, 2) @ Rw[:, col] @ Gp @ La[:, j]
        L[active] = La
    G, X = _fk(parents, offsets, L, root)
    err = np.linalg.norm(P - X[:, FEATURE_IN_EXPORT], axis=-1)
    q = R.make_continuous(R.from_matrix(L), axis=0)
    stats = {"iterations_max": int(iters.max(initial=0)), "iterations_mean": float(iters.mean()),
             "max_position_error_m": float(err.max()), "mean_position_error_m": float(err.mean()),
             "unconverged_frames": int(active.size)}
    return Motion(skeleton, fps, q, root, name="dls", meta={"ik": "dls-jacobian"}), stats


def _safe_axis(w):
    n = np.linalg.norm(w, axis=-1, keepdims=True)
    return np.where(n > 1e-300, w / np.where(n > 1e-300, n, 1.0), np.array([1.0, 0.0, 0.0]))
