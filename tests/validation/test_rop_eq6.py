"""The rate of penetration, eq. 6 of Wang et al. (2023), computed by hand from the paper.

    v = K_R (W - M) n^lambda / (1 + C_2 h) * C_p * C_h      [m/h]

with W and M in kN and n the bit speed in r/min; the coefficients are the paper's Table 2
(model.md section 7), written out here rather than read from simcore. At W = 93 kN (the
case study's starting WOB) and n = 60 r/min (Omega = 2 pi rad/s), with
60^0.68 = 16.186124 and C_p = C_h = 1:

    soft        0.0038 (93 - 10) 16.186124 / (1 + 3.26 * 0.70) = 1.5554855 m/h
    medium-hard 0.0020 (93 - 20) 16.186124 / (1 + 3.82 * 0.75) = 0.6114292 m/h
    hard        0.0008 (93 - 30) 16.186124 / (1 + 4.68 * 0.80) = 0.1719605 m/h

simcore is checked end to end: the case-study string started in steady rotation at
Omega (built by hand from the torque balance) keeps the bit at Omega, so the run's settled
ROP mean and peak are v(60 r/min) exactly. In a stick-slip run the settled mean is the
time average of v(n(t)), recomputed here from the sampled bit speed by the trapezoid rule.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from simcore import (
    ConstantTorqueDrive,
    InitialState,
    OutputOptions,
    SimulationCase,
    SolverOptions,
    presets,
    simulate,
)
from tests.helpers import TABLE2, eq6

WOB_N = 93_000.0
OMEGA_RAD_S = 2.0 * math.pi  # 60 r/min


HAND_M_PER_H = {"soft": 1.5554855, "medium_hard": 0.6114292, "hard": 0.1719605}


BIT_RADIUS_M = 0.10795  # the case-study preset's 8 1/2-inch bit
GAMMA = 0.9


@pytest.mark.parametrize("name", sorted(TABLE2))
def test_hand_values_of_eq6(name: str) -> None:
    assert abs(60.0**0.68 / 16.186124 - 1.0) < 1e-7
    assert float(eq6(name, 93.0, 60.0)) == pytest.approx(HAND_M_PER_H[name], rel=1e-7)


def steady_case(name: str) -> SimulationCase:
    _, _, _, _, mu_c, mu_s = TABLE2[name]
    string = presets.wang2023_case_study()
    bit_torque = BIT_RADIUS_M * WOB_N * (mu_c + (mu_s - mu_c) * math.exp(-GAMMA * OMEGA_RAD_S))
    bit_torque += 50.0 * OMEGA_RAD_S  # c_b
    drive = ConstantTorqueDrive(bit_torque + 425.0 * OMEGA_RAD_S)  # + c_r
    twist = bit_torque / np.array([698.06, 1080.0, 907.48])
    angle = tuple(np.append(np.cumsum(twist[::-1])[::-1], 0.0))
    init = InitialState(angle, (OMEGA_RAD_S,) * 4, (), "steady rotation at 60 r/min")
    return SimulationCase(string, presets.formation_preset(name), drive, WOB_N, 30.0, initial=init)


@pytest.mark.parametrize("name", sorted(TABLE2))
def test_steady_rotation_drills_at_the_hand_value(name: str, method: str) -> None:
    case = steady_case(name)
    assert case.string.bit.radius_m == BIT_RADIUS_M
    r = simulate(case, solver=SolverOptions(rtol=1e-10, atol=1e-12), method=method)
    assert r.status.ok and r.events == ()
    assert r.summary.regime == "smooth"
    assert r.summary.bit_speed_mean_rad_s == pytest.approx(OMEGA_RAD_S, rel=1e-9)
    exact = float(eq6(name, 93.0, 60.0))  # the literal above is rounded to 1e-7
    assert r.summary.rop_mean_m_per_h == pytest.approx(exact, rel=1e-12)
    assert r.summary.rop_peak_m_per_h == pytest.approx(exact, rel=1e-12)


def test_no_penetration_below_the_threshold_weight() -> None:
    """W below M (soft: 10 kN): eq. 6 gives W - M < 0, which drills nothing, not backwards."""
    case = steady_case("soft")
    light = SimulationCase(
        case.string, case.formation, case.drive, 9_000.0, case.duration_s, case.initial
    )
    r = simulate(light, output=OutputOptions(sample_hz=0.0))
    assert r.status.ok
    assert r.summary.bit_speed_mean_rad_s > 1.0  # it turns, fast
    assert r.summary.rop_mean_m_per_h == 0.0


def test_stick_slip_rop_mean_is_the_time_average_of_eq6(method: str) -> None:
    """The case study's soft starting point (3.0 kN m, 93 kN; model.md section 7) stick-slips."""
    case = SimulationCase(
        presets.wang2023_case_study(), presets.soft(), ConstantTorqueDrive(3000.0), WOB_N, 120.0
    )
    r = simulate(
        case, solver=SolverOptions(rtol=1e-10, atol=1e-12), output=OutputOptions(sample_hz=1000.0),
        method=method,
    )  # fmt: skip
    assert r.status.ok and r.series is not None
    assert r.summary.regime == "stick_slip" and r.summary.stick_fraction > 0.05
    t0, t1 = r.summary.settled_window_s
    t, w = r.series.t_s, r.series.speed_rad_s[:, -1]
    sel = t >= t0
    n_rpm = w[sel] * 60.0 / (2.0 * math.pi)
    mean = np.trapezoid(eq6("soft", 93.0, n_rpm), t[sel]) / (t1 - t0)
    # trapezoid error at 1 kHz; n^0.68 has a kink at each stick (measured 1.4e-7)
    assert r.summary.rop_mean_m_per_h == pytest.approx(float(mean), rel=1e-5)
