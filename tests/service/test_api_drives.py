"""POST /v1/simulations with a drive object and schedules: every drive kind runs through the
job, its description comes back in the result, and bad settings are 422s naming the field."""

from __future__ import annotations

import pytest

from service.schemas.drives import DRIVE_MODELS
from simcore.spec.bounds import BOUNDS
from simcore.spec.drive import DRIVES
from tests.service.helpers import RIG, RIG_ROCK, field_of, job, submit

BASE = {"string": RIG, "formation": RIG_ROCK, "wob_n": 500.0, "duration_s": 4.0, "sample_hz": 10}

DRIVE_BODIES = {
    "constant_torque": {"kind": "constant_torque", "torque_nm": 9.0,
                        "schedule": {"times_s": [2.0, 2.0], "values": [9.0, 10.0]}},
    "speed_pi": {"kind": "speed_pi", "speed_rad_s": 5.0, "kp_nms_per_rad": 2.0,
                 "ki_nm_per_rad": 2.0, "torque_limit_nm": 20.0, "torque_lower_limit_nm": -3.0,
                 "schedule": {"times_s": [2.0], "values": [3.0]}},
    "imposed_speed": {"kind": "imposed_speed", "speed_rad_s": 5.0,
                      "schedule": {"times_s": [1.0, 3.0], "values": [5.0, 6.0]}},
    "motor_line": {"kind": "motor_line", "stall_torque_nm": 20.0, "no_load_speed_rad_s": 8.0},
}  # fmt: skip


def test_every_drive_kind_has_a_request_schema() -> None:
    kinds = {m.model_fields["kind"].annotation.__args__[0] for m in DRIVE_MODELS.values()}
    assert kinds == set(DRIVES) == set(DRIVE_BODIES)
    assert [m.__name__ for m in DRIVE_MODELS.values()] == [
        "ConstantTorqueIn", "SpeedPiIn", "ImposedSpeedIn", "MotorLineIn"
    ]  # fmt: skip


def test_the_schema_bounds_are_simcores() -> None:
    schema = DRIVE_MODELS["speed_pi"].model_json_schema()["properties"]
    lower = schema["torque_lower_limit_nm"]["anyOf"][0]
    bound = BOUNDS["drive.torque_lower_limit_nm"]
    assert (lower["minimum"], lower["maximum"]) == (bound.lo, bound.hi)
    assert "kp_nms_per_rad" in schema and "speed_rad_s" in schema and "schedule" in schema
    stall = DRIVE_MODELS["motor_line"].model_json_schema()
    assert set(stall["required"]) == {"kind", "stall_torque_nm", "no_load_speed_rad_s"}


def test_each_drive_runs_and_comes_back_described(service) -> None:
    ids = {
        kind: submit(service, "/v1/simulations", {**BASE, "drive": body,
                     "wob_schedule": {"times_s": [3.0, 3.0], "values": [500.0, 600.0]}})
        for kind, body in DRIVE_BODIES.items()
    }  # fmt: skip
    service.drain()
    for kind, job_id in ids.items():
        j = job(service, job_id)
        assert j["status"] == "succeeded", j["error"]
        res = j["result"]
        sent = {k: v for k, v in DRIVE_BODIES[kind].items()}
        for key, value in sent.items():
            assert res["drive"][key] == value, (kind, key)
        assert res["wob_schedule"] == {"times_s": [3.0, 3.0], "values": [500.0, 600.0]}


@pytest.mark.parametrize(
    ("drive", "field"),
    [
        ({"kind": "speed_pi", "speed_rad_s": 5.0, "torque_limit_nm": 10.0,
          "torque_lower_limit_nm": 10.0}, "drive.torque_lower_limit_nm"),
        ({"kind": "speed_pi", "speed_rad_s": 5.0, "torque_lower_limit_nm": -2e6},
         "torque_lower_limit_nm"),
        ({"kind": "imposed_speed", "speed_rad_s": 5.0,
          "schedule": {"times_s": [3.0, 1.0], "values": [5.0, 6.0]}}, "drive.schedule.times_s[1]"),
        ({"kind": "imposed_speed", "speed_rad_s": 5.0,
          "schedule": {"times_s": [3.0], "values": [500.0]}}, "schedule.values"),
        ({"kind": "motor_line", "stall_torque_nm": 20.0}, "no_load_speed_rad_s"),
        ({"kind": "warp_drive"}, "drive"),
    ],
)  # fmt: skip
def test_bad_drive_settings_are_422_naming_the_field(service, drive, field) -> None:
    r = service.client.post("/v1/simulations", json={**BASE, "drive": drive})
    assert field in field_of(r)


def test_a_bad_wob_schedule_and_a_second_drive_are_refused(service) -> None:
    r = service.client.post(
        "/v1/simulations", json={**BASE, "wob_schedule": {"times_s": [1.0], "values": [-5.0]}}
    )
    assert "wob_schedule.values" in field_of(r)
    r = service.client.post(
        "/v1/simulations", json={**BASE, "drive": DRIVE_BODIES["motor_line"], "torque_nm": 5.0}
    )
    assert "torque_nm" in field_of(r)
