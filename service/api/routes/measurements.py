"""POST /v1/measurements/figures: a measured run's stick-slip figures, computed at once."""

from __future__ import annotations

import tempfile
from pathlib import Path
from typing import Annotated, Any

from fastapi import APIRouter, Query, Request
from fastapi.exceptions import RequestValidationError
from starlette.concurrency import run_in_threadpool

from simcore.results.figures import MeasuredFigures, measured_figures
from simcore.results.threshold import STICK_THRESHOLD_RPM
from simcore.units import rpm_to_rad_s

from ...cli.measure_cmd import parse_window
from ...measured import parse_map, read_measured
from ...schemas.errors import INVALID, TOO_LARGE, UNAUTHORIZED
from ...schemas.measurements import Format, MeasuredFiguresOut
from ..deps import Authorized
from ..middleware import UPLOAD_TYPES

router = APIRouter(prefix="/v1/measurements", tags=["measurements"], dependencies=[Authorized])

BODY = {
    "requestBody": {
        "required": True,
        "description": "the measurement file's bytes (CSV, Parquet, MATLAB .mat or MCAP)",
        "content": {
            kind: {"schema": {"type": "string", "format": "binary"}} for kind in UPLOAD_TYPES
        },
    }
}


RESPONSES: dict[int | str, dict[str, Any]] = {
    code: doc for part in (UNAUTHORIZED, TOO_LARGE, INVALID) for code, doc in part.items()
}


@router.post(
    "/figures",
    response_model=MeasuredFiguresOut,
    responses=RESPONSES,
    openapi_extra=BODY,
)
async def measurement_figures(
    request: Request,
    map: Annotated[  # noqa: A002
        list[str],
        Query(description="signal=column:unit, repeatable (as `stickslip measure --map`)"),
    ],
    sample_hz: Annotated[float | None, Query(gt=0, le=1e7)] = None,
    window: Annotated[str | None, Query(description="A:B [s], either end may be empty")] = None,
    stick_threshold_rpm: Annotated[float, Query(ge=0, le=1000)] = STICK_THRESHOLD_RPM,
    header: Annotated[bool | None, Query(description="CSV: a header row (default: detect)")] = None,
    format: Annotated[  # noqa: A002
        Format | None,
        Query(description="the file's type (default: the one its Content-Type says)"),
    ] = None,
) -> MeasuredFiguresOut:
    """The figures of the uploaded measurement, by the definitions of a simulated run.

    Nothing is stored: the file is read from a temporary copy and the figures returned.
    """
    kind = request.headers.get("content-type", "").split(";")[0].strip().lower()
    file_format = format or UPLOAD_TYPES.get(kind)
    if file_format is None:
        raise RequestValidationError([{"loc": ("query", "format"), "type": "missing",
                                       "msg": "required with Content-Type " + (kind or "none")
                                       + " (csv, parquet, mat or mcap)"}])  # fmt: skip
    columns = parse_map(map, sample_hz=sample_hz)
    span = parse_window(window)
    body = await request.body()

    def figures() -> MeasuredFigures:  # file I/O and numpy: off the event loop
        with tempfile.TemporaryDirectory(prefix="stickslip-upload-") as tmp:
            path = Path(tmp) / f"upload.{file_format}"
            path.write_bytes(body)
            series = read_measured(path, columns, header=header).window(*span)
        return measured_figures(series, stick_threshold_rad_s=rpm_to_rad_s(stick_threshold_rpm))

    return MeasuredFiguresOut.model_validate((await run_in_threadpool(figures)).to_dict())
