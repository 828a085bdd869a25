"""GET/DELETE /v1/jobs/{id} and GET /v1/jobs/{id}/events (Server-Sent Events)."""

from __future__ import annotations

import asyncio
import json
from collections.abc import AsyncIterator
from typing import Any

import anyio
from fastapi import APIRouter, HTTPException, Request, status
from fastapi.responses import Response, StreamingResponse

from ...db import jobs_table, runs_table
from ...jobs.work.phases import STORING_MAX, Phase
from ...schemas.errors import NOT_FOUND, UNAUTHORIZED
from ...schemas.jobs import JobOut
from ..cache import MISSING
from ..deps import Authorized, StateDep
from ..replay import replayable
from ..state import AppState

router = APIRouter(prefix="/v1/jobs", tags=["jobs"])
SSE_POLL_S = 0.2


def job_view(state: AppState, job_id: str) -> JobOut:
    # The runner is asked before the row is read: a job the runner lets go of has been
    # committed by then, so a row that still says running was read before it was handed over
    # (queued), never after it was stored (asked the other way round, a job between its
    # commit and this read would show as queued again).
    live_phase = state.runner.phase(job_id)
    live_progress = state.runner.progress(job_id)
    waiting = state.runner.waiting(job_id)
    job = jobs_table.get_job(state.db, job_id)
    if job is None:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no job {job_id!r}")
    progress, status_ = job["progress"], job["status"]
    if status_ == "succeeded" and live_phase is Phase.storing:
        # committed, but the readers' answers over its results are still being prepared
        # (service/db/database.py): it is reported succeeded once they are the ones served, so a
        # client that reads succeeded finds its runs in the list and the recommendation
        status_ = "running"
        progress = STORING_MAX if live_progress is None else live_progress  # let go meanwhile
    phase = "finished" if status_ in FINISHED else "queued"
    if status_ == "running":
        progress = live_progress or progress
        phase = live_phase or "queued"  # claimed, not handed over yet
        if waiting:  # claimed, but still in the executor's queue
            status_ = "queued"
    return JobOut(
        id=job["id"],
        kind=job["kind"],
        status=status_,
        progress=min(max(float(progress), 0.0), 1.0),
        phase=phase,
        error=job["error"],
        result=job["result"],
        run_ids=runs_table.run_ids_of(state.db, job_id),
        attempts=job["attempts"],
        interruptions=job["interruptions"],
        created_at=job["created_at"],
        started_at=job["started_at"],
        finished_at=job["finished_at"],
    )


FINISHED = ("succeeded", "failed", "cancelled")


def _finished_view(state: AppState, job_id: str) -> bytes | None:
    view = job_view(state, job_id)
    return view.model_dump_json().encode() if view.status in FINISHED else None


@router.get("/{job_id}", response_model=JobOut, responses=NOT_FOUND)
async def get_job(job_id: str, request: Request, state: StateDep) -> Response:
    """Status, progress (0..1), error, result and the ids of the runs the job produced."""
    # a finished job changes only when its runs do (deleted): its view is kept like a run's;
    # one still queued or running is read afresh (its progress moves)
    found = state.cache.peek(("job", job_id), stable=True)
    if found is MISSING:
        version = state.db.removals
        view = await anyio.to_thread.run_sync(job_view, state, job_id)
        found = view.model_dump_json().encode()
        if view.status in FINISHED:
            state.cache.remember(("job", job_id), version, found,
                                 lambda: _finished_view(state, job_id), stable=True)  # fmt: skip
            replayable(request, stable=True)
    else:
        replayable(request, stable=True)  # only finished views are kept
    return Response(found, media_type="application/json")


@router.delete(
    "/{job_id}",
    response_model=JobOut,
    responses={**NOT_FOUND, **UNAUTHORIZED},
    dependencies=[Authorized],
)
def cancel_job(job_id: str, state: StateDep) -> JobOut:
    """Cancel: a queued job never starts; a running one stops soon (an optimisation at its
    next cell, a single run's result is discarded). A finished job is left as it is."""
    if state.runner.cancel(job_id) is None:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no job {job_id!r}")
    return job_view(state, job_id)


async def _events(state: AppState, job_id: str) -> AsyncIterator[str]:
    last: tuple[Any, ...] | None = None
    while True:
        view = await anyio.to_thread.run_sync(job_view, state, job_id)
        now = (view.status, view.phase, round(view.progress, 4))
        if now != last:
            last = now
            data = {
                "id": view.id,
                "status": view.status,
                "phase": view.phase,
                "progress": view.progress,
                "error": view.error,
            }
            yield f"event: progress\ndata: {json.dumps(data)}\n\n"
        if view.status in ("succeeded", "failed", "cancelled"):
            yield f"event: end\ndata: {json.dumps({'id': view.id, 'status': view.status})}\n\n"
            return
        await asyncio.sleep(SSE_POLL_S)


@router.get(
    "/{job_id}/events",
    responses={
        200: {"content": {"text/event-stream": {}}, "description": "`progress` events, then `end`"},
        **NOT_FOUND,
    },
    response_class=StreamingResponse,
)
def job_events(job_id: str, state: StateDep) -> StreamingResponse:
    """Progress as Server-Sent Events: `progress` on every change, `end` when finished."""
    job_view(state, job_id)  # 404 before the stream starts
    return StreamingResponse(
        _events(state, job_id),
        media_type="text/event-stream",
        headers={"Cache-Control": "no-cache"},
    )
