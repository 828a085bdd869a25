"""The dashboard's overlay link says what it lays over what, by the kind of job that made
the run, in a real browser (headless Chromium through playwright-core,
tests/js/overlay_link_check.mjs) against a real server: an estimate's run ("estimate against
measured bit speed") and a hindcast's ("measured against simulated"), each link the run's
own ``overlay_viewer_url``; and each run's "plot" draws its own series (an estimate's: the
estimate, its band and the measured bit speed), with no request failing and no console
error."""

from __future__ import annotations

import base64
import io
import json
import os
import shutil
import subprocess
import time
from pathlib import Path

import httpx
import numpy as np
import pytest

from service.dashboard import STATIC_DIR
from simcore import OutputOptions, SimulationCase, simulate
from simcore.results.figures import measured_from_result
from simcore.spec.drive import MotorLineDrive
from simcore.spec.model_plain import model_to_dict
from tests.helpers import chromium
from tests.service.helpers import HINDCAST_LOG_MAP, HINDCAST_RIG, hindcast_rig_csv
from tests.simcore.drive_cases import STRIBECK, WOB, rig

from .conftest import Server

pytestmark = [pytest.mark.e2e, pytest.mark.slow]

SCRIPT = Path(__file__).resolve().parents[1] / "js" / "overlay_link_check.mjs"


def _estimate_body() -> dict:
    case = SimulationCase(rig(), STRIBECK, MotorLineDrive(10.0, 3.0), WOB, 20.0)
    m = measured_from_result(simulate(case, output=OutputOptions(sample_hz=50.0))).window(15, 20)
    out = io.StringIO()
    table = np.column_stack([m.t_s, m.top_speed_rad_s, m.surface_torque_nm, m.bit_speed_rad_s])
    np.savetxt(out, table, delimiter=",", header="t,top,tq,bit", comments="", fmt="%.8g")
    columns = ["time=t:s", "top_speed=top:rad/s", "surface_torque=tq:N.m", "bit_speed=bit:rad/s"]
    model = model_to_dict(case)
    return {"measurement": {"format": "csv", "map": columns,
                            "data_base64": base64.b64encode(out.getvalue().encode()).decode()},
            "model": model}  # fmt: skip


def _run_of(c: httpx.Client, r: httpx.Response) -> dict:
    assert r.status_code == 202, r.text
    deadline = time.monotonic() + 240
    while (job := c.get(f"/v1/jobs/{r.json()['id']}").json())["status"] in ("queued", "running"):
        assert time.monotonic() < deadline, job
        time.sleep(0.2)
    assert job["status"] == "succeeded", job["error"]
    return c.get(f"/v1/runs/{job['run_ids'][0]}").json()


def test_the_overlay_link_is_worded_by_the_runs_kind(tmp_path: Path) -> None:
    node = shutil.which("node")
    assert node, "node is needed for playwright-core (tests/js)"
    srv = Server(tmp_path / "data", tmp_path / "server.log")
    srv.migrate()
    srv.start()
    try:
        with httpx.Client(base_url=srv.url, timeout=30) as c:
            estimate = _run_of(c, c.post("/v1/estimates", json=_estimate_body()))
            params = [("model", json.dumps(HINDCAST_RIG)), ("warmup_s", "1"),
                      *(("map", m) for m in HINDCAST_LOG_MAP)]  # fmt: skip
            hindcast = _run_of(c, c.post("/v1/simulations/hindcast", params=params,
                                         content=hindcast_rig_csv(50.0),
                                         headers={"Content-Type": "text/csv"}))  # fmt: skip
        env = {**os.environ, "BASE_URL": srv.url, "CHROMIUM": chromium(),
               "RUN_IDS": f"{estimate['id']},{hindcast['id']}"}  # fmt: skip
        proc = subprocess.run([node, str(SCRIPT)], cwd=SCRIPT.parent, env=env, capture_output=True,
                              text=True, timeout=300, check=False)  # fmt: skip
        assert proc.returncode == 0, proc.stderr[-3000:] + srv.log.read_text()[-2000:]
        seen = json.loads(proc.stdout.strip().splitlines()[-1])
    finally:
        srv.stop()
    # every run's "plot" draws (an estimate's too: GET /v1/runs/{id}/series reads its archive)
    assert seen["failed"] == [] and seen["consoleErrors"] == [] and seen["pageErrors"] == [], seen
    plots = seen["plots"]
    assert plots[hindcast["id"]]["kind"] == "simulation"
    assert {p["name"] for p in plots[hindcast["id"]]["series"]} >= {"drive speed", "bit speed"}
    est = plots[estimate["id"]]
    assert est["kind"] == "estimate"
    drawn = {p["name"]: p for p in est["series"]}
    # the estimate, its band as two thin lines, the measured bit speed and the top speed over
    # the record's 5 s at 50 Hz (251 samples, under the plot's 2000 points: every one drawn);
    # the record has no downhole torque, so no measured torque
    speed = {"top speed", "band, low", "band, high", "bit speed, measured", "bit speed, estimated"}
    torque = {"surface torque", "band, low", "band, high", "torque on bit, estimated"}
    assert [p["name"] for p in est["series"]] == [
        "top speed", "band, low", "band, high", "bit speed, measured", "bit speed, estimated",
        "surface torque", "band, low", "band, high", "torque on bit, estimated",
    ], est  # fmt: skip
    assert {p["name"] for p in est["series"]} == speed | torque
    for p in est["series"]:
        assert p["points"] == 251 and p["drawn"] == 251, p
    assert drawn["band, low"]["width"] < drawn["bit speed, measured"]["width"]
    assert drawn["band, low"]["width"] < drawn["bit speed, estimated"]["width"]
    links = seen["links"]
    assert links[estimate["id"]] == {
        "text": "open the estimate (estimate against measured bit speed)",
        "href": estimate["overlay_viewer_url"],
    }
    assert links[hindcast["id"]] == {
        "text": "open with its record (measured against simulated)",
        "href": hindcast["overlay_viewer_url"],
    }
    # the words come from the one table the run list and the hindcast panel share
    table = (STATIC_DIR / "overlay.js").read_text()
    assert all(link["text"] in table for link in links.values())
