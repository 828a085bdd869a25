"""Recommendations per formation: SQL over the stored optimisation cells and simulation runs.

Points are grouped by operating point (drive kind, torque or set speed, WOB) across jobs.
Two kinds of evidence are stored, and they do not say the same thing:

* an optimisation cell (its archived run, if any, found through ``run_id``) was swept from
  rest and, when smooth, checked for robustness (smooth again after a stall, with the bit
  stopped and after a kick): ``robust`` is TRUE, FALSE, or NULL (not checked);
* a standalone simulation run started from rest once: it cannot tell a robust point from
  one of two coexisting outcomes, so its robustness is unknown (NULL).

With ``robust_only`` (the default, as in an optimisation job) a point qualifies when every
stored result of it (of the current model version, integrated successfully) rotates
smoothly, no result found it not robust and at least one optimisation cell found it
robust; so a stored job's own grid gives the job's own recommendation, and simulation runs
alone never qualify a point. Without it, a point qualifies when every result is smooth.
The answer says which kinds of result it rests on (``n_cells``, ``n_simulation_runs``,
``basis``).

A result that ended too soon to trust its regime (``settled`` FALSE: a stick-slip verdict
without a sustained cycle) says nothing about its point and is left out; one stored before
``settled`` was recorded (NULL) is kept, see ``migrations/0002_settled.sql``.

``max_rop``: the qualifying point of highest mean ROP. ``min_change``: the qualifying point
nearest to the current one, in grid steps (Euclidean, in units of the median spacing of the stored control values
and WOBs) as simcore.selection measures it; the current point is by default the paper's
starting point (the lowest control value at the highest WOB stored) and the target ROP by
default that point's stored ROP; ties go to the higher ROP.
"""

from __future__ import annotations

from typing import Any, Literal

import simcore

from .db import Database

Strategy = Literal["max_rop", "min_change"]

POINTS = """
WITH cells AS (
    SELECT c.job_id, r.id AS run_id, c.drive_kind, c.torque_nm, c.speed_rad_s, c.wob_n,
           c.regime, c.rop_mean_m_per_h, c.robust, TRUE AS is_cell
    FROM optimisation_cells c LEFT JOIN runs r ON r.id = c.run_id
    WHERE c.formation = $formation AND c.status = 'success' AND c.model_version = $model
      AND c.settled IS NOT FALSE
), simulations AS (
    SELECT job_id, id AS run_id, drive_kind, torque_nm, speed_rad_s, wob_n, regime,
           rop_mean_m_per_h, CAST(NULL AS BOOLEAN) AS robust, FALSE AS is_cell
    FROM runs r
    WHERE formation = $formation AND status = 'success' AND model_version = $model
      AND settled IS NOT FALSE
      AND NOT EXISTS (SELECT 1 FROM optimisation_cells c WHERE c.run_id = r.id)
), raw AS (
    SELECT * FROM cells UNION ALL SELECT * FROM simulations
), points AS (
    SELECT drive_kind,
           CASE WHEN drive_kind = 'constant_torque' THEN torque_nm ELSE speed_rad_s END AS control,
           wob_n,
           bool_and(regime = 'smooth') AND (NOT $robust_only OR (
               coalesce(bool_or(robust), FALSE) AND NOT coalesce(bool_or(NOT robust), FALSE)
           )) AS smooth,
           CASE WHEN coalesce(bool_or(NOT robust), FALSE) THEN FALSE
                WHEN coalesce(bool_or(robust), FALSE) THEN TRUE END AS robust,
           avg(rop_mean_m_per_h) AS rop_mean_m_per_h,
           list(DISTINCT job_id ORDER BY job_id) AS job_ids,
           list(run_id ORDER BY run_id) FILTER (WHERE run_id IS NOT NULL) AS run_ids,
           count(*) AS n,
           count(*) FILTER (WHERE is_cell) AS n_cells,
           count(*) FILTER (WHERE NOT is_cell) AS n_simulation_runs
    FROM raw GROUP BY ALL
)
"""


def count_points(db: Database, formation: str) -> int:
    row = db.row(
        POINTS + "SELECT count(*) AS n FROM points",
        {"formation": formation, "model": simcore.MODEL_VERSION, "robust_only": True},
    )
    return int(row["n"]) if row else 0


def recommend(
    db: Database,
    formation: str,
    *,
    strategy: Strategy,
    drive_kind: str | None = None,
    current_control: float | None = None,
    current_wob_n: float | None = None,
    target_rop_m_per_h: float | None = None,
    robust_only: bool = True,
) -> dict[str, Any] | None:
    """The qualifying point the strategy picks, or None when no stored point qualifies."""
    params: dict[str, Any] = {
        "formation": formation,
        "model": simcore.MODEL_VERSION,
        "robust_only": robust_only,
    }
    if drive_kind is None:
        kinds = db.rows(
            POINTS + "SELECT DISTINCT drive_kind FROM points ORDER BY drive_kind", params
        )
        if not kinds:
            return None
        drive_kind = kinds[0]["drive_kind"]  # constant_torque sorts first: the paper's drive
    params["kind"] = drive_kind
    params["target"] = target_rop_m_per_h
    if strategy == "max_rop":
        sql = (
            POINTS
            + """
        SELECT *, NULL AS change FROM points
        WHERE drive_kind = $kind AND smooth
          AND ($target IS NULL OR rop_mean_m_per_h >= $target)
        ORDER BY rop_mean_m_per_h DESC NULLS LAST, control, wob_n DESC LIMIT 1"""
        )
    else:
        params["c0"] = current_control
        params["w0"] = current_wob_n
        sql = (
            POINTS
            + """
        , kind_points AS (SELECT * FROM points WHERE drive_kind = $kind),
        origin AS (
            SELECT coalesce($c0, (SELECT min(control) FROM kind_points)) AS c0,
                   coalesce($w0, (SELECT max(wob_n) FROM kind_points)) AS w0
        ),
        steps AS (
            SELECT
              (SELECT median(d) FROM (SELECT control - lag(control) OVER (ORDER BY control) AS d
                                      FROM (SELECT DISTINCT control FROM kind_points))
               WHERE d > 0) AS dc,
              (SELECT median(d) FROM (SELECT wob_n - lag(wob_n) OVER (ORDER BY wob_n) AS d
                                      FROM (SELECT DISTINCT wob_n FROM kind_points))
               WHERE d > 0) AS dw
        ),
        target AS (
            SELECT coalesce($target, (SELECT p.rop_mean_m_per_h FROM kind_points p, origin o
                                      WHERE p.control = o.c0 AND p.wob_n = o.w0)) AS rop
        )
        SELECT p.*, round(sqrt(pow((p.control - o.c0) / coalesce(s.dc, greatest(o.c0, 1)), 2)
                               + pow((p.wob_n - o.w0) / coalesce(s.dw, greatest(o.w0, 1)), 2)), 9)
                    AS change
        FROM kind_points p, origin o, steps s, target t
        WHERE p.smooth AND (t.rop IS NULL OR p.rop_mean_m_per_h >= t.rop)
        ORDER BY change, rop_mean_m_per_h DESC NULLS LAST, control LIMIT 1"""
        )
    row = db.row(sql, params)
    if row is None:
        return None
    torque = row["drive_kind"] == "constant_torque"
    return {
        "formation": formation,
        "strategy": strategy,
        "drive_kind": row["drive_kind"],
        "torque_nm": row["control"] if torque else None,
        "speed_rad_s": None if torque else row["control"],
        "wob_n": row["wob_n"],
        "rop_mean_m_per_h": row["rop_mean_m_per_h"],
        "regime": "smooth",
        "change_grid_steps": row["change"],
        "job_ids": list(row["job_ids"]),
        "run_ids": list(row["run_ids"] or []),
        "n_results": int(row["n"]),
        "n_cells": int(row["n_cells"]),
        "n_simulation_runs": int(row["n_simulation_runs"]),
        "robust": row["robust"],
        "robust_only": robust_only,
        "basis": basis(int(row["n_cells"]), int(row["n_simulation_runs"]), row["robust"]),
        "model_version": simcore.MODEL_VERSION,
    }


def basis(n_cells: int, n_runs: int, robust: bool | None) -> str:
    """Where a recommendation comes from, in words."""
    parts = []
    if n_cells:
        checked = {
            True: "robust: smooth from rest and after a stall, a stopped bit and a kick",
            False: "not robust: smooth from rest only, it may be bistable",
            None: "robustness not checked",
        }[robust]
        parts.append(f"{n_cells} optimisation cell(s) ({checked})")
    if n_runs:
        parts.append(f"{n_runs} simulation run(s) from rest (robustness not checked)")
    return " and ".join(parts)
