"""In headless Chromium (tests/js/cross_origin_check.mjs): a page on another origin cannot
create, cancel or delete anything on the service (no token set, the default: nothing else
stops it); the dashboard on the service's own origin can; and the dashboard loads with one
job's map failing, naming that job.

The server's state is checked here, between the browser's steps, not from what the page saw.
"""

from __future__ import annotations

import functools
import http.server
import json
import os
import shutil
import subprocess
import threading
import time
from pathlib import Path

import duckdb
import httpx
import pytest

from tests.helpers import chromium

from .conftest import Server

pytestmark = [pytest.mark.e2e, pytest.mark.slow]

SCRIPT = Path(__file__).resolve().parents[1] / "js" / "cross_origin_check.mjs"
SHORT = {"torque_nm": 10000, "wob_n": 97347, "duration_s": 5, "sample_hz": 10}
# the job to cancel: long enough to be still running (or queued) when the pages try
LONG = {"formation": "soft", "torque_nm": [3000 + 250 * i for i in range(10)],
        "wob_n": [58000 + 4000 * i for i in range(10)], "duration_s": 1000,
        "sample_hz": 10}  # fmt: skip
SMALL_OPT = {"formation": "soft", "torque_nm": [3000, 4500], "wob_n": [93000],
             "duration_s": 20, "sample_hz": 10}  # fmt: skip


def _wait(c: httpx.Client, job_id: str, timeout_s: float = 300) -> dict:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        j = c.get(f"/v1/jobs/{job_id}").json()
        if j["status"] in ("succeeded", "failed", "cancelled"):
            return j
        time.sleep(0.1)
    raise TimeoutError(f"job {job_id} did not end")


def _serve_foreign(folder: Path) -> tuple[http.server.ThreadingHTTPServer, str]:
    (folder / "index.html").write_text("<!doctype html><title>another site</title><p>hi</p>")
    handler = functools.partial(http.server.SimpleHTTPRequestHandler, directory=str(folder))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    # "localhost" and "127.0.0.1" are different origins to the browser
    return httpd, f"http://localhost:{httpd.server_address[1]}"


def _browse(mode: str, env: dict[str, str]) -> dict:
    node = shutil.which("node")
    assert node, "node is needed for playwright-core (tests/js)"
    proc = subprocess.run([node, str(SCRIPT)], cwd=SCRIPT.parent, env={**env, "MODE": mode},
                          capture_output=True, text=True, timeout=180, check=False)  # fmt: skip
    assert proc.returncode == 0, proc.stderr[-3000:]
    return json.loads(proc.stdout.strip().splitlines()[-1])


def test_a_foreign_page_cannot_act_for_the_user_and_the_dashboard_can(tmp_path: Path) -> None:
    srv = Server(tmp_path / "data", tmp_path / "server.log")  # no token: the default
    srv.migrate()
    srv.start()
    foreign_dir = tmp_path / "foreign"
    foreign_dir.mkdir()
    httpd, foreign = _serve_foreign(foreign_dir)
    try:
        with httpx.Client(base_url=srv.url, timeout=30) as c:
            short = c.post("/v1/simulations", json=SHORT).json()["id"]
            opt = c.post("/v1/optimisations", json=SMALL_OPT).json()["id"]
            assert _wait(c, short)["status"] == "succeeded"
            assert _wait(c, opt)["status"] == "succeeded"
            run_id = c.get(f"/v1/jobs/{short}").json()["run_ids"][0]
            r = c.post("/v1/optimisations", json=LONG)
            assert r.status_code == 202, r.text
            long = r.json()["id"]
            env = {**os.environ, "BASE_URL": srv.url, "FOREIGN_URL": foreign, "JOB_ID": long,
                   "RUN_ID": run_id, "BROKEN_JOB": opt, "CHROMIUM": chromium()}  # fmt: skip

            seen = _browse("foreign", env)["foreign"]
            # preflighted requests never leave the browser; simple ones are refused by Origin
            assert str(seen["create"]).startswith("blocked"), seen
            assert str(seen["cancel"]).startswith("blocked"), seen
            assert str(seen["remove"]).startswith("blocked"), seen
            assert seen["form"] == 403, seen
            assert seen["read"] == 200, seen  # a viewer's read of a layout: allowed anywhere
            assert c.get(f"/v1/jobs/{long}").json()["status"] != "cancelled"
            assert c.get(f"/v1/runs/{run_id}").status_code == 200

            own = _browse("own", env)["own"]
            assert own["create"] == 202 and own["cancel"] == 200 and own["remove"] == 204, own
            assert _wait(c, long)["status"] == "cancelled"
            assert c.get(f"/v1/runs/{run_id}").status_code == 404

            broken = _browse("broken", env)
            b = broken["broken"]
            assert b["failedMessage"] is None, b  # no "dashboard failed to load"
            assert b["failedJob"] == opt and opt[:8] in b["mapMessage"], b
            assert b["jobRows"] >= 1 and b["formations"] >= 1, b
            assert broken["pageErrors"] == [], broken
    finally:
        httpd.shutdown()
        httpd.server_close()
        srv.stop()
    # short, the two optimisations and the dashboard's one: none from the foreign page
    con = duckdb.connect(str(tmp_path / "data" / "stickslip.duckdb"), read_only=True)
    try:
        assert con.execute("SELECT count(*) FROM jobs").fetchone() == (4,)
    finally:
        con.close()
