"""What the loop (:mod:`.loop`) does around an accepted step, whatever the method.

The explicit method (:mod:`.explicit`, Dormand-Prince) and the implicit one
(:mod:`.implicit`, SDIRK4) differ in how they take a step and in its continuous extension
(quartic or cubic Hermite, both in the quartic layout ``y_old + h sum Q_j x^(j+1)``); what
is done with an accepted step is the same, and lives here:

* :func:`initial_mode`: the bit's mode at the start;
* :func:`locate_switch`: the event function at the step's ends, a crossing located on the
  interpolant (and a break-away nudged until ``|T_e| >= T_s`` holds in floating point);
* :func:`record_step`: the samples in ``[t, t1)`` and the statistics rows closed at every
  split time the step crosses (``acc`` holds the open row);
* :func:`state_at_switch`, :func:`close_interval`, :func:`switch_mode`: the state at a
  switch, the interval's last row, and the new mode (an event, or a reversal).

Semantics: :mod:`simcore.solvers.kernel.loop`'s docstring.
"""

from __future__ import annotations

import math

import numpy as np

from ...spec.codes import EVENT_SLIP, EVENT_STICK, SLIP, STICK
from ...units import RAD_S_PER_RPM
from ._jit import borrowing, owning
from .dopri import (
    F_BRISTLES,
    F_N,
    F_PIECE_T0,
    F_ROP_COEFFICIENT,
    F_ROP_EXPONENT,
    F_ROP_RATE,
    F_ZERO_CROSSING,
    bit_torque,
    dense_at,
    dense_bit_torque,
    dense_x,
    static_limit_at,
)
from .extremes import fold_extremes

# segment row columns (the fields of simcore.results.result.SEGMENT_DTYPE)
N_ROW = 7
# the open statistics row: its start, the bit angle there, speed extremes, ROP integral,
# and the bit angle at the end of what has been folded in
R_A, R_PHI, R_WMAX, R_WMIN, R_ROP, R_PHI_END = range(6)
N_ACC = 6

GL_X = (-0.8611363115940526, -0.33998104358485626, 0.33998104358485626, 0.8611363115940526)
GL_W = (0.34785484513745357, 0.6521451548625464, 0.6521451548625464, 0.34785484513745357)
EPS = 2.220446049250313e-16


@borrowing
def _event_value(fp, mode, s, Q, y_old, t_old, h, t):
    if mode == STICK:
        return abs(dense_bit_torque(fp, Q, y_old, t_old, h, t)) - static_limit_at(fp, t)
    n = int(fp[F_N])
    return s * dense_at(Q, y_old, t_old, h, t, 2 * n - 1) + fp[F_ZERO_CROSSING]


@borrowing
def _locate(fp, mode, s, Q, y_old, t_old, h, a, b, ga, gb):
    """A root of the event function in ``[a, b]`` (signs of ``ga``, ``gb`` differ): Illinois."""
    if ga == 0.0:
        return a
    if gb == 0.0:
        return b
    side = 0
    for it in range(200):
        if b - a <= 4.0 * EPS * max(1.0, abs(b)):
            break
        c = (a * gb - b * ga) / (gb - ga)
        if it >= 60 or not (a < c < b):
            c = 0.5 * (a + b)
        gc = _event_value(fp, mode, s, Q, y_old, t_old, h, c)
        if gc == 0.0:
            return c
        if (gc > 0.0) == (gb > 0.0):
            b, gb = c, gc
            if side == -1:
                ga *= 0.5
            side = -1
        else:
            a, ga = c, gc
            if side == 1:
                gb *= 0.5
            side = 1
    return b


@borrowing
def _rop(fp, w, t):
    # a WOB schedule moves the coefficient (it is cut at 0 below the WOB threshold)
    coef = fp[F_ROP_COEFFICIENT] + fp[F_ROP_RATE] * (t - fp[F_PIECE_T0])
    if coef <= 0.0:
        return 0.0
    return coef * (max(w, 0.0) / RAD_S_PER_RPM) ** fp[F_ROP_EXPONENT]


@borrowing
def _fold(fp, Q, y_old, t_old, h, inv_h, lo, hi, ib, wmax, wmin, rop):
    """Fold ``[lo, hi]`` (inside one step) into a row: located speed extremes, ROP by 4-point GL."""
    half = 0.5 * (hi - lo)
    mid = 0.5 * (hi + lo)
    for q in range(4):
        w = dense_x(Q, y_old, h, (mid + half * GL_X[q] - t_old) * inv_h, ib)
        wmax = max(wmax, w)
        wmin = min(wmin, w)
        rop += half * GL_W[q] * _rop(fp, w, mid + half * GL_X[q])
    wmax, wmin = fold_extremes(
        Q, y_old, h, ib, (lo - t_old) * inv_h, (hi - t_old) * inv_h, wmax, wmin
    )
    return wmax, wmin, rop


@owning
def _grow_rows(rows, n_rows, need):
    """``rows`` (``n_rows`` of them filled) with room for ``need`` rows at least."""
    if need <= rows.shape[0]:
        return rows
    size = 2 * rows.shape[0]
    while size < need:
        size *= 2
    bigger = np.empty((size, N_ROW))
    bigger[:n_rows] = rows[:n_rows]
    return bigger


@owning
def grow_events(ev_t, ev_k, n_ev):
    if n_ev < ev_t.shape[0]:
        return ev_t, ev_k
    t2 = np.empty(2 * ev_t.shape[0])
    k2 = np.empty(2 * ev_t.shape[0], dtype=np.int8)
    t2[:n_ev] = ev_t[:n_ev]
    k2[:n_ev] = ev_k[:n_ev]
    return t2, k2


@borrowing
def open_row(acc, a, phi):
    """Start the statistics row of an interval (or of a split) at ``a``, bit angle ``phi``."""
    acc[R_A] = a
    acc[R_PHI] = phi
    acc[R_WMAX] = -np.inf
    acc[R_WMIN] = np.inf
    acc[R_ROP] = 0.0
    acc[R_PHI_END] = phi


@borrowing
def initial_mode(fp, y, ev_t, ev_k):
    """``(mode, s, n_events)`` at the start: a turning bit slips its way; a bit at rest
    slips at once (an event at t = 0) if the torque on it reaches the static limit. Under
    the LuGre law the bit is never locked: it starts (and stays) in slip, no event."""
    ib = 2 * int(fp[F_N]) - 1
    if y[ib] != 0.0 or fp[F_BRISTLES] != 0.0:
        return SLIP, math.copysign(1.0, y[ib]), 0
    torque = bit_torque(fp, y)
    if abs(torque) >= static_limit_at(fp, 0.0):
        ev_t[0] = 0.0
        ev_k[0] = EVENT_SLIP
        return SLIP, math.copysign(1.0, torque), 1
    return STICK, 1.0, 0


@borrowing
def event_value_at(fp, mode, s, y, t):
    """The event function at state ``y`` at ``t``: ``|T_e| - T_s(t)`` in stick,
    ``s w_b + offset`` in slip."""
    if mode == STICK:
        return abs(bit_torque(fp, y)) - static_limit_at(fp, t)
    return s * y[2 * int(fp[F_N]) - 1] + fp[F_ZERO_CROSSING]


@borrowing
def locate_switch(fp, mode, s, Q, y, ynew, t, t_new, h, t_end, g_old):
    """Returns ``(crossed, g_new, t1, last)``: whether the step ``[t, t_new]`` switches the
    mode, the event function at its end, where the step's part in this mode ends (the
    located switch, or ``t_new``) and whether the interval ends with it (``t_end``: the
    interval's end, a schedule's breakpoint or the run's)."""
    g_new = event_value_at(fp, mode, s, ynew, t_new)
    # stick: rising through zero; slip: falling (scipy's find_active_events)
    crossed = (g_old <= 0.0 <= g_new) if mode == STICK else (g_new <= 0.0 <= g_old)
    if not crossed:
        return False, g_new, t_new, t_new >= t_end
    te = _locate(fp, mode, s, Q, y, t, h, t, t_new, g_old, g_new)
    if mode == STICK:
        nudge = max(abs(te), 1.0) * 4.0 * EPS
        for _ in range(60):
            lim = static_limit_at(fp, te)
            if abs(dense_bit_torque(fp, Q, y, t, h, te)) >= lim or te >= t_end:
                break
            te = min(te + nudge, t_end)
            nudge *= 2.0
    return True, g_new, te, False


@borrowing
def record_step(
    fp,
    mode,
    s,
    Q,
    y,
    t,
    h,
    t1,
    last,
    splits,
    isp,
    rows,
    n_rows,
    acc,
    sample_t,
    sample_y,
    sample_mode,
    sample_dir,
    nxt,
):
    """Samples in ``[t, t1)`` (and ``t1`` itself at the end of the run), then statistics:
    a row closed at every split time in ``[t, t1)``, the rest folded into ``acc``.
    Returns ``(n_rows, isp, nxt)``; ``rows`` has room for every split time left (the
    buffer starts with a row per split time, and :func:`close_interval` keeps it so)."""
    n = int(fp[F_N])
    ns = y.shape[0]
    ib = 2 * n - 1
    ia = n - 1
    inv_h = 1.0 / h
    n_samples = sample_y.shape[0]
    while nxt < n_samples:
        ts = sample_t[nxt]
        if not (ts < t1 or (last and ts <= t1)):
            break
        x = (ts - t) * inv_h
        x2 = x * x
        x3 = x2 * x
        x4 = x3 * x
        row = sample_y[nxt]
        for c in range(ns):
            row[c] = y[c] + h * (Q[0, c] * x + Q[1, c] * x2 + Q[2, c] * x3 + Q[3, c] * x4)
        if mode == STICK:
            sample_y[nxt, ib] = 0.0
        sample_mode[nxt] = mode
        sample_dir[nxt] = s
        nxt += 1
    lo = t
    # close a row at every split time this step crosses (a step may cross several)
    n_splits = splits.shape[0]
    while isp < n_splits and splits[isp] < t1:
        sp = splits[isp]
        isp += 1
        rows[n_rows, 0] = acc[R_A]
        rows[n_rows, 1] = sp
        rows[n_rows, 2] = mode
        if mode == SLIP:
            if sp > lo:
                acc[R_WMAX], acc[R_WMIN], acc[R_ROP] = _fold(
                    fp, Q, y, t, h, inv_h, lo, sp, ib, acc[R_WMAX], acc[R_WMIN], acc[R_ROP]
                )
            phi_split = dense_x(Q, y, h, (sp - t) * inv_h, ia)
            rows[n_rows, 3] = phi_split - acc[R_PHI]
            rows[n_rows, 4] = acc[R_WMAX]
            rows[n_rows, 5] = acc[R_WMIN]
            rows[n_rows, 6] = acc[R_ROP] / 3600.0
            open_row(acc, sp, phi_split)
            lo = sp
        else:
            rows[n_rows, 3:] = 0.0
            acc[R_A] = sp
        n_rows += 1
    if mode == SLIP and t1 > lo:
        acc[R_WMAX], acc[R_WMIN], acc[R_ROP] = _fold(
            fp, Q, y, t, h, inv_h, lo, t1, ib, acc[R_WMAX], acc[R_WMIN], acc[R_ROP]
        )
        acc[R_PHI_END] = dense_x(Q, y, h, (t1 - t) * inv_h, ia)
    return n_rows, isp, nxt


@borrowing
def state_at_switch(fp, mode, Q, y, t, h, te, phi_held, ye):
    """The state at a switch at ``te`` into ``ye``: the bit at exactly zero speed and,
    after a stick, at the angle it was held at."""
    n = int(fp[F_N])
    for c in range(y.shape[0]):
        ye[c] = dense_at(Q, y, t, h, te, c)
    if mode == STICK:
        ye[n - 1] = phi_held
    ye[2 * n - 1] = 0.0


@owning
def close_interval(rows, n_rows, acc, b, mode, splits_left):
    """The interval's last row, ending at ``b``. Returns ``(rows, n_rows)``, with room left
    for a row per split time still to come (``splits_left``): :func:`record_step` never
    grows the buffer, so it only borrows arrays (:mod:`._jit`)."""
    rows = _grow_rows(rows, n_rows, n_rows + 1 + splits_left)
    rows[n_rows, 0] = acc[R_A]
    rows[n_rows, 1] = b
    rows[n_rows, 2] = mode
    if mode == STICK or b <= acc[R_A]:
        rows[n_rows, 3:] = 0.0
    else:
        rows[n_rows, 3] = acc[R_PHI_END] - acc[R_PHI]
        rows[n_rows, 4] = acc[R_WMAX]
        rows[n_rows, 5] = acc[R_WMIN]
        rows[n_rows, 6] = acc[R_ROP] / 3600.0
    return rows, n_rows + 1


@owning
def switch_mode(fp, ye, mode, s, te, ev_t, ev_k, n_ev, reversals):
    """The mode after a switch at ``te``: stick to slip (an event), slip to stick (an event)
    or, a bit that reaches zero speed with ``|T_e| >= T_s``, a reversal (counted).
    Returns ``(mode, s, ev_t, ev_k, n_ev, reversals)``."""
    torque = bit_torque(fp, ye)
    if mode == STICK:
        ev_t, ev_k = grow_events(ev_t, ev_k, n_ev)
        ev_t[n_ev] = te
        ev_k[n_ev] = EVENT_SLIP
        return SLIP, math.copysign(1.0, torque), ev_t, ev_k, n_ev + 1, reversals
    if abs(torque) < static_limit_at(fp, te):
        ev_t, ev_k = grow_events(ev_t, ev_k, n_ev)
        ev_t[n_ev] = te
        ev_k[n_ev] = EVENT_STICK
        return STICK, s, ev_t, ev_k, n_ev + 1, reversals
    return mode, math.copysign(1.0, torque), ev_t, ev_k, n_ev, reversals + 1
