"""A formation's LuGre bristles through POST /v1/simulations: accepted, stored with the run's
formation; out of bounds a 422 naming the field (the bound is simcore's)."""

from __future__ import annotations

import pytest

from service.schemas.common import BristlesIn
from simcore.spec.bounds import BOUNDS
from tests.service.helpers import field_of

BRISTLES = {"stiffness_per_rad": 1000.0, "damping_s_per_rad": 0.2}
ROCK = {"name": "bristly_rock", "mu_c": 0.5, "mu_s": 0.8, "bristles": BRISTLES}


def test_a_formation_with_bristles_runs_and_keeps_them(service) -> None:
    r = service.client.post("/v1/simulations", json={"formation": ROCK, "duration_s": 5})
    assert r.status_code == 202, r.text
    service.drain()
    job = service.client.get(f"/v1/jobs/{r.json()['id']}").json()
    assert job["status"] == "succeeded", job["error"]
    run = service.client.get(f"/v1/runs/{job['run_ids'][0]}").json()
    assert run["formation_spec"]["bristles"] == BRISTLES


@pytest.mark.parametrize(
    ("bristles", "field"),
    [
        ({**BRISTLES, "stiffness_per_rad": 0.0}, "bristles.stiffness_per_rad"),
        ({**BRISTLES, "stiffness_per_rad": 1e12}, "bristles.stiffness_per_rad"),
        ({**BRISTLES, "damping_s_per_rad": -1.0}, "bristles.damping_s_per_rad"),
        ({**BRISTLES, "sigma1": 0.2}, "bristles.sigma1"),
        ({"stiffness_per_rad": 1000.0}, "bristles.damping_s_per_rad"),
    ],
)
def test_bad_bristles_are_422_naming_the_field(service, bristles: dict, field: str) -> None:
    r = service.client.post("/v1/simulations", json={"formation": {**ROCK, "bristles": bristles}})
    assert r.status_code == 422
    loc = field_of(r)  # body.formation.custom.bristles...: the custom formation's tag
    assert loc.startswith("body.formation") and loc.endswith(field), loc


def test_the_schema_bounds_are_the_cores() -> None:
    props = BristlesIn.model_json_schema()["properties"]
    for name in ("stiffness_per_rad", "damping_s_per_rad"):
        bound = BOUNDS[f"formation.bristles.{name}"]
        assert props[name].get("maximum") == bound.hi, name
