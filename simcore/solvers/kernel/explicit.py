"""The explicit method of the shared loop (:mod:`.loop`): Dormand-Prince 5(4), :mod:`.dopri`.

A method is a module the loop is compiled against (:func:`.loop.make_run`); it provides
``buffers``, ``first_step``, ``attempt`` and ``interpolant`` and the constants below. Here
every interval starts afresh (``f(y0)`` and scipy's initial-step heuristic), as one
``solve_ivp`` call of the reference path does, and the step's continuous extension is
scipy's quartic.
"""

from __future__ import annotations

import numpy as np

from ._jit import borrowing, owning
from .dopri import ERROR_EXPONENT, MIN_FACTOR, dense_coefficients, dopri_step, initial_step, rhs

NFEV_PER_STEP = 6  # FSAL: the seventh stage is the next step's first
# a trial step whose error is inf shrinks by what scipy's rule gives it (0.9 inf^-0.2 = 0)
INF_SHRINK = MIN_FACTOR
# steps between two reads of the stop flag (a read is cheap; a step of a long chain is not)
STOP_EVERY = 1024

__all__ = ["ERROR_EXPONENT", "INF_SHRINK", "NFEV_PER_STEP", "STOP_EVERY"]


@owning
def buffers(ns):
    """``(K, F, W)``: the seven stages, the row holding ``f`` at a step's start (``K[0]``
    itself: first same as last) and the method's scratch (none)."""
    K = np.empty((7, ns))
    return K, K, np.empty((1, 1))


@borrowing
def first_step(fp, mode, s, t, y, F, ytmp, t_bound, max_step, rtol, atol, ns, h_prev):
    """``f(t, y)`` into ``F[0]`` and the interval's first trial step: ``(h, evaluations)``."""
    rhs(fp, mode, s, t, y, F, 0)
    return initial_step(fp, mode, s, t, y, F, ytmp, t_bound, max_step, rtol, atol, ns), 2


@borrowing
def attempt(fp, mode, s, t, y, h, K, F, W, ynew, ytmp, rtol, atol, ns):
    """One trial step into ``ynew`` (``K[6] = f(ynew)``); its error norm."""
    return dopri_step(fp, mode, s, t, y, h, K, ynew, ytmp, rtol, atol, ns)


@borrowing
def interpolant(y, ynew, K, F, h, Q, ns):
    """The accepted step's quartic continuous extension (scipy's ``RK45``) into ``Q``."""
    dense_coefficients(K, Q, ns)
