"""Issue 27's probes as tests: small files that decode to a lot are refused 413 naming the
limit, quickly and without the API process growing; the read's memory and time caps hold
for what the headers do not tell; temporary folders go on every path; no message or
stored error carries a server path."""

from __future__ import annotations

import base64
import os
import tempfile
import time
from pathlib import Path

import psutil
import pytest

from bench import hostile_files as hostile
from service.measured.limits import UploadLimits, UploadTooLarge
from service.measured.upload_pool import FOLDER_PREFIX, read_in_process
from tests.service.helpers import calibration_request

URL = "/v1/measurements/figures"
OCTETS = {"content-type": "application/octet-stream"}


def folders() -> set[str]:
    return {p for p in os.listdir(tempfile.gettempdir()) if p.startswith(FOLDER_PREFIX)}


def post(svc, fmt: str, data: bytes, map_: str = "bit_speed=x:rpm", **params: object):
    query = {k: v for k, v in {"format": fmt, "map": map_, "sample_hz": 1000, **params}.items()
             if v is not None}  # fmt: skip
    return svc.client.post(URL, params=query, content=data, headers=OCTETS)


def warm(svc) -> None:
    """The reader processes up and one small upload read before anything is timed."""
    svc.state.uploads.warm(wait=True)
    r = post(svc, "csv", b"x\n" + b"1\n2\n3\n" * 10, "bit_speed=x:rpm")
    assert r.status_code == 200, r.text


def refused(svc, fmt: str, data: bytes, setting: str, map_: str = "bit_speed=x:rpm") -> str:
    warm(svc)
    before, rss0 = folders(), psutil.Process().memory_info().rss
    t0 = time.monotonic()
    r = post(svc, fmt, data, map_)
    took = time.monotonic() - t0
    assert r.status_code == 413, r.text
    detail = r.json()["detail"]
    assert setting in detail, detail
    assert took < 5.0, took  # well under a second unloaded; the machine is shared
    assert psutil.Process().memory_info().rss - rss0 < 50 * 2**20  # nothing decoded here
    assert folders() <= before
    return detail


def test_a_784_byte_parquet_of_10_million_rows_is_413(service, tmp_path: Path) -> None:
    data = hostile.parquet_rows(tmp_path / "b.parquet", 10**7).read_bytes()
    assert len(data) < 1000
    detail = refused(service, "parquet", data, "STICKSLIP_MAX_UPLOAD_ROWS")
    assert "10000000 rows" in detail and "1000000 rows" in detail


def test_a_mat_of_20_million_rows_is_413(service, tmp_path: Path) -> None:
    data = hostile.mat_rows(tmp_path / "b.mat", 2 * 10**7).read_bytes()
    assert len(data) < 200_000
    assert "20000000 rows" in refused(service, "mat", data, "STICKSLIP_MAX_UPLOAD_ROWS")


def test_a_csv_of_490000_columns_is_413_at_once(service, tmp_path: Path) -> None:
    data = hostile.wide_csv(tmp_path / "w.csv", 490_000).read_bytes()
    assert len(data) == 980_000
    detail = refused(service, "csv", data, "STICKSLIP_MAX_UPLOAD_COLUMNS", "bit_speed=#1:rpm")
    assert "490000 columns" in detail


@pytest.mark.parametrize("summary", [True, False])
def test_an_mcap_of_more_messages_than_the_limit_is_413(make_service, tmp_path, summary) -> None:
    svc = make_service(max_upload_rows=10_000)
    data = hostile.mcap_messages(tmp_path / "m.mcap", 20_000, summary=summary).read_bytes()
    detail = refused(svc, "mcap", data, "STICKSLIP_MAX_UPLOAD_ROWS", "bit_speed=/m.v:rpm")
    assert "messages" in detail


def test_a_calibration_carrying_a_hostile_file_is_413_at_submission(service, tmp_path) -> None:
    data = hostile.parquet_rows(tmp_path / "b.parquet", 10**7).read_bytes()
    body = calibration_request(fit=["mu_s"])
    body["measurement"] = {"format": "parquet", "map": ["bit_speed=x:rpm"], "sample_hz": 1000,
                           "data_base64": base64.b64encode(data).decode()}  # fmt: skip
    r = service.client.post("/v1/calibrations", json=body)
    assert r.status_code == 413, r.text
    assert "STICKSLIP_MAX_UPLOAD_ROWS" in r.json()["detail"]
    assert "worker" not in r.json()["detail"]


def test_past_the_time_limit_the_read_is_stopped(make_service) -> None:
    svc = make_service(upload_timeout_s=0.05)
    before = folders()
    rows = b"t,x\n" + b"".join(b"%d,%d\n" % (i, i % 7) for i in range(50_000))
    r = post(svc, "csv", rows, "bit_speed=x:rpm,time=t:ms", sample_hz=None)
    assert r.status_code == 413, r.text
    assert "STICKSLIP_UPLOAD_TIMEOUT_S" in r.json()["detail"]
    assert folders() <= before


def test_past_the_memory_cap_the_read_is_refused(make_service, tmp_path: Path) -> None:
    # within the row limit, but its figures need more than 20 MB
    svc = make_service(upload_memory_mb=20)
    data = hostile.parquet_rows(tmp_path / "b.parquet", 10**6).read_bytes()
    r = post(svc, "parquet", data)
    assert r.status_code == 413, r.text
    assert "STICKSLIP_UPLOAD_MEMORY_MB" in r.json()["detail"]


@pytest.mark.parametrize(
    ("fmt", "data"),
    [("csv", b"\x00\xff" * 100), ("parquet", b"PAR1 not parquet"), ("mat", b"MATLAB" * 30),
     ("mcap", b"\x89MCAP0\r\n" + b"\x01" * 40)],
)  # fmt: skip
def test_no_server_path_in_a_bad_files_message(service, fmt: str, data: bytes) -> None:
    r = post(service, fmt, data, "bit_speed=/m.v:rpm" if fmt == "mcap" else "bit_speed=x:rpm")
    assert r.status_code == 422, r.text
    text = r.text
    assert tempfile.gettempdir() not in text and FOLDER_PREFIX not in text, text
    assert f"upload.{fmt}" in text


def test_a_jobs_read_names_no_path_either() -> None:
    with pytest.raises(ValueError) as err:
        read_in_process(b"\x00\xff" * 100, "measurement.csv", UploadLimits(),
                        map=("bit_speed=x:rpm",), sample_hz=10.0)  # fmt: skip
    assert tempfile.gettempdir() not in str(err.value) and "measurement.csv" in str(err.value)
    with pytest.raises(UploadTooLarge):
        read_in_process(b"1,2\n" * 5000, "m.csv", UploadLimits(max_rows=100),
                        map=("bit_speed=#1:rpm",), sample_hz=10.0)  # fmt: skip
