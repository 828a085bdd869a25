"""``stickslip simulate`` of a laboratory rig: two inertias, lab-scale PI gains from the CLI."""

from __future__ import annotations

import json

from tests.service.helpers import rig, stickslip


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
