"""Drilling-parameter optimisation per formation: a template and a grid in, one result out.

``optimise(template, grid, ...)`` runs the grid sweep (:mod:`simcore.studies.sweep`),
checks each smooth cell for robustness (:mod:`simcore.studies.robustness`), bisects the
stick-slip boundary of every WOB row (:mod:`simcore.studies.boundary`; with the robust
criterion when only robust points may be recommended, else from rest) and applies the
selection strategy (:mod:`simcore.studies.selection`). Every run of every phase uses the
same :class:`~simcore.spec.options.SolverOptions` and settled window. The paper's three
case-study grids are :func:`simcore.spec.presets.case_study` (docs/model.md section 7).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace

from ..errors import ParameterError, check_nonnegative, check_positive, check_range
from ..results.plain import freeze, json_safe
from ..results.result import SimulationResult
from ..solvers.batch import CellMap, local_cells, no_series
from ..spec import presets
from ..spec.case import SimulationCase
from ..spec.drive import CONTROL_KEYS
from ..spec.grid import Grid
from ..spec.options import OutputOptions, SolverOptions
from ..version import model_version
from .boundary import Boundary, Criterion, locate_boundary
from .robustness import DEFAULT_KICK_FACTOR, Robustness, assess, check_sweep
from .selection import (
    STRATEGIES,
    Limits,
    Recommendation,
    Selection,
    SelectionContext,
    default_safety_margin,
    median_step,
    select,
)
from .sweep import OnGrid, SweepCell, SweepResult, sweep

Progress = Callable[[int, int], None]
BISECTION_STEPS = 5  # default tolerance: the median grid step / 2**5


@dataclass(frozen=True)
class OptimisationRequest(OnGrid):
    """What to optimise (a template case on a grid) and by which rule.

    Attributes:
        template: string, formation, drive (kind and gains), duration and initial state of
            every cell; the grid sets the drive's control value and the WOB.
        grid: control values (N m or rad/s, by the template's drive) x WOBs [N].
        strategy: a name in :data:`simcore.studies.selection.STRATEGIES`.
        target_rop_m_per_h: ROP target of ``min_change`` (default: the current point's
            time-mean ROP) and optional floor of ``max_rop``.
        current: ``(control value, wob_n)`` of the current operating point (default: the
            lowest control value at the highest WOB, as in the paper). Off-grid points are
            simulated too.
        limits: maximum surface torque, WOB range, maximum bit speed.
        boundary_tolerance: bisection tolerance in control units (default: median grid
            step / 32).
        safety_margin: margin above the boundary every strategy keeps, control units
            (default: :func:`simcore.studies.selection.default_safety_margin`).
        robust_only: recommend only points robust to a stall and kicks (default True).
        kick_factor: bit speed of the kick check, in multiples of the steady speed.
    """

    template: SimulationCase
    grid: Grid
    strategy: str = "min_change"
    target_rop_m_per_h: float | None = None
    current: tuple[float, float] | None = None
    limits: Limits = field(default_factory=Limits)
    boundary_tolerance: float | None = None
    safety_margin: float | None = None
    robust_only: bool = True
    kick_factor: float = DEFAULT_KICK_FACTOR

    def __post_init__(self) -> None:
        if not isinstance(self.template, SimulationCase):
            raise ParameterError("template", type(self.template).__name__, "a SimulationCase")
        if not isinstance(self.grid, Grid):
            raise ParameterError("grid", type(self.grid).__name__, "a Grid")
        self.grid.check_for(self.template.drive)
        if self.strategy not in STRATEGIES:
            raise ParameterError("strategy", self.strategy, f"one of {sorted(STRATEGIES)}")
        if self.target_rop_m_per_h is not None:
            check_nonnegative("target_rop_m_per_h", self.target_rop_m_per_h, "m/h")
        unit = self.template.drive.control_unit
        if self.boundary_tolerance is not None:
            check_positive("boundary_tolerance", self.boundary_tolerance, unit)
        if self.safety_margin is not None:
            check_nonnegative("safety_margin", self.safety_margin, unit)
        if self.current is not None:
            if len(self.current) != 2:
                raise ParameterError(
                    "current", self.current, f"a pair ({self.template.drive.control_field}, wob_n)"
                )
            Grid((self.current[0],), (self.current[1],)).check_for(self.template.drive)
            object.__setattr__(self, "current", (float(self.current[0]), float(self.current[1])))
        if not isinstance(self.robust_only, bool):
            raise ParameterError("robust_only", self.robust_only, "a boolean")
        check_range("kick_factor", self.kick_factor, 1.0, 100.0, lo_open=True)

    @property
    def grid_step(self) -> float:
        return median_step(self.values)

    @property
    def current_point(self) -> tuple[float, float]:
        return self.current if self.current is not None else (min(self.values), max(self.wobs_n))

    @property
    def tolerance(self) -> float:
        return (
            self.boundary_tolerance
            if self.boundary_tolerance is not None
            else self.grid_step / 2**BISECTION_STEPS
        )

    @property
    def margin(self) -> float:
        return (
            self.safety_margin
            if self.safety_margin is not None
            else default_safety_margin(self.values, self.strategy)
        )

    def settings(self) -> dict[str, object]:
        key = CONTROL_KEYS[self.control]
        return {
            "control": self.control,
            **self.grid.to_dict("torques_nm" if self.control == "torque" else "speeds_rad_s"),
            "duration_s": self.template.duration_s,
            "strategy": self.strategy,
            "target_rop_m_per_h": self.target_rop_m_per_h,
            "current": {key: self.current_point[0], "wob_n": self.current_point[1]},
            "limits": self.limits.to_dict(),
            "boundary_tolerance": self.tolerance,
            "safety_margin": self.margin,
            "robust_only": self.robust_only,
            "kick_factor": self.kick_factor,
        }


@dataclass(frozen=True)
class OptimisationResult:
    """Immutable outcome of :func:`optimise`; :meth:`to_dict` is the CLI's JSON shape."""

    request: OptimisationRequest
    sweep: SweepResult
    robustness: tuple[Robustness, ...]
    current: SweepCell
    boundary: Boundary
    selection: Selection
    provenance: Mapping[str, object]  # deeply read-only (simcore.results.plain.freeze)
    cell_results: tuple[SimulationResult, ...] = ()

    @property
    def cells(self) -> tuple[SweepCell, ...]:
        return self.sweep.cells

    @property
    def recommendation(self) -> Recommendation | None:
        return self.selection.recommendation

    @property
    def reason(self) -> str:
        return self.selection.reason

    def reselect(
        self,
        strategy: str,
        *,
        target_rop_m_per_h: float | None = None,
        safety_margin: float | None = None,
    ) -> Selection:
        """Another strategy's choice on the same sweep, robustness and boundary (no run).

        ``safety_margin`` defaults to ``strategy``'s own default
        (:func:`simcore.studies.selection.default_safety_margin`). The boundary is the one this
        result bisected: robust when the request was ``robust_only``.
        """
        rq = replace(
            self.request,
            strategy=strategy,
            target_rop_m_per_h=target_rop_m_per_h,
            safety_margin=safety_margin,
        )
        ctx = SelectionContext(
            sweep=self.sweep,
            current=self.current,
            target_rop_m_per_h=rq.target_rop_m_per_h,
            limits=rq.limits,
            safety_margin=rq.margin,
            boundary=self.boundary,
            robust_only=rq.robust_only,
        )
        return select(strategy, ctx)

    def to_dict(self) -> dict[str, object]:
        rec = self.recommendation
        return {
            "formation": self.request.template.formation.name,
            "control": self.request.control,
            "cells": [c.to_dict() for c in self.cells],
            "boundary": self.boundary.to_list(),
            "current": self.current.to_dict(),
            "recommendation": rec.to_dict() if rec else None,
            "recommendation_reason": self.reason,
            "provenance": json_safe(self.provenance),
        }


class _Phases:
    """One ``progress(done, total)`` over several phases whose sizes become known late."""

    def __init__(self, progress: Progress | None, estimate: int) -> None:
        self.progress, self.base, self.total = progress, 0, estimate

    def phase(self, planned: int) -> Progress:
        start = self.base
        self.base += planned

        def report(done: int, total: int) -> None:
            self.total = max(self.total, start + total, self.base)
            if self.progress:
                self.progress(start + done, self.total)

        return report

    def finish(self) -> None:
        if self.progress:
            self.progress(self.base, self.base)


def optimise(
    template: SimulationCase,
    grid: Grid,
    *,
    strategy: str = "min_change",
    target_rop_m_per_h: float | None = None,
    current: tuple[float, float] | None = None,
    limits: Limits | None = None,
    boundary_tolerance: float | None = None,
    safety_margin: float | None = None,
    robust_only: bool = True,
    kick_factor: float = DEFAULT_KICK_FACTOR,
    solver: SolverOptions | None = None,
    output: OutputOptions | None = None,
    method: str | None = None,
    workers: int | None = None,
    progress: Progress | None = None,
    map_cells: CellMap | None = None,
) -> OptimisationResult:
    """Sweep, check robustness, bisect the boundary and choose an operating point.

    Args:
        template, grid: what is run where, as for :func:`simcore.studies.sweep.sweep`.
        strategy ... kick_factor: the choice (see :class:`OptimisationRequest`).
        solver: tolerances and friction law of every run (default :class:`SolverOptions`).
        output: the settled window of every run; with ``sample_hz > 0``, ``cell_results``
            holds every grid cell's full result (default: no series).
        method: the integrator (default: the compiled kernel when available).
        workers: processes or threads (default: all cores).
        progress: ``progress(done, total)`` over all runs (``total`` is an estimate that
            may grow as the phases' sizes become known).
        map_cells: runs every phase's cells instead of this machine's pool (a cluster);
            with ``output.sample_hz > 0`` it keeps the grid cells' full results and
            ``cell_results`` is empty (:class:`simcore.solvers.batch.CellMap`).

    Returns:
        An :class:`OptimisationResult`; ``recommendation`` is None (with ``reason``) when
        no cell qualifies.

    Raises:
        ParameterError: bad input, naming the field.
    """
    request = OptimisationRequest(
        template=template,
        grid=grid,
        strategy=strategy,
        target_rop_m_per_h=target_rop_m_per_h,
        current=current,
        limits=limits if limits is not None else Limits(),
        boundary_tolerance=boundary_tolerance,
        safety_margin=safety_margin,
        robust_only=robust_only,
        kick_factor=kick_factor,
    )
    return run_request(
        request,
        solver=solver,
        output=output,
        method=method,
        workers=workers,
        progress=progress,
        map_cells=map_cells,
    )


def run_request(
    rq: OptimisationRequest,
    *,
    solver: SolverOptions | None = None,
    output: OutputOptions | None = None,
    method: str | None = None,
    workers: int | None = None,
    progress: Progress | None = None,
    map_cells: CellMap | None = None,
) -> OptimisationResult:
    """:func:`optimise` of a request already built (the service keeps requests as data)."""
    t0 = time.perf_counter()
    solver = solver or SolverOptions()
    output = output or OutputOptions(sample_hz=0.0)
    n = rq.grid.n_cells
    per = 4 if rq.robust_only else 1
    phases = _Phases(progress, n * 4 + len(rq.wobs_n) * BISECTION_STEPS * per)
    swept = sweep(
        rq.template,
        rq.grid,
        solver=solver,
        output=output,
        method=method,
        workers=workers,
        progress=phases.phase(n),
        map_cells=map_cells,
    )
    smooth = sum(c.regime == "smooth" for c in swept.cells)
    swept, verdicts = check_sweep(
        swept,
        kick_factor=rq.kick_factor,
        progress=phases.phase(3 * smooth),
        workers=workers,
        method=method,
        map_cells=map_cells,
    )
    current = _current_cell(rq, swept, method, map_cells or local_cells(workers))
    criterion: Criterion = "robust" if rq.robust_only else "rest"
    boundary = locate_boundary(
        swept,
        tolerance=rq.tolerance,
        criterion=criterion,
        kick_factor=rq.kick_factor,
        progress=phases.phase(len(rq.wobs_n) * BISECTION_STEPS * per),
        workers=workers,
        method=method,
        map_cells=map_cells,
    )
    phases.finish()
    ctx = SelectionContext(
        sweep=swept,
        current=current,
        target_rop_m_per_h=rq.target_rop_m_per_h,
        limits=rq.limits,
        safety_margin=rq.margin,
        boundary=boundary,
        robust_only=rq.robust_only,
    )
    selection = select(rq.strategy, ctx)
    methods = sorted({c.method for c in swept.cells})
    provenance: dict[str, object] = {
        "model_version": model_version(),
        "formation": rq.template.formation.to_dict(),
        "string": rq.template.string.to_dict(),
        "drive": dict(swept.drive),
        "initial_state": swept.initial_state,
        "grid": rq.settings(),
        "solver": {
            "rtol": solver.rtol,
            "atol": solver.atol,
            "friction": solver.law_for(rq.template.formation),
        },
        "settled_fraction": output.settled_fraction,
        "boundary": boundary.settings(),
        "robustness": {
            "checks": ["from rest", "stall", "bit stopped", "bit kicked"],
            "kick_factor": rq.kick_factor,
        },
        "method": methods[0] if len(methods) == 1 else methods,
        "wall_time_s": time.perf_counter() - t0,
    }
    return OptimisationResult(
        request=rq,
        sweep=swept,
        robustness=verdicts,
        current=current,
        boundary=boundary,
        selection=selection,
        provenance=freeze(provenance),
        cell_results=swept.results,
    )


def _current_cell(
    rq: OptimisationRequest, swept: SweepResult, method: str | None, map_cells: CellMap
) -> SweepCell:
    value, wob = rq.current_point
    try:
        return swept.cell(value, wob)
    except KeyError:
        pass
    case = swept.case_of(value, wob)
    outcome = map_cells(
        [case], solver=swept.solver, output=no_series(swept.output), method=method, progress=None
    )[0]
    cell = SweepCell.of(outcome)
    verdict = assess(
        [case],
        [cell.regime],
        kick_factor=rq.kick_factor,
        solver=swept.solver,
        output=swept.output,
        method=method,
        map_cells=map_cells,
    )[0]
    return replace(cell, robust=verdict.robust, robustness_note=verdict.note)


def run_case_study(
    *,
    progress: Progress | None = None,
    workers: int | None = None,
    solver: SolverOptions | None = None,
    output: OutputOptions | None = None,
    method: str | None = None,
    **choice: object,
) -> tuple[OptimisationResult, ...]:
    """Optimise the paper's three case-study grids; ``progress`` spans all three.

    ``choice`` holds the options of :func:`optimise` between ``strategy`` and ``kick_factor``.
    """
    studies = presets.case_study()
    out = []
    for i, study in enumerate(studies):

        def report(done: int, total: int, i: int = i) -> None:
            if progress:
                progress(i * total + done, len(studies) * total)

        out.append(
            optimise(
                study.template,
                study.grid,
                solver=solver,
                output=output,
                method=method,
                workers=workers,
                progress=report,
                **choice,  # type: ignore[arg-type]
            )
        )
    return tuple(out)


__all__: Sequence[str] = (
    "OptimisationRequest",
    "OptimisationResult",
    "optimise",
    "run_case_study",
    "run_request",
)
