"""The stick threshold and its default from the record's noise; the oscillation period.

A measured bit speed is never exactly zero (sensor noise, a filtered readout's wander, an
offset, the bit creeping), so "stuck" for a measurement means **below a threshold speed**:
the bit counts as stuck while ``|w(t)| < stick_threshold_rad_s``, where ``w(t)`` is the
piecewise-linear interpolant of the samples, with hysteresis: an excursion above the
threshold that does not reach twice it (noise on a stuck bit, chatter on a flank) does not
end the stick. The same rule applies to a simulated run's sampled bit speed (a slip phase
that dips below the threshold without reaching exactly zero counts as stuck there too), so
that measured and simulated figures compare like with like.

The default threshold follows from the speed's own **noise floor** (:func:`noise_floor`),
``max(STICK_THRESHOLD_RAD_S, NOISE_MULTIPLE x sigma)``: a still bit's readout then stays
below the threshold (3 sigma) and never reaches the release speed (6 sigma), so noise
neither ends a stick nor splits one in two. The floor, :data:`STICK_THRESHOLD_RAD_S` =
1 r/min, is about the resolution of a rig's RPM readout and of downhole tools; it is what a
simulated run (no noise) gets. A fixed threshold can still be given instead. See
docs/model.md section 5.

The oscillation period (:mod:`simcore.results.oscillation`) is defined also for a speed
that never sticks.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from ..units import RAD_S_PER_RPM
from .oscillation import NOISE_MULTIPLE, Oscillation, oscillation_of, resolved_white_sigma

# The floor of the default threshold, and the threshold a noiseless (simulated) speed gets.
STICK_THRESHOLD_RPM = 1.0
STICK_THRESHOLD_RAD_S = STICK_THRESHOLD_RPM * RAD_S_PER_RPM
# A slip must take the bit past this multiple of the threshold (hysteresis against noise).
RELEASE_OF_THRESHOLD = 2.0

ThresholdRule = Literal["fixed", "noise", "floor"]


@dataclass(frozen=True)
class NoiseFloor:
    """What a speed reads that is not the bit's motion [rad/s].

    Attributes:
        sigma_rad_s: the noise floor, ``max(white_rad_s, rest_rad_s)``.
        white_rad_s: the sample-to-sample noise (:func:`resolved_white_sigma`).
        rest_rad_s: the rms about zero of the readout while the bit is at rest at the floor
            threshold (wander of a filtered readout and offset included; 0 with no rest).
        rest_s: how long the bit was at rest at the floor threshold.
    """

    sigma_rad_s: float
    white_rad_s: float
    rest_rad_s: float
    rest_s: float


@dataclass(frozen=True)
class StickThreshold:
    """The threshold applied, how it was chosen, and the noise floor behind it."""

    rad_s: float
    rule: ThresholdRule
    noise: NoiseFloor


def ever_released(w: np.ndarray, threshold: float) -> bool:
    """Whether the speed ``w`` ever reaches the stick rule's release speed
    (:data:`RELEASE_OF_THRESHOLD` times ``threshold``): else the bit is at rest throughout
    and what its readout shows is noise."""
    return float(np.max(np.abs(w))) >= RELEASE_OF_THRESHOLD * threshold


def noise_floor(t: np.ndarray, w: np.ndarray) -> NoiseFloor:
    """The noise floor of the speed ``w(t)`` [rad/s]: the larger of two estimates.

    * the white noise, by the robust second difference with the motion's share taken out
      (:func:`~simcore.results.oscillation.resolved_white_sigma`): what every sample
      carries, whatever the bit does;
    * the rest spread: the rms about zero of the samples inside the stuck intervals at the
      floor threshold (:data:`STICK_THRESHOLD_RAD_S`, released at twice it). A filtered
      readout's noise is smooth from sample to sample, so the second difference misses it;
      what the readout shows while the bit is still is that noise, offset included. It
      is bounded by the release speed the intervals are found with (2 r/min), which the
      estimate then cannot exceed: the white part covers a noisier sensor.
    """
    t = np.asarray(t, dtype=np.float64)
    w = np.asarray(w, dtype=np.float64)
    white = resolved_white_sigma(w)
    rest, rest_s = 0.0, 0.0
    stuck = stuck_intervals(t, w, STICK_THRESHOLD_RAD_S)
    if len(stuck):
        k = np.searchsorted(stuck[:, 0], t, side="right") - 1
        inside = (k >= 0) & (t <= stuck[np.maximum(k, 0), 1])
        if np.any(inside):
            rest = float(np.sqrt(np.mean(w[inside] ** 2)))
            rest_s = float(np.sum(stuck[:, 1] - stuck[:, 0]))
    return NoiseFloor(
        sigma_rad_s=max(white, rest), white_rad_s=white, rest_rad_s=rest, rest_s=rest_s
    )


def stick_threshold(t: np.ndarray, w: np.ndarray, fixed: float | None = None) -> StickThreshold:
    """The threshold for the speed ``w(t)``: ``fixed`` when given, else
    ``max(STICK_THRESHOLD_RAD_S, NOISE_MULTIPLE x noise floor)`` (rule ``noise`` or, when
    the floor is the larger, ``floor``). The noise floor is reported either way."""
    noise = noise_floor(t, w)
    if fixed is not None:
        return StickThreshold(float(fixed), "fixed", noise)
    derived = NOISE_MULTIPLE * noise.sigma_rad_s
    if derived > STICK_THRESHOLD_RAD_S:
        return StickThreshold(derived, "noise", noise)
    return StickThreshold(STICK_THRESHOLD_RAD_S, "floor", noise)


def unsampled_threshold(fixed: float | None) -> float:
    """The threshold of a run kept without a series: ``fixed`` when given, else the floor
    (what a noiseless simulated speed's series gets from :func:`stick_threshold`)."""
    return STICK_THRESHOLD_RAD_S if fixed is None else float(fixed)


def below_band(w_a: np.ndarray, w_b: np.ndarray, threshold: float) -> tuple[np.ndarray, np.ndarray]:
    """Per sample interval, the part ``[x0, x1]`` of ``[0, 1]`` where the linear
    interpolant from ``w_a`` to ``w_b`` has ``|w| < threshold`` (``x1 <= x0``: none)."""
    dw = w_b - w_a
    with np.errstate(divide="ignore", invalid="ignore"):
        lo = (-threshold - w_a) / dw
        hi = (threshold - w_a) / dw
    x0 = np.where(dw > 0, lo, hi)
    x1 = np.where(dw > 0, hi, lo)
    flat = dw == 0
    inside = np.abs(w_a) < threshold
    x0 = np.where(flat, np.where(inside, 0.0, 1.0), np.clip(x0, 0.0, 1.0))
    x1 = np.where(flat, np.where(inside, 1.0, 0.0), np.clip(x1, 0.0, 1.0))
    return x0, x1


def stuck_intervals(
    t: np.ndarray, w: np.ndarray, threshold: float, release: float = RELEASE_OF_THRESHOLD
) -> np.ndarray:
    """The intervals where the bit is stuck, shape ``(k, 2)``, disjoint, ascending.

    Each starts where ``|w(t)|`` falls below ``threshold`` and ends where it rises above it
    on the way to ``release x threshold``: an excursion between two stuck intervals that
    stays below ``release x threshold`` is noise on a stuck bit (or chatter on a flank),
    not a slip, and the two intervals are one. With ``threshold == 0`` there are none.
    """
    if threshold <= 0.0 or len(t) < 2:
        return np.empty((0, 2))
    x0, x1 = below_band(w[:-1], w[1:], threshold)
    h = np.diff(t)
    keep = x1 > x0
    starts = (t[:-1] + x0 * h)[keep]
    ends = (t[:-1] + x1 * h)[keep]
    if len(starts) == 0:
        return np.empty((0, 2))
    # a gap between consecutive intervals is a slip only if |w| reaches the release speed
    lo = np.searchsorted(t, ends[:-1], side="right")
    hi = np.searchsorted(t, starts[1:], side="left")
    peak = np.zeros(len(lo))  # a gap without samples peaks at the threshold itself
    inside = hi > lo
    if np.any(inside):  # hi <= len(t) - 1: every interval starts before the last sample
        bounds = np.column_stack([lo[inside], hi[inside]]).ravel()
        peak[inside] = np.maximum.reduceat(np.abs(w), bounds)[::2]
    slip = peak >= release * threshold
    new = np.concatenate([[True], slip])
    group = np.cumsum(new) - 1
    merged_start = starts[new]
    merged_end = np.zeros(len(merged_start))
    np.maximum.at(merged_end, group, ends)
    return np.column_stack([merged_start, merged_end])


def slip_time_below_s(
    t: np.ndarray, w: np.ndarray, mode: np.ndarray, threshold: float, t_w: float, t_end: float
) -> float:
    """Time in ``[t_w, t_end]`` that the sampled speed spends below ``threshold`` between
    two samples both in slip (mode 1): what a simulated run adds to its exact stick time
    under the threshold rule (an interval with a mode switch inside is already counted
    as stick up to the switch, so it is left out)."""
    if threshold <= 0.0 or len(t) < 2:
        return 0.0
    both_slip = (mode[:-1] == 1) & (mode[1:] == 1)
    x0, x1 = below_band(w[:-1], w[1:], threshold)
    h = np.diff(t)
    a = np.clip(t[:-1] + x0 * h, t_w, t_end)
    b = np.clip(t[:-1] + x1 * h, t_w, t_end)
    return float(np.sum(np.where(both_slip & (b > a), b - a, 0.0)))


def speed_oscillation(
    t: np.ndarray, w: np.ndarray, threshold: StickThreshold | float
) -> Oscillation | None:
    """The oscillation of a bit (or top) speed under the stick rule: none for a speed that
    never reaches the release speed (a bit at rest: its noise has no period), peaks
    standing out from the speed's noise floor."""
    thr = threshold.rad_s if isinstance(threshold, StickThreshold) else float(threshold)
    sigma = threshold.noise.sigma_rad_s if isinstance(threshold, StickThreshold) else None
    return oscillation_of(t, w, noise=sigma, floor=RELEASE_OF_THRESHOLD * thr)


def oscillation_period_s(t: np.ndarray, x: np.ndarray, floor: float = 0.0) -> float | None:
    """Dominant period of ``x(t)`` (:func:`simcore.results.oscillation.oscillation_of`);
    None when ``|x|`` stays below ``floor`` or there is no one period."""
    osc = oscillation_of(t, x, floor=floor)
    return None if osc is None else osc.period_s
