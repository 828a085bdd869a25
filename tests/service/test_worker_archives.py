"""A worker that shares the API's filesystem writes its run's archive itself: the bytes
never pass through the API process. On Dask (no shared folder) they come back as bytes;
a worker that cannot write (read-only folder) hands them back too, for the API to store
or hold until the storage recovers. Real pool processes, archives read back whole by the
official mcap reader."""

from __future__ import annotations

from pathlib import Path

from mcap.reader import make_reader

from service.jobs.coordinate.kinds import serial_run
from service.jobs.work.job import JobSpec, run_id_for
from service.jobs.work.tasks import run_job
from tests.service.helpers import BASE, job, submit

SIM = {**BASE, "duration_s": 20, "sample_hz": 10}


def _messages(path: Path) -> int:
    with path.open("rb") as f:
        return sum(1 for _ in make_reader(f).iter_messages())


def test_a_pool_worker_writes_the_archive_and_returns_no_bytes(local_pool, tmp_path: Path) -> None:
    spec = JobSpec("w1", "simulation", SIM, epoch_ns=0, archive_dir=str(tmp_path))
    outcome = local_pool.submit(spec).result(timeout=120)
    assert outcome.ok, outcome.error
    (run,) = outcome.runs
    assert run.archive is None and run.written == str(tmp_path / f"run-{run_id_for('w1', 0)}.mcap")
    path = Path(run.written)
    assert path.stat().st_size == run.written_bytes > 0 and _messages(path) > 0
    assert [p.name for p in tmp_path.iterdir()] == [path.name]  # no temporary file left


def test_a_worker_that_cannot_write_hands_the_bytes_back(tmp_path: Path) -> None:
    # a folder that is a file: the write fails as on a read-only or vanished folder (root,
    # who runs CI containers, writes into read-only folders)
    folder = tmp_path / "not-a-folder"
    folder.write_bytes(b"")
    outcome = run_job(
        JobSpec("w2", "simulation", SIM, epoch_ns=0, archive_dir=str(folder)),
        run=serial_run("simulation"),
    )
    (run,) = outcome.runs
    assert outcome.ok and run.written is None and run.archive[:5] == b"\x89MCAP"
    assert [p.name for p in tmp_path.iterdir()] == [folder.name]


def test_the_service_on_a_local_pool_stores_the_workers_archive(service) -> None:
    jid = submit(service, "/v1/simulations", SIM)
    service.drain()
    j = job(service, jid)
    assert j["status"] == "succeeded", j["error"]
    run = service.client.get(f"/v1/runs/{j['run_ids'][0]}").json()
    path = service.settings.archive_dir / f"run-{j['run_ids'][0]}.mcap"
    assert run["archive_bytes"] == path.stat().st_size and _messages(path) > 0
    got = service.client.get(f"/v1/runs/{j['run_ids'][0]}/mcap")
    assert got.status_code == 200 and got.content == path.read_bytes()
