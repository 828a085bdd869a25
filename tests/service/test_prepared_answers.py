"""Answers over new results are prepared before the change is counted (service/db/database.py,
service/api/cache.py): while they are computed, readers are served the previous answers at
once; from the count on, the new ones without computing; and a job is reported succeeded
only once the runs list and the recommendation served include its results. And what
paused every read once the app served (loading numba, full collections over the start-up
objects) is done or frozen before it serves. Real DuckDB, the real app and pool."""

from __future__ import annotations

import gc
import subprocess
import sys
import threading
import time

import anyio

from service.api.app import create_app
from service.api.cache import ReadCache
from service.config import Settings
from service.db import Database, jobs_table
from service.jobs.work.job import run_id_for
from tests.service.helpers import SMALL_OPT, submit

from .conftest import migrated


def counting(db: Database, calls: list[str]):
    """An answer read from the database: the number of rows of t."""

    def compute() -> int:
        calls.append(threading.current_thread().name)
        row = db.row("SELECT count(*) AS n FROM t")
        assert row is not None
        return int(row["n"])

    return compute


def test_readers_get_the_previous_answer_at_once_while_the_new_one_is_prepared(
    tmp_path,
) -> None:
    db = Database(tmp_path / "p.duckdb")
    with db.transaction(changes="none") as conn:
        conn.execute("CREATE TABLE t (x INTEGER)")
    cache = ReadCache(db)
    db.preparers.append(cache.prepare)
    calls: list[str] = []
    count = counting(db, calls)
    preparing, release = threading.Event(), threading.Event()

    def held() -> int:  # the same answer, held while the committing thread prepares it
        if threading.current_thread().name == "writer":
            preparing.set()
            release.wait(10)
        return count()

    assert cache.get("n", held) == 0 and calls == ["MainThread"]

    def write() -> None:
        with db.transaction(changes="added") as conn:
            conn.execute("INSERT INTO t VALUES (1)")

    writer = threading.Thread(target=write, name="writer")
    writer.start()
    assert preparing.wait(10)
    # committed (another cursor reads it), not counted yet: the previous answer, at once
    assert db.row("SELECT count(*) AS n FROM t") == {"n": 1}
    t0 = time.perf_counter()
    assert cache.get("n", held) == 0
    assert time.perf_counter() - t0 < 0.5 and calls == ["MainThread"]  # no reader computed
    release.set()
    writer.join(10)
    assert cache.get("n", held) == 1  # prepared by the writer: no reader computes it
    assert calls == ["MainThread", "writer"] and cache.prepared == 1
    db.close()


def test_only_answers_asked_since_the_last_change_are_prepared(tmp_path) -> None:
    db = Database(tmp_path / "p.duckdb")
    with db.transaction(changes="none") as conn:
        conn.execute("CREATE TABLE t (x INTEGER)")
    cache = ReadCache(db)
    db.preparers.append(cache.prepare)
    hot, cold = [], []
    assert cache.get("hot", counting(db, hot)) == 0 and cache.get("cold", counting(db, cold)) == 0
    with db.transaction(changes="added") as conn:
        conn.execute("INSERT INTO t VALUES (1)")
    assert (len(hot), len(cold)) == (2, 2)  # both asked before: both prepared
    assert cache.get("hot", counting(db, hot)) == 1 and len(hot) == 2
    with db.transaction(changes="added") as conn:
        conn.execute("INSERT INTO t VALUES (2)")
    assert (len(hot), len(cold)) == (3, 2)  # cold was not asked since: not prepared
    assert cache.get("cold", counting(db, cold)) == 2 and len(cold) == 3  # its reader computes it
    assert cache.get("hot", counting(db, hot)) == 2 and len(hot) == 3
    db.close()


def test_a_job_reads_succeeded_only_once_its_results_are_served(make_service) -> None:
    svc = make_service()
    first = submit(svc, "/v1/optimisations", SMALL_OPT)
    svc.drain()
    rec_url = "/v1/formations/soft/recommendation?strategy=max_rop"
    assert first in svc.client.get(rec_url).json()["job_ids"]
    assert len(svc.client.get("/v1/runs").json()["runs"]) == 4
    # the preparation made slow, so that a reader surely polls while it runs
    svc.state.db.preparers.append(lambda version: (time.sleep(0.5), lambda: None)[1])
    second = submit(svc, "/v1/optimisations", {**SMALL_OPT, "duration_s": 160})
    drained = threading.Thread(target=svc.drain)
    drained.start()
    committed_not_reported = 0
    while True:
        row = jobs_table.get_job(svc.state.db, second)  # the row first: committed before the view
        view = svc.client.get(f"/v1/jobs/{second}").json()
        if view["status"] == "succeeded":
            break
        assert row is not None and view["status"] in ("queued", "running"), view
        if row["status"] == "succeeded":
            assert view["phase"] == "storing"
            committed_not_reported += 1
        time.sleep(0.01)
    # read your writes: the list and the recommendation served include its results
    listed = {r["id"] for r in svc.client.get("/v1/runs").json()["runs"]}
    assert {run_id_for(second, i) for i in range(4)} <= listed
    assert second in svc.client.get(rec_url).json()["job_ids"]
    drained.join(60)
    assert committed_not_reported > 0  # the window was met, and the job was not reported


def test_a_deleted_run_is_gone_from_the_list_prepared_before_the_delete_answers(
    make_service,
) -> None:
    svc = make_service()
    job = submit(svc, "/v1/optimisations", SMALL_OPT)
    svc.drain()
    rid = run_id_for(job, 0)
    assert rid in {r["id"] for r in svc.client.get("/v1/runs").json()["runs"]}
    prepared, misses = svc.state.cache.prepared, svc.state.cache.misses
    assert svc.client.delete(f"/v1/runs/{rid}").status_code == 204
    listed = {r["id"] for r in svc.client.get("/v1/runs").json()["runs"]}
    assert rid not in listed and len(listed) == 3
    assert svc.state.cache.prepared > prepared and svc.state.cache.misses == misses


def test_the_compiled_kernel_is_loaded_before_the_server_serves(tmp_path) -> None:
    """Not under the first submission (its cost estimate chooses an integrator): loading
    numba holds the GIL for about half a second, every read waiting. A fresh process."""
    data = migrated(tmp_path / "data")
    code = (
        "import sys\n"
        "from service.api.app import build_state\n"
        "from service.config import Settings\n"
        f"state = build_state(Settings(data_dir={str(data)!r}, workers=1))\n"
        "print('numba' in sys.modules)\n"
        "state.close()\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["True"]


def test_a_serving_process_keeps_its_start_up_objects_out_of_the_collector(tmp_path) -> None:
    """A full collection pauses every thread; once the app serves, what it holds from its
    start (modules, numba, the app) is frozen, so a collection scans only what came after.
    Its own pool (warmed by the start, closed with the app), not the session's."""
    app = create_app(Settings(data_dir=migrated(tmp_path / "data"), workers=1))

    async def serve() -> tuple[int, int]:
        async with app.router.lifespan_context(app):
            return gc.get_freeze_count(), len(gc.get_objects(generation=2))

    try:
        frozen, scanned = anyio.run(serve)
    finally:
        gc.unfreeze()
    assert frozen > 10 * max(scanned, 1), (frozen, scanned)
