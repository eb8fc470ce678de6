"""Where a run's chunks are worked: this process, local worker processes, or Ray tasks.

Each executor calls ``absorb(records, failures)`` in the run's process as chunks finish and stops
handing out work once a stop was requested (:data:`motiongen.pipeline.work.STOP`). Workers rebuild the
job's requests from the job itself (once per process), so the same chunk gives the same bytes
wherever it runs.
"""

from __future__ import annotations

import signal
from pathlib import Path
from typing import Callable

from motiongen.pipeline.plan import Chunk
from motiongen.pipeline.work import STOP, process_chunk, request_stop
from motiongen.schemas.job import Job

Absorb = Callable[[list, list], None]


def run_local(job: Job, todo: list[Chunk], out_dir: Path, skip, absorb: Absorb, hooks, requests) -> None:
    """The chunks one after another in this process."""
    for c in todo:
        if STOP["requested"]:
            break
        absorb(*process_chunk(job, c, str(out_dir), skip, hooks, requests[c.group_index]))


def _worker_init():
    from motiongen.core.threads import one_thread_per_process

    signal.signal(signal.SIGTERM, request_stop)
    signal.signal(signal.SIGINT, signal.SIG_IGN)   # the run's own process decides what an interrupt does
    one_thread_per_process()   # one worker per core: more threads per worker only contend


def _worker_chunk(args):
    job_json, chunk, out_dir, skip = args
    job = Job.model_validate_json(job_json)
    return chunk.ordinal, process_chunk(job, chunk, out_dir, skip)


def run_processes(job: Job, todo: list[Chunk], out_dir: Path, skip, absorb: Absorb, workers: int) -> None:
    """The chunks on ``workers`` local processes (spawned: torch and fork do not mix)."""
    import multiprocessing as mp
    from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait

    ctx = mp.get_context("spawn")
    job_json = job.model_dump_json()
    with ProcessPoolExecutor(max_workers=workers, mp_context=ctx, initializer=_worker_init) as pool:
        pending = {pool.submit(_worker_chunk, (job_json, c, str(out_dir), skip)) for c in todo}
        try:
            while pending:
                done, pending = wait(pending, timeout=0.5, return_when=FIRST_COMPLETED)
                for fut in done:
                    _, (records, failures) = fut.result()
                    absorb(records, failures)
                if STOP["requested"]:
                    for fut in pending:
                        fut.cancel()
                    for fut in pending:   # the chunks already running finish their asset in flight
                        if not fut.cancelled():
                            try:
                                _, (records, failures) = fut.result()
                                absorb(records, failures)
                            except Exception:
                                pass
                    break
        except BaseException:
            for fut in pending:
                fut.cancel()
            raise


def run_ray(job: Job, todo: list[Chunk], out_dir: Path, skip, absorb: Absorb, address: str | None) -> None:
    """The chunks as Ray tasks (a cluster at ``address``, or a local one started here)."""
    try:
        import ray
    except ImportError:
        from motiongen.errors import MissingDependencyError

        raise MissingDependencyError("ray", "--executor ray", extra="ray") from None
    started_here = False
    if not ray.is_initialized():
        ray.init(address=address, include_dashboard=False, log_to_driver=False)
        started_here = True
    try:
        remote_chunk = ray.remote(_worker_chunk)
        job_json = job.model_dump_json()
        refs = [remote_chunk.remote((job_json, c, str(out_dir), skip)) for c in todo]
        while refs:
            ready, refs = ray.wait(refs, num_returns=1)
            _, (records, failures) = ray.get(ready[0])
            absorb(records, failures)
            if STOP["requested"]:
                for r in refs:
                    ray.cancel(r)
                break
    finally:
        if started_here:
            ray.shutdown()
