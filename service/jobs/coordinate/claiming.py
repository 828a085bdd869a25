"""Claiming: queued jobs handed to the executor, as many as it has room for.

A job run on a worker takes one of ``in_flight_limit`` slots. A coordinated one (a
fanned-out kind, :mod:`.fanout`) takes none: it only queues chunks on the same workers, so
several can feed them at once (else a third case-study optimisation waited for one of the
first two to end while the workers ran out of chunks at the end of each). An executor that
refuses jobs (a Dask scheduler gone, a pool that cannot start) is asked again after a delay
that doubles up to ``MAX_SUBMIT_BACKOFF_S``, not every round.
"""

from __future__ import annotations

import logging
import time
from concurrent.futures.process import BrokenProcessPool

from ...db import job_states, jobs_table
from ..work.job import JobSpec
from .runner_state import InFlight, RunnerState

log = logging.getLogger("stickslip.jobs")
MAX_SUBMIT_BACKOFF_S = 30.0
# coordinated jobs (optimisations spread over the workers) in flight at once, besides
# in_flight_limit jobs on workers: each is a thread of this process that mostly waits
MAX_COORDINATED = 8


class Claiming(RunnerState):
    def _coordinated(self, kind: str) -> bool:
        """Whether jobs of ``kind`` run as a coordinator that spreads chunks over the workers
        (a fanned-out kind under :class:`~.fanout.FanOut`) rather than on one."""
        coordinates = getattr(self.executor, "coordinates", None)
        return bool(coordinates is not None and coordinates(kind))

    def _shares_files(self) -> bool:
        """Whether the executor's workers see this process's files (they write archives)."""
        return bool(getattr(self.executor, "shares_files", False))

    def _claim(self) -> None:
        coordinated = sum(1 for f in self._inflight.values() if self._coordinated(f.kind))
        free = self.in_flight_limit - (len(self._inflight) - coordinated)
        coordinators = MAX_COORDINATED - coordinated
        if (free <= 0 and coordinators <= 0) or time.monotonic() < self._next_submit:
            return
        for job in jobs_table.queued_jobs(self.db, max(free, 0) + max(coordinators, 0)):
            if self._coordinated(job["kind"]):
                if coordinators <= 0:
                    continue
                coordinators -= 1
            else:
                if free <= 0:
                    continue
                free -= 1
            if not job_states.claim(self.db, job["id"]):
                continue
            spec = JobSpec(
                job_id=job["id"],
                kind=job["kind"],
                spec=job["spec"],
                epoch_ns=int(job["epoch_ns"]),
                deadline_s=self.deadline_s,
                archive_dir=str(self.archive_dir) if self._shares_files() else None,
            )
            try:
                future = self.executor.submit(spec)
            except Exception as exc:  # executor unreachable: back to the queue, retried later
                if isinstance(exc, BrokenProcessPool):
                    self.executor.reset()
                self._backoff_s = min(
                    MAX_SUBMIT_BACKOFF_S, 2 * self._backoff_s or self.submit_backoff_s
                )
                self._next_submit = time.monotonic() + self._backoff_s
                log.warning("could not submit job %s (%s); trying again in %.1f s",
                            job["id"], exc, self._backoff_s)  # fmt: skip
                # not an attempt: the job never ran, so it must not use up its retries
                job_states.release(self.db, job["id"], f"could not submit: {exc}")
                return
            self._backoff_s = 0.0
            # a finished job is harvested at once, not at the next poll
            on_done = getattr(future, "add_done_callback", None)
            if on_done is not None:
                on_done(lambda _f: self._wake.set())
            self._inflight[job["id"]] = InFlight(job["id"], job["kind"], future, time.monotonic())
            self._progress[job["id"]] = 0.0
