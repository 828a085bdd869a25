"""A run opened in Lichtblick: alone, or with the measurement it was fitted to (an overlay).

``GET /v1/runs/{id}/viewer`` and ``GET /v1/runs/{id}/overlay`` answer 307 to the viewer's
URL, ``<viewer>?ds=remote-file&ds.url=<archive>[&ds.url=<measurement>]&layoutUrl=<layout>``.
The viewer is the build the service ships (``/viewer/``, the default of
``STICKSLIP_VIEWER_URL``) or another one; the archive and layout URLs are made absolute
(the viewer reads them with ``new URL()``) from the host the browser itself asked, so the
redirect works under whatever name the service is reached by, and the run's JSON, which
names only these paths, stays the same for every client (it is cached and replayed).

The overlay: Lichtblick opens repeated ``ds.url`` files as one source, merging topics by
name. A calibration's run (the best fit) is opened with its measurement, cut to the window
it was fitted on (a hindcast's with the record window it replayed: its kind's reader,
:mod:`service.jobs.work.measured_window`), as a second archive on ``/measured/*`` topics
(:mod:`service.measured.overlay`), with a layout that plots each measured series against
the simulated one (:func:`service.archive.layout.overlay_layout`). The measurement starts
at the run's warm-up (``warmup_s``): the simulated time the calibration compared it with.
That archive is made from the job's stored measurement on first use and kept in
``<data_dir>/measured/`` (removed with its run by ``DELETE /v1/runs/{id}``).

A run archived faster than the viewer plots (a topic above its 60 Hz: a hindcast at
200 Hz) is opened from its display copy (:mod:`service.archive.display_copy`, in bins with
an envelope, made on first use), ``/v1/runs/{id}/display-{id}.mcap``, with a layout that
draws each simulated series' envelope; the run's archive itself stays at its rate.
"""

from __future__ import annotations

import json
import threading
from pathlib import Path
from typing import Annotated, Any
from urllib.parse import urlencode

from fastapi import APIRouter, HTTPException, Request, status
from fastapi.responses import FileResponse, RedirectResponse, Response

from simcore.results.figures import measured_figures

from ...archive.display_copy import ensure_display_copy, enveloped_layout, over_limit
from ...archive.layout import overlay_layout
from ...archive.writer import save_archive_bytes
from ...config import Settings
from ...db import jobs_table
from ...jobs.coordinate.kinds import measured_in_own_archive, measured_reader
from ...measured.archive import measured_run
from ...measured.overlay import overlay_archive, overlay_paths
from ...schemas.errors import NOT_FOUND
from ..deps import StateDep
from ..file_response import file_or_not_modified
from ..run_links import measured_file, measured_url, overlay_layout_url
from ..state import AppState
from .runs import (
    _IF_NONE_MATCH,
    _MCAP_RESPONSES,
    _RANGE_HEADER,
    _run,
    _same_run,
    _stored_string,
    archive_file,
    archive_url,
    estimate_layout_of,
    get_run_layout,
    layout_url,
)

router = APIRouter(prefix="/v1/runs", tags=["runs"])

_REDIRECT: dict[int | str, dict[str, Any]] = {
    307: {"description": "to the viewer, with the URLs of the files it opens"}
}
_making = threading.Lock()  # one measurement archive made at a time (the viewer asks at once)


def viewer_location(request: Request, settings: Settings, files: list[str], layout: str) -> str:
    """The viewer's URL opening ``files`` (paths on this service) with ``layout``."""
    base = str(request.base_url)  # with the root path, ends in "/"

    def absolute(url: str) -> str:
        return base + url.lstrip("/") if url.startswith("/") else url

    viewer = absolute(settings.viewer_url)
    query = urlencode([("ds", "remote-file"), *(("ds.url", absolute(f)) for f in files),
                       ("layoutUrl", absolute(layout))])  # fmt: skip
    return f"{viewer}{'&' if '?' in viewer else '?'}{query}"


def display_url(run_id: str) -> str:
    """The run's display copy: a path ending in ``.mcap``, named unlike ``run-<id>.mcap``."""
    return f"/v1/runs/{run_id}/display-{run_id}.mcap"


def display_layout_url(run_id: str) -> str:
    """The display copy's layout: the viewer imports it as ``display-<id>``."""
    return f"/v1/runs/{run_id}/display-{run_id}.json"


def shown_archive(state: AppState, row: dict[str, Any]) -> tuple[Path, bool]:
    """The archive the viewer is handed: the run's, or its display copy (made now) when a
    topic of it is above the viewer's limit; and whether it is the copy."""
    archive = archive_file(state, row)  # 404 when it has none
    if not over_limit(archive):
        return archive, False
    return ensure_display_copy(archive, state.settings.data_dir, row["id"]), True


def is_estimate(state: AppState, row: dict[str, Any]) -> bool:
    return bool(row["archive_path"]) and measured_in_own_archive(
        jobs_table.job_kind(state.db, row["job_id"])
    )


def has_measurement(state: AppState, row: dict[str, Any]) -> bool:
    return bool(row["archive_path"]) and jobs_table.has_measurement(state.db, row["job_id"])


def measured_files(state: AppState, row: dict[str, Any]) -> tuple[Path, dict[str, str]]:
    """The run's measurement archive and the message path of each quantity measured, made
    from its job's stored measurement the first time they are asked for.

    Raises:
        HTTPException: 404, the run has no measurement (not a calibration's, no archive).
    """
    if not has_measurement(state, row):
        raise HTTPException(
            status.HTTP_404_NOT_FOUND,
            f"run {row['id']} has no measurement: only a calibration's run (fitted to one)"
            " and a hindcast's (driven by one) have one",
        )
    mcap = measured_file(state.settings.data_dir, row["id"], ".mcap")
    paths_file = measured_file(state.settings.data_dir, row["id"], ".json")
    with _making:
        if not (mcap.is_file() and paths_file.is_file()):
            job = jobs_table.get_job(state.db, row["job_id"])
            assert job is not None  # a run's job is removed only with its runs
            reader = measured_reader(job["kind"])
            assert reader is not None  # has_measurement: only a kind with a reader has one
            window = reader(job["spec"])
            series = window.series
            figures = measured_figures(series, stick_threshold_rad_s=window.stick_threshold_rad_s)
            run = measured_run(series, figures)
            start_ns = int(job["epoch_ns"]) + round(window.warmup_s * 1e9)
            data = overlay_archive(run, run_id=row["id"], epoch_ns=start_ns)
            mcap.parent.mkdir(parents=True, exist_ok=True)
            save_archive_bytes(data, mcap.parent, run_id=row["id"])
            paths_file.write_text(json.dumps(overlay_paths(run)), encoding="utf-8")
    return mcap, json.loads(paths_file.read_text(encoding="utf-8"))


@router.get("/{run_id}/viewer", status_code=307, response_class=RedirectResponse,
            responses={**_REDIRECT, **NOT_FOUND})  # fmt: skip
def open_in_viewer(run_id: str, request: Request, state: StateDep) -> RedirectResponse:
    """Open the run in Lichtblick with its layout (307 to the viewer); a run archived above
    the viewer's 60 Hz from its display copy, in bins with an envelope."""
    _, copy = shown_archive(state, _run(state, run_id))
    files, layout = ([display_url(run_id)], display_layout_url(run_id)) if copy else (
        [archive_url(run_id)], layout_url(run_id))  # fmt: skip
    return RedirectResponse(viewer_location(request, state.settings, files, layout), 307)


@router.get("/{run_id}/overlay", status_code=307, response_class=RedirectResponse,
            responses={**_REDIRECT, **NOT_FOUND})  # fmt: skip
def open_overlay(run_id: str, request: Request, state: StateDep) -> RedirectResponse:
    """Open a calibration's or a hindcast's run with its measurement in Lichtblick, each
    measured series plotted against the simulated one; an estimate's run (its archive holds
    the measurement) with the estimate, its band and the measured signals on the same axes
    (307 to the viewer)."""
    row = _run(state, run_id)
    _, copy = shown_archive(state, row)
    shown = display_url(run_id) if copy else archive_url(run_id)
    if is_estimate(state, row):
        return RedirectResponse(viewer_location(request, state.settings, [shown],
                                                overlay_layout_url(run_id)), 307)  # fmt: skip
    measured_files(state, row)  # made now: the viewer's first reads find it
    files = [shown, measured_url(run_id)]
    return RedirectResponse(
        viewer_location(request, state.settings, files, overlay_layout_url(run_id)), 307
    )


@router.head("/{run_id}/measured-{name_id}.mcap", response_class=FileResponse,
             responses=_MCAP_RESPONSES, operation_id="head_run_measured_mcap")  # fmt: skip
@router.get("/{run_id}/measured-{name_id}.mcap", response_class=FileResponse,
            responses=_MCAP_RESPONSES)  # fmt: skip
def get_measured_mcap(
    run_id: str,
    name_id: str,
    request: Request,
    state: StateDep,
    byte_range: Annotated[str | None, _RANGE_HEADER] = None,
    if_none_match: Annotated[str | None, _IF_NONE_MATCH] = None,
) -> Response:
    """A calibration's or a hindcast's run: the measurement it was compared with, as an MCAP archive on
    `/measured/string` and `/measured/events`, its time 0 at the run's warm-up (`HEAD`,
    `ETag`, `Range` as the run's archive)."""
    _same_run(run_id, name_id)
    path, _ = measured_files(state, _run(state, run_id))
    return file_or_not_modified(path, request.headers, media_type="application/octet-stream",
                                filename=f"measured-{run_id}.mcap")  # fmt: skip


@router.get("/{run_id}/overlay-{name_id}.json", responses=NOT_FOUND)
def get_overlay_layout(run_id: str, name_id: str, state: StateDep) -> dict[str, Any]:
    """The overlay's Lichtblick layout: each measured series against the simulated one."""
    _same_run(run_id, name_id)
    row = _run(state, run_id)
    if is_estimate(state, row):
        return estimate_layout_of(row)
    _, paths = measured_files(state, row)
    layout = overlay_layout(_stored_string(row["string_spec"]), paths,
                            rop=row["formation_spec"].get("rop") is not None)  # fmt: skip
    return enveloped_layout(layout) if over_limit(archive_file(state, row)) else layout


@router.head("/{run_id}/display-{name_id}.mcap", response_class=FileResponse,
             responses=_MCAP_RESPONSES, operation_id="head_run_display_mcap")  # fmt: skip
@router.get("/{run_id}/display-{name_id}.mcap", response_class=FileResponse,
            responses=_MCAP_RESPONSES)  # fmt: skip
def get_display_mcap(
    run_id: str,
    name_id: str,
    request: Request,
    state: StateDep,
    byte_range: Annotated[str | None, _RANGE_HEADER] = None,
    if_none_match: Annotated[str | None, _IF_NONE_MATCH] = None,
) -> Response:
    """The archive the viewer opens for the run: its display copy (50 Hz bins with an
    envelope) when a topic of the run's archive is above the viewer's 60 Hz, else the
    archive itself (`HEAD`, `ETag`, `Range` as the run's archive)."""
    _same_run(run_id, name_id)
    path, _ = shown_archive(state, _run(state, run_id))
    return file_or_not_modified(path, request.headers, media_type="application/octet-stream",
                                filename=f"display-{run_id}.mcap")  # fmt: skip


@router.get("/{run_id}/display-{name_id}.json", responses=NOT_FOUND)
def get_display_layout(run_id: str, name_id: str, state: StateDep) -> dict[str, Any]:
    """The layout of the run's display copy: the run's, each simulated series with its
    envelope (its lowest and highest per bin) when the copy is in bins."""
    _same_run(run_id, name_id)
    layout = get_run_layout(run_id, state)
    _, copy = shown_archive(state, _run(state, run_id))
    return enveloped_layout(layout) if copy else layout
