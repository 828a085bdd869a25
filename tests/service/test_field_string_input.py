"""A many-section string through the API and the CLI: the same JSON, the implicit path
chosen and recorded, a bad section refused naming the field."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path


def stickslip(*args: str) -> subprocess.CompletedProcess[str]:
    exe = shutil.which("stickslip", path=str(Path(sys.executable).parent))
    cmd = [exe] if exe else [sys.executable, "-m", "service.cli"]
    return subprocess.run([*cmd, *args], capture_output=True, text=True, timeout=300, check=False)


SECTIONS = [
    {"label": "dp", "length_m": 3000.0, "outer_diameter_m": 0.127,
     "inner_diameter_m": 0.1086, "element_length_m": 30.0, "extra_inertia_kg_m2": 78.0},
    {"label": "hwdp", "length_m": 140.0, "outer_diameter_m": 0.127,
     "inner_diameter_m": 0.0762, "n_elements": 7},
    {"label": "dc", "length_m": 180.0, "outer_diameter_m": 0.1651,
     "inner_diameter_m": 0.0714, "element_length_m": 9.0},
]  # fmt: skip
GEOMETRY = {
    "sections": SECTIONS,
    "drive_inertia_kg_m2": 930.0,
    "bit_inertia_kg_m2": 0.5,
    "bit": {"radius_m": 0.10795, "damping_nms_per_rad": 50.0},
    "drive_damping_nms_per_rad": 425.0,
    "damping": {"kind": "distributed", "wall_nms_per_rad_per_m": 0.01, "per_stiffness_s": 0.002},
}
BODY = {"speed_rpm": 60, "wob_n": 80000, "duration_s": 10, "sample_hz": 10}


def test_api_runs_a_sections_string_on_the_implicit_path(make_service) -> None:
    svc = make_service("local")
    r = svc.client.post(
        "/v1/simulations", json={**BODY, "string": {"kind": "geometry", **GEOMETRY}}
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
        json={**BODY, "string": {"kind": "geometry", **GEOMETRY, "sections": bad}},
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
