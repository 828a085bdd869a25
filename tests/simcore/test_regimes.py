"""Regimes of the paper's string from rest, and how their boundaries move with WOB."""

from __future__ import annotations

import numpy as np

from simcore import OutputOptions, simulate
from tests.helpers import base_case

ORDER = {"stuck": 0, "stick_slip": 1, "smooth": 2}
TORQUES = np.arange(8000.0, 12_001.0, 250.0)


def regimes_at(wob_n: float) -> list[str]:
    return [
        simulate(base_case(t, wob_n=wob_n), output=OutputOptions(sample_hz=0.0)).summary.regime
        for t in TORQUES
    ]


def boundaries(regimes: list[str]) -> tuple[float, float]:
    """(first torque that is not stuck, first torque that is smooth)."""
    free = next(t for t, r in zip(TORQUES, regimes, strict=True) if r != "stuck")
    smooth = next(t for t, r in zip(TORQUES, regimes, strict=True) if r == "smooth")
    return free, smooth


def test_each_regime_appears_at_the_base_wob() -> None:
    for torque, expected in ((6000.0, "stuck"), (10_000.0, "stick_slip"), (11_000.0, "smooth")):
        assert simulate(base_case(torque)).summary.regime == expected, torque


def test_regimes_are_ordered_in_torque_and_boundaries_rise_with_wob() -> None:
    found = {}
    for wob in (90_000.0, 97_347.0, 105_000.0):
        regimes = regimes_at(wob)
        ranks = [ORDER[r] for r in regimes]
        assert ranks == sorted(ranks), (wob, regimes)  # more torque never brings the bit back
        found[wob] = boundaries(regimes)
        assert found[wob][0] < found[wob][1]
    (f1, s1), (f2, s2), (f3, s3) = found.values()
    # Friction grows with the weight on bit, so both boundaries move to higher torque.
    assert f1 < f2 < f3 and s1 < s2 < s3


def test_stuck_string_holds_the_motor_torque() -> None:
    r = simulate(base_case(6000.0, duration_s=300.0))
    s = r.summary
    assert s.regime == "stuck" and s.first_slip_s is None and s.stick_fraction == 1.0
    assert s.bit_speed_mean_rad_s == 0.0 and s.ssi is None
    # Settled: every link carries the motor torque, held by static friction below T_s.
    assert np.allclose(r.final.link_torque_nm, 6000.0, rtol=1e-4)


def test_sustained_stick_slip_metrics() -> None:
    r = simulate(base_case(10_000.0, duration_s=200.0))
    s = r.summary
    assert s.regime == "stick_slip" and s.stick_slip_ended_s is None
    assert s.ssi is not None and s.ssi > 1.0  # the bit stops: w_min = 0, so SSI >= w_max / 2 w_mean
    # The bit spins loose at more than twice its mean speed (the hallmark of stick-slip).
    assert s.bit_speed_max_rad_s > 2.0 * s.bit_speed_mean_rad_s


def test_short_runs_are_not_called_settled() -> None:
    from simcore import ConstantTorqueDrive, SimulationCase, presets

    soft = SimulationCase(
        string=presets.wang2023_case_study(),
        formation=presets.soft(),
        drive=ConstantTorqueDrive(3000.0),
        wob_n=93_000.0,
        duration_s=8.0,
    )
    s = simulate(soft).summary
    assert s.first_slip_s is not None and s.first_slip_s < 8.0
    assert s.regime == "stick_slip" and not s.settled  # 300 s shows sustained stick-slip
    s = simulate(base_case(11_000.0, duration_s=3.0)).summary
    # the bit never turned in 3 s: stuck (it would break away later, so not settled), not
    # stick_slip beside "0 events" (simcore.results.metrics.agreeing)
    assert s.first_slip_s is None and s.regime == "stuck" and not s.settled
    s = simulate(base_case(11_000.0)).summary
    assert s.regime == "smooth" and s.settled


def test_the_settled_window_leaves_out_the_spin_up() -> None:
    """Soft, 2.5 kN m at 62 kN: stick-slip ends near 85 s; a 120 s run must not measure
    the spin-up after the last break-away as the settled state."""
    from simcore import ConstantTorqueDrive, SimulationCase, presets

    def run(duration: float):
        return simulate(
            SimulationCase(
                string=presets.wang2023_case_study(),
                formation=presets.soft(),
                drive=ConstantTorqueDrive(2500.0),
                wob_n=62_000.0,
                duration_s=duration,
            )
        ).summary

    long, short = run(300.0), run(120.0)
    assert long.regime == short.regime == "smooth"
    assert short.stick_slip_ended_s is not None and short.stick_slip_ended_s > 60.0
    assert short.settled_window_s[0] >= short.stick_slip_ended_s + 5.0
    # Still oscillating after 120 s (the transient decays slowly), but no longer from rest.
    assert long.ssi is not None and long.ssi < 0.01
