"""A calibrated model stored under a name is optimised and recommended for like a preset:
calibrate (a job), read it back by name, optimise by that name and by the inline model,
and get a recommendation for it; the recommended point, simulated independently with the
calibrated model, runs without sticking."""

from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest

from service.cli import main
from simcore import OutputOptions, simulate
from simcore.results.figures import measured_from_result
from simcore.spec.drive import with_control
from simcore.spec.model_plain import case_from_model
from tests.service.helpers import CALIBRATION_TEMPLATE, calibration_request, job, submit

NAME = "lab-rig-calibrated"
GRID = {"speed_rad_s": [1.0, 1.5, 2.0, 2.5, 3.0], "wob_n": [500.0, 600.0], "duration_s": 20.0,
        "sample_hz": 0.0, "current_speed_rad_s": 1.5, "current_wob_n": 500.0}  # fmt: skip


def calibrated(service) -> dict:
    jid = submit(service, "/v1/calibrations", calibration_request())
    service.drain(timeout_s=300)
    j = job(service, jid)
    assert j["status"] == "succeeded", j["error"]
    return j


def test_a_calibrated_model_is_optimised_by_name_and_inline_and_recommended_for(
    service, capsys: pytest.CaptureFixture[str]
) -> None:
    cal = calibrated(service)
    stored = service.client.get(f"/v1/models/{NAME}").json()
    assert stored["job_id"] == cal["id"] and stored["model"] == cal["result"]["model"]
    assert stored["fitted"]["ki"]["value"] == cal["result"]["fitted"]["ki"]["value"]
    names = [m["name"] for m in service.client.get("/v1/models").json()["models"]]
    assert names == [NAME]

    by_name = submit(service, "/v1/optimisations", {"model": NAME, **GRID})
    inline = submit(service, "/v1/optimisations", {"model": stored["model"], **GRID})
    service.drain(timeout_s=600)
    jobs = [job(service, by_name), job(service, inline)]
    for j in jobs:
        assert j["status"] == "succeeded", j["error"]
    # the name was resolved when the job was accepted: its spec holds the model itself
    spec = service.state.db.row("SELECT spec FROM jobs WHERE id = $id", {"id": by_name})
    assert json.loads(spec["spec"])["model"] == stored["model"]
    assert jobs[0]["result"]["recommendation"] == jobs[1]["result"]["recommendation"]

    rec = service.client.get(f"/v1/formations/{NAME}/recommendation?strategy=min_change")
    assert rec.status_code == 200, rec.text
    r = rec.json()
    assert r["formation"] == NAME and r["drive_kind"] == "speed_pi"
    assert r["job_ids"][0] in (by_name, inline)  # the newest optimisation of the model
    assert (r["speed_rad_s"], r["wob_n"]) != (1.5, 500.0)  # the current point sticks
    # an independent run of the calibrated model at the recommended point does not stick
    case = case_from_model(stored["model"], 20.0)
    case = replace(case, drive=with_control(case.drive, r["speed_rad_s"]), wob_n=r["wob_n"])
    run = measured_from_result(simulate(case, output=OutputOptions(sample_hz=200.0)))
    assert run.bit_speed_rad_s is not None
    assert np.asarray(run.bit_speed_rad_s)[run.t_s > 10.0].min() > 0.1

    # the CLI on the same model and grid chooses the same point
    code = main(["optimise", "--model", json.dumps(stored["model"]), "--speed-rad-s", "1:3:0.5",
                 "--wob-n", "500:600:100", "--duration", "20", "--current", "1.5,0.5",
                 "--workers", "1", "--json"])  # fmt: skip
    assert code == 0
    cli = json.loads(capsys.readouterr().out)
    assert cli["recommendation"] == jobs[1]["result"]["recommendation"]


def test_submit_sends_a_model_by_name_or_as_json() -> None:
    from service.cli import build_parser
    from service.cli.server_cmd import _optimisation_body

    def body(*opts: str) -> dict:
        return _optimisation_body(build_parser().parse_args(["submit", "optimise", *opts]))

    assert body("--model", NAME, "--speed-rad-s", "1,2", "--wob-n", "500") == {
        "model": NAME, "speed_rad_s": [1.0, 2.0], "wob_n": [500.0]}  # fmt: skip
    assert body("--model", json.dumps(CALIBRATION_TEMPLATE))["model"] == CALIBRATION_TEMPLATE


def test_the_cli_refuses_a_model_with_a_formation_or_a_speed_grid_on_a_torque_drive(
    capsys: pytest.CaptureFixture[str],
) -> None:
    model = json.dumps(CALIBRATION_TEMPLATE)
    grid = ["--speed-rad-s", "1:2:1", "--wob-n", "500"]
    assert main(["optimise", "--model", model, "--formation", "soft", *grid]) == 2
    assert "formation" in capsys.readouterr().err
    torque = json.dumps(
        {**CALIBRATION_TEMPLATE, "drive": {"kind": "constant_torque", "torque_nm": 7.0}}
    )
    assert main(["optimise", "--model", torque, *grid]) == 2
    assert "--speed" in capsys.readouterr().err


@pytest.mark.parametrize(
    ("body", "field"),
    [
        ({"model": "no-such-model", **GRID}, "model"),
        ({"model": CALIBRATION_TEMPLATE, "formation": "soft", **GRID}, "formation"),
        ({"model": CALIBRATION_TEMPLATE, "kp_nms_per_rad": 1.0, **GRID}, "kp_nms_per_rad"),
        (
            {
                "model": {
                    **CALIBRATION_TEMPLATE,
                    "drive": {"kind": "constant_torque", "torque_nm": 7.0},
                },
                **GRID,
            },
            "speed_rad_s",
        ),  # fmt: skip
        (
            {"model": CALIBRATION_TEMPLATE, "speed_rad_s": [1.5]},
            "wob_n",
        ),  # no paper grid for a model
    ],
)
def test_bad_model_optimisations_are_422_naming_the_field(service, body, field) -> None:
    r = service.client.post("/v1/optimisations", json=body)
    assert r.status_code == 422, r.text
    assert field in r.text
