"""Liveness and readiness."""

from __future__ import annotations

from fastapi import APIRouter
from fastapi.responses import JSONResponse

from ...db.migrate import current_version, head_version
from ..deps import StateDep

router = APIRouter(tags=["health"])


@router.get("/healthz")
async def healthz() -> dict[str, str]:
    """The process answers."""
    return {"status": "ok"}


@router.get("/readyz", responses={503: {"description": "not ready (database or schema)"}})
def readyz(state: StateDep) -> JSONResponse:
    """The database answers, is at the head schema version, and the data folder takes
    writes (a small write probe, at most once a second)."""
    ok = state.db.ready()
    version = current_version(state.db) if ok else None
    head = head_version(state.settings.migrations_dir)
    storage = state.health.check()
    ready = ok and version == head and storage is None
    body = {"status": "ready" if ready else "not ready", "schema_version": version, "schema_head": head,
            "storage": storage or "ok", "executor": state.settings.executor}  # fmt: skip
    return JSONResponse(body, status_code=200 if ready else 503)
