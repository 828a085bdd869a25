"""Contracts of the public API that once did not hold (each test names the old bug)."""

from __future__ import annotations

import math
from dataclasses import replace

import pytest

from service.cli.simulate_cmd import format_summary
from simcore import (
    Bit,
    ConstantTorqueDrive,
    OutputOptions,
    ParameterError,
    SolverOptions,
    Status,
    base_case,
    presets,
    simulate,
    steady_rotations,
)
from simcore.physics.steady import rotation_threshold_nm

NO_SERIES = OutputOptions(sample_hz=0.0)


@pytest.mark.parametrize("friction", ["hybrid", "karnopp_band"])
def test_max_steps_holds_on_every_path(method: str, friction: str) -> None:
    """Bugs fixed: the Karnopp-band path ignored max_steps and ran to the end; the reference
    path checked it only between intervals of constant mode (an interval overshot it)."""
    solver = SolverOptions(friction=friction, max_steps=25)  # type: ignore[arg-type]
    r = simulate(base_case(duration_s=20.0), solver=solver, output=NO_SERIES, method=method)
    assert r.status is Status.MAX_STEPS and "25 steps" in r.message
    assert r.solver.steps == 26  # every path stops after the step that exceeds the limit


def test_max_steps_holds_within_one_interval_of_the_reference_path() -> None:
    # the base case from rest: 3 s of one stick, a single interval of more than 16 steps
    full = simulate(base_case(duration_s=3.0), output=NO_SERIES, method="reference")
    assert full.status is Status.SUCCESS and full.events == () and full.solver.steps > 16
    for limit in (5, 15):
        r = simulate(base_case(duration_s=3.0), solver=SolverOptions(max_steps=limit),
                     output=NO_SERIES, method="reference")  # fmt: skip
        assert r.status is Status.MAX_STEPS and r.solver.steps == limit + 1
        assert r.solver.rhs_evaluations < full.solver.rhs_evaluations


def test_a_failed_run_prints_no_regime() -> None:
    """Bug fixed: the CLI printed 'regime stick_slip' for a run that stopped at max_steps."""
    failed = simulate(
        base_case(duration_s=20.0), solver=SolverOptions(max_steps=25), output=NO_SERIES
    )
    text = format_summary(failed)
    assert "regime               none: the run failed" in text
    assert failed.summary.regime not in text.split("regime", 1)[1].splitlines()[0]
    # a run that succeeded prints its regime (2 s of the base case: the bit never breaks
    # away, so stuck by the one regime rule, metrics.agreeing)
    done = simulate(base_case(duration_s=2.0), output=NO_SERIES)
    ok = format_summary(done)
    assert done.summary.regime == "stuck"
    assert "regime               stuck" in ok and "the run failed" not in ok


def test_steady_finds_the_undamped_steady_rotation() -> None:
    """Bug fixed: with no viscous term at drive and bit, steady_rotations returned nothing.

    Undamped, the steady balance is ``T_m = R_b W mu(w)``; with ``T_m`` halfway between
    ``R_b W mu_c`` and ``R_b W mu_s`` the Stribeck term is half its drop, so by hand
    ``exp(-gamma w) = 1/2``, ``w = ln 2 / gamma``.
    """
    s = presets.wang2023()
    undamped = replace(s, drive_damping_nms_per_rad=0.0).with_bit(
        Bit(radius_m=s.bit.radius_m, damping_nms_per_rad=0.0)
    )
    f, wob = presets.wang2023_base(), 97_347.0
    normal = s.bit.radius_m * wob
    torque = normal * (f.mu_c + 0.5 * (f.mu_s - f.mu_c))
    (rot,) = steady_rotations(undamped, f, wob, ConstantTorqueDrive(torque))
    assert rot.speed_rad_s == pytest.approx(math.log(2.0) / f.curve.gamma_s_per_rad, rel=1e-12)
    assert rot.link_torque_nm == pytest.approx(torque, rel=1e-12)
    # outside (R_b W mu_c, R_b W mu_s) there is none; the threshold is the infimum R_b W mu_c
    assert steady_rotations(undamped, f, wob, ConstantTorqueDrive(0.99 * normal * f.mu_c)) == ()
    assert steady_rotations(undamped, f, wob, ConstantTorqueDrive(1.01 * normal * f.mu_s)) == ()
    assert rotation_threshold_nm(undamped, f, wob) == pytest.approx(normal * f.mu_c, rel=1e-12)


@pytest.mark.parametrize(
    ("make", "field"),
    [
        (lambda: SolverOptions(max_steps="many"), "solver.max_steps"),  # type: ignore[arg-type]
        (lambda: SolverOptions(max_steps=2.5), "solver.max_steps"),  # type: ignore[arg-type]
        (lambda: SolverOptions(rtol="1e-6"), "solver.rtol"),  # type: ignore[arg-type]
        (lambda: SolverOptions(energy_audit="yes"), "solver.energy_audit"),  # type: ignore[arg-type]
        (lambda: OutputOptions(sample_hz="50"), "sample_hz"),  # type: ignore[arg-type]
        (lambda: replace(base_case(), wob_n="9e4"), "wob_n"),
    ],
)
def test_a_non_numeric_option_names_its_field(make, field) -> None:
    """Bug fixed: SolverOptions(max_steps='many') raised a bare ValueError from int()."""
    with pytest.raises(ParameterError) as err:
        make()
    assert err.value.field == field
