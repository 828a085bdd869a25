"""Stick-slip severity in time, over a rolling window, on a log with gaps.

* the surface-torque index ``(T_max - T_min) / T_mean``: what a 1 Hz surface log allows
  (the torque at the top drive swings with the bit's stick-slip; normalised by its mean it
  compares wells and depths), the practice the issue cites as Shell's;
* the speed SSI ``(w_max - w_min) / (2 w_mean)``, the same definition as a run's summary
  (:func:`simcore.results.metrics.ssi`), where a downhole speed was logged.

Each value is that of the window of ``window_s`` centred on the sample (an odd number of
samples at the log's rate). A window never reaches across a gap or a missing value: the
samples nearer than half a window to one, and those where the mean is not positive, get
NaN (no figure), never a value computed from interpolated data.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from scipy.ndimage import maximum_filter1d, minimum_filter1d, uniform_filter1d

from ..errors import check_positive

DEFAULT_WINDOW_S = 10.0  # covers a field stick-slip period (typically 2-10 s) at 1 Hz


def window_samples(window_s: float, step_s: float) -> int:
    """The window's length in samples: odd, at least 3."""
    check_positive("severity_window_s", window_s, "s")
    half = int(round(0.5 * window_s / step_s))
    return 2 * max(half, 1) + 1


def torque_index(
    torque: np.ndarray, gap_after: np.ndarray, *, window_s: float, step_s: float
) -> np.ndarray:
    """``(T_max - T_min) / T_mean`` over the centred window, per sample (NaN: no figure)."""
    return _rolling(
        torque, gap_after, window_samples(window_s, step_s), lambda hi, lo, m: (hi - lo) / m
    )


def speed_ssi(
    speed: np.ndarray, gap_after: np.ndarray, *, window_s: float, step_s: float
) -> np.ndarray:
    """``(w_max - w_min) / (2 w_mean)`` over the centred window, per sample (NaN: no figure)."""
    return _rolling(
        speed, gap_after, window_samples(window_s, step_s), lambda hi, lo, m: (hi - lo) / (2.0 * m)
    )


def _rolling(
    x: np.ndarray,
    gap_after: np.ndarray,
    k: int,
    index: Callable[[np.ndarray, np.ndarray, np.ndarray], np.ndarray],
) -> np.ndarray:
    x = np.asarray(x, dtype=np.float64)
    out = np.full(len(x), np.nan)
    half = k // 2
    ok = np.isfinite(x)
    # contiguous runs: cut at a missing value and after a gap
    cut = ~ok | np.concatenate([[False], gap_after[:-1]])
    starts = np.flatnonzero(ok & (cut | np.concatenate([[True], ~ok[:-1]])))
    for a in starts:
        rest = ~ok[a:] | np.concatenate([[False], gap_after[a:-1]])
        rest[0] = False
        b = a + (int(np.argmax(rest)) if rest.any() else len(x) - a)
        if b - a < k:
            continue
        seg = x[a:b]
        hi = maximum_filter1d(seg, k, mode="nearest")
        lo = minimum_filter1d(seg, k, mode="nearest")
        mean = uniform_filter1d(seg, k, mode="nearest")
        with np.errstate(divide="ignore", invalid="ignore"):
            value = np.where(mean > 0.0, index(hi, lo, mean), np.nan)
        value[:half] = np.nan
        value[len(seg) - half :] = np.nan
        out[a:b] = value
    return out
