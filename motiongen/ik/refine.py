"""Optional IK refinement (``IKConfig(refine=True)``): a few L-BFGS steps on local rotation offsets, torch.

Starting from the closed form, each non-leaf joint's local rotation becomes ``q0 * inc(delta)`` (``inc``:
the rotation by ``2 atan(|delta| / 2)`` about ``delta``, i.e. ``exp(delta)`` to second order) and the
offsets ``delta`` (J, 3, T, radians for small angles, in the joint's own frame) minimise, over the whole
clip at once:

* position error: ``mean_t sum_j |FK_j - target_j|^2 / sigma^2`` over the 19 feature joints, with
  ``sigma`` the targets' estimated noise (:func:`motiongen.ik.estimate_noise`), at least 1 mm: exact
  targets are held tightly, noisy ones loosely (a maximum a posteriori fit under Gaussian noise);
* temporal smoothness: ``refine_smoothness * mean_t sum_j |a_j|^2 / (50 rad/s^2)^2`` with ``a_j`` the
  angular acceleration of each local rotation (second differences of the sign-continuous quaternions,
  times fps^2, so the weight does not depend on the frame rate);
* a prior ``refine_prior * mean |delta|^2 / (0.1 rad)^2`` that keeps what positions do not determine
  (twists) at the closed form's minimal choice.

The root translation stays at the Hips target. ``refine_device="auto"`` uses CUDA when available, else
CPU; arithmetic is float64 everywhere. On targets the closed form already meets exactly there is little
to gain (the smoothness term then trades a little accuracy for smoothness); on noisy targets it removes
jitter that closed-form per-frame fits pass through.
"""

from __future__ import annotations

import time

import numpy as np

from motiongen.core import rotations as R
from motiongen.core.motion import Motion
from motiongen.errors import IKError
from motiongen.mocap.canonical import FEATURE_IN_EXPORT

_LEAVES = ("LeftToeBase", "RightToeBase", "Head", "LeftHand", "RightHand")
_NOISE_FLOOR_M = 1e-3
_ALPHA_REF = 50.0
_DELTA_REF = 0.1


def resolve_device(device: str):
    """The refinement's torch device: :func:`motiongen.core.device.resolve_device` (one definition)."""
    from motiongen.core.device import resolve_device as resolve
    from motiongen.errors import ValidationError

    try:
        return resolve(device)
    except ValidationError as e:
        raise IKError(f"refinement device: {e}") from None


# Quaternions and vectors are tuples of (T,) tensors (components first): per-component arithmetic keeps
# autograd's bookkeeping small (slicing joints out of one (T, J, 4) tensor costs a full-size gradient
# buffer per slice in the backward pass).


def _qmul(a, b):
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz)


def _qrot(q, v):
    """Rotate the constant vector ``v`` (3 floats) by quaternions ``q``."""
    x, y, z, w = q
    vx, vy, vz = v
    tx = 2.0 * (y * vz - z * vy)
    ty = 2.0 * (z * vx - x * vz)
    tz = 2.0 * (x * vy - y * vx)
    return (vx + w * tx + (y * tz - z * ty), vy + w * ty + (z * tx - x * tz), vz + w * tz + (x * ty - y * tx))


def _increment(dx, dy, dz):
    """Unit quaternion of the increment ``d`` (Gibbs vector / 2: rotation by 2 atan(|d| / 2) about d).

    Equal to exp(d) to second order, smooth everywhere, and free of trigonometric functions (float64
    sin/cos are ~1000x slower than arithmetic in some CPU builds of torch).
    """
    import torch

    r = torch.rsqrt(1.0 + 0.25 * (dx * dx + dy * dy + dz * dz))
    return (0.5 * dx * r, 0.5 * dy * r, 0.5 * dz * r, r)


def _fk(q, parents, offsets, root):
    """Global positions (list of (x, y, z) tuples) of local rotations ``q`` (list of quaternion tuples)."""
    g_rot = [q[0]]
    g_pos = [root]
    for j in range(1, len(q)):
        p = int(parents[j])
        g_rot.append(_qmul(g_rot[p], q[j]))
        r = _qrot(g_rot[p], offsets[j])
        g_pos.append(tuple(a + b for a, b in zip(g_pos[p], r)))
    return g_pos


def refine(motion: Motion, targets: np.ndarray, config, noise_m: float = 0.01) -> tuple[Motion, dict]:
    """Refine a closed-form motion against ``targets`` (T, 19, 3); returns (motion, stats).

    ``noise_m`` is the targets' estimated noise (sets the position term's scale, floored at 1 mm)."""
    try:
        import torch
    except ImportError:  # pragma: no cover - torch is a dependency
        from motiongen.errors import MissingDependencyError

        raise MissingDependencyError("torch", "IK refinement") from None
    start = time.perf_counter()
    device = resolve_device(config.refine_device)
    sk = motion.skeleton
    dt = torch.float64
    T = motion.num_frames
    J = sk.num_joints
    q0 = torch.tensor(np.moveaxis(np.array(motion.rotations), 0, -1), dtype=dt, device=device)  # (J, 4, T)
    q0 = [tuple(q0[j].unbind(0)) for j in range(J)]
    P = torch.tensor(np.moveaxis(np.array(targets), 0, -1), dtype=dt, device=device)  # (19, 3, T)
    P = [tuple(P[f].unbind(0)) for f in range(P.shape[0])]
    offsets = [tuple(float(c) for c in o) for o in sk.offsets]
    root = torch.tensor(np.array(motion.root_positions).T, dtype=dt, device=device)
    root = tuple(root.unbind(0))
    opt = [j for j, n in enumerate(sk.names) if n not in _LEAVES]
    # one leaf tensor per joint and component: no gradient buffers the size of all parameters per slice
    delta = [torch.zeros(T, dtype=dt, device=device, requires_grad=True) for _ in range(3 * len(opt))]
    acc_scale = (2.0 * motion.fps**2 / _ALPHA_REF) ** 2
    sigma = max(float(noise_m), _NOISE_FLOOR_M)

    def rotations(d):
        q = list(q0)
        for i, j in enumerate(opt):
            q[j] = _qmul(q0[j], _increment(d[3 * i], d[3 * i + 1], d[3 * i + 2]))
        return q

    def losses(d):
        q = rotations(d)
        X = _fk(q, sk.parents, offsets, root)
        pos = 0.0
        for f, j in enumerate(FEATURE_IN_EXPORT):
            for a, b in zip(X[int(j)], P[f]):
                pos = pos + ((a - b) ** 2).sum()
        pos = pos / (T * sigma**2)
        smooth = torch.zeros((), dtype=dt, device=device)
        if T >= 3:
            for j in opt:
                for c in q[j]:
                    acc = c[2:] - 2.0 * c[1:-1] + c[:-2]
                    smooth = smooth + (acc * acc).sum()
            smooth = smooth * acc_scale / (T - 2)
        prior = sum((c * c).sum() for c in d) / (T * _DELTA_REF**2)
        return pos, smooth, prior

    def total(d):
        pos, smooth, prior = losses(d)
        return pos + config.refine_smoothness * smooth + config.refine_prior * prior

    with torch.no_grad():
        before = [float(v) for v in losses(delta)]
    optimizer = torch.optim.LBFGS(delta, lr=1.0, max_iter=int(config.refine_iterations), history_size=20,
                                  tolerance_grad=1e-10, tolerance_change=1e-14, line_search_fn="strong_wolfe")

    def closure():
        optimizer.zero_grad()
        loss = total(delta)
        loss.backward()
        return loss

    if config.refine_iterations > 0:
        # L-BFGS steps on nearly-met targets produce subnormal floats, which are ~10x slower on CPUs;
        # flush them to zero while optimising (restored to torch's default afterwards).
        flushed = torch.set_flush_denormal(True)
        try:
            optimizer.step(closure)
        finally:
            if flushed:
                torch.set_flush_denormal(False)
    with torch.no_grad():
        after = [float(v) for v in losses(delta)]
        q = torch.stack([torch.stack(c) for c in rotations(delta)])  # (J, 4, T)
        q = q / q.norm(dim=1, keepdim=True)
        q = q.permute(2, 0, 1)
    q = R.make_continuous(q.cpu().numpy(), axis=0)
    if not np.all(np.isfinite(q)):
        raise IKError("IK refinement diverged (non-finite rotations); run without refine")
    stats = {
        "refine_device": str(device),
        "refine_seconds": time.perf_counter() - start,
        "refine_evaluations": int(optimizer.state[optimizer._params[0]].get("func_evals", 0)),
        "refine_position_rms_m_before": float(np.sqrt(before[0] / 19.0)) * sigma,
        "refine_position_rms_m_after": float(np.sqrt(after[0] / 19.0)) * sigma,
        "refine_frames_per_second": T / (time.perf_counter() - start),
        "refine_smoothness_before": before[1],
        "refine_smoothness_after": after[1],
    }
    return motion.replace(rotations=q, meta={**motion.meta, "ik": "closed-form+refine"}), stats
