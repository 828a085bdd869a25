"""POST /v1/calibrations: a job on the local pool (progress, cancel, the best fit's run
archived), its fitted model simulated by POST /v1/simulations as returned."""

from __future__ import annotations

import json

import pytest

from service.jobs.coordinate.kinds import serial_run
from service.jobs.work.job import JobSpec, run_id_for
from service.jobs.work.tasks import run_job
from service.schemas.calibrations import CalibrationRequest, calibration_options
from simcore.studies.lab_rig import TRUE
from tests.service.helpers import (
    CALIBRATION_MAP,
    CALIBRATION_TEMPLATE,
    FlagAfter,
    calibration_request,
    job,
    submit,
)


def test_a_calibration_job_and_a_simulation_of_its_model(service) -> None:
    jid = submit(service, "/v1/calibrations", calibration_request())
    service.drain(timeout_s=300)
    j = job(service, jid)
    assert j["status"] == "succeeded", j["error"]
    assert j["progress"] == 1.0 and j["run_ids"] == [run_id_for(jid, 0)]
    result = j["result"]
    for name, row in result["fitted"].items():
        assert row["value"] == pytest.approx(TRUE[name], rel=0.05), name
    assert result["model"]["formation"]["name"] == "lab-rig-calibrated"
    run = service.client.get(f"/v1/runs/{j['run_ids'][0]}").json()
    assert run["archive_bytes"] > 0 and run["formation"] == "rig"
    sim = submit(service, "/v1/simulations",
                 {"model": result["model"], "duration_s": 10, "sample_hz": 200})  # fmt: skip
    service.drain()
    s = job(service, sim)
    assert s["status"] == "succeeded", s["error"]
    assert s["result"]["drive"]["ki_nm_per_rad"] == result["fitted"]["ki"]["value"]
    measured = result["comparison"]["measured"]
    assert s["result"]["period_s"] == pytest.approx(measured["period_s"], rel=0.05)
    listed = service.client.get("/v1/formations").json()["formations"]
    formations = {f["name"]: f for f in listed}
    assert formations["lab-rig-calibrated"]["n_runs"] == 1  # stored under its name, as a preset


@pytest.mark.parametrize(
    ("over", "field", "why"),
    [
        ({"fit": ["mu_q"]}, "fit", "one of ["),
        # a JSON list, refused for its values (lo >= hi), not for being a list
        ({"bounds": {"mu_s": [0.9, 0.1]}}, "bounds.mu_s", "lo < hi"),
        ({"bounds": {"mu_s": [0.1, 0.5, 0.9]}}, "bounds.mu_s", "at most 2"),
        ({"friction_law": "stribeck"}, "friction_law", "lugre"),
        ({"fit": ["bristle_stiffness"]}, "fit", "lugre"),  # the default law has no bristles
        ({"model": {**CALIBRATION_TEMPLATE, "wob_n": -1.0}}, "wob_n", "wob_n"),
        ({"model": {**CALIBRATION_TEMPLATE, "string": {"lumped": {**CALIBRATION_TEMPLATE["string"]["lumped"],  # type: ignore[dict-item]
                                                      "name": "$\\undefinedmacro{$"}}}},
         "model.string.lumped.name", "letters, digits"),
        ({"model": {**CALIBRATION_TEMPLATE, "formation": {**CALIBRATION_TEMPLATE["formation"], "name": ".."}}},  # type: ignore[dict-item]
         "name", "letters, digits"),
    ],
)  # fmt: skip
def test_bad_calibration_requests_are_422_naming_the_field(service, over, field, why) -> None:
    r = service.client.post("/v1/calibrations", json=calibration_request(**over))
    assert r.status_code == 422, r.text
    text = json.dumps(r.json())
    assert field in text and why in text, text
    assert "valid tuple" not in text


def test_bounds_given_as_json_lists_are_taken(service) -> None:
    """The API's bounds are usable: strict mode once refused every JSON list for a tuple."""
    body = calibration_request(fit=["mu_s"], bounds={"mu_s": [0.5, 0.8]})
    r = service.client.post("/v1/calibrations", json=body)
    assert r.status_code == 202, r.text
    req = CalibrationRequest.model_validate(body)
    assert req.bound_pairs == {"mu_s": (0.5, 0.8)}


def test_a_lugre_calibration_fitting_the_bristles_is_accepted(service) -> None:
    """The template has no bristles: accepted (the calibration starts from a first guess),
    and the job's runs get the law."""
    body = calibration_request(fit=["bristle_stiffness"], friction_law="lugre")
    r = service.client.post("/v1/calibrations", json=body)
    assert r.status_code == 202, r.text
    req = CalibrationRequest.model_validate(body)
    options = calibration_options(stick_threshold_rpm=None, friction_law=req.friction_law)
    assert options.solver.friction == "lugre"


def test_a_calibration_task_stops_at_the_next_generation_once_cancelled() -> None:
    body = calibration_request(fit=["mu_s"])  # surface signals only: mu_s goes to the search
    body["measurement"] = {**body["measurement"], "map": CALIBRATION_MAP[:3]}
    spec = JobSpec(job_id="c" * 32, kind="calibration", spec=body, epoch_ns=0)
    channel = FlagAfter(2)
    outcome = run_job(spec, channel, serial_run(spec.kind))
    assert outcome.cancelled and not outcome.ok and outcome.runs == []
    assert len(channel.reports) == 2


@pytest.mark.parametrize(
    ("model", "field"),
    [
        ({**CALIBRATION_TEMPLATE, "wob_n": "500"}, "model.wob_n"),
        ({**CALIBRATION_TEMPLATE, "drive": {"kind": "rocket"}}, "model.drive.kind"),
        ({k: v for k, v in CALIBRATION_TEMPLATE.items() if k != "drive"}, "model"),
        ({**CALIBRATION_TEMPLATE, "string": {"lumped": {**CALIBRATION_TEMPLATE["string"]["lumped"],  # type: ignore[dict-item]
                                            "bit_inertia_kg_m2": "heavy"}}}, "inertia"),
    ],
)  # fmt: skip
def test_a_bad_model_for_a_simulation_is_422_naming_the_field(service, model, field) -> None:
    r = service.client.post("/v1/simulations", json={"model": model, "duration_s": 5})
    assert r.status_code == 422, r.text
    assert field in json.dumps(r.json())


def test_a_model_and_a_drive_field_together_are_refused(service) -> None:
    r = service.client.post(
        "/v1/simulations", json={"model": CALIBRATION_TEMPLATE, "torque_nm": 5000}
    )
    assert r.status_code == 422 and "torque_nm" in r.text


def test_a_calibration_job_with_windows_states_their_std(service) -> None:
    jid = submit(
        service, "/v1/calibrations", calibration_request(window="5:10", bootstrap_windows=2)
    )
    service.drain(timeout_s=300)
    j = job(service, jid)
    assert j["status"] == "succeeded", j["error"]
    windows = j["result"]["windows"]
    assert windows["method"] == "batch means over windows"
    assert [round(a, 3) for a, _ in windows["windows_s"]] == [5.0, 7.5]
    for name, row in j["result"]["fitted"].items():
        assert row["window_std"] == windows["std"][name] and row["window_std"] > 0, name
    r = service.client.post("/v1/calibrations", json=calibration_request(bootstrap_windows=1))
    assert r.status_code == 422 and "bootstrap_windows" in r.text


def test_a_surface_only_calibration_job_recovers_friction_and_ki_within_5_percent(service) -> None:
    # what is not fitted is the rig's (the template's stiffness guess would be model error)
    lumped = {**CALIBRATION_TEMPLATE["string"]["lumped"], "stiffness_nm_per_rad": [10.0]}  # type: ignore[dict-item]
    body = calibration_request(
        fit=["mu_s", "mu_c", "ki"], model={**CALIBRATION_TEMPLATE, "string": {"lumped": lumped}}
    )
    body["measurement"] = {
        **body["measurement"],
        "map": CALIBRATION_MAP[:3],
    }  # time, top speed, torque
    jid = submit(service, "/v1/calibrations", body)
    service.drain(timeout_s=300)
    j = job(service, jid)
    assert j["status"] == "succeeded", j["error"]
    fitted = j["result"]["fitted"]
    assert {n: r["stage"] for n, r in fitted.items()} == {"mu_s": "search", "mu_c": "search",
                                                          "ki": "linear"}  # fmt: skip
    for name, row in fitted.items():
        assert row["value"] == pytest.approx(TRUE[name], rel=0.05), name
        assert row["identified"] and row["std"] > 0, name
    measured, simulated = (
        j["result"]["comparison"]["measured"],
        j["result"]["comparison"]["simulated"],
    )
    assert simulated["period_s"] == pytest.approx(measured["period_s"], rel=0.05)
