"""The job runner of the API process: claims queued jobs, hands them to the executor, stores
what comes back. It is the only code that turns a task's outcome into files and rows.

``step()`` does one round (harvest finished futures, refresh progress, claim new jobs);
a background thread calls it in a loop when serving, and tests call :meth:`drain`, which
steps until nothing is queued or in flight (arq's ``burst`` mode): deterministic, no sleeps
in the test to guess at.

Durability: a job is ``queued`` in DuckDB before the client hears of it. On start,
``running`` jobs (the process died under them) go back to ``queued``. A finished task's
archives are written under a temporary name and renamed; then one transaction inserts its
runs and cells (``ON CONFLICT DO NOTHING`` on run ids derived from job id and cell index)
and marks the job finished. A crash before that commit re-runs the job and rewrites the
same files under the same names; a crash after it finds the job finished. A crash
between the rename and the commit of a job that is then cancelled, or in the middle of a
write, leaves a file no row points to: :meth:`JobRunner.recover` sweeps those at start-up.

The runner is its duties, one module each: claiming (:mod:`.claiming`), harvesting and
storing (:mod:`.harvest`), holding outcomes while the storage is down (:mod:`.holding`),
deadlines (:mod:`.deadlines`), retention (:mod:`.retention`), the start-up sweep
(:mod:`.sweep`) and removing archives no row points to (:mod:`.removal`, also the
``DELETE`` routes'), over the state they share (:mod:`.runner_state`). This module is its
lifecycle, its one round and what the API asks of it.
"""

from __future__ import annotations

import logging
import threading
import time
from pathlib import Path

from ...db import Database, chunks, job_states, jobs_table
from ...storage_health import StorageHealth, storage_cause
from ..work.phases import Phase
from .claiming import MAX_SUBMIT_BACKOFF_S, Claiming
from .deadlines import KILL_GRACE_S, Deadlines
from .harvest import MAX_ATTEMPTS, Harvesting
from .interface import Executor
from .removal import remove_archives
from .retention import Retention
from .sweep import sweep_archives

__all__ = ["MAX_ATTEMPTS", "MAX_INTERRUPTIONS", "JobRunner", "remove_archives"]

log = logging.getLogger("stickslip.jobs")
# re-runs of a job because the service stopped under it: an API restart is not the job's
# fault, but a job that takes the service down with it every time must end too
MAX_INTERRUPTIONS = 5


class JobRunner(Harvesting, Claiming, Deadlines, Retention):
    def __init__(
        self,
        db: Database,
        executor: Executor,
        archive_dir: Path,
        *,
        in_flight: int,
        poll_s: float = 0.05,
        submit_backoff_s: float = 0.5,
        deadline_s: float | None = None,
        kill_grace_s: float = KILL_GRACE_S,
        retention_days: float = 0.0,
        health: StorageHealth | None = None,
    ) -> None:
        self.health = health
        self.retention_days = retention_days
        self.db = db
        self.deadline_s = deadline_s
        self.kill_grace_s = kill_grace_s
        self.executor = executor
        self.archive_dir = archive_dir
        self.in_flight_limit = in_flight
        self.poll_s = poll_s
        self.submit_backoff_s = submit_backoff_s
        self._init_state()
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None

    # -- lifecycle ------------------------------------------------------------------------
    def recover(self) -> int:
        """At start-up, before :meth:`start`: re-queue the jobs a previous process left
        running and sweep the archive folder (:meth:`sweep_archives`). Returns how many
        jobs were re-queued."""
        n, failed = job_states.requeue_interrupted(self.db, MAX_INTERRUPTIONS)
        if n:
            log.warning("re-queued %d job(s) interrupted by a restart", n)
        if failed:
            log.error("failed %d job(s) interrupted by %d restarts", failed, MAX_INTERRUPTIONS)
        self.sweep_archives()
        return n

    def sweep_archives(self) -> list[Path]:
        """Remove leftover temporary archive files (``.*.tmp``) and archives that no run row
        points to (orphans of attempts killed between the rename and the commit; a re-run
        writes them again). A file a row points to, by its archive path or by its run id,
        is never removed; nor is any file the runner does not write. Only safe while no job
        is being stored, i.e. before the runner starts. Returns the removed paths."""
        return sweep_archives(self.db, self.archive_dir)

    def start(self) -> None:
        """Warm the executor's workers (when it can: a local pool), then run the loop."""
        warm = getattr(self.executor, "warm", None)
        if warm is not None:
            t0 = time.perf_counter()
            n = warm()
            if n:
                log.info("%d worker(s) warmed up in %.1f s", n, time.perf_counter() - t0)
        self._thread = threading.Thread(target=self._loop, name="stickslip-runner", daemon=True)
        self._thread.start()

    def stop(self) -> None:
        self._stop.set()
        self._wake.set()
        if self._thread is not None:
            self._thread.join(timeout=10)

    def wake(self) -> None:
        self._wake.set()

    def _loop(self) -> None:
        pause, last = self.poll_s, ""
        while not self._stop.is_set():
            try:
                self.step()
                pause, last = self.poll_s, ""
            except Exception as exc:  # keep serving; the job stays queued or running for retry
                cause = storage_cause(exc)
                if cause is not None and self.health is not None:
                    self.health.failed(cause, "job runner")  # logs once, not every round
                elif repr(exc) != last:  # the same failure again is not logged again
                    log.exception("job runner step failed")
                last = repr(exc)
                # a failing round is tried again later and later, up to MAX_SUBMIT_BACKOFF_S
                pause = min(MAX_SUBMIT_BACKOFF_S, 2 * pause)
            self._wake.wait(pause)
            self._wake.clear()

    # -- one round ------------------------------------------------------------------------
    def step(self) -> bool:
        """Harvest, refresh progress, claim. Returns True while work is queued or in flight."""
        with self._lock:
            if self.health is not None and self.health.check() is not None:
                # nothing can be written: outcomes wait (in their futures), no job is claimed
                return True
            self._store_held()
            self._harvest()
            self._refresh_progress()
            self._enforce_deadlines()
            self._prune()
            self._claim()
            busy = bool(self._inflight) or bool(self._unsettled) or bool(self._held)
            return busy or bool(jobs_table.queued_jobs(self.db, 1))

    def drain(self, timeout_s: float = 120.0) -> None:
        """Run until no job is queued or in flight (tests; like arq's burst mode)."""
        deadline = time.monotonic() + timeout_s
        while self.step():
            if time.monotonic() > deadline:
                raise TimeoutError(f"jobs still pending after {timeout_s} s")
            time.sleep(0.01)

    def progress(self, job_id: str) -> float | None:
        return self._progress.get(job_id)

    def phase(self, job_id: str) -> Phase | None:
        """What a job in flight is doing (None: not in flight here)."""
        if job_id in self._storing or job_id in self._held:
            return Phase.storing
        if job_id not in self._inflight:
            return None
        if not self.executor.started(job_id):
            return Phase.queued
        return self._phases.get(job_id, Phase.simulating)

    def cancel(self, job_id: str) -> tuple[str, str] | None:
        with self._lock:
            kept = chunks.run_ids(self.db, job_id)  # gone with the cancel: their files too
            changed = job_states.cancel(self.db, job_id)
            flight = self._inflight.get(job_id)
            if changed and changed[1] == "cancelled" and flight is not None:
                self.executor.cancel(job_id, flight.future)
            if changed and changed[1] == "cancelled":
                self._remove_runs(kept)
            return changed

    # -- what the API asks, and the progress it shows --------------------------------------
    def _refresh_progress(self) -> None:
        for job_id in self._inflight:
            # a task writes its phase, then its progress: the phase read again after the
            # progress tells whether the two belong together (else read both once more)
            phase = self.executor.phase(job_id)
            p = self.executor.progress(job_id)
            again = self.executor.phase(job_id)
            if again != phase:
                phase, p = again, self.executor.progress(job_id)
            if phase is not None:
                self._phases[job_id] = phase
            if p is not None and p != self._progress.get(job_id):
                self._progress[job_id] = p
                job_states.set_progress(self.db, job_id, p)

    def waiting(self, job_id: str) -> bool:
        """Claimed and handed to the executor, but no worker has begun it yet."""
        return job_id in self._inflight and not self.executor.started(job_id)

    def started(self, job_id: str) -> bool:
        """Whether a worker has begun the job (a claimed job may wait in the pool's queue)."""
        return job_id in self._inflight and self.executor.started(job_id)
