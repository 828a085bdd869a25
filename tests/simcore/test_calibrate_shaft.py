"""The shaft's equation of motion and the torque sensor's place, and the calibration's stick
threshold: against a simulated rig whose values are known (closed form: the equation is
exact on a noiseless record, so what it returns is the model's own stiffness, damping and
bit inertia), and against ``measure``'s threshold rule."""

from __future__ import annotations

import numpy as np
import pytest

from simcore import OutputOptions, simulate
from simcore.results.threshold import STICK_THRESHOLD_RAD_S, stick_threshold
from simcore.studies.calibrate import CalibrationOptions, calibration_threshold
from simcore.studies.calibrate_equations import linear_fit
from simcore.studies.calibrate_sensor import measured_from_run
from simcore.studies.lab_rig import measure, rig_case

SHAFT = ("stiffness", "link_damping", "bit_inertia")
WINDOW = (6.0, 10.0)


def _record(sensor: str):  # noqa: ANN202
    case = rig_case(duration_s=WINDOW[1])
    run = simulate(case, output=OutputOptions(sample_hz=1000.0))
    return case, measured_from_run(run, sensor).window(*WINDOW)


def test_a_torque_read_at_the_contact_gives_stiffness_damping_and_bit_inertia() -> None:
    case, series = _record("at_contact")
    fit = linear_fit(case, series, SHAFT, STICK_THRESHOLD_RAD_S, None, sensor="at_contact",
                     equations=("shaft",))  # fmt: skip
    assert fit.values["stiffness"] == pytest.approx(10.0, rel=0.01)
    assert fit.values["bit_inertia"] == pytest.approx(0.1, rel=0.01)
    assert fit.values["link_damping"] == pytest.approx(0.05, abs=0.01)
    assert fit.equation == dict.fromkeys(SHAFT, "shaft")


def test_a_torque_read_above_the_bit_gives_the_shaft_and_no_inertia() -> None:
    """Read above the bit, the torque is the shaft's alone: the shaft's stiffness, and the
    contact's equation written for it puts (almost) no inertia in it: which sensor a record
    comes from shows in the fit."""
    case, series = _record("above_bit")
    above = linear_fit(case, series, ("stiffness", "link_damping"), STICK_THRESHOLD_RAD_S, None,
                       sensor="above_bit", equations=("shaft",))  # fmt: skip
    assert above.values["stiffness"] == pytest.approx(10.0, rel=0.01)
    wrong = linear_fit(case, series, SHAFT, STICK_THRESHOLD_RAD_S, {"bit_inertia": (-1.0, 1.0)},
                       sensor="at_contact", equations=("shaft",))  # fmt: skip
    assert abs(wrong.values.get("bit_inertia", 0.0)) < 0.01


def test_the_contact_sensor_reads_the_torque_the_bit_puts_on_the_formation() -> None:
    _, series = _record("at_contact")
    _, above = _record("above_bit")
    # in a slip the formation resists: a positive torque on bit, on average the shaft's
    assert float(np.mean(series.bit_torque_nm)) == pytest.approx(
        float(np.mean(above.bit_torque_nm)), rel=0.02
    )


def test_the_calibration_threshold_is_measures_rule_unless_fixed() -> None:
    noisy = measure(rig_case(), WINDOW, noise=0.05)
    rule = stick_threshold(noisy.t_s, noisy.bit_speed_rad_s)
    assert rule.rule == "noise"  # 5 % noise: above the 1 r/min floor
    assert calibration_threshold(noisy, None) == rule.rad_s
    assert calibration_threshold(noisy, 0.3) == 0.3
    assert CalibrationOptions().stick_threshold_rad_s is None
