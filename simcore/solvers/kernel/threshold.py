"""Sticks of a law without a stick mode (LuGre), counted in the loop for a run kept without
a series.

A LuGre bit preslides at a speed near zero and is never locked, so its sticks are where the
bit speed is below the run's stick threshold, as a measured run's
(:func:`simcore.results.threshold.stuck_intervals`). A sampled run finds them on its
samples; a run without samples (a sweep's cell, a run kept with ``sample_hz = 0``) had
nothing to find them on and reported no stick at all. So the loop applies the same rule to
the bit speed of every accepted step, at ``SUB_POINTS`` points of the step's interpolant
(a finer grid than any kept series, linear between them as the samples' rule is): a stuck
interval starts where ``|w_b|`` falls below the threshold and ends where it rises above it
on the way to ``RELEASE_OF_THRESHOLD`` times it; an excursion that does not reach that is
no slip and the intervals are one. Starts are written as stick events, ends as break-aways
(an end is known for good only when the next interval starts, or at the run's end).

The threshold travels in ``fp[F_STICK_THRESHOLD]``; 0 (the hybrid law, or a sampled run)
turns all of it off.
"""

from __future__ import annotations

from ...results.threshold import RELEASE_OF_THRESHOLD
from ...spec.codes import EVENT_SLIP, EVENT_STICK
from ._jit import owning
from .dopri import F_N, F_STICK_THRESHOLD, dense_x
from .interval import grow_events

SUB_POINTS = 8  # points per step (its end included): a step of the implicit path is long
# the tracker's state: whether an interval is open, its end so far, |w| peak after that end
T_HAVE, T_END, T_PEAK = range(3)
N_TRACK = 3


@owning
def _emit(ev_t, ev_k, n_ev, t, kind):
    ev_t, ev_k = grow_events(ev_t, ev_k, n_ev)
    ev_t[n_ev] = t
    ev_k[n_ev] = kind
    return ev_t, ev_k, n_ev + 1


@owning
def _below(track, t_a, w_a, t_b, w_b, thr, ev_t, ev_k, n_ev):
    """Fold the linear piece from ``(t_a, w_a)`` to ``(t_b, w_b)`` into the tracker."""
    dw = w_b - w_a
    if dw == 0.0:
        if abs(w_a) >= thr:
            x0, x1 = 1.0, 0.0
        else:
            x0, x1 = 0.0, 1.0
    else:
        lo = (-thr - w_a) / dw
        hi = (thr - w_a) / dw
        x0 = lo if dw > 0.0 else hi
        x1 = hi if dw > 0.0 else lo
        x0 = min(max(x0, 0.0), 1.0)
        x1 = min(max(x1, 0.0), 1.0)
    if x1 > x0:
        h = t_b - t_a
        start = t_a + x0 * h
        end = t_a + x1 * h
        if track[T_HAVE] == 0.0:
            if start > 0.0:
                ev_t, ev_k, n_ev = _emit(ev_t, ev_k, n_ev, start, EVENT_STICK)
            track[T_HAVE] = 1.0
            track[T_END] = end
        elif track[T_PEAK] >= RELEASE_OF_THRESHOLD * thr:  # a slip between the two
            ev_t, ev_k, n_ev = _emit(ev_t, ev_k, n_ev, track[T_END], EVENT_SLIP)
            ev_t, ev_k, n_ev = _emit(ev_t, ev_k, n_ev, start, EVENT_STICK)
            track[T_END] = end
        else:  # noise on a stuck bit, or chatter on a flank: the same interval
            track[T_END] = max(track[T_END], end)
        track[T_PEAK] = 0.0
    if track[T_HAVE] != 0.0 and t_b > track[T_END]:
        track[T_PEAK] = max(track[T_PEAK], abs(w_b))
    return ev_t, ev_k, n_ev


@owning
def track_step(fp, track, Q, y, t, h, t1, ev_t, ev_k, n_ev):
    """Fold the accepted step's part ``[t, t1]`` into the tracker. Returns
    ``(ev_t, ev_k, n_ev)``."""
    thr = fp[F_STICK_THRESHOLD]
    ib = 2 * int(fp[F_N]) - 1
    inv_h = 1.0 / h
    t_a = t
    w_a = y[ib]
    for k in range(1, SUB_POINTS + 1):
        t_b = t + (t1 - t) * (k / SUB_POINTS)
        w_b = dense_x(Q, y, h, (t_b - t) * inv_h, ib)
        ev_t, ev_k, n_ev = _below(track, t_a, w_a, t_b, w_b, thr, ev_t, ev_k, n_ev)
        t_a = t_b
        w_a = w_b
    return ev_t, ev_k, n_ev


@owning
def end_tracking(track, t_last, ev_t, ev_k, n_ev):
    """The last interval's break-away, if it ended before the run did."""
    if track[T_HAVE] != 0.0 and track[T_END] < t_last:
        ev_t, ev_k, n_ev = _emit(ev_t, ev_k, n_ev, track[T_END], EVENT_SLIP)
    return ev_t, ev_k, n_ev
