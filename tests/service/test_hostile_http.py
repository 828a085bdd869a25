"""The smaller probes of issue 27: event streams have a limit of their own, a long Range
header is ignored, an overflowing element length and any unexpected error are JSON, names
follow one pattern, numbers in messages are plain."""

from __future__ import annotations

import asyncio

import httpx
import numpy as np
import pytest

from service.api.file_response import parse_byte_ranges
from service.api.middleware import ConcurrencyLimit
from simcore.errors import ParameterError
from tests.service.helpers import BASE, FIELD_BODY, GEOMETRY, job, submit


def test_event_streams_count_against_a_limit_of_their_own() -> None:
    release = asyncio.Event()

    async def app(scope, receive, send) -> None:  # type: ignore[no-untyped-def]
        if scope["path"].endswith("/events"):
            await release.wait()
        await send({"type": "http.response.start", "status": 200, "headers": []})
        await send({"type": "http.response.body", "body": b"ok"})

    limited = ConcurrencyLimit(app, limit=2, max_lag_s=0, stream_limit=3)

    async def main() -> tuple[httpx.Response, list[httpx.Response], httpx.Response]:
        transport = httpx.ASGITransport(app=limited)  # type: ignore[arg-type]
        async with httpx.AsyncClient(transport=transport, base_url="http://t") as client:
            held = [asyncio.create_task(client.get(f"/v1/jobs/{i}/events")) for i in range(3)]
            await asyncio.sleep(0.05)
            refused = await client.get("/v1/jobs/x/events")
            # the streams take no place of the other requests': two still fit at once
            others = await asyncio.gather(client.get("/readyz"), client.get("/v1/runs"),
                                          client.get("/v1/runs"))  # fmt: skip
            release.set()
            await asyncio.gather(*held)
            return refused, list(others), await client.get("/v1/jobs/x/events")

    refused, others, after = asyncio.run(main())
    assert refused.status_code == 503 and "STICKSLIP_MAX_EVENT_STREAMS" in refused.json()["detail"]
    assert [r.status_code for r in others] == [200, 200, 200]
    assert after.status_code == 200  # a closed stream frees its place


def test_a_range_header_over_1000_characters_is_ignored(service) -> None:
    assert parse_byte_ranges("bytes=" + "0-1," * 300, 10_000) == []
    jid = submit(service, "/v1/simulations", {**BASE, "duration_s": 5})
    service.drain()
    run_id = job(service, jid)["run_ids"][0]
    long = "bytes=0-9" + "," * 1200
    r = service.client.get(f"/v1/runs/{run_id}/mcap", headers={"Range": long})
    assert r.status_code == 200, r.text  # the whole file, as for any range ignored
    assert len(r.content) == int(r.headers["content-length"]) > 10


def test_an_element_length_of_5e_324_is_a_422_naming_its_bound(make_service) -> None:
    svc = make_service()
    sections = [{**GEOMETRY["sections"][0], "element_length_m": 5e-324}]  # type: ignore[index]
    r = svc.client.post(
        "/v1/simulations",
        json={**FIELD_BODY, "string": {"kind": "geometry", **GEOMETRY, "sections": sections}},
    )
    assert r.status_code == 422 and r.headers["content-type"] == "application/json", r.text
    assert "element_length_m" in r.text and "5000 elements" in r.text


@pytest.mark.parametrize("name", [".", "..", "-", "_x", "a/b", "$x$", "a" * 65])
def test_formation_names_follow_the_one_pattern(service, name: str) -> None:
    body = {**BASE, "formation": {"name": name, "mu_c": 0.6, "mu_s": 0.65,
                                  "stribeck_gamma_s_per_rad": 0.9}}  # fmt: skip
    r = service.client.post("/v1/simulations", json=body)
    assert r.status_code == 422, r.text
    assert "formation" in r.text and "must be a name" in r.text


def test_a_models_string_name_follows_it_too(service) -> None:
    model = {"string": {"lumped": {"name": "$\\undefinedmacro{$", "drive_inertia_kg_m2": 0.5,
                                   "bit_inertia_kg_m2": 0.1, "stiffness_nm_per_rad": [8.0],
                                   "damping_nms_per_rad": [0.05],
                                   "drive_damping_nms_per_rad": 0.1, "bit_radius_m": 0.02,
                                   "bit_damping_nms_per_rad": 0.5}},
             "formation": {"name": "rig", "mu_c": 0.6, "mu_s": 0.65,
                           "stribeck_gamma_s_per_rad": 0.9},
             "drive": {"kind": "speed_pi", "speed_rad_s": 1.5, "kp_nms_per_rad": 0.8,
                       "ki_nm_per_rad": 1.5, "torque_limit_nm": 12.0},
             "wob_n": 500.0}  # fmt: skip
    r = service.client.post("/v1/simulations", json={"model": model, "duration_s": 5})
    assert r.status_code == 422, r.text
    assert "model.string.lumped.name" in r.text


def test_numbers_in_messages_are_plain() -> None:
    text = str(ParameterError("time[1]", np.float64(0.0), f"> {np.float64(0.0)}", "s"))
    assert "np.float64" not in text and "time[1] = 0.0 s" in text
    assert "np." not in str(ParameterError("x", (np.float32(1.5), np.int64(2)), "> 3"))
