"""The dashboard in a real browser: headless Chromium (Debian's ``chromium``) driven by
playwright-core (tests/js/dashboard_check.mjs) against a real server with a token set.

From the page: enter the token, submit an optimisation, watch its progress reach 100 %,
see its map with one cell per grid point and the recommendation marked, open a run and see
its plot drawn; no console errors. Screenshots are kept in tests/artifacts/dashboard/.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path

import httpx
import pytest

from tests.helpers import chromium

from .conftest import Server

pytestmark = [pytest.mark.e2e, pytest.mark.slow]

TESTS = Path(__file__).resolve().parents[1]
SCRIPT = TESTS / "js" / "dashboard_check.mjs"
ARTIFACTS = TESTS / "artifacts" / "dashboard"
TOKEN = "browser-token"


def test_dashboard_in_headless_chromium(tmp_path: Path) -> None:
    node = shutil.which("node")
    assert node, "node is needed for playwright-core (tests/js)"
    assert (TESTS / "js" / "node_modules" / "playwright-core").is_dir(), "run make install-test"
    srv = Server(tmp_path / "data", tmp_path / "server.log", STICKSLIP_API_TOKEN=TOKEN)
    srv.migrate()
    srv.start()
    try:
        shutil.rmtree(ARTIFACTS, ignore_errors=True)
        env = {**os.environ, "BASE_URL": srv.url, "TOKEN": TOKEN, "ARTIFACTS": str(ARTIFACTS),
               "CHROMIUM": chromium(), "DURATION_S": "100", "TIMEOUT_S": "240"}  # fmt: skip
        proc = subprocess.run([node, str(SCRIPT)], cwd=SCRIPT.parent, env=env, capture_output=True,
                              text=True, timeout=400, check=False)  # fmt: skip
        assert proc.returncode == 0, proc.stderr[-3000:] + srv.log.read_text()[-2000:]
        seen = json.loads(proc.stdout.strip().splitlines()[-1])
        with httpx.Client(base_url=srv.url, timeout=30) as c:
            job = c.get(f"/v1/jobs/{seen['jobId']}").json()
            run = c.get(f"/v1/runs/{seen['runId']}").json()
            clicked = c.get(f"/v1/runs/{seen['clickedRunId']}").json()
            # the link is the run's viewer_url: a redirect to the service's own viewer
            opened = c.get(seen["viewerHref"])
            href = httpx.URL(opened.headers.get("location", ""))
            layout = c.get(href.params["layoutUrl"]).json()
    finally:
        srv.stop()

    assert seen["consoleErrors"] == [] and seen["pageErrors"] == [], seen
    assert seen["tokenFormShown"] is True  # the server has a token: the page asked for it
    assert "needs an API token" in seen["withoutToken"]["message"]
    assert seen["withoutToken"]["posted"] == 0
    assert job["status"] == "succeeded" and job["kind"] == "optimisation"
    assert seen["progressSeen"][-1] == "100 %" and seen["status"] == "succeeded", seen
    # one cell per grid point (3 torques x 2 WOBs), the recommendation the job made marked
    assert seen["mapCells"] == len(job["result"]["cells"]) == 6
    assert job["result"]["recommendation"] is not None and seen["recommendationMarked"] is True
    assert seen["currentMarked"] and seen["boundaryDrawn"]
    assert "kN m" in seen["formationRow"]  # the formation's recommendation, in drillers' units
    # the run opened is one of the job's, and its four series were drawn from many points
    assert run["job_id"] == job["id"]
    assert {s["name"] for s in seen["series"]} == {"drive speed", "bit speed", "bit torque",
                                                   "motor torque"}  # fmt: skip
    assert all(s["points"] > 100 and s["pathLength"] > 100 for s in seen["series"]), seen["series"]
    # a click on a map cell opened that cell's run
    assert (clicked["job_id"], clicked["cell_index"]) == (job["id"], seen["clickedCell"])
    assert seen["viewerHref"] == run["viewer_url"] == f"/v1/runs/{run['id']}/viewer"
    assert opened.status_code == 307 and str(href).startswith(f"{srv.url}/viewer/?"), href
    assert href.params["ds"] == "remote-file"
    assert href.params["ds.url"] == f"{srv.url}{run['mcap_url']}"
    # the layout beside the archive (run-<id>.json): the viewer names it after the run
    assert run["mcap_url"].endswith(".mcap")
    assert href.params["layoutUrl"] == f"{srv.url}{run['mcap_url'].removesuffix('.mcap')}.json"
    assert layout["configById"], "the link's layout is the run's viewer layout"
    for shot in seen["screenshots"]:
        assert Path(shot).stat().st_size > 10_000, shot


def test_without_a_token_no_token_box_and_errors_in_the_forms_units(tmp_path: Path) -> None:
    node = shutil.which("node")
    assert node, "node is needed for playwright-core (tests/js)"
    srv = Server(tmp_path / "data", tmp_path / "server.log")
    srv.migrate()
    srv.start()
    try:
        env = {**os.environ, "BASE_URL": srv.url, "ARTIFACTS": str(ARTIFACTS), "CHECK": "plain",
               "CHROMIUM": chromium()}  # fmt: skip
        proc = subprocess.run([node, str(SCRIPT)], cwd=SCRIPT.parent, env=env, capture_output=True,
                              text=True, timeout=120, check=False)  # fmt: skip
        assert proc.returncode == 0, proc.stderr[-3000:] + srv.log.read_text()[-2000:]
        seen = json.loads(proc.stdout.strip().splitlines()[-1])
    finally:
        srv.stop()
    assert seen["tokenFormShown"] is False, seen  # hidden stays hidden (no display:flex over it)
    # 3000 typed into the kN m field: the bound in kN m, not "1000000" in N m
    assert seen["limitMessage"] == "3000 kN m is above the limit of 1000 kN m", seen
    # the refused submission (a 422 the page explains) is the only console error allowed
    assert all("422" in e for e in seen["consoleErrors"]) and seen["pageErrors"] == [], seen
