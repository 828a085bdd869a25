"""Recommendations per formation and string: simcore's selection on the stored cells.

A recommendation is what :func:`simcore.select` answers for the cells of a stored
optimisation: the newest succeeded optimisation job of the formation, of one string (by
content: :meth:`simcore.DrillString.content_key`, never by name alone) and of the current
model version (:func:`simcore.model_version`; results of other versions are never used).
Its cells, its bisected boundary and its request (template, grid, limits, margin, current
point) are read back from the database; the strategy, the current point, the target ROP
and ``robust_only`` may be overridden by the query. So the CLI, the optimisation job and
this route apply one rule (``simcore.studies.selection``) to the same cells and agree.

Standalone simulation runs are not evidence here: a run from rest cannot tell a robust
point from one of two coexisting outcomes, and simcore's strategies need the grid and the
boundary of an optimisation.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from simcore import (
    Boundary,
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
from simcore.studies.selection import StrategyName

from .db import Database, loads
from .jobs.optimisation_task import build_request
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


STRINGS = """
SELECT string_key, any_value(string_name) AS string_name, count(*) AS n_cells
FROM optimisation_cells
WHERE formation = $formation AND model_version = $model AND string_key IS NOT NULL
  AND ($kind IS NULL OR drive_kind = $kind)
GROUP BY string_key ORDER BY string_key
"""

# The id first, then its spec and result by key: selecting the JSON columns in the ranking
# query reads them for every candidate job (7.5 ms of 15 with 270 optimisations stored).
NEWEST_JOB = """
SELECT j.id, spec, result FROM jobs j WHERE j.id = (
    SELECT id FROM jobs
    WHERE kind = 'optimisation' AND status = 'succeeded' AND id IN (
        SELECT job_id FROM optimisation_cells
        WHERE formation = $formation AND model_version = $model AND string_key = $key
          AND ($kind IS NULL OR drive_kind = $kind)
    )
    ORDER BY finished_at DESC, id DESC LIMIT 1
)
"""


def strings_of(db: Database, formation: str, drive_kind: str | None = None) -> list[dict[str, Any]]:
    """The strings (key, name, number of cells) with current-model cells in a formation."""
    params = {"formation": formation, "model": model_version(), "kind": drive_kind}
    return db.rows(STRINGS, params)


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
) -> dict[str, Any] | None:
    """simcore's selection on the newest stored optimisation of the formation and string,
    or None when there is none or no cell qualifies.

    Raises:
        AmbiguousString: several strings have results and ``string`` does not pick one.
        ParameterError: a current point the stored drive cannot take.
    """
    chosen = choose_string(db, formation, string, drive_kind)
    if chosen is None:
        return None
    key = chosen["string_key"]
    params = {"formation": formation, "model": model_version(), "key": key, "kind": drive_kind}
    job = db.row(NEWEST_JOB, params)
    if job is None:
        return None
    spec, result = loads(job["spec"]), loads(job["result"])
    request = build_request(OptimisationRequest.model_validate(spec))
    rows = db.rows(
        "SELECT run_id, cell FROM optimisation_cells WHERE job_id = $job ORDER BY cell_index",
        {"job": job["id"]},
    )
    cells = [SweepCell.from_dict(loads(r["cell"])) for r in rows]
    run_of = {c.key: r["run_id"] for c, r in zip(cells, rows, strict=True)}
    swept = SweepResult(
        template=request.template,
        grid=request.grid,
        cells=tuple(cells),
        solver=SolverOptions(),
        output=OutputOptions(sample_hz=0.0),
    )
    boundary = Boundary.from_list(
        request.control,
        "robust" if request.robust_only else "rest",
        request.tolerance,
        result["boundary"],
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
        # the job's own margin if it set one, else the asked strategy's default (none for paper)
        safety_margin=replace(request, strategy=strategy).margin,
        boundary=boundary,
        robust_only=robust_only,
    )
    rec = select(strategy, ctx).recommendation
    if rec is None:
        return None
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
        "job_ids": [job["id"]],
        "run_ids": [run_id] if run_id else [],
        "n_results": 1,
        "n_cells": 1,
        "n_simulation_runs": 0,
        "robust": rec.robust,
        "robust_only": robust_only,
        "basis": basis(rec.robust, job["id"]),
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


def basis(robust: bool | None, job_id: str) -> str:
    """Where a recommendation comes from, in words."""
    checked = {
        True: "robust: smooth from rest and after a stall, a stopped bit and a kick",
        False: "not robust: smooth from rest only, it may be bistable",
        None: "robustness not checked",
    }[robust]
    return f"1 optimisation cell of job {job_id} ({checked})"
