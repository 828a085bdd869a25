"""The bit's speed live: the forward Kalman filter stepped batch by batch, and stick-slip
events as they happen.

A stored log is smoothed (:mod:`.kalman`: each sample uses the whole record); a live well has
no future samples, so the live estimate is the same model's *filter*: the same chain, the
same random-walk bit torque, the same steady gain, stepped one sample at a time with its
state carried from one batch to the next. Streaming a record in batches gives the filter of
the whole record at once, to the last bit (the same recursion, :func:`filter_record`).

* :func:`filter_plan` is what the model and the sample rate fix alone (the chain's discrete
  model for unit noise): streams of one model at one rate share it. :func:`open_filter`
  fixes the rest of the design from the first batch (its noise levels and scales,
  as :func:`.kalman.design` reads them off a record), :func:`step` advances a frozen
  :class:`OnlineState` by a batch and hands back the new state and the batch's output.
* Samples sit on the stream's grid ``t0 + k dt``. A missing grid sample is a prediction
  without a measurement (the filter's own rule for a missing observation); a sample at or
  before the last one taken cannot be placed any more (a filter does not go back) and is
  counted as late, never used.
* Stick-slip onset and end follow the rule :func:`simcore.results.threshold.stuck_intervals`
  applies to a stored record, on the filtered bit speed's piecewise-linear interpolant:
  onset where ``|w|`` falls below the threshold; the end, at the last upward crossing of the
  threshold, is declared once ``|w|`` reaches ``RELEASE_OF_THRESHOLD`` times it (before that
  it may be noise on a stuck bit). So the live events are the stored rule's intervals, each
  known as soon as the data can tell it. Intervals never reach across a missing sample.
* Severity over a trailing window: the SSI ``(w_max - w_min) / (2 w_mean)``
  (:func:`simcore.results.metrics.ssi`) and the fraction of the window's samples below the
  threshold, of the filtered bit speed.

docs/model.md, "Seeing downhole live".
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ..errors import ParameterError, check_positive
from ..results.measured import MeasuredSeries
from ..results.metrics import ssi
from ..results.severity import DEFAULT_WINDOW_S
from ..results.threshold import RELEASE_OF_THRESHOLD, below_band
from ..spec.drillstring import DrillString
from .chain import ChainStateSpace, chain_state_space, fastest_free_period_s
from .kalman import (
    TIME_FACTORS,
    Design,
    _output_rows,
    _scales,
    discretise,
    initial_state,
    signal_scales,
    steady_gain,
    unit_process_noise,
)
from .online_loop import filter_run
from .options import MAX_LUMPED_ELEMENTS, EstimateOptions
from .signals import SurfaceSignals, noise_std, surface_signals

# the first batch must hold this many samples: its noise levels come from second differences
MIN_FIRST_BATCH = 16
# a provisional filter (the stream's first batch) reads noise levels off this many samples
# or more; below, it takes this fraction of each signal's mean magnitude (a surface sensor's
# order of magnitude) until the full design replaces it
MIN_NOISE_SAMPLES = 8
PROVISIONAL_NOISE_RELATIVE = 1e-2
ONSET = "onset"
END = "end"


@dataclass(frozen=True)
class OnlineFilter:
    """What does not change while a stream runs: the design and the rules.

    Attributes:
        design: the discrete model and steady gain (:class:`.kalman.Design`).
        rows: the estimated quantities' rows over the scaled state (bit speed, torque on
            bit, rock torque, twist).
        std: their filtered stationary standard deviations.
        t0_s, dt_s: the grid ``t0 + k dt`` [s].
        threshold_rad_s, release: the stick rule.
        window: the severity window in samples.
    """

    design: Design
    rows: np.ndarray
    std: np.ndarray
    t0_s: float
    dt_s: float
    threshold_rad_s: float
    release: float
    window: int


@dataclass(frozen=True)
class OnlineState:
    """The filter's state between batches (replaced, never changed).

    Attributes:
        k_next: grid index of the next sample the filter expects.
        x: the predicted (scaled) state at ``k_next``.
        last_t_s, last_w: the last estimated sample (time, bit speed), None before any.
        stuck: the bit is in a stuck interval; ``onset_s`` its start; ``end_s`` the last
            upward crossing of the threshold inside it (its end if the speed now reaches
            the release speed), None while below.
        recent: the last ``window`` estimated bit speeds (NaN before there are that many).
        samples, missing, late: samples used, grid samples predicted without one, samples
            that came at or before the last one used.
    """

    k_next: int
    x: np.ndarray
    last_t_s: float | None
    last_w: float
    stuck: bool
    onset_s: float | None
    end_s: float | None
    recent: np.ndarray
    samples: int = 0
    missing: int = 0
    late: int = 0


@dataclass(frozen=True)
class StickEvent:
    kind: str  # ONSET or END
    t_s: float
    duration_s: float | None = None  # an end's stuck interval

    def to_dict(self) -> dict[str, object]:
        return {"kind": self.kind, "t_s": self.t_s, "duration_s": self.duration_s}


@dataclass(frozen=True)
class OnlineBatch:
    """One batch's output: the estimate at each sample used, the events it settled and the
    severity of the trailing window at its last sample (None: window not full, or a bit
    whose mean speed is not positive)."""

    t_s: np.ndarray
    values: dict[str, np.ndarray]
    std: dict[str, float]
    events: tuple[StickEvent, ...]
    ssi: float | None
    stick_fraction: float | None
    late: int
    missing: int


NAMES = ("bit_speed", "bit_torque", "rock_torque", "twist")


@dataclass(frozen=True)
class FilterPlan:
    """What a stream's filter owes to its model and sample rate alone, no sample in it: the
    chain's state space, its transition over one step and its discrete process noise for a
    torque scale of 1 N m and a random-walk time of 1 s (in SI: a design scales both to its
    batch, :func:`_design`), the output rows, the random walk's base time."""

    string: DrillString
    sample_hz: float
    sensor_time_constant_s: float
    ss: ChainStateSpace
    ad: np.ndarray
    qd_unit: np.ndarray
    rows: np.ndarray
    base_t_bt_s: float


def filter_plan(
    string: DrillString, sample_hz: float, sensor_time_constant_s: float = 0.0
) -> FilterPlan:
    """The plan of :class:`FilterPlan` for ``string`` at ``sample_hz``.

    Raises:
        ParameterError: a distributed string, a rate that is not positive.
    """
    check_positive("sample_hz", sample_hz, "Hz")
    check_streamable(string)
    ss = chain_state_space(string, sensor_time_constant_s)
    ad, qd = discretise(ss.a, np.diag(unit_process_noise(string, ss)), 1.0 / sample_hz)
    return FilterPlan(
        string=string,
        sample_hz=float(sample_hz),
        sensor_time_constant_s=float(sensor_time_constant_s),
        ss=ss,
        ad=ad,
        qd_unit=qd,
        rows=_output_rows(string, ss),
        base_t_bt_s=0.1 * fastest_free_period_s(string),
    )


def _design(plan: FilterPlan, signals: SurfaceSignals, t_bt: float) -> Design:
    """:func:`.kalman.design` from the plan: the discrete model is linear in the noise's
    scale and similar under the state's scaling ``x = S x~`` (``expm(S^-1 A S) = S^-1
    expm(A) S``), so only the Riccati equation is solved per batch."""
    t_scale, w_scale = signal_scales(signals)
    s = _scales(plan.string, plan.ss, w_scale, t_scale)
    ad = plan.ad * s[None, :] / s[:, None]
    qd = plan.qd_unit * (t_scale**2 / t_bt) / (s[:, None] * s[None, :])
    cm = plan.ss.c * s[None, :]
    return steady_gain(t_bt, s, ad, qd, cm, signals)


def open_filter(
    string: DrillString,
    sample_hz: float,
    first: MeasuredSeries,
    options: EstimateOptions | None = None,
    *,
    window_s: float = DEFAULT_WINDOW_S,
    plan: FilterPlan | None = None,
) -> tuple[OnlineFilter, OnlineState]:
    """The filter for ``string`` at ``sample_hz``, designed on the first batch ``first`` (its
    top speed and surface torque: their noise unless ``options`` gives it, their scales),
    and its state before the first sample (steady rotation at ``first``'s first sample).
    ``plan``: :func:`filter_plan`'s for this string, rate and sensor (made here if absent).

    The random walk's time is ``options.bit_torque_time_s``, else the offline rule's
    choice (:data:`.kalman.TIME_FACTORS` times a tenth of the chain's fastest free period)
    by the likelihood of the first batch's innovations: the only record a live filter has
    seen when it starts. The stick threshold is raised to ``band_sigma`` times the filtered
    bit speed's standard deviation where that is wider (as the wave inversion's is).

    Raises:
        ParameterError: a distributed string (more than MAX_LUMPED_ELEMENTS elements), a
            first batch shorter than MIN_FIRST_BATCH or without both surface signals, a
            plan of another string, rate or sensor.
    """
    options, plan = _checked(string, sample_hz, options, window_s, plan)
    if len(first.t_s) < MIN_FIRST_BATCH:
        raise ParameterError(
            "samples", f"{len(first.t_s)} in the first batch", f"at least {MIN_FIRST_BATCH}"
        )
    signals = surface_signals(first, options.speed_noise_rad_s, options.torque_noise_nm)
    dt = 1.0 / sample_hz
    signals = replace(signals, t_s=signals.t_s[0] + dt * np.arange(len(signals.t_s)))
    x0 = initial_state(string, plan.ss, float(signals.speed_rad_s[0]), float(signals.torque_nm[0]))
    if options.bit_torque_time_s is not None:
        d = _design(plan, signals, options.bit_torque_time_s)
    else:
        y = np.column_stack([signals.speed_rad_s, signals.torque_nm])
        trials = [_design(plan, signals, f * plan.base_t_bt_s) for f in TIME_FACTORS]
        d = max(trials, key=lambda t: t.log_likelihood(y, x0 / t.scale))
    return _opened(plan, d, float(first.t_s[0]), x0, options, window_s)


def provisional_filter(
    string: DrillString,
    sample_hz: float,
    first: MeasuredSeries,
    options: EstimateOptions | None = None,
    *,
    window_s: float = DEFAULT_WINDOW_S,
    plan: FilterPlan | None = None,
) -> tuple[OnlineFilter, OnlineState]:
    """A filter to start a stream on at its first batch, however short, while
    :func:`open_filter`'s design waits for :data:`MIN_FIRST_BATCH` samples or more.

    One Riccati equation instead of five and their likelihoods: the random walk's time is
    ``options.bit_torque_time_s`` or the slowest of :data:`.kalman.TIME_FACTORS` (the one
    the likelihood chose on every record measured: docs/model.md); the noise levels are
    the options' where given, else read off the batch's second differences where it holds
    at least :data:`MIN_NOISE_SAMPLES`, else :data:`PROVISIONAL_NOISE_RELATIVE` of each
    signal's mean magnitude (:func:`.kalman.signal_scales`, the state's scales). Its grid
    and its state before the first sample are the ones :func:`open_filter` gives the same
    first samples, so :func:`carry_state` moves the stream onto the full design whenever it is
    ready. docs/model.md, "Seeing downhole live".

    Raises:
        ParameterError: as :func:`open_filter`, for a batch of no sample.
    """
    options, plan = _checked(string, sample_hz, options, window_s, plan)
    n = len(first.t_s)
    if n < 1 or first.top_speed_rad_s is None or first.surface_torque_nm is None:
        raise ParameterError("samples", f"{n} in the first batch", "at least 1 with both signals")
    w = np.asarray(first.top_speed_rad_s, dtype=np.float64)
    tq = np.asarray(first.surface_torque_nm, dtype=np.float64)
    t = float(first.t_s[0]) + (1.0 / sample_hz) * np.arange(n)
    raw = SurfaceSignals(t_s=t, speed_rad_s=w, torque_nm=tq, speed_noise_rad_s=0.0,
                         torque_noise_nm=0.0, resampled=False)  # fmt: skip
    t_scale, w_scale = signal_scales(raw)

    def noise(given: float | None, x: np.ndarray, scale: float) -> float:
        if given is not None:
            return given
        return noise_std(x) if n >= MIN_NOISE_SAMPLES else PROVISIONAL_NOISE_RELATIVE * scale

    signals = replace(raw, speed_noise_rad_s=noise(options.speed_noise_rad_s, w, w_scale),
                      torque_noise_nm=noise(options.torque_noise_nm, tq, t_scale))  # fmt: skip
    t_bt = options.bit_torque_time_s
    if t_bt is None:
        t_bt = TIME_FACTORS[-1] * plan.base_t_bt_s
    x0 = initial_state(string, plan.ss, float(w[0]), float(tq[0]))
    return _opened(plan, _design(plan, signals, t_bt), float(first.t_s[0]), x0, options, window_s)


def carry_state(old: OnlineFilter, state: OnlineState, new: OnlineFilter) -> OnlineState:
    """``state``, stepped by ``old``, as ``new``'s: the same physical state (each design
    scales the chain's state by its own signal scales), the same grid and stick rule's
    memory. The stream goes on from the sample it has reached with ``new``'s gain.

    Raises:
        ParameterError: ``new`` on another grid or severity window than ``old``.
    """
    if (new.t0_s, new.dt_s, new.window) != (old.t0_s, old.dt_s, old.window):
        raise ParameterError("design", "another grid or window", "the stream's own")
    return replace(state, x=state.x * (old.design.scale / new.design.scale))


def _checked(
    string: DrillString,
    sample_hz: float,
    options: EstimateOptions | None,
    window_s: float,
    plan: FilterPlan | None,
) -> tuple[EstimateOptions, FilterPlan]:
    options = options or EstimateOptions()
    check_positive("sample_hz", sample_hz, "Hz")
    check_positive("severity_window_s", window_s, "s")
    check_streamable(string)
    if plan is None:
        return options, filter_plan(string, sample_hz, options.sensor_time_constant_s)
    if (plan.string, plan.sample_hz, plan.sensor_time_constant_s) != (
        string,
        float(sample_hz),
        float(options.sensor_time_constant_s),
    ):
        raise ParameterError("plan", "another string, rate or sensor", "this stream's plan")
    return options, plan


def _opened(
    plan: FilterPlan,
    d: Design,
    t0_s: float,
    x0: np.ndarray,
    options: EstimateOptions,
    window_s: float,
) -> tuple[OnlineFilter, OnlineState]:
    """The filter of design ``d`` on the grid from ``t0_s`` and its state before the first
    sample, ``x0`` in SI."""
    ss = plan.ss
    rows = plan.rows * d.scale[None, :]
    p_filt = (np.eye(ss.n_states) - d.gain @ d.cm) @ d.p_pred
    std = np.sqrt(np.maximum(np.diag(rows @ p_filt @ rows.T), 0.0))
    window = max(int(round(window_s * plan.sample_hz)), 3)
    filt = OnlineFilter(
        design=d,
        rows=rows,
        std=std,
        t0_s=t0_s,
        dt_s=1.0 / plan.sample_hz,
        # a threshold inside the estimate's own noise would count stops that are not there
        threshold_rad_s=max(options.stick_threshold_rad_s, options.band_sigma * float(std[0])),
        release=RELEASE_OF_THRESHOLD,
        window=window,
    )
    state = OnlineState(
        k_next=0,
        x=x0 / d.scale,
        last_t_s=None,
        last_w=float("nan"),
        stuck=False,
        onset_s=None,
        end_s=None,
        recent=np.full(window, np.nan),
    )
    return filt, state


def check_streamable(string: DrillString) -> None:
    """Raises ParameterError for a string the live filter does not take: a distributed one
    (a geometry's, or more than MAX_LUMPED_ELEMENTS elements)."""
    if string.depth_m is not None or string.n_elements > MAX_LUMPED_ELEMENTS:
        raise ParameterError(
            "model.string",
            f"{string.n_elements} elements",
            f"a lumped chain of at most {MAX_LUMPED_ELEMENTS} elements (a live stream uses the "
            "Kalman filter; a distributed string is estimated offline, stickslip estimate)",
        )


def step(
    filt: OnlineFilter,
    state: OnlineState,
    t_s: np.ndarray,
    speed_rad_s: np.ndarray,
    torque_nm: np.ndarray,
) -> tuple[OnlineState, OnlineBatch]:
    """Advance ``state`` by a batch (times ascending, as a tidied log's) and return the new
    state and the batch's output."""
    d = filt.design
    ad, cm, gain = d.ad, d.cm, d.gain
    k_of = np.rint((np.asarray(t_s, dtype=np.float64) - filt.t0_s) / filt.dt_s).astype(np.int64)
    # each sample's measurement as one row: the same two floats np.array([w, tq]) would hold
    y = np.column_stack([np.asarray(speed_rad_s, dtype=np.float64),
                         np.asarray(torque_nm, dtype=np.float64)])  # fmt: skip
    x, k_next = state.x, state.k_next
    xs = np.empty((len(k_of), len(state.x)))
    t0, dt = filt.t0_s, filt.dt_s
    late = missing = 0
    if len(k_of) and k_of[0] == k_next and np.all(np.diff(k_of) == 1):
        # the usual batch, each sample the grid's next: the loop below compiled, the same
        # products in the same order
        c = np.ascontiguousarray
        x = filter_run(c(ad), c(cm), c(gain), c(x), y, xs)
        kept_t = (t0 + k_of * dt).tolist()
        n = len(kept_t)
        k_next = int(k_of[-1]) + 1
    else:
        x, kept_t, n, late, missing, k_next = _filter_loop(filt, x, k_next, k_of, y, xs)
    xs = xs[:n]
    ts = np.array([v for v in kept_t if v == v]) if missing else np.array(kept_t)
    est = xs @ filt.rows.T
    w_est = est[:, 0]
    new_state, events = _detect(filt, state, kept_t, w_est)
    recent = np.concatenate([state.recent, w_est])[-filt.window :]
    if missing:
        # a window never reaches across a missing sample: it fills again from here
        after = w_est[_before_last_break(kept_t) :]
        recent = np.concatenate([np.full(filt.window, np.nan), after])[-filt.window :]
    full = bool(np.all(np.isfinite(recent)))
    severity = ssi(float(recent.max()), float(recent.min()), float(recent.mean())) if full else None
    fraction = float(np.mean(np.abs(recent) < filt.threshold_rad_s)) if full else None
    new_state = replace(
        new_state,
        k_next=k_next,
        x=x,
        recent=recent,
        samples=state.samples + len(ts),
        missing=state.missing + missing,
        late=state.late + late,
    )
    batch = OnlineBatch(
        t_s=ts,
        values={n: est[:, i] for i, n in enumerate(NAMES)},
        std={n: float(filt.std[i]) for i, n in enumerate(NAMES)},
        events=events,
        ssi=severity,
        stick_fraction=fraction,
        late=late,
        missing=missing,
    )
    return new_state, batch


def _filter_loop(filt: OnlineFilter, x: np.ndarray, k_next: int, k_of: np.ndarray,
                 y: np.ndarray, xs: np.ndarray) -> tuple[np.ndarray, list[float], int, int, int, int]:  # fmt: skip
    """The recursion sample by sample through late ones (skipped) and missing ones
    (predicted without a measurement, a NaN in the times marking the break): the filtered
    states into ``xs``; returns the next prediction, the times, how many, late, missing and
    the next grid index."""
    d = filt.design
    ad, cm, gain = d.ad, d.cm, d.gain
    t0, dt = filt.t0_s, filt.dt_s
    kept_t: list[float] = []
    n = late = missing = 0
    last_k = k_next - 1
    for i, k in enumerate(k_of.tolist()):
        if k <= last_k:
            late += 1
            continue
        if k > k_next:  # missing grid samples: predictions without a measurement
            x = np.linalg.matrix_power(ad, k - k_next) @ x
            missing += k - k_next
            kept_t.append(np.nan)  # marks the break for the stick rule
        x = x + gain @ (y[i] - cm @ x)
        kept_t.append(t0 + k * dt)
        xs[n] = x
        n += 1
        x = ad @ x
        k_next = k + 1
        last_k = k
    return x, kept_t, n, late, missing, k_next


def _before_last_break(kept_t: list[float]) -> int:
    """How many estimated samples come before the last break marker."""
    n = seen = 0
    for v in kept_t:
        if np.isnan(v):
            n = seen
        else:
            seen += 1
    return n


def _detect(
    filt: OnlineFilter, state: OnlineState, kept_t: list[float], w: np.ndarray
) -> tuple[OnlineState, tuple[StickEvent, ...]]:
    """The stick rule of :func:`stuck_intervals` over the new samples (module docstring)."""
    thr, release = filt.threshold_rad_s, filt.release * filt.threshold_rad_s
    stuck, onset, end = state.stuck, state.onset_s, state.end_s
    t_prev, w_prev = state.last_t_s, state.last_w
    events: list[StickEvent] = []
    # below_band is elementwise: one call over each sample and the one before it (the
    # batch's first after the state's last) instead of a call per sample, which was most of
    # a batch's time; a pair after a break is never read (t_prev is None there)
    w_list = w.tolist()
    lo_list = hi_list = w_list
    if thr > 0.0 and w_list:
        x0s, x1s = below_band(np.array([w_prev, *w_list[:-1]]), w, thr)
        lo_list, hi_list = x0s.tolist(), x1s.tolist()
    i = 0
    for t in kept_t:
        if t != t:  # NaN, a missing sample: no interval spans it; an open stick ends there
            if stuck and onset is not None and t_prev is not None:
                stop = end if end is not None else t_prev
                events.append(StickEvent(END, stop, stop - onset))
            stuck, onset, end, t_prev = False, None, None, None
            continue
        wi = w_list[i]
        if t_prev is not None and thr > 0.0:
            x0, x1 = lo_list[i], hi_list[i]  # the pair (w_prev, wi): a break resets t_prev
            h = t - t_prev
            if x1 > x0:  # part of this interval is below the threshold
                if not stuck:
                    stuck, onset = True, t_prev + x0 * h
                    events.append(StickEvent(ONSET, onset))
                end = t_prev + x1 * h if x1 < 1.0 else None
            elif stuck and end is None:
                end = t_prev  # rose above exactly at the sample (a flat or touching step)
            if stuck and end is not None and abs(wi) >= release and t > end:
                assert onset is not None
                events.append(StickEvent(END, end, end - onset))
                stuck, onset, end = False, None, None
        i += 1
        t_prev, w_prev = t, wi
    new = replace(
        state,
        stuck=stuck,
        onset_s=onset,
        end_s=end,
        last_t_s=t_prev,
        last_w=w_prev if t_prev is not None else float("nan"),
    )
    return new, tuple(events)


def filter_record(filt: OnlineFilter, state: OnlineState, y: np.ndarray) -> np.ndarray:
    """The filtered estimates ``(m, 4)`` of a whole uniform record ``y = [speed, torque]``
    at once from ``state``: the reference the batches must reproduce."""
    d = filt.design
    x = state.x
    out = np.empty((len(y), len(state.x)))
    for i in range(len(y)):
        x = x + d.gain @ (y[i] - d.cm @ x)
        out[i] = x
        x = d.ad @ x
    return out @ filt.rows.T
