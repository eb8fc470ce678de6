"""Training throughput of both models on this machine, and the fraction of its fp32 matmul rate.

    .venv/bin/python benchmarks/train.py [--threads 1] [--data data/cmu30.npz] [--steps 10]

For each model (default config) it times training steps on the real training windows (or random
z-scores when the dataset is absent) and counts the FLOPs of a step with
the formulas of ``torch.utils.flop_counter`` (matmuls and convolutions, forward, backward and the
gradient penalty's double backward; elementwise work is not counted). The machine's fp32 rate is a
2048x2048 ``torch.matmul`` measured in the same run with the same thread count.

WGAN-GP "step" = one critic step (forward on real, fake and mixed windows + gradient penalty) plus
1/n_critic of a generator step: the figures average over n_critic critic steps. VRNN "step" = one
Adam step on a batch of min(1600, train windows) windows of 128 frames.
"""

from __future__ import annotations

import argparse
import platform
import sys
import time
from pathlib import Path
from types import SimpleNamespace

import torch
from torch.utils._python_dispatch import TorchDispatchMode
from torch.utils.flop_counter import flop_registry

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from motiongen.models.vrnn import train as vrnn_train  # noqa: E402
from motiongen.models.vrnn.config import VRNNConfig  # noqa: E402
from motiongen.models.wgan_gp import train as wgan_train  # noqa: E402
from motiongen.models.wgan_gp.config import WGANGPConfig  # noqa: E402


class FlopCount(TorchDispatchMode):
    """FLOPs of the aten ops torch's FlopCounterMode knows (mm, addmm, bmm, convolution and their
    backward), counted at dispatch. FlopCounterMode itself cannot be used here: its module hooks break
    the double backward (``autograd.grad``) of the gradient penalty."""

    def __init__(self):
        super().__init__()
        self.flops = 0

    def __torch_dispatch__(self, func, types, args=(), kwargs=None):
        kwargs = kwargs or {}
        out = func(*args, **kwargs)
        formula = flop_registry.get(func._overloadpacket)
        if formula is not None:
            self.flops += formula(*args, **kwargs, out_val=out)
        return out


def matmul_gflops(n: int = 2048, reps: int = 10) -> float:
    a, b = torch.randn(n, n), torch.randn(n, n)
    for _ in range(2):
        a @ b
    t0 = time.perf_counter()
    for _ in range(reps):
        a @ b
    return 2 * n ** 3 * reps / (time.perf_counter() - t0) / 1e9


def windows(data: str | None, setting: str, length: int, n_fake: int) -> tuple[torch.Tensor, str]:
    if data and Path(data).is_file():
        from motiongen.represent.dataset import Dataset

        ds = Dataset(data)
        x = ds.normalizer.normalize(ds.windows(setting, "train")[:, :length])
        return torch.as_tensor(x, dtype=torch.float32), f"{data} ({x.shape[0]} train windows)"
    return torch.randn(n_fake, length, 58), f"random ({n_fake} windows)"


def bench_wgan(x: torch.Tensor, steps: int) -> dict:
    cfg = WGANGPConfig()
    tr = wgan_train.Trainer(cfg, SimpleNamespace(train=x, val=x[:10]), torch.device("cpu"))
    batches = [x[torch.randint(0, x.shape[0], (cfg.batch_size,))] for _ in range(cfg.n_critic)]
    for b in batches:  # warm-up (one generator step included)
        tr.train_step(b)
    with FlopCount() as fc:
        for b in batches:
            tr.train_step(b)
    flops = fc.flops / cfg.n_critic
    n = max(1, steps // cfg.n_critic) * cfg.n_critic
    t0 = time.perf_counter()
    for i in range(n):
        tr.train_step(batches[i % cfg.n_critic])
    dt = (time.perf_counter() - t0) / n
    return {"batch": cfg.batch_size, "step_s": dt, "windows_per_s": cfg.batch_size / dt, "gflop_per_step": flops / 1e9,
            "gflops": flops / dt / 1e9, "epoch_s_est": dt * -(-x.shape[0] // cfg.batch_size)}


def bench_vrnn(x: torch.Tensor, steps: int) -> dict:
    cfg = VRNNConfig()
    tr = vrnn_train.Trainer(cfg, SimpleNamespace(train=x, val=x[:10]), torch.device("cpu"))
    tr.train_epoch(0)
    with FlopCount() as fc:
        tr.train_epoch(0)
    flops = fc.flops
    steps = max(1, steps // 2)
    t0 = time.perf_counter()
    for _ in range(steps):
        tr.train_epoch(0)
    dt = (time.perf_counter() - t0) / steps
    b = min(cfg.batch_size, x.shape[0])
    return {"batch": b, "step_s": dt, "windows_per_s": x.shape[0] / dt, "gflop_per_step": flops / 1e9,
            "gflops": flops / dt / 1e9, "epoch_s_est": dt}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--data", default="data/cmu30.npz")
    ap.add_argument("--steps", type=int, default=10)
    args = ap.parse_args(argv)
    torch.set_num_threads(args.threads)
    torch.manual_seed(0)
    peak = matmul_gflops()
    print(f"machine: {platform.processor() or platform.machine()}, torch {torch.__version__}, threads {torch.get_num_threads()}")
    print(f"fp32 matmul 2048^3: {peak:.1f} GFLOP/s")
    xw, src_w = windows(args.data, "w120", 120, 638)
    xv, src_v = windows(args.data, "w128", 128, 589)
    res = {"wgan-gp": (bench_wgan(xw, args.steps), src_w), "vrnn": (bench_vrnn(xv, args.steps), src_v)}
    peak_after = matmul_gflops()
    peak = max(peak, peak_after)
    print("| model | data | batch | step (s) | windows/s | GFLOP/step | GFLOP/s | of matmul peak | epoch (s) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name, (r, src) in res.items():
        print(f"| {name} | {src} | {r['batch']} | {r['step_s']:.3f} | {r['windows_per_s']:.0f} | {r['gflop_per_step']:.2f} | "
              f"{r['gflops']:.1f} | {100 * r['gflops'] / peak:.1f}% | {r['epoch_s_est']:.2f} |")
    print(f"(matmul peak = max of the runs before and after: {peak:.1f} GFLOP/s)")


if __name__ == "__main__":
    main()
