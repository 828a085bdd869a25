"""POST /v1/measurements/figures: a measured log's figures, quality and activities, at once."""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, Query, Request
from fastapi.exceptions import RequestValidationError
from starlette.concurrency import run_in_threadpool

from simcore.results.activities import ActivityRules
from simcore.results.severity import DEFAULT_WINDOW_S
from simcore.results.threshold import STICK_THRESHOLD_RPM
from simcore.units import kn_to_n, n_to_kn, rad_s_to_rpm, rpm_to_rad_s

from ...measured import DEFAULT_NULLS, parse_map
from ...measured.options import parse_window
from ...measured.upload import MeasureOptions
from ...schemas.errors import FULL, INVALID, TOO_LARGE, UNAUTHORIZED
from ...schemas.measurements import Format, MeasurementOut
from ..deps import Authorized, StateDep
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
    code: doc for part in (UNAUTHORIZED, TOO_LARGE, INVALID, FULL) for code, doc in part.items()
}


@router.post(
    "/figures",
    response_model=MeasurementOut,
    responses=RESPONSES,
    openapi_extra=BODY,
)
async def measurement_figures(
    request: Request,
    state: StateDep,
    map: Annotated[  # noqa: A002
        list[str],
        Query(description="signal=column:unit, repeatable (as `stickslip measure --map`)"),
    ],
    sample_hz: Annotated[float | None, Query(gt=0, le=1e7)] = None,
    window: Annotated[str | None, Query(description="A:B [s], either end may be empty")] = None,
    stick_threshold_rpm: Annotated[
        float | None,
        Query(
            ge=0,
            le=1000,
            description="a fixed stick threshold [r/min]; default: 3 x the bit speed's noise"
            f" floor, at least {STICK_THRESHOLD_RPM:g} r/min",
        ),
    ] = None,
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

    Nothing is stored: the file is read from a temporary copy, in a process capped in memory
    and time, and the figures returned. A file that decodes to more than the upload limits
    (rows, columns, values, decoded bytes, memory, time) is answered 413 naming the limit.
    """
    kind = request.headers.get("content-type", "").split(";")[0].strip().lower()
    file_format = format or UPLOAD_TYPES.get(kind)
    if file_format is None:
        raise RequestValidationError([{"loc": ("query", "format"), "type": "missing",
                                       "msg": "required with Content-Type " + (kind or "none")
                                       + " (csv, las, parquet, mat or mcap)"}])  # fmt: skip
    parse_map(map, sample_hz=sample_hz)  # a bad map is a 422 before the body is read
    span = parse_window(window)
    rules = ActivityRules(
        rotating_rad_s=rpm_to_rad_s(rotating_rpm),
        on_bottom_wob_n=kn_to_n(on_bottom_wob_kn),
        min_duration_s=min_activity_s,
    )
    body = await request.body()
    # read in a process capped in memory and time; a file that decodes to more than the
    # upload limits is a 413 naming the limit
    measured = await run_in_threadpool(
        state.uploads.read, body, f"upload.{file_format}", map=tuple(map), sample_hz=sample_hz,
        header=header, window=span, nulls=DEFAULT_NULLS if null is None else tuple(null),
        measure=MeasureOptions(rules=rules, stick_threshold_rad_s=None if stick_threshold_rpm is None else rpm_to_rad_s(stick_threshold_rpm),
                               severity_window_s=severity_window_s),
    )  # fmt: skip
    return MeasurementOut.model_validate(measured)
