"""The start-up sweep of the archive folder: temporary files and archives without a run row
go, every file a row points to stays. Real files and a real (migrated) DuckDB file."""

from __future__ import annotations

import logging

import pytest

from service.jobs.work.job import run_id_for

SMALL = {"torque_nm": 10000, "wob_n": 97347, "duration_s": 10, "sample_hz": 10}


def test_recover_removes_leftovers_and_keeps_every_file_with_a_row(
    make_service, tmp_path, caplog: pytest.LogCaptureFixture
) -> None:
    data = tmp_path / "data"
    first = make_service(data_dir=data)
    archived = first.client.post("/v1/simulations", json=SMALL).json()["id"]
    unsampled = first.client.post("/v1/simulations", json={**SMALL, "sample_hz": 0}).json()["id"]
    first.drain()
    archive = first.settings.archive_dir
    kept_by_path = archive / f"run-{run_id_for(archived, 0)}.mcap"
    content = kept_by_path.read_bytes()
    assert content.startswith(b"\x89MCAP")
    # a run kept without series has a row but no archive_path: a file named after it stays
    kept_by_id = archive / f"run-{run_id_for(unsampled, 0)}.mcap"
    kept_by_id.write_bytes(b"not ours to judge")
    # what killed attempts leave: an archive renamed before its commit, an unfinished write
    orphan = archive / f"run-{run_id_for('f' * 32, 0)}.mcap"
    orphan.write_bytes(b"\x89MCAP orphan")
    temporary = archive / f".{orphan.name}.k3j2h1.tmp"
    temporary.write_bytes(b"half")
    other_tmp = archive / ".anything.tmp"
    other_tmp.write_bytes(b"")
    # files the runner never writes are not its to remove
    # (`stickslip measure --archive` into this folder among them: never a leftover)
    unrelated = [archive / "notes.txt", archive / "run-x.mcap.bak", archive / ".keep",
                 archive / "run-measured-rig.mcap", archive / "run-measured-rig.json"]  # fmt: skip
    for path in unrelated:
        path.write_text("someone else's")
    (archive / "subdir.tmp").mkdir()
    first.close()
    caplog.set_level(logging.WARNING, logger="stickslip.jobs")

    second = make_service(data_dir=data)  # build_state runs the runner's recover()

    left = {p.name for p in archive.iterdir()}
    assert left == {kept_by_path.name, kept_by_id.name, "subdir.tmp", *(p.name for p in unrelated)}
    assert kept_by_path.read_bytes() == content
    removed = [r.getMessage() for r in caplog.records if "removed leftover" in r.getMessage()]
    assert len(removed) == 3
    assert any(orphan.name in m and "no run row" in m for m in removed)
    assert any(temporary.name in m and "unfinished write" in m for m in removed)
    # the stored run is still served, and a second sweep finds nothing
    run = second.client.get(f"/v1/runs/{run_id_for(archived, 0)}").json()
    assert second.client.get(run["mcap_url"]).content == content
    assert second.state.runner.sweep_archives() == []


def test_recover_without_an_archive_folder(make_service, tmp_path) -> None:
    svc = make_service(data_dir=tmp_path / "fresh")
    assert not svc.settings.archive_dir.exists()
    assert svc.state.runner.recover() == 0
