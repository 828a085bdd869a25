"""SQL over the ``formations`` table: the formations the stored jobs name, a preset's or a
client's own (its coefficients kept under its name)."""

from __future__ import annotations

from typing import Any

from .database import Database, dumps, loads


class FormationConflict(Exception):
    """A custom formation reuses a name with different coefficients (or a preset's name)."""


def record_formation(conn: Any, formation: tuple[str, bool, dict[str, Any]]) -> bool:
    """Store a job's formation, ``(name, custom?, coefficients)``, in the transaction
    ``conn``, unless it is known by that name already. Returns whether it was new (the
    caller tells the database after its commit: the list of formations changed).

    Raises FormationConflict: a custom formation's name is known with other coefficients,
    or is a preset's.
    """
    name, custom, fspec = formation
    known = conn.execute("SELECT custom, spec FROM formations WHERE name = ?", [name]).fetchone()
    if known is None:
        conn.execute(
            "INSERT INTO formations (name, custom, spec) VALUES (?, ?, ?)",
            [name, custom, dumps(fspec)],
        )
    elif custom and (not known[0] or loads(known[1]) != fspec):
        raise FormationConflict(name)
    return known is None


# a calibration records its template's formation (a first guess), which is no formation
# anyone drilled: shown only once a run or a cell of it is stored
FORMATIONS = """
SELECT * FROM (
    SELECT f.name, f.custom, f.spec,
        (SELECT count(*) FROM runs r WHERE r.formation = f.name) AS n_runs,
        (SELECT count(*) FROM optimisation_cells c WHERE c.formation = f.name) AS n_cells
    FROM formations f
) WHERE NOT (custom AND n_runs = 0 AND n_cells = 0 AND EXISTS (
    SELECT 1 FROM jobs j WHERE j.kind = 'calibration'
      AND json_extract_string(j.spec, '$.model.formation.name') = name))
ORDER BY custom, name
"""


def formations(db: Database) -> list[dict[str, Any]]:
    rows = db.rows(FORMATIONS)
    for r in rows:
        r["spec"] = loads(r["spec"])
    return rows
