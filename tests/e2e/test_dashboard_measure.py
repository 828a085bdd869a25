"""The dashboard's "Measured log" panel in a real browser (headless Chromium through
playwright-core, tests/js/measure_check.mjs) against a real server: a header-less 1 Hz log
with -999.25 rows and a repeated time is uploaded, a bad unit is refused with the field
named, then the quality line and the per-activity tables show what the log holds."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path

import pytest

from tests.helpers import chromium
from tests.service.helpers import FIELD_MAP, field_log

from .conftest import Server

pytestmark = [pytest.mark.e2e, pytest.mark.slow]

SCRIPT = Path(__file__).resolve().parents[1] / "js" / "measure_check.mjs"


def test_measured_log_panel(tmp_path: Path) -> None:
    node = shutil.which("node")
    assert node, "node is needed for playwright-core (tests/js)"
    log = field_log(tmp_path / "well.csv")
    srv = Server(tmp_path / "data", tmp_path / "server.log")
    srv.migrate()
    srv.start()
    try:
        env = {**os.environ, "BASE_URL": srv.url, "CHROMIUM": chromium(), "LOG_FILE": str(log),
               "LOG_MAP": FIELD_MAP}  # fmt: skip
        proc = subprocess.run([node, str(SCRIPT)], cwd=SCRIPT.parent, env=env, capture_output=True,
                              text=True, timeout=300, check=False)  # fmt: skip
        assert proc.returncode == 0, proc.stderr[-3000:] + srv.log.read_text()[-2000:]
        seen = json.loads(proc.stdout.strip().splitlines()[-1])
    finally:
        srv.stop()
    assert seen["consoleErrors"] == [] or all("422" in e for e in seen["consoleErrors"]), seen
    assert seen["pageErrors"] == [], seen
    assert "map.top_speed.unit" in seen["badMapMessage"] and "nonsense" in seen["badMapMessage"]
    assert seen["quality"].startswith("7202 rows at 1 Hz; missing: top_speed 20")
    assert "repeated times 2 (first kept); out of order 1 (sorted)" in seen["quality"]
    totals = {row[0]: row[1:] for row in seen["totals"]}
    assert totals["rotating"][0] == "4" and totals["no_data"][0] == "1"
    assert [row[2] for row in seen["intervals"]] == ["rotating"] * 4
    assert all(row[5] == "-" for row in seen["intervals"])  # no bit speed: no regime
