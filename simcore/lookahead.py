"""Will a bit that is stuck at the end of a run ever break away?

A run can end during an ordinary stick phase of sustained stick-slip (the drive still
winding the string up) or with the bit stuck for good (the motor torque held by static
friction, model.md section 3). With the bit locked the rest of the chain is a smooth
(for a constant torque, linear) system, so the question is answered by integrating it on
from the final state until it has settled: several of its slowest decay times.
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

from .case import STICK
from .model import ChainModel, derivatives, link_torques

MAX_HORIZON_S = 3600.0


def locked_decay_time_s(y: np.ndarray, m: ChainModel) -> float:
    """Slowest decay time ``1 / min |Re lambda|`` of the chain with the bit locked."""
    n = m.n
    free = [i for i in range(m.n_states) if i not in (n - 1, 2 * n - 1)]
    f0 = derivatives(y, m, STICK, 1.0)
    jac = np.empty((len(free), len(free)))
    for col, i in enumerate(free):
        h = 1e-3 * max(1.0, abs(y[i]))
        yp = y.copy()
        yp[i] += h
        jac[:, col] = (derivatives(yp, m, STICK, 1.0) - f0)[free] / h
    rate = float(np.min(np.abs(np.linalg.eigvals(jac).real)))
    return MAX_HORIZON_S if rate <= 1.0 / MAX_HORIZON_S else 1.0 / rate


def breaks_away_later(y_final: np.ndarray, m: ChainModel, *, rtol: float = 1e-8) -> bool:
    """True if the locked chain, left alone from ``y_final``, brings ``|T_e|`` to ``T_s``."""
    y = np.asarray(y_final, dtype=np.float64)[: m.n_states].copy()
    y[2 * m.n - 1] = 0.0
    if abs(float(link_torques(y, m)[-1])) >= m.static_limit:
        return True
    horizon = min(MAX_HORIZON_S, 25.0 * locked_decay_time_s(y, m))

    def event(_t: float, yy: np.ndarray) -> float:
        return abs(float(link_torques(yy, m)[-1])) - m.static_limit

    event.terminal = True  # type: ignore[attr-defined]
    event.direction = 1.0  # type: ignore[attr-defined]
    sol = solve_ivp(
        lambda _t, yy: derivatives(yy, m, STICK, 1.0),
        (0.0, horizon),
        y,
        rtol=rtol,
        atol=1e-10,
        events=event,
    )
    return bool(sol.status == 1)
