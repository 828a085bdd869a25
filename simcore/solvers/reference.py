"""The reference integrator: scipy's RK45 (Dormand-Prince 5(4)) with located events.

Hybrid stick/slip (the limit ``D_v -> 0`` of the Karnopp law, docs/model.md section 2): each
interval of constant bit mode is integrated as ``solve_ivp`` would (stepped by hand in
:mod:`simcore.solvers.stepped_ivp`, so that ``max_steps`` holds within an interval too) and
ends at a located event,

* in stick, when the torque reaching the bit reaches the static limit, ``|T_e| = T_s``
  (break-away, a ``slip`` event; the slip direction is ``sgn T_e``);
* in slip, when the bit speed returns to zero (``s w_b = -1e-10 rad/s``, see
  :data:`simcore.physics.chain.ZERO_CROSSING_RAD_S`); there the bit sticks if
  ``|T_e| < T_s`` (a ``stick`` event) and otherwise reverses (counted, not an event).

A schedule's breakpoint ends an interval too, without a switch (docs/model.md section 3):
the next one starts there afresh on the schedules' next linear piece
(:meth:`simcore.physics.chain.ChainModel.piece`), a kinematic drive's element at the new
set speed; a stuck bit that holds more than the new static limit breaks away there.

This path is slow (Python right-hand side) and exists to verify the compiled kernel.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from ..physics.chain import (
    ZERO_CROSSING_RAD_S,
    ChainModel,
    derivatives,
    initial_vector,
    link_torques,
    power_terms,
)
from ..physics.conditions import Piece, next_breakpoint
from ..results.raw import RawRun, sample_times, split_times
from ..results.result import Status
from ..results.segments import SegmentBuilder
from ..spec.case import SLIP, STICK, SimulationCase
from ..spec.codes import EVENT_SLIP, EVENT_STICK
from ..spec.drive import IMPOSED_SPEED
from ..spec.options import OutputOptions, SolverOptions
from .stepped_ivp import integrate_interval


def initial_mode(y: np.ndarray, m: ChainModel) -> tuple[int, float, bool]:
    """Mode and direction at t = 0, and whether the bit breaks away at once."""
    w_bit = y[2 * m.n - 1]
    if w_bit != 0.0:
        return SLIP, math.copysign(1.0, w_bit), False
    te = float(link_torques(y, m)[-1])
    if abs(te) >= float(m.conditions(0.0).static_limit):
        return SLIP, math.copysign(1.0, te), True
    return STICK, 1.0, False


def solve_reference(case: SimulationCase, solver: SolverOptions, output: OutputOptions) -> RawRun:
    """Integrate ``case`` with scipy; see the module docstring. Returns a :class:`RawRun`."""
    m = ChainModel.from_case(case)
    n, ns = m.n, m.n_states
    audit = solver.energy_audit
    y = initial_vector(case, m)
    if audit:
        y = np.concatenate([y, np.zeros(3)])
    piece = _enter_piece(m, 0.0, y)
    t_end = case.duration_s
    ts = sample_times(t_end, output.sample_hz)
    builder = SegmentBuilder(m, split_times(t_end, output.settled_fraction), ts, ns)

    mode, s, broke_away = initial_mode(y, m)
    ev_t: list[float] = [0.0] if broke_away else []
    ev_k: list[int] = [EVENT_SLIP] if broke_away else []
    steps = nfev = reversals = 0
    status, message = Status.SUCCESS, "reached the end of the run"
    t = 0.0
    zero_length = 0

    while t < t_end:
        t_bound = next_breakpoint(m.tracks, t, t_end)

        def rhs(
            _t: float, yy: np.ndarray, mode: int = mode, s: float = s, p: Piece | None = piece
        ) -> np.ndarray:
            at = None if p is None else p.at(_t)
            d = derivatives(yy[:ns], m, mode, s, at)
            if audit:
                return np.concatenate([d, power_terms(yy[:ns], m, mode, s, at)])
            return d

        event = _event_for(mode, s, m, piece)
        if mode == STICK and t > 0.0 and event(t, y) >= 0.0:
            # a schedule's step left the stuck bit holding more than its static limit
            te = t
            ye = y.copy()
            builder.add(_held(ye), t, te, mode, s)  # a zero-length row, no samples
            mode, s = SLIP, math.copysign(1.0, float(link_torques(ye, m)[-1]))
            ev_t.append(te)
            ev_k.append(EVENT_SLIP)
            continue

        sol = integrate_interval(
            rhs,
            t,
            t_bound,
            y,
            rtol=solver.rtol,
            atol=solver.atol,
            max_step=solver.max_step_s,
            event=event,
            max_steps=solver.max_steps - steps,
        )
        nfev += sol.nfev
        steps += sol.steps
        if sol.outcome == "failed":
            status, message = Status.FAILED, f"RK45 failed at t = {sol.t:.6g} s: {sol.message}"
            break
        if sol.outcome == "budget":  # "more than max_steps", as the other paths
            status, message = Status.MAX_STEPS, f"more than {solver.max_steps} steps"
            break
        dense = sol.dense
        assert dense is not None  # an interval that ended at its event or its end took a step
        if sol.outcome == "event":
            te = sol.t
            if mode == STICK:
                te = _first_time_at_or_past_limit(dense, te, t_end, m, piece)
            ye = np.array(dense(te))
            if mode == STICK:
                ye[n - 1] = y[n - 1]  # the bit has not moved while stuck
            ye[2 * n - 1] = 0.0
            builder.add(dense, t, te, mode, s)
            zero_length = zero_length + 1 if te - t <= 0.0 else 0
            if zero_length > 10:
                status, message = Status.STEP_TOO_SMALL, f"the bit chatters at t = {te:.9g} s"
                break
            torque_at_bit = float(link_torques(ye, m)[-1])
            if mode == STICK:
                mode, s = SLIP, math.copysign(1.0, torque_at_bit)
                ev_t.append(te)
                ev_k.append(EVENT_SLIP)
            elif abs(torque_at_bit) < _static_limit(m, piece, te):
                mode = STICK
                ev_t.append(te)
                ev_k.append(EVENT_STICK)
            else:
                s = math.copysign(1.0, torque_at_bit)
                reversals += 1
            t, y = te, ye
        elif t_bound < t_end:  # a schedule's breakpoint: its next piece starts here
            builder.add(dense, t, t_bound, mode, s)
            t, y = t_bound, sol.y.copy()
            piece = _enter_piece(m, t, y)
        else:
            builder.add(dense, t, t_end, mode, s, last=True)
            t, y = t_end, sol.y

    return RawRun(
        event_t=np.asarray(ev_t, dtype=np.float64),
        event_kind=np.asarray(ev_k, dtype=np.int8),
        segments=builder.segments(),
        sample_t=builder.sample_t(),
        sample_y=builder.sample_y(),
        sample_mode=builder.sample_mode(),
        sample_direction=builder.sample_direction(),
        final_y=y[:ns].copy(),
        final_mode=mode,
        final_direction=s,
        steps=steps,
        rejected_steps=None,
        rhs_evaluations=nfev,
        reversals=reversals,
        status=status,
        message=message,
        energy=y[ns:].copy() if audit else None,
    )


def _enter_piece(m: ChainModel, t: float, y: np.ndarray) -> Piece | None:
    """The schedules' piece from ``t`` (None without schedules); a kinematic drive's element
    takes the set speed (``y`` is changed in place), as the kernel's ``enter_piece``.

    A step of that speed is work the drive does at once: with the energy audit (``y``
    carries its three sums after the state) the element's kinetic energy change
    J0 (w1^2 - w0^2) / 2 is added to the drive's work, which no integral sees."""
    piece = m.piece(t) if m.tracks else None
    if m.drive_code == IMPOSED_SPEED:
        w0 = y[m.n]
        y[m.n] = m.set_point if piece is None else piece.value.set_point
        if len(y) > m.n_states and t > 0.0:  # at t = 0 the start state is the reference
            y[m.n_states] += 0.5 * m.inertia[0] * (y[m.n] ** 2 - w0**2)
    return piece


def _held(y: np.ndarray) -> Callable[[np.ndarray | float], np.ndarray]:
    """The dense output of an interval that has no length: the state it holds."""
    return lambda _t: y


def _static_limit(m: ChainModel, piece: Piece | None, t: float) -> float:
    return m.static_limit if piece is None else float(piece.at(t).static_limit)


def _event_for(
    mode: int, s: float, m: ChainModel, piece: Piece | None = None
) -> Callable[[float, np.ndarray], float]:
    """The terminal event that ends an interval of constant mode (see the module docstring)."""
    n = m.n

    def breakaway(_t: float, yy: np.ndarray) -> float:
        return abs(float(link_torques(yy, m)[-1])) - _static_limit(m, piece, _t)

    def stops(_t: float, yy: np.ndarray) -> float:
        return float(s * yy[2 * n - 1]) + ZERO_CROSSING_RAD_S

    event = breakaway if mode == STICK else stops
    event.direction = 1.0 if mode == STICK else -1.0  # type: ignore[attr-defined]
    event.terminal = True  # type: ignore[attr-defined]
    return event


def _first_time_at_or_past_limit(
    dense: object, te: float, t_max: float, m: ChainModel, piece: Piece | None = None
) -> float:
    """Nudge a located break-away time forward until ``|T_e| >= T_s`` holds in floating point.

    The root finder returns a time within a few ulps of the crossing on either side; starting
    the slip just before the crossing would give the bit a tiny negative acceleration and an
    immediate spurious re-stick.
    """
    step = max(abs(te), 1.0) * 4.0 * np.finfo(float).eps
    for _ in range(60):
        limit = _static_limit(m, piece, te)
        if abs(float(link_torques(dense(te), m)[-1])) >= limit or te >= t_max:  # type: ignore[operator]
            return te
        te = min(te + step, t_max)
        step *= 2.0
    return te
