"""A many-section string through the API and the CLI: the same JSON, the implicit path
chosen and recorded, a bad section refused naming the field."""

from __future__ import annotations

import json

from tests.service.helpers import FIELD_BODY, GEOMETRY, SECTIONS, stickslip


def test_api_runs_a_sections_string_on_the_implicit_path(make_service) -> None:
    svc = make_service("local")
    r = svc.client.post(
        "/v1/simulations", json={**FIELD_BODY, "string": {"kind": "geometry", **GEOMETRY}}
    )
    assert r.status_code == 202, r.text
    svc.drain()
    job = svc.client.get(f"/v1/jobs/{r.json()['id']}").json()
    assert job["status"] == "succeeded", job["error"]
    assert job["result"]["solver"]["method"] == "implicit"
    assert job["result"]["damping"].startswith("distributed")


def test_api_refuses_a_bad_section_naming_it(service) -> None:
    bad = [{**SECTIONS[0], "inner_diameter_m": -1.0}, *SECTIONS[1:]]
    r = service.client.post(
        "/v1/simulations",
        json={**FIELD_BODY, "string": {"kind": "geometry", **GEOMETRY, "sections": bad}},
    )
    assert r.status_code == 422
    locs = [".".join(str(p) for p in d["loc"]) for d in r.json()["detail"]]
    assert any(loc.endswith("sections.0.inner_diameter_m") for loc in locs), locs


def test_cli_takes_the_same_string_json() -> None:
    out = stickslip(
        "simulate", "--json", "--speed-rpm", "60", "--wob-n", "80000", "--duration", "10",
        "--string", json.dumps({"kind": "geometry", **GEOMETRY}),
    )  # fmt: skip
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert data["solver"]["method"] == "implicit" and data["damping"].startswith("distributed")
