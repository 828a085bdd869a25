"""Where tasks run: a local process pool (the default) or a Dask distributed cluster.

Both run the same top-level :func:`service.jobs.work.tasks.run_job`, handed the kind's
serial run from the table of kinds (:mod:`service.jobs.coordinate.kinds`: the worker side
never looks it up), and hand back futures with ``done()``, ``result()`` and ``cancel()``.
Each also gives every job a *channel* (:mod:`service.jobs.work.channels`), a small
picklable object the task uses to report progress and to see a cancellation flag (between
cells, after a simulation, between an archive's chunks): shared-memory arrays made before
the pool for the pool, Dask ``Variable``/``Event`` objects on a cluster. Nothing else is
shared: no database, no filesystem.
"""

from __future__ import annotations

import contextlib
import itertools
import multiprocessing
import os
import signal
import threading
import time
from concurrent.futures import ProcessPoolExecutor
from typing import Any

from ..work.channels import DaskChannel, SlotChannel, init_pool_worker
from ..work.chunks import ChunkSpec, run_chunk
from ..work.job import JobSpec
from ..work.phases import CODES, PHASES, Phase
from ..work.tasks import run_job
from .interface import Executor
from .kinds import serial_run

# -- local process pool -------------------------------------------------------------------

SLOTS = 1024  # channels alive at once (jobs handed to the pool and not yet harvested)


class LocalExecutor:
    """A ``ProcessPoolExecutor`` of ``workers`` spawned processes (no fork of the API's threads)."""

    shares_files = True  # its workers write archives into the API's folder themselves

    def __init__(self, workers: int, memory_mb: int = 0) -> None:
        self.workers = workers
        self.memory_mb = memory_mb
        self._ctx = multiprocessing.get_context("spawn")
        self._owner = self._ctx.RawArray("q", SLOTS)
        self._progress = self._ctx.RawArray("d", SLOTS)
        self._cancel = self._ctx.RawArray("b", SLOTS)
        self._pid = self._ctx.RawArray("q", SLOTS)  # the worker running the slot's job
        self._phase = self._ctx.RawArray("b", SLOTS)  # CODES of the job's Phase
        self._killed: dict[int, tuple[str, str]] = {}  # pid -> (job id, why we killed it)
        self._culprits: dict[str, str] = {}
        self._free = list(range(SLOTS - 1, -1, -1))
        self._slots: dict[str, tuple[int, int]] = {}
        self._tokens = itertools.count(1)
        self._lock = threading.Lock()
        self._warmed = False
        self._pool = self._new_pool()

    def _new_pool(self) -> ProcessPoolExecutor:
        return ProcessPoolExecutor(
            max_workers=self.workers,
            mp_context=self._ctx,
            initializer=init_pool_worker,
            initargs=(
                os.getpid(),
                self._owner,
                self._progress,
                self._cancel,
                self._pid,
                self._phase,
                self.memory_mb,
            ),
        )

    def _channel(self, job_id: str, *, fresh: bool = True) -> SlotChannel:
        """The job's channel; ``fresh``: its progress and cancel flag cleared (a job handed
        over again), else as they are (one more chunk of a job already running)."""
        with self._lock:
            if job_id in self._slots:
                slot, token = self._slots[job_id]
                if not fresh:
                    return SlotChannel(slot, token)
            else:
                if not self._free:
                    raise RuntimeError(f"all {SLOTS} job channels are in use")
                slot, token = self._free.pop(), next(self._tokens)
                self._slots[job_id] = (slot, token)
            self._progress[slot] = 0.0
            self._phase[slot] = CODES[Phase.simulating]
            self._cancel[slot] = 0
            self._pid[slot] = 0
            self._owner[slot] = token
        return SlotChannel(slot, token)

    def warm(self, timeout_s: float = 60.0) -> int:
        """Start every worker and have each run :func:`~service.jobs.work.warm.warm_up`, so that
        the first jobs do not pay for the workers' start; once per pool, before any job.
        Returns how many workers answered within ``timeout_s`` (a slow one is no error)."""
        from ..work.warm import warm_up

        if self._warmed:
            return 0
        self._warmed = True
        deadline = time.monotonic() + timeout_s
        seen: set[int] = set()
        # a pool spawns a worker per task waiting, so tasks in flight at once reach
        # different workers; the first answers tell which have not been reached yet
        while len(seen) < self.workers and time.monotonic() < deadline:
            futures = [self._pool.submit(warm_up) for _ in range(self.workers - len(seen))]
            for future in futures:
                try:
                    seen.add(int(future.result(timeout=max(0.0, deadline - time.monotonic()))))
                except Exception:  # a broken or slow pool: jobs then pay for it, as before
                    return len(seen)
        return len(seen)

    def submit(self, job: JobSpec) -> Any:
        return _woken(
            self._pool,
            self._pool.submit(run_job, job, self._channel(job.job_id), serial_run(job.kind)),
        )

    def submit_chunk(self, chunk: ChunkSpec) -> Any:
        channel = self._channel(chunk.job.job_id, fresh=False)
        return _woken(self._pool, self._pool.submit(run_chunk, chunk, channel))

    def slots(self) -> int:
        return self.workers

    def progress(self, job_id: str) -> float | None:
        held = self._slots.get(job_id)
        return None if held is None else float(self._progress[held[0]])

    def phase(self, job_id: str) -> Phase | None:
        held = self._slots.get(job_id)
        return None if held is None else PHASES.get(int(self._phase[held[0]]))

    def started(self, job_id: str) -> bool:
        held = self._slots.get(job_id)
        return held is not None and self._pid[held[0]] != 0

    def cancel(self, job_id: str, future: Any) -> None:
        future.cancel()  # a job still waiting in the pool's queue never starts
        held = self._slots.get(job_id)
        if held is not None:
            self._cancel[held[0]] = 1

    def kill(self, job_id: str, reason: str) -> bool:
        """SIGKILL the worker running ``job_id`` (it ignored its stop flag). The pool breaks;
        :meth:`reset` then names this job as the one that caused it."""
        held = self._slots.get(job_id)
        pid = 0 if held is None else int(self._pid[held[0]])
        if not pid:
            return False
        self._killed[pid] = (job_id, reason)
        with contextlib.suppress(ProcessLookupError):
            os.kill(pid, signal.SIGKILL)
        return True

    def forget(self, job_id: str) -> None:
        with self._lock:
            held = self._slots.pop(job_id, None)
            if held is not None:
                self._owner[held[0]] = 0
                self._free.append(held[0])

    def reset(self) -> dict[str, str]:
        """Replace a broken pool (a worker process died). Returns ``{job id: cause}`` of the
        job(s) whose worker died by itself or was killed by :meth:`kill`; the pool then
        terminates every other worker (SIGTERM), and their jobs are not to blame. Called
        again for the same breakage (one call per broken future), it answers the same."""
        if not getattr(self._pool, "_broken", False):
            return dict(self._culprits)
        procs = list((self._pool._processes or {}).values())  # no public way to reach them
        for proc in procs:
            proc.join(timeout=2)
        running = {int(self._pid[slot]): job for job, (slot, _) in self._slots.items()}
        culprits: dict[str, str] = {}
        for proc in procs:
            pid, code = proc.pid, proc.exitcode
            job = running.get(pid or 0)
            if job is None or pid is None:
                continue
            if pid in self._killed:
                culprits[job] = self._killed.pop(pid)[1]
            elif code is not None and code != -signal.SIGTERM:
                culprits[job] = f"its worker process {pid} died ({_exit_text(code)})"
        self._culprits = culprits
        self._pool.shutdown(wait=False, cancel_futures=True)
        self._pool = self._new_pool()
        return dict(culprits)

    def close(self) -> None:
        """Stop now: jobs in flight are dropped, not waited for (their results would be
        thrown away; the runner re-queues them at the next start)."""
        procs = list((self._pool._processes or {}).values())  # no public way to reach them
        self._pool.shutdown(wait=False, cancel_futures=True)
        for proc in procs:
            proc.terminate()
        for proc in procs:
            proc.join(timeout=5)


def _woken(pool: ProcessPoolExecutor, future: Any) -> Any:
    """Wake the pool's manager thread once more after a submit. ``submit`` wakes it and only
    then spawns a worker on demand, so the manager may already be waiting on the sentinels
    of the workers it knew: the new worker's death would go unseen (the pool never breaks,
    its futures stay running) until something else wakes it. No public way to do this."""
    wakeup = getattr(pool, "_executor_manager_thread_wakeup", None)
    if wakeup is not None:
        with contextlib.suppress(Exception):
            wakeup.wakeup()
    return future


def _exit_text(code: int) -> str:
    if code < 0:
        with contextlib.suppress(ValueError):
            name = signal.Signals(-code).name
            hint = " (the kernel's OOM killer?)" if name == "SIGKILL" else ""
            return f"killed by {name}{hint}"
    return f"exit status {code}"


# -- Dask distributed ---------------------------------------------------------------------


class DaskExecutor:
    """``distributed.Client.submit`` of the same task on a cluster at ``dask://HOST:PORT``."""

    shares_files = False  # workers may be other machines: archives come back as bytes

    def __init__(self, address: str) -> None:
        from distributed import Client

        self.address = "tcp://" + address.removeprefix("dask://")
        self.client = Client(self.address, timeout="20s", set_as_default=False)

    def submit(self, job: JobSpec) -> Any:
        from distributed import Variable

        Variable(f"stickslip-progress-{job.job_id}", client=self.client).set(
            [0.0, Phase.simulating.value]
        )
        # pure=False: a re-run after a restart must run again, not reuse a cached result
        return self.client.submit(
            run_job, job, DaskChannel(job.job_id), serial_run(job.kind), pure=False, retries=0
        )

    def submit_chunk(self, chunk: ChunkSpec) -> Any:
        # pure=False as for jobs; a chunk whose worker is lost is re-run by the scheduler on
        # another worker (distributed.scheduler.allowed-failures times, then KilledWorker)
        return self.client.submit(
            run_chunk, chunk, DaskChannel(chunk.job.job_id), pure=False, retries=0
        )

    def slots(self) -> int:
        """Threads over all workers now connected (at least 1: tasks wait for a worker)."""
        return max(1, sum(self.client.nthreads().values()))

    def _reported(self, job_id: str) -> tuple[float, Phase] | None:
        from distributed import Variable

        try:
            fraction, phase = Variable(f"stickslip-progress-{job_id}", client=self.client).get(
                timeout=0.5
            )
            return float(fraction), Phase(phase)
        except Exception:
            return None

    def progress(self, job_id: str) -> float | None:
        reported = self._reported(job_id)
        return None if reported is None else reported[0]

    def phase(self, job_id: str) -> Phase | None:
        reported = self._reported(job_id)
        return None if reported is None else reported[1]

    def started(self, job_id: str) -> bool:
        return True  # the scheduler does not say; a submitted job counts as running

    def kill(self, job_id: str, reason: str) -> bool:
        return False  # a Dask worker is not ours to kill

    def cancel(self, job_id: str, future: Any) -> None:
        """Raise the job's flag; the task sees it (at its start if it has not started) and
        returns a cancelled outcome. The future is not cancelled: Dask cannot stop a running
        task, a cancelled future would be harvested while the task still ran on, and
        ``forget`` would then clear the flag that task was waiting to see."""
        from distributed import Event

        Event(f"stickslip-cancel-{job_id}", client=self.client).set()

    def forget(self, job_id: str) -> None:
        from distributed import Event, Variable

        with contextlib.suppress(Exception):
            Variable(f"stickslip-progress-{job_id}", client=self.client).delete()
        with contextlib.suppress(Exception):
            Event(f"stickslip-cancel-{job_id}", client=self.client).clear()

    def reset(self) -> dict[str, str]:
        return {}

    def close(self) -> None:
        self.client.close()


def make_executor(spec: str, workers: int, memory_mb: int = 0) -> Executor:
    if spec.startswith("dask://"):
        return DaskExecutor(spec)
    return LocalExecutor(workers, memory_mb)
