"""POST /v1/measurements/figures: a measured run's stick-slip figures, computed at once."""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, Query, Request
from starlette.concurrency import run_in_threadpool

from simcore.results.threshold import STICK_THRESHOLD_RPM
from simcore.units import rpm_to_rad_s

from ...cli.measure_cmd import parse_window
from ...measured import parse_map
from ...schemas.errors import FULL, INVALID, TOO_LARGE, UNAUTHORIZED
from ...schemas.measurements import Format, MeasuredFiguresOut
from ..deps import Authorized, StateDep

router = APIRouter(prefix="/v1/measurements", tags=["measurements"], dependencies=[Authorized])

BODY = {
    "requestBody": {
        "required": True,
        "description": "the measurement file's bytes (CSV, Parquet, MATLAB .mat or MCAP)",
        "content": {"application/octet-stream": {"schema": {"type": "string", "format": "binary"}}},
    }
}


RESPONSES: dict[int | str, dict[str, Any]] = {
    code: doc for part in (UNAUTHORIZED, TOO_LARGE, INVALID, FULL) for code, doc in part.items()
}


@router.post(
    "/figures",
    response_model=MeasuredFiguresOut,
    responses=RESPONSES,
    openapi_extra=BODY,
)
async def measurement_figures(
    request: Request,
    state: StateDep,
    format: Annotated[Format, Query(description="the file's type")],  # noqa: A002
    map: Annotated[  # noqa: A002
        list[str],
        Query(description="signal=column:unit, repeatable (as `stickslip measure --map`)"),
    ],
    sample_hz: Annotated[float | None, Query(gt=0, le=1e7)] = None,
    window: Annotated[str | None, Query(description="A:B [s], either end may be empty")] = None,
    stick_threshold_rpm: Annotated[float, Query(ge=0, le=1000)] = STICK_THRESHOLD_RPM,
    header: Annotated[bool | None, Query(description="CSV: a header row (default: detect)")] = None,
) -> MeasuredFiguresOut:
    """The figures of the uploaded measurement, by the definitions of a simulated run.

    Nothing is stored: the file is read from a temporary copy, in a process capped in memory
    and time, and the figures returned. A file that decodes to more than the upload limits
    (rows, columns, values, decoded bytes, memory, time) is answered 413 naming the limit.
    """
    parse_map(map, sample_hz=sample_hz)  # a bad map is a 422 before the body is read
    span = parse_window(window)
    body = await request.body()
    figures = await run_in_threadpool(
        state.uploads.read, body, f"upload.{format}", map=tuple(map), sample_hz=sample_hz,
        header=header, window=span, figures_at_rad_s=rpm_to_rad_s(stick_threshold_rpm),
    )  # fmt: skip
    return MeasuredFiguresOut.model_validate(figures)
