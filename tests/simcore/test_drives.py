"""Drives as rigs have them, and schedules, against closed forms on a two-inertia rig.

* an imposed speed: in steady slip the motor's reaction torque is the bit's friction at that
  speed, ``R_b W mu(w) + c_b w`` (the link carries it, nothing else loads the drive);
* a motor line ``T_stall (1 - w / w_nl)`` against Coulomb friction ``R_b W mu_s + c_b w``: the
  steady speed is ``(T_stall - R_b W mu_s) / (T_stall / w_nl + c_r + c_b)``; past the no-load
  speed the motor brakes, on the same line;
* a PI loop's lower torque limit holds, and a negative one lets the drive brake;
* a set-point step is reached, and its time is the end of an integration interval;
* a WOB step changes the steady bit torque by ``R_b mu(w) dW`` exactly, and a WOB step down
  under a stuck bit breaks it away at the step's time.

Every case runs on the three paths (explicit kernel, implicit SDIRK, scipy reference).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from simcore import InitialState, OutputOptions, SimulationCase, SolverOptions, simulate
from simcore.errors import ParameterError
from simcore.spec.drive import ImposedSpeedDrive, MotorLineDrive, SpeedControlledDrive
from simcore.spec.schedule import Schedule
from tests.simcore.drive_cases import (
    C_B,
    COULOMB,
    GAMMA,
    MU_C,
    MU_S,
    R_B,
    WOB,
    imposed,
    motor,
    pi_step_down,
    rig,
    speed_ramp,
    wob_drop_in_stick,
    wob_step,
)

TIGHT = SolverOptions(rtol=1e-10, atol=1e-12)
OUT = OutputOptions(sample_hz=10.0)
PATHS = ("kernel", "implicit", "reference")


def mu(w: float) -> float:
    return MU_C + (MU_S - MU_C) * math.exp(-GAMMA * w)


def run(case: SimulationCase, method: str):
    r = simulate(case, solver=TIGHT, output=OUT, method=method)
    assert r.status.ok, r.message
    assert r.series is not None
    return r


def at(r, t: float) -> int:
    i = int(np.argmin(np.abs(r.series.t_s - t)))
    assert r.series.t_s[i] == pytest.approx(t, abs=1e-12)
    return i


@pytest.mark.parametrize("method", PATHS)
def test_imposed_speed_reaction_is_the_steady_friction_torque(method: str) -> None:
    r = run(imposed(5.0), method)
    s = r.series
    np.testing.assert_array_equal(s.speed_rad_s[:, 0], 5.0)  # prescribed, at every sample
    steady = R_B * WOB * mu(5.0) + C_B * 5.0
    assert s.drive_torque_nm[-1] == pytest.approx(steady, rel=1e-7)
    assert s.speed_rad_s[-1, 1] == pytest.approx(5.0, rel=1e-7)


@pytest.mark.parametrize("method", PATHS)
def test_motor_line_steady_speed_solves_the_line_against_friction(method: str) -> None:
    stall, no_load = 20.0, 8.0
    r = run(motor(stall, no_load), method)
    w = (stall - R_B * WOB * MU_S) / (stall / no_load + 0.0 + C_B)  # c_r = 0: 4 rad/s
    assert r.series.speed_rad_s[-1] == pytest.approx([w, w], rel=1e-7)
    assert r.series.drive_torque_nm[-1] == pytest.approx(stall * (1 - w / no_load), rel=1e-7)


@pytest.mark.parametrize("method", PATHS)
def test_past_no_load_speed_the_motor_brakes_on_its_line(method: str) -> None:
    stall, no_load, start = 20.0, 8.0, 12.0
    string = rig()
    spin = InitialState.steady_rotation(string, start, 0.0)  # off bottom, above no-load speed
    case = SimulationCase(string, COULOMB, MotorLineDrive(stall, no_load), 0.0, 30.0, initial=spin)
    r = run(case, method)
    assert r.series.drive_torque_nm[0] == pytest.approx(stall * (1 - start / no_load))  # -10
    w = stall / (stall / no_load + C_B)  # the line against the bit damper alone
    assert r.series.speed_rad_s[-1, 1] == pytest.approx(w, rel=1e-6)


@pytest.mark.parametrize("method", PATHS)
def test_the_lower_torque_limit_holds_and_a_negative_one_brakes(method: str) -> None:
    held = run(pi_step_down(0.0), method)
    braked = run(pi_step_down(-3.0), method)
    assert held.series.drive_torque_nm.min() == 0.0  # saturated at the limit, never below
    assert braked.series.drive_torque_nm.min() == -3.0
    for r in (held, braked):
        assert r.series.speed_rad_s[-1, 0] == pytest.approx(2.0, abs=2e-3)

    def settle_time(r) -> float:
        t, w = r.series.t_s, r.series.speed_rad_s[:, 0]
        late = (t > 10.0) & (np.abs(w - 2.0) > 0.2)
        return float(t[late].max())

    assert settle_time(braked) < settle_time(held)  # braking reaches the new set point sooner


def test_the_default_lower_limit_is_zero_and_leaves_records_as_they_were() -> None:
    d = SpeedControlledDrive(3.0)
    assert d.torque_lower_limit_nm == 0.0
    assert "torque_lower_limit_nm" not in d.to_dict() and "schedule" not in d.to_dict()
    assert d.describe() == "speed control 3 rad/s (PI, limit 30000 N m)"
    assert (
        SpeedControlledDrive(3.0, torque_lower_limit_nm=-1e3).to_dict()["torque_lower_limit_nm"]
        == -1e3
    )


@pytest.mark.parametrize("method", PATHS)
def test_a_set_point_step_is_reached_and_its_time_ends_an_interval(method: str) -> None:
    r = run(pi_step_down(-3.0), method)
    assert 10.0 in r.segments["t_end"] and 10.0 in r.segments["t_start"]  # exactly, not near
    i = at(r, 9.9)
    assert r.series.speed_rad_s[i, 0] == pytest.approx(6.0, abs=1e-3)  # the old set point


@pytest.mark.parametrize("method", PATHS)
def test_an_imposed_speed_follows_its_ramp_and_step_exactly(method: str) -> None:
    r = run(speed_ramp(), method)
    t, w0 = r.series.t_s, r.series.speed_rad_s[:, 0]
    want = np.interp(t, [0, 5, 8, 12, 20], [3, 3, 6, 6, 6])
    want[t >= 12.0] = 4.0  # the step: right-continuous, 4 from 12 s on
    np.testing.assert_allclose(w0, want, rtol=0, atol=1e-9)
    for b in (5.0, 8.0, 12.0):
        assert b in r.segments["t_end"]
    # during the ramp the reaction carries the drive's inertia times the ramp's rate
    i = at(r, 7.0)
    twist = r.series.link_torque_nm[i, 0]
    assert r.series.drive_torque_nm[i] == pytest.approx(0.5 * 1.0 + twist, rel=1e-12)


@pytest.mark.parametrize("method", PATHS)
def test_a_wob_step_changes_the_steady_bit_torque_by_mu_r_dw(method: str) -> None:
    r = run(wob_step(), method)
    before, after = at(r, 9.9), at(r, 19.9)
    torque = r.series.bit_friction_torque_nm
    jump = torque[before] - torque[after]  # friction opposes rotation: it grows more negative
    assert jump == pytest.approx(R_B * mu(5.0) * 200.0, rel=1e-7)
    assert r.series.drive_torque_nm[after] - r.series.drive_torque_nm[before] == pytest.approx(
        R_B * mu(5.0) * 200.0, rel=1e-7
    )


@pytest.mark.parametrize("method", PATHS)
def test_a_wob_step_down_breaks_a_stuck_bit_away_at_the_step(method: str) -> None:
    r = run(wob_drop_in_stick(), method)
    slips = [e.t_s for e in r.events if e.kind == "slip"]
    assert slips[0] == 5.0  # the breakpoint itself, not a located crossing near it


def test_kernel_implicit_and_reference_agree_on_the_schedules() -> None:
    for make in (speed_ramp, wob_step, wob_drop_in_stick, lambda: pi_step_down(-3.0)):
        case = make()
        k, i, ref = (run(case, m) for m in PATHS)
        for other, tol in ((k, 1e-7), (i, 1e-5)):
            assert [e.kind for e in other.events] == [e.kind for e in ref.events]
            np.testing.assert_allclose(
                [e.t_s for e in other.events], [e.t_s for e in ref.events], atol=1e-6
            )
            scale = float(np.abs(ref.series.drive_torque_nm).max())
            err = np.abs(other.series.drive_torque_nm - ref.series.drive_torque_nm).max()
            assert err <= tol * scale, (make, other.solver.method, err / scale)


@pytest.mark.parametrize(
    ("times", "values", "field", "named"),
    [
        ((10.0, 5.0), (3.0, 4.0), "drive.speed_rad_s", "drive.schedule.times_s[1]"),
        ((1.0, 1.0, 1.0), (3.0, 4.0, 5.0), "drive.speed_rad_s", "drive.schedule.times_s[2]"),
        ((1.0,), (500.0,), "drive.speed_rad_s", "drive.schedule.values[0]"),
        ((1.0,), (-5.0,), "wob_n", "wob_schedule.values[0]"),
        ((-1.0,), (5.0,), "wob_n", "wob_schedule.times_s[0]"),
        ((1.0, 2.0), (5.0,), "wob_n", "wob_schedule.values"),
        ((), (), "wob_n", "wob_schedule.times_s"),
        ((math.nan,), (5.0,), "wob_n", "wob_schedule.times_s[0]"),
    ],
)
def test_a_bad_schedule_is_refused_naming_the_point(times, values, field, named) -> None:
    with pytest.raises(ParameterError) as err:
        Schedule(times, values, field)
    assert err.value.field == named


def test_a_schedule_is_frozen_and_its_rule_is_right_continuous() -> None:
    s = Schedule((1.0, 3.0, 3.0), (2.0, 6.0, 1.0), "drive.speed_rad_s")
    with pytest.raises(AttributeError):
        s.times_s = (0.0,)  # type: ignore[misc]
    assert s.value_at(np.array([0.0, 1.0, 2.0, 3.0, 9.0]), 5.0).tolist() == [5, 2, 4, 1, 1]
    assert s.piece(2.0, 5.0) == (4.0, 2.0)
    steps = Schedule.steps("wob_n", (10.0, 700.0), (20.0, 400.0), start=500.0)
    assert steps.value_at(np.array([9.9, 10.0, 19.9, 20.0]), 500.0).tolist() == [500, 700, 700, 400]


def test_bad_drive_settings_name_the_field() -> None:
    with pytest.raises(ParameterError, match="torque_lower_limit_nm"):
        SpeedControlledDrive(3.0, torque_limit_nm=100.0, torque_lower_limit_nm=100.0)
    with pytest.raises(ParameterError, match="stall_torque_nm"):
        MotorLineDrive(-1.0, 8.0)
    with pytest.raises(ParameterError, match="drive.speed_rad_s"):
        ImposedSpeedDrive(0.0)


@pytest.mark.parametrize(
    "make", [wob_step, lambda: pi_step_down(-3.0), motor, lambda: imposed(5.0), speed_ramp]
)
def test_the_energy_balance_closes_under_schedules_and_the_new_drives(make) -> None:
    """Drive work (the reaction's, for an imposed speed) = kinetic + elastic change +
    damper and friction losses, to solver tolerance: the schedules' time dependence and the
    reaction torque enter the audit as they enter the motion, and a step of an imposed
    speed is work done at once (J0 (w1^2 - w0^2) / 2)."""
    r = simulate(
        make(),
        solver=SolverOptions(rtol=1e-9, atol=1e-11, energy_audit=True),
        output=OutputOptions(sample_hz=0.0),
        method="reference",
    )
    e = r.energy
    assert e is not None and r.status.ok
    assert abs(e.residual_j) < 1e-6 * abs(e.drive_work_j), e


def test_the_band_law_refuses_a_schedule_naming_the_option() -> None:
    with pytest.raises(ParameterError) as err:
        simulate(wob_step(), solver=SolverOptions(friction="karnopp_band"))
    assert err.value.field == "solver.friction"
