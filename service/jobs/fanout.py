"""Jobs of many simulations spread over every worker: a coordinator here, chunks there.

An optimisation is a few phases of many independent runs (the grid, the robustness
restarts of its smooth cells, the bisection rounds of its WOB rows). simcore runs the
phases (``simcore.run_request(..., map_cells=)``); :class:`ChunkMap` is the ``map_cells``
it is given: each phase's cases are cut into chunks (:mod:`service.jobs.chunks`), every
chunk is a task of the base executor (a local pool process or a Dask worker), and the
outcomes are gathered in order. The coordinator is a thread of the API process: it only
waits and bookkeeps, the simulations run on the workers.

* progress: cells finished over cells planned, summed over the chunks (simcore's phases);
* cancellation: the job's channel flag, which every chunk of the job reads between
  cells; chunks not started yet are cancelled at the executor;
* a lost worker costs only its chunks: Dask re-runs them on another worker by itself; a
  broken local pool is replaced and the chunks it lost are submitted again, each at most
  ``MAX_CHUNK_ATTEMPTS`` times;
* archives (``sample_hz > 0``) are built on the workers and written here chunk by chunk,
  as chunks finish (at most ``MAX_ARCHIVE_CHUNK_CELLS`` archives in memory per chunk);
  the task's outcome carries their rows, not their bytes. A job that fails or is cancelled
  removes the archives it wrote;
* resume: every finished chunk is saved in the database (:mod:`service.jobs.ledger`) as it
  lands; a restarted API re-runs an interrupted job and takes the chunks the attempt that
  died had finished from there instead of running them again (their archives are kept by
  the start-up sweep, ``JobRunner.recover``); the chunks it had not finished run under the
  same run ids (same file names, ``ON CONFLICT DO NOTHING`` rows), so nothing is stored
  twice.
"""

from __future__ import annotations

import contextlib
import logging
import queue
import threading
import time
import traceback
from collections import Counter
from collections.abc import Callable, Sequence
from concurrent.futures import ThreadPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field, replace
from functools import partial
from pathlib import Path
from typing import Any, TypeVar

from simcore import OutputOptions, ParameterError, SimulationCase, SolverOptions, run_request
from simcore.solvers.batch import CellOutcome

from ..storage import storage_cause
from .chunks import ChunkOutcome, ChunkSpec, chunk_bounds
from .executors import Executor
from .ledger import ChunkLedger, chunk_key
from .limits import DeadlineExceeded
from .model import JobCancelled, JobKind, JobSpec, RunOutcome, TaskOutcome, run_id_for
from .phases import ARCHIVED, Phase, share
from .placing import placed_row
from .rows import clean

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
    progress: float = 0.0
    tasks: Counter[str] = field(default_factory=Counter)  # chunks finished, by worker
    retried: int = 0
    resumed: int = 0  # chunks an earlier attempt finished, taken from the ledger
    written: list[Path] = field(default_factory=list)
    began: float = field(default_factory=time.monotonic)

    def execution(self) -> dict[str, object]:
        return {"tasks": sum(self.tasks.values()), "retried": self.retried,
                "resumed": self.resumed, "workers": dict(sorted(self.tasks.items()))}  # fmt: skip


class ChunkMap:
    """A ``simcore.solvers.batch.CellMap`` over an executor's workers, for one job."""

    def __init__(
        self, base: Executor, job: JobSpec, control: Control, archive_dir: Path,
        reset: Callable[[], object], ledger: ChunkLedger | None = None,
    ) -> None:  # fmt: skip
        self.base = base
        self.job = job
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
        # chunks hand their archives back as bytes (at most MAX_ARCHIVE_CHUNK_CELLS each),
        # written here as they land: a chunk cancelled or lost mid-way must not leave files
        # this coordinator does not know of
        job = replace(self.job, archive_dir=None)
        specs = [
            ChunkSpec(job, lo, tuple(cases[lo:hi]), solver, output, method,
                      first_index + lo if keep else None)
            for lo, hi in chunk_bounds(len(cases), self.base.slots(), archive=keep)
        ]  # fmt: skip
        keys = {s.first: self._key(s) for s in specs}
        finished: queue.Queue[tuple[ChunkSpec, Any]] = queue.Queue()
        live: dict[int, Any] = {}
        attempts: Counter[int] = Counter()
        got: dict[int, list[CellOutcome]] = {}
        for spec in specs:  # what an earlier attempt of the job finished
            saved = self.done.get(keys[spec.first])
            if saved is not None:
                got[spec.first], runs = saved
                self.runs.extend(runs)
                self.control.resumed += 1
        if got and progress:
            progress(sum(len(v) for v in got.values()), len(cases))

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
                    attempts[spec.first] += 1
                    if attempts[spec.first] >= MAX_CHUNK_ATTEMPTS:
                        raise ChunkFailed(
                            f"cells {spec.first}-{spec.first + len(spec.cases) - 1} of a phase"
                            f" failed {MAX_CHUNK_ATTEMPTS} times; last: {type(exc).__name__}: {exc}"
                        ) from exc
                    if isinstance(exc, BrokenProcessPool):
                        self.reset()
                    self.control.retried += 1
                    log.warning("job %s: chunk at cell %d lost (%s); running it again",
                                self.job.job_id, spec.first, type(exc).__name__)  # fmt: skip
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
                if progress:
                    progress(sum(len(v) for v in got.values()), len(cases))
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

    def _key(self, spec: ChunkSpec) -> str:
        content = (spec.cases, spec.solver, spec.output, spec.method, spec.archive_first)
        return chunk_key(self.calls, spec.first, spec.first + len(spec.cases), content)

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
    body = clean(result.to_dict())
    body["run_ids"] = [r.run_id for r in runs]
    body["execution"] = cells.control.execution()
    return TaskOutcome(job.job_id, ok=True, result=body, runs=runs, cells=rows)


# what each fanned-out job kind runs in its coordinator
FANNED: dict[str, Callable[[JobSpec, ChunkMap], TaskOutcome]] = {
    JobKind.optimisation.value: run_fanned_optimisation,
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
        except OSError as exc:  # the reason without the server's paths (the error is public)
            reason = exc.strerror or type(exc).__name__
            outcome = TaskOutcome(job.job_id, ok=False, error=f"archive failed: {reason}")
        except Exception as exc:  # recorded, as a task records it
            tb = "".join(traceback.format_exception_only(type(exc), exc)).strip()
            outcome = TaskOutcome(job.job_id, ok=False, error=tb)
        for path in control.written:  # no row will point to them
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
            control.cancel.set()
        self._threads.shutdown(wait=False, cancel_futures=True)
        if self.owns_base:
            self.base.close()
