"""A measured run as an MCAP archive with the topics of a simulated one.

The archive writer (:mod:`service.archive`) takes a :class:`simcore.SimulationResult`; a
measured run is handed to it through :class:`MeasuredRun`, a view with the attributes the
writer reads, describing the measurement as a chain of two elements, ``drive`` (the top
drive, at the surface) and ``bit``. So the viewer overlays measurement and simulation on
the same topics: ``/string`` (drive first, bit last), ``/events``, ``/tf``, ``/scene`` (no
ROP: a measurement has no ROP model).

What each channel carries for a measurement: speeds as measured, angles their integrals
from 0 (trapezoid rule), accelerations their central differences; the drive's motor torque
is the surface torque, the one link (above the bit) carries the torque on bit, the bit's
mode is stuck below the stick threshold; what was not measured is not finite, which the
writer leaves out (or writes null).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import cast

import numpy as np

from service.archive import archive_filename, encode, save_run_archive
from service.archive.channels import (
    TOPIC_RIG,
    TOPIC_STRING,
    ChannelSpec,
    ExtraChannel,
    rig_state_schema,
)
from service.archive.layout import measured_layout
from service.archive.messages import keyed_fields
from simcore import (
    Event,
    OutputOptions,
    SimulationResult,
    SolverOptions,
    SolverStats,
    Status,
)
from simcore.results.activities import KINDS
from simcore.results.figures import MeasuredFigures, trace_events_and_rows
from simcore.results.log_report import LogReport
from simcore.results.measured import MeasuredSeries
from simcore.results.result import Series
from simcore.spec.codes import EVENT_SLIP

NAMES = ("drive", "bit")


@dataclass(frozen=True)
class MeasuredChain:
    """The two measured points as the archive's string (depths normalised 0..1)."""

    name: str = "measured"
    depth_m: None = None

    def element_names(self) -> tuple[str, ...]:
        return NAMES

    def element_depths_m(self) -> tuple[float, ...]:
        return (0.0, 1.0)

    def to_dict(self) -> dict[str, object]:
        return {"kind": "measured", "elements": list(NAMES)}


@dataclass(frozen=True)
class MeasuredSource:
    """Formation, drive and initial state of a measurement: all unknown but its name."""

    name: str
    label: str = "measured"
    rop: None = None

    def to_dict(self) -> dict[str, object]:
        return {"kind": "measured", "source": self.name}

    def describe(self) -> str:
        return f"measured ({self.name})"


@dataclass(frozen=True)
class MeasuredCase:
    string: MeasuredChain
    formation: MeasuredSource
    drive: MeasuredSource
    initial_state: MeasuredSource
    wob_n: float
    duration_s: float
    static_limit_nm: float = math.nan
    wob_schedule: None = None  # a measurement's WOB is its own signal, not a schedule


@dataclass(frozen=True)
class MeasuredRun:
    """What the archive writer reads of a result, for a measured run."""

    case: MeasuredCase
    series: Series
    events: tuple[Event, ...]
    summary: MeasuredFigures  # the metadata's "summary": the measured figures
    status: Status = Status.SUCCESS
    message: str = "measured run"
    solver: SolverStats = field(
        default_factory=lambda: SolverStats("measured", 0, None, 0, 0, 0, 0.0, 0.0)
    )
    solver_options: SolverOptions = field(default_factory=SolverOptions)
    output_options: OutputOptions = field(default_factory=OutputOptions)
    extra_channels: tuple[ExtraChannel, ...] = ()  # a log's /rig


def measured_run(series: MeasuredSeries, figures: MeasuredFigures) -> MeasuredRun:
    """The view of ``series``; its ``figures`` go into the metadata, and their stick
    threshold decides the bit's mode and events. Time is shifted to start at 0 (the
    archive's epoch is the record's start).
    """
    signals = {name: series.signal(name) for name in series.signals}
    return _view(series.t_s, signals, [series], figures, series.source)


def measured_log_run(report: LogReport, figures: MeasuredFigures) -> MeasuredRun:
    """The view of a whole log (missing values left out of the messages, stick events from
    its stretches without a gap), with a ``/rig`` channel: the activity and the severity
    (surface-torque index, speed SSI) at every sample, as :func:`log_report` found them."""
    log = report.log
    run = _view(log.t_s, dict(log.values), log.pieces(), figures, log.source)
    t = log.t_s - log.t_s[0]
    data = [
        encode.dumps(
            {
                "activity": KINDS[int(k)],
                "activity_code": int(k),
                "torque_index": float(tsi),
                "speed_ssi": float(ssi),
            }
        ).encode()
        for k, tsi, ssi in zip(report.kind, report.torque_index, report.speed_ssi, strict=True)
    ]
    rig = ExtraChannel(ChannelSpec(TOPIC_RIG, "stickslip.RigState"), rig_state_schema(), t, data)
    return replace(run, extra_channels=(rig,))


def _view(
    t_abs: np.ndarray,
    signals: dict[str, np.ndarray | None],
    pieces: list[MeasuredSeries],
    figures: MeasuredFigures,
    name: str,
) -> MeasuredRun:
    stick_threshold_rad_s = figures.stick_threshold_rad_s
    t0 = float(t_abs[0])
    t = t_abs - t0
    n = len(t)
    nan = np.full(n, np.nan)

    def got(key: str) -> np.ndarray:
        x = signals.get(key)
        return nan if x is None else np.asarray(x, dtype=np.float64)

    top, bit = got("top_speed"), got("bit_speed")
    speed = np.column_stack([top, bit])
    angle = np.column_stack([_integral(t, top), _integral(t, bit)])  # NaN where not measured
    accel = np.column_stack([np.gradient(top, t), np.gradient(bit, t)])
    events: list[Event] = []
    mode = np.ones(n, dtype=np.int8)
    if "bit_speed" in signals and signals["bit_speed"] is not None:
        for piece in pieces:
            w = piece.bit_speed_rad_s
            if w is None:
                continue
            tp = piece.t_s - piece.t_s[0]
            event_t, event_kind, _, _ = trace_events_and_rows(tp, w, stick_threshold_rad_s, 1.0)
            shift = float(piece.t_s[0]) - t0
            events += [
                Event(float(e) + shift, "slip" if k == EVENT_SLIP else "stick")
                for e, k in zip(event_t, event_kind, strict=True)
            ]
        with np.errstate(invalid="ignore"):
            mode = np.where(np.abs(bit) < stick_threshold_rad_s, 0, 1).astype(np.int8)
    surface, tob = got("surface_torque"), got("bit_torque")
    out = Series(
        t_s=t,
        angle_rad=angle,
        speed_rad_s=speed,
        accel_rad_s2=accel,
        link_torque_nm=tob.reshape(n, 1).copy(),
        drive_torque_nm=np.array(surface),
        bit_friction_torque_nm=nan.copy(),
        mode=mode,
        rop_m_per_h=nan.copy(),
    )
    wob_n = got("wob")
    wob = float(np.nanmean(wob_n)) if np.isfinite(wob_n).any() else math.nan
    source = MeasuredSource(name or "measured")
    case = MeasuredCase(MeasuredChain(), source, source, source, wob, float(t[-1]))
    rate = (n - 1) / float(t[-1])
    return MeasuredRun(
        case=case,
        series=out,
        events=tuple(events),
        summary=figures,
        message=f"measured run from {name or 'a measurement'}",
        output_options=OutputOptions(sample_hz=min(rate, 1000.0)),
    )


def save_measured_archive(
    run: MeasuredRun, directory: str | Path, *, run_id: str, epoch_ns: int
) -> Path:
    """Write ``run-<run_id>.mcap`` in ``directory`` (made if missing) with the run archive's
    writer."""
    Path(directory).mkdir(parents=True, exist_ok=True)
    return save_run_archive(
        cast(SimulationResult, run), directory, run_id=run_id, epoch_ns=epoch_ns
    )


def measured_layout_of(run: MeasuredRun) -> dict[str, object]:
    """The viewer layout of ``run``'s archive: a plot of each speed and torque measured, in
    the form :func:`service.archive.messages.keyed_fields` gives its field (an array, or an
    object keyed by element name when the other element was not measured)."""
    keyed = keyed_fields(cast(SimulationResult, run))
    s = run.series

    def measured(values: np.ndarray) -> bool:
        return bool(np.isfinite(values).any())

    def element(field: str, i: int) -> str:
        return f"{TOPIC_STRING}.{field}" + (f".{NAMES[i]}" if field in keyed else f"[{i}]")

    speeds = [
        (element("speed_rad_s", i), f"{label} speed [rad/s]")
        for i, label in enumerate(("drive", "bit"))
        if measured(s.speed_rad_s[:, i])
    ]
    torques = []
    if measured(np.asarray(s.drive_torque_nm)):
        torques.append((f"{TOPIC_STRING}.motor_torque_nm", "surface torque [N m]"))
    if measured(s.link_torque_nm[:, 0]):
        torques.append((element("link_torque_nm", 0), "torque on bit [N m]"))
    rig = any(e.spec.topic == TOPIC_RIG for e in run.extra_channels)
    if not rig:
        return measured_layout(speeds, torques)
    severity = []
    if measured(np.asarray(s.drive_torque_nm)):
        severity.append((f"{TOPIC_RIG}.torque_index", "surface torque (max-min)/mean"))
    if measured(s.speed_rad_s[:, 1]):
        severity.append((f"{TOPIC_RIG}.speed_ssi", "bit speed SSI"))
    return measured_layout(speeds, torques, severity, f"{TOPIC_RIG}.activity")


def save_measured_layout(run: MeasuredRun, directory: str | Path, *, run_id: str) -> Path:
    """Write the layout beside the archive, as ``run-<run_id>.json`` (the viewer names an
    imported layout after the file, so each run's has its own name)."""
    path = Path(directory) / archive_filename(run_id).replace(".mcap", ".json")
    path.write_text(json.dumps(measured_layout_of(run), indent=1), encoding="utf-8")
    return path


def _integral(t: np.ndarray, w: np.ndarray) -> np.ndarray:
    """The angle: NaN for a signal not measured; a missing stretch adds nothing to it."""
    if not np.isfinite(w).any():
        return np.full(len(t), np.nan)
    steps = np.nan_to_num(0.5 * (w[:-1] + w[1:]) * np.diff(t), nan=0.0)
    return np.concatenate([[0.0], np.cumsum(steps)])
