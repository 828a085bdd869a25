"""The finished chunks of fanned-out jobs, kept in the database so a restart resumes.

A coordinator (:class:`service.jobs.coordinate.chunk_map.ChunkMap`) saves each chunk as it finishes:
its cell outcomes and its run rows (their archives are already written). When the API
dies mid-job and a new process re-runs the job, the coordinator finds the chunks of the
earlier attempt here and takes them instead of submitting them again, so a finished cell
is neither recomputed nor stored twice (the job's commit inserts every row once, with
``ON CONFLICT DO NOTHING`` on the run ids as before).

A chunk's key is its place in the job (the map call's number, its first and last cell)
and a digest of what it runs (the cases, solver, output and method): simcore's studies
are deterministic, so a re-run asks for the same chunks in the same order, and a chunk
whose content differs (other code, other worker count) is simply not found and runs.
"""

from __future__ import annotations

import hashlib
import pickle
from collections.abc import Sequence
from typing import Any

from simcore.solvers.batch import CellOutcome

from ...db import Database, chunks
from ..work.job import RunOutcome


def chunk_key(call: int, lo: int, hi: int, content: Sequence[Any]) -> str:
    digest = hashlib.sha256(repr(tuple(content)).encode()).hexdigest()[:24]
    return f"{call}:{lo}:{hi}:{digest}"


class ChunkLedger:
    """Save, load and forget the finished chunks of a job."""

    def __init__(self, db: Database) -> None:
        self.db = db

    def load(self, job_id: str) -> dict[str, tuple[list[CellOutcome], list[RunOutcome]]]:
        return {key: pickle.loads(blob) for key, blob in chunks.load(self.db, job_id).items()}

    def save(
        self, job_id: str, key: str, outcomes: list[CellOutcome], runs: list[RunOutcome]
    ) -> None:
        blob = pickle.dumps((outcomes, runs), protocol=pickle.HIGHEST_PROTOCOL)
        chunks.save(self.db, job_id, key, blob, [r.run_id for r in runs])

    def forget(self, job_id: str) -> None:
        chunks.forget(self.db, job_id)
