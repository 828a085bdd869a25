"""Every answer agrees with itself: invariants over many random short simulations.

A regime is read beside its figures and events, so none may contradict them: ``smooth``
with a stick fraction of 1, ``stick_slip`` with no break-away, a period without stick-slip
or a first slip without a slip event. The JSON of ``stickslip simulate`` has one place per
figure (the run's own at the top level; no second bit summary under ``figures``), and a WOB
schedule that starts after the run's end is warned about.
"""

from __future__ import annotations

import contextlib
import io
import json

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from service.advice import case_warnings
from service.cli import main
from simcore import ConstantTorqueDrive, SimulationCase, SpeedControlledDrive, presets, simulate

FORMATIONS = ("wang2023_base", "soft", "medium_hard", "hard")


@st.composite
def cases(draw: st.DrawFn) -> SimulationCase:
    formation = presets.formation_preset(draw(st.sampled_from(FORMATIONS)))
    string = presets.string_preset(presets.default_string_for(formation.name))
    if draw(st.booleans()):
        drive = ConstantTorqueDrive(draw(st.floats(1.0, 20_000.0)))
    else:
        drive = SpeedControlledDrive(speed_rad_s=draw(st.floats(0.1, 20.0)))
    return SimulationCase(
        string=string,
        formation=formation,
        drive=drive,
        wob_n=draw(st.floats(0.0, 150_000.0)),
        duration_s=draw(st.floats(0.5, 12.0)),
    )


@pytest.mark.slow
@settings(max_examples=25, deadline=None)
@given(case=cases())
def test_the_regime_agrees_with_the_figures_and_events(case: SimulationCase) -> None:
    r = simulate(case)
    s = r.summary
    slips = [e for e in r.events if e.kind == "slip"]
    assert s.n_events == len(r.events)
    assert (s.first_slip_s is None) == (not slips)
    if s.regime == "smooth":
        assert s.stick_fraction is not None and s.stick_fraction < 1.0, s
    if s.regime == "stick_slip":
        assert slips, s  # a bit that never broke away is stuck
    if s.period_s is not None:
        assert s.regime == "stick_slip"
    if s.bit_speed_max_rad_s == 0.0:
        assert s.regime == "stuck"


def _simulate_json(*args: str) -> tuple[dict, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(["simulate", "--json", *args])
    assert code == 0, err.getvalue()
    return json.loads(out.getvalue()), err.getvalue()


def test_the_json_has_one_place_per_figure_and_the_issue_cases_agree() -> None:
    data, _ = _simulate_json("--formation", "soft", "--torque", "4.2", "--wob", "93",
                             "--duration", "5")  # fmt: skip
    assert data["regime"] == "stuck" and data["stick_fraction"] == 1.0
    assert "bit" not in data["figures"]
    assert any("4.2 N m is implausibly small" in w for w in data["warnings"])
    assert any("93 N is implausibly small" in w for w in data["warnings"])
    data, _ = _simulate_json("--speed-rpm", "6.28", "--duration", "10")
    assert data["n_events"] == 0 and data["regime"] == "stuck"


def test_a_wob_schedule_after_the_run_is_warned() -> None:
    _, err = _simulate_json("--duration", "3", "--wob-schedule", "150:50000")
    assert "wob_schedule starts at 150 s, after the run ends at 3 s" in err
    case = SimulationCase(
        string=presets.string_preset("wang2023"),
        formation=presets.formation_preset("wang2023_base"),
        drive=ConstantTorqueDrive(9400.0),
        wob_n=97_347.0,
        duration_s=100.0,
    )
    assert case_warnings(case) == []  # the paper's base case is as meant
