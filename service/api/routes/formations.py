"""GET /v1/formations and GET /v1/formations/{name}/recommendation."""

from __future__ import annotations

import json
from typing import Annotated, Any, Literal

from fastapi import APIRouter, HTTPException, Query, Request, status

from simcore import presets
from simcore.spec.case import MAX_WOB_N
from simcore.spec.drive import MAX_DRIVE_TORQUE_NM
from simcore.spec.presets import case_study_of
from simcore.studies.selection import STRATEGIES, StrategyName

from ...db import formations_table
from ...recommend import AmbiguousString, NoneQualifies, count_points, recommend
from ...schemas.errors import AMBIGUOUS, INVALID, NOT_FOUND
from ...schemas.formations import (
    FormationList,
    FormationOut,
    RecommendationOut,
    RecommendationsOut,
    StrategyAnswer,
)
from ..deps import CacheDep, DbDep
from ..replay import replayable

router = APIRouter(prefix="/v1/formations", tags=["formations"])


@router.get("", response_model=FormationList)
async def list_formations(db: DbDep, cache: CacheDep) -> FormationList:
    """The presets and every custom formation seen in an accepted job."""
    formations = await cache.aget("formations", lambda: formations_table.formations(db))
    seen = {r["name"]: dict(r) for r in formations}
    out = []
    for name in presets.FORMATIONS:
        spec = presets.formation_preset(name).to_dict()
        r = seen.pop(name, {"n_runs": 0, "n_cells": 0})
        counts = {"n_runs": r["n_runs"], "n_cells": r["n_cells"]}
        out.append(FormationOut.model_validate({"custom": False, **counts, **spec}))
    for r in seen.values():
        counts = {"n_runs": r["n_runs"], "n_cells": r["n_cells"]}
        out.append(FormationOut.model_validate({"custom": True, **counts, **r["spec"]}))
    return FormationList(formations=out)


def what_to_run(name: str) -> str:
    study = case_study_of(name)  # the paper's grid (Wang et al. 2023, Section 4)
    values, wobs = (
        (list(study.grid.values), list(study.grid.wobs_n))
        if study
        else ([4000.0, 6000.0, 8000.0, 10000.0], [93000.0, 80000.0, 70000.0])
    )
    body: dict[str, object] = {
        "formation": name,
        "torque_nm": values,
        "wob_n": wobs,
        "duration_s": 300,
    }
    if name not in presets.FORMATIONS:
        body["formation"] = {"name": name, "mu_c": "...", "mu_s": "...", "rop": "{...}"}
    return f"POST /v1/optimisations with {json.dumps(body)}"


@router.get(
    "/{name}/recommendation",
    response_model=RecommendationOut,
    responses={**NOT_FOUND, **AMBIGUOUS, **INVALID},
)
async def get_recommendation(
    name: str,
    request: Request,
    db: DbDep,
    cache: CacheDep,
    strategy: Annotated[StrategyName, Query()] = "min_change",
    string: Annotated[
        str | None,
        Query(
            description="the string: its name or content key (default: the only string with"
            " results, else the formation's default string)"
        ),
    ] = None,
    drive: Annotated[
        Literal["constant_torque", "speed_pi"] | None, Query(description="drive kind")
    ] = None,
    current_control: Annotated[
        float | None,
        Query(
            gt=0,
            le=MAX_DRIVE_TORQUE_NM,
            description="min_change: current torque [N m] or set speed [rad/s], on the grid",
        ),
    ] = None,
    current_wob_n: Annotated[
        float | None,
        Query(ge=0, le=MAX_WOB_N, description="min_change: current WOB [N], on the grid"),
    ] = None,
    target_rop_m_per_h: Annotated[
        float | None, Query(ge=0, le=1000, description="ROP floor [m/h]")
    ] = None,
    robust_only: Annotated[
        bool,
        Query(
            description="only points an optimisation found robust (the default, as in a job);"
            " false also admits points known only as smooth from rest (e.g. simulation runs)"
        ),
    ] = True,
) -> RecommendationOut:
    """The best parameters the stored results support; 404 says what to run when none do."""
    args = dict(strategy=strategy, string=string, drive_kind=drive,
                current_control=current_control, current_wob_n=current_wob_n,
                target_rop_m_per_h=target_rop_m_per_h, robust_only=robust_only)  # fmt: skip
    out = await answer(name, db, cache, args)
    replayable(request)
    return out


@router.get("/{name}/recommendations", response_model=RecommendationsOut, responses=NOT_FOUND)
async def get_recommendations(name: str, db: DbDep, cache: CacheDep) -> RecommendationsOut:
    """Every strategy's recommendation at once, each with the reason when there is none
    (200 either way: the dashboard's formations table asks this, not two 404-prone routes)."""
    rows = []
    for strategy in ("min_change", "max_rop", *sorted(set(STRATEGIES) - {"min_change", "max_rop"})):
        args = dict(strategy=strategy, string=None, drive_kind=None, current_control=None,
                    current_wob_n=None, target_rop_m_per_h=None, robust_only=True)  # fmt: skip
        try:
            rec, reason = await answer(name, db, cache, args), None
        except HTTPException as exc:
            if exc.status_code == status.HTTP_404_NOT_FOUND and "unknown formation" in str(
                exc.detail
            ):
                raise
            rec, reason = None, str(exc.detail)
        rows.append(StrategyAnswer(strategy=strategy, recommendation=rec, reason=reason))
    return RecommendationsOut(formation=name, strategies=rows)


async def answer(name: str, db: Any, cache: Any, args: dict[str, Any]) -> RecommendationOut:
    """service.recommend's answer for ``name``; HTTPException 404/409 saying why not."""
    robust_only, target_rop_m_per_h = args["robust_only"], args["target_rop_m_per_h"]
    formations = await cache.aget("formations", lambda: formations_table.formations(db))
    known = name in presets.FORMATIONS or any(r["name"] == name for r in formations)
    if not known:
        raise HTTPException(
            status.HTTP_404_NOT_FOUND, f"unknown formation {name!r}; see GET /v1/formations"
        )
    # service.recommend's answer, kept until the next results land (then recomputed at
    # once, service/api/cache.py); an exception is not kept
    try:
        rec = await cache.aget(("recommend", name, *args.items()),
                               lambda: recommend(db, name, **args))  # fmt: skip
    except AmbiguousString as exc:
        raise HTTPException(status.HTTP_409_CONFLICT, str(exc)) from None
    if isinstance(rec, NoneQualifies):
        # the margin's reason names its own remedy; the others get the route's options
        hint = (
            ""
            if "; try " in rec.reason
            else (
                ". Try a finer grid near the boundary, a smaller safety_margin, or robust_only=false"
            )
        )
        raise HTTPException(
            status.HTTP_404_NOT_FOUND,
            f"no stored result in formation {name!r} qualifies: {rec.reason}{hint}.",
        )
    if rec is None:
        n = await cache.aget(("count_points", name), lambda: count_points(db, name))
        raise HTTPException(
            status.HTTP_404_NOT_FOUND,
            f"no stored result in formation {name!r} qualifies ({n} operating points stored, none"
            f" smooth{' and robust' if robust_only else ''}"
            f"{' at the target ROP' if target_rop_m_per_h else ''} in the newest optimisation"
            f" of this formation and string with the current model; simulation runs are not"
            f" evidence). To get one, run {what_to_run(name)}.",
        )
    return RecommendationOut(**rec)
