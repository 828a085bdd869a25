"""``stickslip simulate`` drive options: the four drives, two-sided limits and schedules, in
drillers' units converted by simcore.units, and errors naming the option."""

from __future__ import annotations

import json

import pytest

from service.cli import build_parser
from service.cli.simulate_cmd import case_from_args
from simcore.errors import ParameterError
from simcore.spec.drive import ImposedSpeedDrive, MotorLineDrive, SpeedControlledDrive
from simcore.spec.schedule import Schedule
from simcore.units import RAD_S_PER_RPM, kn_to_n
from tests.service.helpers import rig, stickslip


def case(*opts: str):
    return case_from_args(build_parser().parse_args(rig(*opts)))


def test_imposed_speed_in_rpm_with_a_schedule_in_rpm() -> None:
    c = case("--drive", "imposed_speed", "--speed-rpm", "60",
             "--set-point-schedule", "10:60,20:90,20:30")  # fmt: skip
    assert c.drive == ImposedSpeedDrive(
        60 * RAD_S_PER_RPM,
        schedule=Schedule((10.0, 20.0, 20.0), (60 * RAD_S_PER_RPM, 90 * RAD_S_PER_RPM,
                          30 * RAD_S_PER_RPM), "drive.speed_rad_s"),
    )  # fmt: skip


def test_motor_line_and_pi_limits_in_kn_m_equal_the_si_options() -> None:
    assert case("--stall-torque-knm", "0.02", "--no-load-speed-rpm", "60").drive == (
        MotorLineDrive(20.0, 60 * RAD_S_PER_RPM)
    )
    si = case("--speed-rad-s", "3", "--torque-limit-nm", "12", "--torque-lower-limit-nm", "-4")
    kn = case(
        "--speed-rad-s", "3", "--torque-limit-knm", "0.012", "--torque-lower-limit-knm", "-0.004"
    )
    assert (
        si.drive
        == kn.drive
        == SpeedControlledDrive(3.0, torque_limit_nm=12.0, torque_lower_limit_nm=-4.0)
    )


def test_a_wob_schedule_takes_the_unit_of_the_wob_option_or_its_own() -> None:
    a = case("--wob-schedule", "5:500,5:700").wob_schedule
    assert a == Schedule((5.0, 5.0), (500.0, 700.0), "wob_n")
    b = case_from_args(build_parser().parse_args(
        ["simulate", "--wob-kn", "90", "--wob-schedule", "30:90,60:120"])).wob_schedule  # fmt: skip
    assert b == Schedule((30.0, 60.0), (kn_to_n(90), kn_to_n(120)), "wob_n")
    c = case("--wob-schedule", "5:1", "--wob-unit", "klbf").wob_schedule
    assert c is not None and c.values[0] == pytest.approx(4448.2216152605)


@pytest.mark.parametrize(
    ("opts", "field"),
    [
        (("--torque-nm", "5", "--kp", "1"), "kp_nms_per_rad"),
        (("--drive", "imposed_speed"), "speed"),
        (("--drive", "motor_line", "--stall-torque-nm", "20"), "no_load_speed"),
        (("--speed-rad-s", "3", "--stall-torque-nm", "20"), "speed"),  # a motor line has no set speed
        (("--speed-rad-s", "3", "--set-point-schedule", "5:1:2"), "set_point_schedule[0]"),
        (("--speed-rad-s", "3", "--set-point-schedule", "5:3,1:4"), "drive.schedule.times_s[1]"),
        (("--speed-rad-s", "3", "--set-point-schedule", "5:3", "--set-point-unit", "kN"),
         "set_point_unit.unit"),
        (("--wob-unit", "kN"), "wob_unit"),
        (("--speed-rad-s", "3", "--torque-limit-nm", "5", "--torque-lower-limit-nm", "6"),
         "drive.torque_lower_limit_nm"),
    ],
)  # fmt: skip
def test_a_bad_option_is_an_error_naming_it(opts, field) -> None:
    with pytest.raises(ParameterError) as err:
        case(*opts)
    assert err.value.field == field


def test_the_cli_runs_a_scheduled_imposed_speed_and_prints_its_drive() -> None:
    out = stickslip(*rig("--drive", "imposed_speed", "--speed-rad-s", "5", "--set-point-schedule",
                         "2:5,2:6", "--wob-schedule", "3:500,3:600", "--duration", "4", "--json"))  # fmt: skip
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert data["drive"] == {"kind": "imposed_speed", "speed_rad_s": 5.0,
                             "schedule": {"times_s": [2.0, 2.0], "values": [5.0, 6.0]}}  # fmt: skip
    assert data["wob_schedule"] == {"times_s": [3.0, 3.0], "values": [500.0, 600.0]}
    text = stickslip(
        *rig("--stall-torque-nm", "20", "--no-load-speed-rpm", "60", "--duration", "2")
    )
    assert text.returncode == 0, text.stderr
    assert "motor line (stall 0.02 kN m, no load 60 r/min)" in text.stdout
