"""The look-ahead of a stiff two-inertia rig stuck at the end of a run (a laboratory rig's
shaft on a light bit): the O(N) path's horizon from a 2 x 2 locked matrix, where the sparse
eigen-solver cannot ask for any eigenvalue (ARPACK needs ``k < n - 1``)."""

from __future__ import annotations

import numpy as np
import pytest

from simcore.physics.chain import ChainModel
from simcore.physics.lookahead import breaks_away_later
from simcore.solvers.kernel.implicit_lookahead import horizon_s, locked_matrix, stiff
from simcore.spec.model_plain import case_from_model

# the UFRJ rig's shaft (NOTE.md of ../shared/data/ufrj-rig) on a bit ten times lighter:
# sqrt(2 k / J_b) = 146 rad/s, above the O(N) path's stiffness threshold
J_DRIVE, J_BIT, K, C = 0.03, 0.0003, 3.2, 0.046


def rig(stall_nm: float) -> ChainModel:
    lumped = {"drive_inertia_kg_m2": J_DRIVE, "bit_inertia_kg_m2": J_BIT,
              "stiffness_nm_per_rad": [K], "damping_nms_per_rad": [C],
              "drive_damping_nms_per_rad": 0.0, "bit_radius_m": 0.05,
              "bit_damping_nms_per_rad": 0.0}  # fmt: skip
    model = {
        "string": {"lumped": lumped},
        "formation": {"name": "rig", "mu_c": 0.03, "mu_s": 0.109},  # T_s = 3.0 N m at 552 N
        "drive": {"kind": "motor_line", "stall_torque_nm": stall_nm, "no_load_speed_rad_s": 18.3},
        "wob_n": 552.0,
    }
    return ChainModel.from_case(case_from_model(model, 1.0))


def test_the_horizon_of_a_two_inertia_chain_is_its_slowest_decay() -> None:
    m = rig(2.5)
    assert stiff(m)
    a = locked_matrix(m).toarray()
    assert a.shape == (2, 2)
    # the drive inertia on the locked bit: J w' = -k phi - c w, the slowest decay c / 2J
    rate = float(np.min(np.abs(np.linalg.eigvals(a).real)))
    assert rate == pytest.approx(C / (2 * J_DRIVE), rel=1e-9)
    assert horizon_s(m) == pytest.approx(25.0 / rate, rel=1e-9)


@pytest.mark.parametrize("w_drive", [0.0, 15.0])
def test_the_fast_lookahead_agrees_with_the_closed_form(w_drive: float) -> None:
    """Stall torque 2.5 N m below T_s = 3.0 N m, the shaft twisted to hold it: at rest the
    bit stays stuck; a drive spinning at 15 rad/s swings the shaft's torque past T_s (the
    closed form of the locked linear chain, a dense eigen-decomposition, is the truth)."""
    m = rig(2.5)
    y = np.array([2.5 / K, 0.0, w_drive, 0.0])
    closed = breaks_away_later(y, m, method="linear")
    assert breaks_away_later(y, m) == closed  # auto: the O(N) path, as a stiff chain takes
    assert closed == (w_drive > 0.0)
