"""The estimator's stick rule on signals whose answer is known in closed form.

A bit that stops is a speed with two corners (falls to zero, rests, rises); a linear
smoother rounds them, which is modelled here by a moving average of the exact signal. A
dip that does not stop is a cosine above zero. The rule must find the first and leave the
second; the capacity must veto a stop the string's torque could not hold.
"""

from __future__ import annotations

import numpy as np

from simcore.estimate.stick_rule import held, rounded_stops, runs

DT = 0.005  # s
T = np.arange(0.0, 2.0, DT)
THRESHOLD = 0.1  # rad/s
MEMORY_S = 0.1  # the smoother's rounding half-width, and the rule's reach
REACH = round(MEMORY_S / DT)


def rounded(x: np.ndarray, width_s: float) -> np.ndarray:
    n = int(width_s / DT)
    return np.convolve(np.pad(x, n, mode="edge"), np.ones(2 * n + 1) / (2 * n + 1), "valid")


def test_a_rounded_stop_is_found_and_a_dip_that_does_not_stop_is_not() -> None:
    # stick-slip: the speed 10 (1 - cos), clipped at zero over 0.12 s around t = 1 s
    stop = np.maximum(10.0 * (1.0 - np.cos(2 * np.pi * (T - 1.0) / 1.2)) - 0.5, 0.0)
    smoothed = rounded(stop, MEMORY_S)
    assert smoothed.min() > THRESHOLD  # the smoother has lifted the stop off zero
    found = rounded_stops(smoothed, THRESHOLD, REACH)
    assert found.any()
    lo, hi = runs(found)[0]
    assert abs(T[lo:hi].mean() - 1.0) < 0.02  # the stop's middle
    # the same dip 2 rad/s above zero, no corner: curved through its bottom. Its tangents
    # REACH either side meet above zero (unrounded: iff 2 > 10 (1 - cos(2 pi MEMORY_S / 1.2)),
    # 1.34; rounding only lifts it)
    dip = 10.0 * (1.0 - np.cos(2 * np.pi * (T - 1.0) / 1.2)) + 2.0
    assert not rounded_stops(rounded(dip, MEMORY_S), THRESHOLD, REACH).any()


def test_a_stop_is_kept_only_while_the_string_torque_is_within_capacity() -> None:
    stops = np.zeros(100, dtype=bool)
    stops[10:20] = stops[50:60] = True
    torque = np.full(100, 2.0)
    torque[55] = 3.5  # the second run's torque passes the capacity: it would break away
    kept = held(stops, torque, 3.0)
    assert kept[10:20].all() and not kept[50:60].any()
    assert np.array_equal(held(stops, torque, None), stops)
