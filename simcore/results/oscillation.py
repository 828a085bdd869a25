"""The oscillation of a signal: its cycles, counted so that noise does not split them, and
its period. One definition for measured and simulated runs (docs/model.md section 5).

A cycle runs from one peak of the signal to the next. Peaks are found by
:func:`scipy.signal.find_peaks` with two guards against noise:

* a **prominence** of at least ``max(PROMINENCE_OF_NOISE x sigma, PROMINENCE_OF_SPREAD x
  spread)``, where ``sigma`` is the signal's noise floor and ``spread`` its 5-95 %
  range: a wiggle on a flank or a flat top is not a peak;
* a **distance** of at least ``DISTANCE_OF_PERIOD x`` the autocorrelation's period (half): two
  peaks closer than that are one cycle's top, split by noise.

The autocorrelation's period is the lag of the first local maximum of the autocorrelation
(after its first zero) that reaches :data:`ACF_MIN`: it sees the whole record at once, so a
noise spike does not move it, and it cross-checks the count. The period is timed on the
steepest part of each cycle, where noise moves a time least: the rising crossing of the
level halfway between the cycle's trough and the next peak (a break-away, for a cycle that
sticks). The period is the least-squares slope of these marks' times on the cycle number
(of the peaks' when there are only two marks, a window of just over two periods):
the record's time per cycle (for cycles alternating in length, their mean). When it and the
autocorrelation's period differ by more than :data:`AGREEMENT` there is no one period to
report (None).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.fft import irfft, next_fast_len, rfft
from scipy.signal import find_peaks

# An oscillation is reported when its 5-95 % spread exceeds this fraction of the mean
# magnitude: below it the "period" would be a period of noise.
OSCILLATION_MIN_RELATIVE = 0.02
# a Gaussian noise's peaks reach 6 sigma above a flat top with probability ~1e-9 per sample
PROMINENCE_OF_NOISE = 6.0
# a cycle's peak stands out by this fraction of the 5-95 % spread: on the UFRJ rig's record
# the bit speed's cycles stand out by >= 0.44 of it, the top speed's and torque's secondary
# humps within a cycle by <= 0.3 (measured; docs/model.md section 5)
PROMINENCE_OF_SPREAD = 0.4
# two peaks closer than this fraction of the autocorrelation's period are one
DISTANCE_OF_PERIOD = 0.5
ACF_MIN = 0.2
AGREEMENT = 0.25
MIN_PERIODS = 2
# The default stick threshold in noise floors (simcore.results.threshold): a Gaussian
# readout of a still bit exceeds 3 sigma 0.3 % of the time and the release speed (6 sigma)
# ~1e-9 of the time.
NOISE_MULTIPLE = 3.0


@dataclass(frozen=True)
class Oscillation:
    """The cycles of a signal.

    Attributes:
        period_s: time per cycle (slope of the rising marks), None when fewer than
            :data:`MIN_PERIODS` whole periods or when it disagrees with the autocorrelation.
        cycles: peak-to-peak cycles counted.
        peak_t_s: the peaks' times (``cycles + 1`` of them).
        trough_t_s: each cycle's lowest point (``cycles``).
        acf_period_s: the autocorrelation's period (the cross-check).
    """

    period_s: float | None
    cycles: int
    peak_t_s: np.ndarray
    trough_t_s: np.ndarray
    acf_period_s: float | None


def white_noise_sigma(x: np.ndarray) -> float:
    """Standard deviation of the white (sample to sample) noise on ``x``, robustly:
    ``1.4826 median|2 x_i - x_{i-1} - x_{i+1}| / sqrt(6)``. A smooth signal's second
    difference is small beside it and the median ignores the few corners (the DER_SNR
    estimator of Stoehr et al., ASP Conf. Ser. 394 (2008) 505, at a stride of one sample
    instead of two; docs/model.md section 5)."""
    return _stride_sigma(np.asarray(x, dtype=np.float64), 1)


def resolved_white_sigma(w: np.ndarray) -> float:
    """The white noise on ``w`` with what the motion itself adds to the second difference
    taken out, and 0 where the samples do not resolve the motion.

    :func:`white_noise_sigma` takes the signal as smooth from sample to sample; a field
    log at 10-100 Hz is not (a 0.37 s stick-slip cycle at 50 Hz: its second difference
    is the motion's, several times the sensor's noise). A smooth signal's second
    difference grows as the square of the stride and white noise's does not, so from the
    robust estimates at strides 1 and 2, ``m1^2 = n^2 + s^2`` and ``m2^2 = n^2 + 16 s^2``,
    the noise is ``n^2 = (16 m1^2 - m2^2) / 15``. A record so coarse that its samples
    change by as much as the bit turns (a turning bit, its mean speed above the estimate,
    and the estimate above a third of its median speed: the derived stick threshold would
    call it stuck most of the time) holds no sample-to-sample noise to read: 0 (the stick
    threshold's rest spread and floor are what is left; a peak must stand out from the
    spread alone).
    """
    w = np.asarray(w, dtype=np.float64)
    m1 = _stride_sigma(w, 1)
    if len(w) < 5:
        return m1
    m2 = _stride_sigma(w, 2)
    white = min(m1, float(np.sqrt(max(0.0, (16.0 * m1 * m1 - m2 * m2) / 15.0))))
    turning = abs(float(np.mean(w))) > white
    if turning and NOISE_MULTIPLE * white > float(np.median(np.abs(w))):
        return 0.0
    return white


def _stride_sigma(x: np.ndarray, k: int) -> float:
    """:func:`white_noise_sigma`'s estimate from the second difference at a stride of ``k``
    samples (0 for fewer than ``2 k + 1`` samples)."""
    if len(x) < 2 * k + 1:
        return 0.0
    d2 = 2.0 * x[k:-k] - x[: -2 * k] - x[2 * k :]
    return float(1.482602 * np.median(np.abs(d2)) / np.sqrt(6.0))


def acf_period_s(t: np.ndarray, x: np.ndarray) -> float | None:
    """The lag of the first local maximum of the autocorrelation of ``x - mean`` after its
    first zero, reaching :data:`ACF_MIN` (on a uniform grid at the median step; the lag
    refined by a parabola through the three values around it). None without one."""
    dt = float(np.median(np.diff(t)))
    if not dt > 0:
        return None
    grid = t[0] + dt * np.arange(int((t[-1] - t[0]) / dt) + 1)
    y = np.interp(grid, t, x)
    y = y - float(np.mean(y))
    n = len(y)
    if n < 8 or not np.any(y):
        return None
    size = next_fast_len(2 * n, real=True)  # zero-padded past 2n: no wrap-around; a length
    f = rfft(y, size)  # with a large prime factor would take seconds, not ms
    acf = irfft(f * np.conj(f), size)[:n]
    acf = acf / (acf[0] * (n - np.arange(n)) / n)  # unbiased: each lag over its own overlap
    half = n // 2  # beyond half the record a lag has too few pairs to mean anything
    below = np.nonzero(acf[:half] < 0.0)[0]
    if len(below) == 0:
        return None
    z = int(below[0])
    peaks, _ = find_peaks(acf[z:half], height=ACF_MIN)
    if len(peaks) == 0:
        return None
    j = z + int(peaks[0])
    y0, y1, y2 = acf[j - 1], acf[j], acf[j + 1]
    curve = y0 - 2.0 * y1 + y2
    shift = 0.5 * (y0 - y2) / curve if curve < 0 else 0.0
    return float((j + shift) * dt)


def oscillation_of(
    t: np.ndarray, x: np.ndarray, *, noise: float | None = None, floor: float = 0.0
) -> Oscillation | None:
    """The cycles and period of ``x(t)`` (see the module docstring).

    ``noise`` is the signal's noise floor (default: :func:`resolved_white_sigma`). None when
    ``|x|`` stays below ``floor`` (a bit at rest: its noise has no period), when the 5-95 %
    spread is below ``OSCILLATION_MIN_RELATIVE x mean |x|`` (steady), or when no
    autocorrelation period is found.
    """
    t = np.asarray(t, dtype=np.float64)
    x = np.asarray(x, dtype=np.float64)
    if len(t) < 4 or float(np.max(np.abs(x))) < floor:
        return None
    lo, hi = np.percentile(x, [5.0, 95.0])
    spread = float(hi - lo)
    if spread <= OSCILLATION_MIN_RELATIVE * float(np.mean(np.abs(x))):
        return None
    p_acf = acf_period_s(t, x)
    if p_acf is None:
        return None
    sigma = resolved_white_sigma(x) if noise is None else float(noise)
    dt = float(np.median(np.diff(t)))
    peaks, _ = find_peaks(
        x,
        prominence=max(PROMINENCE_OF_NOISE * sigma, PROMINENCE_OF_SPREAD * spread),
        distance=max(1, int(DISTANCE_OF_PERIOD * p_acf / dt)),
    )
    cycles = max(len(peaks) - 1, 0)
    troughs = np.array(
        [a + int(np.argmin(x[a:b])) for a, b in zip(peaks[:-1], peaks[1:], strict=True)],
        dtype=np.int64,
    )
    marks = _rising_marks(t, x, troughs, peaks[1:])
    # the least-squares slope of mark time on cycle number: every mark counts, so a cycle
    # whose flank differs (a near-stop beside a stick) does not bias the ends. A window of
    # just over two periods holds three peaks but only two flanks between them: the peaks.
    times = marks if len(marks) >= MIN_PERIODS + 1 else t[peaks]
    period = None
    if len(times) >= MIN_PERIODS + 1:
        period = float(np.polyfit(np.arange(len(times)), times, 1)[0])
        if abs(period - p_acf) > AGREEMENT * p_acf:
            period = None
    return Oscillation(
        period_s=period,
        cycles=cycles,
        peak_t_s=t[peaks],
        trough_t_s=t[troughs] if len(troughs) else np.empty(0),
        acf_period_s=p_acf,
    )


def _rising_marks(t: np.ndarray, x: np.ndarray, lows: np.ndarray, tops: np.ndarray) -> np.ndarray:
    """Per cycle, the time the signal last rises through the level halfway between its
    trough ``lows[i]`` and the next peak ``tops[i]`` (linear between the two samples)."""
    out = np.empty(len(lows))
    for i, (a, b) in enumerate(zip(lows, tops, strict=True)):
        mid = 0.5 * (x[a] + x[b])
        below = np.nonzero(x[a:b] < mid)[0]
        j = a + int(below[-1])  # x[j] < mid <= x[j + 1]
        out[i] = t[j] + (mid - x[j]) / (x[j + 1] - x[j]) * (t[j + 1] - t[j])
    return out
