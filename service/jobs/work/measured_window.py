"""How a job whose run has a measurement reads that measurement again, from its stored spec.

A calibration's run was fitted to its record; a hindcast's (a simulation job whose spec
holds ``measurement``) replayed its record's inputs. Either run opens in the viewer with
the record's window as a second archive (:mod:`service.api.routes.run_views`), its first
sample at the run's warm-up: the simulated time the two were compared at.

To add a kind: a reader below, named in its kind's ``measured`` column
(:mod:`service.jobs.coordinate.kinds`), and its condition in
:func:`service.db.jobs_table.has_measurement` when only some jobs of that kind have one.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from simcore.results.measured import MeasuredSeries
from simcore.units import rpm_to_rad_s

from ...schemas.calibrations import CalibrationRequest
from ...schemas.hindcast import HindcastRequest
from .calibration import read_window
from .hindcast import read_hindcast_window, threshold_of


@dataclass(frozen=True)
class MeasuredWindow:
    """The record's window a run was compared with, and how it was compared."""

    series: MeasuredSeries
    warmup_s: float
    stick_threshold_rad_s: float | None  # None: the record's own (noise floor rule)


# a reader: the window of the job's stored spec (read again, under the upload limits)
MeasuredReader = Callable[[dict[str, Any]], MeasuredWindow]


def calibration_window(spec: dict[str, Any]) -> MeasuredWindow:
    req = CalibrationRequest.of_stored(spec)
    fixed = req.stick_threshold_rpm  # None: the record's own, as measure's rule
    threshold = None if fixed is None else rpm_to_rad_s(fixed)
    return MeasuredWindow(read_window(req), req.warmup_s, threshold)


def hindcast_window(spec: dict[str, Any]) -> MeasuredWindow:
    """A simulation job's: only a hindcast's spec holds a measurement (the SQL of
    :func:`service.db.jobs_table.has_measurement`)."""
    req = HindcastRequest.model_validate(spec)
    return MeasuredWindow(read_hindcast_window(req), req.warmup_s, threshold_of(req))
