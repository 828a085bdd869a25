"""A job's changes of state in the ``jobs`` table: claimed, released, queued again, its
progress, cancelled, finished with its runs and cells."""

from __future__ import annotations

from typing import Any

from .cells import insert_cells
from .database import Database, dumps
from .runs_table import RUN_COLUMNS, insert_runs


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
        insert_runs(conn, runs, RUN_COLUMNS)
        insert_cells(conn, cells)
        # a finished job has no work left, whatever its status: progress 1 (a failed one
        # left at 0.999 read as nearly done), and the status and error say how it ended
        conn.execute(
            "UPDATE jobs SET status = ?, result = ?, error = ?, finished_at = current_timestamp,"
            " progress = 1.0 WHERE id = ?",
            [status, None if result is None else dumps(result), error, job_id],
        )
    return True
