"""Run many cases (a sweep's cells) on every core, keeping only what each cell needs.

``run_batch`` is the entry point sweeps use. Each cell returns a :class:`CellOutcome`
(summary, events, solver statistics) and no time series, so memory is bounded by the
number of cells, not by simulated time.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass

from .case import SimulationCase
from .options import OutputOptions, SolverOptions
from .result import Event, SimulationResult, SolverStats, Status, Summary

Progress = Callable[[int, int], None]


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


def _run_one(args: tuple[SimulationCase, SolverOptions, str | None]) -> CellOutcome:
    from .simulate import simulate

    case, solver, method = args
    return CellOutcome.of(simulate(case, solver=solver, output=OutputOptions(sample_hz=0.0), method=method))


def run_batch(
    cases: Sequence[SimulationCase],
    *,
    solver: SolverOptions | None = None,
    workers: int | None = None,
    method: str | None = None,
    progress: Progress | None = None,
) -> list[CellOutcome]:
    """Simulate every case, in parallel over ``workers`` processes (default: all cores).

    Returns the outcomes in the order of ``cases``. ``progress(done, total)`` is called as
    cells finish.
    """
    solver = solver or SolverOptions()
    total = len(cases)
    workers = workers or os.cpu_count() or 1
    args = [(c, solver, method) for c in cases]
    out: list[CellOutcome] = []
    if workers <= 1 or total <= 1:
        for i, a in enumerate(args):
            out.append(_run_one(a))
            if progress:
                progress(i + 1, total)
        return out
    with ProcessPoolExecutor(max_workers=min(workers, total)) as pool:
        for i, res in enumerate(pool.map(_run_one, args, chunksize=max(1, total // (8 * workers)))):
            out.append(res)
            if progress:
                progress(i + 1, total)
    return out
