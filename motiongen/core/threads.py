"""Thread settings for the per-clip work (synthesis, IK, writing).

numpy's BLAS (OpenBLAS) starts a thread per core for every matrix product, and torch keeps its own
OpenMP pool: on a 2-core machine the two pools spin against each other and the clip-sized products
(a few hundred rows) ran slower than on one thread (``benchmarks/retarget.py`` measured 9.7 clips/s end
to end before these changes, 20.8 per core after: BENCHMARKS.md). Clip work therefore runs with numpy's
BLAS on one thread (:func:`single_blas_thread`); parallelism comes from worker processes, one per core
(each also sets torch to one thread, :func:`one_thread_per_process`). No result depends on this: the
genmm search is exact integer arithmetic and the IK is elementwise (see their module docs).
"""

from __future__ import annotations

from contextlib import contextmanager


@contextmanager
def single_blas_thread():
    """numpy's BLAS on one thread inside the block (threadpoolctl; restored on exit)."""
    from threadpoolctl import threadpool_limits

    with threadpool_limits(limits=1, user_api="blas"):
        yield


def one_thread_per_process() -> None:
    """A worker process of a pool with one worker per core: torch and numpy's BLAS on one thread each."""
    import torch
    from threadpoolctl import threadpool_limits

    torch.set_num_threads(1)
    threadpool_limits(limits=1, user_api="blas")
