"""SQL over the ``optimisation_cells`` table: an optimisation's cells written and read back
in its order, and what the recommendations draw from them (:mod:`service.recommend`): the
strings a formation has cells for, the newest job of a string, every current-model cell of
it, a job's result."""

from __future__ import annotations

from typing import Any

from .batch_insert import insert_many
from .database import Database, dumps, loads

CELL_COLUMNS = (
    "job_id", "cell_index", "run_id", "status", "formation", "drive_kind", "torque_nm", "speed_rad_s",
    "wob_n", "regime", "stick_slip", "robust", "rop_mean_m_per_h", "ssi", "settled", "model_version",
    "string_key", "string_name", "cell",
)  # fmt: skip


def insert_cells(conn: Any, cells: list[dict[str, Any]]) -> None:
    """Write a job's cells in the transaction ``conn`` (a cell already stored is kept)."""
    if cells:
        insert_many(conn, "optimisation_cells", CELL_COLUMNS,
                    [[dumps(c[k]) if k == "cell" else c[k] for k in CELL_COLUMNS]
                     for c in cells])  # fmt: skip


def cells_of(db: Database, job_id: str) -> list[dict[str, Any]]:
    """An optimisation's stored cells (``SweepCell.to_dict()`` each), in the sweep's order."""
    rows = db.rows(
        "SELECT cell FROM optimisation_cells WHERE job_id = ? ORDER BY cell_index", [job_id]
    )
    return [loads(r["cell"]) for r in rows]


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


# every current-model cell of the formation, string and drive kind, newest job first: a
# recommendation rests on all of them (the newest per grid point), not on one job's grid
ALL_CELLS = """
SELECT c.job_id, c.run_id, c.cell FROM optimisation_cells c JOIN jobs j ON j.id = c.job_id
WHERE c.formation = $formation AND c.model_version = $model AND c.string_key = $key
  AND c.drive_kind = $kind AND j.kind = 'optimisation' AND j.status = 'succeeded'
ORDER BY j.finished_at DESC, j.id DESC, c.cell_index
"""


def strings(db: Database, *, formation: str, model: str, kind: str | None) -> list[dict[str, Any]]:
    return db.rows(STRINGS, {"formation": formation, "model": model, "kind": kind})


def newest_job(db: Database, params: dict[str, Any]) -> dict[str, Any] | None:
    """The newest succeeded optimisation with cells of ``params``' formation, model and
    string key (and drive kind, when not None): its id, spec and result as stored."""
    return db.row(NEWEST_JOB, params)


def all_cells(db: Database, params: dict[str, Any]) -> list[dict[str, Any]]:
    return db.rows(ALL_CELLS, params)


def job_result(db: Database, job_id: str) -> dict[str, Any] | None:
    row = db.row("SELECT result FROM jobs WHERE id = $id", {"id": job_id})
    return loads(row["result"]) if row else None
