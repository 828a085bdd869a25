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
import threading
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor
from concurrent.futures import TimeoutError as FutureTimeout
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path
from typing import Any

from ..processes import die_with_parent, limit_memory
from ..refused import Refused
from .limits import UploadLimits, UploadTooLarge
from .upload import MeasureOptions, UploadOutcome, UploadRead, read_upload

FOLDER_PREFIX = "stickslip-upload-"
RETRY_AFTER_S = 1
# a worker's start (spawn, imports: seconds on a busy machine) is not the read's time
STARTUP_S = 120.0
SPAWNER = "stickslip-upload-spawner"


def _vm_size_mb() -> int:
    with contextlib.suppress(OSError, ValueError):
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("VmSize:"):
                return int(line.split()[1]) // 1024
    return 0


def _worker_init(parent_pid: int, memory_mb: int) -> None:
    """Read one small file through every step (loading the readers, DuckDB's threads, the
    figures' code), then cap the address space at what that took plus ``memory_mb``."""
    folder = tempfile.mkdtemp(prefix=FOLDER_PREFIX)
    try:
        Path(folder, "warm.csv").write_bytes(
            b"t,x\n" + b"".join(b"%d,%d\n" % (i, i % 3) for i in range(64))
        )
        read_upload(UploadRead(folder=folder, filename="warm.csv", map=("bit_speed=x:rpm", "time=t:s"),
                               limits=UploadLimits(), measure=MeasureOptions()))  # fmt: skip
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    import duckdb

    con = duckdb.connect()  # a second connection's threads, as inspection and reader take
    con.execute("SELECT 1").fetchall()
    base = _vm_size_mb()
    con.close()
    if memory_mb > 0:
        limit_memory(base + memory_mb)
    die_with_parent(parent_pid)


def _ready() -> int:
    return os.getpid()


class _Worker:
    def __init__(self, memory_mb: int, spawner: ThreadPoolExecutor) -> None:
        self.memory_mb = memory_mb
        self.spawner = spawner
        self.pool = self._new()
        self.started = False

    def start(self) -> None:
        """Wait until the process is up and capped (once per process). It is spawned from
        the pool's own long-lived thread: the kernel's parent-death signal (set by
        :func:`~service.processes.die_with_parent`) follows the *thread* that forked,
        and a request's thread ends when idle, killing the reader it spawned."""
        if self.started:
            return
        if threading.current_thread().name.startswith(SPAWNER):
            first = self.pool.submit(_ready)
        else:
            first = self.spawner.submit(self.pool.submit, _ready).result(timeout=STARTUP_S)
        first.result(timeout=STARTUP_S)
        self.started = True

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
        self.started = False
        self.spawner.submit(self.start)  # up again before the next upload needs it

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
        self._spawner = ThreadPoolExecutor(1, thread_name_prefix=SPAWNER)
        self._all = [_Worker(limits.memory_mb, self._spawner) for _ in range(workers)]
        for w in self._all:
            self._idle.put(w)

    def warm(self, *, wait: bool = False) -> None:
        """Start every worker now (returns at once unless ``wait``; the first uploads then
        find them up)."""
        started = [self._spawner.submit(w.start) for w in self._all]
        for future in started if wait else ():
            future.result()

    def read(self, data: bytes, filename: str, **options: Any) -> Any:
        """The series (or the log's report and figures, with ``measure``) of the file ``data``, named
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
        try:
            worker.start()
        except (FutureTimeout, BrokenProcessPool):
            worker.kill()
            raise Refused(503, "the upload reader could not start; retry later",
                          RETRY_AFTER_S) from None  # fmt: skip
        try:
            future = worker.pool.submit(read_upload, job)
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
        self._spawner.shutdown(wait=False, cancel_futures=True)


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
