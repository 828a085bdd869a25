"""Uploaded measurements are read in worker processes of their own, capped in memory and time.

A measurement is decoded by DuckDB, scipy and the MCAP library; what a small file decodes
to is bounded by its headers first (:mod:`service.measured.inspect`), and the decoding by
this pool: each worker's address space is capped at what it holds once warm plus
``UploadLimits.memory_mb`` (``RLIMIT_AS``, as job workers are capped), and a read running
past ``UploadLimits.timeout_s`` has its worker killed (SIGKILL: DuckDB's threads do not
stop for SIGTERM) and replaced. The API process only writes the bytes into a temporary
folder, waits and removes the folder, whatever happened.

Each worker is a one-process pool of its own, so killing one stops no other upload's read;
the workers start on first use (or :meth:`UploadPool.warm`), not with the app.
"""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import queue
import shutil
import signal
import tempfile
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures import TimeoutError as FutureTimeout
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path
from typing import Any

from ..measured.limits import UploadLimits, UploadTooLarge
from ..measured.upload import UploadOutcome, UploadRead, read_upload
from .capacity import Refused

FOLDER_PREFIX = "stickslip-upload-"
RETRY_AFTER_S = 1


def _vm_size_mb() -> int:
    with contextlib.suppress(OSError, ValueError):
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("VmSize:"):
                return int(line.split()[1]) // 1024
    return 0


def _worker_init(parent_pid: int, memory_mb: int) -> None:
    """Load the readers (and start DuckDB's threads), then cap the address space at what
    that took plus ``memory_mb``."""
    import duckdb
    import mcap.reader  # noqa: F401
    import scipy.io  # noqa: F401

    from .executors import die_with_parent
    from .limits import limit_memory

    con = duckdb.connect()
    con.execute("SELECT 1").fetchall()
    base = _vm_size_mb()
    con.close()
    if memory_mb > 0:
        limit_memory(base + memory_mb)
    die_with_parent(parent_pid)


def _ready() -> int:
    return os.getpid()


class _Worker:
    def __init__(self, memory_mb: int) -> None:
        self.memory_mb = memory_mb
        self.pool = self._new()

    def _new(self) -> ProcessPoolExecutor:
        return ProcessPoolExecutor(
            max_workers=1,
            mp_context=multiprocessing.get_context("spawn"),
            initializer=_worker_init,
            initargs=(os.getpid(), self.memory_mb),
        )

    def kill(self) -> None:
        """SIGKILL the process and start over with a fresh pool (spawned on next use)."""
        procs = list((self.pool._processes or {}).values())  # no public way to reach them
        for proc in procs:
            if proc.pid is not None:
                with contextlib.suppress(ProcessLookupError):
                    os.kill(proc.pid, signal.SIGKILL)
        self.pool.shutdown(wait=False, cancel_futures=True)
        for proc in procs:
            proc.join(timeout=5)
        self.pool = self._new()

    def close(self) -> None:
        procs = list((self.pool._processes or {}).values())
        self.pool.shutdown(wait=False, cancel_futures=True)
        for proc in procs:
            proc.terminate()
        for proc in procs:
            proc.join(timeout=5)


class UploadPool:
    """``workers`` capped processes reading uploads, one upload each at a time."""

    def __init__(self, limits: UploadLimits, workers: int = 2) -> None:
        self.limits = limits
        self._idle: queue.Queue[_Worker] = queue.Queue()
        self._all = [_Worker(limits.memory_mb) for _ in range(workers)]
        for w in self._all:
            self._idle.put(w)

    def warm(self) -> None:
        """Start every worker now (returns at once; the first upload then finds them up)."""
        for w in self._all:
            w.pool.submit(_ready)

    def read(self, data: bytes, filename: str, **options: Any) -> Any:
        """The series (or figures, with ``figures_at_rad_s``) of the file ``data``, named
        ``filename`` (its suffix its type). Options are :class:`UploadRead`'s.

        Raises:
            UploadTooLarge: a limit passed (the file's headers, the memory cap, the time limit).
            ParameterError: a bad file or map, naming the field.
            Refused: every worker busy for as long as a read may take (503).
        """
        try:
            worker = self._idle.get(timeout=self.limits.timeout_s)
        except queue.Empty:
            raise Refused(
                503,
                f"all {len(self._all)} upload readers are busy (STICKSLIP_UPLOAD_WORKERS);"
                f" retry after {RETRY_AFTER_S} s",
                RETRY_AFTER_S,
            ) from None
        folder = tempfile.mkdtemp(prefix=FOLDER_PREFIX)
        try:
            Path(folder, filename).write_bytes(data)
            job = UploadRead(folder=folder, filename=filename, limits=self.limits, **options)
            return self._run(worker, job).unwrap()
        finally:
            shutil.rmtree(folder, ignore_errors=True)
            self._idle.put(worker)

    def _run(self, worker: _Worker, job: UploadRead) -> UploadOutcome:
        future = worker.pool.submit(read_upload, job)
        try:
            outcome: UploadOutcome = future.result(timeout=self.limits.timeout_s)
            return outcome
        except FutureTimeout:
            worker.kill()
            raise UploadTooLarge.time(self.limits) from None
        except BrokenProcessPool:
            # the process died under the cap (an allocation the runtime could not turn into
            # a MemoryError) or was killed; either way the file cost all it may
            worker.kill()
            raise UploadTooLarge.memory(self.limits) from None

    def close(self) -> None:
        for w in self._all:
            w.close()


def read_in_process(data: bytes, filename: str, limits: UploadLimits, **options: Any) -> Any:
    """:meth:`UploadPool.read` in this process (a job's worker, already capped), with the
    same inspection, temporary folder and messages."""
    folder = tempfile.mkdtemp(prefix=FOLDER_PREFIX)
    try:
        Path(folder, filename).write_bytes(data)
        job = UploadRead(folder=folder, filename=filename, limits=limits, **options)
        return read_upload(job).unwrap()
    finally:
        shutil.rmtree(folder, ignore_errors=True)


# the API process's pool, for jobs whose coordinator runs there (a calibration reads its
# measurement before it fans out); job workers read in-process under their own cap
_INSTALLED: list[UploadPool] = []


def install(pool: UploadPool) -> None:
    _INSTALLED.insert(0, pool)


def uninstall(pool: UploadPool) -> None:
    with contextlib.suppress(ValueError):
        _INSTALLED.remove(pool)


def read_measurement(data: bytes, filename: str, limits: UploadLimits, **options: Any) -> Any:
    """Through the installed pool if this process has one (its limits are the server's),
    else in this process under ``limits``."""
    if _INSTALLED:
        return _INSTALLED[0].read(data, filename, **options)
    return read_in_process(data, filename, limits, **options)


__all__ = [
    "FOLDER_PREFIX",
    "UploadPool",
    "install",
    "read_in_process",
    "read_measurement",
    "uninstall",
]
