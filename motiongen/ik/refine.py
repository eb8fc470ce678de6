"""Optional IK refinement (``IKConfig(refine=True)``): a few L-BFGS steps on local rotation offsets, torch.

Starting from the closed form, each non-leaf joint's local rotation becomes ``q0 * exp(delta)`` and the
offsets ``delta`` (T, J, 3, radians, in the joint's own frame) minimise, over the whole clip at once:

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
    import torch

    if device == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    try:
        dev = torch.device(device)
    except (RuntimeError, TypeError):
        raise IKError(f"unknown refinement device {device!r} (use 'auto', 'cpu' or 'cuda')") from None
    if dev.type == "cuda" and not torch.cuda.is_available():
        raise IKError("refinement device 'cuda' requested but CUDA is not available")
    return dev


def _qmul(a, b):
    ax, ay, az, aw = a.unbind(-1)
    bx, by, bz, bw = b.unbind(-1)
    import torch

    return torch.stack([
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    ], dim=-1)


def _qrot(q, v):
    import torch

    u = q[..., :3]
    w = q[..., 3:]
    t = 2.0 * torch.cross(u, v.expand_as(u), dim=-1)
    return v + w * t + torch.cross(u, t, dim=-1)


def _expmap(d):
    import torch

    th2 = (d * d).sum(-1, keepdim=True)
    small = th2 < 1e-10
    th = torch.sqrt(torch.where(small, torch.ones_like(th2), th2))
    k = torch.where(small, 0.5 - th2 / 48.0, torch.sin(0.5 * th) / th)
    w = torch.where(small, 1.0 - th2 / 8.0, torch.cos(0.5 * th))
    return torch.cat([d * k, w], dim=-1)


def _fk(q, parents, offsets, root):
    """Global positions (T, J, 3) of local rotations q (T, J, 4)."""
    J = q.shape[1]
    g_rot = [q[:, 0]]
    g_pos = [root]
    for j in range(1, J):
        p = int(parents[j])
        g_rot.append(_qmul(g_rot[p], q[:, j]))
        g_pos.append(g_pos[p] + _qrot(g_rot[p], offsets[j]))
    import torch

    return torch.stack(g_pos, dim=1)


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
    q0 = torch.tensor(np.array(motion.rotations), dtype=dt, device=device)
    P = torch.tensor(np.array(targets), dtype=dt, device=device)
    offsets = torch.tensor(np.array(sk.offsets), dtype=dt, device=device)
    root = torch.tensor(np.array(motion.root_positions), dtype=dt, device=device)
    fidx = torch.as_tensor(FEATURE_IN_EXPORT, device=device)
    opt = torch.as_tensor([j for j, n in enumerate(sk.names) if n not in _LEAVES], device=device)
    T = q0.shape[0]
    delta = torch.zeros((T, opt.numel(), 3), dtype=dt, device=device, requires_grad=True)
    acc_scale = (2.0 * motion.fps**2 / _ALPHA_REF) ** 2
    sigma = max(float(noise_m), _NOISE_FLOOR_M)

    def rotations(d):
        q = q0.clone()
        q[:, opt] = _qmul(q0[:, opt], _expmap(d))
        return q

    def losses(d):
        q = rotations(d)
        X = _fk(q, sk.parents, offsets, root)
        pos = ((X[:, fidx] - P) ** 2).sum(-1).sum(-1).mean() / sigma**2
        if T >= 3:
            acc = q[2:] - 2.0 * q[1:-1] + q[:-2]
            smooth = (acc * acc).sum(-1).sum(-1).mean() * acc_scale
        else:
            smooth = torch.zeros((), dtype=dt, device=device)
        prior = (d * d).sum(-1).sum(-1).mean() / _DELTA_REF**2
        return pos, smooth, prior

    def total(d):
        pos, smooth, prior = losses(d)
        return pos + config.refine_smoothness * smooth + config.refine_prior * prior

    with torch.no_grad():
        before = [float(v) for v in losses(delta)]
    optimizer = torch.optim.LBFGS([delta], lr=1.0, max_iter=int(config.refine_iterations), history_size=20,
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
        q = rotations(delta)
        q = q / q.norm(dim=-1, keepdim=True)
    q = R.make_continuous(q.cpu().numpy(), axis=0)
    if not np.all(np.isfinite(q)):
        raise IKError("IK refinement diverged (non-finite rotations); run without refine")
    stats = {
        "refine_device": str(device),
        "refine_seconds": time.perf_counter() - start,
        "refine_evaluations": int(optimizer.state[optimizer._params[0]].get("func_evals", 0)),
        "refine_position_rms_m_before": float(np.sqrt(before[0] / 19.0)) * sigma,
        "refine_position_rms_m_after": float(np.sqrt(after[0] / 19.0)) * sigma,
        "refine_smoothness_before": before[1],
        "refine_smoothness_after": after[1],
    }
    return motion.replace(rotations=q, meta={**motion.meta, "ik": "closed-form+refine"}), stats
