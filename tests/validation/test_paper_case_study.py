"""The paper's case study (Wang et al. 2023, Section 4, Figs. 13-15): what the product reproduces.

Against the published numbers (simcore.spec.presets.PAPER_OPTIMA, typed from the paper):

- the optimised steady states at the paper's points: bit speed 5.6 rad/s, ROP 1.45 / 0.57 /
  0.16 m/h, each within half a unit of the last digit the paper prints;
- the paper's rule (``strategy="paper"``: the WOB kept, the least torque raise out of
  stick-slip, bistable cells counted as stick-slip, the paper's ROP target compared as its
  tables print it, no margin) on the paper's grids chooses the paper's points: 4.2, 6.2 and
  7.2 kN m at 93 kN.

With Table 1's damping the unoptimised peaks and the transient after the change are not the
paper's; with the link damping at 11 % of Table 1's (``wang2023_case_study_light``) the peaks
are, the transient's length is not. Both are asserted below; docs/validation.md has the runs.
"""

from __future__ import annotations

import pytest

from simcore import (
    ConstantTorqueDrive,
    InitialState,
    OutputOptions,
    SimulationCase,
    case_study,
    optimise,
    presets,
    simulate,
)
from simcore.spec.presets import PAPER_OPTIMA

STUDIES = {s.name: s for s in case_study()}


@pytest.mark.parametrize("name", sorted(PAPER_OPTIMA))
def test_the_optimised_steady_state_is_the_papers(name: str) -> None:
    study, paper = STUDIES[name], PAPER_OPTIMA[name]
    torque, wob = paper.choice
    t = study.template
    case = SimulationCase(t.string, t.formation, ConstantTorqueDrive(torque), wob, 300.0)
    s = simulate(case, output=OutputOptions(sample_hz=0.0)).summary
    assert s.regime == "smooth"
    assert s.bit_speed_mean_rad_s == pytest.approx(paper.steady_bit_speed_rad_s, abs=0.05)
    assert s.rop_mean_m_per_h == pytest.approx(paper.steady_rop_m_per_h, abs=0.005)


@pytest.mark.parametrize("name", sorted(PAPER_OPTIMA))
def test_the_papers_rule_on_its_grid_chooses_its_point(name: str) -> None:
    study, paper = STUDIES[name], PAPER_OPTIMA[name]
    r = optimise(
        study.template,
        study.grid,
        strategy="paper",
        target_rop_m_per_h=paper.target_floor_m_per_h,
        workers=1,
    )
    assert (r.current.value, r.current.wob_n) == paper.current
    assert r.current.regime == "stick_slip"
    rec = r.recommendation
    assert rec is not None, r.reason
    assert (rec.value, rec.wob_n) == paper.choice
    assert rec.safety_margin == 0.0 and rec.robust is True
    # met as the paper prints it (medium-hard: 0.567 m/h prints as its 0.57)
    assert round(rec.cell.rop_mean_m_per_h, paper.target_decimals) >= paper.target_rop_m_per_h


# -- the time histories of Figs. 13-15 ------------------------------------------------------


def _unoptimised_then_changed(name: str, string):
    """300 s from rest at the paper's unoptimised torque, then its optimised torque from the
    state reached (the change of Figs. 13-15), 300 s more."""
    study, paper = STUDIES[name], PAPER_OPTIMA[name]
    f = study.template.formation
    out = OutputOptions(sample_hz=20.0)
    (t0, wob), (t1, _) = paper.current, paper.choice
    before = simulate(SimulationCase(string, f, ConstantTorqueDrive(t0), wob, 300.0), output=out)
    end = before.final
    start = InitialState(end.angle_rad, end.speed_rad_s, end.drive_state, "after the change")
    after = simulate(
        SimulationCase(string, f, ConstantTorqueDrive(t1), wob, 300.0, initial=start), output=out
    )
    return before, after


def _stick_slip_after_change_s(after) -> float:
    t, bit = after.series.t_s, after.series.speed_rad_s[:, -1]
    stuck = bit < 0.01
    return float(t[stuck].max()) if stuck.any() else 0.0


@pytest.mark.parametrize("name", sorted(PAPER_OPTIMA))
def test_table_1_damping_does_not_give_the_papers_time_histories(name: str) -> None:
    """With Table 1's damping the stick-slip cycle peaks a quarter lower than the paper's
    figures, and the change ends it within 2 s (the paper: 105-125 s). Recorded, not hidden:
    if this starts failing, the model changed and docs/validation.md must be revisited."""
    paper = PAPER_OPTIMA[name]
    before, after = _unoptimised_then_changed(name, presets.wang2023_case_study())
    assert before.summary.bit_speed_max_rad_s < 0.8 * paper.current_bit_speed_peak_rad_s
    assert _stick_slip_after_change_s(after) < 0.05 * paper.transient_s


@pytest.mark.parametrize("name", sorted(PAPER_OPTIMA))
def test_light_link_damping_reproduces_the_papers_time_histories(name: str) -> None:
    """``wang2023_case_study_light`` (link damping 11 % of Table 1's): the unoptimised cycle's
    peaks within 5 % of the paper's, the bit's peak after the change within 10 %, stick-slip
    going on after the change and ending (its length is not the paper's: docs/validation.md),
    and the same steady state and the paper's gain within 5 points."""
    paper = PAPER_OPTIMA[name]
    before, after = _unoptimised_then_changed(name, presets.wang2023_case_study_light())
    s = before.summary
    assert s.regime == "stick_slip"
    assert s.bit_speed_max_rad_s == pytest.approx(paper.current_bit_speed_peak_rad_s, rel=0.05)
    assert s.rop_peak_m_per_h == pytest.approx(paper.current_rop_peak_m_per_h, rel=0.05)
    bit_after = after.series.speed_rad_s[:, -1]
    assert bit_after.max() == pytest.approx(paper.transient_bit_speed_peak_rad_s, rel=0.10)
    lasted = _stick_slip_after_change_s(after)
    assert 0.25 * paper.transient_s < lasted < 300.0
    a = after.summary
    assert a.regime == "smooth"
    assert a.bit_speed_mean_rad_s == pytest.approx(paper.steady_bit_speed_rad_s, abs=0.05)
    gain = 100.0 * (a.rop_mean_m_per_h / s.rop_peak_m_per_h - 1.0)
    assert gain == pytest.approx(paper.rop_gain_pct, abs=5.0)
