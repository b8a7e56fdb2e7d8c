"""Tasks on a ``dask.distributed`` cluster (basin tiles, seaway realisations), surviving lost workers and restarts.

Every task carries its whole tile specification (a few kB: the packed system, the grid axes and the
attractor table), so no data lives only on one worker: a task whose worker dies is simply run again,
by the scheduler or, for a task the cluster gave up on or cancelled (a restart), by resubmitting it
here. Tiles are deterministic, so a result computed twice is the same bit for bit.

The cluster is reached, and its workers awaited, before the seeds are computed, so an unreachable
scheduler or a cluster without workers costs one sentence and no work; a cluster that loses every
worker mid-run (and gets none back within ``WORKERS_GONE`` seconds) ends the run with one sentence too,
the finished tiles kept in the store.
"""

from __future__ import annotations

import time
import uuid

CONNECT_TIMEOUT = 10.0   # s to reach a scheduler
WORKER_WAIT = 10.0       # s to wait for the first worker
MAX_RESUBMIT = 5         # times one tile is sent again after its task was lost
WORKERS_GONE = 120.0     # s without any worker, mid-run, before the run gives up (a restart takes seconds)
POLL = 0.02              # s between looks for a finished tile
LOOK = 1.0               # s between looks at the cluster's workers while no tile arrives


def _need():
    try:
        import distributed
    except ImportError:
        raise ImportError("scheduler= needs dask.distributed; install it with: pip install shiproll[distributed]") from None
    return distributed


def check_scheduler(scheduler) -> None:
    """Refuse anything but None, a scheduler address or a ``distributed.Client`` (before any work)."""
    if scheduler is None:
        return
    if isinstance(scheduler, str):
        if not scheduler.strip():
            raise ValueError("scheduler='' is empty; give the scheduler address (e.g. 'tcp://10.0.0.5:8786') or None")
        _need()
        return
    distributed = _need()
    if not isinstance(scheduler, distributed.Client):
        raise TypeError(f"scheduler must be a dask scheduler address (str), a distributed.Client or None, "
                        f"got {type(scheduler).__name__}")


def connect(scheduler):
    """``(client, own)`` for a scheduler address or client, with workers present; ValueError otherwise."""
    distributed = _need()
    own = isinstance(scheduler, str)
    if own:
        try:
            client = distributed.Client(scheduler, timeout=CONNECT_TIMEOUT, set_as_default=False)
        except (OSError, TimeoutError) as exc:
            raise ValueError(f"cannot reach the dask scheduler at {scheduler} within {CONNECT_TIMEOUT:g} s "
                             f"({type(exc).__name__}); start it (dask scheduler) or check the address") from None
    else:
        client = scheduler
    try:
        client.wait_for_workers(1, timeout=WORKER_WAIT)
    except (OSError, TimeoutError):
        where = scheduler if own else getattr(client, "scheduler", None) and client.scheduler.address
        if own:
            client.close()
        raise ValueError(f"the dask cluster at {where} has no workers after {WORKER_WAIT:g} s; start some "
                         f"(dask worker {where}) or run without a scheduler") from None
    return client, own


def _lost_types():
    import asyncio
    import concurrent.futures

    from distributed.client import FutureCancelledError
    from distributed.comm.core import CommClosedError
    from distributed.scheduler import KilledWorker

    return (FutureCancelledError, KilledWorker, CommClosedError, asyncio.CancelledError,
            concurrent.futures.CancelledError)


def run_on_cluster(spec, todo, scheduler, finished, compute_tile):
    """Run ``compute_tile(spec, k)`` for ``k`` in ``todo`` on the cluster; ``finished(k, arrays)`` in order of arrival."""
    distributed = _need()
    client, own = connect(scheduler) if isinstance(scheduler, str) else (scheduler, False)
    lost = _lost_types()
    run_id = uuid.uuid4().hex[:8]
    try:
        pending = list(todo)
        tries = dict.fromkeys(todo, 0)
        futures = {}

        ac = distributed.as_completed(loop=client.loop)

        def submit(k):
            f = client.submit(compute_tile, spec, k, pure=False, key=f"shiproll-tile-{run_id}-{k}-{tries[k]}")
            futures[f] = k
            ac.add(f)

        def workers():
            try:
                return sum(client.nthreads().values())
            except Exception:  # noqa: BLE001 - during a restart the scheduler may not answer
                return 0

        def refill():
            while pending and len(futures) < max(2, 2 * workers()):
                submit(pending.pop(0))

        refill()
        seen = looked = time.monotonic()  # when workers were last seen, when last looked for
        while futures:
            done = ac.next_batch(block=False) if ac.has_ready() else ()
            if not done:
                time.sleep(POLL)
                now = time.monotonic()
                if now - looked >= LOOK:
                    looked = now
                    if workers():
                        seen = now
                if now - seen >= WORKERS_GONE:
                    raise ValueError(f"the dask cluster has had no workers for {WORKERS_GONE:g} s with "
                                     f"{len(futures) + len(pending)} tile(s) left; start workers and rerun (a store "
                                     "keeps the finished tiles)")
                continue
            seen = time.monotonic()
            for f in done:
                k = futures.pop(f)
                try:
                    arrays = f.result()
                except lost as exc:
                    tries[k] += 1
                    if tries[k] > MAX_RESUBMIT:
                        raise RuntimeError(f"tile {k} was lost {tries[k]} times on the cluster (last: "
                                           f"{type(exc).__name__}); check the workers' logs and memory, then rerun "
                                           "(a store keeps the finished tiles)") from None
                    submit(k)
                    continue
                finally:
                    f.release()
                finished(k, arrays)
            refill()
    finally:
        if own:
            client.close()
