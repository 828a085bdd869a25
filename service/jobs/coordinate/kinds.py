"""The table of job kinds: what each kind of job is, in one place.

Every reader of a kind looks it up here: the executors (the serial run they hand a worker,
:mod:`.executors`), the fan-out (whether a kind fans out, and its coordinator's run,
:mod:`.fanout`), submission (its kind by the request's schema and its cost, :mod:`.submit`),
the runner (through the fan-out), the API (its routes through submission; the viewer, a
kind's measurement) and the CLI (the path ``stickslip submit VERB`` posts to,
:mod:`service.cli.server_cmd`).

Adding a kind ``K`` takes, truly:

1. its request schema, ``service/schemas/K.py`` (a pydantic model, SI fields), and its row
   in the entry's ``costs``;
2. its task body, ``service/jobs/work/K.py``: ``run_K(job, channel, watch) -> TaskOutcome``,
   plain values in and out (a worker's warm-up imports every module there by itself);
   and, if it fans out, its coordinator's run in :mod:`.fanned`;
3. its cost rule in :mod:`.cost` (``K_cost(request) -> JobCost``);
   and if its runs open with a measurement, its reader in
   :mod:`service.jobs.work.measured_window`;
4. its entry in :data:`KINDS` below, and its name in ``JobKind``
   (:mod:`service.jobs.work.job`) and in ``JobOut.kind`` (:mod:`service.schemas.jobs`,
   the response schema, below this layer: ``tests/service/test_job_kinds.py`` holds the
   two to this table);
5. its route, ``service/api/routes/K.py`` (the checks before it is queued are its own;
   its request's schema names its kind here, :func:`kind_of`), and its module in
   ``ROUTERS`` of :mod:`service.api.app`;
6. for the CLI: its body in ``SUBMIT_BODIES`` of :mod:`service.cli.server_cmd` (``stickslip
   submit VERB``; the path comes from here) and the lines of its result in ``KINDS`` of
   :mod:`service.cli.remote_text` (without them a job of it shows its head line only).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from pydantic import BaseModel

from ...schemas.calibrations import CalibrationRequest
from ...schemas.estimates import EstimateRequest
from ...schemas.hindcast import HindcastRequest
from ...schemas.optimisations import OptimisationRequest
from ...schemas.simulations import SimulationRequest
from ..work.calibration import run_calibration
from ..work.estimate import run_estimate
from ..work.job import JobKind, JobSpec, TaskOutcome
from ..work.measured_window import MeasuredReader, calibration_window, hindcast_window
from ..work.optimisation import run_optimisation
from ..work.simulation import run_simulation
from ..work.tasks import SerialRun
from .chunk_map import ChunkMap
from .cost import (
    JobCost,
    calibration_cost,
    estimate_cost,
    hindcast_cost,
    optimisation_cost,
    simulation_cost,
)
from .fanned import run_fanned_calibration, run_fanned_optimisation

# a kind's run in its coordinator's thread, its simulations on the workers
FannedRun = Callable[[JobSpec, ChunkMap], TaskOutcome]


@dataclass(frozen=True)
class Kind:
    """One kind of job: its request schemas with the cost rule of each, its runs, where it
    is submitted, and how its runs are compared with a measurement."""

    name: JobKind
    # each schema a job of this kind is accepted as, and the upper bound of its work
    # (a simulation is a plain one or a hindcast, driven by a record's inputs)
    costs: dict[type[BaseModel], Callable[[Any], JobCost]]
    serial: SerialRun  # the whole job as one task on one worker
    path: str  # the API's collection it is submitted to
    verb: str  # the CLI's command for it (``stickslip VERB``, ``stickslip submit VERB``)
    fanned: FannedRun | None = None  # with a fan-out: its simulations over every worker
    # the record its runs were compared with, read again from the job's spec for the
    # viewer's overlay (None: its runs have no measurement)
    measured: MeasuredReader | None = None
    # its run's own archive holds what it is compared with (an estimate's: the surface
    # signals, the estimate with its band and the measured downhole signals on one clock),
    # so the viewer opens it with that comparison's layout
    measured_in_own_archive: bool = False


KINDS: dict[str, Kind] = {
    k.name.value: k
    for k in (
        Kind(JobKind.simulation,
             {SimulationRequest: simulation_cost, HindcastRequest: hindcast_cost},
             run_simulation, "/v1/simulations", "simulate", measured=hindcast_window),
        Kind(JobKind.optimisation, {OptimisationRequest: optimisation_cost}, run_optimisation,
             "/v1/optimisations", "optimise", fanned=run_fanned_optimisation),
        Kind(JobKind.calibration, {CalibrationRequest: calibration_cost}, run_calibration,
             "/v1/calibrations", "calibrate", fanned=run_fanned_calibration,
             measured=calibration_window),
        Kind(JobKind.estimate, {EstimateRequest: estimate_cost}, run_estimate,
             "/v1/estimates", "estimate", measured_in_own_archive=True),
    )
}  # fmt: skip

# the kind of each request schema: a route hands its request over, never a kind's name
_KIND_OF_SCHEMA: dict[type[BaseModel], Kind] = {
    schema: k for k in KINDS.values() for schema in k.costs
}


def kind_of(request: BaseModel) -> Kind:
    """The kind a request is a job of, by its schema.

    Raises:
        TypeError: no kind is accepted as that schema (a route's mistake, not the client's).
    """
    found = _KIND_OF_SCHEMA.get(type(request))
    if found is None:
        raise TypeError(f"no job kind is accepted as a {type(request).__name__}")
    return found


def serial_run(kind: str) -> SerialRun | None:
    """The run a worker is handed for a job of ``kind`` (None: no such kind; the task then
    fails naming it)."""
    entry = KINDS.get(kind)
    return None if entry is None else entry.serial


def fanned_run(kind: str) -> FannedRun | None:
    """The coordinator's run of ``kind``, if it fans out."""
    entry = KINDS.get(kind)
    return None if entry is None else entry.fanned


def measured_in_own_archive(kind: str | None) -> bool:
    """Whether a job of ``kind`` (None: no such job) keeps its comparison in its run's archive."""
    entry = KINDS.get(kind) if kind is not None else None
    return entry is not None and entry.measured_in_own_archive


def measured_reader(kind: str) -> MeasuredReader | None:
    """How a job of ``kind`` reads its measurement again (None: its runs have none)."""
    entry = KINDS.get(kind)
    return None if entry is None else entry.measured
