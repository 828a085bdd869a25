"""Answers replayed for the same URL (service/api/replay.py): the same bytes as the route's,
a new answer once results land or runs are deleted, nothing kept that may still change
(a running job, a 404), and the token still asked for; an answer being computed is
computed once. Real DuckDB and the real pool."""

from __future__ import annotations

import threading

from service.api.cache import ReadCache
from service.db import Database
from service.jobs.work.job import run_id_for
from tests.service.helpers import BASE, SMALL_OPT, submit


def replay_of(svc):
    svc.client.get("/healthz")  # the middleware stack is built on the first request
    layer = svc.app.middleware_stack
    while type(layer).__name__ != "Replay":
        layer = layer.app
    return layer


def test_the_same_url_is_answered_with_the_same_bytes_until_results_land(make_service) -> None:
    svc = make_service()
    replay = replay_of(svc)
    first = submit(svc, "/v1/simulations", BASE)
    svc.drain()
    urls = ["/v1/runs", "/v1/runs?limit=5", f"/v1/runs/{run_id_for(first, 0)}", f"/v1/jobs/{first}"]
    answers = [svc.client.get(u) for u in urls]
    assert [a.status_code for a in answers] == [200] * 4
    hits = replay.hits
    again = [svc.client.get(u) for u in urls]
    assert replay.hits == hits + 4  # all four replayed ...
    assert [a.content for a in again] == [a.content for a in answers]  # ... byte for byte
    assert [a.headers["content-type"] for a in again] == ["application/json"] * 4
    second = submit(svc, "/v1/simulations", {**BASE, "wob_n": 90000})
    svc.drain()  # results landed: the lists change, the first run and job do not
    listed = svc.client.get("/v1/runs").json()["runs"]
    assert [r["id"] for r in listed] == [run_id_for(first, 0), run_id_for(second, 0)]
    assert svc.client.get(urls[2]).content == answers[2].content
    assert svc.client.get(urls[3]).content == answers[3].content


def test_a_recommendation_follows_the_newest_optimisation(make_service) -> None:
    svc = make_service()
    first = submit(svc, "/v1/optimisations", SMALL_OPT)
    svc.drain()
    url = "/v1/formations/soft/recommendation?strategy=max_rop"
    before = svc.client.get(url)
    assert before.status_code == 200 and svc.client.get(url).content == before.content
    assert first in before.json()["job_ids"]
    # the newest optimisation of the formation and string decides
    second = submit(svc, "/v1/optimisations", {**SMALL_OPT, "duration_s": 160})
    svc.drain()
    after = svc.client.get(url)
    assert after.status_code == 200 and second in after.json()["job_ids"]


def test_nothing_that_may_still_change_is_kept(make_service) -> None:
    svc = make_service()
    replay = replay_of(svc)
    queued = submit(svc, "/v1/simulations", BASE)
    assert svc.client.get(f"/v1/jobs/{queued}").json()["status"] == "queued"
    assert svc.client.get(f"/v1/runs/{run_id_for(queued, 0)}").status_code == 404
    hits = replay.hits
    svc.drain()
    assert svc.client.get(f"/v1/jobs/{queued}").json()["status"] == "succeeded"
    assert svc.client.get(f"/v1/runs/{run_id_for(queued, 0)}").status_code == 200
    assert replay.hits == hits  # neither the queued job nor the 404 was replayed
    rid = run_id_for(queued, 0)
    assert svc.client.get(f"/v1/runs/{rid}").status_code == 200
    assert svc.client.delete(f"/v1/runs/{rid}").status_code == 204
    assert svc.client.get(f"/v1/runs/{rid}").status_code == 404  # deleted: not replayed
    assert svc.client.get(f"/v1/jobs/{queued}").json()["run_ids"] == []


def test_a_replayed_url_still_needs_the_token(make_service) -> None:
    svc = make_service(api_token="t", protect_reads=True)
    auth = {"Authorization": "Bearer t"}
    assert svc.client.get("/v1/runs", headers=auth).status_code == 200
    assert svc.client.get("/v1/runs", headers=auth).status_code == 200  # replayed
    assert svc.client.get("/v1/runs").status_code == 401


def test_readers_of_an_answer_being_computed_wait_for_it(tmp_path) -> None:
    db = Database(tmp_path / "c.duckdb")
    cache = ReadCache(db)
    started, release, calls = threading.Event(), threading.Event(), []

    def slow() -> int:
        calls.append(1)
        started.set()
        release.wait(10)
        return db.generation

    got: list[int] = []
    first = threading.Thread(target=lambda: got.append(cache.get("k", slow)))
    first.start()
    started.wait(10)
    others = [threading.Thread(target=lambda: got.append(cache.get("k", slow))) for _ in range(3)]
    for t in others:
        t.start()
    release.set()
    for t in [first, *others]:
        t.join(10)
    assert got == [0, 0, 0, 0] and len(calls) == 1  # computed once, four answers
    db.changed()  # a new version: computed again
    assert cache.get("k", slow) == 1 and len(calls) == 2
    db.close()
