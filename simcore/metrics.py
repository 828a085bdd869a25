"""Stick-slip metrics: pure functions of a run's events and segment statistics.

Regime of the settled state (the three outcomes of model.md section 3 kept apart):

* ``stuck``: the bit ends at rest and, left alone, never breaks away again (the motor
  torque is held by static friction; decided by :mod:`simcore.lookahead`);
* ``smooth``: the bit ends slipping, and its current slip phase has lasted at least
  ``max(SMOOTH_MIN_S, 2 x the longest earlier slip phase)`` (a dying transient has ended);
* ``stick_slip``: otherwise (stick-slip goes on to the end).

The settled window, over which every time average is taken, is
``[max((1 - settled_fraction) T, stick_slip_ended_s), T]``.
"""

from __future__ import annotations

import numpy as np

from .raw import EVENT_SLIP, EVENT_STICK
from .result import Regime

SMOOTH_MIN_S = 10.0


def classify(
    event_t: np.ndarray,
    event_kind: np.ndarray,
    duration_s: float,
    final_mode: int,
    stuck_for_good: bool,
) -> tuple[Regime, float | None]:
    """``(regime, stick_slip_ended_s)`` from the event list and the final mode."""
    if final_mode == 0:
        return ("stuck" if stuck_for_good else "stick_slip"), None
    sticks = event_t[event_kind == EVENT_STICK]
    slips = event_t[event_kind == EVENT_SLIP]
    if len(sticks) == 0:
        return "smooth", None
    last_breakaway = float(slips[-1])
    longest = longest_slip_phase_s(event_t, event_kind)
    if duration_s - last_breakaway >= max(SMOOTH_MIN_S, 2.0 * longest):
        return "smooth", last_breakaway
    return "stick_slip", None


def longest_slip_phase_s(event_t: np.ndarray, event_kind: np.ndarray) -> float:
    """Longest completed slip phase: from a break-away to the stick that ends it."""
    longest, last_slip = 0.0, None
    for t, kind in zip(event_t, event_kind, strict=True):
        if kind == EVENT_SLIP:
            last_slip = float(t)
        elif last_slip is not None:
            longest = max(longest, float(t) - last_slip)
    return longest


def window_start(
    duration_s: float, settled_fraction: float, stick_slip_ended_s: float | None
) -> float:
    start = (1.0 - settled_fraction) * duration_s
    return max(start, stick_slip_ended_s) if stick_slip_ended_s is not None else start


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
    """Mean interval between break-aways inside the window (None with fewer than two)."""
    slips = event_t[(event_kind == EVENT_SLIP) & (event_t >= t_w)]
    if len(slips) < 2:
        return None
    return float(np.mean(np.diff(slips)))
