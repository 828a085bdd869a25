"""A real Dask cluster for the fan-out tests and benchmarks (test tooling, not shipped): ``dask scheduler`` and single-thread ``dask
worker`` processes on loopback, started as ``docker-compose.yml`` starts them (each worker
with its nanny, which starts it again when it dies)."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

# what docker-compose.yml gives its workers: glibc's malloc left to size its own trim and
# mmap thresholds (the nanny's MALLOC_TRIM_THRESHOLD_=65536 alone fixes the mmap threshold
# at its 128 kB start, and a long run's arrays are mapped and unmapped again and again:
# 1.7x slower than a plain process, bench_calibrate_fanout with 304 s runs)
WORKER_ENV = {
    "DASK_DISTRIBUTED__NANNY__PRE_SPAWN_ENVIRON": json.dumps(
        {"MALLOC_TRIM_THRESHOLD_": "134217728", "MALLOC_MMAP_THRESHOLD_": "33554432"}
    )
}


def _spawn(*args: str) -> subprocess.Popen:
    dask = Path(sys.executable).with_name("dask")
    return subprocess.Popen(
        [str(dask), *args], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
        start_new_session=True, env={**os.environ, **WORKER_ENV},
    )  # fmt: skip


@contextmanager
def real_cluster(port: int, names: tuple[str, ...] = ("w1", "w2")) -> Iterator[str]:
    """The cluster's ``dask://`` address while it runs; every process stopped after."""
    import distributed

    address = f"tcp://127.0.0.1:{port}"
    procs = [_spawn("scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard")]
    try:
        for name in names:
            procs.append(_spawn("worker", address, "--nworkers", "1", "--nthreads", "1",
                                "--name", name, "--no-dashboard"))  # fmt: skip
        with distributed.Client(address, timeout="30s") as client:
            client.wait_for_workers(len(names), timeout=40)
        yield "dask://" + address.removeprefix("tcp://")
    finally:
        for proc in procs:
            os.killpg(proc.pid, signal.SIGTERM)
        for proc in procs:
            try:
                proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)


def worker_pids(client: Any) -> dict[str, int]:
    """Dask worker name -> pid of the worker process (the nanny's child)."""
    pids = client.run(os.getpid)
    names = {a: w["name"] for a, w in client.scheduler_info()["workers"].items()}
    return {str(names[a]): pid for a, pid in pids.items()}
