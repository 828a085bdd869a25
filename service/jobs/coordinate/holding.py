"""Holding outcomes while the storage is down: a computed outcome whose files or rows
cannot be written (a full disk, a read-only folder) is kept and stored once the storage
recovers, neither failed nor re-run (it was computed, it is fine)."""

from __future__ import annotations

import logging

from ...storage_health import storage_cause
from ..work.job import TaskOutcome
from .runner_state import RunnerState

log = logging.getLogger("stickslip.jobs")


class Holding(RunnerState):
    def _store(self, job_id: str, outcome: TaskOutcome) -> None:
        raise NotImplementedError  # the harvest's (Harvesting._store): the runner has both

    def _settle(self, job_id: str, reason: str) -> None:
        raise NotImplementedError

    def _store_or_hold(self, job_id: str, outcome: TaskOutcome) -> None:
        try:
            self._store(job_id, outcome)
        except Exception as exc:  # its files are gone already
            cause = storage_cause(exc)
            if cause is not None:
                self._held[job_id] = outcome
                if self.health is not None:
                    self.health.failed(cause, f"storing job {job_id}")
                return
            log.exception("could not store the outcome of job %s", job_id)
            self._settle(job_id, f"could not store the result: {type(exc).__name__}: {exc}")

    def _store_held(self) -> None:
        for job_id, outcome in list(self._held.items()):
            self._storing.add(job_id)  # before it leaves _held: phase() says storing throughout
            del self._held[job_id]
            try:
                self._store_or_hold(job_id, outcome)
            finally:
                self._storing.discard(job_id)
            if job_id in self._held:
                return  # still failing: the rest wait too
