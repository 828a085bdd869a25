"""SQL over the ``jobs`` table: a job stored, read, listed and asked about (its state
changes are :mod:`.job_states`)."""

from __future__ import annotations

import time
from typing import Any

from .database import Database, dumps, loads
from .formations_table import record_formation

JOB_COLUMNS = (
    "id, kind, status, spec, spec_sha256, idempotency_key, epoch_ns, progress, error, result,"
    " attempts, interruptions, created_at, started_at, finished_at"
)


class IdempotencyConflict(Exception):
    """The Idempotency-Key was used before with a different body."""


def job_row(row: dict[str, Any] | None) -> dict[str, Any] | None:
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
                return job_row(first), False  # type: ignore[return-value]
        added = record_formation(conn, formation)
        conn.execute(
            "INSERT INTO jobs (id, kind, status, spec, spec_sha256, idempotency_key, epoch_ns)"
            " VALUES (?, ?, 'queued', ?, ?, ?, ?)",
            [job_id, kind, dumps(spec), spec_sha256, idempotency_key, time.time_ns()],
        )
    if added:
        db.changed()  # after the commit: a reader never caches the old list as the new
    job = get_job(db, job_id)
    assert job is not None
    return job, True


def get_job(db: Database, job_id: str) -> dict[str, Any] | None:
    return job_row(db.row(f"SELECT {JOB_COLUMNS} FROM jobs WHERE id = ?", [job_id]))


def job_kind(db: Database, job_id: str) -> str | None:
    """The kind of job ``job_id`` (``None``: no such job), without reading its spec."""
    row = db.row("SELECT kind FROM jobs WHERE id = ?", [job_id])
    return None if row is None else str(row["kind"])


def queued_jobs(db: Database, limit: int) -> list[dict[str, Any]]:
    rows = db.rows(
        f"SELECT {JOB_COLUMNS} FROM jobs WHERE status = 'queued' ORDER BY created_at, id LIMIT ?",
        [limit],
    )
    return [job_row(r) for r in rows]  # type: ignore[misc]


def count_queued(db: Database) -> int:
    row = db.row("SELECT count(*) AS n FROM jobs WHERE status = 'queued'")
    return int(row["n"]) if row else 0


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
