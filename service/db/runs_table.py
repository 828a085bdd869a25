"""SQL over the ``runs`` table: a run's row written, read, listed and deleted, and the
archives the stored runs (and the kept chunks' runs) point to."""

from __future__ import annotations

from typing import Any

from ..run_columns import SUMMARY_COLUMNS
from .batch_insert import insert_many
from .database import Database, dumps, loads

RUN_COLUMNS = (
    "id", "job_id", "cell_index", "status", "message", *SUMMARY_COLUMNS, "drive_kind", "torque_nm",
    "speed_rad_s", "wob_n", "duration_s", "sample_hz", "initial_state", "formation",
    "formation_spec", "string_name", "string_spec", "drive", "model_version", "archive_path",
    "archive_bytes", "result",
)  # fmt: skip

# read back with the kind (0010): a job's runs are stored without it, as 'simulation'
RUN_READ_COLUMNS = (*RUN_COLUMNS, "kind")

JSON_RUN_COLUMNS = {"formation_spec", "string_spec", "drive", "result"}

LIST_SKIPPED = {"formation_spec", "string_spec", "result"}


def insert_runs(conn: Any, rows: list[dict[str, Any]], columns: tuple[str, ...]) -> None:
    """Write run rows in the transaction ``conn`` (a row already stored is kept)."""
    if rows:
        insert_many(conn, "runs", columns,
                    [[dumps(r[c]) if c in JSON_RUN_COLUMNS else r[c] for c in columns]
                     for r in rows])  # fmt: skip


def _run(row: dict[str, Any] | None) -> dict[str, Any] | None:
    if row is None:
        return None
    for c in JSON_RUN_COLUMNS:
        row[c] = loads(row[c])
    return row


def get_run(db: Database, run_id: str) -> dict[str, Any] | None:
    return _run(db.row(f"SELECT {', '.join(RUN_READ_COLUMNS)} FROM runs WHERE id = ?", [run_id]))


def run_ids_of(db: Database, job_id: str) -> list[str]:
    rows = db.rows("SELECT id FROM runs WHERE job_id = ? ORDER BY cell_index", [job_id])
    return [r["id"] for r in rows]


def list_runs(
    db: Database,
    *,
    formation: str | None,
    regime: str | None,
    job_id: str | None,
    limit: int,
    offset: int,
    kind: str | None = None,
) -> list[dict[str, Any]]:
    where, params = [], []
    for col, val in (("formation", formation), ("regime", regime), ("job_id", job_id),
                     ("kind", kind)):  # fmt: skip
        if val is not None:
            where.append(f"{col} = ?")
            params.append(val)
    # the list shows summaries: the large result, formation and string JSON stay unread
    columns = [c for c in RUN_READ_COLUMNS if c not in LIST_SKIPPED]
    sql = f"SELECT {', '.join(columns)} FROM runs"
    if where:
        sql += " WHERE " + " AND ".join(where)
    sql += " ORDER BY created_at, job_id, cell_index LIMIT ? OFFSET ?"
    rows = db.rows(sql, [*params, limit, offset])
    for r in rows:
        r["drive"] = loads(r["drive"])
    return rows


def insert_stream_run(db: Database, row: dict[str, Any]) -> bool:
    """Record a live stream's run (kind 'stream', service/streams/run_row.py), once: a second
    call for the same id (a restart after a crash between the two) changes nothing.
    Returns whether it was new."""
    with db.transaction(changes="added") as conn:
        if conn.execute("SELECT 1 FROM runs WHERE id = ?", [row["id"]]).fetchone():
            return False
        insert_runs(conn, [row], RUN_READ_COLUMNS)  # with its kind, 'stream'
    return True


def stream_run_ids(db: Database) -> set[str]:
    """The ids of the stored streams' runs (a restart registers the archives not among them)."""
    return {r["id"] for r in db.rows("SELECT id FROM runs WHERE kind = 'stream'")}


def delete_runs(db: Database, *, run_id: str | None = None, before: Any = None) -> list[str]:
    """Delete one run (``run_id``) or every run created before ``before`` (a timestamp);
    the cells that pointed to them keep their summaries (``run_id`` set to NULL). Returns
    the deleted runs' archive paths (relative to the data folder): the caller removes the
    files after this commit, so a crash in between leaves an orphan file that the start-up
    sweep removes, never a row without its file."""
    where, arg = ("id = ?", run_id) if run_id is not None else ("created_at < ?", before)
    with db.transaction() as conn:
        found = conn.execute(f"SELECT id, archive_path FROM runs WHERE {where}", [arg]).fetchall()
        if not found:
            return []
        conn.execute(
            "UPDATE optimisation_cells SET run_id = NULL"
            f" WHERE run_id IN (SELECT id FROM runs WHERE {where})",
            [arg],
        )
        conn.execute(f"DELETE FROM runs WHERE {where}", [arg])
    return [r[1] for r in found if r[1]]


def archive_bytes_total(db: Database) -> int:
    row = db.row("SELECT coalesce(sum(archive_bytes), 0) AS n FROM runs")
    return int(row["n"]) if row else 0


def archive_references(db: Database) -> tuple[set[str], set[str]]:
    """``(archive_path values, run ids)`` of every stored run and of every run of a finished
    chunk of a job still to finish (a restart resumes from it): what the archive sweep keeps."""
    rows = db.rows("SELECT id, archive_path FROM runs")
    pending = db.rows("SELECT DISTINCT unnest(run_ids) AS id FROM job_chunks")
    ids = {r["id"] for r in rows} | {r["id"] for r in pending}
    return {r["archive_path"] for r in rows if r["archive_path"]}, ids


def unreferenced(db: Database, run_ids: set[str]) -> set[str]:
    """Those of ``run_ids`` no stored run nor kept chunk points to (their archives can go).
    Only these ids are looked up (a job's few), not every stored run."""
    if not run_ids:
        return set()
    asked = sorted(run_ids)
    rows = db.rows(
        "SELECT id FROM runs WHERE id IN (SELECT unnest(?::VARCHAR[]))"
        " UNION SELECT id FROM (SELECT unnest(run_ids) AS id FROM job_chunks)"
        " WHERE id IN (SELECT unnest(?::VARCHAR[]))",
        [asked, asked],
    )
    return run_ids - {r["id"] for r in rows}
