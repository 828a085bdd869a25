"""What every task shares: the channel, cancellation checks, a run's outcome.

Kept apart from :mod:`.tasks` (the entry) and the kinds' task bodies so that none imports
another back.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import TYPE_CHECKING, Any, Protocol

from .job import JobCancelled, JobSpec, RunOutcome, run_id_for
from .phases import ARCHIVED, SIMULATED, Phase, share
from .rows import run_row

if TYPE_CHECKING:
    from .limits import StopWatch

# how often a task asks its channel while archiving: on Dask each question is a round trip
# to the scheduler, and an archive asks between every chunk
STOP_POLL_S = 0.1


class Channel(Protocol):
    """How a running task reports progress and learns that it was cancelled."""

    def report(self, fraction: float, phase: Phase = Phase.simulating) -> None: ...

    def cancelled(self) -> bool: ...


def stop_check(channel: Channel | None, poll_s: float = STOP_POLL_S) -> Callable[[], bool]:
    """``should_stop`` for the archive writer: the channel's cancel flag, asked at most every
    ``poll_s`` seconds."""
    last = time.monotonic()

    def should_stop() -> bool:
        nonlocal last
        if channel is None or time.monotonic() - last < poll_s:
            return False
        last = time.monotonic()
        return channel.cancelled()

    return should_stop


def raise_if_cancelled(channel: Channel | None) -> None:
    if channel is not None and channel.cancelled():
        raise JobCancelled()


def archive_bytes(
    result: Any,
    run_id: str,
    epoch_ns: int,
    should_stop: Callable[[], bool] | None = None,
    progress: Callable[[float], None] | None = None,
) -> bytes | None:
    if result.series is None or len(result.series) == 0:
        return None
    from ...archive.writer import ArchiveStopped, write_run_archive

    try:
        return write_run_archive(result, run_id=run_id, epoch_ns=epoch_ns,
                                 should_stop=should_stop, progress=progress)  # fmt: skip
    except ArchiveStopped as exc:  # the writer's stop is the job's cancellation here
        raise JobCancelled(str(exc)) from exc


def outcome_of_run(
    result: Any,
    *,
    job: JobSpec,
    cell_index: int,
    sample_hz: float,
    should_stop: Callable[[], bool] | None = None,
    progress: Callable[[float], None] | None = None,
) -> RunOutcome:
    """The run's row and, when sampled, its archive; ``progress(fraction)`` is told how far
    the archive's encoding got (0..1)."""
    run_id = run_id_for(job.job_id, cell_index)
    row = run_row(
        result, run_id=run_id, job_id=job.job_id, cell_index=cell_index, sample_hz=sample_hz
    )
    data = (
        archive_bytes(result, run_id, job.epoch_ns, should_stop, progress)
        if sample_hz > 0
        else None
    )
    return placed_outcome(job, run_id, cell_index, row, data)


def placed_outcome(
    job: JobSpec, run_id: str, cell_index: int, row: dict[str, Any], data: bytes | None
) -> RunOutcome:
    """The run with its archive ``data``: written by this worker where the job names a folder
    it shares (atomically, as ``run-<id>.mcap``), else carried back as bytes."""
    if data is not None and job.archive_dir is not None:
        from ...archive.writer import save_archive_bytes

        try:
            path = save_archive_bytes(data, job.archive_dir, run_id=run_id)
        except OSError:  # a full disk, a read-only folder: the API stores it, or holds it
            pass  # until the storage recovers, and reports the cause (service/storage_health.py)
        else:
            return RunOutcome(run_id, cell_index, row, written=str(path), written_bytes=len(data))
    return RunOutcome(run_id=run_id, cell_index=cell_index, row=row, archive=data)


def one_run_outcome(
    result: Any, *, job: JobSpec, sample_hz: float, channel: Channel | None, watch: StopWatch
) -> tuple[RunOutcome, dict[str, Any]]:
    """A one-run job's run archived, its progress from simulated to archived, and the job's
    result body (the result with the run's id): a simulation's and a hindcast's tail."""
    from simcore.results.plain import json_safe

    watch.check()
    if channel is not None:
        channel.report(SIMULATED, Phase.archiving)

    def archived(fraction: float) -> None:
        if channel is not None:
            channel.report(share(fraction, SIMULATED, ARCHIVED), Phase.archiving)

    run = outcome_of_run(
        result, job=job, cell_index=0, sample_hz=sample_hz, should_stop=watch.should_stop,
        progress=archived,
    )  # fmt: skip
    watch.check()
    body = json_safe(result.to_dict())
    body["run_id"] = run.run_id
    return run, body
