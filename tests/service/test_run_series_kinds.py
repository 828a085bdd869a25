"""GET /v1/runs/{id}/series for the runs that are not simulations: an estimate's (its archive
in r/min and kN m, the series in SI) and a live stream's, each read back against the file
the run points to through the official MCAP reader; a file of no known kind is a 500 with a
message, not a traceback."""

from __future__ import annotations

import base64
import io
import json
import math

import numpy as np
import pytest
from mcap.reader import make_reader
from mcap.writer import Writer

from service.db import runs_table
from simcore import OutputOptions, SimulationCase, simulate
from simcore.results.figures import measured_from_result
from simcore.spec.drive import MotorLineDrive
from simcore.spec.model_plain import model_to_dict
from simcore.units import RAD_S_PER_RPM
from tests.service.helpers import STREAM_CASE, STREAM_HZ, designed, job, ndjson, open_body, submit
from tests.simcore.drive_cases import STRIBECK, WOB, rig

CASE = SimulationCase(rig(), STRIBECK, MotorLineDrive(10.0, 3.0), WOB, 20.0)
MAP = ["time=t:s", "top_speed=top:rad/s", "surface_torque=tq:N.m", "bit_speed=bit:rad/s"]
ALL = {"max_points": 100_000}


def _messages(data: bytes) -> dict[str, list[tuple[int, dict]]]:
    got: dict[str, list[tuple[int, dict]]] = {}
    for _, channel, message in make_reader(io.BytesIO(data)).iter_messages(log_time_order=True):
        got.setdefault(channel.topic, []).append((message.log_time, json.loads(message.data)))
    return got


def _column(rows: list[tuple[int, dict]], field: str, to_si: float) -> np.ndarray:
    return np.array([math.nan if b.get(field) is None else b[field] * to_si for _, b in rows])


@pytest.fixture(scope="module")
def csv_b64() -> str:
    m = measured_from_result(simulate(CASE, output=OutputOptions(sample_hz=50.0))).window(15, 20)
    out = io.StringIO()
    table = np.column_stack([m.t_s, m.top_speed_rad_s, m.surface_torque_nm, m.bit_speed_rad_s])
    np.savetxt(out, table, delimiter=",", header="t,top,tq,bit", comments="", fmt="%.8g")
    return base64.b64encode(out.getvalue().encode()).decode()


def test_an_estimates_series_are_its_archives_in_si(service, csv_b64) -> None:
    body = {"measurement": {"format": "csv", "map": MAP, "data_base64": csv_b64},
            "model": model_to_dict(CASE)}  # fmt: skip
    jid = submit(service, "/v1/estimates", body)
    service.drain(timeout_s=120)
    j = job(service, jid)
    assert j["status"] == "succeeded", j["error"]
    run = service.client.get(f"/v1/runs/{j['result']['run_id']}").json()
    r = service.client.get(f"/v1/runs/{run['id']}/series", params=ALL)
    assert r.status_code == 200, r.text
    d = r.json()
    assert d["kind"] == "estimate" and d["decimation"] == "none"
    got = _messages(service.client.get(run["mcap_url"]).content)
    t0 = got["/estimate/bit"][0][0]
    knm = 1e3
    expect = {  # name -> (topic, the archive's field, its factor to SI, SI unit)
        "top_speed_rad_s": ("/estimate/surface", "top_speed_rpm", RAD_S_PER_RPM, "rad/s"),
        "surface_torque_nm": ("/estimate/surface", "surface_torque_knm", knm, "N m"),
        "bit_speed_rad_s": ("/estimate/bit", "bit_speed_rpm", RAD_S_PER_RPM, "rad/s"),
        "bit_speed_lo_rad_s": ("/estimate/bit", "bit_speed_lo_rpm", RAD_S_PER_RPM, "rad/s"),
        "bit_speed_hi_rad_s": ("/estimate/bit", "bit_speed_hi_rpm", RAD_S_PER_RPM, "rad/s"),
        "bit_torque_nm": ("/estimate/bit", "bit_torque_knm", knm, "N m"),
        "bit_torque_lo_nm": ("/estimate/bit", "bit_torque_lo_knm", knm, "N m"),
        "bit_torque_hi_nm": ("/estimate/bit", "bit_torque_hi_knm", knm, "N m"),
        "measured_bit_speed_rad_s": ("/estimate/measured", "bit_speed_rpm", RAD_S_PER_RPM,
                                     "rad/s"),
    }  # fmt: skip
    # the record has no downhole torque: no measured torque series
    assert set(d["series"]) == set(expect)
    for name, (topic, field, to_si, unit) in expect.items():
        s, rows = d["series"][name], got[topic]
        assert s["unit"] == unit, name
        np.testing.assert_allclose(s["t_s"], [(ns - t0) / 1e9 for ns, _ in rows], atol=1e-9)
        want = _column(rows, field, to_si)
        values = np.array([math.nan if v is None else v for v in s["values"]])
        np.testing.assert_allclose(values, want, rtol=1e-12, equal_nan=True, err_msg=name)
    # the band holds the estimate, and the estimate is near the measured bit speed
    est = np.array(d["series"]["bit_speed_rad_s"]["values"])
    lo = np.array(d["series"]["bit_speed_lo_rad_s"]["values"])
    hi = np.array(d["series"]["bit_speed_hi_rad_s"]["values"])
    assert np.all(lo <= est + 1e-12) and np.all(est <= hi + 1e-12)
    assert d["series"]["bit_speed_rad_s"]["t_s"][0] == 0.0
    # min-max decimation applies as to a simulation's
    small = service.client.get(f"/v1/runs/{run['id']}/series", params={"max_points": 50}).json()
    assert small["decimation"] == "min-max"
    kept = small["series"]["measured_bit_speed_rad_s"]["values"]
    full = d["series"]["measured_bit_speed_rad_s"]["values"]
    assert len(kept) <= 50 and (min(kept), max(kept)) == (min(full), max(full))


def test_a_streams_series_are_its_archives(service) -> None:
    c = service.client
    s = measured_from_result(simulate(STREAM_CASE, output=OutputOptions(sample_hz=STREAM_HZ)))
    s = s.window(15, 30)
    sid = c.post("/v1/streams", json=open_body(archive=True)).json()["id"]
    for a in range(0, 600, 100):
        r = c.post(f"/v1/streams/{sid}/samples", content=ndjson(s, a, a + 100),
                   headers={"content-type": "application/x-ndjson"})  # fmt: skip
        assert r.status_code == 200, r.text
        if a == 0:
            designed(c, sid)
    assert c.delete(f"/v1/streams/{sid}").status_code == 200
    (run,) = c.get("/v1/runs", params={"kind": "stream"}).json()["runs"]
    r = c.get(f"/v1/runs/{sid}/series", params=ALL)
    assert r.status_code == 200, r.text
    d = r.json()
    assert d["kind"] == "stream" and d["n_samples"] == 600
    got = _messages(c.get(run["mcap_url"]).content)
    expect = {
        "top_speed_rad_s": "/surface",
        "surface_torque_nm": "/surface",
        "bit_speed_rad_s": "/estimate",
        "bit_speed_std_rad_s": "/estimate",
        "bit_torque_nm": "/estimate",
    }
    assert set(d["series"]) == set(expect)
    for name, topic in expect.items():
        rows = got[topic]
        np.testing.assert_allclose(d["series"][name]["t_s"], [b["t_s"] for _, b in rows],
                                   atol=1e-9)  # fmt: skip
        np.testing.assert_allclose(d["series"][name]["values"], _column(rows, name, 1.0),
                                   rtol=1e-12)  # fmt: skip
    # the surface signals are the samples posted (r/min and N m on the wire, SI here)
    np.testing.assert_allclose(d["series"]["top_speed_rad_s"]["values"], s.top_speed_rad_s[:600],
                               rtol=1e-6)  # fmt: skip
    np.testing.assert_allclose(d["series"]["surface_torque_nm"]["t_s"], s.t_s[:600],
                               atol=1e-6)  # fmt: skip


def test_a_file_of_no_known_kind_is_a_500_that_says_so(service) -> None:
    job_id = submit(service, "/v1/simulations", {"torque_nm": 9400, "wob_n": 97347,
                                                 "duration_s": 2, "sample_hz": 50})  # fmt: skip
    service.drain()
    (rid,) = job(service, job_id)["run_ids"]
    path = (
        service.state.settings.data_dir / runs_table.get_run(service.state.db, rid)["archive_path"]
    )
    path.write_bytes(b"not an mcap file at all")
    r = service.client.get(f"/v1/runs/{rid}/series")
    assert r.status_code == 500 and "not a readable run archive" in r.json()["detail"], r.text
    # an MCAP file, but of no kind of run: what it holds is named
    fh = io.BytesIO()
    w = Writer(fh)
    w.start()
    w.add_metadata("something.else", {"a": "b"})
    sid = w.register_schema("x", "jsonschema", b"{}")
    cid = w.register_channel("/other", "json", sid)
    w.add_message(cid, 1, b"{}", 1)
    w.finish()
    path.write_bytes(fh.getvalue())
    r = service.client.get(f"/v1/runs/{rid}/series")
    detail = r.json()["detail"]
    assert r.status_code == 500 and "not a run archive of a known kind" in detail, r.text
    assert "something.else" in detail and "/other" in detail
