"""Where the estimated bit is stuck: Karnopp's stick rule applied to the smoothed estimate.

A simulated bit sticks when its speed reaches zero and the torque the string applies to it
stays within the static capacity ``T_s = mu_s WOB R_bit`` (D. Karnopp, "Computer simulation
of stick-slip friction in mechanical dynamic systems", J. Dyn. Sys., Meas., Control 107
(1985) 100: a band of speeds around zero in which the body is held while the applied torque
is within the static friction). The estimator decides the same thing from the smoothed
speed and twist torque, with the band's width the estimate's own uncertainty: a slowing bit
whose lowest smoothed speed is within ``band_sigma`` standard deviations of zero cannot be
told from one at rest (the linear smoother rounds every stop into a dip above zero), so the
bottom of that dip is taken as the stop, if the string's torque there can be held. The
stop then ends where the torque passes the capacity (break-away). This is the mode
decision of a hybrid (switching) estimator (e.g. H.A.P. Blom and Y. Bar-Shalom, IEEE TAC 33
(1988) 780: a stick and a slip mode), taken on the smoother's output rather than as a
mixture, since a stored log lets the stop be decided from both sides of it.
"""

from __future__ import annotations

import numpy as np


def rounded_stops(speed: np.ndarray, threshold: float, reach: int) -> np.ndarray:
    """Samples where ``speed`` would be at rest but for the smoother's rounding: in each
    dip whose lowest value is above ``threshold``, the dip's bottom (within ``threshold``
    of its lowest value) if the tangents to its flanks ``reach`` samples either side of
    the lowest point meet below zero. A stop is two corners, which a linear smoother
    rounds over about its memory (``reach``), beyond which the estimate follows the flanks;
    their tangents meet below zero. A dip that does not stop is curved through its bottom,
    and its tangents that close meet above zero unless the dip rises less than its own
    depth within the smoother's memory: then the estimate cannot tell it from a stop."""
    m = len(speed)
    out = np.zeros(m, dtype=bool)
    if m < 5:
        return out
    slope = np.gradient(speed)
    d = np.diff(speed)
    minima = np.flatnonzero((d[:-1] < 0) & (d[1:] >= 0)) + 1
    maxima = np.flatnonzero((d[:-1] > 0) & (d[1:] <= 0)) + 1
    for i in minima.tolist():
        if speed[i] < threshold:
            continue  # the threshold finds this stop itself
        before, after = maxima[maxima < i], maxima[maxima > i]
        lo = int(before[-1]) if len(before) else 0
        hi = int(after[0]) if len(after) else m - 1
        fall, rise = max(lo, int(i) - reach), min(hi, int(i) + reach)
        if slope[fall] >= 0 or slope[rise] <= 0:
            continue
        t_down = fall - speed[fall] / slope[fall]  # where each tangent reaches zero [samples]
        t_up = rise - speed[rise] / slope[rise]
        if t_down < t_up:
            near = np.flatnonzero(speed[fall : rise + 1] < speed[i] + threshold) + fall
            out[near] = True
    return out


def held(stops: np.ndarray, string_torque: np.ndarray, capacity_nm: float | None) -> np.ndarray:
    """The runs of ``stops`` over which the string's torque at the bit stays within the
    static capacity ``capacity_nm`` (Karnopp: at rest, the bit is held only so); a run
    that passes it anywhere is a bit that would have broken away, not a stop. No
    capacity: ``stops`` as they are."""
    if capacity_nm is None:
        return stops
    out = stops.copy()
    for lo, hi in runs(stops):
        if np.any(np.abs(string_torque[lo:hi]) > capacity_nm):
            out[lo:hi] = False
    return out


def runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """``[(start, stop), ...]`` of the contiguous runs of ``mask`` (stop exclusive)."""
    edges = np.flatnonzero(np.diff(np.concatenate([[0], mask.astype(np.int8), [0]])))
    return list(zip(edges[::2].tolist(), edges[1::2].tolist(), strict=True))
