"""Run many cases (a sweep's cells) on every core, keeping only what each cell needs.

``run_batch`` is the entry point sweeps use. Each cell returns a :class:`CellOutcome`
(summary, events, solver statistics) and no time series, so memory is bounded by the
number of cells, not by simulated time.

With the compiled kernel (the default) the cells are cut into chunks and each chunk is
one compiled call (:func:`simcore.solvers.kernel.hybrid.run_cells`) that loops over its cells
without returning to Python; the kernel releases the GIL, so a thread per core runs the
chunks in parallel without process start-up or pickling. The summaries are built in the
main thread by :func:`simcore.results.assemble.summarize` as chunks finish (the shared metrics
code). The reference path (``method="reference"``, the Karnopp band or the energy
audit) runs one cell per task in a process pool.
"""

from __future__ import annotations

import math
import os
import time
from collections.abc import Callable, Sequence
from concurrent.futures import Future, ProcessPoolExecutor, ThreadPoolExecutor, as_completed
from dataclasses import dataclass, replace
from typing import Any, Protocol, TypeVar

import numpy as np

from ..physics.chain import ChainModel, initial_vector
from ..results.assemble import events_of, solver_stats, summarize
from ..results.result import Event, SimulationResult, SolverStats, Status, Summary
from ..spec.case import SimulationCase
from ..spec.options import OutputOptions, SolverOptions
from .dispatch import resolve_method, simulate

Progress = Callable[[int, int], None]

T = TypeVar("T")

MAX_CHUNK_CELLS = 64  # progress is reported at least this often


@dataclass(frozen=True)
class CellOutcome:
    """What a sweep keeps of one run."""

    case: SimulationCase
    status: Status
    message: str
    summary: Summary
    events: tuple[Event, ...]
    solver: SolverStats

    @classmethod
    def of(cls, r: SimulationResult) -> CellOutcome:
        return cls(r.case, r.status, r.message, r.summary, r.events, r.solver)


class CellMap(Protocol):
    """Runs cases and returns one :class:`CellOutcome` per case, in the order given.

    The studies (sweep, robustness, boundary, optimise) take one as ``map_cells`` to run
    their cells somewhere else than this process's pool (the service spreads them over a
    cluster). ``output`` is the study's: with ``output.sample_hz > 0`` (a sweep's grid
    cells) the map is also asked to keep each cell's full result, where it likes (the
    service archives it on the worker); the study then keeps none in memory.
    ``progress(done, total)`` is called as cells finish."""

    def __call__(
        self,
        cases: Sequence[SimulationCase],
        *,
        solver: SolverOptions,
        output: OutputOptions,
        method: str | None,
        progress: Progress | None,
    ) -> list[CellOutcome]: ...


def local_cells(workers: int | None = None) -> CellMap:
    """The default :class:`CellMap`: :func:`run_batch` over ``workers`` of this machine."""

    def run(
        cases: Sequence[SimulationCase],
        *,
        solver: SolverOptions,
        output: OutputOptions,
        method: str | None,
        progress: Progress | None,
    ) -> list[CellOutcome]:
        return run_batch(
            cases, solver=solver, output=output, workers=workers, method=method, progress=progress
        )

    return run


def _run_one(args: tuple[SimulationCase, SolverOptions, OutputOptions, str | None]) -> CellOutcome:
    case, solver, output, method = args
    return CellOutcome.of(simulate(case, solver=solver, output=output, method=method))


def no_series(output: OutputOptions | None) -> OutputOptions:
    """A batch keeps no time series; the settled window is the caller's."""
    return replace(output or OutputOptions(), sample_hz=0.0)


def run_batch(
    cases: Sequence[SimulationCase],
    *,
    solver: SolverOptions | None = None,
    output: OutputOptions | None = None,
    workers: int | None = None,
    method: str | None = None,
    progress: Progress | None = None,
) -> list[CellOutcome]:
    """Simulate every case, in parallel over ``workers`` (default: all cores).

    ``output`` gives the settled window (its ``sample_hz`` is ignored: no series are kept).
    Returns the outcomes in the order of ``cases``. ``progress(done, total)`` is called as
    cells (with the kernel: chunks of cells) finish. With the kernel, a cell's
    ``solver.cpu_time_s``/``wall_time_s`` are its chunk's times shared out in proportion
    to the cells' right-hand-side evaluations.

    Raises:
        ParameterError: an unknown method.
    """
    solver = solver or SolverOptions()
    output = no_series(output)
    workers = workers or os.cpu_count() or 1
    if not cases:
        return []
    cases = list(cases)
    # each cell under its formation's law (as simulate runs it), then its integrator
    solvers = [solver.for_formation(c.formation) for c in cases]
    keys = [(resolve_method(method, s, c), s) for s, c in zip(solvers, cases, strict=True)]
    if len(set(keys)) == 1:
        return _run_group(*keys[0], cases, output, workers, progress)
    # a mixed batch (auto choice or law per cell): one group per integrator and law,
    # outcomes back in order
    out: list[CellOutcome | None] = [None] * len(cases)
    done = 0
    for key in sorted(set(keys), key=lambda k: (k[0], str(k[1].friction))):
        index = [i for i, k in enumerate(keys) if k == key]
        base = done

        def step(k: int, _total: int, base: int = base) -> None:
            if progress:
                progress(base + k, len(cases))

        for i, o in zip(
            index,
            _run_group(*key, [cases[i] for i in index], output, workers, step),
            strict=True,
        ):
            out[i] = o
        done += len(index)
    return [o for o in out if o is not None]


def _run_group(
    name: str,
    solver: SolverOptions,
    cases: list[SimulationCase],
    output: OutputOptions,
    workers: int,
    progress: Progress | None,
) -> list[CellOutcome]:
    if name == "kernel":
        return _run_kernel(cases, solver, output, workers, progress)
    args = [(c, solver, output, name) for c in cases]
    if name == "implicit":
        return _in_threads(_run_one, args, workers, progress)
    return _in_processes(_run_one, args, workers, progress)


def _in_threads(
    fn: Callable[[Any], T], args: list[Any], workers: int, progress: Progress | None
) -> list[T]:
    """``[fn(a) for a in args]`` on a thread per core: the implicit path releases the GIL."""
    if workers <= 1 or len(args) <= 1:
        return _in_processes(fn, args, 1, progress)
    out: list[T] = []
    with ThreadPoolExecutor(max_workers=min(workers, len(args))) as pool:
        for res in pool.map(fn, args):
            out.append(res)
            if progress:
                progress(len(out), len(args))
    return out


def _in_processes(
    fn: Callable[[Any], T], args: list[Any], workers: int, progress: Progress | None
) -> list[T]:
    """``[fn(a) for a in args]`` over a process pool of ``workers``, in order, with progress."""
    total = len(args)
    out: list[T] = []
    if workers <= 1 or total <= 1:
        for a in args:
            out.append(fn(a))
            if progress:
                progress(len(out), total)
        return out
    chunksize = max(1, total // (8 * workers))
    with ProcessPoolExecutor(max_workers=min(workers, total)) as pool:
        for res in pool.map(fn, args, chunksize=chunksize):
            out.append(res)
            if progress:
                progress(len(out), total)
    return out


def _simulate_full(
    args: tuple[SimulationCase, SolverOptions, OutputOptions, str | None],
) -> SimulationResult:
    case, solver, output, method = args
    return simulate(case, solver=solver, output=output, method=method)


def run_full(
    cases: Sequence[SimulationCase],
    *,
    output: OutputOptions,
    solver: SolverOptions | None = None,
    workers: int | None = None,
    method: str | None = None,
    progress: Progress | None = None,
) -> list[SimulationResult]:
    """Like :func:`run_batch` but keeping every run's full result, as ``output`` says.

    One run per task in a process pool (memory: what the runs keep).

    Raises:
        ParameterError: a sample budget a run cannot keep, or an unknown method.
    """
    solver = solver or SolverOptions()
    for c in cases:
        output.check_budget(c.duration_s, c.string.n_elements)
    args = [(c, solver, output, method) for c in cases]
    return _in_processes(_simulate_full, args, workers or os.cpu_count() or 1, progress)


@dataclass(frozen=True)
class _Chunk:
    first: int
    outputs: tuple[np.ndarray, ...]
    wall_s: float
    cpu_s: float


def _run_kernel(
    cases: list[SimulationCase],
    solver: SolverOptions,
    output: OutputOptions,
    workers: int,
    progress: Progress | None,
) -> list[CellOutcome]:
    # the kernel (and numba with it) is imported only when a batch runs on it
    from .kernel.hybrid import run_cells
    from .kernel.solve import cached_split_times, counting_sticks, pack_model

    total = len(cases)
    models = [ChainModel.from_case(c, solver.law_for(c.formation)) for c in cases]  # LuGre: z
    fps = [counting_sticks(pack_model(m), output) for m in models]  # no series: count
    y0s = [initial_vector(c, m) for c, m in zip(cases, models, strict=True)]
    t_end = np.array([float(c.duration_s) for c in cases])
    splits = [cached_split_times(float(t), float(output.settled_fraction)) for t in t_end]

    size = max(1, min(MAX_CHUNK_CELLS, math.ceil(total / (4 * workers))))
    bounds = [(i, min(i + size, total)) for i in range(0, total, size)]

    def compute(lo: int, hi: int) -> _Chunk:
        fp_off = np.cumsum([0] + [f.size for f in fps[lo:hi]]).astype(np.int64)
        y_off = np.cumsum([0] + [y.size for y in y0s[lo:hi]]).astype(np.int64)
        split_off = np.cumsum([0] + [sp.size for sp in splits[lo:hi]]).astype(np.int64)
        wall0, cpu0 = time.perf_counter(), time.thread_time()
        res = run_cells(
            np.concatenate(fps[lo:hi]),
            fp_off,
            np.concatenate(y0s[lo:hi]),
            y_off,
            t_end[lo:hi],
            np.concatenate(splits[lo:hi]),
            split_off,
            float(solver.rtol),
            float(solver.atol),
            float(solver.max_step_s),
            int(solver.max_steps),
        )
        wall, cpu = time.perf_counter() - wall0, time.thread_time() - cpu0
        return _Chunk(lo, (*res, y_off), wall, cpu)

    out: list[CellOutcome | None] = [None] * total
    done = 0

    def collect(chunk: _Chunk) -> None:
        nonlocal done
        ev_t, ev_k, ev_off, rows, row_off, final_y, stats, floats, y_off = chunk.outputs
        outcomes = _outcomes(
            cases[chunk.first : chunk.first + len(stats)],
            models[chunk.first : chunk.first + len(stats)],
            chunk,
            solver,
            output,
        )
        out[chunk.first : chunk.first + len(outcomes)] = outcomes
        done += len(outcomes)
        if progress:
            progress(done, total)

    if workers <= 1 or len(bounds) == 1:
        for lo, hi in bounds:
            collect(compute(lo, hi))
    else:
        with ThreadPoolExecutor(max_workers=min(workers, len(bounds))) as pool:
            futures: list[Future[_Chunk]] = [pool.submit(compute, lo, hi) for lo, hi in bounds]
            for fut in as_completed(futures):
                collect(fut.result())
    return [o for o in out if o is not None]


def _outcomes(
    cases: Sequence[SimulationCase],
    models: Sequence[ChainModel],
    chunk: _Chunk,
    solver: SolverOptions,
    output: OutputOptions,
) -> list[CellOutcome]:
    from .kernel.hybrid import S_NFEV
    from .kernel.solve import raw_run

    ev_t, ev_k, ev_off, rows, row_off, final_y, stats, floats, y_off = chunk.outputs
    nfev_total = max(1, int(np.sum(stats[:, S_NFEV])))
    result = []
    for c, (case, m) in enumerate(zip(cases, models, strict=True)):
        e0, e1, r0, r1 = ev_off[c], ev_off[c + 1], row_off[c], row_off[c + 1]
        raw = raw_run(
            ev_t[e0:e1].copy(),
            ev_k[e0:e1].copy(),
            rows[r0:r1],
            final_y[y_off[c] : y_off[c + 1]].copy(),
            stats[c],
            floats[c],
            int(solver.max_steps),
            None,
            int(y_off[c + 1] - y_off[c]),
        )
        share = int(stats[c, S_NFEV]) / nfev_total
        result.append(
            CellOutcome(
                case=case,
                status=raw.status,
                message=raw.message,
                summary=summarize(raw, case, m, output),
                events=events_of(raw),
                solver=solver_stats(raw, "kernel", chunk.wall_s * share, chunk.cpu_s * share),
            )
        )
    return result
