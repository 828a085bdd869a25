"""A real server whose data folder is on a small file system that fills up or turns
read-only under it, and a start on a locked or read-only data folder.

The file system is a tmpfs mounted for the test (root only; skipped elsewhere)."""

from __future__ import annotations

import errno
import subprocess
import time
from collections.abc import Iterator
from pathlib import Path

import duckdb
import httpx
import pytest

from .conftest import STICKSLIP, Server, wait_for

LONG_ENOUGH = {"duration_s": 3600, "sample_hz": 20}  # a few seconds: simulate, then archive


@pytest.fixture
def small_disk(tmp_path: Path) -> Iterator[Path]:
    mnt = tmp_path / "disk"
    mnt.mkdir()
    made = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64m", "tmpfs", str(mnt)],
                          capture_output=True)  # fmt: skip
    if made.returncode != 0:
        pytest.skip("cannot mount a small file system here (needs root)")
    try:
        yield mnt
    finally:
        subprocess.run(["umount", "-l", str(mnt)], capture_output=True)


def fill(path: Path) -> Path:
    with open(path, "wb") as f:
        try:
            while True:
                f.write(b"\0" * 2**20)
                f.flush()
        except OSError as exc:
            assert exc.errno == errno.ENOSPC
    return path


def until(check, timeout_s: float = 20.0) -> None:  # type: ignore[no-untyped-def]
    deadline = time.monotonic() + timeout_s
    while not check():
        assert time.monotonic() < deadline, "condition not reached"
        time.sleep(0.2)


def test_a_full_disk_is_a_503_naming_it_and_everything_recovers(
    small_disk: Path, tmp_path: Path
) -> None:
    srv = Server(small_disk / "data", tmp_path / "server.log", STICKSLIP_MIN_FREE_BYTES="0")
    srv.migrate()
    srv.start()
    try:
        with httpx.Client(base_url=srv.url, timeout=30) as c:
            before = c.post("/v1/simulations", json=LONG_ENOUGH).json()["id"]
            until(lambda: c.get(f"/v1/jobs/{before}").json()["status"] == "running")
            filler = fill(small_disk / "filler")
            time.sleep(1.2)  # the write probe runs at most once a second
            r = c.post("/v1/simulations", json={"duration_s": 20})
            assert r.status_code == 503 and r.headers["content-type"] == "application/json"
            assert "storage unavailable: the disk is full" in r.json()["detail"]
            assert int(r.headers["retry-after"]) > 0
            ready = c.get("/readyz")
            assert ready.status_code == 503 and ready.json()["storage"] == "the disk is full"
            time.sleep(6)  # the job computed meanwhile: its outcome waits, it is not failed
            held = c.get(f"/v1/jobs/{before}").json()
            assert held["status"] == "running" and held["error"] is None, held
            filler.unlink()
            until(lambda: c.get("/readyz").status_code == 200)
            job = wait_for(c, [before])[before]
            assert job["status"] == "succeeded" and job["attempts"] == 1, job
            assert c.get(f"/v1/runs/{job['run_ids'][0]}").json()["mcap_url"]
            after = c.post("/v1/simulations", json={"duration_s": 20})
            assert after.status_code == 202
            assert wait_for(c, [after.json()["id"]])[after.json()["id"]]["status"] == "succeeded"
        log = srv.log.read_text()
        assert "Traceback" not in log
        assert 1 <= log.count("storage failed") <= 4 and "storage recovered" in log
    finally:
        srv.stop()


def test_an_optimisation_waits_out_a_full_disk_and_succeeds(
    small_disk: Path, tmp_path: Path
) -> None:
    """A fanned-out job's chunks come back while the disk is full: their archives wait in
    the coordinator (not a failed job, not a lost cell) and are written once space returns."""
    srv = Server(small_disk / "data", tmp_path / "server.log", STICKSLIP_MIN_FREE_BYTES="0")
    srv.migrate()
    srv.start()
    # four cells of one chunk each, every one a few seconds of simulating and archiving
    opt = {"formation": "soft", "torque_nm": [3000, 4500], "wob_n": [93000, 58000],
           "duration_s": 3600, "sample_hz": 20}  # fmt: skip
    try:
        with httpx.Client(base_url=srv.url, timeout=30) as c:
            jid = c.post("/v1/optimisations", json=opt).json()["id"]
            until(lambda: c.get(f"/v1/jobs/{jid}").json()["status"] == "running")
            filler = fill(small_disk / "filler")
            until(lambda: "its chunks wait until it can be written" in srv.log.read_text(), 60)
            held = c.get(f"/v1/jobs/{jid}").json()
            assert held["status"] == "running" and held["error"] is None, held
            filler.unlink()
            job = wait_for(c, [jid])[jid]
            assert job["status"] == "succeeded" and job["attempts"] == 1, job
            assert len(job["run_ids"]) == 4
            for rid in job["run_ids"]:
                run = c.get(f"/v1/runs/{rid}").json()
                got = c.get(f"/v1/runs/{rid}/mcap")
                assert got.status_code == 200 and len(got.content) == run["archive_bytes"] > 0
        files = sorted(p.name for p in (small_disk / "data" / "archive").iterdir())
        assert files == sorted(f"run-{rid}.mcap" for rid in job["run_ids"])  # no orphan, no .tmp
        assert "Traceback" not in srv.log.read_text()
    finally:
        srv.stop()


def test_a_read_only_archive_folder_is_a_503_and_recovers(small_disk: Path, tmp_path: Path) -> None:
    """The archive folder on its own file system, remounted read-only while the server runs
    (the database's cannot be: its file is open for writing)."""
    srv = Server(small_disk / "data", tmp_path / "server.log", STICKSLIP_MIN_FREE_BYTES="0")
    srv.migrate()
    archive = small_disk / "data" / "archive"
    archive.mkdir()
    subprocess.run(["mount", "-t", "tmpfs", "-o", "size=16m", "tmpfs", str(archive)], check=True)
    srv.start()
    try:
        with httpx.Client(base_url=srv.url, timeout=30) as c:
            subprocess.run(["mount", "-o", "remount,ro", str(archive)], check=True)
            time.sleep(1.2)
            r = c.post("/v1/simulations", json={"duration_s": 20})
            assert r.status_code == 503
            assert "the file system is read-only" in r.json()["detail"]
            assert c.get("/readyz").json()["storage"] == "the file system is read-only"
            assert c.get("/v1/runs").status_code == 200  # reads still answer
            subprocess.run(["mount", "-o", "remount,rw", str(archive)], check=True)
            until(lambda: c.get("/readyz").status_code == 200)
            ok = c.post("/v1/simulations", json={"duration_s": 20})
            assert ok.status_code == 202
            assert wait_for(c, [ok.json()["id"]])[ok.json()["id"]]["status"] == "succeeded"
    finally:
        srv.stop()
        subprocess.run(["umount", "-l", str(archive)], capture_output=True)


def test_a_start_on_a_locked_or_read_only_folder_is_one_line(small_disk: Path) -> None:
    data = small_disk / "data"
    subprocess.run([STICKSLIP, "migrate", "--data-dir", str(data)], check=True, capture_output=True)
    holder = duckdb.connect(str(data / "stickslip.duckdb"))  # another process would do the same
    try:
        # a separate process: DuckDB's lock is per process
        locked = subprocess.run([STICKSLIP, "serve", "--data-dir", str(data), "--port", "0"],
                                capture_output=True, text=True, timeout=60)  # fmt: skip
    finally:
        holder.close()
    assert locked.returncode == 1
    assert locked.stderr.count("\n") == 1 and "another process" in locked.stderr, locked.stderr
    subprocess.run(["mount", "-o", "remount,ro", str(small_disk)], check=True)
    try:
        ro = subprocess.run([STICKSLIP, "serve", "--data-dir", str(small_disk / "new"),
                             "--port", "0"], capture_output=True, text=True, timeout=60)  # fmt: skip
    finally:
        subprocess.run(["mount", "-o", "remount,rw", str(small_disk)], check=True)
    assert ro.returncode == 1
    assert ro.stderr.count("\n") == 1 and "read-only" in ro.stderr, ro.stderr
