"""Onset of stick-slip from steady sliding: Stribeck negative damping against the structural damping.

Steady sliding. Every element turning at ``Omega`` with a constant drive torque
``T_m = (c_r + c_b) Omega + R_b W mu(Omega)``, ``mu(w) = mu_c + (mu_s - mu_c) e^{-gamma w}``,
is an equilibrium of the slip equations (each link carries the bit's torque
``R_b W mu(Omega) + c_b Omega``, its twist that over ``k_i``). A small disturbance obeys the
linearised chain, in which the bit's viscous coefficient becomes

    c_eff = c_b + R_b W mu'(Omega) = c_b - sigma(Omega),
    sigma(Omega) = R_b W (mu_s - mu_c) gamma e^{-gamma Omega}

(the falling Stribeck curve is a negative damper). Steady sliding is unstable when an
eigenvalue of that linear chain has a positive real part.

The textbook statement. If the bit's ``c_b`` is the only damper of the chain, the energy
of a disturbance changes as ``dE/dt = -c_eff w_b^2``; reversing time maps ``c_eff`` to
``-c_eff``, and every mode of a chain moves its end, so for ``c_eff > 0`` every mode decays
and for ``c_eff < 0`` every one grows. The onset is exactly ``sigma(Omega*) = c_b``:

    Omega* = ln(R_b W (mu_s - mu_c) gamma / c_b) / gamma.

For Table 1's chain, damped everywhere, the onset is where the largest real part of the
hand-built linear chain's eigenvalues crosses 0 (root-found).

Checked against simcore: a steady sliding state kicked by ``eps`` at the bit follows the
linear solution ``expm(A t) dx0`` to within its second-order term (the next term of
``e^{-gamma w}`` is ``gamma |dw_b| / 2`` of the linear one; carried along a growing
oscillation for tens of periods it reaches 0.85 ``gamma max|dw_b|`` (measured), the bound is
``2 gamma max|dw_b|``, relative to the largest linear deviation), and it
grows below the onset and decays above it; run long, the grown disturbance makes the bit
stick below the onset, and the decayed one leaves smooth rotation above it.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from simcore import (
    Bit,
    ConstantTorqueDrive,
    DrillString,
    Formation,
    InitialState,
    OutputOptions,
    SimulationCase,
    SolverOptions,
    simulate,
)
from tests.validation.linear_chain import Chain, trajectory

W_N = 97_347.0
R_B_M = 0.155
MU_C, MU_S, GAMMA = 0.5, 0.8, 0.9
TABLE1 = Formation("table1", mu_c=MU_C, mu_s=MU_S, stribeck_gamma_s_per_rad=GAMMA)
KICK_RAD_S = 1e-3  # large enough that the integrator error on the angles (~1e-8 rad/s) is small
TIGHT = SolverOptions(rtol=1e-10, atol=1e-12)


def string(only_bit_damped: bool) -> DrillString:
    """Table 1's chain, or the same inertias and springs with one damper, c_b = 200, at the bit."""
    if only_bit_damped:
        links, drive, bit = [0.0, 0.0, 0.0], 0.0, 200.0
    else:
        links, drive, bit = [139.61, 190.0, 181.49], 425.0, 50.0
    return DrillString.from_lumped(
        drive_inertia_kg_m2=930.0,
        pipe_inertia_kg_m2=[2782.25],
        collar_inertia_kg_m2=[750.0],
        bit_inertia_kg_m2=471.97,
        stiffness_nm_per_rad=[698.06, 1080.0, 907.48],
        damping_nms_per_rad=links,
        drive_damping_nms_per_rad=drive,
        bit=Bit(radius_m=R_B_M, damping_nms_per_rad=bit),
    )


def sigma(speed: float) -> float:
    """``-R_b W mu'(Omega)``, the Stribeck curve's negative damping [N m s/rad]."""
    return R_B_M * W_N * (MU_S - MU_C) * GAMMA * math.exp(-GAMMA * speed)


def linear_system(s: DrillString, speed: float) -> np.ndarray:
    chain = Chain.of(s)
    a, _ = chain.free_system(0.0, 0.0, bit_damping=chain.bit_damping - sigma(speed))
    return a


def leading_eigenvalue(s: DrillString, speed: float) -> complex:
    lam = np.linalg.eigvals(linear_system(s, speed))
    lam = lam[np.abs(lam) > 1e-9]  # drop the rigid shift of every angle (exactly 0)
    return complex(lam[np.argmax(lam.real)])


def onset_speed(s: DrillString) -> float:
    return brentq(lambda w: leading_eigenvalue(s, w).real, 0.5, 10.0, xtol=1e-12)


def kicked_case(s: DrillString, speed: float, duration_s: float) -> SimulationCase:
    """Steady sliding at ``speed`` (built by hand from the torque balance), bit kicked."""
    bit_torque = R_B_M * W_N * (MU_C + (MU_S - MU_C) * math.exp(-GAMMA * speed))
    bit_torque += s.bit.damping_nms_per_rad * speed
    drive = ConstantTorqueDrive(bit_torque + s.drive_damping_nms_per_rad * speed)
    twist = bit_torque / np.asarray(s.stiffness_nm_per_rad)
    angle = np.append(np.cumsum(twist[::-1])[::-1], 0.0)  # bit at 0, each link its twist
    speeds = (speed,) * (s.n_elements - 1) + (speed + KICK_RAD_S,)
    init = InitialState(tuple(angle), speeds, (), "steady sliding, bit kicked")
    return SimulationCase(s, TABLE1, drive, W_N, duration_s, initial=init)


def test_onset_of_the_bit_damped_chain_is_the_textbook_condition() -> None:
    s = string(only_bit_damped=True)
    closed = math.log(R_B_M * W_N * (MU_S - MU_C) * GAMMA / 200.0) / GAMMA  # 3.349 rad/s
    assert closed == pytest.approx(3.349, abs=1e-3)
    # the root is only as accurate as eigvals' real part near 0 (rounding of the order of the
    # matrix's norm times eps): rel 1e-9 held with one LAPACK build, not with numpy 2.4.6's
    # (3.1e-7 off)
    assert onset_speed(s) == pytest.approx(closed, rel=1e-6)
    assert sigma(closed) == pytest.approx(200.0, rel=1e-12)


@pytest.mark.parametrize("only_bit_damped", [True, False], ids=["bit_damped", "table1"])
@pytest.mark.parametrize("side", [0.9, 1.1], ids=["below_onset", "above_onset"])
def test_kicked_steady_sliding_follows_the_linear_chain(
    only_bit_damped: bool, side: float, method: str
) -> None:
    s = string(only_bit_damped)
    speed = side * onset_speed(s)
    growth = leading_eigenvalue(s, speed).real
    assert (growth > 0.0) == (side < 1.0)
    duration = 60.0
    r = simulate(
        kicked_case(s, speed, duration),
        solver=TIGHT,
        output=OutputOptions(sample_hz=10.0),
        method=method,
    )
    assert r.status.ok and r.events == ()  # the bit slips throughout: no stick, no reversal
    assert r.series is not None
    dev = r.series.speed_rad_s[:, -1] - speed
    n = s.n_elements
    dx0 = np.zeros(2 * n)
    dx0[-1] = KICK_RAD_S
    a = linear_system(s, speed)
    t = r.series.t_s
    np.testing.assert_allclose(np.diff(t), 0.1, rtol=1e-12)
    lin = trajectory(a, np.zeros(2 * n), dx0, 0.1, len(t))[:, -1]  # samples at 10 Hz
    scale = float(np.max(np.abs(lin)))
    assert float(np.max(np.abs(dev - lin))) <= 2.0 * GAMMA * float(np.max(np.abs(dev))) * scale
    late = float(np.max(np.abs(dev[t >= duration - 10.0])))
    # grown past the kick below the onset, died below it above (growth rates of a few 1e-2/s)
    assert (late > KICK_RAD_S) == (side < 1.0), late


@pytest.mark.parametrize("side", [0.9, 1.1], ids=["below_onset", "above_onset"])
def test_kicked_steady_sliding_settles_by_the_onset(side: float, method: str) -> None:
    """Run long: below the onset the disturbance grows until the bit sticks (steady sliding
    is lost; with this drive torque, below ``T_s``, the string may then stay stuck), above it
    the disturbance dies out and the rotation stays smooth."""
    s = string(only_bit_damped=False)
    r = simulate(
        kicked_case(s, side * onset_speed(s), 300.0),
        solver=SolverOptions(rtol=1e-8, atol=1e-10),
        output=OutputOptions(sample_hz=0.0),
        method=method,
    )
    assert r.status.ok
    if side < 1.0:
        assert [e.kind for e in r.events][:1] == ["stick"]
        assert r.summary.regime in ("stick_slip", "stuck")
    else:
        assert r.events == () and r.summary.regime == "smooth"
