"""A formation's friction curve through POST /v1/simulations and the CLI: accepted, run, stored
and listed; bad curves are a 422 (or a CLI error) naming the field."""

from __future__ import annotations

import json
import typing
from dataclasses import MISSING, fields

import pytest

from service.schemas.common import CurveIn
from simcore.spec.bounds import BOUNDS
from simcore.spec.friction_curve import FRICTION_CURVES
from tests.service.helpers import field_of, rig, stickslip

GAUSS = {"kind": "generalised_stribeck", "stribeck_speed_rad_s": 2.0, "shape_exponent": 2.0,
         "viscous_s_per_rad": 0.01}  # fmt: skip
FLAT = {"name": "flat_rock", "mu_c": 0.5, "mu_s": 0.8, "curve": GAUSS}


def test_the_request_models_are_simcores_curves() -> None:
    """One request model per row of FRICTION_CURVES, with its fields, defaults and bounds:
    a curve added to simcore without its model here fails."""
    models = {m.model_fields["kind"].annotation.__args__[0]: m
              for m in typing.get_args(typing.get_args(CurveIn)[0])}  # fmt: skip
    assert set(models) == set(FRICTION_CURVES)
    for kind, cls in FRICTION_CURVES.items():
        own = {f.name: f.default for f in fields(cls)}
        got = {n: f for n, f in models[kind].model_fields.items() if n != "kind"}
        assert set(got) == set(own), kind
        for name, default in own.items():
            assert got[name].is_required() == (default is MISSING), (kind, name)
            if default is not MISSING:
                assert got[name].default == default, (kind, name)
        props = models[kind].model_json_schema()["properties"]
        for name in own:
            bound = BOUNDS[f"formation.curve.{name}"]
            assert props[name].get("maximum") == bound.hi, (kind, name)


def test_a_formation_with_its_curve_runs_and_is_listed_with_it(service) -> None:
    body = {"formation": FLAT, "duration_s": 20, "sample_hz": 0}
    r = service.client.post("/v1/simulations", json=body)
    assert r.status_code == 202, r.text
    service.drain()
    job = service.client.get(f"/v1/jobs/{r.json()['id']}").json()
    assert job["status"] == "succeeded", job["error"]
    run = service.client.get(f"/v1/runs/{job['run_ids'][0]}").json()
    assert run["formation_spec"]["curve"] == GAUSS
    listed = {f["name"]: f for f in service.client.get("/v1/formations").json()["formations"]}
    assert listed["flat_rock"]["curve"] == GAUSS
    assert listed["flat_rock"]["stribeck_gamma_s_per_rad"] is None
    assert listed["soft"]["stribeck_gamma_s_per_rad"] == 0.9 and listed["soft"]["curve"] is None
    # the same name with another curve is another formation: refused
    other = {**FLAT, "curve": {**GAUSS, "shape_exponent": 3.0}}
    assert field_of(service.client.post("/v1/simulations", json={"formation": other})) == (
        "body.formation.name"
    )


@pytest.mark.parametrize(
    ("curve", "field"),
    [
        ({**GAUSS, "shape_exponent": 0.5}, "shape_exponent"),
        ({**GAUSS, "stribeck_speed_rad_s": 0}, "stribeck_speed_rad_s"),
        ({**GAUSS, "viscous_s_per_rad": -1}, "viscous_s_per_rad"),
        ({"kind": "stribeck", "gamma_s_per_rad": 2000}, "gamma_s_per_rad"),
        ({"kind": "coulomb"}, "curve.kind"),
        ({"kind": "stribeck", "delta": 2}, "delta"),
    ],
)
def test_a_bad_curve_is_422_naming_the_field(service, curve: dict, field: str) -> None:
    r = service.client.post("/v1/simulations", json={"formation": {**FLAT, "curve": curve}})
    loc = field_of(r)
    assert loc.startswith("body.formation") and loc.endswith(field), loc


def test_the_schema_bounds_are_the_cores() -> None:
    from service.schemas.common import GeneralisedStribeckCurveIn

    props = GeneralisedStribeckCurveIn.model_json_schema()["properties"]
    b = BOUNDS["formation.curve.shape_exponent"]
    assert props["shape_exponent"]["minimum"] == b.lo and props["shape_exponent"]["maximum"] == b.hi


def test_curve_and_the_gamma_shorthand_together_are_refused(service) -> None:
    both = {**FLAT, "stribeck_gamma_s_per_rad": 0.9}
    assert field_of(service.client.post("/v1/simulations", json={"formation": both})) == (
        "body.formation.custom.stribeck_gamma_s_per_rad"
    )


def test_the_cli_takes_a_friction_curve_for_any_formation() -> None:
    """The rig breaks away at the same time under either curve (the stuck phase and
    ``T_s = mu_s R_b W`` do not depend on the curve), and slips differently after."""
    args = ("--speed-rad-s", "3", "--kp", "0.8", "--ki", "0.4", "--torque-limit-nm", "12",
            "--duration", "20", "--json")  # fmt: skip
    plain = stickslip(*rig(*args))
    flat = stickslip(*rig("--friction-curve", json.dumps(GAUSS), *args))
    assert plain.returncode == 0 and flat.returncode == 0, flat.stderr
    a, b = json.loads(plain.stdout), json.loads(flat.stdout)
    assert b["first_slip_s"] == pytest.approx(a["first_slip_s"], rel=1e-9)
    assert b["events"] != a["events"]
    text = stickslip(*rig("--friction-curve", json.dumps(GAUSS), "--speed-rad-s", "3", "--kp", "0.8",
                          "--ki", "0.4", "--torque-limit-nm", "12", "--duration", "5"))  # fmt: skip
    assert "generalised Stribeck, v_s 2 rad/s, delta 2, viscous 0.01 s/rad" in text.stdout


def test_the_cli_names_a_bad_curve_field() -> None:
    bad = stickslip("simulate", "--friction-curve", json.dumps({**GAUSS, "shape_exponent": 0.5}))
    assert (
        bad.returncode == 2 and "friction_curve.generalised_stribeck.shape_exponent:" in bad.stderr
    )
    kind = stickslip("simulate", "--friction-curve", json.dumps({"kind": "coulomb"}))
    assert kind.returncode == 2 and "friction_curve.kind: 'coulomb' is not a kind" in kind.stderr
    model = stickslip("simulate", "--model", "{}", "--friction-curve", json.dumps(GAUSS))
    assert model.returncode == 2 and "not given with --model" in model.stderr


def test_an_optimisation_takes_a_formation_with_its_curve(service) -> None:
    body = {"formation": FLAT, "torque_nm": [9000, 10000], "wob_n": [97347], "duration_s": 5}
    r = service.client.post("/v1/optimisations", json=body)
    assert r.status_code == 202, r.text
    bad = {**body, "formation": {**FLAT, "curve": {**GAUSS, "shape_exponent": 11}}}
    assert field_of(service.client.post("/v1/optimisations", json=bad)).endswith("shape_exponent")
