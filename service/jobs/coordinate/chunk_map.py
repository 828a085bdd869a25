"""A fanned-out job's batches over the workers, gathered in order: :class:`ChunkMap`.

simcore's studies are given a ``map_cells`` (an optimisation's phases) or a ``map_fn`` (a
calibration's batches); :class:`ChunkMap` is both. It cuts a batch into chunks
(:mod:`service.jobs.work.chunks`), runs each on the base executor, runs a lost one again
(at most ``MAX_CHUNK_ATTEMPTS`` times), writes the archives a chunk brings back as it lands,
saves every finished chunk in the ledger (:mod:`.ledger`) and takes the ones an earlier
attempt finished from there. :class:`Control` is what the runner sees of the job meanwhile.
"""

from __future__ import annotations

import contextlib
import hashlib
import logging
import pickle
import queue
import threading
import time
from collections import Counter
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field, replace
from functools import partial
from pathlib import Path
from typing import Any, TypeVar

from simcore import OutputOptions, SimulationCase, SolverOptions
from simcore.solvers.batch import CellOutcome

from ...storage_health import storage_cause
from ..work.chunks import (
    CALL_CHUNKS_PER_SLOT,
    CallsWork,
    CellsWork,
    ChunkOutcome,
    ChunkSpec,
    chunk_bounds,
)
from ..work.job import JobCancelled, JobSpec, RunOutcome
from ..work.limits import DeadlineExceeded
from .interface import Executor
from .ledger import ChunkLedger, chunk_key
from .placing import placed_row

log = logging.getLogger("stickslip.jobs")
MAX_CHUNK_ATTEMPTS = 3
WAIT_S = 0.1  # how often a waiting coordinator looks at its cancel flag
STORAGE_RETRY_S = 0.5  # how often a chunk's write is tried again while the storage refuses it
T = TypeVar("T")


class ChunkFailed(Exception):
    """A chunk failed for good (its task's error, or its worker lost too often)."""


@dataclass
class Control:
    """What the runner sees of a fanned-out job while its coordinator runs."""

    cancel: threading.Event = field(default_factory=threading.Event)
    closing: bool = False  # the API is stopping: the job resumes at its next start
    progress: float = 0.0
    tasks: Counter[str] = field(default_factory=Counter)  # chunks finished, by worker
    retried: int = 0
    resumed: int = 0  # chunks an earlier attempt finished, taken from the ledger
    written: list[Path] = field(default_factory=list)
    began: float = field(default_factory=time.monotonic)
    cpu0_s: float = 0.0  # the coordinator thread's CPU time when it began

    def execution(self) -> dict[str, object]:
        """Asked by the coordinator's thread: its CPU time is this thread's so far."""
        return {"tasks": sum(self.tasks.values()), "retried": self.retried,
                "resumed": self.resumed, "workers": dict(sorted(self.tasks.items())),
                "coordinator_cpu_s": round(time.thread_time() - self.cpu0_s, 3)}  # fmt: skip


class ChunkMap:
    """A job's batches over an executor's workers: ``simcore.solvers.batch.CellMap`` for a
    study's cells (call it), a ``map_fn`` for any picklable function (:meth:`map`)."""

    def __init__(
        self, base: Executor, job: JobSpec, control: Control, archive_dir: Path,
        reset: Callable[[], object], ledger: ChunkLedger | None = None,
    ) -> None:  # fmt: skip
        self.base = base
        self.job = job
        # what a chunk carries of its job: the id and epoch, not the spec (a calibration's
        # holds the measurement's bytes, which every chunk would ship); and no archive folder:
        # chunks hand their archives back as bytes (at most MAX_ARCHIVE_CHUNK_CELLS each),
        # written here as they land, so a chunk cancelled or lost mid-way leaves no file
        # this coordinator does not know of
        self.chunk_job = replace(job, spec={}, archive_dir=None)
        self.control = control
        self.archive_dir = archive_dir
        self.reset = reset
        self.ledger = ledger
        self.done = ledger.load(job.job_id) if ledger is not None else {}  # earlier attempts'
        self.calls = 0  # map calls so far: a chunk's place in the job
        self.archived = 0  # job-wide index of the next cell kept in full
        self.runs: list[RunOutcome] = []  # their rows; the archives are already on disk

    def __call__(
        self,
        cases: Sequence[SimulationCase],
        *,
        solver: SolverOptions,
        output: OutputOptions,
        method: str | None,
        progress: Callable[[int, int], None] | None,
    ) -> list[CellOutcome]:
        keep = output.sample_hz > 0
        first_index = self.archived
        if keep:
            self.archived += len(cases)
        self.calls += 1
        chunks = []
        for lo, hi in chunk_bounds(len(cases), self.base.slots(), archive=keep):
            cells = CellsWork(tuple(cases[lo:hi]), solver, output, method,
                              first_index + lo if keep else None)  # fmt: skip
            chunks.append((self._key(lo, hi, _cells_content(cells)), lo, cells))
        return self._gather(chunks, len(cases), progress)

    def map(self, fn: Callable[[Any], Any], items: Iterable[Any]) -> list[Any]:
        """``[fn(item) for item in items]``, the items in chunks over the workers: the
        ``map_fn`` of a calibration (``fn`` and the items must pickle)."""
        batch = list(items)
        self.calls += 1
        of_fn = _digest(fn)  # once per call: a calibration's objective holds its target
        chunks = []
        slots = self.base.slots()
        for lo, hi in chunk_bounds(len(batch), slots, archive=False, per_slot=CALL_CHUNKS_PER_SLOT):
            calls = CallsWork(fn, tuple(batch[lo:hi]))
            chunks.append((self._key(lo, hi, (of_fn, _digest(calls.items))), lo, calls))
        return self._gather(chunks, len(batch), None)

    def _gather(
        self, chunks: Sequence[tuple[str, int, CellsWork | CallsWork]], total: int,
        progress: Callable[[int, int], None] | None,
    ) -> list[Any]:  # fmt: skip
        """Run one map call's chunks ``(ledger key, first item, work)`` on the workers and
        return their outcomes in order: the chunks an earlier attempt finished taken from
        the ledger, a lost chunk run again, every finished one saved to the ledger as it
        lands."""
        specs = [ChunkSpec(self.chunk_job, self.calls, lo, work) for _, lo, work in chunks]
        keys = {lo: key for key, lo, _ in chunks}
        finished: queue.Queue[tuple[ChunkSpec, Any]] = queue.Queue()
        live: dict[int, Any] = {}
        attempts: Counter[int] = Counter()
        got: dict[int, list[Any]] = {}
        for spec in specs:  # what an earlier attempt of the job finished
            saved = self.done.get(keys[spec.first])
            if saved is not None:
                got[spec.first], runs = saved
                self.runs.extend(runs)
                self.control.resumed += 1
        if got and progress:
            progress(sum(len(v) for v in got.values()), total)
        # asked before anything runs: a call taken whole from the ledger runs nothing, and a
        # cancelled or overdue job must not go through every call of an earlier attempt
        self._check_stop()

        def launch(spec: ChunkSpec) -> None:
            try:
                future = self.base.submit_chunk(spec)
            except BrokenProcessPool:  # broken before this job (another job's worker died)
                self.reset()
                future = self.base.submit_chunk(spec)
            live[spec.first] = future
            future.add_done_callback(lambda f, s=spec: finished.put((s, f)))

        try:
            for spec in specs:
                if spec.first not in got:
                    launch(spec)
            while len(got) < len(specs):
                self._check_stop()
                try:
                    spec, future = finished.get(timeout=WAIT_S)
                except queue.Empty:
                    continue
                if spec.first not in live or live[spec.first] is not future:
                    continue  # an attempt already replaced
                try:
                    outcome: ChunkOutcome = future.result()
                except Exception as exc:  # a lost worker, a broken pool, a cancelled future
                    self._check_stop()  # a job cancelled or stopping runs nothing again
                    attempts[spec.first] += 1
                    kind = spec.work.kind
                    if attempts[spec.first] >= MAX_CHUNK_ATTEMPTS:
                        raise ChunkFailed(
                            f"{kind} {spec.first}-{spec.first + len(spec.work) - 1} of a phase"
                            f" failed {MAX_CHUNK_ATTEMPTS} times; last: {type(exc).__name__}: {exc}"
                        ) from exc
                    if isinstance(exc, BrokenProcessPool):
                        self.reset()
                    self.control.retried += 1
                    log.warning("job %s: chunk at %s %d lost (%s); running it again",
                                self.job.job_id, kind, spec.first, type(exc).__name__)  # fmt: skip
                    launch(spec)
                    continue
                del live[spec.first]
                if outcome.cancelled:
                    raise JobCancelled()
                if outcome.error is not None:
                    raise ChunkFailed(outcome.error)
                stored = self._durably(partial(self._store, outcome.runs))
                if self.ledger is not None:
                    self._durably(partial(self.ledger.save, self.job.job_id, keys[spec.first],
                                          outcome.outcomes, stored))  # fmt: skip
                got[spec.first] = outcome.outcomes
                self.control.tasks[outcome.worker] += 1
                if outcome.attempt > 1:  # the scheduler ran it again: a worker was lost
                    self.control.retried += outcome.attempt - 1
                    log.warning("job %s: chunk at %s %d lost; the scheduler ran it again",
                                self.job.job_id, spec.work.kind, spec.first)  # fmt: skip
                if progress:
                    progress(sum(len(v) for v in got.values()), total)
        except BaseException:
            # the chunks still running are not needed any more: raise their flag (the
            # runner does it too on a cancel) and drop the ones not started
            with contextlib.suppress(Exception):
                self.base.cancel(self.job.job_id, _NotAFuture())
            raise
        finally:
            for future in live.values():
                with contextlib.suppress(Exception):
                    future.cancel()
        return [o for lo in sorted(got) for o in got[lo]]

    def _check_stop(self) -> None:
        if self.control.cancel.is_set():
            raise JobCancelled()
        deadline = self.job.deadline_s
        if deadline is not None and time.monotonic() - self.control.began > deadline:
            raise DeadlineExceeded(deadline)

    def _key(self, lo: int, hi: int, content: Sequence[Any]) -> str:
        return chunk_key(self.calls, lo, hi, content)

    def _store(self, runs: list[RunOutcome]) -> list[RunOutcome]:
        """Write a chunk's archives now; keep their rows for the job's commit."""
        stored = []
        for run in runs:
            row = placed_row(run, self.archive_dir, self.control.written)
            stored.append(RunOutcome(run.run_id, run.cell_index, row, None))
        self.runs.extend(stored)
        return stored

    def _durably(self, write: Callable[[], T]) -> T:
        """``write()``, again every STORAGE_RETRY_S while the storage refuses it (a full
        disk, a read-only folder: the runner's health check reports the cause and the job
        waits for it to recover, as a simulation's outcome is held; it does not fail).
        A cancel or the deadline still stops the job meanwhile."""
        said = False
        while True:
            try:
                return write()
            except Exception as exc:
                cause = storage_cause(exc)
                if cause is None:
                    raise
                if not said:
                    log.warning("job %s: %s; its chunks wait until it can be written",
                                self.job.job_id, cause)  # fmt: skip
                    said = True
            self._check_stop()
            time.sleep(STORAGE_RETRY_S)


def _cells_content(work: CellsWork) -> tuple[Any, ...]:
    # repr of simcore's frozen dataclasses: the key the ledger has always used for cells
    return (work.cases, work.solver, work.output, work.method, work.archive_first)


def _digest(obj: object) -> str:
    """What a call runs, for its ledger key: its pickle (a repr of numpy arrays rounds them,
    and a calibration's points differ in their last digits)."""
    return hashlib.sha256(pickle.dumps(obj, protocol=pickle.HIGHEST_PROTOCOL)).hexdigest()[:24]


class _NotAFuture:
    """What ``Executor.cancel`` is given to raise a job's flag without a future of its own."""

    def cancel(self) -> bool:
        return False
