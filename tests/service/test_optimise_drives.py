"""POST /v1/optimisations over every drive law (``drive_kind``): the grid sets each law's
control, the cells run under that law, and mismatches are 422s naming the field.

Truths the code cannot bias: under an imposed speed a smooth cell's bit turns at exactly the
imposed speed; under a motor line a smooth cell settles where the motor's line
T_s (1 - w / w_nl) meets the torque the string and bit resist with."""

from __future__ import annotations

import pytest

from tests.service.helpers import RIG, RIG_ROCK, field_of, job, submit

OPT = {"string": RIG, "formation": RIG_ROCK, "wob_n": [400.0, 500.0], "duration_s": 20.0,
       "sample_hz": 0}  # fmt: skip


def _cells(svc, body: dict) -> tuple[dict, list[dict]]:
    jid = submit(svc, "/v1/optimisations", body)
    svc.drain()
    j = job(svc, jid)
    assert j["status"] == "succeeded", j["error"]
    return j["result"], j["result"]["cells"]


def test_an_imposed_speed_grid_turns_every_smooth_bit_at_its_speed(service) -> None:
    result, cells = _cells(service, {**OPT, "drive_kind": "imposed_speed",
                                     "speed_rad_s": [3.0, 6.0]})  # fmt: skip
    smooth = [c for c in cells if c["regime"] == "smooth"]
    assert len(smooth) >= 2, cells
    for c in smooth:
        assert c["bit_speed_mean_rad_s"] == pytest.approx(c["speed_rad_s"], rel=1e-6), c
    rows = service.state.db.rows("SELECT DISTINCT drive_kind FROM optimisation_cells")
    assert rows == [{"drive_kind": "imposed_speed"}]
    assert result["recommendation"]["speed_rad_s"] in (3.0, 6.0)


def test_a_motor_line_grid_settles_where_the_line_meets_the_load(service) -> None:
    stall = 20.0
    result, cells = _cells(service, {**OPT, "drive_kind": "motor_line", "stall_torque_nm": stall,
                                     "speed_rad_s": [8.0, 10.0]})  # fmt: skip
    rec = result["recommendation"]
    assert rec["regime"] == "smooth", rec
    w, w_nl = rec["bit_speed_mean_rad_s"], rec["speed_rad_s"]  # the grid: no-load speeds
    # the resisting torque at w (drive damping, bit friction and damping) is what the line
    # gives there; a PI loop at the grid value would turn the bit at w_nl itself
    assert stall * (1.0 - w / w_nl) == pytest.approx(rec["surface_torque_nm"], rel=1e-4)
    assert w < 0.9 * w_nl


@pytest.mark.parametrize(
    ("over", "field"),
    [
        ({"drive_kind": "imposed_speed", "torque_nm": [5.0]}, "drive_kind"),
        ({"drive_kind": "constant_torque", "speed_rad_s": [5.0]}, "drive_kind"),
        ({"drive_kind": "motor_line", "speed_rad_s": [5.0]}, "stall_torque_nm"),
        ({"stall_torque_nm": 20.0, "speed_rad_s": [5.0]}, "stall_torque_nm"),
        ({"drive_kind": "imposed_speed", "speed_rad_s": [5.0], "kp_nms_per_rad": 2.0},
         "kp_nms_per_rad"),
        ({"drive_kind": "dc_motor", "speed_rad_s": [5.0]}, "drive_kind"),
        ({"drive_kind": "motor_line", "stall_torque_nm": -1.0, "speed_rad_s": [5.0]},
         "stall_torque_nm"),
    ],
)  # fmt: skip
def test_a_drive_the_grid_cannot_set_is_a_422_naming_the_field(service, over, field) -> None:
    r = service.client.post("/v1/optimisations", json={**OPT, **over})
    assert r.status_code == 422, r.text
    assert field_of(r) == f"body.{field}", r.json()
