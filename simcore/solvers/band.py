"""The paper's literal Karnopp law with a velocity band ``D_v``, for comparison only.

Wang et al. (2023), after Karnopp (1985) and Navarro-Lopez and Cortes (2007):

* ``|w_b| >= D_v`` (slip): the Stribeck law with ``sgn(w_b)``;
* ``|w_b| < D_v`` and ``|T_e| < T_s`` (stick): ``T_f = -T_e``, so the bit does not accelerate;
* ``|w_b| < D_v`` and ``|T_e| >= T_s`` (break-away): ``T_f = -T_s sgn(T_e)``.

It is integrated as one smooth-looking ODE by scipy's RK45 without events (stepped here,
so that ``SolverOptions.max_steps`` holds as on the other paths); a band that
thin makes the explicit solver crawl or chatter (docs/model.md section 2), which is the point
of keeping it: it shows what the hybrid solver (:mod:`simcore.solvers.reference`) avoids. Stick
and slip intervals are read off the solver's own steps, so event times are only as fine
as the steps.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from scipy.integrate import RK45, OdeSolution

from ..errors import ParameterError
from ..physics.chain import ChainModel, derivatives, initial_vector, link_torques
from ..results.raw import RawRun, sample_times, split_times
from ..results.result import Status
from ..results.segments import SegmentBuilder
from ..spec.case import SLIP, STICK, SimulationCase
from ..spec.codes import EVENT_SLIP, EVENT_STICK
from ..spec.options import OutputOptions, SolverOptions


def band_mode(y: np.ndarray, m: ChainModel, dv: float) -> np.ndarray:
    """0 where the band law holds the bit (stick), 1 elsewhere (slip or break-away);
    ``y`` one state or states as rows."""
    w_bit = y[..., 2 * m.n - 1]
    te = link_torques(y, m)[..., -1]
    return np.where((np.abs(w_bit) < dv) & (np.abs(te) < m.static_limit), STICK, SLIP)


def band_rhs(y: np.ndarray, m: ChainModel, dv: float) -> np.ndarray:
    n = m.n
    w_bit = y[2 * n - 1]
    if abs(w_bit) >= dv:
        return derivatives(y, m, SLIP, 1.0 if w_bit > 0 else -1.0)
    d = derivatives(y, m, STICK, 1.0)
    d[n - 1] = w_bit  # inside the band the bit still creeps at its (tiny) speed
    te = float(link_torques(y, m)[-1])
    if abs(te) >= m.static_limit:  # break-away: the static limit opposes the torque
        d[2 * n - 1] = (te - np.sign(te) * m.static_limit) / m.inertia[-1]
    return d


def solve_karnopp_band(
    case: SimulationCase, solver: SolverOptions, output: OutputOptions
) -> RawRun:
    """Integrate with the band law; see the module docstring.

    Raises:
        ParameterError: a case with a set-point or WOB schedule (the band law's one
            interval cannot end at their breakpoints; the hybrid paths run them).
    """
    m = ChainModel.from_case(case)
    if m.tracks:
        raise ParameterError(
            "solver.friction", "karnopp_band", "'hybrid' for a case with a schedule"
        )
    dv = solver.band_dv_rad_s
    y0 = initial_vector(case, m)
    t_end = case.duration_s
    # stepped by hand (as solve_ivp does inside) so that max_steps holds here too
    rk = RK45(
        lambda _t, y: band_rhs(y, m, dv),
        0.0,
        y0,
        t_end,
        rtol=solver.rtol,
        atol=solver.atol,
        max_step=solver.max_step_s,
    )
    ts, ys = [0.0], [y0.copy()]
    pieces: list[Any] = []
    status, message = Status.SUCCESS, "reached the end of the run"
    while rk.status == "running":
        if len(pieces) > solver.max_steps:  # "more than max_steps", as the other paths
            status, message = Status.MAX_STEPS, f"more than {solver.max_steps} steps"
            break
        failure = rk.step()
        if rk.status == "failed":
            status, message = Status.FAILED, str(failure)
            break
        ts.append(float(rk.t))
        ys.append(rk.y.copy())
        pieces.append(rk.dense_output())
    sol_t, sol_y = np.asarray(ts), np.asarray(ys).T
    dense = OdeSolution(sol_t, pieces) if pieces else None
    modes = band_mode(sol_y.T, m, dv)
    switch = np.flatnonzero(np.diff(modes)) + 1
    bounds = np.concatenate([[0], switch, [len(sol_t) - 1]])
    builder = SegmentBuilder(
        m,
        split_times(t_end, output.settled_fraction),
        sample_times(t_end, output.sample_hz),
        m.n_states,
    )
    ev_t, ev_k = [], []
    for a, b in zip(bounds[:-1], bounds[1:], strict=True):
        mode = int(modes[a])
        last = b == bounds[-1]
        if dense is not None and b > a:
            builder.add(dense, float(sol_t[a]), float(sol_t[b]), mode, 1.0, last=last)
    for i in switch:
        ev_t.append(float(sol_t[i]))
        ev_k.append(EVENT_SLIP if modes[i] == SLIP else EVENT_STICK)
    samples_mode = (
        band_mode(builder.sample_y(), m, dv).astype(np.int8)
        if output.sample_hz > 0
        else np.empty(0, np.int8)
    )
    y_end = sol_y[:, -1].copy()
    return RawRun(
        event_t=np.asarray(ev_t),
        event_kind=np.asarray(ev_k, dtype=np.int8),
        segments=builder.segments(),
        sample_t=builder.sample_t(),
        sample_y=builder.sample_y(),
        sample_mode=samples_mode,
        sample_direction=np.where(builder.sample_y()[:, 2 * m.n - 1] < 0, -1.0, 1.0)
        if output.sample_hz > 0
        else np.empty(0),
        final_y=y_end,
        final_mode=int(modes[-1]),
        final_direction=1.0 if y_end[2 * m.n - 1] >= 0 else -1.0,
        steps=len(pieces),
        rejected_steps=None,
        rhs_evaluations=int(rk.nfev),
        reversals=0,
        status=status,
        message=message,
    )
