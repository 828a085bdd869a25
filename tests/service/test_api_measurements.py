"""POST /v1/measurements/figures: an uploaded file's figures, and errors naming the problem."""

from __future__ import annotations

import io
import math

import numpy as np
import pytest
import scipy.io

PERIOD, STUCK, PEAK_RPM = 2.0, 0.5, 60.0


def rig_csv() -> bytes:
    t = np.arange(10_001) / 1000.0
    ph = np.mod(t, PERIOD)
    rpm = np.where(ph < STUCK, 0.0, PEAK_RPM * np.sin(np.pi * (ph - STUCK) / (PERIOD - STUCK)))
    rows = ["time_s,bit_rpm"] + [f"{a:.4f},{b:.6f}" for a, b in zip(t, rpm, strict=True)]
    return ("\n".join(rows) + "\n").encode()


def test_upload_csv_gives_the_figures(service) -> None:
    r = service.client.post(
        "/v1/measurements/figures",
        params={"format": "csv", "map": ["bit_speed=bit_rpm:rpm", "time=time_s:s"]},
        content=rig_csv(),
        headers={"content-type": "application/octet-stream"},
    )
    assert r.status_code == 200, r.text
    body = r.json()
    thr = 2 * math.pi / 60  # 1 r/min
    stuck = STUCK + 2 * (PERIOD - STUCK) / math.pi * math.asin(thr / (PEAK_RPM * thr))
    assert body["bit"]["regime"] == "stick_slip"
    assert body["bit"]["period_s"] == pytest.approx(PERIOD, rel=1e-6)
    assert body["bit"]["stick_fraction"] == pytest.approx(stuck / PERIOD, rel=1e-4)
    assert body["bit"]["drive_bit_lag_rad"] is None
    assert body["levels"]["bit_speed_rad_s"]["max"] == pytest.approx(PEAK_RPM * thr, rel=1e-6)


def test_upload_surface_only_mat(service) -> None:
    t = np.arange(2000) / 100.0
    buf = io.BytesIO()
    scipy.io.savemat(buf, {"t": t, "tq": 3.0 + np.sin(2 * np.pi * t / 2.5)})
    r = service.client.post(
        "/v1/measurements/figures",
        params={"format": "mat", "map": "time=t,surface_torque=tq:kN m"},
        content=buf.getvalue(),
    )
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["bit"] is None and body["period_signal"] == "surface_torque"
    assert body["oscillation_period_s"] == pytest.approx(2.5, rel=1e-3)


@pytest.mark.parametrize(
    ("params", "content", "loc", "text"),
    [
        (
            {"format": "csv", "map": "bit_speed=nope:rpm,time=time_s"},
            rig_csv(),
            "bit_speed",
            "'nope'",
        ),
        (
            {"format": "csv", "map": "bit_speed=bit_rpm:furlongs,time=time_s"},
            rig_csv(),
            "unit",
            "furlongs",
        ),
        (
            {"format": "parquet", "map": "bit_speed=bit_rpm:rpm,time=time_s"},
            b"not parquet",
            "file",
            "Parquet",
        ),
    ],
)
def test_bad_uploads_are_422_naming_the_problem(service, params, content, loc, text) -> None:
    r = service.client.post("/v1/measurements/figures", params=params, content=content)
    assert r.status_code == 422, r.text
    err = r.json()["detail"][0]
    assert loc in ".".join(str(p) for p in err["loc"]) and text in err["msg"]


def test_upload_las_gives_quality_and_activities(service, tmp_path) -> None:
    """A LAS file written by lasio: units from its ~Curve section, its NULL honoured."""
    from tests.service.helpers import write_las

    path = tmp_path / "well.las"
    write_las(path)
    r = service.client.post(
        "/v1/measurements/figures",
        params={
            "format": "las",
            "map": ["top_speed=RPM,surface_torque=TQ,bit_depth=BDEP,hole_depth=HDEP,flow_in=FLWI"],
        },
        content=path.read_bytes(),
    )
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["quality"]["rows_read"] == 600 and body["quality"]["missing"]["top_speed"] == 10
    assert [(a["kind"], a["start_s"], a["end_s"]) for a in body["activities"]] == [
        ("drilling", 0.0, 100.0),
        ("no_data", 100.0, 110.0),
        ("drilling", 110.0, 300.0),
        ("rotating_off_bottom", 300.0, 599.0),
    ]
    drilling = body["activities"][2]
    assert drilling["figures"]["window_s"] == [110.0, 299.0]
    assert drilling["torque_index_mean"] > 0
    assert body["activity_totals"]["drilling"]["intervals"] == 2


def test_a_damaged_upload_names_its_line(service) -> None:
    content = b"time_s,bit_rpm\n0,1\n0.001,2\n0.002\n0.003,4\n"
    r = service.client.post(
        "/v1/measurements/figures",
        params={"format": "csv", "map": ["bit_speed=bit_rpm:rpm", "time=time_s:s"]},
        content=content,
    )
    assert r.status_code == 422, r.text
    msg = r.json()["detail"][0]["msg"]
    assert "line 4" in msg and "1 fields" in msg and "np." not in msg
