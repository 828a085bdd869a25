"""Figures of measured series against values computed by hand on synthetic signals, and a
simulated run's figures through the measured path against its own exact summary."""

from __future__ import annotations

import math

import numpy as np
import pytest

from simcore import OutputOptions, simulate
from simcore.errors import ParameterError
from simcore.results.figures import figures_of_result, measured_figures, measured_from_result
from simcore.results.measured import MeasuredSeries
from simcore.results.threshold import STICK_THRESHOLD_RAD_S, oscillation_period_s
from tests.helpers import base_case

PERIOD, STUCK, PEAK = 2.0, 0.5, 10.0  # s, s, rad/s
SLIP = PERIOD - STUCK


def stick_slip_wave(t: np.ndarray) -> np.ndarray:
    """Stuck for 0.5 s, then a half sine of 10 rad/s for 1.5 s, every 2 s."""
    ph = np.mod(t, PERIOD)
    return np.where(ph < STUCK, 0.0, PEAK * np.sin(np.pi * (ph - STUCK) / SLIP))


def test_stick_slip_wave_figures_by_hand() -> None:
    t = np.linspace(0.0, 20.0, 20_001)  # ten whole periods at 1 kHz
    f = measured_figures(MeasuredSeries(t_s=t, bit_speed_rad_s=stick_slip_wave(t)))
    s = f.bit
    assert s is not None
    thr = STICK_THRESHOLD_RAD_S
    # below the threshold also on both flanks of the half sine: asin(thr / peak) x 1.5 s / pi each
    stuck_per_period = STUCK + 2.0 * SLIP / math.pi * math.asin(thr / PEAK)
    assert s.regime == "stick_slip" and s.settled
    assert s.stick_fraction == pytest.approx(stuck_per_period / PERIOD, rel=1e-6)
    assert s.period_s == pytest.approx(PERIOD, rel=1e-9)
    mean = PEAK * 2.0 / math.pi * SLIP / PERIOD  # a half sine's mean is 2/pi of its peak
    assert s.bit_speed_mean_rad_s == pytest.approx(mean, rel=1e-6)
    assert s.bit_speed_max_rad_s == pytest.approx(PEAK, rel=1e-6)
    assert s.ssi == pytest.approx(PEAK / (2.0 * mean), rel=1e-6)
    assert s.first_slip_s == pytest.approx(STUCK + SLIP / math.pi * math.asin(thr / PEAK), rel=1e-6)
    assert s.n_events == 20  # ten break-aways, ten sticks (the last just before t = 20 s)
    assert f.oscillation_period_s == pytest.approx(PERIOD, rel=1e-6)
    assert s.stick_threshold_rad_s == thr


def test_a_higher_threshold_counts_more_of_the_flanks() -> None:
    t = np.linspace(0.0, 20.0, 20_001)
    w = stick_slip_wave(t)
    thr = 2.0
    s = measured_figures(MeasuredSeries(t_s=t, bit_speed_rad_s=w), stick_threshold_rad_s=thr).bit
    assert s is not None
    expected = (STUCK + 2.0 * SLIP / math.pi * math.asin(thr / PEAK)) / PERIOD
    assert s.stick_fraction == pytest.approx(expected, rel=1e-5)


def test_oscillation_that_never_sticks_has_a_period() -> None:
    t = np.arange(0.0, 30.0, 1e-3)
    w = (
        5.0
        + 2.0 * np.sin(2 * np.pi * t / 0.7)
        + 0.05 * np.random.default_rng(1).standard_normal(len(t))
    )
    s = measured_figures(MeasuredSeries(t_s=t, bit_speed_rad_s=w)).bit
    assert s is not None
    assert s.regime == "smooth" and s.stick_fraction == 0.0 and s.period_s is None
    assert s.oscillation_period_s == pytest.approx(0.7, rel=1e-3)
    clean = measured_figures(
        MeasuredSeries(t_s=t, bit_speed_rad_s=5.0 + 2.0 * np.sin(2 * np.pi * t / 0.7))
    ).bit
    assert clean is not None and clean.oscillation_period_s == pytest.approx(0.7, rel=1e-6)
    # 30 s is 42.86 periods: the part period shifts the mean by < 1e-3 of it
    assert clean.ssi == pytest.approx((7.0 - 3.0) / (2 * 5.0), rel=2e-3)


def test_steady_rotation_has_no_period() -> None:
    t = np.arange(0.0, 10.0, 1e-3)
    w = 5.0 + 0.01 * np.random.default_rng(2).standard_normal(len(t))
    assert oscillation_period_s(t, w, STICK_THRESHOLD_RAD_S) is None


def test_a_bit_that_never_moves_is_stuck() -> None:
    t = np.arange(0.0, 10.0, 1e-2)
    w = 0.02 * np.random.default_rng(3).standard_normal(len(t))  # noise below 1 r/min
    s = measured_figures(MeasuredSeries(t_s=t, bit_speed_rad_s=w)).bit
    assert s is not None
    assert s.regime == "stuck" and s.stick_fraction == 1.0 and s.first_slip_s is None


def test_surface_only_gives_levels_and_the_torque_period() -> None:
    t = np.arange(0.0, 40.0, 0.01)
    torque = 5000.0 + 1000.0 * np.sin(2 * np.pi * t / 4.0)
    f = measured_figures(
        MeasuredSeries(t_s=t, surface_torque_nm=torque, top_speed_rad_s=np.full(len(t), 6.0))
    )
    assert f.bit is None
    assert f.period_signal == "top_speed" and f.oscillation_period_s is None  # a constant top speed
    g = measured_figures(MeasuredSeries(t_s=t, surface_torque_nm=torque))
    assert g.period_signal == "surface_torque"
    assert g.oscillation_period_s == pytest.approx(4.0, rel=1e-6)
    lv = g.levels["surface_torque"]
    assert lv.mean == pytest.approx(5000.0, rel=1e-6) and lv.max == pytest.approx(6000.0, rel=1e-6)


def test_window_and_bad_series_name_the_problem() -> None:
    t = np.arange(0.0, 10.0, 0.1)
    m = MeasuredSeries(t_s=t, wob_n=np.ones(len(t)), source="rig.csv")
    assert m.window(2.0, 3.0).t_s[0] == pytest.approx(2.0)
    with pytest.raises(ParameterError, match="window"):
        m.window(20.0, 30.0)
    with pytest.raises(ParameterError, match=r"time\[3\] in rig.csv"):
        MeasuredSeries(t_s=np.array([0.0, 1.0, 2.0, 1.5]), wob_n=np.ones(4), source="rig.csv")
    with pytest.raises(ParameterError, match=r"bit_speed\[1\]"):
        MeasuredSeries(t_s=t[:3], bit_speed_rad_s=np.array([1.0, np.nan, 2.0]))
    with pytest.raises(ParameterError, match="signals"):
        MeasuredSeries(t_s=t)


def test_simulated_run_through_the_measured_path_agrees_with_its_summary() -> None:
    r = simulate(base_case(10_000.0, duration_s=100.0), output=OutputOptions(sample_hz=200.0))
    exact = simulate(
        base_case(10_000.0, duration_s=100.0),
        output=OutputOptions(sample_hz=200.0, stick_threshold_rad_s=0.0),
    )
    s = r.summary
    m = measured_figures(measured_from_result(r), settled_fraction=0.5).bit
    assert m is not None
    assert s.regime == m.regime == "stick_slip"
    assert m.period_s == pytest.approx(s.period_s, rel=2e-3)
    assert m.stick_fraction == pytest.approx(s.stick_fraction, abs=0.01)
    assert m.bit_speed_mean_rad_s == pytest.approx(s.bit_speed_mean_rad_s, rel=1e-3)
    assert s.oscillation_period_s == pytest.approx(s.period_s, rel=0.01)
    # the threshold adds the slow ramps out of and into stick (zero acceleration at break-away)
    assert exact.summary.stick_threshold_rad_s == 0.0
    assert s.stick_threshold_rad_s == STICK_THRESHOLD_RAD_S
    assert exact.summary.stick_fraction < s.stick_fraction < exact.summary.stick_fraction + 0.05
    # one period, the oscillation's; a simulated speed has no noise: the 1 r/min floor
    assert s.period_s == s.oscillation_period_s
    assert s.stick_threshold_rule == "floor" and exact.summary.stick_threshold_rule == "fixed"
    assert s.noise_floor_rad_s is not None  # the slow ramps through 1 r/min: ~0.1 r/min
    assert s.cycles is not None and s.cycles_stuck == s.cycles == m.cycles >= 2


def test_a_run_without_series_records_that_no_threshold_was_applied() -> None:
    r = simulate(base_case(10_000.0, duration_s=100.0), output=OutputOptions(sample_hz=0.0))
    assert r.summary.stick_threshold_rad_s == 0.0 and r.summary.oscillation_period_s is None
    # the exact break-aways are all such a run has: its period, and no cycle counts
    assert r.summary.period_s is not None and r.summary.cycles is None
    assert r.summary.stick_threshold_rule is None


def test_figures_of_a_simulated_run_cover_its_settled_window() -> None:
    r = simulate(base_case(10_000.0, duration_s=100.0), output=OutputOptions(sample_hz=100.0))
    f = figures_of_result(r)
    assert f is not None and f.bit is not None
    assert f.window_s == pytest.approx(r.summary.settled_window_s)
    assert f.bit.period_s == pytest.approx(r.summary.period_s, rel=5e-3)
    assert f.bit.stick_fraction == pytest.approx(r.summary.stick_fraction, abs=0.02)
    s = r.series
    assert s is not None
    inside = s.t_s >= r.summary.settled_window_s[0]
    assert f.levels["surface_torque"].max == pytest.approx(float(s.drive_torque_nm[inside].max()))
    none = simulate(base_case(10_000.0, duration_s=20.0), output=OutputOptions(sample_hz=0.0))
    assert figures_of_result(none) is None


def test_noise_on_a_stuck_bit_and_on_its_flanks_makes_no_extra_events() -> None:
    """Noise of 1/5 of the threshold crosses it many times on the flanks; the hysteresis
    (a slip must reach twice the threshold) keeps one stick and one break-away per cycle."""
    t = np.linspace(0.0, 60.0, 60_001)
    noise = 0.2 * STICK_THRESHOLD_RAD_S * np.random.default_rng(4).standard_normal(len(t))
    s = measured_figures(MeasuredSeries(t_s=t, bit_speed_rad_s=stick_slip_wave(t) + noise)).bit
    assert s is not None
    assert s.n_events == 60  # thirty cycles
    assert s.period_s == pytest.approx(PERIOD, rel=1e-3)
    thr = STICK_THRESHOLD_RAD_S
    expected = (STUCK + 2.0 * SLIP / math.pi * math.asin(thr / PEAK)) / PERIOD
    assert s.stick_fraction == pytest.approx(expected, abs=2e-3)
