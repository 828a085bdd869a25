"""SQL over the jobs, runs, optimisation_cells and formations tables (no business logic)."""

from __future__ import annotations

import time
from typing import Any

from ..run_columns import SUMMARY_COLUMNS
from .database import Database, dumps, loads

JOB_COLUMNS = (
    "id, kind, status, spec, spec_sha256, idempotency_key, epoch_ns, progress, error, result,"
    " attempts, interruptions, created_at, started_at, finished_at"
)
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
CELL_COLUMNS = (
    "job_id", "cell_index", "run_id", "status", "formation", "drive_kind", "torque_nm", "speed_rad_s",
    "wob_n", "regime", "stick_slip", "robust", "rop_mean_m_per_h", "ssi", "settled", "model_version",
    "string_key", "string_name", "cell",
)  # fmt: skip


class IdempotencyConflict(Exception):
    """The Idempotency-Key was used before with a different body."""


class FormationConflict(Exception):
    """A custom formation reuses a name with different coefficients (or a preset's name)."""


def _job(row: dict[str, Any] | None) -> dict[str, Any] | None:
    if row is None:
        return None
    row["spec"] = loads(row["spec"])
    row["result"] = loads(row["result"])
    return row


def insert_job(
    db: Database,
    *,
    job_id: str,
    kind: str,
    spec: dict[str, Any],
    spec_sha256: str,
    idempotency_key: str | None,
    formation: tuple[str, bool, dict[str, Any]],
) -> tuple[dict[str, Any], bool]:
    """Store a queued job; with a known key and the same body, return the first job instead.

    Returns ``(job, created)``. Raises IdempotencyConflict or FormationConflict.
    """
    name, custom, fspec = formation
    with db.transaction(changes="none") as conn:
        if idempotency_key is not None:
            found = conn.execute(
                f"SELECT {JOB_COLUMNS} FROM jobs WHERE idempotency_key = ?", [idempotency_key]
            )
            names = [d[0] for d in found.description]
            hit = found.fetchone()
            if hit is not None:
                first = dict(zip(names, hit, strict=True))
                if first["spec_sha256"] != spec_sha256 or first["kind"] != kind:
                    raise IdempotencyConflict(idempotency_key)
                return _job(first), False  # type: ignore[return-value]
        known = conn.execute(
            "SELECT custom, spec FROM formations WHERE name = ?", [name]
        ).fetchone()
        if known is None:
            conn.execute(
                "INSERT INTO formations (name, custom, spec) VALUES (?, ?, ?)",
                [name, custom, dumps(fspec)],
            )
        elif custom and (not known[0] or loads(known[1]) != fspec):
            raise FormationConflict(name)
        conn.execute(
            "INSERT INTO jobs (id, kind, status, spec, spec_sha256, idempotency_key, epoch_ns)"
            " VALUES (?, ?, 'queued', ?, ?, ?, ?)",
            [job_id, kind, dumps(spec), spec_sha256, idempotency_key, time.time_ns()],
        )
    if known is None:
        db.changed()  # after the commit: a reader never caches the old list as the new
    job = get_job(db, job_id)
    assert job is not None
    return job, True


def get_job(db: Database, job_id: str) -> dict[str, Any] | None:
    return _job(db.row(f"SELECT {JOB_COLUMNS} FROM jobs WHERE id = ?", [job_id]))


def job_kind(db: Database, job_id: str) -> str | None:
    """The kind of job ``job_id`` (``None``: no such job), without reading its spec."""
    row = db.row("SELECT kind FROM jobs WHERE id = ?", [job_id])
    return None if row is None else str(row["kind"])


def run_ids_of(db: Database, job_id: str) -> list[str]:
    rows = db.rows("SELECT id FROM runs WHERE job_id = ? ORDER BY cell_index", [job_id])
    return [r["id"] for r in rows]


def queued_jobs(db: Database, limit: int) -> list[dict[str, Any]]:
    rows = db.rows(
        f"SELECT {JOB_COLUMNS} FROM jobs WHERE status = 'queued' ORDER BY created_at, id LIMIT ?",
        [limit],
    )
    return [_job(r) for r in rows]  # type: ignore[misc]


def count_queued(db: Database) -> int:
    row = db.row("SELECT count(*) AS n FROM jobs WHERE status = 'queued'")
    return int(row["n"]) if row else 0


def archive_bytes_total(db: Database) -> int:
    row = db.row("SELECT coalesce(sum(archive_bytes), 0) AS n FROM runs")
    return int(row["n"]) if row else 0


def claim(db: Database, job_id: str) -> bool:
    """queued -> running; False if someone cancelled it meanwhile."""
    with db.transaction(changes="none") as conn:
        st = conn.execute("SELECT status FROM jobs WHERE id = ?", [job_id]).fetchone()
        if st is None or st[0] != "queued":
            return False
        conn.execute(
            "UPDATE jobs SET status = 'running', attempts = attempts + 1,"
            " started_at = current_timestamp WHERE id = ?",
            [job_id],
        )
    return True


def requeue_interrupted(db: Database, max_interruptions: int) -> tuple[int, int]:
    """After a crash or restart, jobs left running are queued again, their attempt not
    charged (``interruptions`` counts it apart); a job interrupted ``max_interruptions``
    times already fails instead. Returns (re-queued, failed)."""
    with db.transaction(changes="none") as conn:
        left = conn.execute(
            "SELECT count(*) FILTER (WHERE interruptions + 1 < ?),"
            " count(*) FILTER (WHERE interruptions + 1 >= ?) FROM jobs WHERE status = 'running'",
            [max_interruptions, max_interruptions],
        ).fetchone()
        conn.execute(  # their kept chunks are not wanted: the sweep after this removes files
            "DELETE FROM job_chunks WHERE job_id IN (SELECT id FROM jobs"
            " WHERE status = 'running' AND interruptions + 1 >= ?)",
            [max_interruptions],
        )
        conn.execute(
            "UPDATE jobs SET status = 'failed', progress = 1.0, finished_at = current_timestamp,"
            " interruptions = interruptions + 1,"
            " error = 'interrupted by ' || (interruptions + 1) || ' restarts of the service'"
            " WHERE status = 'running' AND interruptions + 1 >= ?",
            [max_interruptions],
        )
        conn.execute(
            "UPDATE jobs SET status = 'queued', progress = 0, interruptions = interruptions + 1"
            " WHERE status = 'running'"
        )
    return (int(left[0]), int(left[1])) if left else (0, 0)


def chunk_run_ids(db: Database, job_id: str) -> set[str]:
    """Run ids of the finished chunks kept for a job (service/jobs/coordinate/ledger.py)."""
    rows = db.rows("SELECT DISTINCT unnest(run_ids) AS id FROM job_chunks WHERE job_id = ?",
                   [job_id])  # fmt: skip
    return {r["id"] for r in rows}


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


def set_progress(db: Database, job_id: str, progress: float) -> None:
    with db.transaction(changes="none") as conn:
        conn.execute(
            "UPDATE jobs SET progress = ? WHERE id = ? AND status = 'running'", [progress, job_id]
        )


def cancel(db: Database, job_id: str) -> tuple[str, str] | None:
    """Mark a queued or running job cancelled. Returns (previous status, new status)."""
    with db.transaction(changes="none") as conn:
        st = conn.execute("SELECT status FROM jobs WHERE id = ?", [job_id]).fetchone()
        if st is None:
            return None
        if st[0] in ("queued", "running"):
            conn.execute("DELETE FROM job_chunks WHERE job_id = ?", [job_id])
            conn.execute(
                "UPDATE jobs SET status = 'cancelled', error = 'cancelled by request',"
                " finished_at = current_timestamp, progress = 1.0 WHERE id = ?",
                [job_id],
            )
            return st[0], "cancelled"
        return st[0], st[0]


def finish(
    db: Database,
    job_id: str,
    *,
    status: str,
    result: dict[str, Any] | None,
    error: str | None,
    runs: list[dict[str, Any]],
    cells: list[dict[str, Any]],
) -> bool:
    """Record a job's outcome with its runs and cells in one transaction.

    Only a job still ``running`` is finished (a cancelled one keeps its status); rows that a
    previous attempt already stored are kept, not duplicated. Returns whether it was recorded.
    """
    with db.transaction(changes="added" if runs or cells else "none") as conn:
        # its finished chunks are in the rows below now, or not wanted (service/jobs/coordinate/ledger.py)
        conn.execute("DELETE FROM job_chunks WHERE job_id = ?", [job_id])
        st = conn.execute("SELECT status FROM jobs WHERE id = ?", [job_id]).fetchone()
        if st is None or st[0] != "running":
            return False
        if runs:
            _insert_many(conn, "runs", RUN_COLUMNS,
                         [[dumps(r[c]) if c in JSON_RUN_COLUMNS else r[c] for c in RUN_COLUMNS]
                          for r in runs])  # fmt: skip
        if cells:
            _insert_many(conn, "optimisation_cells", CELL_COLUMNS,
                         [[dumps(c[k]) if k == "cell" else c[k] for k in CELL_COLUMNS]
                          for c in cells])  # fmt: skip
        # a finished job has no work left, whatever its status: progress 1 (a failed one
        # left at 0.999 read as nearly done), and the status and error say how it ended
        conn.execute(
            "UPDATE jobs SET status = ?, result = ?, error = ?, finished_at = current_timestamp,"
            " progress = 1.0 WHERE id = ?",
            [status, None if result is None else dumps(result), error, job_id],
        )
    return True


INSERT_BATCH = 100  # rows per INSERT statement


def _insert_many(conn: Any, table: str, columns: tuple[str, ...], rows: list[list[Any]]) -> None:
    """One multi-row INSERT per batch (``executemany`` runs one statement per row: 0.76 s
    for the 36 runs and cells of one optimisation, with readers waiting on the GIL)."""
    one = "(" + ", ".join("?" * len(columns)) + ")"
    for i in range(0, len(rows), INSERT_BATCH):
        batch = rows[i : i + INSERT_BATCH]
        conn.execute(
            f"INSERT INTO {table} ({', '.join(columns)}) VALUES {', '.join([one] * len(batch))}"
            " ON CONFLICT DO NOTHING",
            [v for row in batch for v in row],
        )


def release(db: Database, job_id: str, reason: str) -> None:
    """Undo a claim the executor refused: running -> queued, and the attempt not counted."""
    with db.transaction(changes="none") as conn:
        conn.execute(
            "UPDATE jobs SET status = 'queued', error = ?, attempts = greatest(attempts - 1, 0),"
            " started_at = NULL WHERE id = ? AND status = 'running'",
            [reason, job_id],
        )


def requeue(db: Database, job_id: str, reason: str) -> None:
    with db.transaction(changes="none") as conn:
        conn.execute(
            "UPDATE jobs SET status = 'queued', error = ? WHERE id = ? AND status = 'running'",
            [reason, job_id],
        )


# -- runs ---------------------------------------------------------------------------------


def _run(row: dict[str, Any] | None) -> dict[str, Any] | None:
    if row is None:
        return None
    for c in JSON_RUN_COLUMNS:
        row[c] = loads(row[c])
    return row


def get_run(db: Database, run_id: str) -> dict[str, Any] | None:
    return _run(db.row(f"SELECT {', '.join(RUN_READ_COLUMNS)} FROM runs WHERE id = ?", [run_id]))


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
        _insert_many(conn, "runs", RUN_READ_COLUMNS,
                     [[dumps(row[c]) if c in JSON_RUN_COLUMNS else row[c]
                       for c in RUN_READ_COLUMNS]])  # fmt: skip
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


def archive_references(db: Database) -> tuple[set[str], set[str]]:
    """``(archive_path values, run ids)`` of every stored run and of every run of a finished
    chunk of a job still to finish (a restart resumes from it): what the archive sweep keeps."""
    rows = db.rows("SELECT id, archive_path FROM runs")
    pending = db.rows("SELECT DISTINCT unnest(run_ids) AS id FROM job_chunks")
    ids = {r["id"] for r in rows} | {r["id"] for r in pending}
    return {r["archive_path"] for r in rows if r["archive_path"]}, ids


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


# -- reads for the maps and the dashboard -----------------------------------------------------


def list_jobs(db: Database, *, kind: str, limit: int, offset: int) -> list[dict[str, Any]]:
    """Jobs of one kind, newest first, without their (large) results."""
    rows = db.rows(
        "SELECT id, kind, status, spec, progress, error, created_at, started_at, finished_at"
        " FROM jobs WHERE kind = ? ORDER BY created_at DESC, id LIMIT ? OFFSET ?",
        [kind, limit, offset],
    )
    for r in rows:
        r["spec"] = loads(r["spec"])
    return rows


def cells_of(db: Database, job_id: str) -> list[dict[str, Any]]:
    """An optimisation's stored cells (``SweepCell.to_dict()`` each), in the sweep's order."""
    rows = db.rows(
        "SELECT cell FROM optimisation_cells WHERE job_id = ? ORDER BY cell_index", [job_id]
    )
    return [loads(r["cell"]) for r in rows]


# whether a job's runs have a measurement, asked of the database: the spec (its file in
# base64) is not loaded for it
MEASURED_SQL = """
SELECT kind = 'calibration' OR (kind = 'simulation' AND json_exists(spec, '$.measurement'))
    AS measured
FROM jobs WHERE id = ?
"""


def has_measurement(db: Database, job_id: str) -> bool:
    """Whether the runs of job ``job_id`` have a measurement to open them with (a
    calibration's, a hindcast's: the kinds with a ``measured`` reader in
    :mod:`service.jobs.coordinate.kinds`)."""
    row = db.row(MEASURED_SQL, [job_id])
    return bool(row and row["measured"])
