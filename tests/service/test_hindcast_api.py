"""POST /v1/simulations/hindcast: a record uploaded as to /v1/measurements/figures drives a
simulation job (the CLI's `simulate --inputs` path); the job's run and the record's window
are read back with the official MCAP reader, on one clock, and open together in the viewer."""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path

import httpx
import pytest
from mcap.reader import make_reader

from service.archive.messages import Resolution
from tests.real_data import UFRJ_BIT_SPEED, UFRJ_MAP, UFRJ_TIME, UFRJ_TOP_SPEED, ufrj_rig_csv
from tests.service.test_calibrations import MAP as RIG_MAP
from tests.service.test_calibrations import TEMPLATE as RIG_TEMPLATE
from tests.service.test_calibrations import csv_bytes as rig_csv
from tests.service.test_cli_hindcast import MODEL as UFRJ_MODEL
from tests.service.test_jobs import job

RESOLUTION = Resolution()
RPM = 3.141592653589793 / 30


def post(service, body: bytes, *, kind: str = "text/csv", **query: object) -> httpx.Response:  # noqa: ANN001
    params: list[tuple[str, str]] = []
    for k, v in query.items():
        for item in v if isinstance(v, list) else [v]:
            params.append((k, json.dumps(item) if k == "model" else str(item)))
    return service.client.post("/v1/simulations/hindcast", params=params, content=body,
                               headers={"Content-Type": kind})  # fmt: skip


def test_the_ufrj_record_replayed_through_the_api(make_service) -> None:  # noqa: ANN001
    path = ufrj_rig_csv()
    service = make_service(max_body_bytes=4_000_000)
    r = post(service, path.read_bytes(), model=UFRJ_MODEL, map=UFRJ_MAP.split(","),
             window="8:10", warmup_s=1, sample_hz=200, stick_threshold_rpm=2)  # fmt: skip
    assert r.status_code == 202, r.text
    service.drain(timeout_s=300)
    done = job(service, r.json()["id"])
    assert done["status"] == "succeeded", done["error"]
    hind = done["result"]["hindcast"]
    assert hind["replayed"] == ["wob", "top_speed"] and hind["warmup_s"] == 1
    assert hind["window_s"] == pytest.approx([8.0, 10.0], abs=1e-9)
    assert hind["verdict"].startswith(("fits", "does not fit"))
    top = hind["figures"]["top_speed_mean_rad_s"]
    assert abs(top["simulated"] - top["measured"]) < 0.01 * top["measured"]  # imposed: its own
    rows = [r for r in csv.DictReader(io.StringIO(path.read_text()))
            if 8.0 - 1e-9 <= float(r[UFRJ_TIME]) <= 10.0 + 1e-9]  # fmt: skip
    # the record's overlaid channels, on the run's clock (8 s of the record is its 1 s)
    series = hind["measured_series"]
    assert series["t_s"][0] == pytest.approx(1.0, abs=0.01) and len(series["t_s"]) <= 2000
    first = sum(float(r[UFRJ_BIT_SPEED]) for r in rows[:2]) / 2 * RPM  # a block of 2 samples
    assert series["bit_speed_rad_s"][0] == pytest.approx(first, rel=1e-6)
    assert set(series) >= {"bit_speed_rad_s", "top_speed_rad_s", "bit_torque_nm"}

    rid = done["run_ids"][0]
    run = service.client.get(f"/v1/runs/{rid}").json()
    assert run["overlay_viewer_url"] == f"/v1/runs/{rid}/overlay"
    target = httpx.URL(service.client.get(run["overlay_viewer_url"]).headers["location"])
    assert target.params.get_list("ds.url") == [f"http://test{run['mcap_url']}",
                                                f"http://test{run['measured_mcap_url']}"]  # fmt: skip
    sim = make_reader(io.BytesIO(service.client.get(run["mcap_url"]).content))
    meas = make_reader(io.BytesIO(service.client.get(run["measured_mcap_url"]).content))
    sim_rows = [m for _, _, m in sim.iter_messages(topics=["/string"], log_time_order=True)]
    meas_rows = [m for _, _, m in meas.iter_messages(topics=["/measured/string"],
                                                     log_time_order=True)]  # fmt: skip
    # side by side on one clock: the record's first sample at the run's 1 s
    assert meas_rows[0].log_time - sim_rows[0].log_time == 1_000_000_000
    assert len(meas_rows) == len(rows)
    speed = 0.5 * RESOLUTION.step("speed_rad_s") + 1e-6
    for k in (0, len(rows) // 2, len(rows) - 1):
        got = json.loads(meas_rows[k].data)
        assert got["speed_rad_s"][0] == pytest.approx(float(rows[k][UFRJ_TOP_SPEED]) * RPM,
                                                      rel=1e-6, abs=speed)  # fmt: skip
        assert got["speed_rad_s"][1] == pytest.approx(float(rows[k][UFRJ_BIT_SPEED]) * RPM,
                                                      rel=1e-6, abs=speed)  # fmt: skip
    # the simulated top speed at the record's midpoint is the record's (imposed)
    mid = meas_rows[len(rows) // 2]
    at = min(sim_rows, key=lambda m: abs(m.log_time - mid.log_time))
    measured_top = json.loads(mid.data)["speed_rad_s"][0]
    assert json.loads(at.data)["speed_rad_s"][0] == pytest.approx(measured_top, rel=0.05)
