"""A calibration spread over every worker: the same fit as one process, whatever is lost.

The truth each job is held to is simcore's ``calibrate()`` run serially in this process on
the same measurement (the request's CSV, read back) with the same seed: a fanned-out
calibration must give exactly its values (floats compared with ``==``), its loss and its
evaluation count. Clusters are real processes (``dask scheduler``, two single-thread
``dask worker``), killed with SIGKILL in the middle of a job.
"""

from __future__ import annotations

import io
import os
import signal
import time
from collections.abc import Iterator

import pytest
from mcap.reader import make_reader

from bench import cluster
from service.db import job_states, jobs_table
from service.jobs.coordinate.fanout import FanOut
from service.jobs.work.calibration import read_window
from service.jobs.work.job import JobSpec, run_id_for
from service.schemas.calibrations import CalibrationRequest
from simcore.spec.model_plain import case_from_model
from simcore.studies.calibrate import Calibration, CalibrationOptions, calibrate
from simcore.units import rpm_to_rad_s
from tests.service.helpers import (
    CALIBRATION_MAP,
    CALIBRATION_TEMPLATE,
    FANNED_OPT,
    calibration_request,
    cancelled_cleanly,
    control_of,
    job,
    run_until,
    stored_once,
    submit,
)

PORTS = iter(range(8901, 8949))  # this suite's schedulers: one port each, none reused


def surface_only(**over: object) -> dict:
    """The lab rig from its surface signals: the friction by the search, ki by the drive's
    law (the template's stiffness is the rig's: only what is fitted is unknown)."""
    lumped = {**CALIBRATION_TEMPLATE["string"]["lumped"], "stiffness_nm_per_rad": [10.0]}  # type: ignore[dict-item]
    body = calibration_request(fit=["mu_s", "mu_c", "ki"], model={**CALIBRATION_TEMPLATE, "string": {"lumped": lumped}},
                   **over)  # fmt: skip
    body["measurement"] = {**body["measurement"], "map": CALIBRATION_MAP[:3]}
    return body


def serial(body: dict) -> Calibration:
    """simcore's calibrate, in this process, on the request's measurement."""
    req = CalibrationRequest.model_validate(body)
    options = CalibrationOptions(
        popsize=req.popsize, maxiter=req.maxiter, local_nfev=req.local_nfev, seed=req.seed,
        warmup_s=req.warmup_s,
        stick_threshold_rad_s=None if req.stick_threshold_rpm is None
        else rpm_to_rad_s(req.stick_threshold_rpm),
    )  # fmt: skip
    return calibrate(case_from_model(req.model, 1.0), read_window(req), fit=req.fit,
                     bounds=req.bounds, options=options)  # fmt: skip


def same_fit(result: dict, cal: Calibration) -> None:
    assert {n: r["value"] for n, r in result["fitted"].items()} == cal.values
    assert {n: r["std"] for n, r in result["fitted"].items()} == {f.name: f.std for f in cal.fitted}
    assert result["loss"] == cal.loss and result["evaluations"] == cal.evaluations
    assert result["comparison"] == cal.comparison


def archived_once(svc, jid: str) -> None:
    runs = svc.state.db.rows("SELECT id, archive_bytes FROM runs WHERE job_id = ?", [jid])
    assert [r["id"] for r in runs] == [run_id_for(jid, 0)] and runs[0]["archive_bytes"] > 0
    files = {p.name for p in svc.settings.archive_dir.iterdir()}
    assert files == {f"run-{run_id_for(jid, 0)}.mcap"}
    r = svc.client.get(f"/v1/runs/{run_id_for(jid, 0)}/mcap")
    assert r.status_code == 200, r.text
    summary = make_reader(io.BytesIO(r.content)).get_summary()  # the mcap library reads it
    assert summary is not None and summary.statistics.message_count > 0


@pytest.fixture
def dask_service(make_service) -> Iterator:
    pytest.importorskip("distributed")
    with cluster.real_cluster(next(PORTS)) as address:
        yield make_service(address)


def workers_of(svc) -> dict[str, str]:
    """Dask worker name -> address."""
    info = svc.state.executor.base.client.scheduler_info()["workers"]
    return {str(w["name"]): a for a, w in info.items()}


@pytest.mark.dask
def test_two_dask_workers_give_the_serial_fit_and_both_run_chunks(dask_service) -> None:
    body = surface_only()
    jid = submit(dask_service, "/v1/calibrations", body)
    dask_service.drain(timeout_s=120)
    j = job(dask_service, jid)
    assert j["status"] == "succeeded", j["error"]
    same_fit(j["result"], serial(body))
    workers = j["result"]["execution"]["workers"]
    assert workers.get("w1", 0) >= 1 and workers.get("w2", 0) >= 1, workers
    archived_once(dask_service, jid)


@pytest.mark.dask
def test_a_dask_worker_killed_mid_calibration_costs_only_its_chunks(dask_service) -> None:
    # a generation is a chunk of 16 simulations per worker, ~0.5 s each (20 s of warm-up): a
    # worker killed while it runs one is all but sure to lose it (a chunk not begun is no retry)
    body = surface_only(popsize=16, maxiter=3, warmup_s=20.0)
    client = dask_service.state.executor.base.client
    pids = cluster.worker_pids(client)
    w1 = workers_of(dask_service)["w1"]
    jid = submit(dask_service, "/v1/calibrations", body)

    def executing() -> set[str]:
        keys = client.run(lambda dask_worker: {str(t.key) for t in dask_worker.state.executing},
                          workers=[w1])  # fmt: skip
        return keys[w1]

    def w1_busy() -> bool:  # it delivered a chunk, and has been running another a while
        c = control_of(dask_service, jid)
        if c is None or c.tasks["w1"] < 1 or not (now := executing()):
            return False
        time.sleep(0.1)  # past the chunk's first moments (it counts its attempt there)
        return bool(now & executing())

    run_until(dask_service, jid, w1_busy)
    os.kill(pids["w1"], signal.SIGKILL)
    dask_service.drain(timeout_s=120)
    j = job(dask_service, jid)
    assert j["status"] == "succeeded", j["error"]
    assert j["attempts"] == 1  # only the lost chunks ran again, not the job
    execution = j["result"]["execution"]
    assert execution["retried"] >= 1, execution
    assert execution["workers"]["w1"] >= 1 and execution["workers"]["w2"] >= 1, execution
    same_fit(j["result"], serial(body))
    archived_once(dask_service, jid)


def test_a_pool_process_killed_mid_calibration_costs_only_its_chunks(make_service) -> None:
    svc = make_service(own_pool=True)
    body = surface_only(popsize=16)
    jid = submit(svc, "/v1/calibrations", body)
    pool = svc.state.executor.base._pool  # no public way to see its work in flight

    def busy() -> bool:  # a chunk delivered, and another in flight: the kill loses it
        c = control_of(svc, jid)
        return c is not None and bool(c.tasks) and bool(pool._pending_work_items)

    run_until(svc, jid, busy)
    victim = next(iter(pool._processes.values()))
    os.kill(victim.pid, signal.SIGKILL)
    svc.drain(timeout_s=120)
    j = job(svc, jid)
    assert j["status"] == "succeeded", j["error"]
    assert j["attempts"] == 1
    execution = j["result"]["execution"]
    assert execution["retried"] >= 1 and len(execution["workers"]) >= 2, execution
    same_fit(j["result"], serial(body))
    archived_once(svc, jid)


def test_a_cancel_reaches_every_chunk_of_a_calibration(service) -> None:
    jid = submit(service, "/v1/calibrations", surface_only(popsize=16, maxiter=200))
    run_until(service, jid, lambda: (c := control_of(service, jid)) is not None and c.tasks)
    cancelled_cleanly(service, jid, within_s=2.0, quick_s=5.0)


def test_a_second_attempt_resumes_a_calibration_from_the_ledger(service) -> None:
    """What a restarted API does with an interrupted calibration: the job stays running
    between the two attempts (nothing is committed), so the ledger keeps every chunk of the
    first, and the second runs none of them again."""
    fanned: FanOut = service.state.executor
    jid = submit(service, "/v1/calibrations", surface_only())
    assert job_states.claim(service.state.db, jid)  # running, as the runner would leave it
    row = jobs_table.get_job(service.state.db, jid)
    spec = JobSpec(job_id=jid, kind="calibration", spec=row["spec"], epoch_ns=row["epoch_ns"])
    first = fanned.submit(spec).result(timeout=120)
    assert first.ok, first.error
    fanned.forget(jid)
    again = fanned.submit(spec).result(timeout=120)
    assert again.ok, again.error
    ran, resumed = first.result.pop("execution"), again.result.pop("execution")
    assert resumed["tasks"] == 0 and resumed["resumed"] == ran["tasks"] > 0
    assert again.result == first.result  # every value, the comparison, the run id
    assert [r.row for r in again.runs] == [r.row for r in first.runs]
    same_fit(again.result, serial(surface_only()))


def test_an_api_stopping_mid_job_keeps_the_archives_it_resumes_from(make_service) -> None:
    """A stop (not a cancel) leaves the job running: the chunks it finished are in the
    ledger, and so must their archives stay for the next start to resume from."""
    svc = make_service(own_pool=True)
    jid = submit(svc, "/v1/optimisations", FANNED_OPT)
    run_until(svc, jid, lambda: (c := control_of(svc, jid)) is not None and c.tasks)
    coordinator = svc.state.runner._inflight[jid].future
    svc.close()
    assert coordinator.result(timeout=60).cancelled  # it stopped with the API
    kept = {p.name for p in svc.settings.archive_dir.iterdir()}
    assert kept  # the finished chunks' archives, for the next start
    again = make_service(own_pool=True)  # the same data folder
    again.drain(timeout_s=120)
    j = job(again, jid)
    assert j["status"] == "succeeded", j["error"]
    assert j["result"]["execution"]["resumed"] >= 1
    stored_once(again, jid)  # every archive there, none left over


def test_the_workers_field_is_refused_naming_it_and_stored_jobs_with_it_still_run(
    service,
) -> None:
    r = service.client.post("/v1/calibrations", json={**surface_only(), "workers": 2})
    assert r.status_code == 422, r.text
    (err,) = r.json()["detail"]
    assert err["loc"][-1] == "workers" and "every worker of the service" in err["msg"]
    stored = {**CalibrationRequest.model_validate(surface_only()).model_dump(mode="json"),
              "workers": 1}  # fmt: skip
    assert CalibrationRequest.of_stored(stored).fit == ["mu_s", "mu_c", "ki"]
