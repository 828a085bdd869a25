"""Harvesting: finished futures taken in, their outcomes stored as files and rows.

A finished task's archives are written under a temporary name and renamed; then one
transaction inserts its runs and cells (``ON CONFLICT DO NOTHING`` on run ids derived from
job id and cell index) and marks the job finished. A job whose outcome was lost (its future
raised, its worker died, the database failed) is re-queued while it has attempts left, else
failed; a worker death is charged to the job that ran on it only, the others go back to
the queue with their attempt given back.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Collection
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path

from ...db import chunks, job_states, jobs_table
from ...storage_health import storage_cause
from ..work.job import TaskOutcome, run_id_for
from ..work.phases import ARCHIVED, STORING_MAX, share
from .holding import Holding
from .placing import archive_error, placed_row
from .removal import remove_runs, unlink

log = logging.getLogger("stickslip.jobs")
MAX_ATTEMPTS = 3  # runs of a job that failed on their own (a restart under it is not one)


class Harvesting(Holding):
    def _harvest(self) -> None:
        for job_id, reason in list(self._unsettled.items()):
            self._settle(job_id, reason)
        broken: list[str] = []
        for job_id, flight in list(self._inflight.items()):
            if not flight.future.done():
                continue
            try:
                outcome: TaskOutcome = flight.future.result()
            except BrokenProcessPool:
                del self._inflight[job_id]
                broken.append(job_id)  # forgotten after reset() has read who ran it
                continue
            except BaseException as exc:  # cancelled future, lost Dask worker, ...
                del self._inflight[job_id]
                self.executor.forget(job_id)
                self._retry_or_fail(job_id, f"{type(exc).__name__}: {exc}")
                continue
            self._stored(job_id, 0.0)  # before the phase says storing: the two agree
            # storing before it leaves _inflight, so that phase() (read from request threads)
            # never finds it in neither and calls a job being stored queued
            self._storing.add(job_id)
            del self._inflight[job_id]
            self.executor.forget(job_id)
            try:
                self._store_or_hold(job_id, outcome)
            finally:
                self._storing.discard(job_id)
                self._progress.pop(job_id, None)
                self._phases.pop(job_id, None)
        if broken:
            self._worker_died(broken)

    def _worker_died(self, job_ids: list[str]) -> None:
        """A worker process died and took the pool down: the job it ran is charged (an
        attempt, or failed at once when it was killed for its deadline); the others were
        only interrupted and go back to the queue with their attempt given back."""
        culprits = self.executor.reset()
        blamed = [j for j in job_ids if j in culprits]
        if not blamed:  # nothing tells which one: every job pays, so none can loop forever
            culprits = {j: "a worker process died" for j in job_ids}
        for job_id in job_ids:
            self.executor.forget(job_id)
            self._progress.pop(job_id, None)
            cause = culprits.get(job_id)
            if cause is None:
                log.warning("job %s interrupted by another job's worker death; re-queued"
                            " without using an attempt", job_id)  # fmt: skip
                job_states.release(self.db, job_id, "re-queued: another job's worker died")
                continue
            log.error("job %s: %s", job_id, cause)
            if cause.startswith("killed:"):
                self._end(job_id, "failed", cause)
            else:
                self._retry_or_fail(job_id, cause)

    def _settle(self, job_id: str, reason: str) -> None:
        """Requeue or fail a job whose outcome was lost; if even that fails, try next round."""
        try:
            self._retry_or_fail(job_id, reason)
        except Exception:
            log.exception("could not requeue job %s; trying again", job_id)
            self._unsettled[job_id] = reason
        else:
            self._unsettled.pop(job_id, None)

    def _retry_or_fail(self, job_id: str, reason: str) -> None:
        job = jobs_table.get_job(self.db, job_id)
        if job is None or job["status"] != "running":
            return
        if job["attempts"] - job["interruptions"] < MAX_ATTEMPTS:
            job_states.requeue(self.db, job_id, reason)
        else:
            self._end(job_id, "failed", reason)

    def _end(self, job_id: str, status: str, error: str | None, runs: Collection[str] = ()) -> None:
        """Finish a job that stores nothing, and remove the archives it leaves without a row:
        ``runs``, the chunks kept for it, and its first run's (a pool worker writes that
        itself, and may have died or been killed after writing it)."""
        kept = chunks.run_ids(self.db, job_id)  # the finish forgets them
        job_states.finish(
            self.db, job_id, status=status, result=None, error=error, runs=[], cells=[]
        )
        self._remove_runs(kept | set(runs) | {run_id_for(job_id, 0)})

    def _store(self, job_id: str, outcome: TaskOutcome) -> None:
        if outcome.cancelled or not outcome.ok:
            status = "cancelled" if outcome.cancelled else "failed"
            self._end(job_id, status, outcome.error, _run_ids(outcome))
            return
        job = jobs_table.get_job(self.db, job_id)
        if job is None or job["status"] != "running":
            # cancelled while it ran: discard the result, and the archives a coordinator
            # wrote for it as its chunks came back (no row will point to them)
            self._remove_runs(_run_ids(outcome))
            return
        written: list[Path] = []
        try:
            self._store_runs(job_id, outcome, written)
        except BaseException:
            unlink(written)  # no row will point to them
            raise

    def _stored(self, job_id: str, fraction: float) -> None:
        """Progress through the storing phase (files, then the commit)."""
        # STORED itself once the commit is done (the job's row says 1.0 then)
        self._progress[job_id] = share(fraction, ARCHIVED, STORING_MAX)

    def _store_runs(self, job_id: str, outcome: TaskOutcome, written: list[Path]) -> None:
        t0 = time.perf_counter()
        rows = []
        try:
            for i, run in enumerate(outcome.runs):
                rows.append(placed_row(run, self.archive_dir, written))
                # the commit is one transaction: the files are most of what can be shown
                self._stored(job_id, 0.9 * (i + 1) / len(outcome.runs))
        except (OSError, ValueError) as exc:
            unlink(written)
            written.clear()
            if storage_cause(exc) is not None:
                raise  # held and stored again once the storage recovers
            self._end(job_id, "failed", archive_error(exc), _run_ids(outcome))
            return
        result = dict(outcome.result or {})
        recorded = job_states.finish(
            self.db,
            job_id,
            status="succeeded",
            result=result,
            error=None,
            runs=rows,
            cells=outcome.cells,
        )
        if not recorded:  # cancelled between the check and the commit: drop its files
            unlink(written)
            self._remove_runs(_run_ids(outcome))
            return
        # the cached answers were prepared before the commit was counted (service/db/database.py)
        log.info("stored job %s: %d runs (%d archives, %.1f MB), %d cells in %.2f s",
                 job_id, len(rows), len(written),
                 sum(r.get("archive_bytes") or 0 for r in rows) / 1e6, len(outcome.cells),
                 time.perf_counter() - t0)  # fmt: skip

    def _remove_runs(self, run_ids: set[str]) -> None:
        remove_runs(self.db, self.archive_dir, run_ids)


def _run_ids(outcome: TaskOutcome) -> set[str]:
    return {run.run_id for run in outcome.runs}
