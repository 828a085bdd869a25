"""Stick-slip metrics: pure functions of a run's events and segment statistics.

Regime of the settled state (the three outcomes of docs/model.md section 3 kept apart). The
stationary stage before the first break-away counts as a stick phase.

* ``stuck``: the bit ends at rest and, left alone, never breaks away again (the motor
  torque is held by static friction; decided by :mod:`simcore.physics.lookahead`);
* ``smooth``: the bit ends slipping, and its current slip phase has lasted at least
  ``max(SMOOTH_MIN_S, 2 x the longest earlier slip phase)`` (a dying transient has ended);
* ``stick_slip``: otherwise: stick-slip goes on to the end, or the run ended too soon to
  show otherwise (the conservative reading, flagged ``settled = False``).

``settled`` says whether the run was long enough to trust the regime: always for
``stuck`` and ``smooth``; for ``stick_slip`` when at least two break-aways fall in the
settled window (a sustained cycle, with a measurable period).

The settled window, over which every time average is taken, is ``[t_w, T]``. Its start
is ``(1 - settled_fraction) T`` (the second half of the run by default), and for a
``smooth`` run no earlier than ``t_b + min(margin, (T - t_b) / 2)`` after its last
break-away ``t_b`` (the spin-up after the break-away is not the settled state). It is
snapped down to the nearest statistics-row boundary (:func:`simcore.results.raw.split_times`).

See docs/model.md section 5.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..spec.codes import EVENT_SLIP, EVENT_STICK
from .result import Regime

SMOOTH_MIN_S = 10.0


@dataclass(frozen=True)
class Classification:
    regime: Regime
    stick_slip_ended_s: float | None
    settled_after_s: float  # the settled window may not start before this
    settled: bool


def classify(
    event_t: np.ndarray,
    event_kind: np.ndarray,
    duration_s: float,
    final_mode: int,
    stuck_for_good: bool,
    settled_fraction: float = 0.5,
) -> Classification:
    """The regime of the settled state from the event list and the final mode."""
    start = (1.0 - settled_fraction) * duration_s
    sticks = event_t[event_kind == EVENT_STICK]
    slips = event_t[event_kind == EVENT_SLIP]
    if final_mode == 0:
        if stuck_for_good:
            return Classification("stuck", None, start, True)
        sustained = int(np.count_nonzero(slips >= start)) >= 2
        return Classification("stick_slip", None, start, sustained)
    if len(slips) == 0:  # started turning and never stuck
        return Classification("smooth", None, start, True)
    last_breakaway = float(slips[-1])
    margin = max(SMOOTH_MIN_S, 2.0 * longest_slip_phase_s(event_t, event_kind))
    slipping_for = duration_s - last_breakaway
    if slipping_for >= margin:
        ended = last_breakaway if len(sticks) else None
        after = max(start, last_breakaway + min(margin, 0.5 * slipping_for))
        return Classification("smooth", ended, after, True)
    sustained = int(np.count_nonzero(slips >= start)) >= 2
    return Classification("stick_slip", None, start, sustained)


def agreeing(verdict: Classification, *, breakaways: int, stick_fraction: float) -> Classification:
    """The verdict made to agree with the run's own figures, for every run and measurement.

    A regime is read beside its figures, so none may contradict them:

    * a bit that never broke away is ``stuck`` (it never turned), not ``stick_slip``; when
      the look-ahead says it would break away later the verdict is not settled;
    * a bit below the stick threshold through the whole settled window (stick fraction 1)
      is ``stuck``, not ``smooth``: it creeps at less than the threshold, a stall to a
      driller (docs/model.md section 5).
    """
    if verdict.regime == "stick_slip" and breakaways == 0:
        return Classification("stuck", None, verdict.settled_after_s, False)
    if verdict.regime == "smooth" and stick_fraction >= 1.0 - 1e-9:
        return Classification("stuck", None, verdict.settled_after_s, True)
    return verdict


def longest_slip_phase_s(event_t: np.ndarray, event_kind: np.ndarray) -> float:
    """Longest completed slip phase: from a break-away to the stick that ends it."""
    longest, last_slip = 0.0, None
    for t, kind in zip(event_t, event_kind, strict=True):
        if kind == EVENT_SLIP:
            last_slip = float(t)
        elif last_slip is not None:
            longest = max(longest, float(t) - last_slip)
    return longest


def window_start(segments: np.ndarray, settled_after_s: float) -> float:
    """The settled window's start: the last row boundary at or before ``settled_after_s``."""
    starts = segments["t_start"]
    below = starts[starts <= settled_after_s + 1e-12]
    return float(below.max()) if len(below) else settled_after_s


def window_stats(segments: np.ndarray, t_w: float, t_end: float) -> dict[str, float]:
    """Time-weighted statistics of the bit over ``[t_w, t_end]`` from the segment rows."""
    rows = segments[segments["t_start"] >= t_w - 1e-12]
    length = t_end - t_w
    dur = rows["t_end"] - rows["t_start"]
    mean = float(np.sum(rows["bit_angle_change_rad"])) / length if length > 0 else 0.0
    return {
        "mean": mean,
        "max": float(np.max(rows["bit_speed_max_rad_s"])) if len(rows) else 0.0,
        "min": float(np.min(rows["bit_speed_min_rad_s"])) if len(rows) else 0.0,
        "stick_fraction": float(np.sum(dur[rows["mode"] == 0])) / length if length > 0 else 0.0,
        "rop_mean_m_per_h": float(np.sum(rows["rop_integral_m"])) * 3600.0 / length
        if length > 0
        else 0.0,
    }


def ssi(speed_max: float, speed_min: float, speed_mean: float) -> float | None:
    """Stick-slip severity index ``(w_max - w_min) / (2 w_mean)`` (None if the bit is still)."""
    if speed_mean <= 0.0:
        return None
    return (speed_max - speed_min) / (2.0 * speed_mean)


def period_s(event_t: np.ndarray, event_kind: np.ndarray, t_w: float) -> float | None:
    """Mean interval between break-aways inside the window (None with fewer than two).

    The period of a run kept without a sampled series only: with samples the period is the
    oscillation's (:mod:`simcore.results.oscillation`), which also counts the cycles that
    slow down without sticking. An exact simulated stick has no noise to split it, so
    without samples the two differ only by the cycles that do not stick."""
    slips = event_t[(event_kind == EVENT_SLIP) & (event_t >= t_w)]
    if len(slips) < 2:
        return None
    return float(np.mean(np.diff(slips)))


def cycles_stuck(peak_t: np.ndarray, stuck: np.ndarray) -> int:
    """How many of the peak-to-peak cycles ``[peak_t[i], peak_t[i + 1]]`` hold a stick
    (overlap one of the disjoint, ascending ``stuck`` intervals, shape ``(k, 2)``)."""
    if len(peak_t) < 2 or len(stuck) == 0:
        return 0
    a, b = peak_t[:-1], peak_t[1:]
    # the last interval starting before a cycle's end has the latest end of those that do
    k = np.searchsorted(stuck[:, 0], b, side="left") - 1
    return int(np.count_nonzero((k >= 0) & (stuck[np.maximum(k, 0), 1] > a)))
