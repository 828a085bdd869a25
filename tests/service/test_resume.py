"""A restarted API resumes a fanned-out optimisation from the chunks it had finished.

The API runs as a real process (``stickslip serve``, a local pool of two workers). Once
the job has finished some chunks it is killed with SIGKILL (its whole process group, pool
workers included), then started again on the same data folder. The job must finish with
the chunks finished before the kill taken from the database, not run again; every cell
and run stored exactly once, no archive missing or left over; and the same cells as an
uninterrupted run of the same request.
"""

from __future__ import annotations

import os
import shutil
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import httpx
import pytest

from service.db import Database
from service.jobs.work.job import run_id_for

PORTS = range(8690, 8700)  # this suite's own ports; the first free one is used
READY_S = 180.0  # the API warms its workers up before it serves: slow on a loaded machine
# 8 x 4 cells kept in full, in chunks of 4 on two workers, plus robustness and bisection
OPT = {"formation": "soft", "torque_nm": [3000, 3300, 3600, 3900, 4200, 4500, 4800, 5100],
       "wob_n": [93000, 79000, 65000, 58000], "duration_s": 150, "sample_hz": 10}  # fmt: skip
N_CELLS = 32


def stickslip(*args: str) -> list[str]:
    exe = shutil.which("stickslip", path=str(Path(sys.executable).parent))
    return [exe] if exe else [sys.executable, "-m", "service.cli"]


def free_port() -> int:
    """A port of :data:`PORTS` nothing listens on (so the API that answers is ours)."""
    for port in PORTS:
        with socket.socket() as s:
            try:
                s.bind(("127.0.0.1", port))
            except OSError:
                continue
            return port
    raise AssertionError(f"no free port in {PORTS}")


class Api:
    def __init__(self, data: Path) -> None:
        env = {**os.environ, "STICKSLIP_WORKERS": "2", "STICKSLIP_EXECUTOR": "local"}
        port = free_port()
        self.proc = subprocess.Popen(
            [*stickslip(), "serve", "--data-dir", str(data), "--port", str(port),
             "--log-level", "warning"],
            env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
            start_new_session=True,
        )  # fmt: skip
        self.client = httpx.Client(base_url=f"http://127.0.0.1:{port}", timeout=10.0)
        try:
            self._wait_ready()
        except BaseException:
            self.stop()  # never leave a server behind (it would hold the port)
            raise

    def _wait_ready(self) -> None:
        deadline = time.monotonic() + READY_S
        while True:
            assert self.proc.poll() is None, "the API exited at start"
            try:
                if self.client.get("/readyz").status_code == 200:
                    break
            except httpx.TransportError:
                pass
            assert time.monotonic() < deadline, "the API never became ready"
            time.sleep(0.1)

    def job(self, jid: str) -> dict:
        return self.client.get(f"/v1/jobs/{jid}").json()

    def wait(self, jid: str, until, timeout_s: float = 300.0) -> dict:
        deadline = time.monotonic() + timeout_s
        while not until(j := self.job(jid)):
            assert time.monotonic() < deadline, j
            time.sleep(0.05)
        return j

    def kill(self) -> None:
        os.killpg(self.proc.pid, signal.SIGKILL)  # the API and its pool's workers
        self.proc.wait(timeout=10)
        self.client.close()

    def stop(self) -> None:
        self.client.close()
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGTERM)
            try:
                self.proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(self.proc.pid, signal.SIGKILL)
                self.proc.wait(timeout=10)


@pytest.fixture
def data(tmp_path: Path) -> Iterator[Path]:
    folder = tmp_path / "data"
    done = subprocess.run([*stickslip(), "migrate", "--data-dir", str(folder)],
                          capture_output=True, text=True, timeout=120, check=False)  # fmt: skip
    assert done.returncode == 0, done.stderr
    yield folder


def killed_mid_job(data: Path) -> str:
    """Submit OPT, and once a third of it is done, kill the API (SIGKILL, its pool's workers
    with it); returns the job's id."""
    api = Api(data)
    try:
        jid = api.client.post("/v1/optimisations", json=OPT).json()["id"]
        api.wait(jid, lambda j: j["progress"] >= 0.3, timeout_s=300)
    finally:
        api.kill()
    return jid


def test_a_restarted_api_resumes_the_job_from_its_finished_chunks(data: Path) -> None:
    jid = killed_mid_job(data)
    db = Database(data / "stickslip.duckdb")
    try:
        saved = db.rows("SELECT chunk_key, run_ids FROM job_chunks WHERE job_id = ?", [jid])
        status = db.row("SELECT status FROM jobs WHERE id = ?", [jid])
    finally:
        db.close()
    assert saved and status is not None and status["status"] == "running"  # died mid-job

    api = Api(data)
    try:
        j = api.wait(jid, lambda j: j["status"] in ("succeeded", "failed", "cancelled"))
        assert j["status"] == "succeeded", j["error"]
        assert j["attempts"] == 2  # re-run once
        resumed = j["result"]["execution"]
        assert resumed["resumed"] == len(saved)  # every chunk saved before the kill, reused
        # the same request without a kill: its cells are the resumed job's, and it ran as
        # many chunks as the resumed job ran and reused together
        ref = api.client.post("/v1/optimisations", json=OPT).json()["id"]
        r = api.wait(ref, lambda j: j["status"] in ("succeeded", "failed", "cancelled"))
        assert r["status"] == "succeeded", r["error"]
        assert r["result"]["execution"]["tasks"] == resumed["tasks"] + resumed["resumed"]
        assert r["result"]["cells"] == j["result"]["cells"]
        assert r["result"]["recommendation"] == j["result"]["recommendation"]
    finally:
        api.stop()

    db = Database(data / "stickslip.duckdb")
    try:
        cells = db.rows(
            "SELECT cell_index, count(*) AS n FROM optimisation_cells WHERE job_id = ?"
            " GROUP BY cell_index ORDER BY cell_index",
            [jid],
        )
        runs = db.rows("SELECT id, count(*) AS n FROM runs WHERE job_id = ? GROUP BY id", [jid])
        left = db.rows("SELECT job_id FROM job_chunks")
        every_run = {r["id"] for r in db.rows("SELECT id FROM runs")}
    finally:
        db.close()
    assert [c["cell_index"] for c in cells] == list(range(N_CELLS))
    assert all(c["n"] == 1 for c in cells)
    assert sorted(r["id"] for r in runs) == sorted(run_id_for(jid, i) for i in range(N_CELLS))
    assert all(r["n"] == 1 for r in runs)
    assert left == []  # the ledger of a finished job is gone
    files = {p.name for p in (data / "archive").iterdir()}
    assert files == {f"run-{i}.mcap" for i in every_run}  # none missing, no orphan left


def test_a_resumed_job_cancelled_leaves_no_archive_behind(data: Path) -> None:
    """The archives of the chunks a killed attempt finished are kept for the re-run; if the
    job is then cancelled, they go with it (the soak found such files left over)."""
    jid = killed_mid_job(data)
    archives = data / "archive"
    assert any(archives.glob("run-*.mcap"))  # the finished chunks' archives, kept
    api = Api(data)
    try:
        assert api.client.delete(f"/v1/jobs/{jid}").status_code == 200
        j = api.wait(jid, lambda j: j["status"] in ("succeeded", "failed", "cancelled"))
        assert j["status"] == "cancelled", j
        # the coordinator of the re-run may still be winding down: give it a moment
        deadline = time.monotonic() + 30
        while any(archives.glob("run-*.mcap")) and time.monotonic() < deadline:
            time.sleep(0.2)
        left = sorted(p.name for p in archives.iterdir())
        assert left == [], left
    finally:
        api.stop()
    db = Database(data / "stickslip.duckdb")
    try:
        assert db.rows("SELECT * FROM job_chunks") == []
        assert db.rows("SELECT id FROM runs") == []
    finally:
        db.close()
