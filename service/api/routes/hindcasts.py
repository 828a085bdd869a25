"""POST /v1/simulations/hindcast: a simulation driven by an uploaded record's inputs.

The body is the record's file, sent as to ``POST /v1/measurements/figures`` (its
Content-Type or ``format``; ``map``, ``window``, ``header``); the model and the run's
options are query parameters, checked by :class:`service.schemas.hindcast.HindcastRequest`
like every body. Before anything is queued the file is read in the upload pool (a process
capped in memory and time: a file over a limit is a 413 naming it), the window closed to
the span read, the record checked to hold an input the model can take, and the run's cost
checked against the server's budgets: the job that is queued is bounded before it runs.
"""

from __future__ import annotations

import base64
import json
from typing import Annotated, Any, Literal

from fastapi import APIRouter, Query, Request, Response, status
from fastapi.exceptions import RequestValidationError
from pydantic import ValidationError
from starlette.concurrency import run_in_threadpool

from simcore.spec.model_plain import case_from_model
from simcore.studies.calibrate_hindcast import hindcast_case

from ...advice import case_warnings
from ...measured import parse_map
from ...schemas.errors import MUTATING, TOO_LARGE
from ...schemas.hindcast import HindcastRequest
from ...schemas.jobs import JobAccepted
from ...schemas.measurements import Format
from ..deps import Authorized, StateDep
from ..middleware import UPLOAD_TYPES
from ._submit import IdempotencyKey, submit
from .measurements import BODY

router = APIRouter(prefix="/v1/simulations", tags=["simulations"], dependencies=[Authorized])

FIELDS = HindcastRequest.model_fields
# where a field of the stored request came from in this route's query (or its body)
QUERY_OF: dict[tuple[Any, ...], str] = {("measurement", "data_base64"): "body", ("measurement", "map"): "map",
            ("measurement", "format"): "format", ("measurement", "header"): "header",
            ("measurement", "sample_hz"): "input_sample_hz"}  # fmt: skip


def _invalid(where: str, msg: str) -> RequestValidationError:
    return RequestValidationError([{"loc": ("query", where), "type": "value_error", "msg": msg}])


def _as_query(exc: ValidationError) -> RequestValidationError:
    errors = []
    for e in exc.errors():
        loc = tuple(e.get("loc", ()))
        named = QUERY_OF.get(loc[:2]) if len(loc) >= 2 else None
        where: tuple[Any, ...] = (
            ("body",) if named == "body" else ("query", named) if named else ("query", *loc)
        )
        errors.append({**e, "loc": where})
    return RequestValidationError(errors)


@router.post(
    "/hindcast",
    status_code=status.HTTP_202_ACCEPTED,
    response_model=JobAccepted,
    responses={**MUTATING, **TOO_LARGE},
    openapi_extra=BODY,
)
async def create_hindcast(
    request: Request,
    state: StateDep,
    response: Response,
    model: Annotated[
        str,
        Query(
            max_length=100_000, description="the model as JSON: " + str(FIELDS["model"].description)
        ),
    ],  # fmt: skip
    map: Annotated[  # noqa: A002
        list[str] | None,
        Query(
            description="signal=column:unit, repeatable (as `stickslip measure --map`); "
            "none for an MCAP archive of ours"
        ),
    ] = None,  # fmt: skip
    window: Annotated[str | None, Query(description=FIELDS["window"].description)] = None,
    warmup_s: Annotated[float, Query(description=FIELDS["warmup_s"].description)] = FIELDS[
        "warmup_s"
    ].default,
    sample_hz: Annotated[float, Query(description=FIELDS["sample_hz"].description)] = FIELDS[
        "sample_hz"
    ].default,
    stick_threshold_rpm: Annotated[
        float | None, Query(description=FIELDS["stick_threshold_rpm"].description)
    ] = None,
    method: Annotated[Literal["kernel", "reference"] | None, Query()] = None,
    input_sample_hz: Annotated[
        float | None, Query(description="the record's rate [Hz], when it has no time column")
    ] = None,
    header: Annotated[bool | None, Query(description="CSV: a header row (default: detect)")] = None,
    format: Annotated[  # noqa: A002
        Format | None,
        Query(description="the file's type (default: the one its Content-Type says)"),
    ] = None,
    idempotency_key: IdempotencyKey = None,
) -> JobAccepted:
    """Queue a simulation of ``model`` driven by the uploaded record's WOB and (with an
    ``imposed_speed`` drive) its top speed over ``window``, after ``warmup_s`` with them
    held. The job's result is a simulation's plus ``hindcast``: what was replayed, the fit's
    figures (measured, spread, simulated, error in spreads, the bit speed's waveform
    correlation) and verdict, and the record's channels on the run's clock
    (``measured_series``). Its run's ``overlay_viewer_url`` opens run and record together."""
    kind = request.headers.get("content-type", "").split(";")[0].strip().lower()
    file_format = format or UPLOAD_TYPES.get(kind)
    if file_format is None:
        raise _invalid("format", "required with Content-Type " + (kind or "none")
                       + " (csv, las, parquet, mat or mcap)")  # fmt: skip
    entries = list(map or [])
    parse_map(entries, sample_hz=input_sample_hz)  # a bad map is a 422 before the body is read
    try:
        plain_model = json.loads(model)
    except ValueError as exc:
        raise _invalid("model", f"not valid JSON: {exc}") from None
    body = await request.body()
    spec: dict[str, Any] = {
        "model": plain_model, "window": window, "warmup_s": warmup_s, "sample_hz": sample_hz,
        "stick_threshold_rpm": stick_threshold_rpm, "method": method,
        "measurement": {"format": file_format, "map": entries, "sample_hz": input_sample_hz,
                        "header": header, "data_base64": base64.b64encode(body).decode()},
    }  # fmt: skip
    try:
        req = HindcastRequest.model_validate(spec)
    except ValidationError as exc:
        raise _as_query(exc) from None
    # read now, capped: over a limit a 413, unreadable a 422, naming it; the job reads the
    # same bytes again under the same limits
    m = req.measurement
    series = await run_in_threadpool(
        state.uploads.read, body, f"upload.{file_format}", map=tuple(entries),
        sample_hz=m.sample_hz, header=m.header,
        window=_window(req), drop_empty=not entries,
    )  # fmt: skip
    # closed to the span read: the job's cost (and its archive's size) known now
    closed = f"{float(series.t_s[0])!r}:{float(series.t_s[-1])!r}"
    try:
        req = HindcastRequest.model_validate({**spec, "window": closed})
    except ValidationError as exc:
        raise _as_query(exc) from None
    template = case_from_model(req.model, 1.0)  # a ParameterError is a 422 here
    case = hindcast_case(template, series, warmup_s=req.warmup_s)  # no input it takes: 422
    return submit(state, req, idempotency_key, response, case_warnings(case))


def _window(req: HindcastRequest) -> tuple[float | None, float | None]:
    from ...measured.options import parse_window

    return parse_window(req.window)
