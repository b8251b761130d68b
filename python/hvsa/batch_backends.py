"""Where the runs of a batch execute: a local process pool, or a Dask cluster.

Both yield (spec, record) as runs finish, record None for a mesh that was not
run (its line is then left to a later resume); the driver writes the lines.
"""

import os
import uuid

from . import batch_runner


class BackendError(Exception):
    pass


def failed_record(spec, message):
    return {"mesh": spec["mesh"], "status": "error", "k": spec["k"] if spec["k"] != "auto" else None,
            "energy": None, "errors": None, "seconds": None, "exit_code": None, "signal": None,
            "message": message, "max_rss_mb": None, "host": None}


def run_pool(specs, jobs):
    """Runs the specs on `jobs` local processes, each waiting on one CLI run."""
    import concurrent.futures as cf
    from concurrent.futures.process import BrokenProcessPool
    lost = {}  # mesh -> times its pool worker died under it
    todo = list(specs)
    while todo:
        pool = cf.ProcessPoolExecutor(max_workers=jobs, initializer=batch_runner.die_with_parent,
                                      initargs=(os.getpid(),))
        finished = False
        try:
            futures = {pool.submit(batch_runner.run_mesh, spec): spec for spec in todo}
            todo = []
            for future in cf.as_completed(futures):
                spec = futures[future]
                try:
                    yield spec, future.result()
                except BrokenProcessPool:
                    # A worker died (the OOM killer, a signal): every pending
                    # future fails with it, so they go round again in a new
                    # pool; a mesh that was running each time is given up.
                    lost[spec["mesh"]] = lost.get(spec["mesh"], 0) + 1
                    if lost[spec["mesh"]] < 3:
                        todo.append(spec)
                    else:
                        yield spec, failed_record(spec, "the batch's worker process died 3 times running it")
                except Exception as e:  # a bug in the runner must not stop the batch
                    yield spec, failed_record(spec, f"batch runner failed: {e!r}")
            finished = True
        finally:
            # Waiting joins the pool's threads (a broken pool's too, or they
            # complain at exit); an interrupted batch does not wait for runs.
            pool.shutdown(wait=finished, cancel_futures=True)


def run_dask(specs, address):
    """Runs the specs as tasks on the Dask cluster at `address`.

    The scheduler re-runs the tasks of a lost worker elsewhere; a task that
    fails on distributed.scheduler.allowed-failures workers (default 3) comes
    back as KilledWorker and is recorded as an error.
    """
    try:
        import cloudpickle
        from distributed import Client, as_completed
        from distributed.scheduler import KilledWorker
    except ImportError as e:
        raise BackendError(f"--scheduler needs Dask distributed (Debian: python3-distributed): {e}")
    # By value: workers need not import hvsa (nor its compiled module).
    cloudpickle.register_pickle_by_value(batch_runner)
    try:
        client = Client(address, timeout="30s", set_as_default=False)
    except (OSError, TimeoutError) as e:
        raise BackendError(f"cannot connect to the Dask scheduler at {address}: {e}")
    try:
        tag = uuid.uuid4().hex[:8]  # keys of an earlier, killed batch may still live
        futures = {}
        for index, spec in enumerate(specs):
            future = client.submit(batch_runner.run_on_dask_worker, spec, key=f"hvsa-{tag}-{index}",
                                   pure=False, priority=len(specs) - index)
            futures[future.key] = (future, spec)
        for future, result in as_completed([f for f, _ in futures.values()], with_results=True,
                                           raise_errors=False, loop=client.loop):
            spec = futures[future.key][1]
            if isinstance(result, dict):
                yield spec, result
            elif isinstance(result, KilledWorker):
                yield spec, failed_record(spec, f"its run took down Dask workers repeatedly: {result}")
            elif future.status == "cancelled":
                yield spec, None  # the scheduler is gone: a resume runs it
            else:
                yield spec, failed_record(spec, f"Dask task failed: {result!r}")
    finally:
        client.close()
