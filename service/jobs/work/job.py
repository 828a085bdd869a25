"""Jobs are data: a status enum, a kind, a spec (the accepted request) and an outcome."""

from __future__ import annotations

import enum
import uuid
from dataclasses import dataclass, field
from typing import Any


class JobStatus(enum.StrEnum):
    queued = "queued"
    running = "running"
    succeeded = "succeeded"
    failed = "failed"
    cancelled = "cancelled"

    @property
    def finished(self) -> bool:
        return self in (JobStatus.succeeded, JobStatus.failed, JobStatus.cancelled)


class JobKind(enum.StrEnum):
    simulation = "simulation"
    optimisation = "optimisation"
    calibration = "calibration"
    estimate = "estimate"


_RUN_NS = uuid.UUID("6b1f9d0e-5c1a-4a57-9a59-2f3c54a7e001")


def new_job_id() -> str:
    return uuid.uuid4().hex


def run_id_for(job_id: str, cell_index: int) -> str:
    """The run id of cell ``cell_index`` of a job: the same on every attempt (idempotent)."""
    return uuid.uuid5(_RUN_NS, f"{job_id}/{cell_index}").hex


class JobCancelled(Exception):
    """Raised inside a task (or the archive writer it calls) once its job was cancelled."""


@dataclass(frozen=True)
class JobSpec:
    """What a worker needs, all plain data (picklable, JSON-able)."""

    job_id: str
    kind: str
    spec: dict[str, Any]
    epoch_ns: int
    deadline_s: float | None = None  # wall-clock seconds the task may run; None: unbounded
    # the archive folder, when the worker shares the API's filesystem (a local pool): the
    # task writes its archives there itself, so their bytes never pass through the API
    # process; None (a Dask worker, maybe on another machine): they travel back as bytes
    archive_dir: str | None = None


@dataclass
class RunOutcome:
    """One run a task produced: its database row and, when sampled, its archive: as bytes,
    or already written by the worker in ``JobSpec.archive_dir`` (``written``, its size in
    ``written_bytes``). A written archive has no row until the job's commit: the start-up
    sweep removes it if the commit never comes."""

    run_id: str
    cell_index: int
    row: dict[str, Any]
    archive: bytes | None = None
    written: str | None = None
    written_bytes: int = 0


@dataclass
class TaskOutcome:
    """What a task returns (it never raises): ``error`` is set when it failed."""

    job_id: str
    ok: bool
    result: dict[str, Any] | None = None
    error: str | None = None
    cancelled: bool = False
    runs: list[RunOutcome] = field(default_factory=list)
    cells: list[dict[str, Any]] = field(default_factory=list)
