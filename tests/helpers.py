"""Cases shared by the tests."""

from __future__ import annotations

from simcore import ConstantTorqueDrive, SimulationCase, presets


def base_case(
    torque_nm: float = 9400.0, wob_n: float = 97_347.0, duration_s: float = 100.0, drive=None
) -> SimulationCase:
    """The paper's base case (Table 1, from rest) at a given torque and WOB."""
    return SimulationCase(
        string=presets.wang2023(),
        formation=presets.wang2023_base(),
        drive=drive or ConstantTorqueDrive(torque_nm),
        wob_n=wob_n,
        duration_s=duration_s,
    )
