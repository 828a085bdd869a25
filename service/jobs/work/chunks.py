"""The worker side of a fanned-out job: a chunk of work in, its outcomes out.

A job's batches are cut into chunks; each chunk is one task on a worker (a local pool
process or a Dask worker). A chunk's work is of one of two kinds (:data:`KINDS`):

* ``cells``: simulation cells of a study's phase (an optimisation's grid, its robustness
  restarts, a bisection round), through simcore's ``map_cells``;
* ``calls``: items of a batch mapped through a picklable function (a calibration's
  ``map_fn``: a generation of differential evolution, a Jacobian, a local step, the
  bootstrap windows, the best fit's run).

:func:`run_chunk` is a top-level function of plain inputs (simcore's frozen dataclasses
pickle as they are) that never raises: an exception becomes ``ChunkOutcome.error``. It
opens no database and writes no file. A chunk that keeps runs in full (grid cells with
``output.sample_hz > 0``, a calibration's best fit: :func:`keep_run`) comes back with each
run's row and archive bytes, so the API stores archives chunk by chunk, as chunks finish,
and never holds a whole job's archives at once.

Chunks are sized so scheduling costs little against the work and a lost worker costs
little to redo: :func:`chunk_bounds` aims at ``CHUNKS_PER_SLOT`` chunks per worker slot,
bounded by ``MAX_CHUNK_CELLS`` (``MAX_ARCHIVE_CHUNK_CELLS`` when archiving, which bounds the
bytes of one chunk in any process).
"""

from __future__ import annotations

import contextvars
import math
import os
import socket
import traceback
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import Any, ClassVar

from simcore import OutputOptions, ParameterError, SimulationCase, SolverOptions, simulate
from simcore.solvers.batch import CellOutcome, run_batch

from .job import JobCancelled, JobSpec, RunOutcome
from .limits import StopWatch, memory_error_message
from .outcomes import outcome_of_run, stop_check

# enough chunks per slot that the slowest chunk does not leave the others idle for long
CHUNKS_PER_SLOT = 4
# a batch of calls (a calibration's generation, a Jacobian) is waited for whole, and its
# items cost about the same (runs of one window, ~10 ms on a lab rig): one chunk per slot,
# the fewest round trips. Measured (bench_calibrate_fanout, lab rig, 200 runs, load ~4 on 2
# cores) with 4, 2 and 1 chunks per slot: 113, 69, 43 tasks; 2 pool processes 5.0, 3.0,
# 2.7 s; 2 Dask workers 5.4, 4.1, 3.1 s (serial beside them 1.7-2.5 s)
CALL_CHUNKS_PER_SLOT = 1
# a kernel chunk of 256 cells of the paper's 300 s case runs ~3 s on one core: a worker lost
# mid-chunk costs at most that, and the per-task cost of Dask (~ms) is far below it
MAX_CHUNK_CELLS = 256
# archived cells carry their series: at most this many archives are in one task's result
MAX_ARCHIVE_CHUNK_CELLS = 8


@dataclass(frozen=True)
class CellsWork:
    """Simulation cells of a study's phase (simcore's ``map_cells``).

    ``archive_first`` is the job-wide cell index of the first case when its cells are kept
    in full (grid cells of a sweep with ``output.sample_hz > 0``), else None."""

    kind: ClassVar[str] = "cells"
    cases: tuple[SimulationCase, ...]
    solver: SolverOptions
    output: OutputOptions
    method: str | None
    archive_first: int | None = None

    def __len__(self) -> int:
        return len(self.cases)


@dataclass(frozen=True)
class CallsWork:
    """Items of a batch mapped through ``fn`` (a calibration's ``map_fn``: a generation of
    differential evolution, a Jacobian's points, a local step, the bootstrap windows)."""

    kind: ClassVar[str] = "calls"
    fn: Callable[[Any], Any]
    items: tuple[Any, ...]

    def __len__(self) -> int:
        return len(self.items)


@dataclass(frozen=True)
class ChunkSpec:
    """Items ``first ... first + len(work) - 1`` of the job's map call number ``call``."""

    job: JobSpec
    call: int
    first: int
    work: CellsWork | CallsWork

    @property
    def name(self) -> str:
        """The chunk's name within its job (the same for every attempt at it)."""
        return f"{self.call}:{self.first}"


@dataclass
class ChunkOutcome:
    """What one chunk returns (it never raises)."""

    first: int
    outcomes: list[Any] = field(default_factory=list)  # one per item, in order
    runs: list[RunOutcome] = field(default_factory=list)
    worker: str = ""
    attempt: int = 1  # 2 and more: a worker lost it before and its scheduler ran it again
    error: str | None = None
    cancelled: bool = False


def chunk_bounds(
    n: int, slots: int, *, archive: bool, per_slot: int = CHUNKS_PER_SLOT
) -> list[tuple[int, int]]:
    """``[(lo, hi), ...]`` covering ``range(n)`` in chunks sized for ``slots`` workers,
    ``per_slot`` chunks each."""
    cap = MAX_ARCHIVE_CHUNK_CELLS if archive else MAX_CHUNK_CELLS
    size = max(1, min(cap, math.ceil(n / (per_slot * max(1, slots)))))
    return [(lo, min(lo + size, n)) for lo in range(0, n, size)]


def worker_name() -> str:
    """The Dask worker's name when on one (``--name``), else host and process id."""
    try:
        from distributed import get_worker

        return str(get_worker().name)
    except (ImportError, ValueError):
        return f"{socket.gethostname()}:{os.getpid()}"


def run_chunk(chunk: ChunkSpec, channel: Any = None) -> ChunkOutcome:
    """Run a chunk's items; a cancelled job (its channel's flag) stops between items."""
    out = ChunkOutcome(chunk.first, worker=worker_name())
    attempt = getattr(channel, "attempt", None)
    if attempt is not None:
        out.attempt = attempt(chunk.name)
    try:
        _raise_if_cancelled(channel)
        out.outcomes, out.runs = KINDS[chunk.work.kind](chunk.work, chunk.job, channel)
    except JobCancelled:
        out.cancelled, out.outcomes, out.runs = True, [], []
    except ParameterError as exc:
        out.error = f"bad parameter: {exc}"
    except MemoryError:
        out.error = memory_error_message()
    except Exception as exc:  # recorded, not raised: the coordinator decides
        out.error = "".join(traceback.format_exception_only(type(exc), exc)).strip()
    finished = getattr(channel, "finished", None)
    if finished is not None:
        finished(chunk.name)
    return out


def _cells(work: CellsWork, job: JobSpec, channel: Any) -> tuple[list[Any], list[RunOutcome]]:
    if work.archive_first is not None:
        return _archived(work, work.archive_first, job, channel)
    outcomes = run_batch(
        work.cases,
        solver=work.solver,
        output=work.output,
        workers=1,
        method=work.method,
        progress=lambda done, total: _raise_if_cancelled(channel),
    )
    return list(outcomes), []


@dataclass
class _Kept:
    runs: list[RunOutcome]
    should_stop: Callable[[], bool]


# the chunk of calls running in this thread: where a call's runs kept in full go
_KEPT: contextvars.ContextVar[_Kept | None] = contextvars.ContextVar("stickslip_kept", default=None)


def _calls(work: CallsWork, job: JobSpec, channel: Any) -> tuple[list[Any], list[RunOutcome]]:
    # a call is a simulation or more (~10 ms on a lab rig): the flag (a scheduler round
    # trip on Dask) is asked at most every STOP_POLL_S, besides once at the chunk's start
    kept = _Kept([], stop_check(channel))
    token = _KEPT.set(kept)
    try:
        values = []
        for item in work.items:
            if kept.should_stop():
                raise JobCancelled()
            values.append(work.fn(item))
    finally:
        _KEPT.reset(token)
    return values, kept.runs


def keep_run(run: RunOutcome) -> RunOutcome:
    """A run a call keeps in full (the best fit's, with its archive): it travels as its
    chunk's runs, so the coordinator writes its archive as it writes cells' and its ledger
    holds the row, not the bytes; the call's value holds it without its bytes. Called
    outside a chunk (one process), it is returned as it is."""
    kept = _KEPT.get()
    if kept is None:
        return run
    kept.runs.append(run)
    return replace(run, archive=None)


def chunk_should_stop() -> Callable[[], bool] | None:
    """The running chunk's stop check (its job's cancel flag), for a call that can stop
    inside (an archive's encoding); None outside a chunk."""
    kept = _KEPT.get()
    return None if kept is None else kept.should_stop


# how each kind of work runs on its worker, ``(work, job, channel) -> (outcomes, runs)``
KINDS: dict[str, Callable[..., tuple[list[Any], list[RunOutcome]]]] = {
    CellsWork.kind: _cells,
    CallsWork.kind: _calls,
}


def _archived(
    chunk: CellsWork, first_index: int, job: JobSpec, channel: Any
) -> tuple[list[Any], list[RunOutcome]]:
    outcomes: list[Any] = []
    runs: list[RunOutcome] = []
    # the job's deadline is kept by its coordinator, which raises this same flag
    with StopWatch(channel, None) as watch:
        for i, case in enumerate(chunk.cases):
            result = simulate(
                case, solver=chunk.solver, output=chunk.output, method=chunk.method,
                stop=watch.flag,
            )  # fmt: skip
            watch.check()
            outcomes.append(CellOutcome.of(result))
            runs.append(
                outcome_of_run(
                    result,
                    job=job,
                    cell_index=first_index + i,
                    sample_hz=chunk.output.sample_hz,
                    should_stop=watch.should_stop,
                )
            )
    return outcomes, runs


def _raise_if_cancelled(channel: Any) -> None:
    if channel is not None and channel.cancelled():
        raise JobCancelled()
