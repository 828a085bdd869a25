"""Retention: the runs (rows, then archives) older than ``retention_days`` deleted, at most
once every ``PRUNE_EVERY_S``."""

from __future__ import annotations

import logging
import time
from datetime import UTC, datetime, timedelta

from ...db import runs_table
from .removal import remove_archives
from .runner_state import RunnerState

log = logging.getLogger("stickslip.jobs")
PRUNE_EVERY_S = 60.0


class Retention(RunnerState):
    def _prune(self) -> None:
        if not self.retention_days or time.monotonic() < self._next_prune:
            return
        self._next_prune = time.monotonic() + PRUNE_EVERY_S
        cutoff = datetime.now(UTC) - timedelta(days=self.retention_days)
        paths = runs_table.delete_runs(self.db, before=cutoff)
        if paths:
            removed = remove_archives(self.archive_dir.parent, paths)
            log.info("retention: deleted runs older than %g days (%d archives removed)",
                     self.retention_days, removed)  # fmt: skip
