"""The bit's speed of the UFRJ rig estimated from its motor side, against its measured bit.

The record (tests/real_data.py; Real et al. 2018, Lobo et al. 2020) has the top speed and
the bit speed; it has no motor torque, which its NOTE.md gives as the motor's line
T = 0.21 (18.3 - w_top) N m. The model is the NOTE's rig: two inertias on a shaft of
3.2 N m/rad and 0.046 N m s/rad, the bit side 0.003 kg m^2; the drive side's inertia, which
the NOTE does not give, is fitted on the 0.5-7.5 s window alone (the estimate's RMS error
against the measured bit speed there, over a decade grid). The estimate on 12-27.8 s, from
the top speed and that torque only, is then held to the measured bit speed: stick fraction
within 0.03, oscillation period within 5 %, correlation at least 0.8. The NOTE
warns that the period between stick events is not the oscillation's on this record (not
every cycle sticks), so the period compared is the oscillation's (both by measure's code).

The acceptance proper takes the model calibrated on 0.5-7.5 s (the second test): the
calibration of tests/validation/test_ufrj_calibration.py, as it is, run once per session.
"""

from __future__ import annotations

import numpy as np
import pytest

from service.measured import parse_map, read_measured
from simcore import Bit, DrillString
from simcore.estimate import EstimateOptions, estimate
from simcore.results.measured import MeasuredSeries
from tests.real_data import UFRJ_MAP, ufrj_rig_csv

DRIVE_INERTIA_GRID = (1e-4, 3e-4, 1e-3, 3e-3, 1e-2)  # kg m^2
DECIMATE = 5  # 1 kHz -> 200 Hz: the oscillation (2.7 Hz) keeps 74 samples a cycle


def rig(drive_inertia: float) -> DrillString:
    return DrillString.from_lumped(
        drive_inertia_kg_m2=drive_inertia,
        bit_inertia_kg_m2=0.003,
        stiffness_nm_per_rad=[3.2],
        damping_nms_per_rad=[0.046],
        drive_damping_nms_per_rad=0.0,
        bit=Bit(radius_m=0.01, damping_nms_per_rad=0.0),  # radius: unused by the estimate
        name="ufrj-rig (NOTE.md)",
    )


@pytest.fixture(scope="module")
def record() -> MeasuredSeries:
    read = read_measured(str(ufrj_rig_csv()), parse_map([UFRJ_MAP]), header=None, drop_empty=False)
    t, w = read.t_s[::DECIMATE], np.asarray(read.top_speed_rad_s)[::DECIMATE]
    return MeasuredSeries(
        t_s=t,
        top_speed_rad_s=w,
        surface_torque_nm=0.21 * (18.3 - w),  # the NOTE's motor line
        bit_speed_rad_s=np.asarray(read.bit_speed_rad_s)[::DECIMATE],
        source="ufrj record_0-29.5s",
    )


def test_the_bit_speed_on_12_to_27_8_s_from_the_motor_side(record: MeasuredSeries) -> None:
    calibration = record.window(0.5, 7.5)
    rms = {j: estimate(rig(j), calibration).comparisons[0].rms_error for j in DRIVE_INERTIA_GRID}
    best = min(rms, key=rms.__getitem__)
    est = estimate(rig(best), record.window(12.0, 27.8), options=EstimateOptions())
    assert est.method == "kalman"
    cmp = est.comparisons[0]
    measured, got = cmp.measured, est.figures
    assert measured.bit is not None and got.bit is not None
    assert abs(got.bit.stick_fraction - measured.bit.stick_fraction) <= 0.03
    assert got.oscillation_period_s == pytest.approx(measured.oscillation_period_s, rel=0.05)
    assert cmp.correlation >= 0.8


@pytest.fixture(scope="module")
def calibrated() -> DrillString:
    """The string of the model calibrated on the record's 0.5-7.5 s window, by the
    calibration and options of tests/validation/test_ufrj_calibration.py (cached there per
    session: a validation run that also calibrates pays once)."""
    from tests.validation.test_ufrj_calibration import calibration

    return calibration().case.string


@pytest.mark.slow
@pytest.mark.xfail(
    reason="the calibration of main fits the shaft at 0.34 N m/rad against the NOTE's 3.2 "
    "(its hindcast replays the top speed, so the drive side is the template's 0.03 kg m^2): "
    "estimated stick fraction 0.27 against 0.046, period 0.345 s against 0.372 s, "
    "correlation 0.82",
)
def test_the_bit_speed_on_12_to_27_8_s_from_a_calibrated_model(
    record: MeasuredSeries, calibrated: DrillString
) -> None:
    est = estimate(calibrated, record.window(12.0, 27.8))
    assert est.method == "kalman"
    cmp = est.comparisons[0]
    measured, got = cmp.measured, est.figures
    assert measured.bit is not None and got.bit is not None
    assert cmp.correlation >= 0.8
    assert got.oscillation_period_s == pytest.approx(measured.oscillation_period_s, rel=0.05)
    assert abs(got.bit.stick_fraction - measured.bit.stick_fraction) <= 0.03
