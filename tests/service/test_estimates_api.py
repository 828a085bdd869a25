"""POST /v1/estimates: a job on the local pool; its result is the CLI's JSON; a model by a
calibrated model's name is copied into the job; bad input is a 422 naming the field."""

from __future__ import annotations

import base64
import io

import numpy as np
import pytest

from simcore import OutputOptions, SimulationCase, simulate
from simcore.results.figures import measured_from_result
from simcore.spec.drive import MotorLineDrive
from simcore.spec.model_plain import model_to_dict
from tests.service.helpers import job, submit
from tests.simcore.drive_cases import STRIBECK, WOB, rig

CASE = SimulationCase(rig(), STRIBECK, MotorLineDrive(10.0, 3.0), WOB, 30.0)
MAP = ["time=t:s", "top_speed=top:rad/s", "surface_torque=tq:N.m", "bit_speed=bit:rad/s"]


@pytest.fixture(scope="module")
def csv_b64() -> str:
    m = measured_from_result(simulate(CASE, output=OutputOptions(sample_hz=100.0))).window(15, 30)
    out = io.StringIO()
    table = np.column_stack([m.t_s, m.top_speed_rad_s, m.surface_torque_nm, m.bit_speed_rad_s])
    np.savetxt(out, table, delimiter=",", header="t,top,tq,bit", comments="", fmt="%.8g")
    return base64.b64encode(out.getvalue().encode()).decode()


def body(csv_b64: str, **over: object) -> dict:
    return {"measurement": {"format": "csv", "map": MAP, "data_base64": csv_b64},
            "model": model_to_dict(CASE), **over}  # fmt: skip


def test_an_estimate_job_gives_the_figures_and_the_comparison(service, csv_b64) -> None:
    jid = submit(service, "/v1/estimates", body(csv_b64, series=True))
    service.drain(timeout_s=120)
    j = job(service, jid)
    assert j["status"] == "succeeded", j["error"]
    result = j["result"]
    assert result["method"] == "kalman"
    (cmp,) = result["comparisons"]
    assert cmp["correlation"] >= 0.9
    measured = cmp["measured"]["bit"]["stick_fraction"]
    assert abs(result["figures"]["bit"]["stick_fraction"] - measured) <= 0.03
    assert len(result["series"]["bit_speed"]) == result["samples"]


def test_an_unknown_model_name_and_a_bad_method_are_422s(service, csv_b64) -> None:
    r = service.client.post("/v1/estimates", json=body(csv_b64, model="no-such-model"))
    assert r.status_code == 422 and "no-such-model" in r.text
    r = service.client.post("/v1/estimates", json=body(csv_b64, method="magic"))
    assert r.status_code == 422 and "method" in r.text


def test_a_calibrated_model_by_name_in_the_api_and_the_cli(make_service, tmp_path, capsys) -> None:
    """The name is resolved when the job is accepted (its spec holds the model); the CLI's
    --model NAME reads the same stored model from the service's database."""
    import json

    from service.cli import main
    from tests.service.helpers import calibration_csv, calibration_request

    svc = make_service()
    # a short search: any succeeded calibration stores a model under its name
    cal = submit(svc, "/v1/calibrations", calibration_request(popsize=3, maxiter=1, local_nfev=2))
    svc.drain(timeout_s=300)
    assert job(svc, cal)["status"] == "succeeded", job(svc, cal)["error"]
    measurement = calibration_request()["measurement"]
    jid = submit(svc, "/v1/estimates", {"measurement": measurement, "model": "lab-rig-calibrated"})
    svc.drain(timeout_s=120)
    j = job(svc, jid)
    assert j["status"] == "succeeded", j["error"]
    spec = svc.state.db.row("SELECT spec FROM jobs WHERE id = $id", {"id": jid})
    stored = svc.client.get("/v1/models/lab-rig-calibrated").json()["model"]
    assert json.loads(spec["spec"])["model"] == stored
    data_dir = svc.state.settings.data_dir
    svc.close()  # DuckDB: one process's connections share one configuration
    path = tmp_path / "rig.csv"
    path.write_bytes(calibration_csv())
    code = main(["estimate", str(path), "--model", "lab-rig-calibrated", "--data-dir",
                 str(data_dir), "--map", ",".join(measurement["map"]), "--json"])  # fmt: skip
    assert code == 0
    out = json.loads(capsys.readouterr().out)
    same = {k: v for k, v in out["figures"].items() if k != "source"}  # the file's name differs
    assert same == {k: v for k, v in j["result"]["figures"].items() if k != "source"}


def test_an_estimate_job_stores_its_run_with_the_archive_and_an_overlay(service, csv_b64) -> None:
    """The job's run 0 is the estimate: its row holds the estimated bit speed's figures, its
    archive (read back by the official reader) the surface signals, the estimate with its
    band and the measured bit speed on one clock, and its overlay opens that one file with a
    layout whose every series is on one of its topics."""
    import json
    from urllib.parse import parse_qs, urlsplit

    from mcap.reader import make_reader

    from service.archive.display import display_bins
    from simcore.units import RAD_S_PER_RPM

    jid = submit(service, "/v1/estimates", body(csv_b64, series=True))
    service.drain(timeout_s=120)
    j = job(service, jid)
    assert j["status"] == "succeeded", j["error"]
    result, run_id = j["result"], j["result"]["run_id"]
    run = service.client.get(f"/v1/runs/{run_id}").json()
    assert run["job_id"] == jid and run["regime"] == result["figures"]["bit"]["regime"]
    assert run["stick_fraction"] == result["figures"]["bit"]["stick_fraction"]
    assert run["measured_mcap_url"] is None  # the measurement is in the run's own archive
    assert j["run_ids"] == [run_id]
    listed = service.client.get("/v1/runs", params={"job": jid}).json()["runs"]
    assert [r["id"] for r in listed] == [run_id] and listed[0]["regime"] == run["regime"]
    archive_dir = service.state.settings.data_dir / "archive"
    assert not list(archive_dir.glob(".*.tmp"))  # written under a temporary name, renamed
    data = service.client.get(run["mcap_url"]).content
    reader = make_reader(io.BytesIO(data))
    got: dict[str, list[dict]] = {}
    for _, channel, message in reader.iter_messages(log_time_order=True):
        got.setdefault(channel.topic, []).append(json.loads(message.data))
    assert set(got) == {"/estimate/surface", "/estimate/bit", "/estimate/measured",
                        "/estimate/figures"}  # fmt: skip
    # 100 Hz, faster than the viewer's bins (service/archive/display.py): 20 ms bins, the
    # estimate each bin's mean, its band the bin's extremes; the result keeps the full rate
    assert len(result["series"]["bit_speed"]) == result["samples"]
    bins = display_bins(np.asarray(result["series"]["t_s"]))
    assert bins is not None
    n = len(bins.starts)
    assert all(
        len(got[t]) == n for t in ("/estimate/surface", "/estimate/bit", "/estimate/measured")
    )
    rpm = np.array([m["bit_speed_rpm"] for m in got["/estimate/bit"]])
    lo = np.array([m["bit_speed_lo_rpm"] for m in got["/estimate/bit"]])
    hi = np.array([m["bit_speed_hi_rpm"] for m in got["/estimate/bit"]])
    full = np.asarray(result["series"]["bit_speed"])
    np.testing.assert_allclose(rpm * RAD_S_PER_RPM, bins.mean(full), rtol=1e-12)
    assert np.all(lo <= rpm) and np.all(rpm <= hi)
    # the measured bit speed is the record's own (simulated truth, written to 8 digits)
    m = measured_from_result(simulate(CASE, output=OutputOptions(sample_hz=100.0))).window(15, 30)
    truth = np.interp(result["series"]["t_s"], m.t_s, m.bit_speed_rad_s) / RAD_S_PER_RPM
    measured = np.array([x["bit_speed_rpm"] for x in got["/estimate/measured"]])
    np.testing.assert_allclose(measured, bins.mean(truth), rtol=1e-6, atol=1e-6)
    lowest = np.array([x["bit_speed_min_rpm"] for x in got["/estimate/measured"]])
    np.testing.assert_allclose(lowest, bins.low(truth), rtol=1e-6, atol=1e-6)
    (figures,) = got["/estimate/figures"]
    assert figures["figures"] == result["figures"]
    # the overlay: the one archive, with the layout that plots estimate, band and measurement
    r = service.client.get(run["overlay_viewer_url"], follow_redirects=False)
    assert r.status_code == 307
    query = parse_qs(urlsplit(r.headers["location"]).query)
    assert [urlsplit(u).path for u in query["ds.url"]] == [run["mcap_url"]]
    layout = service.client.get(urlsplit(query["layoutUrl"][0]).path).json()
    speed = [p["value"] for p in layout["configById"]["Plot!estimate_speed"]["paths"]]
    assert speed == ["/estimate/measured.bit_speed_rpm", "/estimate/measured.bit_speed_min_rpm",
                     "/estimate/measured.bit_speed_max_rpm", "/estimate/bit.bit_speed_rpm",
                     "/estimate/bit.bit_speed_lo_rpm", "/estimate/bit.bit_speed_hi_rpm",
                     "/estimate/surface.top_speed_rpm"]  # fmt: skip
    fields = {t: set(got[t][0]) for t in got}
    for plot in layout["configById"].values():
        for p in plot["paths"]:
            topic, field = p["value"].split(".", 1)
            assert field in fields[topic], p["value"]
    # the run opened alone has the same layout (its archive has no /string)
    alone = service.client.get(f"/v1/runs/{run_id}/layout").json()
    assert alone == layout


def test_an_estimate_over_the_archive_budget_is_refused_before_it_runs(
    make_service, csv_b64
) -> None:
    """The estimate's run keeps every sample of its window (13 values each in its archive,
    as many again in a result with ``series``): counted from the record before the job is
    queued, a 422 naming the window and the budget, and no job stored."""
    from service.db import jobs_table

    svc = make_service(max_job_sampled_values=10_000)
    r = svc.client.post("/v1/estimates", json=body(csv_b64))  # 15 s at 100 Hz: 1,501 samples
    assert r.status_code == 422, r.text
    assert r.json()["detail"][0]["loc"] == ["body", "window"]
    assert "1.95e+04 archived values" in r.text and "STICKSLIP_MAX_JOB_SAMPLED_VALUES" in r.text
    assert jobs_table.count_queued(svc.state.db) == 0  # nothing stored to run
    # 5 s of it (501 samples, 6,513 values) fits; with its series in the result it does not
    assert svc.client.post("/v1/estimates", json=body(csv_b64, window="15:20")).status_code == 202
    r = svc.client.post("/v1/estimates", json=body(csv_b64, window="15:20", series=True))
    assert r.status_code == 422 and "1.3e+04 archived values" in r.text


def test_the_static_capacity_in_either_unit_reaches_the_job_and_is_bounded_by_name(
    service, csv_b64
) -> None:
    from service.jobs.work.estimate import options_of
    from service.schemas.estimates import EstimateRequest
    from tests.service.helpers import field_of

    for extra in ({"static_torque_knm": 0.0025}, {"static_torque_nm": 2.5}):
        req = EstimateRequest.model_validate(body(csv_b64, **extra))
        assert options_of(req).static_torque_nm == pytest.approx(2.5)
    assert options_of(EstimateRequest.model_validate(body(csv_b64))).static_torque_nm is None
    for extra, field in (
        ({"static_torque_knm": -1}, "body.static_torque_knm"),
        ({"static_torque_knm": 2000}, "body.static_torque_knm"),  # over 1000 kN m
        ({"static_torque_nm": 0}, "body.static_torque_nm"),
        ({"static_torque_nm": 1.0, "static_torque_knm": 0.001}, "body.static_torque_knm"),
    ):
        r = service.client.post("/v1/estimates", json=body(csv_b64, **extra))
        assert field_of(r) == field, (extra, r.text)
