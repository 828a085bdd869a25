"""Will a bit that is stuck at the end of a run ever break away?

A run can end during an ordinary stick phase of sustained stick-slip (the drive still
winding the string up) or with the bit stuck for good (the motor torque held by static
friction, docs/model.md section 3). With the bit locked, the rest of the chain is a smooth
system, so the question is answered by following it on from the final state until it
has settled (many of its slowest decay times):

* constant torque: the locked chain is linear, ``x' = A x + b``, so the torque reaching
  the bit is a sum of damped exponentials in closed form (the eigen-decomposition of A);
  its largest magnitude over the horizon is found on a grid finer than the fastest mode
  and polished by a bounded scalar search;
* a motor's torque-speed line: linear too, the same closed form;
* speed control: the torque limits make it non-linear; it is integrated with ``solve_ivp``;
* an imposed speed: it winds the stuck string up without end, so the bit breaks away;
* a long or stiff chain (or one damped by the wall): a registered O(N) lookahead.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq, minimize_scalar

from ..spec.case import STICK
from ..spec.drive import DRIVE_CODES
from .chain import ChainModel, derivatives, link_torques

MAX_HORIZON_S = 3600.0
DECAY_TIMES = 25.0
MAX_GRID_POINTS = 400_000
# On a long or stiff chain the dense eigen-decomposition and scipy's explicit integration
# cost seconds (O(N^3), or a crawl): a registered O(N) lookahead (the implicit path's,
# simcore.solvers.kernel.implicit_lookahead) answers instead where it says it applies
# (it returns None elsewhere).
DENSE_MAX_ELEMENTS = 40
FAST_LOOKAHEAD: list[Callable[[np.ndarray, ChainModel], bool | None]] = []


def register_fast_lookahead(fn: Callable[[np.ndarray, ChainModel], bool | None]) -> None:
    FAST_LOOKAHEAD[:] = [fn]


GRID_CHUNK = 2048  # grid points evaluated at once


def _free_states(m: ChainModel) -> list[int]:
    return [i for i in range(m.n_states) if i not in (m.n - 1, 2 * m.n - 1)]


def locked_jacobian(y: np.ndarray, m: ChainModel) -> tuple[np.ndarray, np.ndarray]:
    """``(A, f(y))`` of the locked chain in its free states (exact for a linear chain)."""
    free = _free_states(m)
    f0 = derivatives(y, m, STICK, 1.0)
    jac = np.empty((len(free), len(free)))
    for col, i in enumerate(free):
        h = 1e-3 * max(1.0, abs(y[i]))
        yp = y.copy()
        yp[i] += h
        jac[:, col] = (derivatives(yp, m, STICK, 1.0) - f0)[free] / h
    return jac, f0[free]


def locked_decay_time_s(y: np.ndarray, m: ChainModel) -> float:
    """Slowest decay time ``1 / min |Re lambda|`` of the chain with the bit locked."""
    rate = float(np.min(np.abs(np.linalg.eigvals(locked_jacobian(y, m)[0]).real)))
    return MAX_HORIZON_S if rate <= 1.0 / MAX_HORIZON_S else 1.0 / rate


def breaks_away_later(
    y_final: np.ndarray, m: ChainModel, *, rtol: float = 1e-8, method: str = "auto"
) -> bool:
    """True if the locked chain, left alone from ``y_final``, brings ``|T_e|`` to ``T_s``.

    ``method``: ``"auto"`` (closed form for a constant torque, else integration),
    ``"linear"`` or ``"integrate"`` (to cross-check the two).
    """
    y = np.asarray(y_final, dtype=np.float64)[: m.n_states].copy()
    y[2 * m.n - 1] = 0.0
    if abs(float(link_torques(y, m)[-1])) >= m.static_limit:
        return True
    law = DRIVE_CODES[m.drive_code]
    if math.isinf(law.held_torque(m.drive_params)):
        return True  # an imposed speed winds a stuck string up without end
    if method == "auto" and FAST_LOOKAHEAD:
        fast = FAST_LOOKAHEAD[0](y, m)
        if fast is not None:
            return fast
    if method == "linear" or (method == "auto" and law.locked_linear):
        return _linear_peak_torque(y, m) >= m.static_limit
    return _integrated_breakaway(y, m, rtol)


def _linear_peak_torque(y: np.ndarray, m: ChainModel) -> float:
    """Largest ``|T_e(t)|``, ``t >= 0``, of the locked linear chain started at ``y``, if it
    reaches ``T_s``; otherwise some value below ``T_s`` (the search stops once it cannot)."""
    free = _free_states(m)
    a, f0 = locked_jacobian(y, m)
    lam, vec = np.linalg.eig(a)
    # x(t) - x0 = sum_j v_j c_j (exp(lam_j t) - 1) with A V c = f(x0), i.e. c = Lambda^-1 V^-1 f.
    coeff = np.linalg.solve(vec, f0) / lam
    # T_e is linear in the free states: its gradient, read off link_torques.
    grad = np.empty(len(free))
    base = float(link_torques(y, m)[-1])
    for col, i in enumerate(free):
        yp = y.copy()
        yp[i] += 1.0
        grad[col] = float(link_torques(yp, m)[-1]) - base
    amp = (grad @ vec) * coeff  # T_e(t) = base + sum_j amp_j (exp(lam_j t) - 1)

    def torque(t: np.ndarray | float) -> np.ndarray:
        tt = np.atleast_1d(np.asarray(t, dtype=np.float64))
        return base + np.real(np.expm1(np.outer(tt, lam)) @ amp)  # conjugate pairs sum to real

    settled = float(base - np.real(np.sum(amp)))  # T_e as t -> infinity
    if abs(settled) >= m.static_limit:
        return abs(settled)

    # |T_e(t)| <= |settled| + sum_j |amp_j| exp(Re lam_j t): past the time this envelope
    # drops below T_s the bit cannot break away, so only [0, t_stop] needs a search.
    def envelope(t: float) -> float:
        return abs(settled) + float(np.sum(np.abs(amp) * np.exp(lam.real * t))) - m.static_limit

    decay = float(np.min(np.abs(lam.real)))
    horizon = MAX_HORIZON_S if decay <= DECAY_TIMES / MAX_HORIZON_S else DECAY_TIMES / decay
    t_stop = (
        horizon
        if envelope(horizon) > 0.0
        else (0.0 if envelope(0.0) <= 0.0 else brentq(envelope, 0.0, horizon))
    )
    if t_stop == 0.0:
        return abs(base)
    dt = 0.1 / float(np.max(np.abs(lam)))  # ~60 points per period of the fastest mode
    count = int(min(MAX_GRID_POINTS, np.ceil(t_stop / dt) + 1))
    grid = np.linspace(0.0, t_stop, count)
    # in chunks: the whole grid at once is a (count x n_states) complex matrix, gigabytes
    # for a long chain, while a chunk keeps the working memory at a few megabytes
    values = np.concatenate(
        [np.abs(torque(grid[i : i + GRID_CHUNK])) for i in range(0, count, GRID_CHUNK)]
    )
    i = int(np.argmax(values))
    lo, hi = grid[max(i - 1, 0)], grid[min(i + 1, count - 1)]
    best = minimize_scalar(
        lambda t: -abs(float(torque(t)[0])),
        bounds=(lo, hi),
        method="bounded",
        options={"xatol": 1e-9 * max(hi, 1.0)},
    )
    return max(float(values[i]), -float(best.fun))


def _integrated_breakaway(y: np.ndarray, m: ChainModel, rtol: float) -> bool:
    horizon = min(MAX_HORIZON_S, DECAY_TIMES * locked_decay_time_s(y, m))

    def event(_t: float, yy: np.ndarray) -> float:
        return abs(float(link_torques(yy, m)[-1])) - m.static_limit

    event.terminal = True  # type: ignore[attr-defined]
    event.direction = 1.0  # type: ignore[attr-defined]
    # LSODA, not RK45: a PI loop's gain on a light drive inertia makes the locked chain
    # stiff, and an explicit method then crawls through a horizon of up to an hour (a
    # calibration's candidate stuck at the end of its run took minutes here); LSODA
    # switches to a BDF method where it is stiff and stays explicit where it is not
    sol = solve_ivp(
        lambda _t, yy: derivatives(yy, m, STICK, 1.0),
        (0.0, horizon),
        y,
        method="LSODA",
        rtol=rtol,
        atol=1e-10,
        events=event,
    )
    return bool(sol.status == 1)
