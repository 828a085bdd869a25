"""A stored model whose formation has bristles runs under the LuGre law through the CLI's
``simulate --model FILE.json`` and the API's ``POST /v1/simulations``, neither of which
names a law: the numbers are simcore's with ``friction="lugre"``, not its hybrid ones."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from simcore import OutputOptions, SolverOptions, simulate
from simcore.spec.model_plain import case_from_model
from tests.service.helpers import CALIBRATION_TEMPLATE, job, stickslip, submit

BRISTLES = {"stiffness_per_rad": 1000.0, "damping_s_per_rad": 0.2}
# the calibration template's rig on a rock that sticks well (mu_s - mu_c = 0.3), bristled
ROCK = {**CALIBRATION_TEMPLATE["formation"], "mu_c": 0.5, "mu_s": 0.8, "bristles": BRISTLES}
MODEL = {**CALIBRATION_TEMPLATE, "formation": ROCK}
DURATION_S = 10.0
FIGURES = ("stick_fraction", "period_s", "first_slip_s")


def core(friction: str, sample_hz: float = 50.0) -> dict:
    r = simulate(case_from_model(MODEL, DURATION_S), solver=SolverOptions(friction=friction),  # type: ignore[arg-type]
                 output=OutputOptions(sample_hz=sample_hz))  # fmt: skip
    assert r.summary.regime == "stick_slip"
    return {k: getattr(r.summary, k) for k in FIGURES}


@pytest.fixture(scope="module")
def laws() -> dict[str, dict]:
    out = {law: core(law) for law in ("lugre", "hybrid")}
    assert out["lugre"]["stick_fraction"] != pytest.approx(
        out["hybrid"]["stick_fraction"], abs=1e-3
    )
    return out


def test_the_cli_simulates_a_bristled_model_file_as_lugre(tmp_path: Path, laws: dict) -> None:
    path = tmp_path / "model.json"
    path.write_text(json.dumps(MODEL))
    out = stickslip("simulate", "--model", str(path), "--duration", str(DURATION_S), "--json")
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert data["regime"] == "stick_slip"
    assert {k: data[k] for k in FIGURES} == pytest.approx(laws["lugre"], rel=1e-12)
    assert data["stick_fraction"] != pytest.approx(laws["hybrid"]["stick_fraction"], abs=1e-3)


def test_the_api_simulates_a_bristled_model_as_lugre(service, laws: dict) -> None:
    jid = submit(service, "/v1/simulations", {"model": MODEL, "duration_s": DURATION_S})
    service.drain()
    j = job(service, jid)
    assert j["status"] == "succeeded", j["error"]
    run = service.client.get(f"/v1/runs/{j['run_ids'][0]}").json()
    assert run["regime"] == "stick_slip"
    assert {k: run[k] for k in FIGURES} == pytest.approx(laws["lugre"], rel=1e-12)
    assert run["stick_fraction"] != pytest.approx(laws["hybrid"]["stick_fraction"], abs=1e-3)
