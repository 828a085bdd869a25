"""POST /v1/simulations/hindcast: a record uploaded as to /v1/measurements/figures drives a
simulation job (the CLI's `simulate --inputs` path); the job's run and the record's window
are read back with the official MCAP reader, on one clock, and open together in the viewer."""

from __future__ import annotations

import csv
import io
import json

import httpx
import numpy as np
import pytest
from mcap.reader import make_reader

from service.archive.display import display_bins
from service.archive.messages import Resolution
from tests.real_data import UFRJ_BIT_SPEED, UFRJ_MAP, UFRJ_TIME, UFRJ_TOP_SPEED, ufrj_rig_csv
from tests.service.helpers import CALIBRATION_MAP as RIG_MAP
from tests.service.helpers import HINDCAST_LOG_MAP as LOG_MAP
from tests.service.helpers import HINDCAST_RIG as RIG_TRUE
from tests.service.helpers import UFRJ_HINDCAST_MODEL as UFRJ_MODEL
from tests.service.helpers import calibration_csv as rig_csv
from tests.service.helpers import hindcast_rig_csv as logged_rig_csv
from tests.service.helpers import job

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
    # archived at 200 Hz, above the viewer's 60: the viewer is handed its 50 Hz display copy
    assert target.params.get_list("ds.url") == [f"http://test/v1/runs/{rid}/display-{rid}.mcap",
                                                f"http://test{run['measured_mcap_url']}"]  # fmt: skip
    sim = make_reader(io.BytesIO(service.client.get(run["mcap_url"]).content))
    meas = make_reader(io.BytesIO(service.client.get(run["measured_mcap_url"]).content))
    sim_rows = [m for _, _, m in sim.iter_messages(topics=["/string"], log_time_order=True)]
    meas_rows = [m for _, _, m in meas.iter_messages(topics=["/measured/string"],
                                                     log_time_order=True)]  # fmt: skip
    # side by side on one clock: the record's first sample at the run's 1 s
    assert meas_rows[0].log_time - sim_rows[0].log_time == 1_000_000_000
    # a 1 kHz record is shown in 20 ms bins (service/archive/display.py): each the bin's
    # mean at its first sample, the bin's lowest and highest on /measured/envelope
    bins = display_bins(np.array([float(r[UFRJ_TIME]) for r in rows]))
    assert bins is not None and len(meas_rows) == len(bins.starts)
    top_rec = bins.mean(np.array([float(r[UFRJ_TOP_SPEED]) for r in rows]) * RPM)
    bit = np.array([float(r[UFRJ_BIT_SPEED]) for r in rows]) * RPM
    envelope = [json.loads(m.data) for _, _, m in meas.iter_messages(
        topics=["/measured/envelope"], log_time_order=True)]  # fmt: skip
    assert len(envelope) == len(meas_rows)
    speed = 0.5 * RESOLUTION.step("speed_rad_s") + 1e-6
    for k in (0, len(meas_rows) // 2, len(meas_rows) - 1):
        got = json.loads(meas_rows[k].data)
        assert got["speed_rad_s"][0] == pytest.approx(top_rec[k], rel=1e-6, abs=speed)
        assert got["speed_rad_s"][1] == pytest.approx(bins.mean(bit)[k], rel=1e-6, abs=speed)
        assert envelope[k]["bit_speed_min_rad_s"] == pytest.approx(bins.low(bit)[k], rel=1e-9)
        assert envelope[k]["bit_speed_max_rad_s"] == pytest.approx(bins.high(bit)[k], rel=1e-9)
    # the simulated top speed at the record's midpoint is the record's (imposed)
    mid = meas_rows[len(meas_rows) // 2]
    at = min(sim_rows, key=lambda m: abs(m.log_time - mid.log_time))
    measured_top = json.loads(mid.data)["speed_rad_s"][0]
    assert json.loads(at.data)["speed_rad_s"][0] == pytest.approx(measured_top, rel=0.05)


def test_a_hindcast_from_the_runs_own_state_follows_the_run(service) -> None:  # noqa: ANN001
    r = post(service, logged_rig_csv(), model=RIG_TRUE, map=LOG_MAP, warmup_s=5)
    assert r.status_code == 202, r.text
    service.drain(timeout_s=300)
    done = job(service, r.json()["id"])
    assert done["status"] == "succeeded", done["error"]
    hind = done["result"]["hindcast"]
    assert hind["replayed"] == ["wob", "top_speed"] and hind["verdict"] == "fits", hind
    figures = hind["figures"]
    assert figures["waveform_correlation"]["simulated"] > 0.999
    for name in ("period_s", "stick_fraction", "bit_speed_max_rad_s", "bit_torque_mean_nm"):
        assert figures[name]["simulated"] == pytest.approx(figures[name]["measured"], rel=2e-3)
    assert hind["window_s"] == [5.0, 10.0]  # the window closed to the span read


def test_a_record_replayed_from_rest_is_compared_not_assumed_to_fit(service) -> None:  # noqa: ANN001
    """A sensor's record of a PI-driven rig (noise, a 40 Hz filter) from 6 s, replayed after
    a 2 s warm-up from rest: the bit's stick-slip does not take the record's phase, and the
    figures say so (the waveform correlation far below 1) rather than a verdict of fit."""
    r = post(service, rig_csv(), model=RIG_TRUE, map=RIG_MAP, window="6:10", warmup_s=2)
    assert r.status_code == 202, r.text
    service.drain(timeout_s=300)
    done = job(service, r.json()["id"])
    assert done["status"] == "succeeded", done["error"]
    hind = done["result"]["hindcast"]
    assert hind["replayed"] == ["top_speed"]  # the record has no WOB: the model's own holds
    assert hind["figures"]["waveform_correlation"]["simulated"] < 0.5
    assert hind["verdict"] != "fits"


@pytest.mark.parametrize(
    ("query", "kind", "status", "field"),
    [
        ({"model": {**RIG_TRUE, "wob": 1}}, "text/csv", 422, "wob"),
        ({"model": "{not json"}, "text/csv", 422, "model"),
        ({"model": RIG_TRUE, "warmup_s": 601}, "text/csv", 422, "warmup_s"),
        ({"model": RIG_TRUE, "sample_hz": 0}, "text/csv", 422, "sample_hz"),
        ({"model": RIG_TRUE, "window": "6:nan"}, "text/csv", 422, "window"),
        ({"model": RIG_TRUE, "window": "9:7"}, "text/csv", 422, "window"),
        ({"model": RIG_TRUE, "map": ["time=t:fortnights"]}, "text/csv", 422, "map"),
        ({"model": RIG_TRUE}, "application/json", 415, None),
        # a motor line replays no top speed, and the record has no WOB: nothing to replay
        ({"model": {**RIG_TRUE, "drive": {"kind": "motor_line", "stall_torque_nm": 4.0,
                                          "no_load_speed_rad_s": 18.0}}},
         "text/csv", 422, "inputs"),
    ],
)  # fmt: skip
def test_a_bad_hindcast_is_refused_naming_its_field(service, query, kind, status, field) -> None:  # noqa: ANN001
    query = {"map": RIG_MAP, "window": "6:10", **query}
    if query["model"] == "{not json":
        params = [("model", query.pop("model")), *((k, str(v)) for k, v in query.items()
                                                   if k != "map")]  # fmt: skip
        params += [("map", m) for m in RIG_MAP]
        r = service.client.post("/v1/simulations/hindcast", params=params, content=rig_csv(),
                                headers={"Content-Type": kind})  # fmt: skip
    else:
        r = post(service, rig_csv(), kind=kind, **query)
    assert r.status_code == status, r.text
    if field is not None:
        assert field in r.json()["message"], r.json()
    assert service.state.db.row("SELECT count(*) AS n FROM jobs")["n"] == 0  # nothing queued


def test_a_record_over_the_archive_budget_is_refused_before_it_is_queued(make_service) -> None:  # noqa: ANN001
    """The route reads the record before queueing: the window it holds (5-10 s here, none
    given) sets the run's cost, checked against the server's budget."""
    service = make_service(max_job_sampled_values=15_000)
    # 2 elements: 12 channels; (2 s + 5 s) x 200 Hz x 12 = 16,800 values
    r = post(service, rig_csv(), model=RIG_TRUE, map=RIG_MAP, warmup_s=2, sample_hz=200)
    assert r.status_code == 422 and "sample_hz" in r.json()["message"], r.text
    assert "STICKSLIP_MAX_JOB_SAMPLED_VALUES" in r.json()["message"]
    r = post(service, rig_csv(), model=RIG_TRUE, map=RIG_MAP, warmup_s=2, sample_hz=200,
             window="6:10")  # fmt: skip
    assert r.status_code == 202, r.text  # 6 s x 200 Hz x 12 = 14,400 values
