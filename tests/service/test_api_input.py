"""Bad input, limits and access: 400, 401, 413, 422 naming the field, idempotency, CORS."""

from __future__ import annotations

import pytest

from simcore.spec.bounds import BOUNDS
from tests.service.helpers import BASE, field_of


def test_the_issue_example_and_an_empty_body_are_complete_requests(service) -> None:
    for body in (BASE, {}, {"formation": "soft"}):
        r = service.client.post("/v1/simulations", json=body)
        assert r.status_code == 202, r.text
        assert r.json()["status"] == "queued"
        assert r.headers["location"] == f"/v1/jobs/{r.json()['id']}"
    job = service.client.get(f"/v1/jobs/{r.json()['id']}").json()
    assert job["status"] == "queued" and job["progress"] == 0 and job["run_ids"] == []


def test_no_body_at_all_is_the_base_case(service) -> None:
    r = service.client.post("/v1/simulations")
    assert r.status_code == 202, r.text


@pytest.mark.parametrize(
    ("body", "field"),
    [
        ({"wob_n": -1}, "wob_n"),
        ({"duration_s": 0}, "duration_s"),
        ({"duration_s": 1e9}, "duration_s"),
        ({"sample_hz": 5000}, "sample_hz"),
        ({"torque_nm": "lots"}, "torque_nm"),
        ({"formation": "granite"}, "formation"),
        ({"string": "wang2023", "formation": {"name": "x", "mu_c": 0.5, "mu_s": 9}}, "formation"),
        ({"string": {"kind": "lumped", "drive_inertia_kg_m2": 1, "pipe_inertia_kg_m2": [1],
                     "collar_inertia_kg_m2": [1], "bit_inertia_kg_m2": 1,
                     "stiffness_nm_per_rad": [1, 1], "damping_nms_per_rad": [1, 1, 1]}},
         "string.stiffness_nm_per_rad"),
        ({"unknown_field": 1}, "unknown_field"),
    ],
)  # fmt: skip
def test_422_names_the_field(service, body, field) -> None:
    r = service.client.post("/v1/simulations", json=body)
    assert field in field_of(r)


def test_a_physics_bound_is_422_naming_the_field(service) -> None:
    # mu_s < mu_c passes the schema's per-field bounds; simcore refuses it and names it
    r = service.client.post(
        "/v1/simulations", json={"formation": {"name": "odd", "mu_c": 0.6, "mu_s": 0.5}}
    )
    assert field_of(r) == "body.formation.mu_s"
    assert "mu_c" in r.json()["message"]


def test_two_drives_at_once_are_refused(service) -> None:
    r = service.client.post("/v1/simulations", json={"torque_nm": 9000, "speed_rpm": 60})
    assert r.status_code == 422 and "speed_rpm" in r.json()["message"]


def test_malformed_json_is_400(service) -> None:
    r = service.client.post(
        "/v1/simulations", content=b'{"torque_nm": 1', headers={"content-type": "application/json"}
    )
    assert r.status_code == 400
    assert "malformed JSON" in r.json()["detail"]


def test_body_limit_is_413(make_service) -> None:
    svc = make_service(max_body_bytes=2048)
    big = {"torque_nm": 9000, "padding": "x" * 5000}
    assert svc.client.post("/v1/simulations", json=big).status_code == 413

    # also without a content-length (chunked): the middleware counts the bytes
    async def chunks():
        yield b'{"torque_nm": 9000, "x": "'
        for _ in range(10):
            yield b"y" * 500
        yield b'"}'

    r = svc.client.post(
        "/v1/simulations", content=chunks(), headers={"content-type": "application/json"}
    )
    assert r.status_code == 413


def test_bearer_token_guards_every_mutating_request(make_service) -> None:
    svc = make_service(api_token="s3cret")
    assert svc.client.post("/v1/simulations", json=BASE).status_code == 401
    assert svc.client.post("/v1/optimisations", json={}).status_code == 401
    bad = {"Authorization": "Bearer nope"}
    assert svc.client.post("/v1/simulations", json=BASE, headers=bad).status_code == 401
    good = {"Authorization": "Bearer s3cret"}
    r = svc.client.post("/v1/simulations", json=BASE, headers=good)
    assert r.status_code == 202
    job = r.json()["id"]
    assert svc.client.delete(f"/v1/jobs/{job}").status_code == 401
    assert svc.client.get(f"/v1/jobs/{job}").status_code == 200  # reading needs no token
    assert svc.client.delete(f"/v1/jobs/{job}", headers=good).json()["status"] == "cancelled"


def test_idempotency_key(service) -> None:
    key = {"Idempotency-Key": "abc-123"}
    first = service.client.post("/v1/simulations", json=BASE, headers=key)
    again = service.client.post("/v1/simulations", json=dict(reversed(BASE.items())), headers=key)
    assert first.status_code == again.status_code == 202
    assert first.json()["id"] == again.json()["id"]
    other = service.client.post("/v1/simulations", json={**BASE, "wob_n": 90000}, headers=key)
    assert field_of(other) == "header.Idempotency-Key"
    kind = service.client.post("/v1/optimisations", json={"formation": "soft"}, headers=key)
    assert kind.status_code == 422
    n = service.state.db.row("SELECT count(*) AS n FROM jobs")["n"]
    assert n == 1


def test_a_custom_formation_cannot_take_a_preset_name_or_change_coefficients(service) -> None:
    custom = {"name": "shale", "mu_c": 0.3, "mu_s": 0.5}
    assert service.client.post("/v1/simulations", json={"formation": custom}).status_code == 202
    assert service.client.post("/v1/simulations", json={"formation": custom}).status_code == 202
    changed = service.client.post("/v1/simulations", json={"formation": {**custom, "mu_s": 0.6}})
    assert field_of(changed) == "body.formation.name"
    preset = service.client.post("/v1/simulations", json={"formation": {**custom, "name": "soft"}})
    assert field_of(preset) == "body.formation.name"
    names = {
        f["name"]: f["custom"] for f in service.client.get("/v1/formations").json()["formations"]
    }
    assert names == {
        "wang2023_base": False,
        "soft": False,
        "medium_hard": False,
        "hard": False,
        "shale": True,
    }


def test_optimisation_input(service) -> None:
    ok = {
        "formation": "soft",
        "torque_nm": [3000, 3600, 4200, 4500],
        "wob_n": [93000, 72000, 58000],
        "duration_s": 300,
    }
    assert service.client.post("/v1/optimisations", json=ok).status_code == 202
    assert (
        service.client.post("/v1/optimisations", json={"formation": "hard"}).status_code == 202
    )  # paper's grid
    r = service.client.post("/v1/optimisations", json={"formation": "wang2023_base"})
    assert r.status_code == 422 and "wob_n" in r.json()["message"]
    big = {
        "formation": "soft",
        "torque_nm": list(range(1000, 1100)),
        "wob_n": list(range(50000, 50100)),
    }
    assert "cells" in service.client.post("/v1/optimisations", json=big).json()["message"]
    r = service.client.post("/v1/optimisations", json={**ok, "torque_nm": [3000, -1]})
    assert field_of(r) == "body.torque_nm.1"


def test_unknown_ids_are_404(service) -> None:
    for url in ("/v1/jobs/nope", "/v1/jobs/nope/events", "/v1/runs/nope", "/v1/runs/nope/mcap",
                "/v1/runs/nope/layout", "/v1/formations/granite/recommendation"):  # fmt: skip
        r = service.client.get(url)
        assert r.status_code == 404, url
        assert r.json()["detail"]
    assert service.client.delete("/v1/jobs/nope").status_code == 404


def test_health_and_docs(service) -> None:
    assert service.client.get("/healthz").json() == {"status": "ok"}
    ready = service.client.get("/readyz")
    assert (
        ready.status_code == 200 and ready.json()["schema_version"] == ready.json()["schema_head"]
    )
    assert service.client.get("/docs").status_code == 200
    spec = service.client.get("/openapi.json").json()
    post = spec["paths"]["/v1/simulations"]["post"]
    assert {"202", "400", "401", "413", "422"} <= set(post["responses"])
    wob = spec["components"]["schemas"]["SimulationRequest"]["properties"]["wob_n"]
    # simcore's bound, not a copy: W = 0 (the bit off bottom) is allowed, as in the core
    assert (wob["minimum"], wob["maximum"]) == (0, BOUNDS["wob_n"].hi) and "[N]" in wob[
        "description"
    ]
    off_bottom = service.client.post("/v1/simulations", json={**BASE, "wob_n": 0, "duration_s": 1})
    assert off_bottom.status_code == 202, off_bottom.text


def test_cors_preflight_for_a_range_request(service) -> None:
    r = service.client.request(
        "OPTIONS",
        "/v1/runs/x/mcap",
        headers={"Origin": "https://app.foxglove.dev", "Access-Control-Request-Method": "GET",
                 "Access-Control-Request-Headers": "range"},
    )  # fmt: skip
    assert r.status_code == 200
    assert r.headers["access-control-allow-origin"] == "*"
    assert "range" in r.headers["access-control-allow-headers"].lower()


@pytest.mark.parametrize(
    ("path", "body", "field"),
    [
        ("/v1/simulations", {"torque_nm": True}, "torque_nm"),
        ("/v1/simulations", {"torque_nm": "5000"}, "torque_nm"),
        ("/v1/simulations", {"wob_n": False}, "wob_n"),
        ("/v1/simulations", {"sample_hz": "10"}, "sample_hz"),
        ("/v1/simulations", {"formation": {"name": "x", "mu_c": "0.3", "mu_s": 0.5}}, "formation"),
        ("/v1/optimisations", {"formation": "soft", "torque_nm": [3000, True]}, "torque_nm.1"),
        ("/v1/optimisations", {"formation": "soft", "duration_s": "300"}, "duration_s"),
        ("/v1/optimisations", {"formation": "soft", "robust_only": "yes"}, "robust_only"),
        ("/v1/optimisations", {"formation": "soft", "limits": {"max_torque_nm": True}},
         "limits.max_torque_nm"),
    ],
)  # fmt: skip
def test_booleans_and_numeric_strings_are_not_numbers(service, path, body, field) -> None:
    r = service.client.post(path, json=body)
    assert field_of(r).startswith(f"body.{field}"), r.json()


def test_ints_are_still_numbers(service) -> None:
    r = service.client.post("/v1/simulations", json={"torque_nm": 5000, "wob_n": 90000})
    assert r.status_code == 202, r.text
    spec = service.state.db.row("SELECT spec FROM jobs WHERE id = ?", [r.json()["id"]])
    assert '"torque_nm":5000.0' in spec["spec"].replace(" ", "")


@pytest.mark.parametrize(
    ("path", "body", "field"),
    [
        ("/v1/simulations", {"torque_nm": 9000, "speed_rpm": 60}, "speed_rpm"),
        ("/v1/simulations", {"torque_nm": 9000, "kp_nms_per_rad": 5}, "kp_nms_per_rad"),
        ("/v1/simulations", {"duration_s": 3600, "sample_hz": 200}, "sample_hz"),
        ("/v1/optimisations", {"formation": "wang2023_base"}, "wob_n"),
        ("/v1/optimisations", {"formation": "wang2023_base", "wob_n": [9e4]}, "torque_nm"),
        ("/v1/optimisations", {"torque_nm": [3000], "speed_rad_s": [5]}, "speed_rad_s"),
        ("/v1/optimisations", {"torque_nm": [3000], "current_speed_rad_s": 5},
         "current_speed_rad_s"),
        ("/v1/optimisations", {"torque_nm": list(range(1000, 1100)),
                               "wob_n": list(range(50000, 50005))}, "torque_nm"),
        ("/v1/optimisations", {"duration_s": 3600, "sample_hz": 200}, "sample_hz"),
    ],
)  # fmt: skip
def test_a_cross_field_rule_names_its_field(service, path, body, field) -> None:
    r = service.client.post(path, json=body)
    assert field_of(r) == f"body.{field}", r.json()
    assert r.json()["message"].startswith(f"{field}: ")


def test_the_safety_margin_field_reaches_simcores_selection(service) -> None:
    from service.convert import optimisation_of
    from service.schemas.optimisations import OptimisationRequest

    body = {"formation": "soft", "torque_nm": [3000, 3600, 4200], "wob_n": [93000]}
    # default: 5 % of the largest torque (simcore.studies.selection.default_safety_margin)
    assert optimisation_of(OptimisationRequest(**body)).margin == pytest.approx(210.0)
    assert optimisation_of(OptimisationRequest(**body, safety_margin=150.0)).margin == 150.0
    assert optimisation_of(OptimisationRequest(**body, safety_margin=0)).margin == 0.0
    r = service.client.post("/v1/optimisations", json={**body, "safety_margin": -1})
    assert r.status_code == 422 and field_of(r) == "body.safety_margin"


@pytest.mark.parametrize(
    "name", ["length_m", "outer_diameter_m", "shear_modulus_pa", "density_kg_m3"]
)
def test_the_service_and_the_core_refuse_the_same_section(service, name) -> None:
    # just above simcore's cap: both edges refuse it, naming the field (one bound, two users)
    from simcore import ParameterError
    from simcore.spec.geometry import Section

    ok = {"length_m": 1000.0, "outer_diameter_m": 0.127, "inner_diameter_m": 0.1, "n_elements": 4}
    bad = {**ok, name: BOUNDS[f"section.{name}"].hi * 1.01}
    with pytest.raises(ParameterError, match=f"pipe.{name}"):
        Section(**bad, label="pipe")
    string = {"kind": "geometry", "pipe": bad, "collar": {**ok, "length_m": 200.0}}
    r = service.client.post("/v1/simulations", json={"string": string})
    locs = [".".join(map(str, d["loc"])) for d in r.json()["detail"]]
    assert any(loc.endswith(f".geometry.pipe.{name}") for loc in locs), locs


@pytest.mark.parametrize(("g_pa", "status"), [(1e-300, 422), (26.9e9, 202)])
def test_a_vanishing_shear_modulus_is_refused_naming_the_field(service, g_pa, status) -> None:
    # 1e-300 Pa is positive but no solid (it used to reach the integrator); an aluminium
    # pipe's 26.9 GPa is a string
    pipe = {"length_m": 1000.0, "outer_diameter_m": 0.127, "inner_diameter_m": 0.1,
            "n_elements": 4, "shear_modulus_pa": g_pa}  # fmt: skip
    collar = {"length_m": 200.0, "outer_diameter_m": 0.2, "inner_diameter_m": 0.07, "n_elements": 2}
    string = {"kind": "geometry", "pipe": pipe, "collar": collar}
    r = service.client.post("/v1/simulations", json={"string": string, "duration_s": 1})
    assert r.status_code == status, r.text
    if status == 422:
        locs = [".".join(map(str, d["loc"])) for d in r.json()["detail"]]
        assert any(loc.endswith("geometry.pipe.shear_modulus_pa") for loc in locs), locs
