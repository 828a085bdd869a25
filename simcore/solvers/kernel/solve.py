"""Python side of the kernel: pack a case into flat arrays, run, unpack into a RawRun."""

from __future__ import annotations

from collections.abc import Callable
from functools import lru_cache
from typing import Any

import numpy as np

from ...physics import chain as chain_module
from ...physics.chain import ChainModel, initial_vector
from ...physics.conditions import NORMAL_TORQUE, ROP_COEFFICIENT, SET_POINT, STATIC_LIMIT
from ...results.raw import RawRun, sample_times, split_times
from ...results.result import SEGMENT_DTYPE, Status
from ...results.threshold import unsampled_threshold
from ...spec.case import SimulationCase
from ...spec.drive import N_DRIVE_NUMBERS
from ...spec.options import OutputOptions, SolverOptions
from .dopri import (
    F_BRISTLES,
    F_CURVE_CODE,
    F_CURVE_SHAPE,
    F_CURVE_VISCOUS,
    F_DRIVE_P0,
    F_HEADER,
    F_NORMAL_RATE,
    F_NORMAL_TORQUE,
    F_ROP_COEFFICIENT,
    F_ROP_RATE,
    F_SCHEDULES,
    F_SET_RATE,
    F_SIGMA0,
    F_SIGMA1,
    F_STATIC_LIMIT,
    F_STATIC_RATE,
    F_STICK_THRESHOLD,
    F_ZERO_CROSSING,
)
from .hybrid import (
    CHATTER,
    MAX_STEPS,
    OK,
    S_EVENTS,
    S_MODE,
    S_NFEV,
    S_REJECTED,
    S_REVERSALS,
    S_ROWS,
    S_SAMPLES,
    S_STATUS,
    S_STEPS,
    STEP_FAILED,
    STOPPED,
    run_hybrid,
)
from .schedules import pack_tracks

NEVER_STOP = np.zeros(1, dtype=np.int8)  # the flag of a run nobody can stop (never set)


@lru_cache(maxsize=64)
def cached_split_times(duration_s: float, settled_fraction: float) -> np.ndarray:
    """:func:`simcore.results.raw.split_times`, kept: a sweep asks for the same few grids again and again.

    Shared between calls, so it is read-only (the kernel is compiled for read-only inputs).
    """
    return _read_only(split_times(duration_s, settled_fraction))


@lru_cache(maxsize=64)
def cached_sample_times(duration_s: float, sample_hz: float) -> np.ndarray:
    """:func:`simcore.results.raw.sample_times`, kept like the split grid (read-only)."""
    return _read_only(sample_times(duration_s, sample_hz))


@lru_cache(maxsize=256)
def packed_case(
    case: SimulationCase, friction: str = "hybrid"
) -> tuple[int, np.ndarray, np.ndarray]:
    """``(n_states, flat model, initial state)`` of a case under the friction law
    ``friction``; a sweep's repeats and a service worker's re-runs ask for the same few
    cases again. The arrays are read-only: a write to one would change every later run of
    an equal case (it once turned stick-slip smooth)."""
    m = ChainModel.from_case(case, friction)
    if m.wall_damping is not None:
        from ...errors import ParameterError

        raise ParameterError(
            "method", "kernel", "'implicit' or 'reference' for a string damped by the wall"
        )
    return m.n_states, _read_only(pack_model(m)), _read_only(initial_vector(case, m))


def _read_only(a: np.ndarray) -> np.ndarray:
    a.flags.writeable = False
    return a


# where each scheduled quantity and its rate live in the flat model
TRACK_SLOTS = {
    SET_POINT: (F_DRIVE_P0, F_SET_RATE),
    NORMAL_TORQUE: (F_NORMAL_TORQUE, F_NORMAL_RATE),
    STATIC_LIMIT: (F_STATIC_LIMIT, F_STATIC_RATE),
    ROP_COEFFICIENT: (F_ROP_COEFFICIENT, F_ROP_RATE),
}


def pack_model(m: ChainModel, ground: np.ndarray | None = None) -> np.ndarray:
    """The flat float64 layout the compiled code reads (see :mod:`simcore.solvers.kernel.dopri`):
    header, inertias, stiffnesses, dampings, ``ground`` (the implicit path's damping to the
    wall per element) if given, then the schedules' tracks (:mod:`.schedules`)."""
    n = m.n
    tracks = pack_tracks(m.tracks, TRACK_SLOTS)
    extra = 0 if ground is None else n
    fp = np.zeros(F_HEADER + 3 * n - 2 + extra + len(tracks))
    fp[0:16] = (
        m.drive_damping,
        m.bit_damping,
        m.normal_torque,
        m.mu_c,
        m.mu_s,
        float(m.curve_params[0]),
        m.static_limit,
        0.0,
        0.0,
        0.0,
        0.0,
        m.rop_coefficient,
        m.rop_exponent,
        float(m.drive_code),
        float(n),
        float(m.n_drive_states),
    )
    fp[F_DRIVE_P0 : F_DRIVE_P0 + N_DRIVE_NUMBERS] = np.asarray(m.drive_params, dtype=np.float64)
    # the slip-end offset of the reference path, if the shared model defines one
    fp[F_ZERO_CROSSING] = float(getattr(chain_module, "ZERO_CROSSING_RAD_S", 0.0))
    fp[F_CURVE_CODE] = float(m.curve_code)
    fp[F_CURVE_SHAPE], fp[F_CURVE_VISCOUS] = (float(v) for v in m.curve_params[1:3])
    if m.bristles is not None:
        fp[F_BRISTLES] = 1.0
        fp[F_SIGMA0], fp[F_SIGMA1] = m.bristles
        fp[F_ZERO_CROSSING] = np.inf  # a bit on bristles never stops into stick: no events
    end = F_HEADER + 3 * n - 2
    fp[F_HEADER : F_HEADER + n] = m.inertia
    fp[F_HEADER + n : F_HEADER + 2 * n - 1] = m.stiffness
    fp[F_HEADER + 2 * n - 1 : end] = m.damping
    if ground is not None:
        fp[end : end + n] = ground
    if len(tracks):
        fp[F_SCHEDULES] = end + extra
        fp[end + extra :] = tracks
    return fp


def segments_of(rows: np.ndarray) -> np.ndarray:
    """Kernel rows ``(t_start, t_end, mode, angle, w_max, w_min, rop)`` as SEGMENT_DTYPE."""
    seg = np.empty(rows.shape[0], dtype=SEGMENT_DTYPE)
    for j, name in enumerate(SEGMENT_DTYPE.names or ()):
        seg[name] = rows[:, j]
    return seg


def status_of(code: int, t_stop: float, max_steps: int) -> tuple[Status, str]:
    if code == OK:
        return Status.SUCCESS, "reached the end of the run"
    if code == MAX_STEPS:
        return Status.MAX_STEPS, f"more than {max_steps} steps"
    if code == CHATTER:
        return Status.STEP_TOO_SMALL, f"the bit chatters at t = {t_stop:.9g} s"
    if code == STOPPED:
        return Status.STOPPED, f"stopped by request at t = {t_stop:.6g} s"
    if code == STEP_FAILED:
        return Status.FAILED, f"step size fell below the floating-point limit at t = {t_stop:.6g} s"
    return Status.FAILED, f"unknown kernel status {code}"


def raw_run(
    ev_t: np.ndarray,
    ev_k: np.ndarray,
    rows: np.ndarray,
    final_y: np.ndarray,
    stats: np.ndarray,
    floats: np.ndarray,
    max_steps: int,
    samples: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray] | None,
    n_states: int,
) -> RawRun:
    """A :class:`RawRun` from the kernel's outputs (``ev_*``/``rows`` already trimmed)."""
    status, message = status_of(int(stats[S_STATUS]), float(floats[1]), max_steps)
    taken = int(stats[S_SAMPLES])
    if samples is None:
        st, sy, sm, sd = np.empty(0), np.empty((0, n_states)), np.empty(0, np.int8), np.empty(0)
    else:
        st, sy, sm, sd = (a[:taken] for a in samples)
        st = st.copy()  # the time grid is shared between runs (cached_sample_times)
    return RawRun(
        event_t=ev_t,
        event_kind=ev_k,
        segments=segments_of(rows),
        sample_t=st,
        sample_y=sy,
        sample_mode=sm,
        sample_direction=sd,
        final_y=final_y,
        final_mode=int(stats[S_MODE]),
        final_direction=float(floats[0]),
        steps=int(stats[S_STEPS]),
        rejected_steps=int(stats[S_REJECTED]),
        rhs_evaluations=int(stats[S_NFEV]),
        reversals=int(stats[S_REVERSALS]),
        status=status,
        message=message,
        energy=None,
    )


def solve_kernel(
    case: SimulationCase,
    solver: SolverOptions,
    output: OutputOptions,
    stop: np.ndarray | None = None,
) -> RawRun:
    """Integrate ``case`` with the compiled kernel (hybrid friction, no energy audit).

    ``stop``: a one-element int8 array; once another thread or process makes it non-zero,
    the run ends within :data:`~simcore.kernel.hybrid.STOP_EVERY` steps, status ``stopped``.
    """
    return run_packed(
        run_hybrid, *packed_case(case), case, solver, output, NEVER_STOP if stop is None else stop
    )


def solve_kernel_lugre(
    case: SimulationCase,
    solver: SolverOptions,
    output: OutputOptions,
    stop: np.ndarray | None = None,
) -> RawRun:
    """:func:`solve_kernel` under the LuGre law: the same loop, the bristle one more state,
    never an event. Explicit, so held to steps of about ``3.3 / (sigma0 |w_b| / g)`` in
    slip: for a stiff bristle :func:`.implicit_solve.solve_implicit_lugre` is cheaper."""
    flag = NEVER_STOP if stop is None else stop
    return run_packed(run_hybrid, *packed_case(case, "lugre"), case, solver, output, flag)


def counting_sticks(fp: np.ndarray, output: OutputOptions) -> np.ndarray:
    """``fp`` with the stick threshold the loop counts sticks under (:mod:`.threshold`):
    only a bristled model run without samples needs it (a sampled run's sticks are found
    on its series by the same rule, with the threshold chosen from it, which for a
    noiseless speed is the floor used here). Otherwise ``fp`` itself."""
    if fp[F_BRISTLES] == 0.0 or output.sample_hz > 0.0:
        return fp
    counted = fp.copy()
    counted[F_STICK_THRESHOLD] = unsampled_threshold(output.stick_threshold_rad_s)
    return counted


def run_packed(
    run: Callable[..., tuple[Any, ...]],
    ns: int,
    fp: np.ndarray,
    y0: np.ndarray,
    case: SimulationCase,
    solver: SolverOptions,
    output: OutputOptions,
    *extra: Any,
) -> RawRun:
    """The sample buffers, one compiled loop ``run`` over a packed model, and its RawRun.

    Shared by the explicit (:func:`.hybrid.run_hybrid`) and implicit
    (:func:`.hybrid.run_implicit`) paths, one loop taking the same arguments; ``extra``
    follows them (the stop flag).
    """
    t_end = float(case.duration_s)
    splits = cached_split_times(t_end, float(output.settled_fraction))
    ts = cached_sample_times(t_end, float(output.sample_hz))
    count = ts.shape[0]
    sy = np.empty((count, ns))
    sm = np.empty(count, dtype=np.int8)
    sd = np.empty(count)
    ev_t, ev_k, rows, y, stats, floats = run(
        counting_sticks(fp, output),
        y0,
        t_end,
        splits,
        float(solver.rtol),
        float(solver.atol),
        float(solver.max_step_s),
        int(solver.max_steps),
        ts,
        sy,
        sm,
        sd,
        *extra,
    )
    ne, nr = int(stats[S_EVENTS]), int(stats[S_ROWS])
    return raw_run(
        ev_t[:ne].copy(),
        ev_k[:ne].copy(),
        rows[:nr],
        y,
        stats,
        floats,
        int(solver.max_steps),
        (ts, sy, sm, sd),
        ns,
    )
