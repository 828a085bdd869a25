"""The jobs whose run has a measurement to open it with, and how each reads it again.

A calibration's run was fitted to its record; a hindcast's (a simulation job whose spec
holds ``measurement``) replayed its record's inputs. Either run opens in the viewer with
the record's window as a second archive (:mod:`service.api.routes.run_views`), its first
sample at the run's warm-up: the simulated time the two were compared at.

To add a kind: a reader below and its row in :data:`MEASURED_WINDOWS`, and its condition
in :func:`service.db.store.has_measurement` when only some jobs of that kind have one.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from simcore.results.measured import MeasuredSeries
from simcore.units import rpm_to_rad_s

from ..db import Database, store


@dataclass(frozen=True)
class MeasuredWindow:
    """The record's window a run was compared with, and how it was compared."""

    series: MeasuredSeries
    warmup_s: float
    stick_threshold_rad_s: float | None  # None: the record's own (noise floor rule)


def _calibration(spec: dict[str, Any]) -> MeasuredWindow:
    from ..jobs.work.calibration import read_window
    from ..schemas.calibrations import CalibrationRequest

    req = CalibrationRequest.of_stored(spec)
    fixed = req.stick_threshold_rpm  # None: the record's own, as measure's rule
    threshold = None if fixed is None else rpm_to_rad_s(fixed)
    return MeasuredWindow(read_window(req), req.warmup_s, threshold)


def _hindcast(spec: dict[str, Any]) -> MeasuredWindow:
    from ..jobs.work.hindcast import read_hindcast_window, threshold_of
    from ..schemas.hindcast import HindcastRequest

    req = HindcastRequest.model_validate(spec)
    return MeasuredWindow(read_hindcast_window(req), req.warmup_s, threshold_of(req))


# the job kinds whose runs have a measurement, and its reader (from the job's stored spec)
MEASURED_WINDOWS: dict[str, Callable[[dict[str, Any]], MeasuredWindow]] = {
    "calibration": _calibration,
    "simulation": _hindcast,  # only a hindcast's spec holds a measurement (the SQL below)
}


def has_measurement(db: Database, job_id: str) -> bool:
    """Whether the runs of job ``job_id`` have a measurement (a calibration's, a hindcast's)."""
    return store.has_measurement(db, job_id)


def measured_window(kind: str, spec: dict[str, Any]) -> MeasuredWindow:
    """The record a job of ``kind`` with ``spec`` compared its run with (read again, under
    the upload limits)."""
    return MEASURED_WINDOWS[kind](spec)
