"""An optimisation spread over every worker, and a worker lost in the middle of it.

The Dask test starts what ``docker-compose.yml`` starts, as separate processes on
loopback: ``dask scheduler`` and two ``dask worker --nworkers 1 --nthreads 1`` (with
their nannies). One worker is SIGKILLed once it has finished a chunk of the job; the job
must still store every cell exactly once, with tasks executed by both workers.
"""

from __future__ import annotations

import os
import signal
from collections.abc import Iterator

import pytest

from bench import cluster
from service.jobs.coordinate.executors import LocalExecutor
from service.jobs.work.chunks import chunk_bounds
from tests.service.helpers import (
    FANNED_OPT,
    cancelled_cleanly,
    control_of,
    job,
    run_until,
    stored_once,
    submit,
)

SCHEDULER_PORT = 8791


def test_chunks_cover_every_cell_once_and_scale_with_the_workers() -> None:
    for n, slots in [(1, 1), (7, 2), (1600, 1), (1600, 2), (1600, 64)]:
        bounds = chunk_bounds(n, slots, archive=False)
        assert [i for lo, hi in bounds for i in range(lo, hi)] == list(range(n))
        sizes = {hi - lo for lo, hi in bounds}
        assert max(sizes) == min(256, -(-n // (4 * slots)))  # ceil(n / 4 slots), capped
    assert len(chunk_bounds(1600, 2, archive=False)) == 8  # 4 per slot, 200 cells each
    assert max(hi - lo for lo, hi in chunk_bounds(1600, 2, archive=True)) == 8


def test_local_pool_fans_out_and_a_killed_process_costs_only_its_chunks(
    make_service,
) -> None:
    svc = make_service(own_pool=True)
    jid = submit(svc, "/v1/optimisations", FANNED_OPT)
    run_until(svc, jid, lambda: (c := control_of(svc, jid)) is not None and c.tasks)
    pool: LocalExecutor = svc.state.executor.base
    victim = next(iter(pool._pool._processes.values()))
    os.kill(victim.pid, signal.SIGKILL)
    svc.drain()
    j = job(svc, jid)
    assert j["status"] == "succeeded", j["error"]
    assert j["attempts"] == 1  # the job was not re-run: only the lost chunks were
    execution = j["result"]["execution"]
    assert execution["retried"] >= 1 and len(execution["workers"]) >= 2
    stored_once(svc, jid)


@pytest.fixture
def real_cluster() -> Iterator[str]:
    """``dask scheduler`` and two ``dask worker`` processes on loopback, as compose runs them."""
    pytest.importorskip("distributed")
    with cluster.real_cluster(SCHEDULER_PORT) as address:
        yield address


def worker_pids(svc) -> dict[str, int]:
    return cluster.worker_pids(svc.state.executor.base.client)


@pytest.mark.dask
def test_real_scheduler_two_workers_one_killed_mid_job(make_service, real_cluster) -> None:
    svc = make_service(real_cluster)
    pids = worker_pids(svc)
    assert set(pids) == {"w1", "w2"}
    jid = submit(svc, "/v1/optimisations", FANNED_OPT)
    # once w1 has delivered a chunk (so it executed tasks), kill it while the job runs
    run_until(svc, jid, lambda: (c := control_of(svc, jid)) is not None and c.tasks["w1"] >= 1)
    os.kill(pids["w1"], signal.SIGKILL)
    assert job(svc, jid)["status"] == "running"
    svc.drain(timeout_s=60)
    j = job(svc, jid)
    assert j["status"] == "succeeded", j["error"]
    assert j["attempts"] == 1
    workers = j["result"]["execution"]["workers"]
    assert workers["w1"] >= 1 and workers["w2"] >= 1, workers
    stored_once(svc, jid)


def test_cancel_reaches_every_chunk_and_leaves_no_archive(service) -> None:
    jid = submit(service, "/v1/optimisations", FANNED_OPT)
    run_until(service, jid, lambda: (c := control_of(service, jid)) is not None and c.tasks)
    seen = []
    run_until(
        service, jid, lambda: seen.append(service.state.runner.progress(jid)) or len(seen) > 3
    )
    assert 0 < seen[-1] < 1 and seen == sorted(seen)  # cells done over cells planned
    cancelled_cleanly(service, jid, within_s=5.0, quick_s=5.0)
