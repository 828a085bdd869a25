"""``stickslip simulate`` through the installed console script."""

from __future__ import annotations

import json

import pytest

from tests.service.helpers import stickslip

SUMMARY_FIELDS = {
    "regime",
    "first_slip_s",
    "stick_slip_ended_s",
    "bit_speed_mean_rad_s",
    "bit_speed_max_rad_s",
    "ssi",
    "stick_fraction",
    "period_s",
    "drive_bit_lag_rad",
    "rop_mean_m_per_h",
    "rop_peak_m_per_h",
}


def test_base_case_json_has_the_summary_fields_events_and_solver() -> None:
    out = stickslip("simulate", "--json")
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert set(data) >= SUMMARY_FIELDS
    assert data["regime"] in ("stuck", "stick_slip", "smooth")
    assert data["drive"] == {"kind": "constant_torque", "torque_nm": 9400.0}
    assert data["wob_n"] == 97_347.0 and data["duration_s"] == 100.0
    assert data["initial_state"] == "rest"
    kinds = [e["kind"] for e in data["events"]]
    assert kinds and set(kinds) <= {"slip", "stick"} and kinds[0] == "slip"
    assert all(
        a["t_s"] < b["t_s"] for a, b in zip(data["events"], data["events"][1:], strict=False)
    )
    assert {"steps", "rhs_evaluations", "events", "wall_time_s"} <= set(data["solver"])
    assert data["solver"]["events"] == len(data["events"])


def test_formation_runs_on_the_case_study_string_with_rop() -> None:
    out = stickslip(
        "simulate",
        "--formation",
        "soft",
        "--torque-nm",
        "4500",
        "--wob-n",
        "58000",
        "--duration",
        "300",
        "--json",
    )
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert data["string"] == "wang2023_case_study"
    assert data["regime"] == "smooth"
    assert data["rop_mean_m_per_h"] > 0 and data["rop_peak_m_per_h"] >= data["rop_mean_m_per_h"]


def test_readable_summary() -> None:
    out = stickslip("simulate", "--torque-nm", "11000")
    assert out.returncode == 0, out.stderr
    assert "regime               smooth" in out.stdout
    assert "constant torque 11 kN m" in out.stdout


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (["--duration", "0"], "duration_s = 0.0 s is out of range: must be in (0, 86400] s"),
        (["--duration", "90000"], "duration_s"),
        (["--string", "nope"], "preset = 'nope'"),
        (["--formation", '{"name": "x", "mu_c": 0.6, "mu_s": 0.5}'], "formation.mu_s = 0.5"),
        (
            [
                "--string",
                '{"kind": "lumped", "drive_inertia_kg_m2": -1, "pipe_inertia_kg_m2": [1], '
                '"collar_inertia_kg_m2": [1], "bit_inertia_kg_m2": 1, "stiffness_nm_per_rad": [1, 1, 1], '
                '"damping_nms_per_rad": [0, 0, 0], "drive_damping_nms_per_rad": 0}',
            ],
            "string.lumped.drive_inertia_kg_m2: Input should be greater than 0 [kg m^2]",
        ),
        (["--wob-n", "-3"], "wob_n"),
        (["--sample-hz", "1e6"], "sample_hz"),
        (
            [
                "--string",
                '{"kind": "geometry", "pipe": {"length_m": 1000, "outer_diameter_m": 0.127,'
                ' "inner_diameter_m": 0.1, "n_elements": 4, "shear_modulus_pa": 1e-300},'
                ' "collar": {"length_m": 200, "outer_diameter_m": 0.2, "inner_diameter_m": 0.07,'
                ' "n_elements": 2}}',
            ],
            "pipe.shear_modulus_pa",
        ),
    ],
)
def test_bad_input_exits_2_naming_the_field(args: list[str], needle: str) -> None:
    out = stickslip("simulate", *args)
    assert out.returncode == 2
    assert needle in out.stderr, out.stderr
