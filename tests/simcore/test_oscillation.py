"""The period, the cycle counts and the noise floor against truths built into the signals:
a stick-slip speed with a known period whose cycles either stick or slow to a few r/min
without stopping, under white noise of a known sigma; white noise alone."""

from __future__ import annotations

import math

import numpy as np
import pytest

from simcore.results.figures import measured_figures
from simcore.results.measured import MeasuredSeries
from simcore.results.metrics import cycles_stuck
from simcore.results.oscillation import oscillation_of, white_noise_sigma
from simcore.results.threshold import (
    NOISE_MULTIPLE,
    RELEASE_OF_THRESHOLD,
    STICK_THRESHOLD_RAD_S,
    noise_floor,
    stick_threshold,
)
from simcore.units import RAD_S_PER_RPM

RPM = RAD_S_PER_RPM
PERIOD = 0.4  # s
TOP = 150.0 * RPM  # the speed at each cycle's peak
DIP = 20.0 * RPM  # how far below zero a sticking cycle's curve goes (clipped at rest)
NEAR = 6.0 * RPM  # the lowest speed of a cycle that slows down without stopping
HZ = 1000.0


def cycles_signal(sticks: list[bool], sigma: float, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """One cycle per entry of ``sticks``, trough at ``(k + 1/2) PERIOD``, peaks at ``k PERIOD``
    (the record runs a quarter period past the first and the last peak, so both are peaks).

    A sticking cycle is ``max(0, TOP (1 - c) / 2 - DIP (1 + c) / 2)`` with ``c`` the cosine of
    the phase from its trough: at rest for a stretch around the trough; a near-stop is
    ``TOP (1 - c) / 2 + NEAR (1 + c) / 2``: down to ``NEAR`` and up again. Both reach
    ``TOP`` with zero slope at the peaks, so the speed is smooth there and every peak is
    exactly one period from the next. Plus white noise of ``sigma``.
    """
    t = np.arange(-0.25 * PERIOD * HZ, (len(sticks) + 0.25) * PERIOD * HZ + 1) / HZ
    k = np.clip(np.floor(t / PERIOD).astype(int), 0, len(sticks) - 1)
    c = np.cos(2.0 * np.pi * (t - (k + 0.5) * PERIOD) / PERIOD)
    stuck = np.maximum(0.0, TOP * (1 - c) / 2 - DIP * (1 + c) / 2)
    near = TOP * (1 - c) / 2 + NEAR * (1 + c) / 2
    w = np.where(np.asarray(sticks)[k], stuck, near)
    return t, w + sigma * np.random.default_rng(seed).standard_normal(len(t))


PATTERN = [True, False, False, True, True, False, True, False, True, True] * 4  # 40 cycles


@pytest.mark.parametrize("sigma_rpm", [0.0, 0.2, 0.6])
def test_cycles_and_stuck_cycles_are_those_built_in(sigma_rpm: float) -> None:
    """The peaks at 0, T, ..., 40 T bound 40 cycles; 24 stick. The bit slows to 6 r/min in
    the other 16, far above noise (the threshold is 3 sigma, at least 1 r/min), so those
    are cycles, not sticks: a period between sticks would come out 1.6 T here."""
    t, w = cycles_signal(PATTERN, sigma_rpm * RPM, seed=7)
    f = measured_figures(MeasuredSeries(t_s=t, bit_speed_rad_s=w))
    s = f.bit
    assert s is not None
    assert s.regime == "stick_slip"
    assert s.cycles == len(PATTERN) and f.cycles == len(PATTERN)
    assert s.cycles_stuck == sum(PATTERN)
    assert s.period_s == pytest.approx(PERIOD, rel=1e-3)
    assert f.oscillation_period_s == s.period_s == s.oscillation_period_s
    assert s.n_events == 2 * sum(PATTERN)  # a stick and a break-away per sticking cycle
    # the threshold applied is the noise's (or the floor), and it is reported
    expected = max(STICK_THRESHOLD_RAD_S, NOISE_MULTIPLE * s.noise_floor_rad_s)
    assert s.stick_threshold_rad_s == pytest.approx(expected)
    assert s.stick_threshold_rule == ("floor" if expected == STICK_THRESHOLD_RAD_S else "noise")


def test_a_fixed_threshold_below_the_near_stops_still_finds_the_same_period() -> None:
    t, w = cycles_signal(PATTERN, 0.3 * RPM, seed=8)
    series = MeasuredSeries(t_s=t, bit_speed_rad_s=w)
    for thr_rpm in (1.0, 2.0, 4.0):
        s = measured_figures(series, stick_threshold_rad_s=thr_rpm * RPM).bit
        assert s is not None and s.stick_threshold_rule == "fixed"
        assert s.cycles == 40 and s.cycles_stuck == 24
        assert s.period_s == pytest.approx(PERIOD, rel=1e-3)
    # at 8 r/min the near-stops (6 r/min) are counted as sticks: every cycle sticks
    s = measured_figures(series, stick_threshold_rad_s=8.0 * RPM).bit
    assert s is not None and s.cycles_stuck == 40
    assert s.period_s == pytest.approx(PERIOD, rel=1e-3)


def test_noise_does_not_split_cycles() -> None:
    """Noise of 5 r/min on a flat-topped wave: a naive peak count would see hundreds of peaks
    on each top; the prominence and distance guards see one per cycle."""
    t = np.arange(0.0, 20.0, 1e-3)
    wave = 50.0 * RPM * np.clip(2.0 * np.sin(2 * np.pi * t / 0.5), -1.0, 1.0)
    x = 60.0 * RPM + wave + 5.0 * RPM * np.random.default_rng(9).standard_normal(len(t))
    osc = oscillation_of(t, x)
    assert osc is not None
    assert osc.cycles == 39  # peaks in each of the 40 periods, the first and last bound 39
    assert osc.period_s == pytest.approx(0.5, rel=2e-3)
    assert osc.acf_period_s == pytest.approx(0.5, rel=1e-2)


def test_cycles_stuck_counts_cycles_that_overlap_a_stick() -> None:
    peaks = np.array([0.0, 1.0, 2.0, 3.0, 4.0])
    stuck = np.array([[0.4, 0.6], [2.2, 2.3], [2.5, 2.6], [3.9, 4.5]])
    assert cycles_stuck(peaks, stuck) == 3  # cycles 0, 2, 3; cycle 1 holds none
    assert cycles_stuck(peaks, np.empty((0, 2))) == 0


@pytest.mark.parametrize("sigma", [0.01, 0.1, 1.0])
def test_noise_floor_of_white_noise_is_its_sigma(sigma: float) -> None:
    rng = np.random.default_rng(11)
    t = np.arange(20_000) / HZ
    # on a steady speed, and on a slow oscillation (its curvature is nothing at 1 kHz)
    for base in (np.full(len(t), 10.0), 10.0 + 5.0 * np.sin(2 * np.pi * t / 0.4)):
        x = base + sigma * rng.standard_normal(len(t))
        assert white_noise_sigma(x) == pytest.approx(sigma, rel=0.03)
        nf = noise_floor(t, x)
        assert nf.rest_s == 0.0 and nf.sigma_rad_s == pytest.approx(sigma, rel=0.03)


def test_noise_floor_of_a_still_bit_is_its_readout_spread() -> None:
    """A still bit read through white noise of 0.3 r/min: the rest spread (rms about zero)
    and the white estimate both find it; the threshold is then the 1 r/min floor. With an
    offset of 0.5 r/min on a filtered readout (smooth from sample to sample: white_noise
    sees nothing) only the rest spread finds it: rms sqrt(0.5^2 + 0.3^2)."""
    rng = np.random.default_rng(12)
    t = np.arange(10_000) / HZ
    white = 0.3 * RPM * rng.standard_normal(len(t))
    nf = noise_floor(t, white)
    assert nf.rest_s == pytest.approx(t[-1])
    assert nf.rest_rad_s == pytest.approx(0.3 * RPM, rel=0.03)
    assert stick_threshold(t, white).rule == "floor"
    # a moving average over 50 samples, rescaled to 0.3 r/min: coloured, smooth
    smooth = np.convolve(rng.standard_normal(len(t) + 49), np.ones(50) / 50, mode="valid")
    coloured = 0.5 * RPM + 0.3 * RPM * smooth / np.std(smooth)
    nf = noise_floor(t, coloured)
    assert nf.white_rad_s < 0.05 * RPM
    assert nf.sigma_rad_s == pytest.approx(math.hypot(0.5, 0.3) * RPM, rel=0.05)
    thr = stick_threshold(t, coloured)
    assert thr.rule == "noise" and thr.rad_s == pytest.approx(3 * nf.sigma_rad_s)
    # and the bit reads as stuck throughout: its readout never reaches the release speed
    s = measured_figures(MeasuredSeries(t_s=t, bit_speed_rad_s=coloured)).bit
    assert s is not None and s.regime == "stuck" and s.stick_fraction == 1.0
    assert np.max(np.abs(coloured)) < RELEASE_OF_THRESHOLD * thr.rad_s


def test_a_simulated_like_speed_gets_the_floor() -> None:
    """No noise at all (a simulated run's sampled speed): the threshold is the 1 r/min floor."""
    t, w = cycles_signal(PATTERN, 0.0, seed=0)
    thr = stick_threshold(t, w)
    assert thr.rule == "floor" and thr.rad_s == STICK_THRESHOLD_RAD_S
    assert thr.noise.sigma_rad_s < 0.1 * STICK_THRESHOLD_RAD_S
