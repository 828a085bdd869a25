"""Jobs on both executors (local process pool, Dask cluster on 127.0.0.1), drained
deterministically: results, runs, archives, cells, recommendations, cancel, restart."""

from __future__ import annotations

import json
import threading
import time
from pathlib import Path
from typing import Any

from mcap.reader import make_reader

from service.db import jobs_table, runs_table
from service.jobs.work.job import run_id_for
from tests.service.helpers import BASE, SMALL_OPT, FlagAfter, job, submit


def test_simulation_job(make_service, executor_spec) -> None:
    svc = make_service(executor_spec)
    jid = submit(svc, "/v1/simulations", BASE)
    svc.drain()
    j = job(svc, jid)
    assert j["status"] == "succeeded", j["error"]
    assert j["progress"] == 1.0 and j["attempts"] == 1
    assert j["run_ids"] == [run_id_for(jid, 0)]
    # the result has the CLI's --json field names (the paper's base case sticks and slips)
    assert j["result"]["regime"] == "stick_slip" and j["result"]["drive"]["torque_nm"] == 10000
    assert {"ssi", "period_s", "events", "solver", "run_id"} <= set(j["result"])
    run = svc.client.get(f"/v1/runs/{j['run_ids'][0]}").json()
    assert run["regime"] == j["result"]["regime"] and run["ssi"] == j["result"]["ssi"]
    assert run["formation"] == "wang2023_base" and run["string"] == "wang2023"
    assert run["model_version"].startswith("stickslip-model/")
    assert run["result"]["events"] == j["result"]["events"]
    data = svc.client.get(run["mcap_url"]).content
    assert len(data) == run["archive_bytes"]
    path = svc.settings.archive_dir / f"run-{run['id']}.mcap"
    assert path.read_bytes() == data
    with open(path, "rb") as f:
        meta = list(make_reader(f).iter_metadata())
    assert meta, "archive has its metadata record"
    assert not list(svc.settings.archive_dir.glob(".*.tmp"))
    assert path.stat().st_mode & 0o777 == 0o644  # readable by a file server or a viewer
    part = svc.client.get(run["mcap_url"], headers={"Range": "bytes=100-199", "Origin": "http://x"})
    assert part.status_code == 206 and part.content == data[100:200]
    assert part.headers["content-range"] == f"bytes 100-199/{len(data)}"
    assert part.headers["access-control-allow-origin"] == "*"
    layout = svc.client.get(f"/v1/runs/{run['id']}/layout").json()
    assert "bit" in json.dumps(layout)
    listed = svc.client.get("/v1/runs", params={"job": jid}).json()["runs"]
    assert [r["id"] for r in listed] == j["run_ids"]
    assert svc.client.get("/v1/runs", params={"regime": "smooth"}).json()["runs"] == []
    events = svc.client.get(f"/v1/jobs/{jid}/events")
    assert events.headers["content-type"].startswith("text/event-stream")
    assert "event: end" in events.text and '"succeeded"' in events.text


def test_optimisation_job_archives_cells_and_recommends(make_service, executor_spec) -> None:
    svc = make_service(executor_spec)
    before = svc.client.get("/v1/formations/soft/recommendation")
    assert before.status_code == 404 and "POST /v1/optimisations" in before.json()["detail"]
    jid = submit(svc, "/v1/optimisations", SMALL_OPT)
    svc.drain()
    j = job(svc, jid)
    assert j["status"] == "succeeded", j["error"]
    res = j["result"]
    assert {"formation", "cells", "boundary", "recommendation", "provenance"} <= set(res)
    assert len(res["cells"]) == 4 and len(j["run_ids"]) == 4
    assert j["run_ids"] == [run_id_for(jid, i) for i in range(4)]
    for rid in j["run_ids"]:
        assert (svc.settings.archive_dir / f"run-{rid}.mcap").is_file()
    cells = svc.state.db.rows(
        "SELECT * FROM optimisation_cells WHERE job_id = ? ORDER BY cell_index", [jid]
    )
    assert [c["regime"] for c in cells] == [c["regime"] for c in res["cells"]]
    rec = svc.client.get("/v1/formations/soft/recommendation").json()
    # the stored grid supports the same point as simcore's own selection (min_change)
    assert (rec["torque_nm"], rec["wob_n"]) == (
        res["recommendation"]["torque_nm"],
        res["recommendation"]["wob_n"],
    )
    assert rec["regime"] == "smooth" and jid in rec["job_ids"] and rec["run_ids"]
    best = svc.client.get(
        "/v1/formations/soft/recommendation", params={"strategy": "max_rop"}
    ).json()
    smooth = [c for c in res["cells"] if c["regime"] == "smooth" and c["robust"]]
    # simcore's max_rop: a robust smooth cell, kept a margin above the boundary (so not
    # necessarily the fastest one; tests/service/test_recommend.py checks it against the CLI)
    assert (best["torque_nm"], best["wob_n"]) in {(c["torque_nm"], c["wob_n"]) for c in smooth}
    assert best["robust"] is True
    soft = next(
        f for f in svc.client.get("/v1/formations").json()["formations"] if f["name"] == "soft"
    )
    assert soft["n_runs"] == 4 and soft["n_cells"] == 4


def test_cells_without_archives_still_recommend_and_unsettled_runs_say_nothing(service) -> None:
    jid = submit(service, "/v1/optimisations", {**SMALL_OPT, "sample_hz": 0})
    service.drain()
    j = job(service, jid)
    assert j["status"] == "succeeded" and j["run_ids"] == [], j["error"]
    rec = service.client.get("/v1/formations/soft/recommendation").json()
    assert rec["run_ids"] == [] and rec["job_ids"] == [jid]
    cells = service.state.db.rows("SELECT settled FROM optimisation_cells WHERE job_id = ?", [jid])
    assert [c["settled"] for c in cells] == [c["settled"] for c in j["result"]["cells"]]
    assert all(c["settled"] for c in cells)  # 150 s is long enough on this grid
    # a run at the recommended point that ended too soon: still sticking, so 'stick_slip'
    # by the conservative reading, flagged not settled
    point = {"torque_nm": rec["torque_nm"], "wob_n": rec["wob_n"]}
    short = submit(service, "/v1/simulations", {"formation": "soft", "string": "wang2023_case_study",
                                                **point, "duration_s": 5, "sample_hz": 0})  # fmt: skip
    service.drain()
    rid = job(service, short)["run_ids"][0]
    run = service.client.get(f"/v1/runs/{rid}").json()
    assert run["regime"] == "stick_slip" and run["settled"] is False
    assert run["result"]["settled"] is False
    listed = service.client.get("/v1/runs", params={"job": short}).json()["runs"]
    assert [r["settled"] for r in listed] == [False]
    again = service.client.get("/v1/formations/soft/recommendation").json()
    assert again == rec  # the short run says nothing about the point
    # nor would it as a row stored before migration 0002 (settled unknown): recommendations
    # rest on the optimisation's own cells only (service/recommend.py)
    with service.state.db.transaction() as conn:
        conn.execute("UPDATE runs SET settled = NULL WHERE id = ?", [rid])
    assert service.client.get(f"/v1/runs/{rid}").json()["settled"] is None
    assert service.client.get("/v1/formations/soft/recommendation").json() == rec


def test_cancel_a_queued_job_it_never_starts(service) -> None:
    jid = submit(service, "/v1/simulations", BASE)
    r = service.client.delete(f"/v1/jobs/{jid}")
    assert r.status_code == 200 and r.json()["status"] == "cancelled"
    service.drain()
    j = job(service, jid)
    assert j["status"] == "cancelled" and j["attempts"] == 0 and j["run_ids"] == []


def test_cancel_a_running_optimisation(make_service, executor_spec) -> None:
    svc = make_service(executor_spec)
    grid = {"formation": "soft", "torque_nm": [3000 + 100 * i for i in range(16)],
            "wob_n": [93000, 86000, 79000, 72000, 65000], "duration_s": 300, "sample_hz": 5}  # fmt: skip
    jid = submit(svc, "/v1/optimisations", grid)
    svc.state.runner.step()  # claimed and handed to a worker
    assert job(svc, jid)["status"] == "running"
    assert svc.client.delete(f"/v1/jobs/{jid}").json()["status"] == "cancelled"
    svc.drain()
    j = job(svc, jid)
    assert j["status"] == "cancelled" and j["run_ids"] == []
    assert not list(svc.settings.archive_dir.glob("*.mcap"))
    # a finished job is left alone by DELETE
    done = submit(svc, "/v1/simulations", {**BASE, "sample_hz": 0})
    svc.drain()
    after = svc.client.delete(f"/v1/jobs/{done}").json()
    assert after["status"] == "succeeded", after


# about 1 s to simulate and 10 s to archive (360 000 samples, the archive budget)
LONG = {"duration_s": 3600, "sample_hz": 100}


def test_cancel_a_running_simulation_while_its_archive_is_built(
    make_service, executor_spec
) -> None:
    svc = make_service(executor_spec)
    runner = svc.state.runner
    jid = submit(svc, "/v1/simulations", LONG)
    deadline = time.monotonic() + 30
    while not runner.progress(jid):  # 0.5 once simulate returned: the archive is being built
        assert time.monotonic() < deadline, "the simulation did not finish"
        runner.step()
        time.sleep(0.02)
    cancelled_at = time.monotonic()
    assert svc.client.delete(f"/v1/jobs/{jid}").json()["status"] == "cancelled"
    svc.drain()  # returns once the task handed back its outcome: its worker is free
    assert time.monotonic() - cancelled_at < 1.5
    j = job(svc, jid)
    assert j["status"] == "cancelled" and j["run_ids"] == [] and j["attempts"] == 1
    assert runs_table.run_ids_of(svc.state.db, jid) == []
    archive = svc.settings.archive_dir
    assert not archive.exists() or list(archive.iterdir()) == []
    quick = submit(svc, "/v1/simulations", {**BASE, "sample_hz": 0})
    started = time.monotonic()
    svc.drain()
    assert job(svc, quick)["status"] == "succeeded" and time.monotonic() - started < 5


def test_restart_re_runs_interrupted_jobs_without_loss_or_duplicates(
    make_service, tmp_path: Path
) -> None:
    data = tmp_path / "restart"
    # four in flight on two workers: two of them wait in the pool, claimed but not started
    first = make_service(data_dir=data, own_pool=True, max_in_flight=4)
    ids = [submit(first, "/v1/simulations", {**BASE, "wob_n": 90000 + i}) for i in range(3)]
    opt = submit(first, "/v1/optimisations", SMALL_OPT)
    first.state.runner.step()  # all four claimed: 'running' in the database
    assert {jobs_table.get_job(first.state.db, i)["status"] for i in [*ids, opt]} == {"running"}
    # a crash after an archive was renamed but before its row was committed leaves a file
    orphan = first.settings.archive_dir / f"run-{run_id_for(ids[0], 0)}.mcap"
    orphan.parent.mkdir(parents=True, exist_ok=True)
    orphan.write_bytes(b"partial attempt")
    for proc in list(first.state.executor._pool._processes.values()):  # the workers die
        proc.kill()
    first.state.executor.close()  # ... and the API process with them: nothing is harvested
    first.state.db.close()
    first.state.close = lambda: None  # already closed

    second = make_service(data_dir=data)
    second.drain()
    for i in [*ids, opt]:
        j = job(second, i)
        assert j["status"] == "succeeded" and j["attempts"] == 2, j["error"]
        assert j["interruptions"] == 1  # the restart's re-run, not charged
    rows = second.state.db.rows("SELECT id, job_id, count(*) OVER (PARTITION BY id) AS n FROM runs")
    assert len(rows) == 3 + 4 and all(r["n"] == 1 for r in rows)
    assert orphan.read_bytes().startswith(b"\x89MCAP")
    files = sorted(p.name for p in second.settings.archive_dir.iterdir())
    assert files == sorted(f"run-{r['id']}.mcap" for r in rows)
    n_cells = second.state.db.row("SELECT count(*) AS n FROM optimisation_cells")["n"]
    assert n_cells == 4


def _left_running(svc: Any, job_id: str, *, attempts: int, interruptions: int) -> None:
    """What a process that died under the job leaves: the row running, its counts so far."""
    with svc.state.db.transaction() as conn:
        conn.execute(
            "UPDATE jobs SET status = 'running', attempts = ?, interruptions = ? WHERE id = ?",
            [attempts, interruptions, job_id],
        )


def test_a_restart_is_not_charged_as_an_attempt(make_service, tmp_path: Path) -> None:
    data = tmp_path / "charged"
    first = make_service(data_dir=data)
    jid = submit(first, "/v1/simulations", {**BASE, "sample_hz": 0})
    # run 1 lost its worker (charged), then the service stopped under run 2
    _left_running(first, jid, attempts=2, interruptions=0)
    first.close()
    second = make_service(data_dir=data)
    j = job(second, jid)
    assert j["status"] == "queued" and j["interruptions"] == 1, j
    runner = second.state.runner
    runner.step()  # run 3 claimed
    assert job(second, jid)["attempts"] == 3
    # its worker is lost too: the job's second own failure of three allowed, so it is retried
    runner._inflight.pop(jid).future.cancel()
    runner._retry_or_fail(jid, "a worker process died")
    assert job(second, jid)["status"] == "queued"
    second.drain()
    j = job(second, jid)
    assert j["status"] == "succeeded" and j["attempts"] == 4 and j["interruptions"] == 1, j


def test_a_job_interrupted_by_five_restarts_fails_saying_so(make_service, tmp_path: Path) -> None:
    from service.jobs.coordinate.runner import MAX_INTERRUPTIONS

    data = tmp_path / "looping"
    first = make_service(data_dir=data)
    jid = submit(first, "/v1/simulations", {**BASE, "sample_hz": 0})
    _left_running(first, jid, attempts=MAX_INTERRUPTIONS, interruptions=MAX_INTERRUPTIONS - 1)
    first.close()
    second = make_service(data_dir=data)
    second.drain()
    j = job(second, jid)
    assert j["status"] == "failed" and j["progress"] == 1.0, j
    assert j["error"] == f"interrupted by {MAX_INTERRUPTIONS} restarts of the service"
    assert j["interruptions"] == MAX_INTERRUPTIONS


def test_a_failing_task_records_its_error(service) -> None:
    # a spec that passed validation once but cannot run (e.g. written by an older version)
    jid = submit(service, "/v1/simulations", BASE)
    with service.state.db.transaction() as conn:
        conn.execute("UPDATE jobs SET spec = ? WHERE id = ?", [json.dumps({"wob_n": "heavy"}), jid])
    service.drain()
    j = job(service, jid)
    assert j["status"] == "failed" and "wob_n" in j["error"]
    assert j["progress"] == 1.0 and j["phase"] == "finished"  # over, not left at 0.999
    assert runs_table.run_ids_of(service.state.db, jid) == []


PHASES = ["queued", "simulating", "archiving", "storing", "finished"]


def test_progress_moves_through_archiving_and_storing(service) -> None:
    """A sampled run's progress moves while its archive is encoded and while it is stored,
    each under its own phase, in order, never backwards, and ends at 1."""
    from service.api.routes.jobs import job_view

    jid = submit(service, "/v1/simulations", {**BASE, "duration_s": 600, "sample_hz": 100})
    seen: list[tuple[str, float]] = []
    done = threading.Event()

    def poll() -> None:  # the runner stores in the thread that steps it: look from another
        while not done.is_set():
            view = job_view(service.state, jid)
            if not seen or seen[-1] != (view.phase, view.progress):
                seen.append((view.phase, view.progress))
            time.sleep(0.001)

    poller = threading.Thread(target=poll)
    poller.start()
    try:
        service.drain()
    finally:
        done.set()
        poller.join()
    final = job(service, jid)
    assert final["status"] == "succeeded" and (final["phase"], final["progress"]) == (
        "finished",
        1.0,
    )
    order = [PHASES.index(phase) for phase, _ in seen]
    assert order == sorted(order), seen
    progress = [p for _, p in seen]
    assert progress == sorted(progress), seen
    archiving = {p for phase, p in seen if phase == "archiving"}
    storing = {p for phase, p in seen if phase == "storing"}
    assert len(archiving) >= 3 and min(archiving) >= 0.5 and max(archiving) <= 0.9, seen
    assert storing and min(storing) >= 0.9 and max(storing) < 1.0, seen


def test_an_optimisation_task_stops_at_the_next_cell_once_cancelled() -> None:
    from service.jobs.coordinate.kinds import serial_run
    from service.jobs.work.job import JobSpec
    from service.jobs.work.tasks import run_job

    spec = JobSpec(
        job_id="a" * 32, kind="optimisation", spec={**SMALL_OPT, "sample_hz": 0}, epoch_ns=0
    )
    channel = FlagAfter(2)
    outcome = run_job(spec, channel, serial_run(spec.kind))
    assert outcome.cancelled and not outcome.ok and outcome.runs == []
    assert len(channel.reports) == 2  # no cell ran after the flag was seen
    uncancelled = FlagAfter(10**6)
    full = run_job(spec, uncancelled, serial_run(spec.kind))
    assert full.ok and len(full.cells) == 4 and 0 < max(uncancelled.reports) < 1
