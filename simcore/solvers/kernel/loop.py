"""The hybrid stick/slip loop, written once and compiled per method: located events, samples
and segment statistics.

The same semantics as :mod:`simcore.solvers.reference` (docs/model.md section 2), step by step:

* each interval of constant bit mode starts with ``f(y0)`` and the method's first step (the
  explicit method afresh, as one ``solve_ivp`` call does there);
* after every accepted step the event function is checked at the step's ends (in stick
  ``|T_e| - T_s`` rising, in slip ``s w_b + ZERO_CROSSING_RAD_S`` falling; scipy's
  ``find_active_events``) and a crossing is located on the step's continuous extension by
  the Illinois method to ``4 eps max(1, |t|)``; a break-away time is then nudged forward
  until ``|T_e| >= T_s`` holds in floating point;
* at a switch ``w_b`` is set to exactly 0 and, after a stick, the bit angle is the one held;
  a bit that reaches zero speed with ``|T_e| >= T_s`` reverses (counted, not an event);
* samples at ``i / sample_hz`` and the per-interval statistics (split at every time of
  :func:`simcore.results.raw.split_times`; ROP by 4-point Gauss-Legendre of the interpolant on
  every step, speed extremes located on it by :mod:`simcore.solvers.kernel.extremes`) follow
  :class:`simcore.results.segments.SegmentBuilder` (:mod:`.interval`);
* under a law without a stick mode (LuGre) run without samples, the sticks under the
  stick threshold are counted on every step as events (:mod:`.threshold`);
* every breakpoint of a schedule ends an interval too, without a switch: the next piece
  starts there (:mod:`.schedules`); a stuck bit whose static limit fell below the torque it
  holds (a WOB step down) breaks away there at once (docs/model.md section 3).

A *method* is a module (:mod:`.explicit`, Dormand-Prince; :mod:`.implicit`, SDIRK4) with
``buffers(ns)``, ``first_step``, ``attempt`` and ``interpolant`` (see either) and the
constants ``NFEV_PER_STEP``, ``ERROR_EXPONENT``, ``INF_SHRINK`` and ``STOP_EVERY``.
:func:`make_run` compiles the loop against one: the method's functions and constants are
compile-time constants of that copy (numba closes over the module, and caches each copy on
disk under the module's name), so each path runs its own step inlined, with nothing decided
per step. The step size control is scipy's standard one, the same for both.

Nothing is allocated per step: the sample arrays come in preallocated for the known
number of samples, events and segment rows grow by doubling.
"""

from __future__ import annotations

import math
from types import ModuleType

import numpy as np

from ...spec.codes import STICK
from ._jit import owning
from .dopri import (
    F_BRISTLES,
    F_N,
    F_N_DRIVE_STATES,
    F_STICK_THRESHOLD,
    MAX_FACTOR,
    MIN_FACTOR,
    SAFETY,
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
from .threshold import N_TRACK, end_tracking, track_step

OK = 0
MAX_STEPS = 1
CHATTER = 2
STEP_FAILED = 3
STOPPED = 4

# stats slots
S_STEPS, S_REJECTED, S_NFEV, S_REVERSALS, S_MODE, S_STATUS, S_SAMPLES, S_EVENTS, S_ROWS = range(9)
N_STATS = 9


@owning
def run_outcome(stats, steps, rejected, nfev, reversals, mode, status, samples, n_ev, n_rows,
                s, t_last):  # fmt: skip
    """Write a finished run's counters into ``stats`` and return its two floats (the slip
    direction and the time it reached)."""
    stats[S_STEPS] = steps
    stats[S_REJECTED] = rejected
    stats[S_NFEV] = nfev
    stats[S_REVERSALS] = reversals
    stats[S_MODE] = mode
    stats[S_STATUS] = status
    stats[S_SAMPLES] = samples
    stats[S_EVENTS] = n_ev
    stats[S_ROWS] = n_rows
    floats = np.empty(2)
    floats[0] = s
    floats[1] = t_last
    return floats


def make_run(method: ModuleType):
    """The loop compiled against ``method`` (see the module docstring): a function
    ``run(fp, y0, t_end, splits, rtol, atol, max_step, max_steps, sample_t, sample_y,
    sample_mode, sample_dir, stop)`` returning ``(event_t, event_kind, rows, final_y, stats,
    floats)``.

    Statistics rows are closed at every mode switch and at every time of ``splits``
    (ascending, inside ``(0, t_end)``: :func:`simcore.results.raw.split_times`).
    ``event_t``/``event_kind``/``rows`` are buffers, valid up to ``stats[S_EVENTS]`` and
    ``stats[S_ROWS]``; ``floats = [final_direction, t_stop]``. The states at the times
    ``sample_t`` (ascending) are written into ``sample_y``/``sample_mode``/``sample_dir``
    (``stats[S_SAMPLES]`` of them). ``stop`` is a one-element int8 array another thread or
    process may set: the run then ends with status ``STOPPED`` within the method's
    ``STOP_EVERY`` steps.
    """

    def run(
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
        flag = np.zeros(1, dtype=np.int8) if stop is None else stop
        n = int(fp[F_N])
        ns = 2 * n + int(fp[F_N_DRIVE_STATES]) + int(fp[F_BRISTLES])
        ia = n - 1  # bit angle
        n_splits = splits.shape[0]
        n_samples = sample_y.shape[0]
        isp = 0  # the next split time

        K, F, W = method.buffers(ns)  # stages, f at a step's start, scratch
        last_stage = K.shape[0] - 1  # f at the step's end (first same as last)
        Q = np.empty((4, ns))
        y = y0.copy()
        ynew = np.empty(ns)
        ytmp = np.empty(ns)
        ye = np.empty(ns)
        ev_t = np.empty(16)
        ev_k = np.empty(16, dtype=np.int8)
        rows = np.empty((n_splits + 16, N_ROW))  # a row per split time, and some events
        acc = np.empty(N_ACC)  # the open statistics row
        track = np.zeros(N_TRACK)  # sticks under a threshold (.threshold), if counted
        stats = np.zeros(N_STATS, dtype=np.int64)
        n_ev = 0
        n_rows = 0
        steps = 0
        rejected = 0
        nfev = 0
        reversals = 0
        status = OK
        nxt = 0
        h_prev = 0.0  # the last accepted step's next size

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
            h_abs, evaluations = method.first_step(
                fw, mode, s, t, y, F, ytmp, t_bound, max_step, rtol, atol, ns, h_prev
            )
            nfev += evaluations
            open_row(acc, a, y[ia])  # the open statistics row
            while isp < n_splits and splits[isp] <= a:
                isp += 1  # a split time at the interval's start closes nothing
            g_old = event_value_at(fw, mode, s, y, t)
            event = False
            te = t_end
            # a schedule's step left a stuck bit holding more than its static limit: it
            # breaks away at the step (after a stick event |T_e| < T_s, so never met there)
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
                    err = method.attempt(fw, mode, s, t, y, h, K, F, W, ynew, ytmp, rtol, atol, ns)
                    nfev += method.NFEV_PER_STEP
                    if err < 1.0:
                        if err == 0.0:
                            factor = MAX_FACTOR
                        else:
                            factor = min(MAX_FACTOR, SAFETY * err**method.ERROR_EXPONENT)
                        if was_rejected:
                            factor = min(1.0, factor)
                        h_abs *= factor
                        break
                    if math.isinf(err):
                        h_abs *= method.INF_SHRINK
                    else:
                        h_abs *= max(MIN_FACTOR, SAFETY * err**method.ERROR_EXPONENT)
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
                if steps % method.STOP_EVERY == 0 and flag[0] != 0:
                    status = STOPPED
                    t_stop = t
                    break
                method.interpolant(y, ynew, K, F, h, Q, ns)
                h_prev = h_abs
                crossed, g_new, t1, last = locate_switch(
                    fw, mode, s, Q, y, ynew, t, t_new, h, t_bound, g_old
                )
                final = last and t_bound >= t_end  # samples at t1 itself only at the run's end
                # a stuck step with no sample and no split time in it records nothing: most
                # steps of a stick phase skip the call
                if (
                    mode != STICK
                    or (nxt < n_samples and sample_t[nxt] <= t1)
                    or (isp < n_splits and splits[isp] < t1)
                ):
                    n_rows, isp, nxt = record_step(
                        fw, mode, s, Q, y, t, h, t1, final, splits, isp, rows, n_rows, acc,
                        sample_t, sample_y, sample_mode, sample_dir, nxt,
                    )  # fmt: skip
                if fw[F_STICK_THRESHOLD] > 0.0:
                    ev_t, ev_k, n_ev = track_step(fw, track, Q, y, t, h, t1, ev_t, ev_k, n_ev)
                if crossed:
                    te = t1
                    state_at_switch(fw, mode, Q, y, t, h, te, phi_held, ye)
                    event = True
                    break
                t = t_new
                for c in range(ns):
                    y[c] = ynew[c]
                    F[0, c] = K[last_stage, c]
                g_old = g_new
                if last:
                    break
            if status != OK:
                break
            rows, n_rows = close_interval(
                rows, n_rows, acc, te if event else t_bound, mode, n_splits - isp
            )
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

        t_last = t_stop if status != OK else t
        if fw[F_STICK_THRESHOLD] > 0.0:
            ev_t, ev_k, n_ev = end_tracking(track, t_last, ev_t, ev_k, n_ev)
        floats = run_outcome(
            stats, steps, rejected, nfev, reversals, mode, status, nxt, n_ev, n_rows, s, t_last
        )
        return ev_t, ev_k, rows, y, stats, floats

    # numba's disk cache names a function's index by its qualified name and line: both
    # methods' closures are this one ``run``, and where their argument types coincide a
    # process would load the other method's machine code from the shared index (a cold
    # suite did: SystemError, "descr is NULL"); a name per method gives each its own index
    run.__qualname__ = f"make_run.<locals>.run_{method.__name__.rsplit('.', 1)[-1]}"
    return owning(run)
