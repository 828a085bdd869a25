"""Choosing an operating point from a swept grid: a registry of selection strategies.

Every strategy is a pure function ``(SelectionContext) -> Selection`` of the sweep, its
boundary and the user's settings (no simulation happens here). Common to all: a cell is
*eligible* only if its run succeeded, it settled to smooth rotation (not sustained
stick-slip, not stuck: a transient of stick-slip that died out is fine, as in the paper),
it is robust (:mod:`simcore.studies.robustness`) when ``robust_only`` is set (the default), its
time-mean ROP reaches the target, it lies within the user's :class:`Limits`, and it keeps
``safety_margin`` (control units, default :func:`default_safety_margin`: 5 % of the grid's
largest control value) above the bisected boundary of its WOB row. The margin applies to every strategy: a point that sits
on the boundary (distance 0) is one a driller cannot hold, since the boundary moves with the
formation and the set point drifts.

``min_change`` (the paper's rule, Wang et al. 2023, Section 4)
    Among eligible cells, the one nearest the current point, with the distance measured
    in grid steps: ``d = hypot((x - x0) / dx, (W - W0) / dW)`` where ``dx`` and ``dW`` are
    the median spacings of the grid's control values and WOBs (a step of 300 N m counts as
    much as a step of 7 kN). Ties go to the higher ROP, then the lower control value.
    Without a target, the target is the current point's time-mean ROP (no loss of ROP).

``max_rop``
    Among eligible cells, the one of highest time-mean ROP (ties: the one farther from the
    boundary). Only grid cells are candidates: a finer grid gives a
    finer answer.

``paper`` (the rule of Wang et al. 2023, Section 4, taken literally)
    Keep the current WOB and raise the control (torque) to the first cell of that WOB row
    the paper's tables mark free of stick-slip: smooth *and* robust, a bistable cell (smooth
    from rest, stick-slip after a stall or a kick) counting as stick-slip as the tables mark
    it, whose time-mean ROP meets the target (default: none). The paper keeps no margin above
    the boundary, so this rule's default margin is 0 (:data:`STRATEGY_MARGIN_FRACTION`);
    a margin given explicitly still applies. ``min_change`` differs from it in two ways: it
    may change the WOB too (the nearest cell in grid steps), and it keeps the default margin
    above the boundary.

When no cell qualifies only because of the margin, the reason says so ("every smooth cell
... is within the 500 N m safety margin of the boundary; try a finer grid ...").

The ROP gain of the choice is reported two ways: against the current point's time-mean ROP
(the product's measure: what the driller gains on average) and against its peak ROP (the
paper's measure: Section 4 quotes the optimised steady ROP against the unoptimised run's ROP
peak, 1.45 / 1.3 m/h = +11.5 % in the soft formation).

See docs/model.md section 8.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Literal

import numpy as np

from ..errors import ParameterError, check_nonnegative, check_positive
from ..physics.steady import bit_resisting_torque_nm
from ..results.plain import finite_or_none
from ..spec.drive import CONTROL_KEYS, CONTROL_UNITS
from .boundary import Boundary
from .sweep import SweepCell, SweepResult


@dataclass(frozen=True)
class Limits:
    """User limits on the operating point; None means no limit.

    Attributes:
        max_torque_nm: maximum surface (drive) torque [N m]. For a speed-controlled drive
            the steady drive torque at the cell's mean bit speed is used.
        min_wob_n, max_wob_n: WOB range [N].
        max_bit_speed_rad_s: maximum bit speed [rad/s] over the settled window.
    """

    max_torque_nm: float | None = None
    min_wob_n: float | None = None
    max_wob_n: float | None = None
    max_bit_speed_rad_s: float | None = None

    def __post_init__(self) -> None:
        if self.max_torque_nm is not None:
            check_positive("limits.max_torque_nm", self.max_torque_nm, "N m")
        if self.min_wob_n is not None:
            check_nonnegative("limits.min_wob_n", self.min_wob_n, "N")
        if self.max_wob_n is not None:
            check_nonnegative("limits.max_wob_n", self.max_wob_n, "N")
            if self.min_wob_n is not None and self.max_wob_n < self.min_wob_n:
                raise ParameterError(
                    "limits.max_wob_n",
                    self.max_wob_n,
                    f">= limits.min_wob_n = {self.min_wob_n:g}",
                    "N",
                )
        if self.max_bit_speed_rad_s is not None:
            check_positive("limits.max_bit_speed_rad_s", self.max_bit_speed_rad_s, "rad/s")

    def violation(self, cell: SweepCell, surface_torque_nm: float) -> str | None:
        if self.max_torque_nm is not None and surface_torque_nm > self.max_torque_nm:
            return "surface torque above the limit"
        if self.min_wob_n is not None and cell.wob_n < self.min_wob_n:
            return "WOB below the limit"
        if self.max_wob_n is not None and cell.wob_n > self.max_wob_n:
            return "WOB above the limit"
        if (
            self.max_bit_speed_rad_s is not None
            and cell.bit_speed_max_rad_s > self.max_bit_speed_rad_s
        ):
            return "bit speed above the limit"
        return None

    def to_dict(self) -> dict[str, object]:
        return dict(self.__dict__)


# The default margin is physical, not the grid's resolution: a top drive holds its torque or
# speed set point to a few per cent, and the boundary moves by as much with the formation, so
# 5 % of the largest set point swept (500 N m on a 9-10 kN m grid, 6 r/min up to 120 r/min).
# A margin of one grid step would leave a grid of two control values nothing to recommend:
# the first smooth cell above a bisected boundary is always less than one step above it.
DEFAULT_MARGIN_FRACTION = 0.05
# A strategy's own default margin where it is not the product's: the paper's rule keeps none.
STRATEGY_MARGIN_FRACTION: dict[str, float] = {"paper": 0.0}


def default_safety_margin(values: tuple[float, ...], strategy: str = "min_change") -> float:
    """The margin above the boundary ``strategy`` keeps unless told otherwise [control units]:
    :data:`DEFAULT_MARGIN_FRACTION` of the largest control value of the grid (none for
    ``paper``), the same for every grid resolution."""
    fraction = STRATEGY_MARGIN_FRACTION.get(strategy, DEFAULT_MARGIN_FRACTION)
    return fraction * max((abs(v) for v in values), default=0.0)


@dataclass(frozen=True)
class SelectionContext:
    """Everything a strategy may look at."""

    sweep: SweepResult
    current: SweepCell
    target_rop_m_per_h: float | None = None
    limits: Limits = field(default_factory=Limits)
    safety_margin: float = 0.0
    boundary: Boundary | None = None
    robust_only: bool = True

    def grid_steps(self) -> tuple[float, float]:
        return median_step(self.sweep.values), median_step(self.sweep.wobs_n)

    def surface_torque_nm(self, cell: SweepCell) -> float:
        if cell.control == "torque":
            return cell.value
        s = self.sweep.string
        w = cell.bit_speed_mean_rad_s
        return s.drive_damping_nms_per_rad * w + bit_resisting_torque_nm(
            s, self.sweep.formation, cell.wob_n, w
        )


@dataclass(frozen=True)
class Recommendation:
    """A chosen operating point and how it compares with the current one."""

    strategy: str
    cell: SweepCell
    current: SweepCell
    distance_grid_steps: float
    rop_gain_m_per_h: float | None
    rop_gain_vs_mean_pct: float | None
    rop_gain_vs_peak_pct: float | None
    surface_torque_nm: float
    boundary_distance: float | None
    boundary_distance_is_lower_bound: bool
    robust: bool | None
    robust_only: bool
    safety_margin: float
    note: str

    @property
    def value(self) -> float:
        return self.cell.value

    @property
    def wob_n(self) -> float:
        return self.cell.wob_n

    def to_dict(self) -> dict[str, object]:
        key = CONTROL_KEYS[self.cell.control]
        out: dict[str, object] = {
            "strategy": self.strategy,
            key: self.cell.value,
            "wob_n": self.cell.wob_n,
            "regime": self.cell.regime,
            "rop_mean_m_per_h": self.cell.rop_mean_m_per_h,
            "rop_peak_m_per_h": self.cell.rop_peak_m_per_h,
            "stick_slip_ended_s": self.cell.stick_slip_ended_s,
            "bit_speed_mean_rad_s": self.cell.bit_speed_mean_rad_s,
            "bit_speed_max_rad_s": self.cell.bit_speed_max_rad_s,
            "surface_torque_nm": self.surface_torque_nm,
            "robust": self.robust,
            "robust_only": self.robust_only,
            "safety_margin": self.safety_margin,
            "current": {
                key: self.current.value,
                "wob_n": self.current.wob_n,
                "regime": self.current.regime,
                "rop_mean_m_per_h": self.current.rop_mean_m_per_h,
                "rop_peak_m_per_h": self.current.rop_peak_m_per_h,
            },
            "distance_from_current_grid_steps": self.distance_grid_steps,
            "rop_gain_m_per_h": self.rop_gain_m_per_h,
            "rop_gain_vs_current_mean_pct": self.rop_gain_vs_mean_pct,
            "rop_gain_vs_current_peak_pct": self.rop_gain_vs_peak_pct,
            f"distance_to_boundary_{key.split('_', 1)[1]}": self.boundary_distance,
            "distance_to_boundary_is_lower_bound": self.boundary_distance_is_lower_bound,
            "note": self.note,
        }
        return {k: finite_or_none(v) for k, v in out.items()}


@dataclass(frozen=True)
class Selection:
    """A strategy's answer: a recommendation, or None with the reason."""

    strategy: str
    recommendation: Recommendation | None
    reason: str
    eligible: int
    considered: int


Strategy = Callable[[SelectionContext], Selection]


def median_step(values: tuple[float, ...]) -> float:
    if len(values) < 2:
        return max(abs(values[0]), 1.0) if values else 1.0
    return float(np.median(np.diff(np.sort(np.asarray(values)))))


def _pct(new: float | None, old: float | None) -> float | None:
    if new is None or old is None or old <= 0.0:
        return None
    return 100.0 * (new - old) / old


def eligibility(ctx: SelectionContext, cell: SweepCell, target: float | None) -> str | None:
    """Why ``cell`` may not be chosen, or None if it may."""
    if not cell.ok:
        return f"run failed ({cell.status.value})"
    if cell.regime != "smooth":
        return cell.regime
    if ctx.robust_only and cell.robust is not True:
        return "not robust" if cell.robust is False else "robustness not checked"
    if target is not None and (cell.rop_mean_m_per_h is None or cell.rop_mean_m_per_h < target):
        return "ROP below target"
    limit = ctx.limits.violation(cell, ctx.surface_torque_nm(cell))
    if limit is not None:
        return limit
    return margin_violation(ctx, cell)


def margin_violation(ctx: SelectionContext, cell: SweepCell) -> str | None:
    """Why ``cell`` is too close to the boundary, or None. Without a boundary there is
    nothing to measure against (``max_rop`` refuses to run then); an unknown distance or a
    lower bound below the margin counts as too close."""
    if ctx.boundary is None:
        return None
    dist, _ = boundary_distance(ctx, cell)
    if dist is None or dist < ctx.safety_margin:
        return "within the safety margin of the boundary"
    return None


def none_reason(
    ctx: SelectionContext, cells: list[SweepCell], target: float | None, fallback: str
) -> str:
    """Why no cell qualifies: the margin, when it alone rules out cells that pass the rest."""
    unmargined = replace(ctx, safety_margin=0.0)
    near = [c for c in cells if eligibility(unmargined, c, target) is None]
    if not near or ctx.safety_margin <= 0.0:
        return fallback
    unit = CONTROL_UNITS[ctx.sweep.control]
    what = "smooth and robust" if ctx.robust_only else "smooth"
    return (
        f"no eligible cell: every {what} cell within the limits ({len(near)}) is within the"
        f" {ctx.safety_margin:g} {unit} safety margin of the boundary; try a finer grid near the"
        " boundary or a smaller safety margin (safety_margin, --margin)"
    )


def margin_text(ctx: SelectionContext) -> str:
    return (
        f"keeping a safety margin of {ctx.safety_margin:g} {CONTROL_UNITS[ctx.sweep.control]}"
        " above the boundary"
    )


def boundary_distance(ctx: SelectionContext, cell: SweepCell) -> tuple[float | None, bool]:
    """``(value - boundary, is_lower_bound)`` at the cell's WOB; None where unknown."""
    if ctx.boundary is None:
        return None, False
    try:
        p = ctx.boundary.at(cell.wob_n)
    except KeyError:
        return None, False
    if p.status == "bisected" and p.value is not None:
        return cell.value - p.value, False
    if p.status == "below_grid" and p.upper is not None:
        return cell.value - p.upper, True
    return None, False


def _recommend(ctx: SelectionContext, name: str, cell: SweepCell, note: str) -> Recommendation:
    cur = ctx.current
    dx, dw = ctx.grid_steps()
    dist, lower = boundary_distance(ctx, cell)
    rop, rop0 = cell.rop_mean_m_per_h, cur.rop_mean_m_per_h
    robust_text = (
        "robust points only (smooth from rest and after a stall and kicks)"
        if ctx.robust_only
        else "robustness not required: the point may be bistable"
    )
    return Recommendation(
        strategy=name,
        cell=cell,
        current=cur,
        distance_grid_steps=math.hypot(
            (cell.value - cur.value) / dx, (cell.wob_n - cur.wob_n) / dw
        ),
        rop_gain_m_per_h=None if rop is None or rop0 is None else rop - rop0,
        rop_gain_vs_mean_pct=_pct(rop, rop0),
        rop_gain_vs_peak_pct=_pct(rop, cur.rop_peak_m_per_h),
        surface_torque_nm=ctx.surface_torque_nm(cell),
        boundary_distance=dist,
        boundary_distance_is_lower_bound=lower,
        robust=cell.robust,
        robust_only=ctx.robust_only,
        safety_margin=ctx.safety_margin,
        note=f"{note}; {margin_text(ctx)}; {robust_text}",
    )


def min_change(ctx: SelectionContext) -> Selection:
    target = ctx.target_rop_m_per_h
    target_text = f"ROP >= {target:g} m/h" if target is not None else ""
    if target is None:
        target = ctx.current.rop_mean_m_per_h
        target_text = (
            f"ROP >= the current time-mean ROP ({target:.3g} m/h)"
            if target is not None
            else "no ROP target"
        )
    cells = [c for c in ctx.sweep.cells if eligibility(ctx, c, target) is None]
    if not cells:
        why = f"no eligible cell: none is smooth{' and robust' if ctx.robust_only else ''} with {target_text} within the limits {margin_text(ctx)}"
        return Selection(
            "min_change",
            None,
            none_reason(ctx, list(ctx.sweep.cells), target, why),
            0,
            len(ctx.sweep.cells),
        )
    dx, dw = ctx.grid_steps()
    cur = ctx.current

    def rank(c: SweepCell) -> tuple[float, float, float]:
        d = math.hypot((c.value - cur.value) / dx, (c.wob_n - cur.wob_n) / dw)
        return (round(d, 9), -(c.rop_mean_m_per_h or 0.0), c.value)

    best = min(cells, key=rank)
    note = f"least change from the current point (distance in grid steps) among cells with {target_text}"
    return Selection(
        "min_change",
        _recommend(ctx, "min_change", best, note),
        "ok",
        len(cells),
        len(ctx.sweep.cells),
    )


def max_rop(ctx: SelectionContext) -> Selection:
    if ctx.boundary is None:
        return Selection(
            "max_rop", None, "max_rop needs the bisected boundary", 0, len(ctx.sweep.cells)
        )
    target = ctx.target_rop_m_per_h
    cells = [c for c in ctx.sweep.cells if eligibility(ctx, c, target) is None]
    if not cells:
        return Selection(
            "max_rop",
            None,
            none_reason(
                ctx,
                list(ctx.sweep.cells),
                target,
                f"no eligible cell within the limits {margin_text(ctx)}",
            ),
            0,
            len(ctx.sweep.cells),
        )

    def rank(c: SweepCell) -> tuple[float, float]:
        return (-(c.rop_mean_m_per_h or 0.0), -(boundary_distance(ctx, c)[0] or 0.0))

    best = min(cells, key=rank)
    note = f"highest time-mean ROP ({ctx.boundary.criterion} boundary)"
    return Selection(
        "max_rop", _recommend(ctx, "max_rop", best, note), "ok", len(cells), len(ctx.sweep.cells)
    )


def paper(ctx: SelectionContext) -> Selection:
    cur = ctx.current
    target = ctx.target_rop_m_per_h
    target_text = f"ROP >= {target:g} m/h" if target is not None else "no ROP target"
    strict = replace(
        ctx, robust_only=True
    )  # bistable cells count as stick-slip, as the tables mark them
    row = [c for c in ctx.sweep.cells if math.isclose(c.wob_n, cur.wob_n, rel_tol=1e-9)]
    raised = sorted((c for c in row if c.value > cur.value), key=lambda c: c.value)
    free = [c for c in raised if eligibility(strict, c, target) is None]
    unit = CONTROL_UNITS[ctx.sweep.control]
    where = f"the current WOB ({cur.wob_n / 1e3:g} kN) kept, the {ctx.sweep.control} raised from {cur.value:g} {unit}"
    if not free:
        why = f"no eligible cell: none of the {len(raised)} cells with {where} is smooth and robust with {target_text} within the limits {margin_text(ctx)}"
        return Selection(
            "paper",
            None,
            none_reason(strict, raised, target, why),
            0,
            len(ctx.sweep.cells),
        )
    note = (
        f"the paper's rule (Wang et al. 2023, Section 4): {where} to the first cell free of "
        f"stick-slip (bistable cells count as stick-slip), {target_text}"
    )
    rec = _recommend(strict, "paper", free[0], note)
    return Selection("paper", rec, "ok", len(free), len(ctx.sweep.cells))


STRATEGIES: dict[str, Strategy] = {"min_change": min_change, "max_rop": max_rop, "paper": paper}


# The names as a type, built from the table (the service's schemas and routes use it), so a new
# strategy is one entry above. Type checkers see a plain str.
if TYPE_CHECKING:
    StrategyName = str
else:
    StrategyName = Literal[tuple(STRATEGIES)]


def register_strategy(name: str, strategy: Strategy) -> None:
    STRATEGIES[name] = strategy


def select(name: str, ctx: SelectionContext) -> Selection:
    """Run the strategy ``name`` on ``ctx``. Raises ParameterError for an unknown name."""
    if name not in STRATEGIES:
        raise ParameterError("strategy", name, f"one of {sorted(STRATEGIES)}")
    return STRATEGIES[name](ctx)
