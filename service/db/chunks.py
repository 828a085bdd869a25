"""SQL over ``job_chunks``: the finished chunks of fanned-out jobs, kept until their job
finishes (:class:`service.jobs.coordinate.ledger.ChunkLedger`). A chunk's outcome is stored
as the coordinator's pickle of it: only this process reads it back."""

from __future__ import annotations

from .database import Database


def load(db: Database, job_id: str) -> dict[str, bytes]:
    """``{chunk key: stored outcome}`` of a job's finished chunks."""
    rows = db.rows("SELECT chunk_key, outcome FROM job_chunks WHERE job_id = ?", [job_id])
    return {r["chunk_key"]: r["outcome"] for r in rows}


def save(db: Database, job_id: str, key: str, outcome: bytes, run_ids: list[str]) -> None:
    with db.transaction(changes="none") as conn:
        # only for a job still running: a chunk landing after a cancel would otherwise
        # be kept, and its archives with it, for a job that will never finish
        conn.execute(
            "INSERT INTO job_chunks (job_id, chunk_key, outcome, run_ids)"
            " SELECT ?, ?, ?, ? WHERE EXISTS"
            " (SELECT 1 FROM jobs WHERE id = ? AND status = 'running')"
            " ON CONFLICT DO NOTHING",
            [job_id, key, outcome, run_ids, job_id],
        )


def forget(db: Database, job_id: str) -> None:
    with db.transaction(changes="none") as conn:
        conn.execute("DELETE FROM job_chunks WHERE job_id = ?", [job_id])


def run_ids(db: Database, job_id: str) -> set[str]:
    """Run ids of the finished chunks kept for a job."""
    rows = db.rows("SELECT DISTINCT unnest(run_ids) AS id FROM job_chunks WHERE job_id = ?",
                   [job_id])  # fmt: skip
    return {r["id"] for r in rows}
