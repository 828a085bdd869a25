"""Immutable results of a run: events, segments, sampled series, summary, solver statistics."""

from __future__ import annotations

import enum
from dataclasses import asdict, dataclass, fields
from typing import Literal

import numpy as np

from ..spec.case import SimulationCase
from ..spec.options import OutputOptions, SolverOptions
from .plain import finite_or_none

Regime = Literal["stuck", "stick_slip", "smooth"]
EventKind = Literal["slip", "stick"]


class Status(enum.Enum):
    """Outcome of the integration (the numerical-failure channel; bad input raises)."""

    SUCCESS = "success"
    MAX_STEPS = "max_steps"
    STEP_TOO_SMALL = "step_too_small"
    FAILED = "failed"
    STOPPED = "stopped"  # ended early at the caller's request (simulate's ``stop`` flag)

    @property
    def ok(self) -> bool:
        return self is Status.SUCCESS


@dataclass(frozen=True)
class Event:
    """A mode switch of the bit: ``slip`` (break-away) or ``stick`` (it comes to rest)."""

    t_s: float
    kind: EventKind

    def to_dict(self) -> dict[str, object]:
        return {"t_s": self.t_s, "kind": self.kind}


# One row per interval of constant mode (split at the settled-window candidate start):
SEGMENT_DTYPE = np.dtype(
    [
        ("t_start", "f8"),
        ("t_end", "f8"),
        ("mode", "i1"),  # 0 stick, 1 slip
        ("bit_angle_change_rad", "f8"),  # = integral of the bit speed: exact time-weighted mean
        ("bit_speed_max_rad_s", "f8"),
        ("bit_speed_min_rad_s", "f8"),
        ("rop_integral_m", "f8"),  # integral of ROP [m/h] dt [s], divided by 3600: metres drilled
    ]
)


@dataclass(frozen=True)
class Series:
    """Time series sampled uniformly at ``OutputOptions.sample_hz``. Arrays are read-only.

    Shapes: ``t_s (T,)``; ``angle_rad, speed_rad_s, accel_rad_s2 (T, N)``;
    ``link_torque_nm (T, N-1)``; ``drive_torque_nm, bit_friction_torque_nm,
    rop_m_per_h (T,)``; ``mode (T,)`` (0 stick, 1 slip).
    """

    t_s: np.ndarray
    angle_rad: np.ndarray
    speed_rad_s: np.ndarray
    accel_rad_s2: np.ndarray
    link_torque_nm: np.ndarray
    drive_torque_nm: np.ndarray
    bit_friction_torque_nm: np.ndarray
    mode: np.ndarray
    rop_m_per_h: np.ndarray

    def __post_init__(self) -> None:
        for name in self.__dataclass_fields__:
            arr = getattr(self, name)
            arr.flags.writeable = False

    def __len__(self) -> int:
        return int(self.t_s.shape[0])

    @property
    def nbytes(self) -> int:
        return sum(getattr(self, n).nbytes for n in self.__dataclass_fields__)


@dataclass(frozen=True)
class Summary:
    """Settled-state summary; every time average is time-weighted over the settled window.

    The settled window ``[t_w, t_end]`` is the second half of the run by default; a run
    that settled to smooth rotation is measured only once the spin-up after its last
    break-away is over. ``settled`` is False when the run was too short to trust the
    regime (see :mod:`simcore.results.metrics`).

    ``stick_fraction`` counts the bit as stuck below ``stick_threshold_rad_s``, as for a
    measured run (:mod:`simcore.results.threshold`; 0 when the run kept no sampled series,
    which the rule needs: then only exact stick counts). The threshold is the one given, or
    by default 3 x the speed's ``noise_floor_rad_s`` and at least 1 r/min
    (``stick_threshold_rule``: ``fixed``, ``noise`` or ``floor``; None without a series).

    ``oscillation_period_s`` is the bit speed's period in the settled window, also when it
    never sticks (:mod:`simcore.results.oscillation`: time per peak-to-peak cycle, cycles
    found so that noise does not split them); ``period_s`` is the same number when the
    regime is ``stick_slip`` (for a run without a series, the mean interval between
    break-aways). ``cycles`` counts the peak-to-peak cycles in the window and
    ``cycles_stuck`` those that hold a stick (None without a series).
    """

    regime: Regime
    first_slip_s: float | None
    stick_slip_ended_s: float | None
    bit_speed_mean_rad_s: float
    bit_speed_max_rad_s: float
    ssi: float | None
    stick_fraction: float
    period_s: float | None
    drive_bit_lag_rad: float
    rop_mean_m_per_h: float | None
    rop_peak_m_per_h: float | None
    settled_window_s: tuple[float, float]
    n_events: int
    settled: bool = True
    stick_threshold_rad_s: float = 0.0
    oscillation_period_s: float | None = None
    cycles: int | None = None
    cycles_stuck: int | None = None
    noise_floor_rad_s: float | None = None
    stick_threshold_rule: str | None = None

    def to_dict(self) -> dict[str, object]:
        d = asdict(self)
        d["settled_window_s"] = list(self.settled_window_s)
        return {k: finite_or_none(v) for k, v in d.items()}


# The one list of summary fields, in order; tables and exports of summaries derive from it.
SUMMARY_FIELDS: tuple[str, ...] = tuple(f.name for f in fields(Summary))


@dataclass(frozen=True)
class SolverStats:
    method: str
    steps: int
    rejected_steps: int | None
    rhs_evaluations: int
    events: int
    reversals: int
    wall_time_s: float
    cpu_time_s: float

    def to_dict(self) -> dict[str, object]:
        return asdict(self)


@dataclass(frozen=True)
class EnergyBalance:
    """Energy audit over the run [J]: ``drive_work = delta(kinetic + elastic) + losses``."""

    drive_work_j: float
    kinetic_change_j: float
    elastic_change_j: float
    damping_loss_j: float
    friction_loss_j: float

    @property
    def residual_j(self) -> float:
        return self.drive_work_j - (
            self.kinetic_change_j
            + self.elastic_change_j
            + self.damping_loss_j
            + self.friction_loss_j
        )


@dataclass(frozen=True)
class FinalState:
    """The state at the end of the run (``bristle_deflection_rad``: the LuGre law's ``z``;
    None under a law without bristles)."""

    angle_rad: tuple[float, ...]
    speed_rad_s: tuple[float, ...]
    drive_state: tuple[float, ...]
    mode: int
    link_torque_nm: tuple[float, ...]
    bristle_deflection_rad: float | None = None


@dataclass(frozen=True)
class SimulationResult:
    """Everything one run produced. Metrics are pure functions of it (:mod:`simcore.results.metrics`)."""

    case: SimulationCase
    solver_options: SolverOptions
    output_options: OutputOptions
    status: Status
    message: str
    events: tuple[Event, ...]
    segments: np.ndarray
    series: Series | None
    summary: Summary
    solver: SolverStats
    final: FinalState
    energy: EnergyBalance | None = None

    def __post_init__(self) -> None:
        # shared with whoever holds the result: a write would change it for all of them
        self.segments.flags.writeable = False

    def to_dict(self) -> dict[str, object]:
        """The CLI's ``--json`` shape: summary fields at top level, then events and solver."""
        out: dict[str, object] = dict(self.summary.to_dict())
        out["status"] = self.status.value
        out["message"] = self.message
        out["drive"] = self.case.drive.to_dict()
        out["initial_state"] = self.case.initial_state.label
        out["string"] = self.case.string.name
        out["damping"] = self.case.string.damping
        out["formation"] = self.case.formation.name
        out["wob_n"] = self.case.wob_n
        if self.case.wob_schedule is not None:  # absent when unset, as in older records
            out["wob_schedule"] = self.case.wob_schedule.to_dict()
        out["duration_s"] = self.case.duration_s
        out["events"] = [e.to_dict() for e in self.events]
        out["solver"] = self.solver.to_dict()
        return out
