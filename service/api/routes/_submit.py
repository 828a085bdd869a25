"""The shared shape of the two submission routes (202, Location, Idempotency-Key)."""

from __future__ import annotations

from typing import Annotated

from fastapi import Header, Response
from pydantic import BaseModel

from ...jobs.coordinate.submit import accept
from ...refused import Refused
from ...schemas.jobs import JobAccepted
from ..errors import STORAGE_RETRY_AFTER_S
from ..state import AppState

IdempotencyKey = Annotated[
    str | None,
    Header(
        alias="Idempotency-Key",
        min_length=1,
        max_length=200,
        description="the same key and body return the first job; another body with it is 422",
    ),
]


def submit(
    state: AppState,
    request: BaseModel,
    key: str | None,
    response: Response,
    warnings: list[str] | None = None,
) -> JobAccepted:
    cause = state.health.check()
    if cause is not None:  # refused before anything is written
        raise Refused(503, f"storage unavailable: {cause} under the server's data folder;"
                      " try again later", STORAGE_RETRY_AFTER_S)  # fmt: skip
    # the job's kind is the table's for the request's schema (service.jobs.coordinate.kinds)
    job, _created = accept(state.db, request=request, idempotency_key=key, settings=state.settings)
    state.runner.wake()
    response.headers["Location"] = f"/v1/jobs/{job['id']}"
    return JobAccepted(id=job["id"], status=job["status"], warnings=warnings or [])
