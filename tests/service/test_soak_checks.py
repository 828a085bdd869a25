"""The soak's end checks (bench/soak_checks.py) on a real data folder: clean after real
jobs, and each kind of damage the soak must catch is reported (the checks can fail)."""

from __future__ import annotations

import duckdb

from bench.soak_checks import check_store
from service.jobs.work.job import run_id_for
from tests.service.helpers import job

SIM = {"duration_s": 20, "sample_hz": 10}
OPT = {"formation": "soft", "torque_nm": [4200, 6000], "wob_n": [58000, 65000], "duration_s": 20,
       "sample_hz": 5}  # fmt: skip


def test_the_checks_pass_on_real_jobs_and_catch_each_kind_of_damage(make_service) -> None:
    svc = make_service(own_pool=True)  # whatever earlier tests left the shared pool in
    ids = {}
    for key, path, body in (("k-sim", "/v1/simulations", SIM), ("k-opt", "/v1/optimisations", OPT)):
        r = svc.client.post(path, json=body, headers={"Idempotency-Key": key})
        assert r.status_code == 202, r.text
        ids[key] = r.json()["id"]
    svc.drain()
    assert all(job(svc, j)["status"] == "succeeded" for j in ids.values())
    data = svc.settings.data_dir
    svc.close()  # the checks open the file as another process would: the server stopped

    accepted = {k: {v} for k, v in ids.items()}
    clean = check_store(data, accepted)
    assert clean.violations == []
    assert (clean.runs, clean.cells, clean.archives) == (5, 4, 5)
    assert clean.jobs_by_status == {"succeeded": 2} and clean.attempts == {1: 2}
    assert clean.archive_messages > 0

    archive = data / "archive"
    sim_file = archive / f"run-{run_id_for(ids['k-sim'], 0)}.mcap"
    whole = sim_file.read_bytes()
    sim_file.write_bytes(whole[: len(whole) // 2])  # truncated
    (archive / f"run-{run_id_for(ids['k-opt'], 3)}.mcap").unlink()  # a row without its file
    (archive / "run-0123456789abcdef.mcap").write_bytes(whole)  # an orphan
    (archive / ".run-x.mcap.abc.tmp").write_bytes(b"\0")  # an unfinished write
    db = duckdb.connect(str(data / "stickslip.duckdb"))
    try:
        db.execute("UPDATE jobs SET status = 'running' WHERE id = ?", [ids["k-opt"]])
    finally:
        db.close()
    accepted["k-sim"].add("another-id")  # one key answered with two jobs
    accepted["k-lost"] = {"never-stored"}  # a 202 the database does not know

    bad = "\n".join(check_store(data, accepted).violations)
    assert f"job {ids['k-opt']} is still running" in bad
    assert f"{sim_file.name} has {len(whole) // 2} bytes" in bad
    assert f"{sim_file.name} does not read" in bad
    assert f"run-{run_id_for(ids['k-opt'], 3)}.mcap is missing" in bad
    assert "an orphan file in the archive folder: run-0123456789abcdef.mcap" in bad
    assert "a leftover temporary file in the archive folder: .run-x.mcap.abc.tmp" in bad
    assert "key k-sim was answered with 2 different job ids" in bad
    assert "key k-lost was accepted (202) but no job has it" in bad
    # a running job's rows: it is not succeeded, yet holds runs and cells
    assert f"job {ids['k-opt']} is running but has 4 runs, 4 cells" in bad
