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
"""

from __future__ import annotations

import contextlib
import logging
import re
import threading
import time
from collections.abc import Collection
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from datetime import UTC, datetime, timedelta
from pathlib import Path
from typing import Any

from ... import store
from ...archive.writer import archive_filename
from ...db import Database
from ...storage import StorageHealth, storage_cause
from ..work.job import JobSpec, TaskOutcome, run_id_for
from ..work.phases import ARCHIVED, STORING_MAX, Phase, share
from .interface import Executor
from .placing import archive_error, placed_row

log = logging.getLogger("stickslip.jobs")
MAX_ATTEMPTS = 3  # runs of a job that failed on their own (a restart under it is not one)
# re-runs of a job because the service stopped under it: an API restart is not the job's
# fault, but a job that takes the service down with it every time must end too
MAX_INTERRUPTIONS = 5
MAX_SUBMIT_BACKOFF_S = 30.0
# what the archive folder holds: run-<id>.mcap and temporary files named ".*.tmp" (those of
# save_archive_bytes are ".run-<id>.mcap.<random>.tmp"); the sweep touches nothing else
# the runner's own archives only (run ids are uuid5 hex, service.jobs.model.run_id_for): an
# archive another command wrote into the folder (`stickslip measure --archive`, its
# run-measured-NAME.mcap) is not the runner's to remove
_ARCHIVE = re.compile(r"run-(?P<id>[0-9a-f]{32})\.mcap")
_TEMPORARY = re.compile(r"\..+\.tmp")


# coordinated jobs (optimisations spread over the workers) in flight at once, besides
# in_flight_limit jobs on workers: each is a thread of this process that mostly waits
MAX_COORDINATED = 8
# a job still running this long after its deadline ignored its stop flag: its worker is killed
KILL_GRACE_S = 10.0
PRUNE_EVERY_S = 60.0


@dataclass
class InFlight:
    job_id: str
    kind: str
    future: Any
    started: float
    began: float | None = None  # when a worker was first seen running it (monotonic)


class JobRunner:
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
        self._held: dict[str, TaskOutcome] = {}  # computed outcomes waiting for storage
        self.retention_days = retention_days
        self._next_prune = 0.0
        self.db = db
        self.deadline_s = deadline_s
        self.kill_grace_s = kill_grace_s
        self.executor = executor
        self.archive_dir = archive_dir
        self.in_flight_limit = in_flight
        self.poll_s = poll_s
        # an executor that refuses jobs (a Dask scheduler gone, a pool that cannot start) is
        # asked again after a delay that doubles up to MAX_SUBMIT_BACKOFF_S, not every round
        self.submit_backoff_s = submit_backoff_s
        self._backoff_s = 0.0
        self._next_submit = 0.0
        self._inflight: dict[str, InFlight] = {}
        # jobs whose outcome could not be stored nor their retry recorded (the database
        # failed twice): settled again on the next rounds, so none stays 'running'
        self._unsettled: dict[str, str] = {}
        self._progress: dict[str, float] = {}
        self._phases: dict[str, Phase] = {}  # read with _progress, so the two agree
        self._storing: set[str] = set()  # outcomes being written by this thread
        self._lock = threading.RLock()
        self._wake = threading.Event()
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None

    # -- lifecycle ------------------------------------------------------------------------
    def recover(self) -> int:
        """At start-up, before :meth:`start`: re-queue the jobs a previous process left
        running and sweep the archive folder (:meth:`sweep_archives`). Returns how many
        jobs were re-queued."""
        n, failed = store.requeue_interrupted(self.db, MAX_INTERRUPTIONS)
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
        if not self.archive_dir.is_dir():
            return []
        paths, run_ids = store.archive_references(self.db)
        kept = {Path(p).name for p in paths}
        removed = []
        for path in sorted(self.archive_dir.iterdir()):
            if path.is_symlink() or not path.is_file():
                continue
            archive = _ARCHIVE.fullmatch(path.name)
            if archive is not None:
                if path.name in kept or archive["id"] in run_ids:
                    continue
            elif not _TEMPORARY.fullmatch(path.name):
                continue
            try:
                path.unlink()
            except FileNotFoundError:
                continue
            except OSError as exc:
                log.warning("could not remove leftover archive file %s: %s", path, exc)
                continue
            log.warning("removed leftover archive file %s (%s)", path,
                        "no run row points to it" if archive else "an unfinished write")  # fmt: skip
            removed.append(path)
        return removed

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
            return busy or bool(store.queued_jobs(self.db, 1))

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
            kept = store.chunk_run_ids(self.db, job_id)  # gone with the cancel: their files too
            changed = store.cancel(self.db, job_id)
            flight = self._inflight.get(job_id)
            if changed and changed[1] == "cancelled" and flight is not None:
                self.executor.cancel(job_id, flight.future)
            if changed and changed[1] == "cancelled":
                self._remove_runs(kept)
            return changed

    # -- internals ------------------------------------------------------------------------
    def _coordinated(self, kind: str) -> bool:
        """Whether jobs of ``kind`` run as a coordinator that spreads chunks over the workers
        (an optimisation under :class:`~service.jobs.fanout.FanOut`) rather than on one."""
        coordinates = getattr(self.executor, "coordinates", None)
        return bool(coordinates is not None and coordinates(kind))

    def _shares_files(self) -> bool:
        """Whether the executor's workers see this process's files (they write archives)."""
        return bool(getattr(self.executor, "shares_files", False))

    def _claim(self) -> None:
        # A job run on a worker takes one of in_flight_limit slots. A coordinated one takes
        # none: it only queues chunks on the same workers, so several can feed them at once
        # (else a third case-study optimisation waited for one of the first two to end
        # while the workers ran out of chunks at the end of each).
        coordinated = sum(1 for f in self._inflight.values() if self._coordinated(f.kind))
        free = self.in_flight_limit - (len(self._inflight) - coordinated)
        coordinators = MAX_COORDINATED - coordinated
        if (free <= 0 and coordinators <= 0) or time.monotonic() < self._next_submit:
            return
        for job in store.queued_jobs(self.db, max(free, 0) + max(coordinators, 0)):
            if self._coordinated(job["kind"]):
                if coordinators <= 0:
                    continue
                coordinators -= 1
            else:
                if free <= 0:
                    continue
                free -= 1
            if not store.claim(self.db, job["id"]):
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
                store.release(self.db, job["id"], f"could not submit: {exc}")
                return
            self._backoff_s = 0.0
            # a finished job is harvested at once, not at the next poll
            on_done = getattr(future, "add_done_callback", None)
            if on_done is not None:
                on_done(lambda _f: self._wake.set())
            self._inflight[job["id"]] = InFlight(job["id"], job["kind"], future, time.monotonic())
            self._progress[job["id"]] = 0.0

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
                store.set_progress(self.db, job_id, p)

    def waiting(self, job_id: str) -> bool:
        """Claimed and handed to the executor, but no worker has begun it yet."""
        return job_id in self._inflight and not self.executor.started(job_id)

    def started(self, job_id: str) -> bool:
        """Whether a worker has begun the job (a claimed job may wait in the pool's queue)."""
        return job_id in self._inflight and self.executor.started(job_id)

    def _prune(self) -> None:
        """Delete the runs (rows, then archives) older than ``retention_days``, at most once
        every ``PRUNE_EVERY_S``."""
        if not self.retention_days or time.monotonic() < self._next_prune:
            return
        self._next_prune = time.monotonic() + PRUNE_EVERY_S
        cutoff = datetime.now(UTC) - timedelta(days=self.retention_days)
        paths = store.delete_runs(self.db, before=cutoff)
        if paths:
            removed = remove_archives(self.archive_dir.parent, paths)
            log.info("retention: deleted runs older than %g days (%d archives removed)",
                     self.retention_days, removed)  # fmt: skip

    def _enforce_deadlines(self) -> None:
        """The task stops itself at its deadline (the kernel reads its flag); one that is
        still running ``kill_grace_s`` later (stuck outside the kernel) has its worker
        killed, and the job alone is charged for it."""
        if self.deadline_s is None:
            return
        now = time.monotonic()
        for job_id, flight in self._inflight.items():
            if flight.began is None:
                if self.executor.started(job_id):
                    flight.began = now
                continue
            over = now - flight.began - self.deadline_s
            if over > self.kill_grace_s and not flight.future.done():
                reason = (f"killed: still running {over:.0f} s after its deadline of"
                          f" {self.deadline_s:g} s (STICKSLIP_JOB_DEADLINE_S)")  # fmt: skip
                if self.executor.kill(job_id, reason):
                    log.warning("job %s: %s", job_id, reason)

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
                store.release(self.db, job_id, "re-queued: another job's worker died")
                continue
            log.error("job %s: %s", job_id, cause)
            if cause.startswith("killed:"):
                self._end(job_id, "failed", cause)
            else:
                self._retry_or_fail(job_id, cause)

    def _store_or_hold(self, job_id: str, outcome: TaskOutcome) -> None:
        try:
            self._store(job_id, outcome)
        except Exception as exc:  # its files are gone already
            cause = storage_cause(exc)
            if cause is not None:
                # a full disk or read-only folder: the outcome is kept and stored once the
                # storage recovers, neither failed nor re-run (it was computed, it is fine)
                self._held[job_id] = outcome
                if self.health is not None:
                    self.health.failed(cause, f"storing job {job_id}")
                return
            log.exception("could not store the outcome of job %s", job_id)
            self._settle(job_id, f"could not store the result: {type(exc).__name__}: {exc}")

    def _store_held(self) -> None:
        for job_id, outcome in list(self._held.items()):
            self._storing.add(job_id)  # before it leaves _held: phase() says storing throughout
            del self._held[job_id]
            try:
                self._store_or_hold(job_id, outcome)
            finally:
                self._storing.discard(job_id)
            if job_id in self._held:
                return  # still failing: the rest wait too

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
        job = store.get_job(self.db, job_id)
        if job is None or job["status"] != "running":
            return
        if job["attempts"] - job["interruptions"] < MAX_ATTEMPTS:
            store.requeue(self.db, job_id, reason)
        else:
            self._end(job_id, "failed", reason)

    def _end(self, job_id: str, status: str, error: str | None, runs: Collection[str] = ()) -> None:
        """Finish a job that stores nothing, and remove the archives it leaves without a row:
        ``runs``, the chunks kept for it, and its first run's (a pool worker writes that
        itself, and may have died or been killed after writing it)."""
        kept = store.chunk_run_ids(self.db, job_id)  # the finish forgets them
        store.finish(self.db, job_id, status=status, result=None, error=error, runs=[], cells=[])
        self._remove_runs(kept | set(runs) | {run_id_for(job_id, 0)})

    def _store(self, job_id: str, outcome: TaskOutcome) -> None:
        if outcome.cancelled or not outcome.ok:
            status = "cancelled" if outcome.cancelled else "failed"
            self._end(job_id, status, outcome.error, _run_ids(outcome))
            return
        job = store.get_job(self.db, job_id)
        if job is None or job["status"] != "running":
            # cancelled while it ran: discard the result, and the archives a coordinator
            # wrote for it as its chunks came back (no row will point to them)
            self._remove_runs(_run_ids(outcome))
            return
        written: list[Path] = []
        try:
            self._store_runs(job_id, outcome, written)
        except BaseException:
            _unlink(written)  # no row will point to them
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
            _unlink(written)
            written.clear()
            if storage_cause(exc) is not None:
                raise  # held and stored again once the storage recovers
            self._end(job_id, "failed", archive_error(exc), _run_ids(outcome))
            return
        result = dict(outcome.result or {})
        recorded = store.finish(
            self.db,
            job_id,
            status="succeeded",
            result=result,
            error=None,
            runs=rows,
            cells=outcome.cells,
        )
        if not recorded:  # cancelled between the check and the commit: drop its files
            _unlink(written)
            self._remove_runs(_run_ids(outcome))
            return
        # the cached answers were prepared before the commit was counted (service/db.py)
        log.info("stored job %s: %d runs (%d archives, %.1f MB), %d cells in %.2f s",
                 job_id, len(rows), len(written),
                 sum(r.get("archive_bytes") or 0 for r in rows) / 1e6, len(outcome.cells),
                 time.perf_counter() - t0)  # fmt: skip

    def _remove_runs(self, run_ids: set[str]) -> None:
        """Remove the archives of runs no row nor kept chunk points to (a job that ended
        without storing them); the ones a row points to stay whatever asked."""
        gone = store.unreferenced(self.db, run_ids)
        remove_archives(self.archive_dir.parent,
                        [f"{self.archive_dir.name}/{archive_filename(r)}" for r in gone])  # fmt: skip


def _run_ids(outcome: TaskOutcome) -> set[str]:
    return {run.run_id for run in outcome.runs}


def _unlink(paths: list[Path]) -> None:
    for path in paths:
        with contextlib.suppress(FileNotFoundError):
            path.unlink()


def remove_archives(data_dir: Path, paths: list[str]) -> int:
    """Remove the archive files of deleted runs, or of runs a job ended without storing
    (paths relative to ``data_dir``). Returns how many were removed."""
    removed = 0
    for rel in paths:
        path = data_dir / rel
        try:
            path.unlink()
            removed += 1
        except FileNotFoundError:
            continue
        except OSError as exc:  # left for the start-up sweep: no row points to it now
            log.warning("could not remove the archive %s of a run no row points to: %s",
                        path.name, exc)  # fmt: skip
    return removed
