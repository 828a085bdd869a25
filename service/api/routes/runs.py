"""GET /v1/runs, /v1/runs/{id}, its MCAP archive (HEAD, ETag, Range, CORS) and its viewer layout.

The archive and the layout are also served under names that end in ``.mcap`` and
``.json`` and carry the run's id, ``/v1/runs/{id}/run-{id}.mcap`` and
``/v1/runs/{id}/run-{id}.json``: Lichtblick picks its reader from the extension at the end
of the URL path, and names a layout imported by URL after the path's last segment (an
imported layout replaces one of the same name, so each run's gets its own).
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any, Literal

from fastapi import APIRouter, Header, HTTPException, Query, Request, status
from fastapi.responses import FileResponse, Response

from simcore import Bit, DrillString

from ...archive.layout import suggested_layout
from ...archive.writer import archive_filename
from ...db import jobs_table, runs_table
from ...jobs.coordinate.kinds import measured_in_own_archive
from ...jobs.coordinate.removal import remove_archives
from ...schemas.errors import NOT_FOUND, UNAUTHORIZED
from ...schemas.runs import RunDetail, RunList, RunOut
from ...streams.layout import stream_layout
from ..deps import Authorized, CacheDep, StateDep
from ..file_response import file_or_not_modified
from ..replay import replayable
from ..run_links import measured_url, overlay_path, remove_measured, viewer_path
from ..state import AppState

router = APIRouter(prefix="/v1/runs", tags=["runs"])


def _out(
    row: dict[str, Any], detail: bool = False, measured: bool = False, estimate: bool = False
) -> RunOut:
    """The run's resource; ``measured``: it has a measurement (a calibration's, a hindcast's);
    ``estimate``: its own archive holds what it is compared with. Both have an overlay."""
    fields = {k: row[k] for k in RunOut.model_fields if k in row}
    fields["settled_window_s"] = [row["settled_window_start_s"], row["settled_window_end_s"]]
    fields["string"] = row["string_name"]
    archived = bool(row["archive_path"])
    fields["mcap_url"] = archive_url(row["id"]) if archived else None
    fields["viewer_url"] = viewer_path(row["id"]) if archived else None
    if detail:
        overlay = archived and (measured or estimate)
        measured = archived and measured
        return RunDetail(**fields, result=row["result"], formation_spec=row["formation_spec"],
                         string_spec=row["string_spec"],
                         measured_mcap_url=measured_url(row["id"]) if measured else None,
                         overlay_viewer_url=overlay_path(row["id"]) if overlay else None)  # fmt: skip
    return RunOut(**fields)


def archive_url(run_id: str) -> str:
    """Path of a run's archive, ending in its file name (``run-<id>.mcap``)."""
    return f"/v1/runs/{run_id}/{archive_filename(run_id)}"


def layout_url(run_id: str) -> str:
    """Path of a run's layout: the viewer names the layout ``run-<id>`` after it."""
    return f"/v1/runs/{run_id}/{archive_filename(run_id).removesuffix('.mcap')}.json"


def _same_run(run_id: str, name_id: str) -> None:
    if name_id != run_id:
        raise HTTPException(
            status.HTTP_404_NOT_FOUND,
            f"run {run_id!r} has files run-{run_id}.*, not run-{name_id}.*",
        )


def _run(state: AppState, run_id: str) -> dict[str, Any]:
    row = runs_table.get_run(state.db, run_id)
    if row is None:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no run {run_id!r}")
    return row


def _json(body: bytes) -> Response:
    return Response(body, media_type="application/json")


@router.get("", response_model=RunList)
async def list_runs(
    request: Request,
    state: StateDep,
    cache: CacheDep,
    formation: Annotated[str | None, Query(max_length=64, description="formation name")] = None,
    regime: Annotated[Literal["stuck", "stick_slip", "smooth"] | None, Query()] = None,
    job: Annotated[str | None, Query(max_length=64, description="job id")] = None,
    kind: Annotated[Literal["simulation", "stream"] | None, Query()] = None,
    limit: Annotated[int, Query(ge=1, le=1000)] = 100,
    offset: Annotated[int, Query(ge=0, le=10_000_000)] = 0,
) -> Response:
    """Stored runs, oldest first, filtered by formation, regime, job or kind (``stream``: a
    live stream's, recorded when it closed)."""

    def page() -> bytes:
        rows = runs_table.list_runs(
            state.db, formation=formation, regime=regime, job_id=job, limit=limit, offset=offset,
            kind=kind,
        )  # fmt: skip
        return (
            RunList(runs=[_out(r) for r in rows], limit=limit, offset=offset)
            .model_dump_json()
            .encode()
        )

    # the same page is asked again and again between two jobs' results: kept, serialised
    found = await cache.aget(("runs", formation, regime, job, kind, limit, offset), page)
    replayable(request)
    return _json(found)


@router.delete(
    "/{run_id}",
    status_code=status.HTTP_204_NO_CONTENT,
    responses={**NOT_FOUND, **UNAUTHORIZED},
    dependencies=[Authorized],
)
def delete_run(run_id: str, state: StateDep) -> Response:
    """Delete a run and its archive (its optimisation cell keeps its summary)."""
    if runs_table.get_run(state.db, run_id) is None:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no run {run_id!r}")
    remove_archives(state.settings.data_dir, runs_table.delete_runs(state.db, run_id=run_id))
    remove_measured(state.settings.data_dir, run_id)
    return Response(status_code=status.HTTP_204_NO_CONTENT)


@router.get("/{run_id}", response_model=RunDetail, responses=NOT_FOUND)
async def get_run(run_id: str, request: Request, state: StateDep, cache: CacheDep) -> Response:
    """One run: every summary field, the operating point, what ran, and the CLI-shaped result."""

    def one() -> bytes | None:
        row = runs_table.get_run(state.db, run_id)
        if row is None:
            return None
        measured = jobs_table.has_measurement(state.db, row["job_id"])
        estimate = measured_in_own_archive(jobs_table.job_kind(state.db, row["job_id"]))
        return (
            _out(row, detail=True, measured=measured, estimate=estimate).model_dump_json().encode()
        )

    found = await cache.aget(("run", run_id), one, stable=True)
    if found is None:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no run {run_id!r}")
    replayable(request, stable=True)
    return _json(found)


def archive_file(state: AppState, row: dict[str, Any]) -> Path:
    if not row["archive_path"]:
        raise HTTPException(
            status.HTTP_404_NOT_FOUND,
            f"run {row['id']} was kept without series (sample_hz 0): no archive",
        )
    root = state.settings.data_dir.resolve()
    path = (root / row["archive_path"]).resolve()
    if root not in path.parents or not path.is_file():
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"archive of run {row['id']} is missing")
    return path


_MCAP_RESPONSES: dict[int | str, dict[str, Any]] = {
    200: {"content": {"application/octet-stream": {}}, "description": "the run's MCAP file"},
    206: {
        "content": {"application/octet-stream": {}, "multipart/byteranges": {}},
        "description": "the satisfiable part of the requested ranges (several:"
        " multipart/byteranges)",
    },
    304: {"description": "`If-None-Match` names the file's `ETag`: the client's copy is current"},
    416: {
        "content": {"text/plain": {}},
        "description": "no requested range overlaps the file (`Content-Range: bytes */SIZE`)",
    },
    **NOT_FOUND,
}
_RANGE_HEADER = Header(
    alias="Range",
    description="bytes=START-END, bytes=START-, bytes=-SUFFIX, or several, comma-separated;"
    " an invalid one (END below START), more than 16 ranges or over 1000 characters is"
    " ignored, ranges past the end are dropped",
)
_IF_NONE_MATCH = Header(alias="If-None-Match", max_length=1000,
                        description="the `ETag` of a copy the client has: 304 if current")  # fmt: skip


# HEAD (the size and validators without the bytes) is its own operation: one id per method
@router.head("/{run_id}/mcap", response_class=FileResponse, responses=_MCAP_RESPONSES,
             operation_id="head_run_mcap")  # fmt: skip
@router.get("/{run_id}/mcap", response_class=FileResponse, responses=_MCAP_RESPONSES)
def get_run_mcap(
    run_id: str,
    request: Request,
    state: StateDep,
    byte_range: Annotated[str | None, _RANGE_HEADER] = None,
    if_none_match: Annotated[str | None, _IF_NONE_MATCH] = None,
) -> Response:
    """The run's MCAP archive, with `HEAD`, `ETag`/`If-None-Match` (304), `Range` (206) and
    CORS, so viewers open it by URL.

    The `Range` and `If-None-Match` headers are read by the file response itself; they are
    declared so that clients (and schemathesis) know them. To open a run in Lichtblick by URL
    use `/v1/runs/{run_id}/run-{run_id}.mcap` (same bytes): it picks its reader from the
    extension."""
    path = archive_file(state, _run(state, run_id))
    return file_or_not_modified(path, request.headers, media_type="application/octet-stream",
                                filename=path.name)  # fmt: skip


@router.head("/{run_id}/run-{name_id}.mcap", response_class=FileResponse,
             responses=_MCAP_RESPONSES, operation_id="head_run_mcap_file")  # fmt: skip
@router.get("/{run_id}/run-{name_id}.mcap", response_class=FileResponse, responses=_MCAP_RESPONSES)
def get_run_mcap_file(
    run_id: str,
    name_id: str,
    request: Request,
    state: StateDep,
    byte_range: Annotated[str | None, _RANGE_HEADER] = None,
    if_none_match: Annotated[str | None, _IF_NONE_MATCH] = None,
) -> Response:
    """The run's MCAP archive under its file name (`name_id` is the run's id again), a
    path that ends in `.mcap` as a viewer opening a remote file requires."""
    _same_run(run_id, name_id)
    return get_run_mcap(run_id, request, state, byte_range, if_none_match)


@router.get("/{run_id}/layout", responses=NOT_FOUND)
def get_run_layout(run_id: str, state: StateDep) -> dict[str, Any]:
    """A suggested Lichtblick/Foxglove layout for this run: its string's elements at their
    depth scale, and an ROP plot only if its formation has an ROP model; an estimate's run:
    its estimate, band and measurement (:func:`estimate_layout_of`)."""
    row = _run(state, run_id)
    if row.get("kind") == "stream":  # a stream's archive has its own topics
        return stream_layout()
    if measured_in_own_archive(jobs_table.job_kind(state.db, row["job_id"])):
        return estimate_layout_of(row)
    return suggested_layout(_stored_string(row["string_spec"]),
                            rop=row["formation_spec"].get("rop") is not None)  # fmt: skip


def estimate_layout_of(row: dict[str, Any]) -> dict[str, Any]:
    """An estimate's run's layout: the measured signals are those its result compares."""
    from ...archive.display import binned
    from ...archive.estimate_archive import estimate_layout

    return estimate_layout([c["signal"] for c in row["result"].get("comparisons") or ()],
                           enveloped=binned(float(row["sample_hz"])))  # fmt: skip


def _stored_string(spec: dict[str, Any]) -> DrillString:
    """The run's string back from its stored ``DrillString.to_dict()``."""
    fields = dict(spec)
    bit = Bit(radius_m=fields.pop("bit_radius_m"),
              damping_nms_per_rad=fields.pop("bit_damping_nms_per_rad"))  # fmt: skip
    for key in ("inertia_kg_m2", "stiffness_nm_per_rad", "damping_nms_per_rad", "depth_m"):
        if fields.get(key) is not None:
            fields[key] = tuple(fields[key])
    return DrillString(**fields, bit=bit)


@router.get("/{run_id}/run-{name_id}.json", responses=NOT_FOUND)
def get_run_layout_file(run_id: str, name_id: str, state: StateDep) -> dict[str, Any]:
    """The run's layout under a name the viewer keeps (`layoutUrl=`): it names an imported
    layout after the URL's last segment, `run-{run_id}`."""
    _same_run(run_id, name_id)
    return get_run_layout(run_id, state)
