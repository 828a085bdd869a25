"""One interval of scipy's RK45 stepped by hand, with one terminal event, under a step budget.

``solve_ivp`` integrates a whole interval before it returns, so a step limit could only be
checked between intervals (a long interval overshot ``max_steps``). Stepping scipy's own
``RK45`` here takes exactly the steps ``solve_ivp`` takes (same solver, same first step)
and locates the event as ``solve_ivp`` does (a sign change in the event's direction over a
step, then Brent's method on the step's dense output to ``4 eps``), so results are
unchanged; only the budget is now checked after every step.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.integrate import RK45, OdeSolution, OdeSolver
from scipy.optimize import brentq

EPS = float(np.finfo(float).eps)

Event = Callable[[float, np.ndarray], float]


@dataclass(frozen=True)
class Interval:
    """How an interval ended: ``"end"`` (reached ``t_end``), ``"event"`` (at ``t``),
    ``"budget"`` (more steps than allowed) or ``"failed"`` (``message`` says why)."""

    outcome: str
    t: float
    y: np.ndarray
    dense: OdeSolution | None
    steps: int
    nfev: int
    message: str = ""


def _crossed(g_old: float, g_new: float, direction: float) -> bool:
    up = g_old <= 0.0 <= g_new
    down = g_old >= 0.0 >= g_new
    return (up and direction > 0) or (down and direction < 0) or ((up or down) and direction == 0)


def integrate_interval(
    rhs: Callable[[float, np.ndarray], np.ndarray],
    t0: float,
    t_end: float,
    y0: np.ndarray,
    *,
    rtol: float,
    atol: float,
    max_step: float,
    event: Event | None,
    max_steps: int,
    method: type[OdeSolver] = RK45,
    jac: Any = None,
) -> Interval:
    """Step from ``t0`` towards ``t_end`` until the event, the end, or step ``max_steps + 1``.

    ``event`` carries ``direction`` like a ``solve_ivp`` event; it is always terminal here;
    None: no event (a smooth law). ``method``: RK45, or an implicit scipy stepper (Radau,
    with its ``jac``) for a stiff state.
    """
    extra = {} if jac is None else {"jac": jac}
    rk = method(rhs, t0, y0, t_end, rtol=rtol, atol=atol, max_step=max_step, **extra)
    direction = float(getattr(event, "direction", 0.0))
    ts: list[float] = [t0]
    pieces: list[Any] = []
    g_old = 0.0 if event is None else event(t0, y0)
    while rk.status == "running":
        if len(pieces) > max_steps:
            dense = OdeSolution(ts, pieces)
            return Interval("budget", ts[-1], rk.y.copy(), dense, len(pieces), rk.nfev)
        message = rk.step()
        if rk.status == "failed":
            dense = OdeSolution(ts, pieces) if pieces else None
            return Interval("failed", ts[-1], rk.y.copy(), dense, len(pieces), rk.nfev, message)
        t_old, t_new = ts[-1], float(rk.t)
        piece = rk.dense_output()
        g_new = 0.0 if event is None else event(t_new, rk.y)
        if event is not None and _crossed(g_old, g_new, direction):
            te = brentq(lambda t, p=piece: event(t, p(t)), t_old, t_new, xtol=4 * EPS, rtol=4 * EPS)
            ts.append(float(te))
            pieces.append(piece)
            dense = OdeSolution(ts, pieces)
            return Interval("event", float(te), piece(te), dense, len(pieces), rk.nfev)
        g_old = g_new
        ts.append(t_new)
        pieces.append(piece)
    return Interval("end", ts[-1], rk.y.copy(), OdeSolution(ts, pieces), len(pieces), rk.nfev)
