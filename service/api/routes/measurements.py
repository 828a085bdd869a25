"""POST /v1/measurements/figures: a measured log's figures, quality and activities, at once."""

from __future__ import annotations

import tempfile
from pathlib import Path
from typing import Annotated, Any

from fastapi import APIRouter, Query, Request
from fastapi.exceptions import RequestValidationError
from starlette.concurrency import run_in_threadpool

from simcore.results.activities import ActivityRules
from simcore.results.severity import DEFAULT_WINDOW_S
from simcore.results.threshold import STICK_THRESHOLD_RPM
from simcore.units import kn_to_n, n_to_kn, rad_s_to_rpm, rpm_to_rad_s

from ...cli.measure_cmd import parse_window
from ...measured import DEFAULT_NULLS, parse_map
from ...measured.measure import measure_log, measurement_dict
from ...schemas.errors import INVALID, TOO_LARGE, UNAUTHORIZED
from ...schemas.measurements import Format, MeasurementOut
from ..deps import Authorized
from ..middleware import UPLOAD_TYPES

router = APIRouter(prefix="/v1/measurements", tags=["measurements"], dependencies=[Authorized])

BODY = {
    "requestBody": {
        "required": True,
        "description": "the measurement file's bytes (CSV, LAS, Parquet, MATLAB .mat or MCAP)",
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
    response_model=MeasurementOut,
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
    null: Annotated[
        list[float] | None,
        Query(description=f"values meaning 'no value' (default {list(DEFAULT_NULLS)})"),
    ] = None,
    severity_window_s: Annotated[float, Query(gt=0, le=3600)] = DEFAULT_WINDOW_S,
    rotating_rpm: Annotated[float, Query(ge=0, le=1000)] = rad_s_to_rpm(
        ActivityRules().rotating_rad_s
    ),
    on_bottom_wob_kn: Annotated[
        float, Query(ge=0, le=10_000, description="without depths: on bottom above this WOB")
    ] = n_to_kn(ActivityRules().on_bottom_wob_n),
    min_activity_s: Annotated[float, Query(ge=0, le=86400)] = ActivityRules().min_duration_s,
    format: Annotated[  # noqa: A002
        Format | None,
        Query(description="the file's type (default: the one its Content-Type says)"),
    ] = None,
) -> MeasurementOut:
    """The figures of the uploaded log (by the definitions of a simulated run), what reading
    it found (``quality``), the rig's activities with figures per drilling interval.

    Nothing is stored: the file is read from a temporary copy and the figures returned.
    """
    kind = request.headers.get("content-type", "").split(";")[0].strip().lower()
    file_format = format or UPLOAD_TYPES.get(kind)
    if file_format is None:
        raise RequestValidationError([{"loc": ("query", "format"), "type": "missing",
                                       "msg": "required with Content-Type " + (kind or "none")
                                       + " (csv, las, parquet, mat or mcap)"}])  # fmt: skip
    columns = parse_map(map, sample_hz=sample_hz)
    span = parse_window(window)
    rules = ActivityRules(
        rotating_rad_s=rpm_to_rad_s(rotating_rpm),
        on_bottom_wob_n=kn_to_n(on_bottom_wob_kn),
        min_duration_s=min_activity_s,
    )
    body = await request.body()

    def measured() -> dict[str, object]:  # file I/O and numpy: off the event loop
        with tempfile.TemporaryDirectory(prefix="stickslip-upload-") as tmp:
            path = Path(tmp) / f"upload.{file_format}"
            path.write_bytes(body)
            report, figures = measure_log(
                path,
                columns,
                header=header,
                window=span,
                nulls=DEFAULT_NULLS if null is None else tuple(null),
                rules=rules,
                stick_threshold_rad_s=rpm_to_rad_s(stick_threshold_rpm),
                severity_window_s=severity_window_s,
            )
        return measurement_dict(report, figures)

    return MeasurementOut.model_validate(await run_in_threadpool(measured))
