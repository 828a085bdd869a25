"""Capacity limits (queue, archive budget, free-space floor), deleting runs and retention,
and the HTTP answers a client meets at the edges (415, empty Idempotency-Key, busy 503,
protected reads, honest queued state). Real DuckDB files and the real pool."""

from __future__ import annotations

import asyncio
from datetime import timedelta

import httpx

from service.api.middleware import ConcurrencyLimit
from service.db import jobs_table, runs_table
from tests.service.helpers import BASE, job, submit


def test_a_full_queue_is_a_503_with_retry_after(make_service) -> None:
    svc = make_service(max_queued_jobs=2)
    submit(svc, "/v1/simulations", BASE)
    submit(svc, "/v1/simulations", BASE)
    r = svc.client.post("/v1/simulations", json=BASE)
    assert r.status_code == 503 and r.headers["retry-after"] == "5"
    assert "2 jobs are waiting" in r.json()["detail"] and "STICKSLIP_MAX_QUEUED_JOBS" in r.text
    svc.drain()
    assert svc.client.post("/v1/simulations", json=BASE).status_code == 202  # drained: room


def test_archive_budget_and_free_space_floor_are_507(make_service) -> None:
    svc = make_service(archive_budget_bytes=1)
    first = submit(svc, "/v1/simulations", BASE)
    svc.drain()
    assert job(svc, first)["status"] == "succeeded"
    r = svc.client.post("/v1/simulations", json=BASE)
    assert r.status_code == 507 and "STICKSLIP_ARCHIVE_BUDGET_BYTES" in r.json()["detail"]
    # a run kept without series writes no archive: still accepted
    assert svc.client.post("/v1/simulations", json={**BASE, "sample_hz": 0}).status_code == 202
    floor = make_service(data_dir=svc.settings.data_dir.parent / "floor", min_free_bytes=2**62)
    r = floor.client.post("/v1/simulations", json=BASE)
    assert r.status_code == 507 and "STICKSLIP_MIN_FREE_BYTES" in r.json()["detail"]


def test_delete_a_run_removes_row_and_archive_and_needs_the_token(make_service) -> None:
    svc = make_service(api_token="s3cret")
    auth = {"Authorization": "Bearer s3cret"}
    jid = svc.client.post("/v1/simulations", json=BASE, headers=auth).json()["id"]
    svc.drain()
    rid = job(svc, jid)["run_ids"][0]
    path = svc.settings.archive_dir / f"run-{rid}.mcap"
    assert path.is_file() and svc.client.get(f"/v1/runs/{rid}").status_code == 200  # cached
    assert svc.client.delete(f"/v1/runs/{rid}").status_code == 401
    assert svc.client.delete(f"/v1/runs/{rid}", headers=auth).status_code == 204
    assert not path.exists()
    assert svc.client.get(f"/v1/runs/{rid}").status_code == 404  # not the cached answer
    assert job(svc, jid)["run_ids"] == []
    assert svc.client.delete(f"/v1/runs/{rid}", headers=auth).status_code == 404


def test_retention_prunes_old_runs_and_their_archives(make_service) -> None:
    svc = make_service(retention_days=1)
    old, new = submit(svc, "/v1/simulations", BASE), submit(svc, "/v1/simulations", BASE)
    svc.drain()
    old_run, new_run = job(svc, old)["run_ids"][0], job(svc, new)["run_ids"][0]
    with svc.state.db.transaction() as conn:  # the first run is two days old
        conn.execute("UPDATE runs SET created_at = created_at - ? WHERE id = ?",
                     [timedelta(days=2), old_run])  # fmt: skip
    svc.state.runner._next_prune = 0.0
    svc.state.runner.step()
    assert runs_table.get_run(svc.state.db, old_run) is None
    assert not (svc.settings.archive_dir / f"run-{old_run}.mcap").exists()
    assert runs_table.get_run(svc.state.db, new_run) is not None
    assert (svc.settings.archive_dir / f"run-{new_run}.mcap").is_file()


def test_edges_415_empty_key_and_protected_reads(make_service) -> None:
    svc = make_service()
    r = svc.client.post(
        "/v1/simulations", content=b"torque=1", headers={"Content-Type": "text/plain"}
    )
    assert r.status_code == 415 and "application/json" in r.json()["detail"]
    r = svc.client.post("/v1/simulations", json=BASE, headers={"Idempotency-Key": ""})
    assert r.status_code == 422 and r.json()["detail"][0]["loc"][-1] == "Idempotency-Key"
    guarded = make_service(data_dir=svc.settings.data_dir.parent / "g", api_token="t",
                           protect_reads=True)  # fmt: skip
    assert guarded.client.get("/v1/runs").status_code == 401
    assert guarded.client.get("/v1/runs", headers={"Authorization": "Bearer t"}).status_code == 200
    assert guarded.client.get("/healthz").status_code == 200  # probes stay open


def test_a_claimed_job_not_yet_started_shows_queued(make_service) -> None:
    svc = make_service(max_in_flight=4)  # 4 handed to the 2 workers: 2 wait in the pool
    ids = [submit(svc, "/v1/simulations", {**BASE, "duration_s": 600, "wob_n": 90000 + i})
           for i in range(4)]  # fmt: skip
    svc.state.runner.step()
    assert {jobs_table.get_job(svc.state.db, i)["status"] for i in ids} == {"running"}
    shown = [job(svc, i)["status"] for i in ids]
    assert "queued" in shown  # two of them have no worker yet
    svc.drain()
    assert {job(svc, i)["status"] for i in ids} == {"succeeded"}


def test_past_the_concurrency_limit_requests_are_refused_at_once() -> None:
    release = asyncio.Event()

    async def slow_app(scope, receive, send) -> None:  # type: ignore[no-untyped-def]
        await release.wait()
        await send({"type": "http.response.start", "status": 200, "headers": []})
        await send({"type": "http.response.body", "body": b"ok"})

    limited = ConcurrencyLimit(slow_app, limit=2, max_lag_s=0)

    async def main() -> list[httpx.Response]:
        transport = httpx.ASGITransport(app=limited)  # type: ignore[arg-type]
        async with httpx.AsyncClient(transport=transport, base_url="http://t") as client:
            held = [asyncio.create_task(client.get("/v1/runs")) for _ in range(2)]
            await asyncio.sleep(0.05)
            refused = await client.get("/v1/runs")
            release.set()
            return [refused, *await asyncio.gather(*held)]

    refused, *served = asyncio.run(main())
    assert refused.status_code == 503 and refused.headers["retry-after"] == "1"
    assert "STICKSLIP_MAX_CONCURRENT_REQUESTS" in refused.json()["detail"]
    assert [r.status_code for r in served] == [200, 200]


def test_a_nan_is_named_as_such(make_service) -> None:
    svc = make_service()
    for text in ("NaN", "Infinity"):
        r = svc.client.post("/v1/simulations", content=f'{{"duration_s": {text}}}'.encode(),
                            headers={"Content-Type": "application/json"})  # fmt: skip
        assert r.status_code == 422 and r.json()["detail"][0]["loc"] == ["body", "duration_s"]
        assert "must be a finite number" in r.json()["message"], r.text
