"""Energy: drive work = change of kinetic + elastic energy + damper and friction losses."""

from __future__ import annotations

import pytest

from simcore import OutputOptions, SolverOptions, simulate
from tests.helpers import base_case


@pytest.mark.parametrize("torque_nm", [9400.0, 10_000.0, 11_000.0])
def test_energy_balance_over_a_stick_slip_run(torque_nm: float) -> None:
    r = simulate(
        base_case(torque_nm),
        solver=SolverOptions(rtol=1e-9, atol=1e-10, energy_audit=True),
        output=OutputOptions(sample_hz=0.0),
        method="reference",
    )
    e = r.energy
    assert e is not None and r.status.ok
    assert len(r.events) >= 1  # every case breaks away at least once
    assert e.drive_work_j > 1e5
    assert e.friction_loss_j > 0.0 and e.damping_loss_j > 0.0
    # To solver tolerance: the residual is a tiny fraction of the work done.
    assert abs(e.residual_j) < 1e-6 * e.drive_work_j, (e, e.residual_j)


def test_energy_residual_shrinks_with_the_tolerance() -> None:
    residuals = []
    for rtol in (1e-5, 1e-7, 1e-9):
        r = simulate(
            base_case(10_000.0),
            solver=SolverOptions(rtol=rtol, atol=rtol * 1e-2, energy_audit=True),
            output=OutputOptions(sample_hz=0.0),
            method="reference",
        )
        assert r.energy is not None
        residuals.append(abs(r.energy.residual_j) / r.energy.drive_work_j)
    assert residuals[2] < residuals[0] / 10.0, residuals
