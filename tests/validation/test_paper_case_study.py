"""The paper's case study (Wang et al. 2023, Section 4, Figs. 13-15): what the product reproduces.

Against the published numbers (simcore.spec.presets.PAPER_OPTIMA, typed from the paper):

- the optimised steady states at the paper's points: bit speed 5.6 rad/s, ROP 1.45 / 0.57 /
  0.16 m/h, each within half a unit of the last digit the paper prints;
- the paper's rule (``strategy="paper"``: the WOB kept, the least torque raise out of
  stick-slip, bistable cells counted as stick-slip, the paper's ROP target compared as its
  tables print it, no margin) on the paper's grids chooses the paper's points: 4.2, 6.2 and
  7.2 kN m at 93 kN.

What it does not reproduce (the unoptimised peaks and the 105-125 s transients after the
change) is recorded with the runs that show it in docs/validation.md; no test pretends to.
"""

from __future__ import annotations

import pytest

from simcore import (
    ConstantTorqueDrive,
    OutputOptions,
    SimulationCase,
    case_study,
    optimise,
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
