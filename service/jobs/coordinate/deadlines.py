"""Deadlines: a task stops itself at its deadline (the kernel reads its flag); one still
running ``kill_grace_s`` later (stuck outside the kernel) has its worker killed, and the
job alone is charged for it (:meth:`~.harvest.Harvesting._worker_died`)."""

from __future__ import annotations

import logging
import time

from .runner_state import RunnerState

log = logging.getLogger("stickslip.jobs")
# a job still running this long after its deadline ignored its stop flag: its worker is killed
KILL_GRACE_S = 10.0


class Deadlines(RunnerState):
    def _enforce_deadlines(self) -> None:
        if self.deadline_s is None:
            return
        now = time.monotonic()
        for job_id, flight in self._inflight.items():
            if flight.began is None:
                if self.executor.started(job_id):
                    flight.began = now
                continue
            over = now - flight.began - self.deadline_s
            if over > self.kill_grace_s and not flight.future.done():
                reason = (f"killed: still running {over:.0f} s after its deadline of"
                          f" {self.deadline_s:g} s (STICKSLIP_JOB_DEADLINE_S)")  # fmt: skip
                if self.executor.kill(job_id, reason):
                    log.warning("job %s: %s", job_id, reason)
