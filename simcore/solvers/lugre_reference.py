"""The reference path of the LuGre law: scipy's Radau on the chain with its bristle state.

LuGre (Canudas de Wit et al. 1995; docs/model.md, the LuGre section) is smooth: the bit has
no stick mode and no events, a "stuck" bit is one presliding on its bristles at a speed
near zero. So the run is one interval per piece of the schedules, each integrated as one
``solve_ivp(method="Radau")`` call would be (stepped by :func:`.stepped_ivp.
integrate_interval`, the hybrid reference's stepper, without an event, so that ``max_steps``
holds within an interval). Radau (implicit, L-stable,
order 5) because the bristle's relaxation rate ``sigma0 |w_b| / g`` reaches 1e4-1e6 1/s in
slip, which holds an explicit method to microsecond steps.

The bristle deflection ``z`` is the last state (:attr:`simcore.physics.chain.ChainModel.
bristle_index`); with the energy audit its three sums follow it.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
from scipy.integrate import Radau

from ..physics.chain import ChainModel, derivatives, initial_vector, power_terms
from ..physics.conditions import next_breakpoint
from ..results.raw import RawRun, sample_times, split_times
from ..results.result import Status
from ..results.segments import SegmentBuilder
from ..spec.case import SLIP, SimulationCase
from ..spec.options import OutputOptions, SolverOptions
from .reference import _enter_piece
from .stepped_ivp import integrate_interval


def _state_jacobian(
    rhs: Callable[[float, np.ndarray], np.ndarray], ns: int
) -> Callable[[float, np.ndarray], np.ndarray]:
    """A forward-difference Jacobian over the chain's ``ns`` states only: the energy audit's
    sums enter no derivative, and scipy's own estimate, widening its step on their zero
    columns without end, overflows."""

    def jac(t: float, yy: np.ndarray) -> np.ndarray:
        f0 = rhs(t, yy)
        out = np.zeros((len(yy), len(yy)))
        for i in range(ns):
            h = 1.5e-8 * max(1.0, abs(float(yy[i])))
            y1 = yy.copy()
            y1[i] += h
            out[:, i] = (rhs(t, y1) - f0) / h
        return out

    return jac


def solve_lugre_reference(
    case: SimulationCase, solver: SolverOptions, output: OutputOptions
) -> RawRun:
    """Integrate ``case`` under the LuGre law with scipy's Radau; see the module docstring.

    Raises:
        ParameterError: a formation without bristles (``formation.bristles``).
    """
    m = ChainModel.from_case(case, "lugre")
    ns = m.n_states
    audit = solver.energy_audit
    y = initial_vector(case, m)
    if audit:
        y = np.concatenate([y, np.zeros(3)])
    piece = _enter_piece(m, 0.0, y)
    t_end = case.duration_s
    builder = SegmentBuilder(
        m, split_times(t_end, output.settled_fraction), sample_times(t_end, output.sample_hz), ns
    )
    steps = nfev = 0
    status, message = Status.SUCCESS, "reached the end of the run"
    t = 0.0
    while t < t_end:
        t_bound = next_breakpoint(m.tracks, t, t_end)

        def rhs(_t: float, yy: np.ndarray, p: Any = piece) -> np.ndarray:
            at = None if p is None else p.at(_t)
            d = derivatives(yy[:ns], m, SLIP, 1.0, at)
            if audit:
                return np.concatenate([d, power_terms(yy[:ns], m, SLIP, 1.0, at)])
            return d

        sol = integrate_interval(
            rhs,
            t,
            t_bound,
            y,
            rtol=solver.rtol,
            atol=solver.atol,
            max_step=solver.max_step_s,
            event=None,
            # no step past the budget: at most max_steps steps in the whole run
            max_steps=solver.max_steps - steps - 1,
            method=Radau,
            jac=_state_jacobian(rhs, ns) if audit else None,
        )
        if sol.outcome == "budget":
            status, message = Status.MAX_STEPS, f"more than {solver.max_steps} steps"
        elif sol.outcome == "failed":
            status, message = Status.FAILED, f"Radau failed at t = {sol.t:.6g} s: {sol.message}"
        steps += sol.steps
        nfev += int(sol.nfev)
        y = sol.y
        reached = sol.t
        if sol.steps:
            last = status is not Status.SUCCESS or t_bound >= t_end
            assert sol.dense is not None
            builder.add(sol.dense, t, reached, SLIP, 1.0, last=last)
        if status is not Status.SUCCESS:
            t = reached
            break
        t = t_bound
        if t < t_end:  # a schedule's breakpoint: its next piece starts here
            piece = _enter_piece(m, t, y)

    w_bit = y[2 * m.n - 1]
    return RawRun(
        event_t=np.empty(0, dtype=np.float64),
        event_kind=np.empty(0, dtype=np.int8),
        segments=builder.segments(),
        sample_t=builder.sample_t(),
        sample_y=builder.sample_y(),
        sample_mode=builder.sample_mode(),
        sample_direction=builder.sample_direction(),
        final_y=y[:ns].copy(),
        final_mode=SLIP,
        final_direction=1.0 if w_bit >= 0.0 else -1.0,
        steps=steps,
        rejected_steps=None,
        rhs_evaluations=nfev,
        reversals=0,
        status=status,
        message=message,
        energy=y[ns:].copy() if audit else None,
    )
