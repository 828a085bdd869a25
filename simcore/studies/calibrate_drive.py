"""The drive's own equation: a PI speed loop's gains from the top speed and motor torque.

A :class:`~simcore.spec.drive.SpeedControlledDrive` commands ``T_cmd = k_p e + z`` with
``e = w_set - w_d`` and ``dz/dt = k_i e``; while the motor torque is inside its limits
(``0 < T_m < T_max``, no anti-windup term) it is ``T_m = T_cmd``, so over an interval
starting at ``a``::

    T_m(t) - T_m(a) = k_p (e(t) - e(a)) + k_i * integral_a^t e

linear in ``k_p, k_i`` and needing only the surface signals (top speed, surface torque);
the set speed is the template's (a driller knows it). Each interval gets its own intercept
(the integrator's state at its start) rather than subtracting its first sample: that
sample's noise would shift the whole interval (with 1 % noise the differenced form
scattered ``k_i`` by 8 % over seeds, the intercept form by 2 %).

Why this matters: the search's loss sees the gains only through the limit cycle's
phase-free figures, which a PI loop's integral gain barely moves once the friction is free
(on the synthetic rig, surface signals only, the search put ``k_i`` 41 % off with a small
Gauss-Newton std). The drive law itself pins it down.

As in :mod:`simcore.studies.calibrate_linear`, nothing is differentiated (the integral of
``e`` over chunks of :data:`calibrate_linear.CHUNK_S` enters, not ``dT/dt``) and every
signal is smoothed by the same filter first; samples
near a clipped torque (within :data:`CLIP_MARGIN` of 0 or the limit, or closer than
:data:`calibrate_linear.MARGIN_S` to such a sample) are left out, because the integrator's
back-calculation acts there.
"""

from __future__ import annotations

import numpy as np

from ..results.measured import MeasuredSeries
from ..spec.case import SimulationCase
from ..spec.drive import SpeedControlledDrive
from .calibrate_linear import (
    CHUNK_S,
    MARGIN_S,
    MIN_RUN_S,
    EquationFit,
    Limits,
    run_integral,
    smooth,
    solve_linear,
    true_runs,
    uniform,
)

DRIVE_TERMS = ("kp", "ki")
CLIP_MARGIN = 0.02  # of the torque limit


def _chunks(runs: list[tuple[int, int]], step: int, min_len: int) -> list[tuple[int, int]]:
    out = []
    for a, b in runs:
        for lo in range(a, b, step):
            hi = min(lo + step, b)
            if hi - lo >= min_len:
                out.append((lo, hi))
    return out


def drive_equation(
    case: SimulationCase, series: MeasuredSeries, fit: set[str], threshold: float, limits: Limits
) -> EquationFit | None:
    """The fitted PI terms (:class:`~simcore.studies.calibrate_linear.EquationFit`), or None when
    the drive is not a PI loop, nothing of it is fitted, or the signals are missing."""
    drive = case.drive
    if (
        not isinstance(drive, SpeedControlledDrive)
        or not fit & set(DRIVE_TERMS)
        or any(n not in series.signals for n in ("top_speed", "surface_torque"))
    ):
        return None
    t, dt, sig = uniform(series)
    wd = smooth(sig["top_speed"], dt)
    torque = smooth(sig["surface_torque"], dt)
    limit = drive.torque_limit_nm
    clipped = (torque <= CLIP_MARGIN * limit) | (torque >= (1 - CLIP_MARGIN) * limit)
    pad = int(round(MARGIN_S / dt))
    near = np.convolve(clipped.astype(float), np.ones(2 * pad + 1), mode="same") > 0
    min_len = max(int(round(MIN_RUN_S / dt)), 8)
    chunks = _chunks(true_runs(~near, min_len), max(int(round(CHUNK_S / dt)), 8), min_len)
    if sum(b - a for a, b in chunks) < 20:
        return None
    rows = np.concatenate([np.arange(a, b) for a, b in chunks])
    e = drive.speed_rad_s - wd  # T = k_p e + k_i int_a e + c
    regress = {"kp": e[rows], "ki": run_integral(e, chunks, dt)}
    lhs = torque[rows]
    for name, gain in (("kp", drive.kp_nms_per_rad), ("ki", drive.ki_nm_per_rad)):
        if name not in fit:
            lhs = lhs - gain * regress.pop(name)
    # one intercept per chunk (the integrator's state at its start, and k_p w_set): a
    # start sample's noise then weighs no more than any other sample's
    at = np.concatenate([np.full(b - a, i) for i, (a, b) in enumerate(chunks)])
    for i in range(len(chunks)):
        regress[f"_c{i}"] = (at == i).astype(np.float64)
    values, std, rms, notes, correlation = solve_linear(regress, lhs, None, limits)
    for i in range(len(chunks)):
        values.pop(f"_c{i}")
        std.pop(f"_c{i}")
    return EquationFit(values, std, rms, sum(b - a for a, b in chunks), notes, correlation)
