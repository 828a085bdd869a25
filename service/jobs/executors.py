"""Where tasks run: a local process pool (the default) or a Dask distributed cluster.

Both run the same top-level :func:`service.jobs.tasks.run_job` and hand back futures with
``done()``, ``result()`` and ``cancel()``. Each also offers a *channel* per job, a small
picklable object the task uses to report progress and to see a cancellation flag between
cells: a ``multiprocessing`` manager dict for the pool, Dask ``Variable``/``Event`` objects
on a cluster. Nothing else is shared: no database, no filesystem.
"""

from __future__ import annotations

import contextlib
import multiprocessing
from concurrent.futures import ProcessPoolExecutor
from typing import Any, Protocol

from .model import JobSpec
from .tasks import run_job


class Executor(Protocol):
    def submit(self, job: JobSpec, *, with_channel: bool) -> Any: ...
    def progress(self, job_id: str) -> float | None: ...
    def cancel(self, job_id: str, future: Any) -> None: ...
    def forget(self, job_id: str) -> None: ...
    def reset(self) -> None: ...
    def close(self) -> None: ...


# -- local process pool -------------------------------------------------------------------


class ManagerChannel:
    """Progress and cancel flag in a manager dict shared with the pool's processes."""

    def __init__(self, shared: Any, job_id: str) -> None:
        self.shared = shared
        self.job_id = job_id

    def report(self, fraction: float) -> None:
        self.shared[f"p:{self.job_id}"] = float(fraction)

    def cancelled(self) -> bool:
        return bool(self.shared.get(f"c:{self.job_id}", False))


class LocalExecutor:
    """A ``ProcessPoolExecutor`` of ``workers`` spawned processes (no fork of the API's threads)."""

    def __init__(self, workers: int) -> None:
        self.workers = workers
        self._ctx = multiprocessing.get_context("spawn")
        self._pool = ProcessPoolExecutor(max_workers=workers, mp_context=self._ctx)
        self._manager: Any = None
        self._shared: Any = None

    def _channel(self, job_id: str) -> ManagerChannel:
        if self._manager is None:
            self._manager = self._ctx.Manager()
            self._shared = self._manager.dict()
        self._shared[f"p:{job_id}"] = 0.0
        return ManagerChannel(self._shared, job_id)

    def submit(self, job: JobSpec, *, with_channel: bool) -> Any:
        channel = self._channel(job.job_id) if with_channel else None
        return self._pool.submit(run_job, job, channel)

    def progress(self, job_id: str) -> float | None:
        if self._shared is None:
            return None
        with contextlib.suppress(Exception):
            return self._shared.get(f"p:{job_id}")
        return None

    def cancel(self, job_id: str, future: Any) -> None:
        future.cancel()  # a job still waiting in the pool's queue never starts
        if self._shared is not None:
            with contextlib.suppress(Exception):
                self._shared[f"c:{job_id}"] = True

    def forget(self, job_id: str) -> None:
        if self._shared is not None:
            with contextlib.suppress(Exception):
                self._shared.pop(f"p:{job_id}", None)
                self._shared.pop(f"c:{job_id}", None)

    def reset(self) -> None:
        """Replace a broken pool (a worker process died)."""
        self._pool.shutdown(wait=False, cancel_futures=True)
        self._pool = ProcessPoolExecutor(max_workers=self.workers, mp_context=self._ctx)

    def close(self) -> None:
        self._pool.shutdown(wait=True, cancel_futures=True)
        if self._manager is not None:
            self._manager.shutdown()
            self._manager = None
            self._shared = None


# -- Dask distributed ---------------------------------------------------------------------


class DaskChannel:
    """Progress in a Dask ``Variable``, the cancel flag in a Dask ``Event`` (by job id)."""

    def __init__(self, job_id: str) -> None:
        self.job_id = job_id

    def report(self, fraction: float) -> None:
        from distributed import Variable

        Variable(f"stickslip-progress-{self.job_id}").set(float(fraction))

    def cancelled(self) -> bool:
        from distributed import Event

        return Event(f"stickslip-cancel-{self.job_id}").is_set()


class DaskExecutor:
    """``distributed.Client.submit`` of the same task on a cluster at ``dask://HOST:PORT``."""

    def __init__(self, address: str) -> None:
        from distributed import Client

        self.address = "tcp://" + address.removeprefix("dask://")
        self.client = Client(self.address, timeout="20s", set_as_default=False)

    def submit(self, job: JobSpec, *, with_channel: bool) -> Any:
        from distributed import Variable

        channel = None
        if with_channel:
            Variable(f"stickslip-progress-{job.job_id}", client=self.client).set(0.0)
            channel = DaskChannel(job.job_id)
        # pure=False: a re-run after a restart must run again, not reuse a cached result
        return self.client.submit(run_job, job, channel, pure=False, retries=0)

    def progress(self, job_id: str) -> float | None:
        from distributed import Variable

        try:
            return float(
                Variable(f"stickslip-progress-{job_id}", client=self.client).get(timeout=0.5)
            )
        except Exception:
            return None

    def cancel(self, job_id: str, future: Any) -> None:
        from distributed import Event

        Event(f"stickslip-cancel-{job_id}", client=self.client).set()
        with contextlib.suppress(Exception):
            future.cancel()

    def forget(self, job_id: str) -> None:
        from distributed import Event, Variable

        with contextlib.suppress(Exception):
            Variable(f"stickslip-progress-{job_id}", client=self.client).delete()
        with contextlib.suppress(Exception):
            Event(f"stickslip-cancel-{job_id}", client=self.client).clear()

    def reset(self) -> None:
        pass

    def close(self) -> None:
        self.client.close()


def make_executor(spec: str, workers: int) -> Executor:
    if spec.startswith("dask://"):
        return DaskExecutor(spec)
    return LocalExecutor(workers)
