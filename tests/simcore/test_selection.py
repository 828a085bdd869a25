"""Selection strategies on small hand-made grids whose answers are known."""

from __future__ import annotations

import math
from dataclasses import replace

import pytest

from simcore import (
    ConstantTorqueDrive,
    Grid,
    OptimisationRequest,
    OutputOptions,
    ParameterError,
    SimulationCase,
    SolverOptions,
    Status,
    case_study,
    optimise,
    presets,
    stepped,
)
from simcore.studies.boundary import Boundary, BoundaryPoint
from simcore.studies.selection import (
    STRATEGIES,
    Limits,
    SelectionContext,
    default_safety_margin,
    register_strategy,
    select,
)
from simcore.studies.sweep import SweepCell, SweepResult

T = (3000.0, 3300.0, 3600.0, 3900.0)
W = (93e3, 86e3, 79e3)


def cell(
    t: float,
    w: float,
    regime: str = "smooth",
    rop: float = 1.0,
    peak: float | None = None,
    robust: bool | None = True,
    bit_max: float = 5.0,
) -> SweepCell:
    return SweepCell(
        control="torque",
        value=t,
        wob_n=w,
        regime=regime,
        status=Status.SUCCESS,
        message="",
        initial_state="rest",
        first_slip_s=0.0,
        stick_slip_ended_s=None,
        rop_mean_m_per_h=rop,
        rop_peak_m_per_h=peak if peak is not None else rop,
        ssi=0.0,
        stick_fraction=0.0,
        period_s=None,
        bit_speed_mean_rad_s=bit_max,
        bit_speed_max_rad_s=bit_max,
        n_events=0,
        robust=robust if regime == "smooth" else False,
    )


def grid(spec: dict[tuple[float, float], SweepCell]) -> SweepResult:
    cells = [spec.get((t, w)) or cell(t, w, "stick_slip", rop=0.3, peak=0.9) for w in W for t in T]
    template = SimulationCase(
        presets.wang2023_case_study(), presets.soft(), ConstantTorqueDrive(T[0]), W[0], 300.0
    )
    return SweepResult(
        template=template,
        grid=Grid(T, W),
        cells=tuple(cells),
        solver=SolverOptions(),
        output=OutputOptions(sample_hz=0.0),
    )


def ctx(g: SweepResult, **kw) -> SelectionContext:
    current = kw.pop("current", None) or g.cell(3000.0, 93e3)
    return SelectionContext(sweep=g, current=current, **kw)


def test_min_change_picks_the_nearest_free_cell_in_grid_steps() -> None:
    # free cells: (3900, 93) is 3 steps away; (3300, 79) is hypot(1, 2) = 2.24 steps away
    g = grid(
        {(3900.0, 93e3): cell(3900.0, 93e3, rop=1.3), (3300.0, 79e3): cell(3300.0, 79e3, rop=1.0)}
    )
    sel = select("min_change", ctx(g))
    rec = sel.recommendation
    assert rec is not None and rec.cell.key == (3300.0, 79e3)
    assert rec.distance_grid_steps == pytest.approx(math.hypot(1, 2))
    # gains against the current point's mean (0.3) and peak (0.9) ROP
    assert rec.rop_gain_vs_mean_pct == pytest.approx(100 * (1.0 - 0.3) / 0.3)
    assert rec.rop_gain_vs_peak_pct == pytest.approx(100 * (1.0 - 0.9) / 0.9)
    assert rec.rop_gain_m_per_h == pytest.approx(0.7)
    # a target above 1.0 m/h moves the choice to the farther, faster cell
    rec2 = select("min_change", ctx(g, target_rop_m_per_h=1.2)).recommendation
    assert rec2 is not None and rec2.cell.key == (3900.0, 93e3)


def test_stuck_stick_slip_and_non_robust_cells_are_not_chosen() -> None:
    g = grid(
        {
            (3300.0, 93e3): cell(3300.0, 93e3, "stuck", rop=0.0),
            (3600.0, 93e3): cell(3600.0, 93e3, rop=1.2, robust=False),
            (3900.0, 93e3): cell(3900.0, 93e3, rop=1.3),
        }
    )
    rec = select("min_change", ctx(g)).recommendation
    assert rec is not None and rec.cell.key == (3900.0, 93e3) and rec.robust
    assert "robust points only" in rec.note
    loose = select("min_change", ctx(g, robust_only=False)).recommendation
    assert loose is not None and loose.cell.key == (3600.0, 93e3)
    assert "bistable" in loose.note


def test_ties_in_distance_go_to_the_higher_rop() -> None:
    g = grid(
        {(3300.0, 86e3): cell(3300.0, 86e3, rop=0.8), (3000.0, 86e3): cell(3000.0, 86e3, rop=0.7)}
    )
    # (3000, 86) is 1 step away, (3300, 86) sqrt(2): the nearer wins although its ROP is lower
    assert select("min_change", ctx(g)).recommendation.cell.key == (3000.0, 86e3)
    # (3300, 93) and (3000, 86) are both 1 step away: the tie goes to the higher ROP
    g2 = grid(
        {(3300.0, 93e3): cell(3300.0, 93e3, rop=0.8), (3000.0, 86e3): cell(3000.0, 86e3, rop=0.9)}
    )
    assert select("min_change", ctx(g2)).recommendation.cell.key == (3000.0, 86e3)


def test_no_eligible_cell_gives_none_with_a_reason() -> None:
    g = grid({(3900.0, 79e3): cell(3900.0, 79e3, rop=0.5)})
    sel = select("min_change", ctx(g, target_rop_m_per_h=2.0))
    assert sel.recommendation is None and "no eligible cell" in sel.reason


def _boundary(values: dict[float, float]) -> Boundary:
    pts = tuple(
        BoundaryPoint("torque", w, "bisected", v, v - 5.0, v, "stick_slip", "smooth", True, 6)
        for w, v in values.items()
    )
    return Boundary("torque", "rest", 5.0, pts)


def _free_everywhere_above(edge: dict[float, float]) -> SweepResult:
    spec = {}
    for w, b in edge.items():
        for t in T:
            if t >= b:
                spec[(t, w)] = cell(t, w, rop=t / 3000.0 * (w / 93e3), bit_max=t / 700.0)
    return grid(spec)


def test_max_rop_respects_margin_and_limits_and_reports_the_distance() -> None:
    edge = {93e3: 3550.0, 86e3: 3250.0, 79e3: 2950.0}
    g = _free_everywhere_above(edge)
    b = _boundary(edge)
    best = select("max_rop", ctx(g, boundary=b, safety_margin=100.0)).recommendation
    assert best is not None and best.cell.key == (3900.0, 93e3)  # highest ROP on the grid
    assert best.boundary_distance == pytest.approx(350.0)
    # a margin of 400 N m rules 93 kN out (3900 - 3550 = 350): the best is then at 86 kN
    rec = select("max_rop", ctx(g, boundary=b, safety_margin=400.0)).recommendation
    assert rec is not None and rec.cell.key == (3900.0, 86e3) and rec.boundary_distance >= 400.0
    # a torque limit of 3.7 kN m
    rec = select(
        "max_rop", ctx(g, boundary=b, safety_margin=0.0, limits=Limits(max_torque_nm=3700.0))
    ).recommendation
    assert rec is not None and rec.cell.key == (3600.0, 93e3)
    # a WOB range and a bit-speed limit (bit_max = T / 700: 3600 -> 5.14 rad/s)
    lim = Limits(max_wob_n=90e3, max_bit_speed_rad_s=5.0)
    rec = select("max_rop", ctx(g, boundary=b, limits=lim)).recommendation
    assert rec is not None and rec.cell.key == (3300.0, 86e3)
    # without a boundary max_rop refuses
    assert select("max_rop", ctx(g)).recommendation is None


def test_registry() -> None:
    assert {"min_change", "max_rop"} <= set(STRATEGIES)
    with pytest.raises(ParameterError, match="strategy"):
        select("nope", ctx(grid({})))
    register_strategy("first_free", lambda c: STRATEGIES["min_change"](c))
    try:
        assert (
            select("first_free", ctx(grid({(3900.0, 93e3): cell(3900.0, 93e3)}))).recommendation
            is not None
        )
    finally:
        del STRATEGIES["first_free"]


def test_limits_are_checked_at_construction() -> None:
    with pytest.raises(ParameterError, match="limits.max_wob_n"):
        Limits(min_wob_n=90e3, max_wob_n=80e3)
    with pytest.raises(ParameterError, match="limits.max_torque_nm"):
        Limits(max_torque_nm=-1.0)


# -- through optimise() ------------------------------------------------------------------


def test_case_study_requests_have_the_papers_grids() -> None:
    soft, medium, hard = case_study()
    assert soft.grid.values == (3000.0, 3300.0, 3600.0, 3900.0, 4200.0, 4500.0)
    assert soft.grid.wobs_n == (93e3, 86e3, 79e3, 72e3, 65e3, 58e3)
    assert medium.grid.values[0] == 5000.0 and medium.grid.values[-1] == 6500.0
    assert hard.grid.values[0] == 6000.0 and hard.grid.values[-1] == 7500.0
    assert medium.grid.wobs_n == hard.grid.wobs_n == (93e3, 89e3, 85e3, 81e3, 77e3, 73e3)
    rq = OptimisationRequest(template=soft.template, grid=soft.grid)
    assert rq.current_point == (3000.0, 93e3) and rq.robust_only
    assert soft.template.string.name == "wang2023_case_study"
    assert soft.template.duration_s == 300.0
    assert stepped(1.0, 2.0, 0.3) == (1.0, 1.3, 1.6, 1.9)


def test_optimise_keeps_full_results_and_provenance_and_simulates_an_off_grid_current_point() -> (
    None
):
    import json

    from simcore import MODEL_VERSION

    template = SimulationCase(
        presets.wang2023_case_study(), presets.soft(), ConstantTorqueDrive(3600.0), 93e3, 60.0
    )
    r = optimise(
        template,
        Grid((3600.0, 4200.0), (93e3,)),
        current=(3100.0, 93e3),
        output=OutputOptions(sample_hz=5.0),
        workers=1,
        # the boundary lies ~180 N m below 4200 N m: the default margin (5 % of 4200 N m,
        # 210 N m) would leave no answer on this two-point grid
        safety_margin=100.0,
    )
    assert r.request.margin == 100.0
    assert len(r.cell_results) == 2 and all(x.series is not None for x in r.cell_results)
    assert r.current.value == 3100.0 and r.current.regime == "stick_slip"
    assert r.recommendation is not None and r.recommendation.cell.key == (4200.0, 93e3)
    assert r.provenance["model_version"] == MODEL_VERSION
    assert r.provenance["grid"]["torques_nm"] == (3600.0, 4200.0)
    assert r.provenance["initial_state"] == "rest"
    json.dumps(r.to_dict(), allow_nan=False)
    with pytest.raises(ParameterError, match="strategy"):
        OptimisationRequest(template=template, grid=Grid((3600.0,), (93e3,)), strategy="greedy")


def test_every_strategy_keeps_the_margin_above_the_bisected_boundary() -> None:
    # the boundary sits exactly on grid points: with no margin min_change picks the cell
    # on the boundary (distance 0), which a driller cannot hold
    edge = {93e3: 3300.0, 86e3: 3300.0, 79e3: 3300.0}
    g = _free_everywhere_above(edge)
    b = _boundary(edge)
    on_edge = select("min_change", ctx(g, boundary=b, safety_margin=0.0)).recommendation
    assert on_edge is not None and on_edge.boundary_distance == 0.0
    margin = default_safety_margin(T)
    assert margin == pytest.approx(0.05 * 3900.0)  # 5 % of the grid's largest torque
    for name in ("min_change", "max_rop"):
        rec = select(name, ctx(g, boundary=b, safety_margin=margin)).recommendation
        assert rec is not None, name
        assert rec.cell.value - edge[rec.cell.wob_n] >= margin
        assert rec.safety_margin == margin and f"safety margin of {margin:g} N m" in rec.note
    rec = select("min_change", ctx(g, boundary=b, safety_margin=margin)).recommendation
    assert rec.cell.key == (3600.0, 93e3)
    # a margin no cell can keep leaves no answer, and says why
    sel = select("min_change", ctx(g, boundary=b, safety_margin=700.0))
    assert sel.recommendation is None and "700 N m safety margin" in sel.reason


def test_the_default_margin_is_physical_so_a_two_value_grid_can_recommend() -> None:
    # two torques, 300 N m apart, the boundary bisected between them: the first smooth cell
    # is always less than one grid step above it, so a margin of one step never answered
    values, wobs = (3600.0, 3900.0), (93e3,)
    cells = (cell(3600.0, 93e3, "stick_slip", rop=0.3), cell(3900.0, 93e3, rop=1.2))
    template = SimulationCase(
        presets.wang2023_case_study(), presets.soft(), ConstantTorqueDrive(3600.0), 93e3, 300.0
    )
    g = SweepResult(template=template, grid=Grid(values, wobs), cells=cells,
                    solver=SolverOptions(), output=OutputOptions(sample_hz=0.0))  # fmt: skip
    margin = default_safety_margin(values)
    assert margin == pytest.approx(195.0)  # 5 % of 3900 N m, whatever the grid's spacing
    assert default_safety_margin((3600.0, 3700.0, 3800.0, 3900.0)) == margin
    for name in ("min_change", "max_rop", "paper"):
        # the boundary at 3650 N m: 250 N m below the smooth cell, more than the margin
        c = ctx(g, current=cells[0], boundary=_boundary({93e3: 3650.0}), safety_margin=margin)
        rec = select(name, c).recommendation
        assert rec is not None and rec.cell.key == (3900.0, 93e3), name
        # at 3800 N m it is 100 N m below: nothing qualifies, and the reason is the margin
        c = replace(c, boundary=_boundary({93e3: 3800.0}))
        sel = select(name, c)
        assert sel.recommendation is None
        assert "every smooth and robust cell within the limits (1) is within the 195 N m" \
            " safety margin of the boundary; try a finer grid" in sel.reason, sel.reason  # fmt: skip
    # a reason that is not the margin is left as it was
    sel = select("min_change", replace(c, safety_margin=0.0, target_rop_m_per_h=5.0))
    assert "ROP >= 5 m/h" in sel.reason and "finer grid" not in sel.reason


# -- the paper's rule (Wang et al. 2023, Section 4) ----------------------------------------


def test_paper_keeps_the_wob_and_takes_the_least_torque_raise_out_of_stick_slip() -> None:
    # a nearer free cell at a lower WOB (min_change's pick) and a bistable one at 93 kN
    g = grid(
        {
            (3300.0, 86e3): cell(3300.0, 86e3, rop=1.5),
            (3300.0, 93e3): cell(3300.0, 93e3, rop=1.6, robust=False),  # bistable
            (3600.0, 93e3): cell(3600.0, 93e3, rop=1.2),  # below the target
            (3900.0, 93e3): cell(3900.0, 93e3, rop=1.45),
        }
    )
    assert select("min_change", ctx(g)).recommendation.cell.key == (3300.0, 86e3)
    sel = select("paper", ctx(g, target_rop_m_per_h=1.40))
    rec = sel.recommendation
    assert rec is not None and rec.cell.key == (3900.0, 93e3)
    assert rec.strategy == "paper" and "Section 4" in rec.note
    # the paper's gain: steady ROP against the unoptimised run's peak (0.9 in grid())
    assert rec.rop_gain_vs_peak_pct == pytest.approx(100 * (1.45 / 0.9 - 1))
    # a bistable cell counts as stick-slip even when non-robust points are allowed
    loose = select("paper", ctx(g, target_rop_m_per_h=1.40, robust_only=False)).recommendation
    assert loose is not None and loose.cell.key == (3900.0, 93e3)
    # without a target the first free cell of the row, whatever its ROP
    assert select("paper", ctx(g)).recommendation.cell.key == (3600.0, 93e3)


def test_paper_says_why_when_no_cell_of_the_row_is_free() -> None:
    g = grid({(3300.0, 86e3): cell(3300.0, 86e3, rop=1.5)})
    sel = select("paper", ctx(g))
    assert sel.recommendation is None
    assert "current WOB (93 kN) kept" in sel.reason and "3 cells" in sel.reason


def test_paper_keeps_no_margin_by_default_but_an_explicit_one_applies() -> None:
    assert default_safety_margin(T, "paper") == 0.0
    assert default_safety_margin(T, "min_change") == pytest.approx(195.0)
    g = grid({(3300.0, 93e3): cell(3300.0, 93e3), (3900.0, 93e3): cell(3900.0, 93e3)})
    b = _boundary({w: 3250.0 for w in W})
    on_edge = select("paper", ctx(g, boundary=b)).recommendation
    assert on_edge is not None and on_edge.cell.key == (3300.0, 93e3)
    kept = select("paper", ctx(g, boundary=b, safety_margin=300.0)).recommendation
    assert kept is not None and kept.cell.key == (3900.0, 93e3)
