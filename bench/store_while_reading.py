"""Reads while a large optimisation (400 cells, archived) runs and is stored: the phase of
``python -m bench load`` for "storing a 400-cell job keeps read p99 under 100 ms".

The reads run at the target rate in slices of :data:`SLICE_S` from before the job is
submitted until after it has finished; a thread follows the job (``phase`` and
``status``), so each read can be placed before, during or after the store: the window is
from the first answer in phase ``storing`` to the first in a finished status, widened by
the poll interval on both sides (from the last poll before it finished, when no poll
saw it storing).
"""

from __future__ import annotations

import asyncio
import threading
import time
from collections.abc import Callable
from typing import Any

import httpx

from .loadgen import Report, run_load

GRID = 20  # 20 x 20 = 400 cells
CELL_DURATION_S = 100.0
CELL_SAMPLE_HZ = 10.0
SLICE_S = 5.0
POLL_S = 0.1
TIMEOUT_S = 1500.0
BIG = {
    "formation": "soft",
    # the soft grid's span, 20 points each way: 400 cells, every one archived
    "torque_nm": [3000.0 + 150.0 * i for i in range(GRID)],
    "wob_n": [58000.0 + 1842.0 * i for i in range(GRID)],
    "duration_s": CELL_DURATION_S,
    "sample_hz": CELL_SAMPLE_HZ,
}


class Follow(threading.Thread):
    """Polls the job: when it was first seen storing and finished (perf_counter times)."""

    def __init__(self, url: str, job_id: str) -> None:
        super().__init__(daemon=True)
        self.url, self.job_id = url, job_id
        self.storing: float | None = None
        self.finished: float | None = None
        self.last_unfinished = 0.0  # the last poll that saw it not finished
        self.status = "queued"
        self.recommended: bool | None = None  # the recommendation read after it succeeded

    def run(self) -> None:
        deadline = time.perf_counter() + TIMEOUT_S
        with httpx.Client(base_url=self.url, timeout=30) as client:
            while time.perf_counter() < deadline:
                asked = time.perf_counter()
                r = client.get(f"/v1/jobs/{self.job_id}")
                if r.status_code == 200:
                    job = r.json()
                    self.status = job["status"]
                    if job.get("phase") == "storing" and self.storing is None:
                        self.storing = asked
                    if job["status"] in ("succeeded", "failed", "cancelled"):
                        self.finished = asked
                        # read your writes: the recommendation served from then on is its
                        rec = client.get("/v1/formations/soft/recommendation").json()
                        self.recommended = self.job_id in rec.get("job_ids", [])
                        return
                    self.last_unfinished = asked
                time.sleep(POLL_S)


def store_large_job(
    url: str, port: int, mix: Callable[[int], Any], rate: float
) -> tuple[Report, Follow, list[Any]]:
    """Reads at ``rate`` while the 400-cell job runs and is stored. Returns all the reads,
    the job's follower and the reads due in the store window."""
    with httpx.Client(base_url=url, timeout=30) as client:
        r = client.post("/v1/optimisations", json=BIG)
        if r.status_code != 202:
            raise RuntimeError(f"the 400-cell job was refused: {r.status_code} {r.text}")
        follow = Follow(url, r.json()["id"])
    follow.start()
    report = Report()
    start = time.perf_counter()
    while follow.finished is None and time.perf_counter() - start < TIMEOUT_S:
        part = asyncio.run(run_load("127.0.0.1", port, mix, rate=rate, duration_s=SLICE_S))
        report.samples += part.samples
    tail = asyncio.run(run_load("127.0.0.1", port, mix, rate=rate, duration_s=SLICE_S))
    report.samples += tail.samples
    report.wall_s = time.perf_counter() - start
    follow.join(timeout=30)
    if follow.finished is None:
        return report, follow, []
    opened = (follow.storing or follow.last_unfinished) - POLL_S  # storing may be brief
    window = [s for s in report.samples if opened <= s.due <= follow.finished + POLL_S]
    return report, follow, window
