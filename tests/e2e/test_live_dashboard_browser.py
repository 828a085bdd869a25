"""A live stream on the dashboard in a real browser: headless Chromium driven by
playwright-core (tests/js/live_check.mjs) against a real server.

The page is opened on a stream, the samples (the drive-case rig simulated into stick-slip,
in r/min and N m) are posted while it watches; the live plot must draw the surface signals
and the estimated bit speed with its band from the events as they come, the severity and a
stick event must be said, the close must name the run it was recorded as, and the console
must stay free of errors. Screenshots are kept in tests/artifacts/live/.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import httpx
import pytest

from simcore import OutputOptions, SimulationCase, simulate
from simcore.results.figures import measured_from_result
from simcore.spec.drive import MotorLineDrive
from simcore.spec.model_plain import model_to_dict
from simcore.units import RAD_S_PER_RPM
from tests.helpers import chromium

from .conftest import Server

sys.path.append(str(Path(__file__).resolve().parents[1] / "simcore"))
from drive_cases import STRIBECK, WOB, rig  # noqa: E402

pytestmark = [pytest.mark.e2e, pytest.mark.slow]

TESTS = Path(__file__).resolve().parents[1]
SCRIPT = TESTS / "js" / "live_check.mjs"
ARTIFACTS = TESTS / "artifacts" / "live"
CASE = SimulationCase(rig(), STRIBECK, MotorLineDrive(10.0, 3.0), WOB, 30.0)
SAMPLES = 1500  # 15 s at 100 Hz, in batches of 10


def write_inputs(folder: Path) -> tuple[Path, Path]:
    m = measured_from_result(simulate(CASE, output=OutputOptions(sample_hz=100.0))).window(15, 30)
    rows = [json.dumps({"t": float(t), "top_speed": float(w) / RAD_S_PER_RPM,
                        "surface_torque": float(q)})
            for t, w, q in zip(m.t_s[:SAMPLES], m.top_speed_rad_s[:SAMPLES],
                               m.surface_torque_nm[:SAMPLES], strict=True)]  # fmt: skip
    samples = folder / "samples.ndjson"
    samples.write_text("\n\n".join("\n".join(rows[a : a + 10]) for a in range(0, SAMPLES, 10)))
    model = folder / "model.json"
    model.write_text(json.dumps(model_to_dict(CASE)))
    return model, samples


def test_a_live_stream_on_the_dashboard(tmp_path: Path) -> None:
    node = shutil.which("node")
    assert node, "node is needed for playwright-core (tests/js)"
    assert (TESTS / "js" / "node_modules" / "playwright-core").is_dir(), "run make install-test"
    model, samples = write_inputs(tmp_path)
    srv = Server(tmp_path / "data", tmp_path / "server.log")
    srv.migrate()
    srv.start()
    try:
        shutil.rmtree(ARTIFACTS, ignore_errors=True)
        env = {**os.environ, "BASE_URL": srv.url, "ARTIFACTS": str(ARTIFACTS),
               "CHROMIUM": chromium(), "MODEL": str(model), "SAMPLES": str(samples)}  # fmt: skip
        proc = subprocess.run([node, str(SCRIPT)], cwd=SCRIPT.parent, env=env, capture_output=True,
                              text=True, timeout=300, check=False)  # fmt: skip
        assert proc.returncode == 0, proc.stderr[-3000:] + srv.log.read_text()[-2000:]
        seen = json.loads(proc.stdout.strip().splitlines()[-1])
        with httpx.Client(base_url=srv.url, timeout=30) as c:
            runs = c.get("/v1/runs", params={"kind": "stream"}).json()["runs"]
    finally:
        srv.stop()

    assert "failed" not in seen and seen["consoleErrors"] == [] and seen["pageErrors"] == [], seen
    assert seen["listed"] == 1  # the open stream is in the panel's list
    series = {s["name"]: s for s in seen["series"]}
    assert {"top speed", "bit speed", "surface torque", "bit torque"} <= set(series)
    assert sum(name.startswith("band") for name in series) == 2
    # the plot keeps the last 30 s: every one of the 1500 estimates, drawn as a line
    assert series["bit speed"]["points"] == SAMPLES and series["bit speed"]["pathLength"] > 1000
    assert series["top speed"]["points"] == SAMPLES
    assert seen["draws"] >= 3  # redrawn as the batches came, not once at the end
    assert "SSI" in seen["severity"] and "stick fraction" in seen["severity"]
    assert "since t =" in seen["stick"]  # the rig sticks: an onset or an end was shown
    assert seen["runId"] == seen["streamId"] and f"run {seen['streamId']}" in seen["status"]
    assert [r["id"] for r in runs] == [seen["streamId"]]
