"""Fan-out of a 1,600-cell stability map over workers.

A 40 x 40 map (soft formation, the case-study string, 300 s per cell as in the paper, no series) run by
``simcore.sweep(..., map_cells=ChunkMap)``: the service's own coordinator, chunking and
gathering, on (a) the local process pool of 2 processes and (b) a real ``dask scheduler``
with 1, then 2, ``dask worker --nworkers 1 --nthreads 1`` processes on loopback. The
baseline, measured in the same run, is the same map in this process on one thread
(``simcore.sweep(..., workers=1)``). Medians of ``REPEATS``; every map is checked to give
the baseline's cells. Then the overhead per task: empty chunks submitted one at a time
(round trip) and all at once (pipelined), per executor.

On this 2-core machine shared with other work, 2 workers can at best double 1 worker.
"""

from __future__ import annotations

import os
import statistics
import tempfile
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import replace
from pathlib import Path

from simcore import Grid, OutputOptions, SolverOptions, sweep
from simcore.spec.presets import case_study_of

REPEATS = 3
SIDE = 40  # 40 x 40 = 1,600 cells
DURATION_S = 300.0  # the paper's case-study duration
OVERHEAD_TASKS = 200
PORT = 8792


def the_map() -> tuple[object, Grid]:
    study = case_study_of("soft")
    assert study is not None
    template = replace(study.template, duration_s=DURATION_S)
    lo_t, hi_t = 3000.0, 5400.0
    lo_w, hi_w = 50_000.0, 95_000.0
    torques = tuple(lo_t + (hi_t - lo_t) * i / (SIDE - 1) for i in range(SIDE))
    wobs = tuple(lo_w + (hi_w - lo_w) * i / (SIDE - 1) for i in range(SIDE))
    return template, Grid(torques, wobs)


def median_s(run: Callable[[], object]) -> tuple[float, object]:
    times, last = [], None
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        last = run()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), last


def fanned(executor: object, template: object, grid: Grid) -> Callable[[], object]:
    from service.jobs.coordinate.chunk_map import ChunkMap, Control
    from service.jobs.work.job import JobSpec

    def run() -> object:
        job = JobSpec(job_id=f"bench-{time.monotonic_ns()}", kind="map", spec={}, epoch_ns=0)
        cells = ChunkMap(executor, job, Control(), Path(tempfile.gettempdir()), executor.reset)  # type: ignore[arg-type]
        try:
            return sweep(template, grid, map_cells=cells)  # type: ignore[arg-type]
        finally:
            executor.forget(job.job_id)  # type: ignore[attr-defined]

    return run


def overhead_ms(executor: object) -> tuple[float, float]:
    """(round trip, pipelined) milliseconds per empty chunk task."""
    from service.jobs.work.chunks import CellsWork, ChunkSpec
    from service.jobs.work.job import JobSpec

    job = JobSpec(job_id="bench-overhead", kind="map", spec={}, epoch_ns=0)
    empty = ChunkSpec(job, 1, 0, CellsWork((), SolverOptions(), OutputOptions(sample_hz=0.0), None))
    submit = executor.submit_chunk  # type: ignore[attr-defined]
    submit(empty).result()  # warm
    t0 = time.perf_counter()
    for _ in range(OVERHEAD_TASKS):
        submit(empty).result()
    serial = (time.perf_counter() - t0) / OVERHEAD_TASKS
    t0 = time.perf_counter()
    futures = [submit(empty) for _ in range(OVERHEAD_TASKS)]
    for f in futures:
        f.result()
    piped = (time.perf_counter() - t0) / OVERHEAD_TASKS
    executor.forget(job.job_id)  # type: ignore[attr-defined]
    return 1e3 * serial, 1e3 * piped


@contextmanager
def cluster(n_workers: int, port: int = PORT) -> Iterator[str]:
    """A real scheduler and ``n_workers`` single-thread worker processes on loopback, as the
    tests start them (``bench/cluster.py``) and docker-compose.yml does."""
    from .cluster import real_cluster

    with real_cluster(port, tuple(f"w{i + 1}" for i in range(n_workers))) as address:
        yield address


def on_each_executor(measure: Callable[[str, object], None], port: int = PORT) -> None:
    """``measure(label, executor)`` on the local pool of 2 processes, then on a real
    scheduler with 1, then 2, single-thread workers (each executor closed after)."""
    from service.jobs.coordinate.executors import DaskExecutor, LocalExecutor

    pool = LocalExecutor(2)
    try:
        measure("local_pool_2_processes", pool)
    finally:
        pool.close()
    for workers in (1, 2):
        with cluster(workers, port) as address:
            dask = DaskExecutor(address)
            try:
                measure(f"dask_{workers}_worker", dask)
            finally:
                dask.close()


def main() -> None:

    template, grid = the_map()
    n = grid.n_cells
    sweep(template, Grid(grid.values[:2], grid.wobs_n[:1]), workers=1)  # compile/load
    base_s, baseline = median_s(lambda: sweep(template, grid, workers=1))
    expected = [(c.regime, c.n_events) for c in baseline.cells]  # type: ignore[attr-defined]
    print(f"# {n} cells of {DURATION_S:.0f} s, median of {REPEATS}; baseline: this process,"
          " one thread")  # fmt: skip
    print(f"map_cells_per_s baseline_1_thread {n / base_s:.0f}")
    # a busy machine cannot give 2 processes 2 cores: read the ratios against this
    print(f"# load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores", flush=True)
    rows: dict[str, float] = {}

    def measure(label: str, executor: object) -> None:
        run = fanned(executor, template, grid)
        run()  # warm: the workers import and load the kernel
        # the baseline again, interleaved with the fanned runs: the load of a shared machine
        # drifts, and a ratio is only fair against a baseline measured beside it
        fan, base = [], []
        for _ in range(REPEATS):
            t0 = time.perf_counter()
            got = run()
            fan.append(time.perf_counter() - t0)
            assert [(c.regime, c.n_events) for c in got.cells] == expected, label  # type: ignore[attr-defined]
            t0 = time.perf_counter()
            sweep(template, grid, workers=1)
            base.append(time.perf_counter() - t0)
        wall, beside = statistics.median(fan), statistics.median(base)
        rows[label] = wall
        print(f"map_cells_per_s {label} {n / wall:.0f} baseline_beside {n / beside:.0f}"
              f" ratio_vs_baseline {beside / wall:.2f}", flush=True)  # fmt: skip
        trip, piped = overhead_ms(executor)
        print(f"task_overhead_ms {label} round_trip {trip:.2f} pipelined {piped:.2f}", flush=True)
        client = getattr(executor, "client", None)
        if client is not None:  # what Dask itself costs, for comparison
            t0 = time.perf_counter()
            for _ in range(OVERHEAD_TASKS):
                client.submit(int, 0, pure=False).result()
            bare = 1e3 * (time.perf_counter() - t0) / OVERHEAD_TASKS
            print(f"task_overhead_ms {label} bare_dask_round_trip {bare:.2f}", flush=True)

    on_each_executor(measure)
    print(f"# load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print(f"ratio dask_2_worker_vs_1_worker {rows['dask_1_worker'] / rows['dask_2_worker']:.2f}")
    print(f"ratio dask_2_worker_vs_local_pool_2 "
          f"{rows['local_pool_2_processes'] / rows['dask_2_worker']:.2f}")  # fmt: skip


if __name__ == "__main__":
    main()
