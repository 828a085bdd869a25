"""Error bodies, documented on every route so that clients (and schemathesis) know them."""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel


class ErrorBody(BaseModel):
    detail: str


class LimitBody(BaseModel):
    detail: str
    limit: str | None = None  # an upload limit passed: the UploadLimits attribute


class FieldError(BaseModel):
    loc: list[str | int]
    msg: str
    type: str


class ValidationBody(BaseModel):
    detail: list[FieldError]
    message: str


Responses = dict[int | str, dict[str, Any]]  # what FastAPI's ``responses=`` takes


def _doc(model: type[BaseModel], text: str) -> dict[str, Any]:
    return {"model": model, "description": text}


BAD_JSON: Responses = {400: _doc(ErrorBody, "Malformed JSON body")}
UNAUTHORIZED: Responses = {
    401: _doc(ErrorBody, "Missing or wrong bearer token (when STICKSLIP_API_TOKEN is set)")
}
NOT_FOUND: Responses = {404: _doc(ErrorBody, "No such resource")}
AMBIGUOUS: Responses = {
    409: _doc(ErrorBody, "Several candidates (e.g. strings) fit; the message lists them")
}
TOO_LARGE: Responses = {
    413: _doc(LimitBody, "Request body, or the measurement it carries decoded, over a limit")
}
INVALID: Responses = {
    422: _doc(ValidationBody, "A field is out of its bound; `detail[].loc` names it")
}

UNSUPPORTED: Responses = {415: _doc(ErrorBody, "The body is not application/json")}
FULL: Responses = {
    503: _doc(ErrorBody, "Busy, the queue is full, or storage failed; see Retry-After"),
    507: _doc(ErrorBody, "The archive budget or the free-space floor is reached"),
}

MUTATING: Responses = {**BAD_JSON, **UNAUTHORIZED, **TOO_LARGE, **UNSUPPORTED, **INVALID, **FULL}
