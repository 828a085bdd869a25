"""The compiled kernel against the scipy reference path.

Agreement at tight tolerance on the benchmark cases: the same events in the same order,
event times within 1e-4 s, settled means within 1e-4 relative, sampled series close, and
the same statistics rows (split on the grid of :func:`simcore.raw.split_times`) with the
same located speed extremes.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from simcore import (
    Bit,
    ConstantTorqueDrive,
    InitialState,
    OutputOptions,
    Section,
    SimulationCase,
    SolverOptions,
    SpeedControlledDrive,
    Status,
    from_geometry,
    simulate,
)
from simcore.physics.chain import ChainModel, initial_vector
from simcore.results.raw import sample_times, split_times
from simcore.results.result import SimulationResult
from simcore.solvers.batch import run_batch
from simcore.solvers.kernel import explicit, implicit
from simcore.solvers.kernel.hybrid import run_cells, run_hybrid, run_implicit
from simcore.solvers.kernel.solve import pack_model, solve_kernel
from simcore.spec.drive import DRIVES
from simcore.spec.presets import medium_hard, soft, wang2023, wang2023_base, wang2023_case_study
from simcore.spec.schedule import Schedule
from tests.simcore import drive_cases

TIGHT = SolverOptions(rtol=1e-10, atol=1e-12)
EVENT_TOL_S = 1e-4
MEAN_RTOL = 1e-4
# located speed extremes of the two paths, at rtol 1e-10 (node sampling differed by ~5e-7;
# the PI case's drive saturates, a kink in the right-hand side that costs the most)
EXTREME_RTOL = 5e-9


def wang(torque_nm: float) -> SimulationCase:
    return SimulationCase(
        wang2023(), wang2023_base(), ConstantTorqueDrive(torque_nm), 97_347.0, 100.0
    )


def soft_case(torque_nm: float, wob_n: float) -> SimulationCase:
    return SimulationCase(
        wang2023_case_study(), soft(), ConstantTorqueDrive(torque_nm), wob_n, 300.0
    )


def chain12() -> SimulationCase:
    string = from_geometry(
        pipe=Section(3000.0, 0.127, 0.1086, 8, label="pipe"),
        collar=Section(200.0, 0.1715, 0.0714, 2, label="collar"),
        drive_inertia_kg_m2=930.0,
        bit_inertia_kg_m2=100.0,
        bit=Bit(0.155, 50.0),
        drive_damping_nms_per_rad=425.0,
        damping_per_stiffness_s=0.01,
    )
    assert string.n_elements == 12
    return SimulationCase(string, wang2023_base(), ConstantTorqueDrive(9400.0), 97_347.0, 60.0)


def speed_case() -> SimulationCase:
    return SimulationCase(
        wang2023(),
        wang2023_base(),
        SpeedControlledDrive(speed_rad_s=3.0),
        97_347.0,
        100.0,
        initial=InitialState.at_rest(4, 1),
    )


def speed_pi_limited_case() -> SimulationCase:
    """A reviewer's case: PI drive at its torque limit, medium-hard rock, 30 s."""
    drive = SpeedControlledDrive(speed_rad_s=2.7373, torque_limit_nm=3531.77)
    return SimulationCase(wang2023_case_study(), medium_hard(), drive, 34_500.0, 30.0)


def reversal_case() -> SimulationCase:
    """The bit kicked backwards against a wound string: it reverses once, then stick-slips."""
    string = wang2023()
    init = InitialState.steady_rotation(string, 2.0, 13_000.0, bit_speed_rad_s=-1.0)
    return SimulationCase(
        string, wang2023_base(), ConstantTorqueDrive(10_000.0), 97_347.0, 30.0, initial=init
    )


CASES = {
    "wang2023_T9400": lambda: wang(9400.0),
    "wang2023_T10000": lambda: wang(10_000.0),
    "wang2023_T11000": lambda: wang(11_000.0),
    "soft_T4200_W93k": lambda: soft_case(4200.0, 93_000.0),
    "soft_T3900_W86k": lambda: soft_case(3900.0, 86_000.0),
    "speed_pi_3rad_s": speed_case,
    "speed_pi_limited": speed_pi_limited_case,
    "chain12_T9400": chain12,
    "reversal": reversal_case,
    # the rig's drives and schedules (tests/simcore/drive_cases.py)
    "imposed_speed_ramp_step": drive_cases.speed_ramp,
    "motor_line_stick_slip": lambda: replace(
        drive_cases.motor(12.0, 4.0), formation=drive_cases.STRIBECK
    ),
    "pi_brake_set_point_step": lambda: drive_cases.pi_step_down(-3.0),
    "wob_step_imposed_speed": drive_cases.wob_step,
    "wob_drop_in_stick": drive_cases.wob_drop_in_stick,
    "wang2023_wob_ramp": lambda: replace(
        wang(10_000.0),
        wob_schedule=Schedule((30.0, 60.0), (97_347.0, 120_000.0), "wob_n"),
    ),
}


def test_every_drive_law_has_a_kernel_case_checked_against_the_reference() -> None:
    # the kernel mirrors DRIVE_LAWS in one compiled function (dopri.drive_law); a new drive
    # needs a case here so that its branch is compared with the reference path
    assert {make().drive.kind for make in CASES.values()} == set(DRIVES)


def close(a: float | None, b: float | None, rtol: float = MEAN_RTOL, atol: float = 1e-12) -> bool:
    if a is None or b is None:
        return a is b
    return abs(a - b) <= atol + rtol * abs(b)


def assert_agree(k: SimulationResult, r: SimulationResult) -> None:
    assert k.solver.method == "kernel" and r.solver.method == "reference"
    assert k.status is Status.SUCCESS and r.status is Status.SUCCESS
    assert [e.kind for e in k.events] == [e.kind for e in r.events]
    kt = np.array([e.t_s for e in k.events])
    rt = np.array([e.t_s for e in r.events])
    assert np.all(np.abs(kt - rt) <= EVENT_TOL_S), np.abs(kt - rt).max()
    sk, sr = k.summary, r.summary
    assert sk.regime == sr.regime
    assert sk.settled_window_s == pytest.approx(sr.settled_window_s, abs=EVENT_TOL_S)
    for name in (
        "bit_speed_mean_rad_s",
        "bit_speed_max_rad_s",
        "stick_fraction",
        "rop_mean_m_per_h",
        "ssi",
    ):
        assert close(getattr(sk, name), getattr(sr, name)), name
    assert close(sk.drive_bit_lag_rad, sr.drive_bit_lag_rad)
    assert k.solver.reversals == r.solver.reversals


@pytest.fixture(scope="module", params=sorted(CASES))
def pair(request: pytest.FixtureRequest) -> tuple[SimulationResult, SimulationResult]:
    case = CASES[request.param]()
    out = OutputOptions(sample_hz=20.0)
    k = simulate(case, solver=TIGHT, output=out, method="kernel")
    r = simulate(case, solver=TIGHT, output=out, method="reference")
    return k, r


def test_events_and_settled_means_agree(pair: tuple[SimulationResult, SimulationResult]) -> None:
    assert_agree(*pair)


def test_sampled_series_agree(pair: tuple[SimulationResult, SimulationResult]) -> None:
    k, r = pair
    assert k.series is not None and r.series is not None
    np.testing.assert_array_equal(k.series.t_s, r.series.t_s)
    np.testing.assert_array_equal(k.series.mode, r.series.mode)
    scale = max(1.0, float(np.abs(r.series.speed_rad_s).max()))
    assert np.abs(k.series.speed_rad_s - r.series.speed_rad_s).max() <= 1e-6 * scale
    assert np.abs(k.series.angle_rad - r.series.angle_rad).max() <= 1e-6 * max(
        1.0, float(np.abs(r.series.angle_rad).max())
    )
    torque_scale = float(np.abs(r.series.link_torque_nm).max())
    assert np.abs(k.series.link_torque_nm - r.series.link_torque_nm).max() <= 1e-6 * torque_scale


def test_segments_agree(pair: tuple[SimulationResult, SimulationResult]) -> None:
    k, r = pair
    assert len(k.segments) == len(r.segments)
    np.testing.assert_array_equal(k.segments["mode"], r.segments["mode"])
    for name in ("t_start", "t_end"):
        np.testing.assert_allclose(k.segments[name], r.segments[name], atol=EVENT_TOL_S)
    for name in ("bit_angle_change_rad", "rop_integral_m"):
        np.testing.assert_allclose(k.segments[name], r.segments[name], rtol=1e-6, atol=1e-9)
    for name in ("bit_speed_max_rad_s", "bit_speed_min_rad_s"):
        np.testing.assert_allclose(
            k.segments[name], r.segments[name], rtol=EXTREME_RTOL, atol=1e-9, err_msg=name
        )


def test_both_close_rows_at_every_split_time(
    pair: tuple[SimulationResult, SimulationResult],
) -> None:
    k, r = pair
    splits = split_times(k.case.duration_s, k.output_options.settled_fraction)
    for res in (k, r):
        assert np.all(np.isin(splits, res.segments["t_end"]))
        assert np.all(np.isin(splits, res.segments["t_start"]))
    # a split time is exact, not located: both paths carry the same float
    ks = k.segments["t_end"][np.isin(k.segments["t_end"], splits)]
    rs = r.segments["t_end"][np.isin(r.segments["t_end"], splits)]
    np.testing.assert_array_equal(ks, rs)


def test_settled_extremes_agree_on_the_pi_case() -> None:
    """The reviewer's case: node sampling gave max 3.2004681 vs 3.2004665 (5e-7 apart)."""
    case = speed_pi_limited_case()
    out = OutputOptions(sample_hz=1000.0)
    k = simulate(case, solver=TIGHT, output=out, method="kernel")
    r = simulate(case, solver=TIGHT, output=out, method="reference")
    sk, sr = k.summary, r.summary
    assert sk.bit_speed_max_rad_s == pytest.approx(sr.bit_speed_max_rad_s, rel=EXTREME_RTOL)
    for name in ("ssi", "rop_peak_m_per_h"):
        a, b = getattr(sk, name), getattr(sr, name)
        assert (a is None and b is None) or a == pytest.approx(b, rel=1e-8), name
    # the located max bounds the 1 kHz samples of the settled window, and is close to them
    assert k.series is not None
    t_w = sk.settled_window_s[0]
    sampled = float(k.series.speed_rad_s[k.series.t_s >= t_w, -1].max())
    assert sampled - 1e-9 <= sk.bit_speed_max_rad_s <= sampled + 1e-5


def test_run_cells_rows_equal_single_runs() -> None:
    """The batch call closes rows on each cell's own split grid, bitwise as a single run."""
    cases = [wang(9400.0), soft_case(4200.0, 93_000.0), speed_pi_limited_case()]
    models = [ChainModel.from_case(c) for c in cases]
    fps = [pack_model(m) for m in models]
    y0s = [initial_vector(c, m) for c, m in zip(cases, models, strict=True)]
    splits = [split_times(c.duration_s, 0.5) for c in cases]
    off = [np.cumsum([0] + [a.size for a in arrs]).astype(np.int64) for arrs in (fps, y0s, splits)]
    opts = SolverOptions()
    res = run_cells(
        np.concatenate(fps), off[0], np.concatenate(y0s), off[1],
        np.array([c.duration_s for c in cases]), np.concatenate(splits), off[2],
        opts.rtol, opts.atol, opts.max_step_s, opts.max_steps,
    )  # fmt: skip
    rows, row_off = res[3], res[4]
    for i, case in enumerate(cases):
        single = solve_kernel(case, opts, OutputOptions(sample_hz=0.0))
        got = rows[row_off[i] : row_off[i + 1]]
        for j, name in enumerate(single.segments.dtype.names or ()):
            np.testing.assert_array_equal(got[:, j], single.segments[name], err_msg=name)


def test_reversal_is_counted() -> None:
    k = simulate(reversal_case(), output=OutputOptions(sample_hz=0.0))
    assert k.solver.reversals == 1


def test_default_tolerance_agrees_with_reference() -> None:
    """At the default rtol 1e-6 both take the same steps (same controller, same norm)."""
    case = wang(10_000.0)
    k = simulate(case, output=OutputOptions(sample_hz=0.0))
    r = simulate(case, output=OutputOptions(sample_hz=0.0), method="reference")
    assert k.solver.method == "kernel"
    assert abs(k.solver.steps - r.solver.steps) <= 2
    assert len(k.events) == len(r.events)
    assert k.solver.rejected_steps is not None  # the kernel counts them (scipy does not)
    kt = np.array([e.t_s for e in k.events])
    rt = np.array([e.t_s for e in r.events])
    assert np.abs(kt - rt).max() < 1e-6


def test_samples_fill_the_grid_exactly() -> None:
    case = wang(10_000.0)
    out = OutputOptions(sample_hz=7.0)
    k = simulate(case, output=out)
    assert k.series is not None
    np.testing.assert_array_equal(k.series.t_s, sample_times(case.duration_s, 7.0))
    assert np.all(k.series.speed_rad_s[k.series.mode == 0, -1] == 0.0)


def test_break_away_starts_with_static_limit_reached() -> None:
    """The located break-away is nudged so that |T_e| >= T_s holds when the slip starts."""
    case = wang(9400.0)
    k = simulate(case, output=OutputOptions(sample_hz=0.0))
    slips = [e for e in k.events if e.kind == "slip"]
    assert len(slips) >= 2
    # starting a slip a few ulps before the crossing would re-stick at once (zero-length slip)
    phases = [b.t_s - a.t_s for a, b in zip(k.events, k.events[1:], strict=False)]
    assert min(phases) > 1e-3
    assert k.events[0].kind == "slip" and k.events[1].kind == "stick"


def test_max_steps_is_a_status() -> None:
    k = simulate(
        wang(10_000.0), solver=SolverOptions(max_steps=50), output=OutputOptions(sample_hz=0)
    )
    assert k.status is Status.MAX_STEPS
    assert k.solver.steps <= 51


def test_max_step_is_honoured() -> None:
    case = wang(11_000.0)
    k = simulate(case, solver=SolverOptions(max_step_s=0.05), output=OutputOptions(sample_hz=0))
    assert k.status is Status.SUCCESS
    assert k.solver.steps >= case.duration_s / 0.05


def test_energy_audit_falls_back_to_reference() -> None:
    k = simulate(
        SimulationCase(wang2023(), wang2023_base(), ConstantTorqueDrive(11_000.0), 97_347.0, 5.0),
        solver=SolverOptions(energy_audit=True),
        output=OutputOptions(sample_hz=0),
    )
    assert k.solver.method == "reference" and k.energy is not None


def test_batch_matches_single_runs_and_reports_progress() -> None:
    cases = [wang(t) for t in (9400.0, 10_000.0, 11_000.0)] + [soft_case(4200.0, 93_000.0)] * 3
    seen: list[tuple[int, int]] = []
    out = run_batch(cases, workers=2, progress=lambda d, t: seen.append((d, t)))
    assert [o.case for o in out] == cases
    assert seen and seen[-1] == (len(cases), len(cases))
    assert all(b[0] > a[0] for a, b in zip(seen, seen[1:], strict=False))
    for case, o in zip(cases, out, strict=True):
        single = simulate(case, output=OutputOptions(sample_hz=0.0))
        assert o.solver.method == "kernel"
        assert o.summary == single.summary
        assert o.events == single.events
        assert o.solver.steps == single.solver.steps


def test_batch_reference_path_still_works() -> None:
    cases = [wang(11_000.0)]
    ref = run_batch(cases, method="reference", workers=1)
    ker = run_batch(cases, workers=1)
    assert ref[0].solver.method == "reference"
    assert ref[0].summary.regime == ker[0].summary.regime
    assert [e.kind for e in ref[0].events] == [e.kind for e in ker[0].events]
    assert np.allclose([e.t_s for e in ref[0].events], [e.t_s for e in ker[0].events], atol=1e-4)


def test_the_explicit_and_implicit_paths_run_one_loop() -> None:
    """The step-and-event loop is written once: both runs are copies of ``loop.make_run``'s
    function, each closed over its own method module (a loop written again fails this)."""
    assert run_hybrid.py_func.__code__ is run_implicit.py_func.__code__
    methods = [fn.py_func.__closure__[0].cell_contents for fn in (run_hybrid, run_implicit)]
    assert methods == [explicit, implicit]
    for method in methods:
        for name in ("buffers", "first_step", "attempt", "interpolant"):
            assert callable(getattr(method, name)), (method.__name__, name)
        for name in ("NFEV_PER_STEP", "ERROR_EXPONENT", "INF_SHRINK", "STOP_EVERY"):
            assert isinstance(getattr(method, name), (int, float)), (method.__name__, name)
