"""What the runner's duties share: the jobs in flight, their progress and phase, the held
outcomes, and the lock one round of the runner holds (:class:`RunnerState`).

Each duty is a mixin over this state in a module of its own (:mod:`.claiming`,
:mod:`.harvest`, :mod:`.holding`, :mod:`.deadlines`, :mod:`.retention`); the runner
(:mod:`.runner`) is their sum, with its lifecycle and its one round.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ...db import Database
from ...storage_health import StorageHealth
from ..work.job import TaskOutcome
from ..work.phases import Phase
from .interface import Executor


@dataclass
class InFlight:
    job_id: str
    kind: str
    future: Any
    started: float
    began: float | None = None  # when a worker was first seen running it (monotonic)


class RunnerState:
    """The state the runner's duties read and write, under ``_lock`` within a round."""

    db: Database
    executor: Executor
    archive_dir: Path
    health: StorageHealth | None
    deadline_s: float | None
    kill_grace_s: float
    retention_days: float
    in_flight_limit: int
    submit_backoff_s: float

    def _init_state(self) -> None:
        self._held: dict[str, TaskOutcome] = {}  # computed outcomes waiting for storage
        self._next_prune = 0.0
        self._backoff_s = 0.0
        self._next_submit = 0.0
        self._inflight: dict[str, InFlight] = {}
        # jobs whose outcome could not be stored nor their retry recorded (the database
        # failed twice): settled again on the next rounds, so none stays 'running'
        self._unsettled: dict[str, str] = {}
        self._progress: dict[str, float] = {}
        self._phases: dict[str, Phase] = {}  # read with _progress, so the two agree
        self._storing: set[str] = set()  # outcomes being written by this thread
        self._lock = threading.RLock()
        self._wake = threading.Event()
