"""Linear parameters by least squares on the equations of motion (no simulation).

Where the signals allow, an equation of motion is linear in some parameters once the
measured signals are put in it:

* at the bit, with bit speed and the torque just above the bit, during slip
  (``w_b`` above twice the stick threshold, away from a stick by :data:`MARGIN_S`)::

      T_bit = J_b dw_b/dt + c_b w_b + R_b W mu_c (1 - g) + R_b W mu_s g + R_b W mu_v w_b,

  ``g(w_b)`` the friction curve's fall from 1 to 0 (``exp(-gamma w_b)`` for the Stribeck
  exponential, ``exp(-(w_b / v_s)^delta)`` for the generalised law), linear in ``J_b, c_b,
  mu_c, mu_s, mu_v``; the curve's shape parameters enter through ``g`` and are found by a
  bounded search over the linear fit's residual (variable projection: a line search for
  one, Nelder-Mead for two);
* at the top of a two-inertia chain, with top and bit speed and the motor torque::

      T_m = J_d dw_d/dt + c_r w_d + k (theta_d - theta_b) + c (w_d - w_b) + k * twist_0

  with the twist the integral of ``w_d - w_b`` and ``twist_0`` (the unknown initial twist)
  a nuisance intercept. A longer chain's top link does not see the bit's angle: no top
  equation there.

Each equation is integrated in time (from the start of each slip interval at the bit, over
chunks of :data:`CHUNK_S` at the top: a longer integral turns the torque's noise into a
random walk that trades against the slowly growing regressors) rather than differentiated: a measured speed's noise enters
``J (w - w_start)`` as it is, where a derivative would amplify it into a biased inertia (an
errors-in-variables bias: with 0.3 % noise on the top speed a differentiated top equation
put ``J_d`` and ``k`` off by an order of magnitude). Every signal is first smoothed by the
same Savitzky-Golay filter (cubic, :data:`SMOOTH_S` wide), so a linear sensor filter shared
by the channels leaves the linear terms' relation intact. Parameters not fitted move to the left side at the
template's value. The covariance is ``s^2 (A^T A)^-1`` inflated by the residual's
correlation length (smoothed residuals are not independent sample by sample).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import lsq_linear, minimize, minimize_scalar
from scipy.signal import savgol_filter

from ..results.measured import MeasuredSeries
from ..spec.case import SimulationCase
from ..spec.friction_curve import (
    GeneralisedStribeckCurve,
    StribeckCurve,
    curve_coefficient,
)
from .calibrate_params import FITTABLE

SMOOTH_S = 0.021
MARGIN_S = 0.03
CHUNK_S = 0.5  # the top equation is integrated over chunks this long (see below)
MIN_RUN_S = 0.05  # shorter slip intervals carry more edge than equation
# above this condition number of the unit-scaled regressors two parameters trade against
# each other within the data's noise: their values mean nothing alone
MAX_CONDITION = 1e8
BIT_TERMS = ("bit_inertia", "bit_damping", "mu_c", "mu_s", "viscous_friction")
BIT_BODY = ("bit_inertia",)  # the bit's own term; its damping acts at the contact
TOP_TERMS = ("drive_inertia", "drive_damping", "stiffness", "link_damping")
# each friction curve's shape parameters (FITTABLE names), found by variable projection
CURVE_SHAPE: dict[str, tuple[str, ...]] = {
    StribeckCurve.kind: ("stribeck_gamma",),
    GeneralisedStribeckCurve.kind: ("stribeck_speed", "shape_exponent"),
}
LINEAR = (*BIT_TERMS, *sorted({n for names in CURVE_SHAPE.values() for n in names}), *TOP_TERMS)


def uniform(series: MeasuredSeries) -> tuple[np.ndarray, float, dict[str, np.ndarray]]:
    t = series.t_s
    dt = float(np.median(np.diff(t)))
    grid = t[0] + dt * np.arange(int(np.floor((t[-1] - t[0]) / dt + 1e-9)) + 1)
    sig: dict[str, np.ndarray] = {
        n: np.interp(grid, t, np.asarray(series.signal(n))) for n in series.signals
    }
    return grid, dt, sig


def smooth(x: np.ndarray, dt: float, deriv: int = 0, width_s: float = SMOOTH_S) -> np.ndarray:
    n = max(5, int(round(width_s / dt)) | 1)
    return savgol_filter(x, n, 3, deriv=deriv, delta=dt)


def true_runs(keep: np.ndarray, min_len: int) -> list[tuple[int, int]]:
    """``[start, end)`` index ranges of the contiguous True runs of ``keep``."""
    edges = np.diff(np.concatenate([[0], keep.astype(np.int8), [0]]))
    starts, ends = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)
    return [(int(a), int(b)) for a, b in zip(starts, ends, strict=True) if b - a >= min_len]


def run_integral(x: np.ndarray, runs: list[tuple[int, int]], dt: float) -> np.ndarray:
    """The trapezoid integral of ``x`` from each run's start, runs concatenated."""
    out = []
    for a, b in runs:
        seg = x[a:b]
        out.append(np.concatenate([[0.0], np.cumsum(0.5 * (seg[1:] + seg[:-1]) * dt)]))
    return np.concatenate(out)


def run_change(x: np.ndarray, runs: list[tuple[int, int]]) -> np.ndarray:
    """``x - x[start]`` within each run, runs concatenated."""
    return np.concatenate([x[a:b] - x[a] for a, b in runs])


def _correlation_length(r: np.ndarray) -> float:
    r = r - r.mean()
    var = float(r @ r)
    if var == 0.0:
        return 1.0
    tau = 1.0
    for lag in range(1, min(len(r) // 4, 2000)):
        rho = float(r[:-lag] @ r[lag:]) / var
        if rho < 0.05:
            break
        tau += 2.0 * rho
    return tau


@dataclass(frozen=True)
class EquationFit:
    """What one equation of motion gave: values and stds of the fitted parameters it holds,
    the rms residual of its integrated torque [N m s], the samples it used, and ``notes``:
    per parameter, why its value must not be used (it landed on a bound, the equation is
    ill-conditioned); the calibration hands such an equation's parameters to the search."""

    values: dict[str, float]
    std: dict[str, float]
    rms: float
    samples: int
    notes: dict[str, str] = field(default_factory=dict)
    correlation: dict[str, dict[str, float]] = field(default_factory=dict)


Limits = dict[str, tuple[float, float]]


def solve_linear(
    columns: dict[str, np.ndarray],
    lhs: np.ndarray,
    extra_jac: dict[str, np.ndarray] | None = None,
    limits: Limits | None = None,
) -> tuple[dict[str, float], dict[str, float], float, dict[str, str], dict[str, dict[str, float]]]:
    """Bounded least squares on ``columns`` (``scipy.optimize.lsq_linear``, BVLS, each
    column scaled to unit norm): ``limits`` per column (a column without one, a nuisance
    intercept, is free); ``extra_jac``: the model's derivative in each nonlinear
    (curve-shape) parameter at the optimum, for their share of the covariance.

    Returns ``(values, stds, rms residual, notes, correlation)``, ``notes`` naming each
    parameter whose value is on a limit or that the columns cannot tell from another
    (condition number of the scaled matrix above :data:`MAX_CONDITION`)."""
    names = list(columns)
    limits = limits or {}
    a = np.column_stack([columns[n] for n in names])
    norm = np.linalg.norm(a, axis=0)
    norm = np.where(norm > 0.0, norm, 1.0)
    scaled = a / norm
    lo = np.array([limits.get(n, (-np.inf, np.inf))[0] for n in names]) * norm
    hi = np.array([limits.get(n, (-np.inf, np.inf))[1] for n in names]) * norm
    notes: dict[str, str] = {}
    if not (np.all(np.isfinite(scaled)) and np.all(np.isfinite(lhs))):
        return (
            {},
            {},
            math.inf,
            dict.fromkeys(limits, "a signal the equation needs is not finite"),
            {},
        )
    sv = np.linalg.svd(scaled, compute_uv=False)
    condition = float(sv[0] / sv[-1]) if sv[-1] > 0 else math.inf
    res = lsq_linear(scaled, lhs, bounds=(lo, hi), method="bvls")
    coef = res.x / norm
    for i, n in enumerate(names):
        if n in limits and res.active_mask[i] != 0:
            side = "lower" if res.active_mask[i] < 0 else "upper"
            notes[n] = f"on its {side} bound {limits[n][0 if side == 'lower' else 1]:g}"
    if condition > MAX_CONDITION:
        for n in limits:
            if n in columns:
                notes.setdefault(n, f"ill-conditioned (condition number {condition:.2g})")
    r = lhs - a @ coef
    extra = extra_jac or {}
    jac = np.column_stack([a, *extra.values()])
    dof = max(len(lhs) - jac.shape[1], 1)
    s2 = float(r @ r) / dof * _correlation_length(r)
    cov = s2 * np.linalg.pinv(jac.T @ jac)
    std = np.sqrt(np.abs(np.diag(cov)))
    values = {n: float(c) for n, c in zip(names, coef, strict=True)}
    all_names = [*names, *extra]
    stds = {n: float(s) for n, s in zip(all_names, std, strict=True)}
    kept = [i for i, n in enumerate(all_names) if n in limits or n in extra]
    correlation = correlation_of(cov[np.ix_(kept, kept)], [all_names[i] for i in kept])
    return values, stds, float(np.sqrt(np.mean(r * r))), notes, correlation


def correlation_of(cov: np.ndarray, names: list[str]) -> dict[str, dict[str, float]]:
    """The correlation matrix of ``cov`` as ``{a: {b: rho}}`` (off-diagonal entries; a
    parameter of zero variance correlates with nothing)."""
    d = np.sqrt(np.abs(np.diag(cov)))
    out: dict[str, dict[str, float]] = {}
    for i, a in enumerate(names):
        row = {}
        for j, b in enumerate(names):
            if i != j and d[i] > 0 and d[j] > 0 and math.isfinite(d[i] * d[j]):
                row[b] = float(np.clip(cov[i, j] / (d[i] * d[j]), -1.0, 1.0))
        out[a] = row
    return out


def _decay(case: SimulationCase, shape: dict[str, float], w: np.ndarray) -> np.ndarray:
    """The template's friction curve's ``g(w)`` (from 1 at rest to 0) with ``shape`` set."""
    for name, v in shape.items():
        case = FITTABLE[name].set(case, v)
    curve = case.formation.curve
    code, p = curve.encode()
    p = p.copy()
    p[2] = 0.0  # the viscous term is a column of its own
    return np.asarray(curve_coefficient(code, p, 0.0, 1.0, w))


def bit_equation(
    case: SimulationCase,
    series: MeasuredSeries,
    fit: set[str],
    threshold: float,
    limits: Limits,
    *,
    inertia: bool = True,
) -> EquationFit | None:
    """The bit's torque balance in slip (module docstring). ``inertia`` False: the torque
    was read at the contact (:mod:`simcore.studies.calibrate_sensor`), below the bit's
    inertia, so it is the contact's torque (friction and the bit's damping) alone."""
    shape_names = CURVE_SHAPE[case.formation.curve.kind]
    terms = BIT_TERMS if inertia else tuple(n for n in BIT_TERMS if n not in BIT_BODY)
    want = fit & {*terms, *shape_names}
    if not want or series.bit_speed_rad_s is None or series.bit_torque_nm is None:
        return None
    t, dt, sig = uniform(series)
    w = smooth(sig["bit_speed"], dt)
    torque = smooth(sig["bit_torque"], dt)
    wob = smooth(sig["wob"], dt) if "wob" in sig else np.full_like(t, case.wob_n)
    rw = case.string.bit.radius_m * wob
    # slip samples, away from any sample below the threshold by the margin
    low = (sig["bit_speed"] <= 2.0 * threshold).astype(float)
    pad = int(round(MARGIN_S / dt))
    near_stick = np.convolve(low, np.ones(2 * pad + 1), mode="same") > 0
    runs = true_runs(~near_stick, int(round(MIN_RUN_S / dt)))
    if sum(b - a for a, b in runs) < 20:
        return None
    n_used = sum(b - a for a, b in runs)
    w_change = run_change(w, runs)
    int_w = run_integral(w, runs, dt)
    int_torque = run_integral(torque, runs, dt)
    int_viscous = run_integral(rw * w, runs, dt)
    known = {n: FITTABLE[n].get(case) for n in (*terms, *shape_names) if n not in fit}
    shape_fit = [n for n in shape_names if n in fit]
    fixed_shape = {n: known[n] for n in shape_names if n in known}

    def columns(shape: dict[str, float]) -> tuple[dict[str, np.ndarray], np.ndarray]:
        e = _decay(case, {**fixed_shape, **shape}, w)
        regress = {
            "bit_inertia": w_change,
            "bit_damping": int_w,
            "mu_c": run_integral(rw * (1 - e), runs, dt),
            "mu_s": run_integral(rw * e, runs, dt),
            "viscous_friction": int_viscous,
        }
        lhs = int_torque - sum(known[n] * regress[n] for n in terms if n in known)
        return {n: regress[n] for n in terms if n in fit}, lhs

    def rss(x: np.ndarray) -> float:
        cols, lhs = columns(dict(zip(shape_fit, x, strict=True)))
        if not cols:
            return float(lhs @ lhs)
        a = np.column_stack(list(cols.values()))
        r = lhs - a @ np.linalg.lstsq(a, lhs, rcond=None)[0]
        return float(r @ r)

    shape, notes = _project(case, shape_fit, rss, limits)
    cols, lhs = columns(shape)
    extra = None
    if shape_fit:
        coef: dict[str, float] = {}
        if cols:
            a = np.column_stack(list(cols.values()))
            coef = dict(zip(cols, np.linalg.lstsq(a, lhs, rcond=None)[0], strict=True))
        mu_s, mu_c = (coef.get(n, known.get(n)) for n in ("mu_s", "mu_c"))
        assert mu_s is not None and mu_c is not None  # each either fitted or known
        extra = {n: _shape_derivative(case, fixed_shape, shape, n, w, rw, mu_s - mu_c, runs, dt,
                                      limits.get(n)) for n in shape_fit}  # fmt: skip
    correlation: dict[str, dict[str, float]] = {}
    if cols:
        values, std, rms, more, correlation = solve_linear(cols, lhs, extra, limits)
        notes.update(more)
    else:  # only the curve's shape fitted
        assert extra is not None
        e = _decay(case, {**fixed_shape, **shape}, w)
        friction = rw * (known["mu_c"] + (known["mu_s"] - known["mu_c"]) * e)
        r = lhs - run_integral(friction, runs, dt)
        s2 = float(r @ r) / max(len(r) - len(extra), 1) * _correlation_length(r)
        jac = np.column_stack(list(extra.values()))
        cov = s2 * np.linalg.pinv(jac.T @ jac)
        values = {}
        std = {n: float(np.sqrt(abs(c))) for n, c in zip(extra, np.diag(cov), strict=True)}
        rms = float(np.sqrt(np.mean(r * r)))
    values.update(shape)
    return EquationFit(values, std, rms, n_used, notes, correlation)


def _project(
    case: SimulationCase,
    names: list[str],
    rss: Callable[[np.ndarray], float],
    limits: Limits,
) -> tuple[dict[str, float], dict[str, str]]:
    """Variable projection: the curve-shape values that leave the least linear residual,
    searched a factor 10 either side of the template's, inside each one's ``limits`` (the
    user's range cut to the physical one). Returns the values and, for a value that ended
    on the edge of that box, a note (the data want it further out: the search decides)."""
    if not names:
        return {}, {}
    x0 = np.array([FITTABLE[n].get(case) for n in names])
    box = []
    for n, v in zip(names, x0, strict=True):
        lo, hi = limits.get(n, FITTABLE[n].limits)
        lo, hi = max(lo, 0.1 * v), min(hi, 10.0 * v)
        if not lo < hi:  # the template's value far outside the given range
            lo, hi = limits.get(n, FITTABLE[n].limits)
        box.append((lo, hi))
    if len(names) == 1:  # a bounded line search is exact enough and cheap
        (lo, hi), = box  # fmt: skip
        x = np.array([minimize_scalar(lambda g: rss(np.array([g])), bounds=(lo, hi),
                                      method="bounded").x])  # fmt: skip
    else:
        start = np.clip(x0, [b[0] for b in box], [b[1] for b in box])
        x = minimize(rss, start, method="Nelder-Mead", bounds=box,
                     options={"xatol": 1e-8, "fatol": 1e-14, "maxiter": 2000}).x  # fmt: skip
    notes: dict[str, str] = {}
    values: dict[str, float] = {}
    for n, v, (lo, hi) in zip(names, x, box, strict=True):
        v = float(np.clip(v, lo, hi))
        values[n] = v
        edge = 1e-4 * (hi - lo)
        if v <= lo + edge or v >= hi - edge:
            side = "lower" if v <= lo + edge else "upper"
            notes[n] = f"on the {side} edge {lo if side == 'lower' else hi:g} of its range"
    return values, notes


def _shape_derivative(
    case: SimulationCase,
    fixed: dict[str, float],
    shape: dict[str, float],
    name: str,
    w: np.ndarray,
    rw: np.ndarray,
    drop: float,
    runs: list[tuple[int, int]],
    dt: float,
    limits: tuple[float, float] | None,
) -> np.ndarray:
    """``d(model)/d(name)`` of the integrated friction torque: a central difference, one
    sided inwards at a limit (a step past it would be a curve the model refuses)."""
    v = shape[name]
    lo, hi = limits or FITTABLE[name].limits
    h = 1e-6 * max(abs(v), 1e-3)
    a, b = max(v - h, lo), min(v + h, hi)
    up = _decay(case, {**fixed, **shape, name: b}, w)
    down = _decay(case, {**fixed, **shape, name: a}, w)
    return run_integral(rw * drop * (up - down) / (b - a), runs, dt)


def top_equation(
    case: SimulationCase, series: MeasuredSeries, fit: set[str], threshold: float, limits: Limits
) -> EquationFit | None:
    want = fit & set(TOP_TERMS)
    needed = ("top_speed", "bit_speed", "surface_torque")
    if not want or case.string.n_elements != 2 or any(n not in series.signals for n in needed):
        return None
    t, dt, sig = uniform(series)
    n = len(t)
    step = max(int(round(CHUNK_S / dt)), 8)
    chunks = [(a, min(a + step, n)) for a in range(0, n - 4, step)]
    wd = smooth(sig["top_speed"], dt)
    rel = smooth(sig["top_speed"] - sig["bit_speed"], dt)
    twist = run_integral(rel, [(0, n)], dt)  # less the unknown initial twist
    regress = {
        "drive_inertia": run_change(wd, chunks),
        "drive_damping": run_integral(wd, chunks, dt),
        "stiffness": run_integral(twist, chunks, dt),
        "link_damping": run_change(twist, chunks),
    }
    known = {n: FITTABLE[n].get(case) for n in TOP_TERMS if n not in fit}
    lhs = run_integral(smooth(sig["surface_torque"], dt), chunks, dt)
    lhs = lhs - sum(known[n] * regress[n] for n in known)
    cols = {n: regress[n] for n in TOP_TERMS if n in fit}
    cols["initial_twist_torque"] = run_change(t, chunks)  # k * twist_0, integrated
    values, std, rms, notes, correlation = solve_linear(cols, lhs, None, limits)
    values.pop("initial_twist_torque")
    std.pop("initial_twist_torque")
    correlation.pop("initial_twist_torque", None)
    for row in correlation.values():
        row.pop("initial_twist_torque", None)
    return EquationFit(values, std, rms, len(t), notes, correlation)
