"""The runner when things around a job fail: the database refuses an outcome, the executor
refuses a job. Real DuckDB files and real archives; the executor is the shared local pool
behind a thin wrapper that injects the fault."""

from __future__ import annotations

from typing import Any

from service.jobs.work.job import run_id_for
from tests.service.helpers import BASE, job, submit


class Corrupting:
    """The pool, but the first ``n`` outcomes carry a run row DuckDB refuses (a regime its
    CHECK constraint does not allow), as a task of another version might return."""

    def __init__(self, pool: Any, n: int) -> None:
        self.pool = pool
        self.n = n

    def __getattr__(self, name: str) -> Any:
        return getattr(self.pool, name)

    def submit(self, job: Any, **kw: Any) -> Any:
        future = self.pool.submit(job, **kw)
        outer = self

        class Future:
            def done(self) -> bool:
                return future.done()

            def cancel(self) -> bool:
                return future.cancel()

            def result(self) -> Any:
                outcome = future.result()
                if outer.n > 0 and outcome.runs:
                    outer.n -= 1
                    outcome.runs[0].row["regime"] = "wobbly"
                return outcome

        return Future()


def test_an_outcome_the_database_refuses_is_retried_and_leaves_no_file(make_service) -> None:
    svc = make_service()
    svc.state.runner.executor = Corrupting(svc.state.executor, 1)
    jid = submit(svc, "/v1/simulations", {**BASE, "sample_hz": 10})
    archive = svc.settings.archive_dir / f"run-{run_id_for(jid, 0)}.mcap"
    runner = svc.state.runner
    runner.step()
    # no second run until the first one's refusal is looked at: its worker would write the
    # same file again (a pool worker writes its archive itself)
    limit, runner.in_flight_limit = runner.in_flight_limit, 0
    while not job(svc, jid)["error"]:  # until the first outcome was refused
        runner.step()
    first = job(svc, jid)
    assert first["status"] == "queued" and "could not store" in first["error"], first
    assert not archive.exists()  # the refused attempt's archive was removed
    runner.in_flight_limit = limit
    svc.drain()
    j = job(svc, jid)
    assert j["status"] == "succeeded" and j["attempts"] == 2, j
    assert archive.is_file() and j["run_ids"] == [run_id_for(jid, 0)]
    assert not list(svc.settings.archive_dir.glob(".*.tmp"))


def test_an_outcome_refused_every_time_fails_the_job(make_service) -> None:
    svc = make_service()
    svc.state.runner.executor = Corrupting(svc.state.executor, 10)
    jid = submit(svc, "/v1/simulations", {**BASE, "duration_s": 20, "sample_hz": 10})
    svc.drain()
    j = job(svc, jid)
    assert j["status"] == "failed" and j["attempts"] == 3, j
    assert "could not store" in j["error"] and "Constraint" in j["error"]
    assert j["run_ids"] == [] and list(svc.settings.archive_dir.glob("*")) == []


class Refusing:
    """The pool, but ``submit`` raises while ``refuse`` is set (an executor unreachable)."""

    def __init__(self, pool: Any) -> None:
        self.pool = pool
        self.refuse = True
        self.calls = 0

    def __getattr__(self, name: str) -> Any:
        return getattr(self.pool, name)

    def submit(self, job: Any, **kw: Any) -> Any:
        self.calls += 1
        if self.refuse:
            raise OSError("executor unreachable")
        return self.pool.submit(job, **kw)


def test_a_refused_submission_is_no_attempt_and_is_retried_with_back_off(make_service) -> None:
    import time

    svc = make_service()
    runner = svc.state.runner
    runner.executor = refusing = Refusing(svc.state.executor)
    runner.submit_backoff_s = 0.1
    jid = submit(svc, "/v1/simulations", {**BASE, "sample_hz": 0})
    t0 = time.monotonic()
    while time.monotonic() - t0 < 1.0:  # the serving loop's rounds, faster than it polls
        runner.step()
        time.sleep(0.005)
    # asked at about 0, 0.1, 0.3, 0.7 s (doubling), not on every one of ~150 rounds
    assert 2 <= refusing.calls <= 5, refusing.calls
    j = job(svc, jid)
    assert j["status"] == "queued" and j["attempts"] == 0, j
    assert "could not submit" in j["error"]
    refusing.refuse = False
    svc.drain()
    j = job(svc, jid)
    assert j["status"] == "succeeded" and j["attempts"] == 1, j


def test_a_failed_archive_write_names_no_server_path(make_service) -> None:
    svc = make_service()
    jid = submit(svc, "/v1/simulations", BASE)
    # a folder where the run's archive goes: the rename onto it fails (EISDIR), not storage
    (svc.settings.archive_dir / f"run-{run_id_for(jid, 0)}.mcap").mkdir(parents=True)
    svc.drain()
    failed = job(svc, jid)
    assert failed["status"] == "failed" and failed["error"].startswith("archive failed: "), failed
    assert str(svc.settings.data_dir) not in failed["error"] and "/" not in failed["error"]
    assert failed["run_ids"] == [] and svc.client.get("/readyz").status_code == 200
