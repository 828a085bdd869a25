"""Jobs of many simulations spread over every worker: a coordinator here, chunks there.

An optimisation is a few phases of many independent runs (the grid, the robustness
restarts of its smooth cells, the bisection rounds of its WOB rows). simcore runs the
phases (``simcore.run_request(..., map_cells=)``); :class:`ChunkMap` is the ``map_cells``
it is given. A calibration is batches of simulations too (each generation of differential
evolution, each Jacobian, each local step, the bootstrap windows, the best fit's run):
simcore's ``calibrate(..., map_fn=)`` is given :meth:`ChunkMap.map`. Either way each
batch is cut into chunks (:mod:`service.jobs.chunks`), every chunk is a task of the base
executor (a local pool process or a Dask worker), and the outcomes are gathered in order by
one loop (:meth:`ChunkMap._gather`). The coordinator is a thread of the API process: it
only waits and bookkeeps (a calibration's also reads the measurement and fits its linear
stage), the simulations run on the workers. ``result.execution`` says where the chunks ran
and what the coordinator's thread spent (``coordinator_cpu_s``).

* progress: cells finished over cells planned, summed over the chunks (simcore's phases);
  a calibration's own (generations and local steps);
* cancellation: the job's channel flag, which every chunk of the job reads between
  items; chunks not started yet are cancelled at the executor;
* a lost worker costs only its chunks: Dask re-runs them on another worker by itself (the
  chunk counts its attempts, ``execution.retried``); a broken local pool is replaced and the
  chunks it lost are submitted again, each at most ``MAX_CHUNK_ATTEMPTS`` times;
* archives (``sample_hz > 0``) are built on the workers and written here chunk by chunk,
  as chunks finish (at most ``MAX_ARCHIVE_CHUNK_CELLS`` archives in memory per chunk);
  the task's outcome carries their rows, not their bytes. A job that fails or is cancelled
  removes the archives it wrote (the runner those an earlier attempt kept); an API that
  stops keeps them: they are in the ledger, and the job resumes from it at the next start;
* resume: every finished chunk is saved in the database (:mod:`service.jobs.ledger`) as it
  lands; a restarted API re-runs an interrupted job and takes the chunks the attempt that
  died had finished from there instead of running them again (their archives are kept by
  the start-up sweep, ``JobRunner.recover``); the chunks it had not finished run under the
  same run ids (same file names, ``ON CONFLICT DO NOTHING`` rows), so nothing is stored
  twice.
"""

from __future__ import annotations

import contextlib
import hashlib
import logging
import pickle
import queue
import threading
import time
import traceback
from collections import Counter
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import ThreadPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field, replace
from functools import partial
from pathlib import Path
from typing import Any, TypeVar

from simcore import OutputOptions, ParameterError, SimulationCase, SolverOptions, run_request
from simcore.results.plain import json_safe
from simcore.solvers.batch import CellOutcome

from ..storage import storage_cause
from .calibration_task import run_fanned_calibration
from .chunks import (
    CALL_CHUNKS_PER_SLOT,
    CallsWork,
    CellsWork,
    ChunkOutcome,
    ChunkSpec,
    chunk_bounds,
)
from .executors import Executor
from .ledger import ChunkLedger, chunk_key
from .limits import DeadlineExceeded
from .model import JobCancelled, JobKind, JobSpec, RunOutcome, TaskOutcome, run_id_for
from .phases import ARCHIVED, Phase, share
from .placing import archive_error, placed_row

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


def run_fanned_optimisation(job: JobSpec, cells: ChunkMap) -> TaskOutcome:
    """simcore's optimisation with every phase's cells on the workers."""
    from ..schemas.optimisations import OptimisationRequest
    from .optimisation_task import build_request, cell_row

    req = OptimisationRequest.model_validate(job.spec)
    request = build_request(req)

    def progress(done: int, total: int) -> None:
        # each cell is simulated and archived on its worker, and its file written as its
        # chunk comes back: all of it is the one phase up to ARCHIVED; the runner's commit
        # is the rest (Phase.storing)
        cells.control.progress = share(done / max(total, 1), 0.0, ARCHIVED)

    result = run_request(
        request,
        output=OutputOptions(sample_hz=req.sample_hz),
        method=req.method,
        progress=progress,
        map_cells=cells,
    )
    runs = sorted(cells.runs, key=lambda r: r.cell_index)
    archived = {r.cell_index for r in runs}
    rows = [
        cell_row(job, i, c, run_id_for(job.job_id, i) if i in archived else None, request)
        for i, c in enumerate(result.cells)
    ]
    body = json_safe(result.to_dict())
    body["run_ids"] = [r.run_id for r in runs]
    body["execution"] = cells.control.execution()
    return TaskOutcome(job.job_id, ok=True, result=body, runs=runs, cells=rows)


# what each fanned-out job kind runs in its coordinator
FANNED: dict[str, Callable[[JobSpec, ChunkMap], TaskOutcome]] = {
    JobKind.optimisation.value: run_fanned_optimisation,
    JobKind.calibration.value: run_fanned_calibration,
}


class FanOut:
    """The runner's executor: fanned-out kinds get a coordinator thread here whose cells
    run on ``base``; every other job, and everything else, is ``base``'s."""

    def __init__(
        self, base: Executor, archive_dir: Path, *, owns_base: bool = True, coordinators: int = 32,
        ledger: ChunkLedger | None = None,
    ) -> None:  # fmt: skip
        self.base = base
        self.ledger = ledger
        self.archive_dir = archive_dir
        self.owns_base = owns_base  # a pool shared by tests outlives this executor
        self._jobs: dict[str, Control] = {}
        self._reset_lock = threading.Lock()
        self._threads = ThreadPoolExecutor(coordinators, thread_name_prefix="stickslip-fanout")

    def coordinates(self, kind: str) -> bool:
        """Whether a job of ``kind`` runs as a coordinator here (its cells on ``base``)."""
        return kind in FANNED

    def submit(self, job: JobSpec) -> Any:
        run = FANNED.get(job.kind)
        if run is None:
            return self.base.submit(job)
        control = self._jobs[job.job_id] = Control()
        return self._threads.submit(self._coordinate, run, job, control)

    def _coordinate(
        self, run: Callable[[JobSpec, ChunkMap], TaskOutcome], job: JobSpec, control: Control
    ) -> TaskOutcome:
        control.cpu0_s = time.thread_time()
        cells = ChunkMap(self.base, job, control, self.archive_dir, self.reset, self.ledger)
        try:
            return run(job, cells)
        except JobCancelled:
            outcome = TaskOutcome(job.job_id, ok=False, cancelled=True, error="cancelled")
        except DeadlineExceeded as exc:
            outcome = TaskOutcome(job.job_id, ok=False, error=str(exc))
        except ParameterError as exc:
            outcome = TaskOutcome(job.job_id, ok=False, error=f"bad parameter: {exc}")
        except ChunkFailed as exc:
            outcome = TaskOutcome(job.job_id, ok=False, error=str(exc))
        except OSError as exc:
            outcome = TaskOutcome(job.job_id, ok=False, error=archive_error(exc))
        except Exception as exc:  # recorded, as a task records it
            tb = "".join(traceback.format_exception_only(type(exc), exc)).strip()
            outcome = TaskOutcome(job.job_id, ok=False, error=tb)
        # no row will point to them (the runner removes the ones an earlier attempt kept);
        # unless the API is stopping: they are in the ledger, and the job resumes from it
        if not control.closing:
            for path in control.written:
                with contextlib.suppress(FileNotFoundError):
                    path.unlink()
        return outcome

    def progress(self, job_id: str) -> float | None:
        control = self._jobs.get(job_id)
        return control.progress if control is not None else self.base.progress(job_id)

    def phase(self, job_id: str) -> Phase | None:
        return Phase.simulating if job_id in self._jobs else self.base.phase(job_id)

    def __getattr__(self, name: str) -> Any:
        if name == "base":  # not set yet (unpickling, a failed __init__): no recursion
            raise AttributeError(name)
        return getattr(self.base, name)  # the pool's own, for tests and tools that look

    def submit_chunk(self, chunk: ChunkSpec) -> Any:
        return self.base.submit_chunk(chunk)

    def slots(self) -> int:
        return self.base.slots()

    def started(self, job_id: str) -> bool:
        return job_id in self._jobs or self.base.started(job_id)

    def kill(self, job_id: str, reason: str) -> bool:
        """A coordinator is a thread here, not a worker to kill: it keeps the deadline
        itself and stops its chunks (their flag) when it passes."""
        return False if job_id in self._jobs else self.base.kill(job_id, reason)

    def cancel(self, job_id: str, future: Any) -> None:
        control = self._jobs.get(job_id)
        if control is not None:
            control.cancel.set()
        self.base.cancel(job_id, future)  # the flag every chunk of the job reads

    def forget(self, job_id: str) -> None:
        self._jobs.pop(job_id, None)
        self.base.forget(job_id)

    def reset(self) -> Any:
        with self._reset_lock:  # the runner's thread and coordinators may both ask
            return self.base.reset()

    def close(self) -> None:
        for control in list(self._jobs.values()):
            control.closing = True
            control.cancel.set()
        self._threads.shutdown(wait=False, cancel_futures=True)
        if self.owns_base:
            self.base.close()
