"""Unknown query parameters are refused as unknown body fields are; uploads by their type."""

from __future__ import annotations

from pathlib import Path

from simcore.studies.lab_rig import measure, rig_case
from simcore.units import rad_s_to_rpm


def test_an_unknown_query_parameter_is_422_naming_it(service) -> None:
    r = service.client.get("/v1/runs", params={"windw": "10:20"})
    assert r.status_code == 422, r.text
    body = r.json()
    assert body["detail"][0]["loc"] == ["query", "windw"]
    assert body["message"].startswith("query.windw: unknown parameter")  # a close name may follow
    assert "(this route takes" in body["message"]
    r = service.client.get("/v1/formations/soft/recommendation", params={"stratgy": "max_rop"})
    assert r.status_code == 422 and "did you mean strategy?" in r.json()["message"], r.text
    # the known ones still pass
    assert service.client.get("/v1/runs", params={"limit": 5}).status_code == 200


def rig_csv(path: Path) -> bytes:
    m = measure(rig_case(), (0.0, 6.0))
    rows = ["time,bit_rpm"] + [
        f"{t:.4f},{rad_s_to_rpm(w):.5f}" for t, w in zip(m.t_s, m.bit_speed_rad_s, strict=True)
    ]
    return ("\n".join(rows) + "\n").encode()


def test_a_measurement_is_taken_as_text_csv_with_its_format_from_the_type(
    service, tmp_path
) -> None:
    data = rig_csv(tmp_path)
    params = {"map": ["time=time:s", "bit_speed=bit_rpm:rpm"]}
    by_type = service.client.post("/v1/measurements/figures", params=params, content=data,
                                  headers={"Content-Type": "text/csv"})  # fmt: skip
    assert by_type.status_code == 200, by_type.text
    as_bytes = service.client.post(
        "/v1/measurements/figures", params={**params, "format": "csv"}, content=data,
        headers={"Content-Type": "application/octet-stream"},
    )  # fmt: skip
    assert as_bytes.status_code == 200 and as_bytes.json() == by_type.json()
    no_format = service.client.post("/v1/measurements/figures", params=params, content=data,
                                    headers={"Content-Type": "application/octet-stream"})  # fmt: skip
    assert no_format.status_code == 422 and no_format.json()["detail"][0]["loc"] == [
        "query", "format"]  # fmt: skip
    odd = service.client.post("/v1/measurements/figures", params=params, content=data,
                              headers={"Content-Type": "image/png"})  # fmt: skip
    assert odd.status_code == 415 and "text/csv" in odd.json()["detail"]
