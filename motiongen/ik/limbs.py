"""The limb pieces both the closed-form solver and the foot cleanup use (one copy of each).

Batches are component-major (vectors (3, T), matrices (3, 3, T)), see :mod:`motiongen.ik._geometry`.

* :func:`aim` — the minimal-twist rotation that points a bone at a target;
* :func:`hinge` — a two-bone limb (hip-knee-ankle, shoulder-elbow-wrist) with a hinge at the middle joint;
* :func:`runs` — the runs of True in a mask (contacts, straight-limb spans);
* :data:`JOINT` / :data:`FEATURE` — index of each joint name in the export / feature skeleton.
"""

from __future__ import annotations

import numpy as np

from motiongen.ik import _geometry as g
from motiongen.mocap.canonical import EXPORT_JOINTS, FEATURE_JOINTS

JOINT = {n: i for i, n in enumerate(EXPORT_JOINTS)}
FEATURE = {n: i for i, n in enumerate(FEATURE_JOINTS)}


def aim(G_parent, X_joint, P_child, offset, eps):
    """Local minimal-twist rotation aiming ``offset`` at ``P_child`` from ``X_joint``; coincident frames
    keep the last valid frame's rotation (identity when none). Returns (L, ok)."""
    d = offset / np.linalg.norm(offset)
    u, ok = g.unit(g.tmatvec(G_parent, P_child - X_joint), eps)
    return g.fill_invalid(g.swing(d, u), ok, g.EYE), ok


def _rest_hinge(o1, o2, flex):
    """Rest hinge axis h (unit, perpendicular to the upper bone) and rest bend angle about it.

    h = upper bone x flexion direction, so flexing (positive angle) moves the lower bone towards
    ``flex``; a limb clearly bent at rest (> ~3 deg) uses its rest bend plane instead.
    """
    d1, d2 = o1 / np.linalg.norm(o1), o2 / np.linalg.norm(o2)
    flex = np.asarray(flex, float)
    hx = np.cross(d1, flex - np.dot(flex, d1) * d1)
    h = hx / np.linalg.norm(hx) if np.linalg.norm(hx) > 1e-9 else g.perpendicular(d1)
    c = np.cross(d1, d2)
    if np.linalg.norm(c) > 0.05:
        h = c / np.linalg.norm(c) * (1.0 if np.dot(c, h) >= 0 else -1.0)
    return d1, d2, h, float(np.arctan2(np.dot(np.cross(d1, d2), h), np.dot(d1, d2)))


def hinge(Gp, X0, P1, P2, o1, o2, flex, straight_rad, tol, eps, smooth_frames=0):
    """Two-bone limb (hip-knee-ankle, shoulder-elbow-wrist): the upper joint free, the lower a hinge.

    ``Gp`` is the parent's global rotation, ``X0`` the upper joint's solved position, ``P1``/``P2`` the
    targets of the middle and end joints. Returns (L_upper, L_lower, X_mid, X_end, straight, ok).

    The upper bone aims at ``P1``. The hinge axis is the bend plane's normal ``n`` where the limb is
    flexed (runs of frames that bend past ``straight_rad``: flexion positive); on nearly straight frames
    the normal's sign follows it continuously from flexed neighbours (hyperextension allowed), and the
    axis is turned towards a time interpolation of the twist (relative to the hinge axis parallel-
    transported along the upper bone's path) as far as ``tol`` (meters at the end joint) allows: exact
    targets stay exact, noisy straight limbs do not twist-jitter or flip.
    """
    l1, l2 = float(np.linalg.norm(o1)), float(np.linalg.norm(o2))
    d1, d2, h, _ = _rest_hinge(o1, o2, flex)
    t1, ok1 = g.unit(g.tmatvec(Gp, P1 - X0), eps)
    X1 = X0 + g.matvec(Gp, t1 * l1)
    t2, ok2 = g.unit(g.tmatvec(Gp, P2 - X1), eps)
    t2 = np.where(ok2, t2, t1)
    T = t1.shape[1]
    h_ref = g.swing_apply(d1, t1, h)  # the hinge axis after a zero-twist swing from rest
    n = g.cross(t1, t2)
    sinb = g.norm(n)
    beta = np.arctan2(sinb, g.dot(t1, t2))
    ok = ok1 & ok2
    bent = (sinb > 1e-12) & ok
    n_hat = np.where(bent, n / np.where(bent, sinb, 1.0), h_ref)
    # Flexion runs: consecutive frames bent at least straight/3 whose normal does not reverse; a run that
    # bends past straight_rad somewhere is flexion throughout.
    firm = bent & (beta >= straight_rad / 3.0)
    same = np.ones(T, dtype=bool)
    if T > 1:
        same[1:] = g.dot(n_hat[:, 1:], n_hat[:, :-1]) > 0.0
    starts = np.ones(T, dtype=bool)
    starts[1:] = ~firm[:-1] | ~firm[1:] | ~same[1:]
    seg = np.cumsum(starts) - 1
    peak = np.maximum.reduceat(np.where(firm, beta, 0.0), np.nonzero(starts)[0])
    flexing = firm & (peak[seg] >= max(straight_rad, float(np.arcsin(min(1.0, 3.0 * tol / l2)))))
    reliable = flexing & (beta > straight_rad)
    # psi: angle about t1 from h_ref to the axis parallel-transported frame to frame (minimal swings).
    psi = np.zeros(T)
    if T > 1:
        moved = g.swing_apply(t1[:, :-1], t1[:, 1:], h_ref[:, :-1])
        psi[1:] = np.cumsum(g.signed_angle(h_ref[:, 1:], moved, t1[:, 1:]))
    frames_all = np.arange(T)

    # The hinge axis for a sign choice: the bend normal, unless the lower bone is not perpendicular to
    # the hinge at rest (a rest pose bent slightly out of the hinge plane); then the exact axis keeps
    # t2 . a = d2 . h and tilts from the normal towards the bend direction.
    kappa = float(np.dot(d2, h))
    k = np.where(bent, kappa / np.maximum(sinb, 1e-300), 0.0)
    k = np.where(np.abs(k) < 1.0, k, 0.0)
    c_k = np.sqrt(1.0 - k * k)
    m_hat = g.cross(n_hat, t1)

    def axis_for(sign):
        return n_hat * (sign * c_k) + m_hat * k if abs(kappa) > 1e-12 else n_hat * sign

    def interpolated_axis(anchor, sign):
        if anchor.any():
            f = np.nonzero(anchor)[0]
            rel = g.signed_angle(h_ref[:, f], axis_for(sign)[:, f], t1[:, f]) - psi[f]
            tau = np.interp(frames_all, f, np.unwrap(rel)) + psi
        else:
            tau = psi
        return g.rotate_about(h_ref, t1, tau)

    # Pass 1: interpolate between clearly flexed frames; it signs runs that have no flexed neighbour.
    # (computed only when some frame needs it: the common all-flexed / all-trusted clip skips both passes)
    trusted = bent & (3.0 * tol < l2 * sinb)
    s = _hinge_signs(beta, n_hat, lambda: interpolated_axis(reliable, np.ones(T)), flexing, trusted)
    # Pass 2: every frame with a trustworthy normal anchors the interpolation used at the straightest ones.
    anchors = trusted | reliable
    if anchors.all():
        a_int = axis_for(s)  # the interpolation would return the anchors themselves
    else:
        a_int = interpolated_axis(anchors, s)
        s = np.where(trusted | flexing, s, np.where(g.dot(n_hat, a_int) >= 0, 1.0, -1.0))
    ns = axis_for(s)  # the exact axis for the chosen sign
    target = a_int
    if smooth_frames > 0 and T > 2:
        # Noisy targets: the per-frame bend plane jitters. Aim at its twist (relative to the transported
        # reference) averaged over +-smooth_frames frames, weighted by how well each frame defines it;
        # frames without a trustworthy plane contribute the interpolated axis.
        src = np.where(trusted | flexing, ns, a_int)
        rel = np.unwrap(g.signed_angle(h_ref, src, t1) - psi)
        w = np.where(trusted | flexing, (l2 * sinb) ** 2, (3.0 * tol) ** 2)
        rel = _window_sum(w * rel, smooth_frames) / _window_sum(w, smooth_frames)
        target = g.rotate_about(h_ref, t1, rel + psi)
    # Turn from the exact axis towards the target as far as the tolerance allows.
    sin_max = tol / np.maximum(l2 * sinb, 1e-300)
    phi_max = np.where(sin_max >= 1.0, np.pi, np.arcsin(np.minimum(sin_max, 1.0)))
    if smooth_frames > 0:
        # noisy targets: where the plane is not trustworthy the lateral offset is within a few noise
        # levels anyway, so follow the smooth target fully
        phi_max = np.where(trusted | flexing, phi_max, np.pi)
    phi = np.clip(g.signed_angle(ns, target, t1), -phi_max, phi_max)
    a = g.rotate_about(ns, t1, phi)
    L1 = g.matmul(g.frame(t1, a), g.frame(d1, h).T)
    theta = g.signed_angle(g.matvec(L1, d2), t2, a)
    L2 = g.axis_angle(h, theta)
    if not ok1.all():
        L1 = g.fill_invalid(L1, ok1, g.EYE)
        L2 = g.fill_invalid(L2, ok1, g.EYE)
    G1 = g.matmul(Gp, L1)
    X1 = X0 + g.matvec(G1, o1)
    X2 = X1 + g.matvec(G1, g.matvec(L2, o2))
    return L1, L2, X1, X2, ~reliable, ok1


def _window_sum(x: np.ndarray, r: int) -> np.ndarray:
    """Sums of x over the centered windows [t - r, t + r] (clipped at the ends), same length as x."""
    c = np.concatenate([[0.0], np.cumsum(x)])
    t = np.arange(x.shape[0])
    return c[np.minimum(t + r + 1, x.shape[0])] - c[np.maximum(t - r, 0)]


def runs(mask: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(starts, ends) inclusive frame indices of the runs of True in a 1-D mask."""
    d = np.diff(np.concatenate([[0], mask.astype(np.int8), [0]]))
    return np.nonzero(d == 1)[0], np.nonzero(d == -1)[0] - 1


def _hinge_signs(beta, n_hat, a_int, flexing, trusted) -> np.ndarray:
    """Per-frame sign of the bend normal used as hinge axis (+1: flexion).

    Flexing frames: +1. Trusted near-straight runs (the normal is well defined, the bend small): the
    sign follows the normal continuously from the neighbouring flexing frames (a reversal of the normal
    between frames means the limb passed through straight), chained from the left neighbour up to the
    run's straightest frame and from the right one after it; a run without flexing neighbours is chained
    from its most bent frame, signed there by the interpolated axis. Other frames: the sign agreeing with
    the interpolated axis ``a_int`` (a callable returning it, evaluated only if needed).
    """
    T = beta.shape[0]
    chain = trusted & ~flexing
    if flexing.all():
        return np.ones(T)
    a_int = a_int()  # a callable: computed here, where it is needed
    s = np.where(flexing | (g.dot(n_hat, a_int) >= 0), 1.0, -1.0)
    if not chain.any():
        return s
    c = np.ones(T)
    c[1:] = np.where(g.dot(n_hat[:, 1:], n_hat[:, :-1]) < 0, -1.0, 1.0)
    C = np.cumprod(c)  # +-1: the normal's orientation relative to frame 0, followed continuously
    starts, ends = runs(chain)
    run = np.full(T, -1)
    run[chain] = np.repeat(np.arange(starts.size), ends - starts + 1)
    left, right = starts - 1, ends + 1
    has_left = (left >= 0) & flexing[np.clip(left, 0, T - 1)]
    has_right = (right < T) & flexing[np.clip(right, 0, T - 1)]
    t = np.nonzero(chain)[0]
    r = run[t]
    # straightest and most bent frame of each run (first index on ties); runs are contiguous in t
    first = np.searchsorted(t, starts)
    bt = beta[t]
    mins = np.minimum.reduceat(bt, first)
    split = np.minimum.reduceat(np.where(bt == mins[r], t, T), first)
    maxs = np.maximum.reduceat(bt, first)
    m_idx = np.minimum.reduceat(np.where(bt == maxs[r], t, T), first)
    m_sign = np.where(g.dot(n_hat[:, m_idx], a_int[:, m_idx]) >= 0, 1.0, -1.0)
    from_left = C[t] * C[np.clip(left[r], 0, None)]
    from_right = C[t] * C[np.clip(right[r], 0, T - 1)]
    from_mid = C[t] * C[m_idx[r]] * m_sign[r]
    both = has_left[r] & has_right[r]
    s[t] = np.where(both, np.where(t < split[r], from_left, from_right),
                    np.where(has_left[r], from_left, np.where(has_right[r], from_right, from_mid)))
    return s
