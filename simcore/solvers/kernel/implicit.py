"""The hybrid stick/slip loop of :mod:`simcore.solvers.kernel.hybrid` on the implicit SDIRK4 step.

The same events, samples and statistics rows as the explicit kernel (see there), with two
differences that come from the method: a step's continuous extension is the cubic Hermite
interpolant of its ends and their derivatives (in the quartic layout the located extremes
and events read, with the quartic term zero), and an interval after a mode switch starts
with the last accepted step size (an implicit step is not limited by the chain's stiffness,
so the explicit kernel's fresh start heuristic would throw away hundreds of steps' growth).
The per-element damping to the wall (:attr:`simcore.physics.chain.ChainModel.wall_damping`) that
this path adds travels after the explicit kernel's flat model.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ...spec.codes import STICK
from ...spec.drive import IMPOSED_SPEED
from .dopri import (
    F_DRIVE_CODE,
    F_DRIVE_DAMPING,
    F_HEADER,
    F_N,
    F_N_DRIVE_STATES,
    MAX_FACTOR,
    MIN_FACTOR,
    SAFETY,
    initial_step,
    rhs,
)
from .hybrid import (
    CHATTER,
    MAX_STEPS,
    N_STATS,
    OK,
    STEP_FAILED,
    STOPPED,
    run_outcome,
)
from .interval import (
    N_ACC,
    N_ROW,
    close_interval,
    event_value_at,
    initial_mode,
    locate_switch,
    open_row,
    record_step,
    state_at_switch,
    switch_mode,
)
from .schedules import enter_piece, next_break
from .sdirk import ERROR_EXPONENT, N_STAGES, sdirk_step


@njit(cache=True, nogil=True)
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


@njit(cache=True, nogil=True)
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


@njit(cache=True, nogil=True)
def run_implicit(
    fp,
    y0,
    t_end,
    splits,
    rtol,
    atol,
    max_step,
    max_steps,
    sample_t,
    sample_y,
    sample_mode,
    sample_dir,
    stop=None,
):
    """Integrate one run with SDIRK4 (:mod:`simcore.solvers.kernel.sdirk`). Returns ``(event_t, event_kind, rows, final_y, stats, floats)``.

    Statistics rows are closed at every mode switch and at every time of ``splits``
    (ascending, inside ``(0, t_end)``: :func:`simcore.raw.split_times`).
    ``event_t``/``event_kind``/``rows`` are buffers, valid up to ``stats[S_EVENTS]`` and
    ``stats[S_ROWS]``; ``floats = [final_direction, t_stop]``. The states at the times
    ``sample_t`` (ascending) are written into ``sample_y``/``sample_mode``/``sample_dir``
    (``stats[S_SAMPLES]`` of them). ``stop`` is the explicit kernel's stop flag (a
    one-element int8 array another thread or process may set): the run then ends with
    status ``STOPPED`` after the step that reads it. It is read after every step, not every
    ``STOP_EVERY``: an implicit step of a 1,000-element chain costs about 0.1 ms (1024 of
    them a tenth of a second), and a load beside its stage solves costs nothing.
    """
    flag = np.zeros(1, dtype=np.int8) if stop is None else stop
    n = int(fp[F_N])
    ns = 2 * n + int(fp[F_N_DRIVE_STATES])
    ia = n - 1  # bit angle
    n_splits = splits.shape[0]
    isp = 0  # the next split time

    K = np.empty((N_STAGES, ns))
    K0 = np.empty((2, ns))  # f(y) at a step's start (row 0); row 1: scratch
    work = np.empty((8, ns))
    Q = np.empty((4, ns))
    h_prev = 0.0
    y = y0.copy()
    ynew = np.empty(ns)
    ytmp = np.empty(ns)
    ye = np.empty(ns)
    ev_t = np.empty(16)
    ev_k = np.empty(16, dtype=np.int8)
    rows = np.empty((n_splits + 16, N_ROW))  # a row per split time, and some events
    acc = np.empty(N_ACC)  # the open statistics row
    stats = np.zeros(N_STATS, dtype=np.int64)
    n_ev = 0
    n_rows = 0
    steps = 0
    rejected = 0
    nfev = 0
    reversals = 0
    status = OK
    nxt = 0

    fw = fp.copy()  # this run's model: the schedules' current piece is written into it
    enter_piece(fw, 0.0, y, n)
    mode, s, n_ev = initial_mode(fw, y, ev_t, ev_k)

    t = 0.0
    t_stop = 0.0
    zero_length = 0
    while t < t_end:
        a = t
        phi_held = y[ia]
        t_bound = next_break(fw, t, t_end)  # the interval ends here at the latest
        rhs_wall(fw, mode, s, t, y, K0, 0)
        nfev += 1
        if h_prev > 0.0:
            h_abs = h_prev  # the step of the last interval: a rejection or two if too long
        else:
            h_abs = initial_step(fw, mode, s, t, y, K0, ytmp, t_bound, max_step, rtol, atol, ns)
            nfev += 1
        open_row(acc, a, y[ia])  # the open statistics row
        while isp < n_splits and splits[isp] <= a:
            isp += 1  # a split time at the interval's start closes nothing
        g_old = event_value_at(fw, mode, s, y, t)
        event = False
        te = t_end
        # a schedule's step left a stuck bit holding more than its static limit (hybrid.py)
        at_once = mode == STICK and g_old >= 0.0 and t > 0.0
        while True:
            if at_once:
                te = t
                for c in range(ns):
                    ye[c] = y[c]
                ye[2 * n - 1] = 0.0
                event = True
                break
            min_step = 10.0 * (np.nextafter(t, np.inf) - t)
            if h_abs > max_step:
                h_abs = max_step
            elif h_abs < min_step:
                h_abs = min_step
            was_rejected = False
            failed = False
            h = 0.0
            t_new = t
            while True:
                if h_abs < min_step:
                    failed = True
                    break
                t_new = t + h_abs
                if t_new > t_bound:
                    t_new = t_bound
                h = t_new - t
                h_abs = abs(h)
                err = sdirk_step(fw, mode, s, t, y, h, K, ynew, work, rtol, atol, ns)
                nfev += N_STAGES
                if err < 1.0:
                    if err == 0.0:
                        factor = MAX_FACTOR
                    else:
                        factor = min(MAX_FACTOR, SAFETY * err**ERROR_EXPONENT)
                    if was_rejected:
                        factor = min(1.0, factor)
                    h_abs *= factor
                    break
                if math.isinf(err):
                    h_abs *= 0.25
                else:
                    h_abs *= max(MIN_FACTOR, SAFETY * err**ERROR_EXPONENT)
                was_rejected = True
                rejected += 1
            if failed:
                status = STEP_FAILED
                t_stop = t
                break
            steps += 1
            if steps > max_steps:
                status = MAX_STEPS
                t_stop = t
                break
            if flag[0] != 0:
                status = STOPPED
                t_stop = t
                break
            hermite(y, ynew, K0, K, h, Q, ns)
            h_prev = h_abs
            crossed, g_new, t1, last = locate_switch(
                fw, mode, s, Q, y, ynew, t, t_new, h, t_bound, g_old
            )
            final = last and t_bound >= t_end  # samples at t1 itself only at the run's end
            rows, n_rows, isp, nxt = record_step(
                fw, mode, s, Q, y, t, h, t1, final, splits, isp, rows, n_rows, acc,
                sample_t, sample_y, sample_mode, sample_dir, nxt,
            )  # fmt: skip
            if crossed:
                te = t1
                state_at_switch(fw, mode, Q, y, t, h, te, phi_held, ye)
                event = True
                break
            t = t_new
            for c in range(ns):
                y[c] = ynew[c]
                K0[0, c] = K[N_STAGES - 1, c]
            g_old = g_new
            if last:
                break
        if status != OK:
            break
        rows, n_rows = close_interval(rows, n_rows, acc, te if event else t_bound, mode)
        if not event:
            if t_bound >= t_end:
                t = t_end
                break
            t = t_bound  # a schedule's breakpoint: its next piece starts here
            enter_piece(fw, t, y, n)
            continue
        zero_length = zero_length + 1 if te - a <= 0.0 else 0
        if zero_length > 10:
            status = CHATTER
            t_stop = te
            break
        mode, s, ev_t, ev_k, n_ev, reversals = switch_mode(
            fw, ye, mode, s, te, ev_t, ev_k, n_ev, reversals
        )
        t = te
        for c in range(ns):
            y[c] = ye[c]

    floats = run_outcome(
        stats, steps, rejected, nfev, reversals, mode, status, nxt, n_ev, n_rows, s,
        t_stop if status != OK else t,
    )  # fmt: skip
    return ev_t, ev_k, rows, y, stats, floats
