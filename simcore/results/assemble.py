"""From an integrator's :class:`RawRun` to the immutable :class:`SimulationResult`.

Both integrators end here, so every derived quantity (link torques, accelerations, bit
friction, ROP, the summary) is computed by one piece of code.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..physics.chain import (
    ChainModel,
    accelerations,
    bit_friction,
    drive_torque_of,
    energies,
    initial_vector,
    link_torques,
    rop_of,
)
from ..physics.lookahead import breaks_away_later
from ..spec.case import SLIP, SimulationCase
from ..spec.codes import EVENT_SLIP, EVENT_STICK
from ..spec.options import OutputOptions, SolverOptions
from .metrics import agreeing, classify, cycles_stuck, period_s, ssi, window_start, window_stats
from .raw import RawRun
from .result import (
    EnergyBalance,
    Event,
    FinalState,
    Series,
    SimulationResult,
    SolverStats,
    Status,
    Summary,
)
from .threshold import (
    StickThreshold,
    slip_time_below_s,
    speed_oscillation,
    stick_threshold,
    stuck_intervals,
    unsampled_threshold,
)


def build_series(raw: RawRun, m: ChainModel) -> Series:
    """Derived time series at the sample times, computed on the samples' own (time, state)
    layout: each per-element series is a contiguous pass over memory (the transposed
    layout made every pass a strided one, super-linear in N at field scale), and the link
    torques are computed once for the series, the accelerations and the bit's friction."""
    n = m.n
    y = raw.sample_y
    count = y.shape[0]
    mode, direction = raw.sample_mode, raw.sample_direction
    tau = link_torques(y, m)
    # the scheduled quantities at the sample times (None without schedules: the constants)
    at = m.conditions(raw.sample_t) if m.tracks else None
    return Series(
        t_s=raw.sample_t.copy(),
        angle_rad=y[:, :n],  # views of the samples (read-only in the Series): not copied
        speed_rad_s=y[:, n : 2 * n],
        accel_rad_s2=accelerations(y, m, mode, direction, tau, at)[0],
        link_torque_nm=tau,
        drive_torque_nm=np.asarray(drive_torque_of(y, m, at, tau), dtype=np.float64).reshape(count),
        bit_friction_torque_nm=np.asarray(bit_friction(y, m, mode, direction, tau, at)).reshape(
            count
        ),
        mode=mode.astype(np.int8),
        rop_m_per_h=np.asarray(rop_of(y[:, 2 * n - 1], m, at)).reshape(count),
    )


def run_threshold(
    t: np.ndarray, w: np.ndarray, output: OutputOptions, *, bristled: bool
) -> StickThreshold:
    """The stick threshold of a simulated run's sampled speed (:func:`stick_threshold`).

    A bristled (LuGre) bit creeps while stuck, and the default rule would read that motion
    as a sensor's noise floor and raise the threshold with it (1.45 r/min on the lab rig);
    a simulated speed has no noise, so its default is the floor, as a run kept without a
    series gets (:func:`unsampled_threshold`): sampled and unsampled runs then count the
    same sticks. The noise floor is still reported."""
    chosen = stick_threshold(t, w, output.stick_threshold_rad_s)
    if bristled and output.stick_threshold_rad_s is None:
        return replace(chosen, rad_s=unsampled_threshold(None), rule="floor")
    return chosen


def sampled_sticks(raw: RawRun, t_end: float, output: OutputOptions, n: int) -> np.ndarray:
    """A sampled run's stuck intervals under its threshold (chosen on the default settled
    window), shape ``(k, 2)``: a law without a stick mode's sticks."""
    t = raw.sample_t
    w = raw.sample_y[:, 2 * n - 1]
    late = t >= (1.0 - output.settled_fraction) * t_end - 1e-12
    if np.count_nonzero(late) < 2:
        late = np.ones(len(t), dtype=bool)
    threshold = run_threshold(t[late], w[late], output, bristled=True).rad_s
    return stuck_intervals(t, w, threshold)


def stuck_modes(raw: RawRun, t_end: float, output: OutputOptions, n: int) -> np.ndarray:
    """The sampled modes of a law without a stick mode: stick (0) inside its stuck
    intervals, so the series (and an archive's mode column) shows its sticks."""
    t = raw.sample_t
    mode = raw.sample_mode.astype(np.int8)
    if len(t) < 2:
        return mode
    for a, b in sampled_sticks(raw, t_end, output, n):
        mode[(t >= a) & (t <= b)] = 0
    return mode


def threshold_events(
    raw: RawRun, t_end: float, output: OutputOptions, n: int
) -> tuple[np.ndarray, np.ndarray, int]:
    """``(event_t, event_kind, final_mode)`` of a run under a law without a stick mode
    (LuGre: the bit preslides at a speed near zero, never exactly 0): its sticks and
    break-aways where the sampled bit speed crosses the stick threshold, as a measured
    run's (:func:`simcore.results.threshold.stuck_intervals`; the threshold chosen on the
    default settled window). Without samples, the run's own: the compiled paths count
    the same crossings on every step (:mod:`simcore.solvers.kernel.threshold`); the bit
    is stuck at the end if its last speed is below the threshold, as a series' last
    stuck interval reaches its end exactly then."""
    t = raw.sample_t
    if len(t) < 2:
        thr = unsampled_threshold(output.stick_threshold_rad_s)
        stuck_at_end = abs(float(raw.final_y[2 * n - 1])) < thr
        return raw.event_t, raw.event_kind, 0 if stuck_at_end else raw.final_mode
    stuck = sampled_sticks(raw, t_end, output, n)
    ev = [(float(a), EVENT_STICK) for a in stuck[:, 0] if a > 0.0]
    ev += [(float(b), EVENT_SLIP) for b in stuck[:, 1] if b < t[-1]]
    ev.sort()
    final_mode = 0 if len(stuck) and stuck[-1, 1] >= t[-1] else raw.final_mode
    return (
        np.array([e for e, _ in ev], dtype=np.float64),
        np.array([k for _, k in ev], dtype=np.int8),
        final_mode,
    )


def stuck_time_s(
    event_t: np.ndarray, event_kind: np.ndarray, final_mode: int, t_w: float, t_end: float
) -> float:
    """Time in ``[t_w, t_end]`` between each stick event and the break-away after it (a
    run that starts with a break-away was stuck from 0; ``final_mode`` 0: stuck to the
    end): an unsampled LuGre run's stick time from its counted threshold crossings."""
    starts = list(event_t[event_kind == EVENT_STICK])
    ends = list(event_t[event_kind == EVENT_SLIP])
    if ends and (not starts or ends[0] < starts[0]):
        starts.insert(0, 0.0)
    if final_mode == 0:
        if not starts and not ends:
            starts.append(0.0)
        ends.append(t_end)
    a = np.clip(np.asarray(starts[: len(ends)], dtype=np.float64), t_w, t_end)
    b = np.clip(np.asarray(ends[: len(starts)], dtype=np.float64), t_w, t_end)
    return float(np.sum(np.maximum(b - a, 0.0)))


def summarize(raw: RawRun, case: SimulationCase, m: ChainModel, output: OutputOptions) -> Summary:
    t_end = case.duration_s
    # after the run the schedules' last values hold: what the chain is left with
    m = m.frozen_at(t_end)
    # a run stopped on request is not followed on: its caller no longer wants it, and the
    # look-ahead of a long chain costs seconds
    stopped = raw.status is Status.STOPPED
    event_t, event_kind, final_mode = raw.event_t, raw.event_kind, raw.final_mode
    if m.bristles is not None:  # no located switches: the threshold's, as a measurement's
        event_t, event_kind, final_mode = threshold_events(raw, t_end, output, m.n)
    stuck_for_good = (
        raw.final_mode != SLIP and not stopped and not breaks_away_later(raw.final_y, m)
    )
    verdict = classify(
        event_t, event_kind, t_end, final_mode, stuck_for_good, output.settled_fraction
    )
    regime, ended = verdict.regime, verdict.stick_slip_ended_s
    t_w = window_start(raw.segments, verdict.settled_after_s)
    stats = window_stats(raw.segments, t_w, t_end)
    slips = event_t[event_kind == EVENT_SLIP]
    has_rop = case.formation.rop is not None
    n = m.n
    threshold, extra, osc, noise, rule, stuck_cycles = 0.0, 0.0, None, None, None, None
    if m.bristles is not None and len(raw.sample_t) < 2:  # no series: the counted sticks
        threshold = unsampled_threshold(output.stick_threshold_rad_s)
        rule = "floor" if output.stick_threshold_rad_s is None else "fixed"
        extra = stuck_time_s(event_t, event_kind, final_mode, t_w, t_end)
    if len(raw.sample_t) >= 2:  # the threshold rule needs the sampled bit speed
        w, mode, t = raw.sample_y[:, 2 * n - 1], raw.sample_mode, raw.sample_t
        inside = t >= t_w - 1e-12
        ti, wi = t[inside], w[inside]
        if len(ti) >= 2:
            # the same threshold, oscillation and counts as a measured speed's (figures.py)
            chosen = run_threshold(ti, wi, output, bristled=m.bristles is not None)
            threshold, noise, rule = chosen.rad_s, chosen.noise.sigma_rad_s, chosen.rule
            extra = slip_time_below_s(t, w, mode, threshold, t_w, t_end)
            osc = speed_oscillation(ti, wi, chosen)
            if osc is not None:
                stuck_cycles = cycles_stuck(osc.peak_t_s, stuck_intervals(ti, wi, threshold))
    if osc is not None:
        period = osc.period_s
    elif len(raw.sample_t) < 2:  # no series: the exact break-aways are all there is
        period = period_s(event_t, event_kind, t_w)
    else:
        period = None
    length = t_end - t_w
    stick_fraction = stats["stick_fraction"] + (extra / length if length > 0 else 0.0)
    verdict = agreeing(verdict, breakaways=len(slips), stick_fraction=stick_fraction)
    regime = verdict.regime
    return Summary(
        regime=regime,
        first_slip_s=float(slips[0]) if len(slips) else None,
        stick_slip_ended_s=ended,
        bit_speed_mean_rad_s=stats["mean"],
        bit_speed_max_rad_s=stats["max"],
        ssi=ssi(stats["max"], stats["min"], stats["mean"]),
        stick_fraction=stick_fraction,
        period_s=period if regime == "stick_slip" else None,
        drive_bit_lag_rad=float(raw.final_y[0] - raw.final_y[n - 1]),
        rop_mean_m_per_h=stats["rop_mean_m_per_h"] if has_rop else None,
        rop_peak_m_per_h=float(rop_of(np.asarray(stats["max"]), m)) if has_rop else None,
        settled_window_s=(t_w, t_end),
        settled=verdict.settled,
        n_events=len(raw.event_t),
        stick_threshold_rad_s=threshold,
        oscillation_period_s=None if osc is None else osc.period_s,
        cycles=None if osc is None else osc.cycles,
        cycles_stuck=stuck_cycles,
        noise_floor_rad_s=noise,
        stick_threshold_rule=rule,
    )


def energy_balance(raw: RawRun, case: SimulationCase, m: ChainModel) -> EnergyBalance | None:
    if raw.energy is None:
        return None
    ke0, pe0 = energies(initial_vector(case, m), m)
    ke1, pe1 = energies(raw.final_y, m)
    return EnergyBalance(
        drive_work_j=float(raw.energy[0]),
        kinetic_change_j=ke1 - ke0,
        elastic_change_j=pe1 - pe0,
        damping_loss_j=float(raw.energy[1]),
        friction_loss_j=float(raw.energy[2]),
    )


def events_of(raw: RawRun) -> tuple[Event, ...]:
    """The mode switches of a run as :class:`Event` objects (the one place codes become kinds)."""
    return tuple(
        Event(float(t), "slip" if k == EVENT_SLIP else "stick")
        for t, k in zip(raw.event_t, raw.event_kind, strict=True)
    )


def solver_stats(raw: RawRun, method: str, wall_time_s: float, cpu_time_s: float) -> SolverStats:
    return SolverStats(
        method=method,
        steps=raw.steps,
        rejected_steps=raw.rejected_steps,
        rhs_evaluations=raw.rhs_evaluations,
        events=len(raw.event_t),
        reversals=raw.reversals,
        wall_time_s=wall_time_s,
        cpu_time_s=cpu_time_s,
    )


def assemble(
    raw: RawRun,
    case: SimulationCase,
    solver: SolverOptions,
    output: OutputOptions,
    *,
    method: str,
    wall_time_s: float,
    cpu_time_s: float,
) -> SimulationResult:
    m = ChainModel.from_case(case, solver.law_for(case.formation))  # LuGre: its bristle
    n = m.n
    events = events_of(raw)
    fy = raw.final_y
    series = build_series(raw, m) if output.sample_hz > 0 else None
    if series is not None and m.bristles is not None:  # the threshold's sticks, as events
        series = replace(series, mode=stuck_modes(raw, case.duration_s, output, n))
    return SimulationResult(
        case=case,
        solver_options=solver,
        output_options=output,
        status=raw.status,
        message=raw.message,
        events=events,
        segments=raw.segments,
        series=series,
        summary=summarize(raw, case, m, output),
        solver=solver_stats(raw, method, wall_time_s, cpu_time_s),
        final=FinalState(
            angle_rad=tuple(float(v) for v in fy[:n]),
            speed_rad_s=tuple(float(v) for v in fy[n : 2 * n]),
            drive_state=tuple(float(v) for v in fy[2 * n : 2 * n + m.n_drive_states]),
            mode=int(raw.final_mode),
            link_torque_nm=tuple(float(v) for v in link_torques(fy, m)),
            bristle_deflection_rad=None if m.bristles is None else float(fy[m.bristle_index]),
        ),
        energy=energy_balance(raw, case, m),
    )
