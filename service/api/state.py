"""What the routes share: settings, the database, the job runner."""

from __future__ import annotations

from dataclasses import dataclass

from ..config import Settings
from ..db import Database
from ..jobs.coordinate.executors import Executor
from ..jobs.coordinate.runner import JobRunner
from ..measured.upload_pool import UploadPool, uninstall
from ..storage_health import StorageHealth
from .cache import ReadCache


@dataclass
class AppState:
    settings: Settings
    db: Database
    executor: Executor
    runner: JobRunner
    cache: ReadCache
    health: StorageHealth
    uploads: UploadPool
    owns_executor: bool = True
    owns_uploads: bool = True

    def close(self) -> None:
        self.runner.stop()
        if self.owns_executor:
            self.executor.close()
        self.db.close()
        uninstall(self.uploads)
        if self.owns_uploads:
            self.uploads.close()
