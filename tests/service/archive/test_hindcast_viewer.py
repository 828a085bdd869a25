"""A hindcast's run opened with its record in the shipped Lichtblick (its
``overlay_viewer_url``), as :mod:`test_archive_viewer` opens a calibration's: the record on
``/measured/*`` beside the run, each measured series drawn against the simulated one, no
alert, console error or request off the machine (tests/js/view_in_lichtblick.mjs)."""

from __future__ import annotations

import json
import time
from pathlib import Path

import httpx

from tests.service.test_hindcast_api import LOG_MAP, RIG_TRUE, logged_rig_csv

from . import test_archive_viewer as viewer
from .test_archive_viewer import SCENE_COLOURS, _case_of, _problems, _view, service_url

__all__ = ["service_url"]  # the module's server fixture, shared


def _crowded(view):  # noqa: ANN001, ANN202
    """``view()`` with the driver's time limit scaled by the load past the core count, as
    the viewer test's budget is (the driver's own 150 s a case ran out at a load of 29 on 2
    cores, the overlay drawn: tests/artifacts/viewer/hindcast.png)."""
    import os
    import subprocess

    crowding = max(1.0, os.getloadavg()[0] / (os.cpu_count() or 1))
    run = subprocess.run

    def patient(*args, **kw):  # noqa: ANN002, ANN003, ANN202
        kw["timeout"] = kw.get("timeout", 150) * crowding
        return run(*args, **kw)

    viewer.subprocess.run = patient  # type: ignore[attr-defined]
    try:
        return view()
    finally:
        viewer.subprocess.run = run  # type: ignore[attr-defined]


# a 1 s warm-up: the record spans most of each plot's width (the driver waits for that);
# logged at 50 Hz: above 60 Hz a topic raises the viewer's "high frequency topics" alert
# (a 1 kHz record's does, as a run's archive at 200 Hz does)
def test_a_hindcasts_run_opens_with_its_record_in_lichtblick(
    service_url: str, tmp_path: Path
) -> None:
    params = [("model", json.dumps(RIG_TRUE)), ("warmup_s", "1"), ("sample_hz", "50"),
              *(("map", m) for m in LOG_MAP)]  # fmt: skip
    with httpx.Client(base_url=service_url, timeout=30) as c:
        r = c.post("/v1/simulations/hindcast", params=params, content=logged_rig_csv(50.0),
                   headers={"Content-Type": "text/csv"})  # fmt: skip
        assert r.status_code == 202, r.text
        deadline = time.monotonic() + 240
        while (job := c.get(f"/v1/jobs/{r.json()['id']}").json())["status"] in (
            "queued",
            "running",
        ):
            assert time.monotonic() < deadline, job
            time.sleep(0.2)
        assert job["status"] == "succeeded", job["error"]
        run = c.get(f"/v1/runs/{job['run_ids'][0]}").json()
        opened = c.get(run["overlay_viewer_url"])
        assert opened.status_code == 307, opened.text
        target = httpx.URL(opened.headers["location"])
        assert target.params.get_list("ds.url") == [f"{service_url}{run['mcap_url']}",
                                                    f"{service_url}{run['measured_mcap_url']}"]  # fmt: skip
        layout = httpx.get(target.params["layoutUrl"]).json()
    case = _case_of("hindcast", f"{service_url}{run['overlay_viewer_url']}", layout,
                    scene=[SCENE_COLOURS[-1]], origins=[service_url])  # fmt: skip
    # top and bit speed, measured and simulated; the torque on bit, measured and simulated
    assert len(case["plots"]["Plot!speed"]) == 4 and len(case["plots"]["Plot!torque"]) >= 2
    assert "/measured/string" in case["topics"] and "/string" in case["topics"]
    (seen,) = _crowded(lambda: _view([case], tmp_path))
    problems = _problems(case, seen)
    assert not problems, json.dumps(problems, indent=1)
