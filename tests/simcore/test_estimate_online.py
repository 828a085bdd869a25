"""The live estimator against simulated truth and against itself run on the whole record.

The drive-case rig (two inertias on a DC motor's line) is simulated into stick-slip; its
surface signals go through a sensor filter and get noise; only they reach the filter, in
batches of uneven sizes. Truths the code cannot bias: the simulated bit speed's stuck
intervals (the stored rule, simcore.results.threshold.stuck_intervals, on the truth), and the
same recursion run on the whole record at once.
"""

from __future__ import annotations

import numpy as np
import pytest

from simcore import OutputOptions, SimulationCase, simulate
from simcore.errors import ParameterError
from simcore.estimate import EstimateOptions
from simcore.estimate.online import (
    END,
    ONSET,
    carry_state,
    filter_record,
    open_filter,
    provisional_filter,
    step,
)
from simcore.results.figures import measured_from_result
from simcore.results.measured import MeasuredSeries
from simcore.results.threshold import stuck_intervals
from simcore.spec.drive import MotorLineDrive
from simcore.spec.field_string import field_5in_8half
from tests.helpers import sensed
from tests.simcore.drive_cases import STRIBECK, WOB, rig

HZ = 100.0
TAU_S = 0.02


@pytest.fixture(scope="module")
def record() -> tuple[MeasuredSeries, MeasuredSeries]:
    case = SimulationCase(rig(), STRIBECK, MotorLineDrive(10.0, 3.0), WOB, 40.0)
    truth = measured_from_result(simulate(case, output=OutputOptions(sample_hz=HZ))).window(
        20.0, 40.0
    )
    return truth, sensed(truth, TAU_S, 0.02, 0.05)


def stream(series: MeasuredSeries, sizes: list[int], options: EstimateOptions):
    t, w, tq = series.t_s, np.asarray(series.top_speed_rad_s), np.asarray(series.surface_torque_nm)
    first = MeasuredSeries(t_s=t[: sizes[0]], top_speed_rad_s=w[: sizes[0]],
                           surface_torque_nm=tq[: sizes[0]])  # fmt: skip
    filt, state = open_filter(rig(), HZ, first, options)
    start, batches = 0, []
    i = 0
    while start < len(t):
        n = sizes[i % len(sizes)]
        state, out = step(filt, state, t[start : start + n], w[start : start + n],
                          tq[start : start + n])  # fmt: skip
        batches.append(out)
        start += n
        i += 1
    return filt, state, batches


def test_batches_give_the_whole_record_filter(record) -> None:
    _, sensed_series = record
    options = EstimateOptions(sensor_time_constant_s=TAU_S)
    filt, state, batches = stream(sensed_series, [37, 1, 100, 7, 250], options)
    _, state0 = open_filter(rig(), HZ, MeasuredSeries(
        t_s=sensed_series.t_s[:37], top_speed_rad_s=sensed_series.top_speed_rad_s[:37],
        surface_torque_nm=sensed_series.surface_torque_nm[:37]), options)  # fmt: skip
    y = np.column_stack([sensed_series.top_speed_rad_s, sensed_series.surface_torque_nm])
    whole = filter_record(filt, state0, y)
    got = np.concatenate([b.values["bit_speed"] for b in batches])
    assert got.shape == (len(y),)
    np.testing.assert_allclose(got, whole[:, 0], rtol=0, atol=1e-12)
    assert state.samples == len(y) and state.late == 0 and state.missing == 0


def test_events_match_the_true_stick_slip(record) -> None:
    """Onset and end against the simulated bit's own stuck intervals under the same rule and
    threshold (the filter's, raised above its noise). A causal filter learns of a break-away
    only when the released twist reaches the surface: its ends lag, measured 0.04-0.11 s on
    this 0.69 s cycle (docs/model.md); the first second is the filter's start-up."""
    truth, sensed_series = record
    options = EstimateOptions(sensor_time_constant_s=TAU_S)
    filt, state, batches = stream(sensed_series, [50, 13, 100], options)
    settled = truth.t_s[0] + 1.0
    events = [e for b in batches for e in b.events if e.t_s > settled]
    onsets = np.array([e.t_s for e in events if e.kind == ONSET])
    ends = np.array([e.t_s for e in events if e.kind == END])
    if ends[0] < onsets[0]:  # the end of an interval opened in the start-up
        ends = ends[1:]
    true = stuck_intervals(truth.t_s, np.asarray(truth.bit_speed_rad_s), filt.threshold_rad_s)
    true = true[true[:, 0] > settled]
    period = float(np.mean(np.diff(true[:, 0])))
    assert len(true) >= 20
    assert len(onsets) == len(true)
    assert len(ends) == len(true) - int(state.stuck)
    assert np.max(np.abs(onsets - true[:, 0])) <= 0.1 * period
    lag = ends - true[: len(ends), 1]
    assert np.all(lag > -0.1 * period) and np.all(lag < 0.2 * period)
    # severity of the trailing window: a stick-slip bit's SSI is near 1
    last = batches[-1]
    assert last.ssi is not None and last.ssi > 0.8
    w_true = np.asarray(truth.bit_speed_rad_s)[-len(state.recent) :]
    true_fraction = float(np.mean(np.abs(w_true) < filt.threshold_rad_s))
    assert last.stick_fraction == pytest.approx(true_fraction, abs=0.05)


def test_the_events_are_the_stored_rule_on_the_filtered_speed(record) -> None:
    _, sensed_series = record
    filt, _, batches = stream(sensed_series, [64, 3], EstimateOptions(sensor_time_constant_s=TAU_S))
    t = np.concatenate([b.t_s for b in batches])
    w = np.concatenate([b.values["bit_speed"] for b in batches])
    stored = stuck_intervals(t, w, filt.threshold_rad_s)
    events = [e for b in batches for e in b.events]
    onsets = [e.t_s for e in events if e.kind == ONSET]
    ends = [e.t_s for e in events if e.kind == END]
    np.testing.assert_allclose(onsets, stored[: len(onsets), 0], atol=1e-12)
    np.testing.assert_allclose(ends, stored[: len(ends), 1], atol=1e-12)


def test_late_repeated_and_missing_samples(record) -> None:
    _, s = record
    options = EstimateOptions(sensor_time_constant_s=TAU_S)
    t, w, tq = s.t_s, np.asarray(s.top_speed_rad_s), np.asarray(s.surface_torque_nm)
    first = MeasuredSeries(t_s=t[:20], top_speed_rad_s=w[:20], surface_torque_nm=tq[:20])
    filt, state = open_filter(rig(), HZ, first, options)
    state, _ = step(filt, state, t[:100], w[:100], tq[:100])
    # a batch that repeats 10 old samples, then skips 5
    idx = np.r_[90:100, 105:200]
    state, out = step(filt, state, t[idx], w[idx], tq[idx])
    assert out.late == 10 and out.missing == 5 and len(out.t_s) == 95
    assert state.samples == 195
    # the skipped samples are predictions: the filter goes on close to the full record's
    _, ref = open_filter(rig(), HZ, first, options)
    whole = filter_record(filt, ref, np.column_stack([w, tq])[:200])
    assert np.max(np.abs(out.values["bit_speed"][-50:] - whole[150:200, 0])) < 0.05 * np.ptp(w)
    assert out.ssi is None  # the window restarts after the missing samples


def test_a_distributed_string_is_refused_with_the_limit_named() -> None:
    first = MeasuredSeries(t_s=np.arange(20) / HZ, top_speed_rad_s=np.ones(20),
                           surface_torque_nm=np.ones(20))  # fmt: skip
    with pytest.raises(ParameterError, match="at most 12 elements"):
        open_filter(field_5in_8half(), HZ, first)
    with pytest.raises(ParameterError, match="at least 16"):
        open_filter(rig(), HZ, MeasuredSeries(t_s=np.arange(5) / HZ,
                    top_speed_rad_s=np.ones(5), surface_torque_nm=np.ones(5)))  # fmt: skip


@pytest.mark.parametrize("tau_s", [0.0, TAU_S])
def test_a_shared_plan_gives_the_offline_design(record, tau_s) -> None:
    """The plan (the model and rate's discrete model for unit noise, shared by streams) and
    a batch's scales give the design :func:`kalman.design` makes from scratch: the same
    Riccati solution and gain, to rounding, for the rig and a 12-element lumped chain."""
    from dataclasses import replace

    from simcore import Bit, DrillString
    from simcore.estimate.chain import chain_state_space
    from simcore.estimate.kalman import design
    from simcore.estimate.online import _design, filter_plan
    from simcore.estimate.signals import surface_signals

    _, sensed_series = record
    first = MeasuredSeries(t_s=sensed_series.t_s[:64],
                           top_speed_rad_s=sensed_series.top_speed_rad_s[:64],
                           surface_torque_nm=sensed_series.surface_torque_nm[:64])  # fmt: skip
    signals = surface_signals(first)
    signals = replace(signals, t_s=signals.t_s[0] + np.arange(len(signals.t_s)) / HZ)
    chain = DrillString.from_lumped(
        drive_inertia_kg_m2=0.5, bit_inertia_kg_m2=0.1, stiffness_nm_per_rad=[40.0] * 11,
        damping_nms_per_rad=[0.05] * 11, bit=Bit(radius_m=0.02, damping_nms_per_rad=0.5),
        pipe_inertia_kg_m2=[0.05] * 10, drive_damping_nms_per_rad=0.0, name="12-element chain",
    )  # fmt: skip
    for string in (rig(), chain):
        plan = filter_plan(string, HZ, tau_s)
        ss = chain_state_space(string, tau_s)
        for t_bt in (1e-3, 0.1, 10.0):
            want, got = design(string, ss, signals, t_bt), _design(plan, signals, t_bt)
            for name in ("ad", "p_pred", "gain"):
                a, b = getattr(want, name), getattr(got, name)
                assert np.max(np.abs(a - b)) <= 1e-9 * np.max(np.abs(a)), (string.name, name)


def test_a_plan_of_another_rate_is_refused(record) -> None:
    from simcore.estimate.online import filter_plan

    _, s = record
    first = MeasuredSeries(t_s=s.t_s[:40], top_speed_rad_s=s.top_speed_rad_s[:40],
                           surface_torque_nm=s.surface_torque_nm[:40])  # fmt: skip
    with pytest.raises(ParameterError, match="plan"):
        open_filter(rig(), HZ, first, plan=filter_plan(rig(), 2 * HZ))


def _head(series: MeasuredSeries, n: int) -> MeasuredSeries:
    return MeasuredSeries(t_s=series.t_s[:n], top_speed_rad_s=series.top_speed_rad_s[:n],
                          surface_torque_nm=series.surface_torque_nm[:n])  # fmt: skip


def test_carrying_the_state_keeps_the_physical_state(record) -> None:
    """The provisional and the full design scale the chain's state by different signal
    scales: the carried state is the same physical one (every estimated quantity the same),
    and the full design then forgets where it started as its closed loop ``(I - K C) A``
    contracts (its spectral radius, taken from the design, bounds the difference's decay)."""
    _, s = record
    options = EstimateOptions(sensor_time_constant_s=TAU_S)
    prov, state = provisional_filter(rig(), HZ, _head(s, 5), options)
    full, state_full = open_filter(rig(), HZ, _head(s, 40), options)
    t, w, tq = s.t_s, s.top_speed_rad_s, s.surface_torque_nm
    state, _ = step(prov, state, t[:60], w[:60], tq[:60])
    carried = carry_state(prov, state, full)
    np.testing.assert_allclose(full.rows @ carried.x, prov.rows @ state.x, rtol=1e-12)
    assert (carried.k_next, carried.stuck, carried.samples) == (60, state.stuck, 60)
    # from here, the switched stream against the full design run from the first sample
    state_full, _ = step(full, state_full, t[:60], w[:60], tq[:60])
    _, a = step(full, carried, t[60:460], w[60:460], tq[60:460])
    _, b = step(full, state_full, t[60:460], w[60:460], tq[60:460])
    d = full.design
    closed = (np.eye(len(d.scale)) - d.gain @ d.cm) @ d.ad
    rho = float(np.max(np.abs(np.linalg.eigvals(closed))))
    assert rho < 1.0
    gap = np.abs(a.values["bit_speed"] - b.values["bit_speed"])
    # 400 samples later the start is forgotten to rounding, as fast as rho allows or faster
    assert gap[-1] <= max(gap[0], 1e-9) * max(rho**300, 1e-12) + 1e-9
    with pytest.raises(ParameterError, match="design"):
        later, _ = open_filter(rig(), HZ, MeasuredSeries(t_s=t[10:50], top_speed_rad_s=w[10:50],
                                                         surface_torque_nm=tq[10:50]), options)  # fmt: skip
        carry_state(prov, state, later)


def test_a_provisional_filter_sees_the_stick_slip_from_its_first_batch(record) -> None:
    """Started on a batch of 3 samples (noise levels taken as a surface sensor's order of
    magnitude) or of 10 (read off them), the provisional filter alone follows the simulated
    bit over 20 s nearly as the full design of 40 samples does: waveform correlation against
    the truth within 5 % of the full design's (measured 0.737 from 3 samples, 0.771 from 10,
    against 0.771), the stick fraction within 0.05 of the truth's (measured 0.007 and 0.039,
    0.004 for the full design: the provisional one runs for a stream's first tenths of a
    second only)."""
    truth, s = record
    options = EstimateOptions(sensor_time_constant_s=TAU_S)
    true_w = np.asarray(truth.bit_speed_rad_s)
    settled = truth.t_s >= truth.t_s[0] + 1.0

    def against_truth(filt, state) -> tuple[float, float]:
        _, out = step(filt, state, s.t_s, s.top_speed_rad_s, s.surface_torque_nm)
        w = out.values["bit_speed"][settled]
        thr = filt.threshold_rad_s
        stuck = np.mean(np.abs(w) < thr) - np.mean(np.abs(true_w[settled]) < thr)
        return float(np.corrcoef(w, true_w[settled])[0, 1]), float(abs(stuck))

    full_corr, full_gap = against_truth(*open_filter(rig(), HZ, _head(s, 40), options))
    for first in (3, 10):
        corr, gap = against_truth(*provisional_filter(rig(), HZ, _head(s, first), options))
        assert corr >= 0.95 * full_corr and gap <= 0.05, (first, corr, full_corr, gap, full_gap)


def test_a_provisional_filter_needs_one_sample() -> None:
    with pytest.raises(ParameterError, match="samples"):
        provisional_filter(rig(), HZ, MeasuredSeries(t_s=np.array([]),
                                                     top_speed_rad_s=np.array([]),
                                                     surface_torque_nm=np.array([])))  # fmt: skip
