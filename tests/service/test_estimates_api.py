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
