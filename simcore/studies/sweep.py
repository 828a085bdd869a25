"""Grid sweeps: a template case run at every point of a grid of (control value x WOB).

A sweep runs the template :class:`~simcore.spec.case.SimulationCase` at every cell of a
:class:`~simcore.spec.grid.Grid`, each cell with the template's drive set to the cell's
control value (a constant torque, or a PI drive's set speed) and the cell's WOB, all from
the template's initial state (rest by default, as the paper's case study; docs/model.md
section 7). It keeps per cell what the paper's Tables 3-5 and a field engineer need: the
settled regime (``stuck``, ``stick_slip`` or ``smooth``, kept apart), when stick-slip died
out, ROP mean and peak, SSI, stick fraction and bit speed.

Cells run in parallel through :func:`simcore.solvers.batch.run_batch`, with the sweep's
:class:`~simcore.spec.options.SolverOptions` and the settled window of its
:class:`~simcore.spec.options.OutputOptions`. With ``output.sample_hz > 0`` the full
:class:`~simcore.results.result.SimulationResult` of every cell (time series included) is
kept too, for callers that archive each cell as a run (:func:`simcore.solvers.batch.run_full`).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, fields, replace
from typing import Any, Literal

from ..results.plain import finite_or_none, freeze
from ..results.result import Regime, SimulationResult, Status
from ..solvers.batch import CellMap, CellOutcome, run_batch, run_full
from ..spec.case import InitialState, SimulationCase
from ..spec.drillstring import DrillString
from ..spec.drive import CONTROL_KEYS, CONTROL_UNITS, Drive, with_control
from ..spec.formation import Formation
from ..spec.grid import Grid
from ..spec.options import OutputOptions, SolverOptions

Control = Literal["torque", "speed"]


def control_of(drive: Drive) -> Control:
    """What a grid of ``drive`` varies, as the studies name it: the motor's torque, or a
    speed (a set speed, or a motor line's no-load speed)."""
    return "torque" if drive.control == "torque" else "speed"


class OnGrid:
    """What a study over a grid of a template's drive exposes of both (a sweep's result, an
    optimisation's request)."""

    template: SimulationCase
    grid: Grid

    @property
    def control(self) -> Control:
        return control_of(self.template.drive)

    @property
    def values(self) -> tuple[float, ...]:
        return self.grid.values

    @property
    def wobs_n(self) -> tuple[float, ...]:
        return self.grid.wobs_n


Progress = Callable[[int, int], None]

DEFAULT_DURATION_S = 300.0  # the paper reports 105-125 s of transient before a cell settles
# The summary fields a sweep cell keeps, in this order (one list: SweepCell, to_dict, the
# service's cell rows all read it).
CELL_SUMMARY_FIELDS: tuple[str, ...] = (
    "first_slip_s",
    "stick_slip_ended_s",
    "rop_mean_m_per_h",
    "rop_peak_m_per_h",
    "ssi",
    "stick_fraction",
    "period_s",
    "bit_speed_mean_rad_s",
    "bit_speed_max_rad_s",
    "n_events",
    "settled",
)


def control_value(drive: Drive) -> float:
    return drive.control_value


def cell_case(template: SimulationCase, value: float, wob_n: float) -> SimulationCase:
    """The template with its drive's control set to ``value`` at ``wob_n``."""
    return replace(template, drive=with_control(template.drive, value), wob_n=float(wob_n))


@dataclass(frozen=True)
class SweepCell:
    """What a sweep keeps of one grid cell (SI units; ROP in m/h as the paper prints it).

    ``robust`` is None until :mod:`simcore.studies.robustness` has checked the cell.
    """

    control: Control
    value: float
    wob_n: float
    regime: Regime
    status: Status
    message: str
    initial_state: str
    first_slip_s: float | None
    stick_slip_ended_s: float | None
    rop_mean_m_per_h: float | None
    rop_peak_m_per_h: float | None
    ssi: float | None
    stick_fraction: float
    period_s: float | None
    bit_speed_mean_rad_s: float
    bit_speed_max_rad_s: float
    n_events: int
    settled: bool = True
    method: str = ""
    robust: bool | None = None
    robustness_note: str | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "status", Status(self.status))  # a stored "success" too

    @classmethod
    def of(cls, outcome: CellOutcome) -> SweepCell:
        case, s = outcome.case, outcome.summary
        return cls(
            control=control_of(case.drive),
            value=case.drive.control_value,
            wob_n=case.wob_n,
            regime=s.regime,
            status=outcome.status,
            message=outcome.message,
            initial_state=case.initial_state.label,
            method=outcome.solver.method,
            **{name: getattr(s, name) for name in CELL_SUMMARY_FIELDS},
        )

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> SweepCell:
        """The inverse of :meth:`to_dict` (a stored cell; JSON null stays None)."""
        control: Control = "torque" if "torque_nm" in d else "speed"
        names = [f.name for f in fields(cls) if f.name not in ("control", "value")]
        kept: dict[str, Any] = {n: d[n] for n in names if n in d}
        return cls(control=control, value=float(d[CONTROL_KEYS[control]]), **kept)

    @property
    def ok(self) -> bool:
        return self.status.ok

    @property
    def key(self) -> tuple[float, float]:
        return (self.value, self.wob_n)

    def to_dict(self) -> dict[str, object]:
        out: dict[str, object] = {CONTROL_KEYS[self.control]: self.value, "wob_n": self.wob_n}
        out["regime"] = self.regime
        out["status"] = self.status.value
        for name in ("message", "initial_state", *CELL_SUMMARY_FIELDS):
            out[name] = finite_or_none(getattr(self, name))
        for name in ("method", "robust", "robustness_note"):
            out[name] = getattr(self, name)
        return out


@dataclass(frozen=True)
class SweepResult(OnGrid):
    """An immutable grid: ``cells`` in row-major order (one row per WOB, as given).

    ``results`` holds each cell's full :class:`SimulationResult` (same order) when the sweep
    was asked for ``output.sample_hz > 0``, else it is empty.
    """

    template: SimulationCase
    grid: Grid
    cells: tuple[SweepCell, ...]
    solver: SolverOptions
    output: OutputOptions
    results: tuple[SimulationResult, ...] = ()

    @property
    def string(self) -> DrillString:
        return self.template.string

    @property
    def formation(self) -> Formation:
        return self.template.formation

    @property
    def duration_s(self) -> float:
        return self.template.duration_s

    @property
    def initial(self) -> InitialState | None:
        return self.template.initial

    @property
    def initial_state(self) -> str:
        return self.template.initial_state.label

    @property
    def drive(self) -> Mapping[str, object]:
        """The drive's kind and settings without the swept control value (read-only)."""
        d = self.template.drive.to_dict()
        d.pop(self.template.drive.control_field)
        return freeze(d)

    def cell(self, value: float, wob_n: float) -> SweepCell:
        for c in self.cells:
            if c.value == value and c.wob_n == wob_n:
                return c
        raise KeyError((value, wob_n))

    def row(self, wob_n: float) -> tuple[SweepCell, ...]:
        """The cells at one WOB, by increasing control value."""
        return tuple(sorted((c for c in self.cells if c.wob_n == wob_n), key=lambda c: c.value))

    def case_of(
        self, value: float, wob_n: float, initial: InitialState | None = None
    ) -> SimulationCase:
        """The case of a point of this sweep (on or off the grid), from this sweep's start."""
        case = cell_case(self.template, value, wob_n)
        return case if initial is None else replace(case, initial=initial)

    def with_cells(self, cells: Sequence[SweepCell]) -> SweepResult:
        return replace(self, cells=tuple(cells))

    @property
    def control_key(self) -> str:
        return CONTROL_KEYS[self.control]

    @property
    def control_unit(self) -> str:
        return CONTROL_UNITS[self.control]


def grid_cases(template: SimulationCase, grid: Grid) -> list[SimulationCase]:
    """The case of every cell, row-major."""
    grid.check_for(template.drive)
    return [cell_case(template, v, w) for v, w in grid.points()]


def sweep(
    template: SimulationCase,
    grid: Grid,
    *,
    solver: SolverOptions | None = None,
    output: OutputOptions | None = None,
    method: str | None = None,
    workers: int | None = None,
    progress: Progress | None = None,
    map_cells: CellMap | None = None,
) -> SweepResult:
    """Run the template case at every point of a grid, every cell from the same start.

    Args:
        template: string, formation, drive (its gains, its kind), duration and initial
            state of every cell; the grid sets the drive's control value and the WOB.
        grid: control values (N m or rad/s, by the template's drive) x WOBs [N].
        solver: tolerances, friction law, step limits (default :class:`SolverOptions`).
        output: the settled window of every cell; with ``sample_hz > 0`` every cell's full
            result is kept too (default: no time series, the second half settled).
        method: the integrator (default: the compiled kernel when available).
        workers: processes or threads (default: all cores).
        progress: ``progress(done, total)`` as cells finish.
        map_cells: runs the cells instead of this machine's pool (``workers`` is then
            unused); with ``output.sample_hz > 0`` it keeps the full results itself and
            ``results`` stays empty (:class:`simcore.solvers.batch.CellMap`).

    Returns:
        A :class:`SweepResult`.

    Raises:
        ParameterError: a control value the drive cannot take, a sample budget a cell
            cannot keep, an unknown method.
    """
    solver = solver or SolverOptions()
    output = output or OutputOptions(sample_hz=0.0)
    cases = grid_cases(template, grid)
    results: tuple[SimulationResult, ...] = ()
    if map_cells is not None:
        if output.sample_hz > 0:  # the same check run_full makes, before any cell runs
            for c in cases:
                output.check_budget(c.duration_s, c.string.n_elements)
        outcomes = map_cells(cases, solver=solver, output=output, method=method, progress=progress)
    elif output.sample_hz > 0:
        full = run_full(
            cases, solver=solver, output=output, workers=workers, method=method, progress=progress
        )
        outcomes = [CellOutcome.of(r) for r in full]
        results = tuple(full)
    else:
        outcomes = run_batch(
            cases, solver=solver, output=output, workers=workers, method=method, progress=progress
        )
    return SweepResult(
        template=template,
        grid=grid,
        cells=tuple(SweepCell.of(o) for o in outcomes),
        solver=solver,
        output=output,
        results=results,
    )
