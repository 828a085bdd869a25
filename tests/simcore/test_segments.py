"""Statistics rows of both integrators: the split grid, the angle balance, located extremes.

The rows of a run must tile ``[0, T]``, close at every time of
:func:`simcore.raw.split_times`, add up to the bit's total rotation, and bound every
sampled bit speed; the speed extremes are located on the step interpolant, so a dense
resampling of a step can come close to them but never pass them.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from simcore import (
    ConstantTorqueDrive,
    OutputOptions,
    SimulationCase,
    SolverOptions,
    SpeedControlledDrive,
)
from simcore.physics.chain import ChainModel, derivatives, initial_vector
from simcore.results.raw import RawRun, split_times
from simcore.results.segments import speed_extremes
from simcore.solvers.kernel.extremes import fold_extremes
from simcore.solvers.kernel.hybrid import S_ROWS, S_SAMPLES, run_hybrid
from simcore.solvers.kernel.solve import pack_model, solve_kernel
from simcore.solvers.reference import solve_reference
from simcore.spec.case import SLIP
from simcore.spec.presets import medium_hard, wang2023, wang2023_base, wang2023_case_study

TIGHT = SolverOptions(rtol=1e-10, atol=1e-12)
SPEED_TOL = 1e-9


def stick_slip_case() -> SimulationCase:
    return SimulationCase(wang2023(), wang2023_base(), ConstantTorqueDrive(9400.0), 97_347.0, 100.0)


def pi_case() -> SimulationCase:
    """A reviewer's case: a speed-controlled drive at its torque limit, medium-hard rock."""
    drive = SpeedControlledDrive(speed_rad_s=2.7373, torque_limit_nm=3531.77)
    return SimulationCase(wang2023_case_study(), medium_hard(), drive, 34_500.0, 30.0)


INTEGRATORS = {"kernel": solve_kernel, "reference": solve_reference}
CASES = {"stick_slip": stick_slip_case, "pi": pi_case}


@pytest.fixture(
    scope="module",
    params=[(c, i) for c in sorted(CASES) for i in INTEGRATORS],
    ids=lambda p: f"{p[0]}-{p[1]}",
)
def run(request: pytest.FixtureRequest) -> tuple[SimulationCase, RawRun]:
    case_name, integrator = request.param
    case = CASES[case_name]()
    raw = INTEGRATORS[integrator](case, TIGHT, OutputOptions(sample_hz=200.0))
    return case, raw


def test_rows_tile_the_run(run: tuple[SimulationCase, RawRun]) -> None:
    case, raw = run
    seg = raw.segments
    assert seg["t_start"][0] == 0.0
    assert seg["t_end"][-1] == case.duration_s
    np.testing.assert_array_equal(seg["t_start"][1:], seg["t_end"][:-1])
    assert np.all(seg["t_end"] > seg["t_start"])


def test_every_split_time_and_event_is_a_row_boundary(run: tuple[SimulationCase, RawRun]) -> None:
    case, raw = run
    ends = raw.segments["t_end"]
    splits = split_times(case.duration_s, OutputOptions().settled_fraction)
    assert np.all(np.isin(splits, ends))
    assert np.all(np.isin(raw.event_t[raw.event_t > 0.0], ends))
    # and nothing else: rows close only at split times, events, reversals and the end
    assert raw.reversals == 0
    expected = np.union1d(np.union1d(splits, raw.event_t[raw.event_t > 0.0]), [case.duration_s])
    np.testing.assert_array_equal(np.sort(ends), expected)


def test_angle_changes_sum_to_the_bit_rotation(run: tuple[SimulationCase, RawRun]) -> None:
    case, raw = run
    m = ChainModel.from_case(case)
    turned = raw.final_y[m.n - 1] - initial_vector(case, m)[m.n - 1]
    assert np.sum(raw.segments["bit_angle_change_rad"]) == pytest.approx(turned, abs=1e-9)
    stick = raw.segments["mode"] == 0
    assert np.all(raw.segments["bit_angle_change_rad"][stick] == 0.0)


def test_extremes_bound_every_sample_in_the_row(run: tuple[SimulationCase, RawRun]) -> None:
    case, raw = run
    ib = 2 * ChainModel.from_case(case).n - 1
    w = raw.sample_y[:, ib]
    for row in raw.segments:
        inside = (raw.sample_t >= row["t_start"]) & (raw.sample_t <= row["t_end"])
        if not np.any(inside):
            continue
        assert row["bit_speed_max_rad_s"] >= w[inside].max() - SPEED_TOL
        assert row["bit_speed_min_rad_s"] <= w[inside].min() + SPEED_TOL


def test_kernel_row_max_matches_a_20khz_resampling() -> None:
    """The kernel's samples come from the same step interpolants as its located extremes.

    ``run_hybrid`` is called directly: ``OutputOptions`` caps the sample rate below 20 kHz.
    """
    case = pi_case()
    m = ChainModel.from_case(case)
    ts = np.arange(int(case.duration_s * 20_000) + 1) / 20_000.0
    sy = np.empty((len(ts), m.n_states))
    splits = split_times(case.duration_s, OutputOptions().settled_fraction)
    _, _, rows, _, stats, _ = run_hybrid(
        pack_model(m), initial_vector(case, m), case.duration_s, splits, TIGHT.rtol,
        TIGHT.atol, TIGHT.max_step_s, TIGHT.max_steps, ts, sy, np.empty(len(ts), np.int8),
        np.empty(len(ts)),
    )  # fmt: skip
    assert stats[S_SAMPLES] == len(ts)
    w = sy[:, 2 * m.n - 1]
    dt = ts[1]
    slipping = rows[: stats[S_ROWS]]
    slipping = slipping[slipping[:, 2] == 1]
    assert len(slipping) > 0
    for t0, t1, _, _, w_max, w_min, _ in slipping:
        inside = w[(ts >= t0) & (ts <= t1)]
        # between samples the interpolant rises at most |w''| (dt / 2)^2 / 2 above them
        assert inside.max() - SPEED_TOL <= w_max <= inside.max() + 50.0 * dt**2
        assert inside.min() - 50.0 * dt**2 <= w_min <= inside.min() + SPEED_TOL


def slip_solution() -> tuple[object, int]:
    """A slip phase of the wang2023 string: the bit breaks away from a wound-up collar link."""
    case = stick_slip_case()
    m = ChainModel.from_case(case)
    ib = 2 * m.n - 1
    y0 = initial_vector(case, m)
    y0[: m.n - 1] = 1.5 * m.static_limit / m.stiffness[-1]  # all but the bit turned ahead
    y0[ib] = 1e-6

    def stops(_t: float, y: np.ndarray) -> float:
        return float(y[ib])

    stops.terminal = True  # type: ignore[attr-defined]
    sol = solve_ivp(
        lambda _t, y: derivatives(y, m, SLIP, 1.0),
        (0.0, 20.0),
        y0,
        rtol=1e-10,
        atol=1e-12,
        dense_output=True,
        events=stops,
    )
    assert sol.status in (0, 1)
    return sol, ib


def test_located_max_of_one_step_matches_a_20khz_resampling() -> None:
    sol, ib = slip_solution()
    steps = sol.sol.interpolants
    # the step with an interior maximum of the bit speed (its slope changes sign inside)
    slope0 = np.array([d.Q[ib, 0] for d in steps])
    turn = np.flatnonzero((slope0[:-1] > 0.0) & (slope0[1:] < 0.0))
    assert len(turn) > 0
    for j in turn:  # a turn well inside its step, not at one of its ends
        d = steps[int(j)]
        wmax, wmin = speed_extremes(
            np.array([d.y_old[ib]]), np.array([d.h]), d.Q[ib][None, :], np.zeros(1), np.ones(1)
        )
        if wmax[0] - max(d.y_old[ib], d(d.t)[ib]) > 1e-9:
            break
    else:
        pytest.fail("no step with an interior maximum")
    k_max, k_min = fold_extremes(d.Q.T.copy(), d.y_old, d.h, ib, 0.0, 1.0, -np.inf, np.inf)
    t = np.linspace(d.t_old, d.t, max(3, int(np.ceil(d.h * 20_000.0)) + 1))
    resampled = d(t)[ib]
    assert wmax[0] >= resampled.max() - 1e-14
    # the grid misses the peak by at most |w''| (dt / 2)^2 / 2
    x = (t - d.t_old) / d.h
    qb = d.Q[ib]
    curvature = np.abs(2.0 * qb[1] + 6.0 * qb[2] * x + 12.0 * qb[3] * x**2).max() / d.h
    assert wmax[0] - resampled.max() <= curvature * (t[1] - t[0]) ** 2 / 8.0 + 1e-14
    assert wmax[0] > max(resampled[0], resampled[-1])  # an interior maximum, not an end
    assert k_max == pytest.approx(wmax[0], rel=1e-15, abs=0.0)
    assert k_min == pytest.approx(wmin[0], rel=1e-15, abs=0.0)


def test_extremes_of_random_quartics_match_brute_force() -> None:
    rng = np.random.default_rng(3)
    k = 200
    q = rng.normal(size=(k, 4)) * rng.choice([1e-6, 1.0, 1e3], size=(k, 1))
    q[:20, 3] = 0.0  # cubic interpolants
    q[20:30, 2:] = 0.0  # quadratic
    q[30:35] = 0.0  # constant
    y_old = rng.normal(size=k)
    h = rng.uniform(1e-4, 0.1, size=k)
    x_lo = rng.uniform(0.0, 0.5, size=k)
    x_hi = x_lo + rng.uniform(0.0, 0.5, size=k)
    x_hi[:5] = x_lo[:5]  # a zero-length piece
    wmax, wmin = speed_extremes(y_old, h, q, x_lo, x_hi)
    x = x_lo[:, None] + (x_hi - x_lo)[:, None] * np.linspace(0.0, 1.0, 20_001)[None, :]
    w = y_old[:, None] + h[:, None] * (
        x * (q[:, :1] + x * (q[:, 1:2] + x * (q[:, 2:3] + x * q[:, 3:4])))
    )
    # the grid misses an extreme by at most |w''| (dx / 2)^2 / 2 <= 2e-9 h sum|q|
    slack = 2e-9 * h * np.abs(q).sum(axis=1) + 1e-15 * np.abs(y_old)
    assert np.all(wmax >= w.max(axis=1) - 1e-15 * np.abs(y_old))
    assert np.all(wmin <= w.min(axis=1) + 1e-15 * np.abs(y_old))
    assert np.all(wmax - w.max(axis=1) <= slack)
    assert np.all(w.min(axis=1) - wmin <= slack)
    qk = np.zeros((4, 1))
    yk = np.zeros(1)
    for i in range(k):
        qk[:, 0] = q[i]
        yk[0] = y_old[i]
        got = fold_extremes(qk, yk, h[i], 0, x_lo[i], x_hi[i], -np.inf, np.inf)
        assert got[0] == pytest.approx(wmax[i], rel=1e-14, abs=1e-15)
        assert got[1] == pytest.approx(wmin[i], rel=1e-14, abs=1e-15)
