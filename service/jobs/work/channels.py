"""How a running task talks to its executor: progress, phase, the cancel flag.

Each lives in the worker's process (a local pool process or a Dask worker) and is handed
to the task with its job; the coordinator's executors (:mod:`service.jobs.coordinate.
executors`) make them and read the other end. A local pool's channels are shared-memory
arrays made before the pool (they reach the workers through :func:`init_pool_worker`, the
pool's initializer); a cluster's are Dask ``Variable``/``Event`` objects named by job id.
"""

from __future__ import annotations

import contextlib
import os
from typing import Any

from ...processes import die_with_parent, limit_memory
from .phases import CODES, Phase

# in a pool worker: (owner, progress, cancel, pid, phase) arrays, one element per slot
_SHARED: tuple[Any, Any, Any, Any, Any] | None = None


class SlotChannel:
    """Progress and cancel flag of one job in shared-memory arrays made before the pool.

    The arrays reach the workers through the pool's initializer (no server process, unlike
    a ``multiprocessing.Manager``); the channel itself is just ``(slot, token)``. A slot is
    reused after its job is forgotten; the token tells a stale task that it is no longer
    wanted, which it reads as a cancellation."""

    thread_safe = True  # reads shared memory: any thread of the task may ask

    def __init__(self, slot: int, token: int) -> None:
        self.slot = slot
        self.token = token

    def begin(self) -> None:
        """The task started in this process: the executor knows which worker runs it."""
        if _SHARED is not None and _SHARED[0][self.slot] == self.token:
            _SHARED[3][self.slot] = os.getpid()

    def report(self, fraction: float, phase: Phase = Phase.simulating) -> None:
        if _SHARED is not None and _SHARED[0][self.slot] == self.token:
            _SHARED[4][self.slot] = CODES[phase]
            _SHARED[1][self.slot] = float(fraction)

    def cancelled(self) -> bool:
        if _SHARED is None:
            return False
        owner, _, cancel, _, _ = _SHARED
        return owner[self.slot] != self.token or bool(cancel[self.slot])


def init_pool_worker(
    parent_pid: int, owner: Any, progress: Any, cancel: Any, pid: Any, phase: Any, memory_mb: int
) -> None:
    """Pool initializer: the shared channel arrays, the memory limit, and exit when the API
    process dies."""
    global _SHARED
    _SHARED = (owner, progress, cancel, pid, phase)
    limit_memory(memory_mb)
    die_with_parent(parent_pid)


class DaskChannel:
    """Progress in a Dask ``Variable``, the cancel flag in a Dask ``Event`` (by job id)."""

    def __init__(self, job_id: str) -> None:
        self.job_id = job_id

    def report(self, fraction: float, phase: Phase = Phase.simulating) -> None:
        from distributed import Variable

        Variable(f"stickslip-progress-{self.job_id}").set([float(fraction), phase.value])

    def cancelled(self) -> bool:
        from distributed import Event

        return Event(f"stickslip-cancel-{self.job_id}").is_set()

    def attempt(self, chunk: str) -> int:
        """Which attempt at the job's ``chunk`` this is (1: the first). The scheduler runs
        a lost worker's chunks again by itself: the coordinator learns of it only here. A
        count that cannot be kept (the scheduler busy) says 1, and so does the next attempt
        at a chunk whose worker was lost in its first moments, before it counted: only the
        count is lost."""
        from distributed import Variable

        counter = Variable(f"stickslip-chunk-{self.job_id}-{chunk}")
        try:
            try:
                before = int(counter.get(timeout=0))
            except TimeoutError:  # not set: no attempt before this one
                before = 0
            counter.set(before + 1)
        except Exception:
            return 1
        return before + 1

    def finished(self, chunk: str) -> None:
        """The chunk ran to its end: its attempt count is not needed any more."""
        from distributed import Variable

        with contextlib.suppress(Exception):
            Variable(f"stickslip-chunk-{self.job_id}-{chunk}").delete()
