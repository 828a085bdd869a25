"""The read side of the optimisations: GET /v1/optimisations and each one's stick-slip map.

The map is drawn from the job's stored result (boundary, recommendation, provenance) and
its stored cells; reading needs no token, as every GET.
"""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, HTTPException, Query, Response, status

from ...db import cells, jobs_table
from ...plots import MEDIA_TYPES, map_data, render_map
from ...schemas.errors import ErrorBody
from ...schemas.optimisation_list import OptimisationList, OptimisationSummary
from ..deps import StateDep
from ..state import AppState

router = APIRouter(prefix="/v1/optimisations", tags=["optimisations"])

MAP_RESPONSES: dict[int | str, dict[str, Any]] = {
    404: {"model": ErrorBody, "description": "No such optimisation job"},
    409: {"model": ErrorBody, "description": "The job has not succeeded (yet): no map"},
}


def _formation(spec: dict[str, Any]) -> str:
    f = spec.get("formation")
    return str(f.get("name", "?") if isinstance(f, dict) else f)


@router.get("", response_model=OptimisationList)
def list_optimisations(
    state: StateDep,
    limit: Annotated[int, Query(ge=1, le=1000)] = 50,
    offset: Annotated[int, Query(ge=0, le=10_000_000)] = 0,
) -> OptimisationList:
    """Optimisation jobs, newest first, with their progress and the URLs of their maps."""
    rows = jobs_table.list_jobs(state.db, kind="optimisation", limit=limit, offset=offset)
    out = []
    for r in rows:
        progress = r["progress"]
        if r["status"] == "running":
            progress = state.runner.progress(r["id"]) or progress
        out.append(
            OptimisationSummary(
                id=r["id"],
                status=r["status"],
                progress=min(max(float(progress), 0.0), 1.0),
                formation=_formation(r["spec"]),
                error=r["error"],
                map_svg_url=f"/v1/optimisations/{r['id']}/map.svg",
                map_png_url=f"/v1/optimisations/{r['id']}/map.png",
                created_at=r["created_at"],
                started_at=r["started_at"],
                finished_at=r["finished_at"],
            )  # fmt: skip
        )
    return OptimisationList(optimisations=out, limit=limit, offset=offset)


def _map(state: AppState, job_id: str, fmt: str) -> Response:
    job = jobs_table.get_job(state.db, job_id)
    if job is None or job["kind"] != "optimisation":
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no optimisation job {job_id!r}")
    if job["status"] != "succeeded":
        raise HTTPException(
            status.HTTP_409_CONFLICT,
            f"optimisation {job_id} is {job['status']}: its map is drawn once it has succeeded",
        )
    data = map_data(job["result"], cells.cells_of(state.db, job_id) or None)
    # a succeeded job's result never changes: caches may keep the picture
    return Response(render_map(data, fmt), media_type=MEDIA_TYPES[fmt],
                    headers={"Cache-Control": "public, max-age=86400"})  # fmt: skip


def _doc(fmt: str) -> dict[int | str, dict[str, Any]]:
    return {200: {"content": {MEDIA_TYPES[fmt]: {}}, "description": f"the map ({fmt})"},
            **MAP_RESPONSES}  # fmt: skip


@router.get("/{job_id}/map.svg", response_class=Response, responses=_doc("svg"))
def get_map_svg(job_id: str, state: StateDep) -> Response:
    """The stick-slip map as SVG: cells coloured by regime (stuck, stick-slip, bistable,
    smooth) with their ROP, the boundary, the current point and the recommendation; axes in
    kN m (or r/min) and kN. Cells are the groups `cell-<index>` in the result's order."""
    return _map(state, job_id, "svg")


@router.get("/{job_id}/map.png", response_class=Response, responses=_doc("png"))
def get_map_png(job_id: str, state: StateDep) -> Response:
    """The stick-slip map as PNG (the same picture as map.svg)."""
    return _map(state, job_id, "png")
