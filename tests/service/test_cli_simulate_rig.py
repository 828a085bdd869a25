"""``stickslip simulate`` of a laboratory rig: two inertias, lab-scale PI gains from the CLI."""

from __future__ import annotations

import json

from tests.service.test_cli_simulate import stickslip

RIG = json.dumps(
    {
        "kind": "lumped",
        "drive_inertia_kg_m2": 0.5,
        "bit_inertia_kg_m2": 0.1,
        "stiffness_nm_per_rad": [10.0],
        "damping_nms_per_rad": [0.0],
        "drive_damping_nms_per_rad": 0.0,
        "bit_radius_m": 0.02,
        "bit_damping_nms_per_rad": 0.5,
    }
)
FRICTION = json.dumps({"name": "rig", "mu_c": 0.5, "mu_s": 0.8, "stribeck_gamma_s_per_rad": 0.9})


def rig(*extra: str) -> list[str]:
    return ["simulate", "--string", RIG, "--formation", FRICTION, "--wob-n", "500", *extra]


def test_a_two_inertia_rig_with_lab_scale_gains() -> None:
    out = stickslip(
        *rig(
            "--speed-rad-s",
            "3",
            "--kp",
            "0.8",
            "--ki",
            "0.4",
            "--torque-limit-nm",
            "12",
            "--duration",
            "40",
            "--json",
        )
    )
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert data["drive"] == {"kind": "speed_pi", "speed_rad_s": 3.0, "kp_nms_per_rad": 0.8,
                             "ki_nm_per_rad": 0.4, "torque_limit_nm": 12.0}  # fmt: skip
    assert data["first_slip_s"] is not None  # 12 N m exceeds the static limit R W mu_s = 8 N m
    assert data["figures"]["signals"][:2] == ["bit_speed", "top_speed"]


def test_a_torque_limit_below_the_static_limit_holds_the_rig() -> None:
    out = stickslip(
        *rig(
            "--speed-rad-s",
            "3",
            "--kp",
            "0.8",
            "--ki",
            "0.4",
            "--torque-limit-nm",
            "3",
            "--duration",
            "20",
            "--json",
        )
    )
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout)["regime"] == "stuck"


def test_gains_without_a_speed_drive_are_refused() -> None:
    out = stickslip("simulate", "--kp", "3")
    assert (
        out.returncode == 2
        and "kp_nms_per_rad = 3.0" in out.stderr
        and "--speed-rad-s" in out.stderr
    )
