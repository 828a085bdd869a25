"""The implicit method of the shared loop (:mod:`.loop`): SDIRK4, :mod:`.sdirk`.

The same events, samples and statistics rows as the explicit method (:mod:`.explicit`;
both run the one loop of :func:`.loop.make_run`), with the differences that come from the
method: a step's continuous extension is the cubic Hermite interpolant of its ends and their
derivatives (in the quartic layout the located extremes and events read, with the quartic
term zero); an interval after a mode switch starts with the last accepted step size; a
trial step whose stages found no solution shrinks by a quarter; and the stop flag is read
after every step, not every 1024: an implicit step of a 1,000-element chain costs about
0.1 ms (1024 of them a tenth of a second), and a load beside its stage solves costs nothing.
The per-element damping to the wall (:attr:`simcore.physics.chain.ChainModel.wall_damping`)
that this path adds travels after the explicit kernel's flat model.
"""

from __future__ import annotations

import numpy as np

from ...spec.codes import STICK
from ...spec.drive import IMPOSED_SPEED
from ._jit import borrowing, owning
from .dopri import F_DRIVE_CODE, F_DRIVE_DAMPING, F_HEADER, F_N, initial_step, rhs
from .sdirk import ERROR_EXPONENT, N_STAGES, sdirk_step

NFEV_PER_STEP = N_STAGES
INF_SHRINK = 0.25  # a stage without a solution: a clearly smaller step resolves it
STOP_EVERY = 1

__all__ = ["ERROR_EXPONENT", "INF_SHRINK", "NFEV_PER_STEP", "STOP_EVERY"]


@borrowing
def rhs_wall(fp, mode, s, t, y, out, row):
    """``out[row] = dy/dt``: the explicit kernel's right-hand side plus the wall damping."""
    rhs(fp, mode, s, t, y, out, row)
    n = int(fp[F_N])
    og = F_HEADER + 3 * n - 2
    kinematic = fp[F_DRIVE_CODE] == IMPOSED_SPEED  # its element's speed is prescribed
    for i in range(1 if kinematic else 0, n):
        d = fp[og + i] - (fp[F_DRIVE_DAMPING] if i == 0 else 0.0)
        out[row, n + i] -= d * y[n + i] / fp[F_HEADER + i]
    if mode == STICK:
        out[row, 2 * n - 1] = 0.0


@borrowing
def hermite(y0, y1, K0, K, h, Q, ns):
    """Cubic Hermite interpolant of a step in the quartic layout ``y0 + h sum Q_j x^(j+1)``."""
    last = K.shape[0] - 1
    for c in range(ns):
        f0 = K0[0, c]
        f1 = K[last, c]
        d = (y1[c] - y0[c]) / h
        Q[0, c] = f0
        Q[1, c] = 3.0 * d - 2.0 * f0 - f1
        Q[2, c] = f0 + f1 - 2.0 * d
        Q[3, c] = 0.0


@owning
def buffers(ns):
    """``(K, F, W)``: the five stage derivatives, ``f`` at a step's start (row 0; row 1 is
    :func:`.dopri.initial_step`'s scratch) and the stage solves' scratch."""
    return np.empty((N_STAGES, ns)), np.empty((2, ns)), np.empty((8, ns))


@borrowing
def first_step(fp, mode, s, t, y, F, ytmp, t_bound, max_step, rtol, atol, ns, h_prev):
    """``f(t, y)`` into ``F[0]`` and the interval's first trial step: ``(h, evaluations)``.

    After a switch the interval starts with the last accepted step size: an implicit step
    is not limited by the chain's stiffness, so a fresh start would throw away hundreds of
    steps' growth (a rejection or two if it is too long)."""
    rhs_wall(fp, mode, s, t, y, F, 0)
    if h_prev > 0.0:
        return h_prev, 1
    return initial_step(fp, mode, s, t, y, F, ytmp, t_bound, max_step, rtol, atol, ns), 2


@borrowing
def attempt(fp, mode, s, t, y, h, K, F, W, ynew, ytmp, rtol, atol, ns):
    """One trial SDIRK4 step into ``ynew`` (``K[4] = f(ynew)``: stiffly accurate); its error
    norm, ``inf`` if a stage's end equations had no solution."""
    return sdirk_step(fp, mode, s, t, y, h, K, ynew, W, rtol, atol, ns)


@borrowing
def interpolant(y, ynew, K, F, h, Q, ns):
    """The accepted step's cubic Hermite extension into ``Q`` (quartic layout)."""
    hermite(y, ynew, F, K, h, Q, ns)
