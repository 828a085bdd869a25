"""Job resources: the 202 body of a submission and the job as GET /v1/jobs/{id} shows it."""

from __future__ import annotations

from datetime import datetime
from typing import Any, Literal

from pydantic import BaseModel, Field

Status = Literal["queued", "running", "succeeded", "failed", "cancelled"]
Phase = Literal["queued", "simulating", "archiving", "storing", "finished"]


class JobAccepted(BaseModel):
    id: str = Field(description="job id (server-generated)")
    status: Status = Field(
        description="'queued' for a new job; an Idempotency-Key replay shows the first job's"
    )
    warnings: list[str] = Field(
        default_factory=list,
        description="what in the request is valid but probably not meant: a schedule after"
        " the run's end, a value implausible for its unit on this string (4.2 N m on a"
        " field string)",
    )


class JobOut(BaseModel):
    id: str
    kind: Literal["simulation", "optimisation", "calibration", "estimate"]
    status: Status
    progress: float = Field(
        ge=0, le=1, description="fraction done, 0 to 1; 1 once finished, whatever the status"
    )
    phase: Phase = Field(
        description="what the job is doing: queued; simulating (an optimisation's cells are"
        " simulated and archived on the workers together); archiving (a run's archive is"
        " being encoded); storing (files and rows being written); finished"
    )
    error: str | None = Field(None, description="why it failed or was cancelled")
    result: dict[str, Any] | None = Field(
        None,
        description="simulation: the run summary in the CLI's --json shape (plus run_id);"
        " optimisation: formation, cells, boundary, recommendation, provenance (the CLI's shape)",
    )
    run_ids: list[str] = Field(description="runs this job produced, in cell order")
    attempts: int = Field(description="times a worker started it (re-runs after a restart count)")
    interruptions: int = Field(
        0,
        description="of those, re-runs because the service stopped under it (not charged: only"
        " attempts - interruptions count against the limit of 3)",
    )
    created_at: datetime
    started_at: datetime | None = None
    finished_at: datetime | None = None
