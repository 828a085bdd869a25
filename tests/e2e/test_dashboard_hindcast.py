"""The dashboard's "Hindcast" panel in a real browser (headless Chromium through
playwright-core, tests/js/hindcast_check.mjs) against a real server: a synthetic 1 kHz log
of a rig is uploaded with its model, the job runs on the server's workers, and the record
and the run are drawn on the same axes (bit speed, top speed, torque on bit: measured and
simulated), with the run's overlay link opening both in the shipped viewer."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path
from urllib.parse import parse_qs, urlsplit

import pytest

from tests.helpers import chromium
from tests.service.helpers import HINDCAST_LOG_MAP as LOG_MAP
from tests.service.helpers import HINDCAST_RIG as RIG_TRUE
from tests.service.helpers import hindcast_rig_csv as logged_rig_csv

from .conftest import Server

pytestmark = [pytest.mark.e2e, pytest.mark.slow]

SCRIPT = Path(__file__).resolve().parents[1] / "js" / "hindcast_check.mjs"
# a folder of its own: the dashboard test empties tests/artifacts/dashboard as it starts
ARTIFACTS = Path(__file__).resolve().parents[1] / "artifacts" / "hindcast"


def test_the_hindcast_panel_draws_record_and_run_on_one_axis(tmp_path: Path) -> None:
    node = shutil.which("node")
    assert node, "node is needed for playwright-core (tests/js)"
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    log = tmp_path / "rig.csv"
    log.write_bytes(logged_rig_csv())
    srv = Server(tmp_path / "data", tmp_path / "server.log")
    srv.migrate()
    srv.start()
    try:
        env = {**os.environ, "BASE_URL": srv.url, "CHROMIUM": chromium(), "LOG_FILE": str(log),
               "LOG_MAP": ",".join(LOG_MAP), "MODEL_JSON": json.dumps(RIG_TRUE), "WARMUP_S": "5",
               "SCREENSHOT": str(ARTIFACTS / "hindcast-panel.png")}  # fmt: skip
        proc = subprocess.run([node, str(SCRIPT)], cwd=SCRIPT.parent, env=env, capture_output=True,
                              text=True, timeout=400, check=False)  # fmt: skip
        assert proc.returncode == 0, proc.stderr[-3000:] + srv.log.read_text()[-2000:]
        seen = json.loads(proc.stdout.strip().splitlines()[-1])
    finally:
        srv.stop()
    assert seen["consoleErrors"] == [] and seen["pageErrors"] == [], seen
    assert seen["verdict"].startswith("fits (replayed wob, top_speed, the record's 5 to 10 s"), seen
    drawn = {s["name"]: s for s in seen["series"]}
    for label in ("bit speed", "top speed", "torque on bit"):
        for side in ("measured", "simulated"):
            line = drawn[f"{label}, {side}"]
            # 5 s of the record (2000 block means) and of the run (its /series, decimated)
            assert line["points"] > 400 and line["length"] > 500, line
        # over the same span of the time axis: the record's 5-10 s is the run's 5-10 s
        m, s = drawn[f"{label}, measured"], drawn[f"{label}, simulated"]
        assert abs(m["x"] - s["x"]) < 2 and abs(m["width"] - s["width"]) < 2, (m, s)
    # measured and simulated of a quantity share one panel: the same axes
    assert drawn["bit speed, measured"]["panel"] == drawn["bit speed, simulated"]["panel"]
    assert drawn["torque on bit, measured"]["panel"] == drawn["torque on bit, simulated"]["panel"]
    assert "waveform_correlation" in seen["figures"]
    assert seen["overlayHref"].endswith("/overlay") and seen["overlayStatus"] == 307
    files = parse_qs(urlsplit(seen["overlayLocation"]).query)["ds.url"]
    assert len(files) == 2 and files[1].endswith(".mcap") and "/measured-" in files[1]
