"""Recommendations per formation and string: simcore's selection on the stored cells.

A recommendation is what :func:`simcore.select` answers for every stored optimisation cell
of the formation, of one string (by content: :meth:`simcore.DrillString.content_key`,
never by name alone), of the current model version (:func:`simcore.model_version`;
results of other versions are never used) and of the newest optimisation's drive kind:
the newest cell of each grid point, from whichever job computed it, so a small new grid
adds to what is known instead of replacing it. The boundary of each WOB is the newest
job's that bisected it. The newest job gives the request (template, limits, margin,
current point); the strategy, the current point, the target ROP and ``robust_only`` may be
overridden by the query. When no cell qualifies, the answer says why in simcore's words.

Standalone simulation runs are not evidence here: a run from rest cannot tell a robust
point from one of two coexisting outcomes, and simcore's strategies need the grid and the
boundary of an optimisation.
"""

from __future__ import annotations

from typing import Any

from simcore import (
    Boundary,
    Grid,
    OutputOptions,
    ParameterError,
    SelectionContext,
    SolverOptions,
    SweepCell,
    SweepResult,
    model_version,
    select,
)
from simcore.spec.presets import default_string_for, string_preset
from simcore.studies.selection import StrategyName, default_safety_margin

from .convert import optimisation_of
from .db import Database, loads
from .db import cells as cell_sql
from .schemas.optimisations import OptimisationRequest

Strategy = StrategyName


class AmbiguousString(Exception):
    """Several strings have results in the formation and none was named."""

    def __init__(self, formation: str, strings: list[dict[str, Any]]) -> None:
        self.strings = strings
        names = ", ".join(f"{s['string_name']} ({s['string_key']})" for s in strings)
        super().__init__(
            f"formation {formation!r} has results for several strings: {names};"
            " choose one with ?string=NAME or ?string=KEY"
        )


def strings_of(db: Database, formation: str, drive_kind: str | None = None) -> list[dict[str, Any]]:
    """The strings (key, name, number of cells) with current-model cells in a formation."""
    return cell_sql.strings(db, formation=formation, model=model_version(), kind=drive_kind)


def count_points(db: Database, formation: str) -> int:
    return sum(int(s["n_cells"]) for s in strings_of(db, formation))


def choose_string(
    db: Database, formation: str, string: str | None, drive_kind: str | None
) -> dict[str, Any] | None:
    """The string to recommend for: named (by key or name), the only one, or the default
    string of the formation (``wang2023_case_study`` for a case-study formation)."""
    found = strings_of(db, formation, drive_kind)
    if string is not None:
        hits = [s for s in found if string in (s["string_key"], s["string_name"])]
        if len(hits) > 1:
            raise AmbiguousString(formation, hits)
        return hits[0] if hits else None
    if len(found) <= 1:
        return found[0] if found else None
    default_key = string_preset(default_string_for(formation)).content_key()
    hits = [s for s in found if s["string_key"] == default_key]
    if hits:
        return hits[0]
    raise AmbiguousString(formation, found)


def recommend(
    db: Database,
    formation: str,
    *,
    strategy: Strategy,
    string: str | None = None,
    drive_kind: str | None = None,
    current_control: float | None = None,
    current_wob_n: float | None = None,
    target_rop_m_per_h: float | None = None,
    robust_only: bool = True,
) -> dict[str, Any] | NoneQualifies | None:
    """simcore's selection on every stored cell of the formation and string (the newest per
    grid point, of the newest optimisation's drive kind), or None when there is none, or
    :class:`NoneQualifies` with the reason when no cell qualifies.

    Raises:
        AmbiguousString: several strings have results and ``string`` does not pick one.
        ParameterError: a current point the stored drive cannot take.
    """
    chosen = choose_string(db, formation, string, drive_kind)
    if chosen is None:
        return None
    key = chosen["string_key"]
    params = {"formation": formation, "model": model_version(), "key": key, "kind": drive_kind}
    job = cell_sql.newest_job(db, params)
    if job is None:
        return None
    spec, result = loads(job["spec"]), loads(job["result"])
    request = optimisation_of(OptimisationRequest.model_validate(spec))
    stored = cell_sql.all_cells(db, {**params, "kind": request.template.drive.kind})
    cells, run_of, jobs_of = newest_per_point(stored)
    values = tuple(sorted({c.value for c in cells}))
    wobs = tuple(sorted({c.wob_n for c in cells}))
    ordered = sorted(cells, key=lambda c: (c.wob_n, c.value))
    swept = SweepResult(
        template=request.template,
        grid=Grid(values, wobs),
        cells=tuple(ordered),
        solver=SolverOptions(),
        output=OutputOptions(sample_hz=0.0),
    )
    boundary = Boundary.from_list(
        request.control,
        "robust" if request.robust_only else "rest",
        request.tolerance,
        newest_boundary(db, [job["id"], *(j for j in dict.fromkeys(jobs_of.values()))]),
    )
    current = _current(request, swept, result, current_control, current_wob_n)
    if current is None:
        return None
    ctx = SelectionContext(
        sweep=swept,
        current=current,
        target_rop_m_per_h=(
            target_rop_m_per_h if target_rop_m_per_h is not None else request.target_rop_m_per_h
        ),
        limits=request.limits,
        # the job's own margin if it set one, else the asked strategy's default (none for
        # paper) on the stored grid, by simcore's one rule as `optimise` keeps it
        safety_margin=(
            request.safety_margin
            if request.safety_margin is not None
            else default_safety_margin(values, strategy)
        ),
        boundary=boundary,
        robust_only=robust_only,
    )
    selection = select(strategy, ctx)
    rec = selection.recommendation
    if rec is None:
        return NoneQualifies(f"{selection.reason} (among {len(cells)} stored cells of"
                             f" {len(set(jobs_of.values()))} optimisations)")  # fmt: skip
    torque = rec.cell.control == "torque"
    run_id = run_of.get(rec.cell.key)
    return {
        "formation": formation,
        "string_name": chosen["string_name"],
        "string_key": key,
        "strategy": strategy,
        "drive_kind": request.template.drive.kind,
        "torque_nm": rec.cell.value if torque else None,
        "speed_rad_s": None if torque else rec.cell.value,
        "wob_n": rec.cell.wob_n,
        "rop_mean_m_per_h": rec.cell.rop_mean_m_per_h,
        "regime": "smooth",
        "change_grid_steps": rec.distance_grid_steps,
        "job_ids": [jobs_of[rec.cell.key]],
        "run_ids": [run_id] if run_id else [],
        "n_results": 1,
        "n_cells": 1,
        "n_simulation_runs": 0,
        "robust": rec.robust,
        "robust_only": robust_only,
        "basis": basis(rec.robust, jobs_of[rec.cell.key], len(cells), len(set(jobs_of.values()))),
        "model_version": model_version(),
        "recommendation": rec.to_dict(),
    }


def _current(
    request: Any,
    swept: SweepResult,
    result: dict[str, Any],
    control: float | None,
    wob_n: float | None,
) -> SweepCell | None:
    """The current point's cell: the query's point (on the grid), else the job's own."""
    if control is not None or wob_n is not None:
        value, wob = request.current_point
        point = (control if control is not None else value, wob_n if wob_n is not None else wob)
        try:
            return swept.cell(*point)
        except KeyError:
            raise ParameterError(
                "current_control/current_wob_n",
                list(point),
                f"a point of the stored grid ({swept.control_key} in {list(swept.values)},"
                f" wob_n in {list(swept.wobs_n)})",
            ) from None
    stored = result.get("current")
    if stored is not None:
        return SweepCell.from_dict(stored)
    try:
        return swept.cell(*request.current_point)
    except KeyError:
        return None


def newest_per_point(
    rows: list[dict[str, Any]],
) -> tuple[list[SweepCell], dict[tuple[float, float], str | None], dict[tuple[float, float], str]]:
    """The newest stored cell of each grid point (rows newest first), its run and its job."""
    cells: dict[tuple[float, float], SweepCell] = {}
    run_of: dict[tuple[float, float], str | None] = {}
    job_of: dict[tuple[float, float], str] = {}
    for r in rows:
        cell = SweepCell.from_dict(loads(r["cell"]))
        if cell.key in cells:
            continue
        cells[cell.key], run_of[cell.key], job_of[cell.key] = cell, r["run_id"], r["job_id"]
    return list(cells.values()), run_of, job_of


def newest_boundary(db: Database, job_ids: list[str]) -> list[dict[str, Any]]:
    """The boundary point of each WOB from the newest job that bisected it."""
    points: dict[float, dict[str, Any]] = {}
    for job_id in dict.fromkeys(job_ids):
        for p in (cell_sql.job_result(db, job_id) or {}).get("boundary") or []:
            points.setdefault(float(p["wob_n"]), p)
    return [points[w] for w in sorted(points)]


class NoneQualifies:
    """No stored cell qualifies; ``reason`` says why (simcore's selection's own words)."""

    def __init__(self, reason: str) -> None:
        self.reason = reason


def basis(robust: bool | None, job_id: str, n_cells: int = 1, n_jobs: int = 1) -> str:
    """Where a recommendation comes from, in words."""
    checked = {
        True: "robust: smooth from rest and after a stall, a stopped bit and a kick",
        False: "not robust: smooth from rest only, it may be bistable",
        None: "robustness not checked",
    }[robust]
    return (f"the cell of job {job_id} ({checked}), chosen among the newest stored cell of"
            f" each of {n_cells} grid points from {n_jobs} optimisations")  # fmt: skip
