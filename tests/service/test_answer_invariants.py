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


# -- one language: every spelling of a value gives the same case, in every command ----------


def _parsed(*argv: str):
    from service.cli import build_parser
    from service.cli.spellings import respell

    return build_parser().parse_args(respell(list(argv)))


def _case(*args: str) -> SimulationCase:
    from service.cli.simulate_cmd import case_from_args

    return case_from_args(_parsed("simulate", *args))


VALUES = st.floats(0.5, 50.0).map(lambda v: round(v, 3))


@settings(max_examples=25, deadline=None)
@given(torque_knm=VALUES, wob_kn=st.floats(10.0, 150.0).map(lambda v: round(v, 2)),
       rpm=st.floats(20.0, 200.0).map(lambda v: round(v, 2)))  # fmt: skip
def test_every_spelling_of_a_value_is_the_same_case(torque_knm, wob_kn, rpm) -> None:
    from simcore.units import rpm_to_rad_s

    si = _case("--torque-nm", repr(torque_knm * 1e3), "--wob-n", repr(wob_kn * 1e3))
    driller = _case("--torque-knm", repr(torque_knm), "--wob-kn", repr(wob_kn))
    old = _case("--torque", repr(torque_knm * 1e3), "--wob", repr(wob_kn * 1e3))  # simulate's N m
    assert si.drive == driller.drive == old.drive and si.wob_n == driller.wob_n == old.wob_n
    a = _case("--speed-rpm", repr(rpm))
    b = _case("--speed-rad-s", repr(rpm_to_rad_s(rpm)))
    assert a.drive.speed_rad_s == pytest.approx(b.drive.speed_rad_s, rel=1e-15)
    # a WOB schedule as points in kN and as the API's object in N: one schedule
    points = _case("--wob-schedule", f"0:{wob_kn!r},5:{wob_kn / 2!r}", "--wob-unit", "kN")
    obj = json.dumps({"times_s": [0, 5], "values": [wob_kn * 1e3, wob_kn * 1e3 / 2]})
    assert points.wob_schedule == _case("--wob-schedule", obj).wob_schedule


def test_string_and_formation_take_a_name_or_the_apis_object_and_the_old_options_agree() -> None:
    formation = json.dumps({"name": "fz", "mu_c": 0.5, "mu_s": 0.6})
    new = _case("--string", "wang2023", "--formation", formation)
    old = _case("--preset", "wang2023", "--formation-json", formation)
    assert new.string == old.string and new.formation == old.formation
    assert new.formation.name == "fz"


def test_submit_and_optimise_read_one_grid_the_same_way() -> None:
    from service.cli.optimise_cmd import request_from_args
    from service.cli.server_cmd import _body

    grid = ["--torque-knm", "9:10:0.5", "--wob-kn", "97,90"]
    request = request_from_args(_parsed("optimise", "--formation", "soft", *grid))
    body = _body(_parsed("submit", "optimise", "--formation", "soft", *grid))
    assert tuple(body["torque_nm"]) == request.grid.values == (9000.0, 9500.0, 10000.0)
    assert tuple(body["wob_n"]) == request.grid.wobs_n == (97000.0, 90000.0)
    # a simulation's WOB schedule reaches the API in SI, read as `simulate` reads it
    sim = _body(_parsed("submit", "simulate", "--wob-kn", "97", "--wob-schedule", "0:97,10:90"))
    assert sim["wob_n"] == 97000.0
    assert sim["wob_schedule"] == {"times_s": [0.0, 10.0], "values": [97000.0, 90000.0]}


def test_an_old_spelling_warns_naming_the_new_one_and_two_spellings_of_one_option_clash() -> None:
    from service.cli.spellings import RENAMED, SpellingClash, respell

    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        assert respell(["optimise", "--torque=9:10:1", "--wob", "97"]) == [
            "optimise", "--torque-knm=9:10:1", "--wob-kn", "97"]  # fmt: skip
    assert "--torque is deprecated; write --torque-knm (read in kN m)" in err.getvalue()
    assert "--wob is deprecated; write --wob-kn (read in kN)" in err.getvalue()
    # every new spelling is an option of its command, so an old one never leads nowhere
    from service.cli import build_parser

    sub = next(a for a in build_parser()._actions if a.__class__.__name__ == "_SubParsersAction")
    for command, table in RENAMED.items():
        flags = {f for a in sub.choices[command]._actions for f in a.option_strings}
        assert set(table.values()) <= flags, command
        assert not set(table) & flags, command  # and the old ones are not options any more
    with pytest.raises(SpellingClash, match="--preset and --string both give --string"):
        respell(["simulate", "--preset", "wang2023", "--string", "wang2023"])
