"""Initial states (rest, a stalled bit, steady rotation) and the stuck-for-good decision."""

from __future__ import annotations

import numpy as np
import pytest

from simcore import (
    ConstantTorqueDrive,
    InitialState,
    OutputOptions,
    SimulationCase,
    presets,
    simulate,
)
from simcore.physics.steady import steady_rotations
from tests.helpers import base_case

STRING, FORMATION, WOB = presets.wang2023(), presets.wang2023_base(), 97_347.0


def case_from(torque: float, initial: InitialState, duration: float = 60.0) -> SimulationCase:
    return SimulationCase(
        string=STRING,
        formation=FORMATION,
        drive=ConstantTorqueDrive(torque),
        wob_n=WOB,
        duration_s=duration,
        initial=initial,
    )


def test_a_stall_below_the_static_limit_stays_stuck(method: str) -> None:
    r = simulate(case_from(9400.0, InitialState.wound_stall(STRING, 9400.0)), method=method)
    assert r.summary.regime == "stuck" and r.events == ()
    assert np.allclose(r.series.speed_rad_s, 0.0)  # the wound-up equilibrium does not move
    assert r.to_dict()["initial_state"] == "stall at 9400 N m"


def test_a_stall_above_the_static_limit_breaks_away_at_once(method: str) -> None:
    torque = 13_000.0
    assert torque > FORMATION.mu_s * STRING.bit.radius_m * WOB  # T_s = mu_s R_b W
    r = simulate(case_from(torque, InitialState.wound_stall(STRING, torque)), method=method)
    assert r.events[0].t_s == 0.0 and r.events[0].kind == "slip"


def test_steady_rotation_is_an_equilibrium(method: str) -> None:
    _, fast = steady_rotations(STRING, FORMATION, WOB, ConstantTorqueDrive(11_000.0))
    init = InitialState.steady_rotation(STRING, fast.speed_rad_s, fast.link_torque_nm)
    r = simulate(case_from(11_000.0, init), output=OutputOptions(sample_hz=1.0), method=method)
    assert r.events == () and r.summary.regime == "smooth"
    assert np.allclose(r.series.speed_rad_s, fast.speed_rad_s, rtol=1e-7)


def test_kicked_bit_of_a_bistable_point_can_fall_into_stick_slip(method: str) -> None:
    """At 10 kN m both a stable steady rotation and a stick-slip cycle exist (bistable)."""
    _, fast = steady_rotations(STRING, FORMATION, WOB, ConstantTorqueDrive(10_000.0))
    assert fast.stable
    calm = simulate(
        case_from(
            10_000.0,
            InitialState.steady_rotation(STRING, fast.speed_rad_s, fast.link_torque_nm),
            200.0,
        ),
        method=method,
    )
    kicked = simulate(
        case_from(
            10_000.0,
            InitialState.steady_rotation(
                STRING, fast.speed_rad_s, fast.link_torque_nm, bit_speed_rad_s=0.0
            ),
            200.0,
        ),
        method=method,
    )
    from_rest = simulate(base_case(10_000.0, duration_s=200.0), method=method)
    assert calm.summary.regime == "smooth"
    assert from_rest.summary.regime == "stick_slip"
    # Stalling the bit of the smooth rotation throws it onto the stick-slip cycle for good.
    assert kicked.summary.regime == "stick_slip"
    assert "kicked" in kicked.case.initial_state.label


def test_a_kick_at_higher_torque_recovers_smooth_rotation(method: str) -> None:
    _, fast = steady_rotations(STRING, FORMATION, WOB, ConstantTorqueDrive(11_000.0))
    init = InitialState.steady_rotation(
        STRING, fast.speed_rad_s, fast.link_torque_nm, bit_speed_rad_s=0.0
    )
    r = simulate(case_from(11_000.0, init, 200.0), method=method)
    # The stalled bit sticks for an instant (w_b = 0 with |T_e| < T_s), then breaks away.
    assert r.summary.regime == "smooth"
    assert r.summary.bit_speed_mean_rad_s == pytest.approx(fast.speed_rad_s, rel=1e-3)


@pytest.mark.parametrize(
    ("torque", "duration", "regime"), [(10_000.0, 12.0, "stick_slip"), (9400.0, 40.0, "stuck")]
)
def test_a_run_ending_in_stick_is_stuck_only_if_it_never_breaks_away(
    torque: float, duration: float, regime: str, method: str
) -> None:
    r = simulate(base_case(torque, duration_s=duration), method=method)
    assert r.final.mode == 0  # both end with the bit at rest
    assert r.summary.regime == regime


@pytest.mark.parametrize(
    ("torque", "duration"), [(10_000.0, 12.0), (9400.0, 12.0), (9400.0, 40.0), (6000.0, 50.0)]
)
def test_closed_form_lookahead_agrees_with_integration(torque: float, duration: float) -> None:
    from simcore.physics.chain import ChainModel
    from simcore.physics.lookahead import breaks_away_later

    case = base_case(torque, duration_s=duration)
    r = simulate(case, output=OutputOptions(sample_hz=0.0))
    assert r.final.mode == 0
    y = np.concatenate([r.final.angle_rad, r.final.speed_rad_s])
    m = ChainModel.from_case(case)
    linear = breaks_away_later(y, m, method="linear")
    assert linear == breaks_away_later(y, m, method="integrate")
    assert linear == (r.summary.regime == "stick_slip")
