"""Exception handlers: malformed JSON is 400; any bad field is 422 naming it."""

from __future__ import annotations

import logging
import math
from typing import Any

import duckdb
from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse

from simcore import ParameterError

from ..db import formations_table, jobs_table
from ..jobs.coordinate.cost import OverBudget
from ..measured.limits import UploadTooLarge
from ..refused import Refused
from ..schemas.common import FieldError
from ..schemas.inputs import dotted, message, tag_loc
from ..storage_health import storage_cause

log = logging.getLogger("stickslip.api")


def _field(loc: Any) -> str:
    return dotted(p for p in loc if p != "body") or "body"


def invalid(errors: list[dict[str, Any]]) -> JSONResponse:
    first = errors[0]
    message = f"{_field(first['loc'])}: {first['msg']}"
    return JSONResponse({"detail": errors, "message": message}, status_code=422)


async def on_validation_error(request: Request, exc: RequestValidationError) -> JSONResponse:
    errors = list(exc.errors())
    for e in errors:
        if e.get("type") == "json_invalid":
            reason = (e.get("ctx") or {}).get("error", "could not be parsed")
            return JSONResponse({"detail": f"malformed JSON body: {reason}"}, status_code=400)
    root = _body_type(request)
    # the CLI's words (service.schemas.inputs.message): an unknown key with the field it
    # was probably meant to be, a bound with its unit
    clean = [{"loc": _loc(e), "msg": message(e, root) if e.get("loc", ("",))[0] == "body"
              else str(e.get("msg", "")), "type": str(e.get("type", "value_error"))}
             for e in errors]  # fmt: skip
    for e, c in zip(errors, clean, strict=True):
        value = e.get("input")
        if isinstance(value, float) and not math.isfinite(value):
            c["type"] = "finite_number"
    return invalid(clean)


def _body_type(request: Request) -> Any:
    """The route's body model (for the names near an unknown key), or None."""
    field = getattr(request.scope.get("route"), "body_field", None)
    return None if field is None else getattr(field.field_info, "annotation", None)


def _loc(error: dict[str, Any]) -> list[str | int]:
    loc = [p if isinstance(p, int) else str(p) for p in tag_loc(error)] or ["body"]
    cause = (error.get("ctx") or {}).get("error")
    if isinstance(cause, FieldError):  # a rule across fields: name the field it blames
        loc = [*loc, *cause.field.split(".")]
    return loc


async def on_parameter_error(request: Request, exc: ParameterError) -> JSONResponse:
    loc: list[str | int] = ["body", *exc.field.split(".")]
    return invalid([{"loc": loc, "msg": str(exc), "type": "parameter_error"}])


async def on_idempotency_conflict(
    request: Request, exc: jobs_table.IdempotencyConflict
) -> JSONResponse:
    return invalid(
        [
            {
                "loc": ["header", "Idempotency-Key"],
                "msg": "this Idempotency-Key was used with a different body; use a new key",
                "type": "idempotency_conflict",
            }
        ]
    )


async def on_formation_conflict(
    request: Request, exc: formations_table.FormationConflict
) -> JSONResponse:
    return invalid(
        [
            {
                "loc": ["body", "formation", "name"],
                "msg": f"formation name {exc} is a preset or was stored with other coefficients;"
                " choose another name",
                "type": "formation_conflict",
            }
        ]
    )


async def on_over_budget(request: Request, exc: OverBudget) -> JSONResponse:
    loc: list[str | int] = ["body", *exc.field.split(".")]
    return invalid([{"loc": loc, "msg": str(exc), "type": "over_budget"}])


async def on_upload_too_large(request: Request, exc: UploadTooLarge) -> JSONResponse:
    return JSONResponse({"detail": str(exc), "limit": exc.limit}, status_code=exc.status)


async def on_refused(request: Request, exc: Refused) -> JSONResponse:
    headers = {"Retry-After": str(exc.retry_after_s)} if exc.retry_after_s else None
    return JSONResponse({"detail": exc.detail}, status_code=exc.status, headers=headers)


STORAGE_RETRY_AFTER_S = 10


def storage_unavailable(cause: str) -> JSONResponse:
    return JSONResponse(
        {"detail": f"storage unavailable: {cause} under the server's data folder; nothing was"
                   " changed, try again later"},
        status_code=503,
        headers={"Retry-After": str(STORAGE_RETRY_AFTER_S)},
    )  # fmt: skip


async def on_storage_error(request: Request, exc: Exception) -> JSONResponse:
    """A database or file error: a 503 naming the cause when the storage failed (a full
    disk, a read-only folder), else a JSON 500 (the traceback goes to the log only)."""
    cause = storage_cause(exc)
    if cause is None:
        log.error("unexpected error on %s %s", request.method, request.url.path, exc_info=exc)
        return JSONResponse({"detail": "internal error; the server log has the details"},
                            status_code=500)  # fmt: skip
    request.app.state.stickslip.health.failed(cause, f"{request.method} {request.url.path}")
    return storage_unavailable(cause)


async def on_unexpected(request: Request, exc: Exception) -> JSONResponse:
    """Any other exception: a JSON 500 (Starlette's own is text/plain), the traceback to the
    log only: no input gets a traceback, a path or a repr back."""
    log.error("unexpected error on %s %s", request.method, request.url.path, exc_info=exc)
    return JSONResponse({"detail": "internal error; the server log has the details"},
                        status_code=500)  # fmt: skip


def install(app: FastAPI) -> None:
    app.add_exception_handler(Exception, on_unexpected)
    app.add_exception_handler(duckdb.Error, on_storage_error)
    app.add_exception_handler(OSError, on_storage_error)
    app.add_exception_handler(OverBudget, on_over_budget)  # type: ignore[arg-type]
    app.add_exception_handler(Refused, on_refused)  # type: ignore[arg-type]
    app.add_exception_handler(UploadTooLarge, on_upload_too_large)  # type: ignore[arg-type]
    app.add_exception_handler(RequestValidationError, on_validation_error)  # type: ignore[arg-type]
    app.add_exception_handler(ParameterError, on_parameter_error)  # type: ignore[arg-type]
    app.add_exception_handler(jobs_table.IdempotencyConflict, on_idempotency_conflict)  # type: ignore[arg-type]
    app.add_exception_handler(formations_table.FormationConflict, on_formation_conflict)  # type: ignore[arg-type]
