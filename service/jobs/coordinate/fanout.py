"""Jobs of many simulations spread over every worker: a coordinator here, chunks there.

:class:`FanOut` is the runner's executor: a kind with a fanned run in the table of kinds
(:mod:`.kinds`; the runs themselves in :mod:`.fanned`) gets a coordinator thread here,
every other job goes to the base executor as it is.

An optimisation is a few phases of many independent runs (the grid, the robustness
restarts of its smooth cells, the bisection rounds of its WOB rows). simcore runs the
phases (``simcore.run_request(..., map_cells=)``); :class:`ChunkMap` is the ``map_cells``
it is given. A calibration is batches of simulations too (each generation of differential
evolution, each Jacobian, each local step, the bootstrap windows, the best fit's run):
simcore's ``calibrate(..., map_fn=)`` is given :meth:`ChunkMap.map`. Either way each
batch is cut into chunks (:mod:`service.jobs.work.chunks`), every chunk is a task of the base
executor (a local pool process or a Dask worker), and the outcomes are gathered in order by
one loop (:meth:`.chunk_map.ChunkMap._gather`). The coordinator is a thread of the API process: it
only waits and bookkeeps (a calibration's also reads the measurement and fits its linear
stage), the simulations run on the workers. ``result.execution`` says where the chunks ran
and what the coordinator's thread spent (``coordinator_cpu_s``).

* progress: cells finished over cells planned, summed over the chunks (simcore's phases);
  a calibration's own (generations and local steps);
* cancellation: the job's channel flag, which every chunk of the job reads between
  items; chunks not started yet are cancelled at the executor;
* a lost worker costs only its chunks: Dask re-runs them on another worker by itself (the
  chunk counts its attempts, ``execution.retried``); a broken local pool is replaced and the
  chunks it lost are submitted again, each at most ``MAX_CHUNK_ATTEMPTS`` times;
* archives (``sample_hz > 0``) are built on the workers and written here chunk by chunk,
  as chunks finish (at most ``MAX_ARCHIVE_CHUNK_CELLS`` archives in memory per chunk);
  the task's outcome carries their rows, not their bytes. A job that fails or is cancelled
  removes the archives it wrote (the runner those an earlier attempt kept); an API that
  stops keeps them: they are in the ledger, and the job resumes from it at the next start;
* resume: every finished chunk is saved in the database (:mod:`.ledger`) as it
  lands; a restarted API re-runs an interrupted job and takes the chunks the attempt that
  died had finished from there instead of running them again (their archives are kept by
  the start-up sweep, ``JobRunner.recover``); the chunks it had not finished run under the
  same run ids (same file names, ``ON CONFLICT DO NOTHING`` rows), so nothing is stored
  twice.
"""

from __future__ import annotations

import contextlib
import threading
import time
import traceback
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

from simcore import ParameterError

from ..work.chunks import ChunkSpec
from ..work.job import JobCancelled, JobSpec, TaskOutcome
from ..work.limits import DeadlineExceeded
from ..work.phases import Phase
from .chunk_map import ChunkFailed, ChunkMap, Control
from .interface import Executor
from .kinds import FannedRun, fanned_run
from .ledger import ChunkLedger
from .placing import archive_error


class FanOut:
    """The runner's executor: fanned-out kinds get a coordinator thread here whose cells
    run on ``base``; every other job, and everything else, is ``base``'s."""

    def __init__(
        self, base: Executor, archive_dir: Path, *, owns_base: bool = True, coordinators: int = 32,
        ledger: ChunkLedger | None = None,
    ) -> None:  # fmt: skip
        self.base = base
        self.ledger = ledger
        self.archive_dir = archive_dir
        self.owns_base = owns_base  # a pool shared by tests outlives this executor
        self._jobs: dict[str, Control] = {}
        self._reset_lock = threading.Lock()
        self._threads = ThreadPoolExecutor(coordinators, thread_name_prefix="stickslip-fanout")

    def coordinates(self, kind: str) -> bool:
        """Whether a job of ``kind`` runs as a coordinator here (its cells on ``base``)."""
        return fanned_run(kind) is not None

    def submit(self, job: JobSpec) -> Any:
        run = fanned_run(job.kind)
        if run is None:
            return self.base.submit(job)
        control = self._jobs[job.job_id] = Control()
        return self._threads.submit(self._coordinate, run, job, control)

    def _coordinate(self, run: FannedRun, job: JobSpec, control: Control) -> TaskOutcome:
        control.cpu0_s = time.thread_time()
        cells = ChunkMap(self.base, job, control, self.archive_dir, self.reset, self.ledger)
        try:
            return run(job, cells)
        except JobCancelled:
            outcome = TaskOutcome(job.job_id, ok=False, cancelled=True, error="cancelled")
        except DeadlineExceeded as exc:
            outcome = TaskOutcome(job.job_id, ok=False, error=str(exc))
        except ParameterError as exc:
            outcome = TaskOutcome(job.job_id, ok=False, error=f"bad parameter: {exc}")
        except ChunkFailed as exc:
            outcome = TaskOutcome(job.job_id, ok=False, error=str(exc))
        except OSError as exc:
            outcome = TaskOutcome(job.job_id, ok=False, error=archive_error(exc))
        except Exception as exc:  # recorded, as a task records it
            tb = "".join(traceback.format_exception_only(type(exc), exc)).strip()
            outcome = TaskOutcome(job.job_id, ok=False, error=tb)
        # no row will point to them (the runner removes the ones an earlier attempt kept);
        # unless the API is stopping: they are in the ledger, and the job resumes from it
        if not control.closing:
            for path in control.written:
                with contextlib.suppress(FileNotFoundError):
                    path.unlink()
        return outcome

    def progress(self, job_id: str) -> float | None:
        control = self._jobs.get(job_id)
        return control.progress if control is not None else self.base.progress(job_id)

    def phase(self, job_id: str) -> Phase | None:
        return Phase.simulating if job_id in self._jobs else self.base.phase(job_id)

    def __getattr__(self, name: str) -> Any:
        if name == "base":  # not set yet (unpickling, a failed __init__): no recursion
            raise AttributeError(name)
        return getattr(self.base, name)  # the pool's own, for tests and tools that look

    def submit_chunk(self, chunk: ChunkSpec) -> Any:
        return self.base.submit_chunk(chunk)

    def slots(self) -> int:
        return self.base.slots()

    def started(self, job_id: str) -> bool:
        return job_id in self._jobs or self.base.started(job_id)

    def kill(self, job_id: str, reason: str) -> bool:
        """A coordinator is a thread here, not a worker to kill: it keeps the deadline
        itself and stops its chunks (their flag) when it passes."""
        return False if job_id in self._jobs else self.base.kill(job_id, reason)

    def cancel(self, job_id: str, future: Any) -> None:
        control = self._jobs.get(job_id)
        if control is not None:
            control.cancel.set()
        self.base.cancel(job_id, future)  # the flag every chunk of the job reads

    def forget(self, job_id: str) -> None:
        self._jobs.pop(job_id, None)
        self.base.forget(job_id)

    def reset(self) -> Any:
        with self._reset_lock:  # the runner's thread and coordinators may both ask
            return self.base.reset()

    def close(self) -> None:
        for control in list(self._jobs.values()):
            control.closing = True
            control.cancel.set()
        self._threads.shutdown(wait=False, cancel_futures=True)
        if self.owns_base:
            self.base.close()
