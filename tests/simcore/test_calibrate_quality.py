"""The fit's verdict against truths the assessment cannot bias: a record against itself fits
with no error; a record against a copy that sticks three times as long, or one whose
period is a fifth shorter, is named for it; a hindcast's inputs reach the run as measured."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from simcore.results.figures import measured_from_result
from simcore.results.measured import MeasuredSeries
from simcore.solvers.dispatch import simulate
from simcore.spec.drive import ImposedSpeedDrive
from simcore.spec.options import OutputOptions
from simcore.studies.calibrate_hindcast import hindcast_case
from simcore.studies.calibrate_quality import assess
from simcore.studies.lab_rig import measure, rig_case

THRESHOLD = 0.05


def sawtooth(t: np.ndarray, period: float, stuck: float) -> np.ndarray:
    """A bit speed that sits at 0 for ``stuck`` of each period, then rises and falls."""
    phase = (t % period) / period
    slip = np.clip((phase - stuck) / (1.0 - stuck), 0.0, 1.0)
    return 4.0 * np.sin(np.pi * slip) ** 2


def series(period: float = 0.6, stuck: float = 0.1, n_s: float = 12.0) -> MeasuredSeries:
    t = np.arange(0.0, n_s, 0.002)
    w = sawtooth(t, period, stuck)
    return MeasuredSeries(t_s=t, bit_speed_rad_s=w, top_speed_rad_s=np.full_like(t, 1.5) + 0.1 * w)


def test_a_record_against_itself_fits_with_no_error() -> None:
    q = assess(series(), series(), THRESHOLD, waveform=True)
    assert q.verdict == "fits"
    assert all(abs(f.error_in_spread) < 1e-9 for f in q.figures if f.name != "waveform_correlation")
    assert q.figure("waveform_correlation").simulated == pytest.approx(1.0)
    assert q.cycles == 19  # whole 0.6 s cycles in 0 .. 11.998 s


def below_threshold(stuck: float) -> float:
    """The fraction of a period the sawtooth spends below the threshold: its stick, and
    both ends of its slip where ``4 sin^2`` is below it."""
    return stuck + (1 - stuck) * 2 * np.arcsin(np.sqrt(THRESHOLD / 4.0)) / np.pi


def test_more_stick_is_named() -> None:
    q = assess(series(stuck=0.1), series(stuck=0.4), THRESHOLD)
    stick = q.figure("stick_fraction")
    assert stick.measured == pytest.approx(below_threshold(0.1), abs=0.005)
    assert stick.simulated == pytest.approx(below_threshold(0.4), abs=0.005)
    ratio = below_threshold(0.4) / below_threshold(0.1)
    assert q.verdict == f"fits partly: the stick fraction is {ratio:.2g}x the measured"


def test_a_period_a_fifth_short_does_not_fit() -> None:
    q = assess(series(period=0.6), series(period=0.48), THRESHOLD)
    assert q.verdict == "does not fit: the period is 20 % short"


def test_a_model_that_never_sticks_does_not_fit() -> None:
    slipping = series(stuck=0.1)
    slipping = replace(slipping, bit_speed_rad_s=slipping.bit_speed_rad_s + 0.5)  # never at rest
    q = assess(series(stuck=0.1), slipping, THRESHOLD)
    assert q.verdict.startswith("does not fit: the model never sticks")


def test_a_hindcast_replays_the_measured_top_speed_and_wob() -> None:
    """With the drive imposed, the run's top speed is the record's (averaged onto the
    hindcast's input rate): the kinematic drive follows its schedule exactly."""
    record = measure(rig_case(duration_s=5.0), (2.0, 5.0), sample_hz=500.0)
    wob = 500.0 + 100.0 * np.sin(2 * np.pi * record.t_s)
    record = replace(record, wob_n=wob)
    case = hindcast_case(replace(rig_case(), drive=ImposedSpeedDrive(speed_rad_s=1.0),
                                 initial=None), record, warmup_s=1.0)  # fmt: skip
    assert case.duration_s == pytest.approx(1.0 + 3.0)
    assert case.wob_schedule.times_s[0] == pytest.approx(1.0, abs=0.005)
    run = simulate(case, output=OutputOptions(sample_hz=500.0))
    sim = measured_from_result(run).window(1.2, 3.8)
    t_record = sim.t_s - 1.0 + 2.0
    top = np.interp(t_record, record.t_s, record.top_speed_rad_s)
    # block means over 5 ms of a 1 %-noise signal: within a few noise widths
    assert np.max(np.abs(sim.top_speed_rad_s - top)) < 0.05 * np.ptp(top)
