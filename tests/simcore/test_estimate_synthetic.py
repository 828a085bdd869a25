"""The bit's speed estimated from the surface alone against simulated truth.

Three strings, each simulated (simcore.simulate) into stick-slip; the surface signals (top
speed, motor torque) go through a first-order sensor filter and get white noise, and only
they reach the estimator. The truth is the simulated bit speed, which the estimator never
sees: its stick fraction within 0.03, its period within 5 %, the waveform's correlation at
least 0.9. The figures on both sides are ``measure``'s.
"""

from __future__ import annotations

import numpy as np
import pytest

from simcore import OutputOptions, SimulationCase, SpeedControlledDrive, simulate
from simcore.estimate import EstimateOptions, estimate
from simcore.results.figures import measured_figures, measured_from_result
from simcore.results.measured import MeasuredSeries
from simcore.spec.drive import MotorLineDrive
from simcore.spec.field_string import field_5in_8half
from simcore.spec.presets import wang2023, wang2023_base
from tests.helpers import sensed
from tests.simcore.drive_cases import STRIBECK, WOB, rig


def check(case: SimulationCase, window: tuple[float, float], sample_hz: float, tau_s: float,
          speed_noise: float, torque_noise: float, method: str) -> None:  # fmt: skip
    result = simulate(case, output=OutputOptions(sample_hz=sample_hz))
    truth = measured_from_result(result).window(*window)
    est = estimate(
        case.string, sensed(truth, tau_s, speed_noise, torque_noise),
        options=EstimateOptions(sensor_time_constant_s=tau_s),
    )  # fmt: skip
    assert est.method == method
    true = measured_figures(
        MeasuredSeries(t_s=est.t_s, bit_speed_rad_s=np.interp(est.t_s, truth.t_s, truth.bit_speed_rad_s))
    ).bit  # fmt: skip
    got = est.figures.bit
    assert true is not None and got is not None and true.regime == "stick_slip"
    assert got.regime == "stick_slip"
    assert abs(got.stick_fraction - true.stick_fraction) <= 0.03
    assert got.period_s == pytest.approx(true.period_s, rel=0.05)
    w_true = np.interp(est.t_s, truth.t_s, truth.bit_speed_rad_s)
    assert np.corrcoef(est.values["bit_speed"], w_true)[0, 1] >= 0.9


def test_a_two_inertia_rig_from_its_motor_side() -> None:
    """The drive-case rig (0.5 and 0.1 kg m^2 on 10 N m/rad) on a DC motor's line."""
    case = SimulationCase(rig(), STRIBECK, MotorLineDrive(10.0, 3.0), WOB, 40.0)
    check(case, (20.0, 40.0), 200.0, 0.02, 0.02, 0.05, "kalman")


def test_the_papers_four_inertia_string() -> None:
    """Wang et al. (2023) Table 1's string and friction, 97.3 kN, a PI drive at 30 r/min
    (period about 18.5 s: 150 s for five cycles after the first 50)."""
    case = SimulationCase(wang2023(), wang2023_base(), SpeedControlledDrive.from_rpm(30.0),
                          97_347.0, 150.0)  # fmt: skip
    check(case, (50.0, 150.0), 20.0, 0.1, 0.01, 20.0, "kalman")


def test_a_field_string_of_200_elements_by_the_wave_equation() -> None:
    """field_5in_8half at 18 m elements (N = 201, 3,320 m), PI drive at 30 r/min, 80 kN."""
    string = field_5in_8half(18.0)
    assert 195 <= string.n_elements <= 205
    case = SimulationCase(string, wang2023_base(), SpeedControlledDrive.from_rpm(30.0), 80e3, 60.0)
    check(case, (20.0, 60.0), 50.0, 0.1, 0.005, 50.0, "wave")
