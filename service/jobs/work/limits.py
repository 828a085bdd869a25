"""The bounds a running job is held to, on the worker side: memory, deadline, cancellation.

* Memory: a pool worker's address space is capped (``RLIMIT_AS``) when it starts, so a job
  that would grow without end gets a ``MemoryError`` (its outcome: failed, with the limit
  named) instead of taking the machine.
* Deadline and cancellation: the compiled simulation loop reads a one-element ``int8``
  flag (``simcore.simulate(..., stop=)``). A :class:`StopWatch` thread raises that flag
  when the job's channel says it was cancelled or its deadline passed, so a running
  simulation stops within a fraction of a second of either. Between the phases of a job
  (an optimisation's cells, an archive's chunks) :meth:`StopWatch.check` raises instead.
"""

from __future__ import annotations

import contextlib
import resource
import threading
import time
from typing import Any

import numpy as np

from .job import JobCancelled

# how often the watch asks the channel (a round trip to the scheduler on Dask)
WATCH_POLL_S = 0.1


class DeadlineExceeded(Exception):
    """The job ran past its wall-clock deadline."""

    def __init__(self, deadline_s: float) -> None:
        super().__init__(
            f"stopped: the job ran past its deadline of {deadline_s:g} s (STICKSLIP_JOB_DEADLINE_S)"
        )


def memory_error_message() -> str:
    soft, _ = resource.getrlimit(resource.RLIMIT_AS)
    if soft == resource.RLIM_INFINITY:
        return "out of memory"
    return (
        f"out of memory: the job needed more than the worker's limit of {soft // 2**20} MB"
        " (STICKSLIP_WORKER_MEMORY_MB)"
    )


class StopWatch:
    """Raises ``flag[0]`` once the channel is cancelled or ``deadline_s`` has passed."""

    def __init__(self, channel: Any, deadline_s: float | None) -> None:
        self.channel = channel
        self.deadline_s = deadline_s
        self.started = time.monotonic()
        self.flag = np.zeros(1, dtype=np.int8)
        self.cancelled = False
        self.expired = False
        self._asked = self.started
        self._done = threading.Event()
        self._thread: threading.Thread | None = None

    def _poll(self, from_watch: bool = False) -> bool:
        # a channel is asked from the watch thread only if it says that is safe (shared
        # memory is; a Dask Event outside the task's thread would open a client of its own)
        ask = self.channel is not None and (
            not from_watch or getattr(self.channel, "thread_safe", False)
        )
        if self.deadline_s is not None and time.monotonic() - self.started > self.deadline_s:
            self.expired = True
        elif ask and self.channel.cancelled():
            self.cancelled = True
        if self.expired or self.cancelled:
            self.flag[0] = 1
            return True
        return False

    def should_stop(self) -> bool:
        """For the archive writer, between its chunks: asks the channel itself (at most every
        ``WATCH_POLL_S``), since the writer's long calls can hold the GIL from the watch."""
        now = time.monotonic()
        if not self.flag[0] and now - self._asked >= WATCH_POLL_S:
            self._asked = now
            self._poll()
        return bool(self.flag[0])

    def check(self) -> None:
        """Raise JobCancelled or DeadlineExceeded if the job should stop now."""
        if self.flag[0] or self._poll():
            self.raise_if_stopped()

    def raise_if_stopped(self) -> None:
        if self.expired:
            raise DeadlineExceeded(self.deadline_s or 0.0)
        if self.cancelled:
            raise JobCancelled()

    def __enter__(self) -> StopWatch:
        def watch() -> None:
            while not self._done.wait(WATCH_POLL_S):
                with contextlib.suppress(Exception):  # a lost scheduler: keep running
                    if self._poll(from_watch=True):
                        return

        self._thread = threading.Thread(target=watch, name="stickslip-stopwatch", daemon=True)
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._done.set()
        if self._thread is not None:
            self._thread.join()
