"""Dependencies injected into the routes (``Annotated[..., Depends(...)]``)."""

from __future__ import annotations

import hmac
from typing import Annotated

from fastapi import Depends, HTTPException, Request, status
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer

from ..config import Settings
from ..db import Database
from ..jobs.coordinate.runner import JobRunner
from .cache import ReadCache
from .state import AppState

_bearer = HTTPBearer(auto_error=False, description="STICKSLIP_API_TOKEN, when the server sets one")


# The dependencies are ``async``: FastAPI runs a plain ``def`` dependency in its thread
# pool, a thread hop per dependency per request for what is an attribute read.


async def get_state(request: Request) -> AppState:
    return request.app.state.stickslip


StateDep = Annotated[AppState, Depends(get_state)]


async def get_db(state: StateDep) -> Database:
    return state.db


async def get_runner(state: StateDep) -> JobRunner:
    return state.runner


async def get_settings(state: StateDep) -> Settings:
    return state.settings


async def get_cache(state: StateDep) -> ReadCache:
    return state.cache


DbDep = Annotated[Database, Depends(get_db)]
CacheDep = Annotated[ReadCache, Depends(get_cache)]
RunnerDep = Annotated[JobRunner, Depends(get_runner)]
SettingsDep = Annotated[Settings, Depends(get_settings)]


def token_ok(expected: str | None, authorization: str | None) -> bool:
    if expected is None:
        return True
    scheme, _, given = (authorization or "").partition(" ")
    return scheme.lower() == "bearer" and hmac.compare_digest(given.encode(), expected.encode())


async def require_token(
    settings: SettingsDep,
    credentials: Annotated[HTTPAuthorizationCredentials | None, Depends(_bearer)],
) -> None:
    """Every mutating request needs the bearer token when one is configured (also enforced
    by the middleware, before the body is read)."""
    header = f"Bearer {credentials.credentials}" if credentials else None
    if not token_ok(settings.api_token, header):
        raise HTTPException(
            status.HTTP_401_UNAUTHORIZED,
            "missing or wrong bearer token",
            {"WWW-Authenticate": "Bearer"},
        )


Authorized = Depends(require_token)
