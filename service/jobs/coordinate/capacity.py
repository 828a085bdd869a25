"""Whether the server can take one more job: the queue, the archive budget, the free space.

Each refusal names what is full and the setting that bounds it; the status tells a client
what to do: 503 with ``Retry-After`` when waiting helps (the queue drains by itself), 507
when only deleting runs or more disk does (``DELETE /v1/runs/{id}``, retention).
"""

from __future__ import annotations

import shutil
from pathlib import Path

from ...config import Settings
from ...db import Database, jobs_table, runs_table
from ...refused import Refused

__all__ = ["QUEUE_RETRY_AFTER_S", "Refused", "check_capacity", "free_bytes"]

QUEUE_RETRY_AFTER_S = 5


def free_bytes(path: Path) -> int:
    while not path.exists() and path != path.parent:
        path = path.parent
    return shutil.disk_usage(path).free


def check_capacity(db: Database, settings: Settings, *, archives: bool) -> None:
    """Raise Refused when one more job would not fit; ``archives``: it will write some."""
    queued = jobs_table.count_queued(db)
    if queued >= settings.max_queued_jobs:
        raise Refused(
            503,
            f"the queue is full: {queued} jobs are waiting, the limit is"
            f" {settings.max_queued_jobs} (STICKSLIP_MAX_QUEUED_JOBS); try again later",
            QUEUE_RETRY_AFTER_S,
        )
    free = free_bytes(settings.data_dir)
    if free < settings.min_free_bytes:
        raise Refused(
            507,
            f"the data folder has {free / 2**20:.0f} MB free, below the floor of"
            f" {settings.min_free_bytes / 2**20:.0f} MB (STICKSLIP_MIN_FREE_BYTES): free some"
            " space or delete runs (DELETE /v1/runs/{id})",
        )
    if archives and settings.archive_budget_bytes:
        used = runs_table.archive_bytes_total(db)
        if used >= settings.archive_budget_bytes:
            raise Refused(
                507,
                f"stored archives take {used / 2**20:.0f} MB, the budget is"
                f" {settings.archive_budget_bytes / 2**20:.0f} MB (STICKSLIP_ARCHIVE_BUDGET_BYTES):"
                " delete runs (DELETE /v1/runs/{id}) or submit with sample_hz 0",
            )
