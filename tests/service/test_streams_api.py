"""Live streams in process: open, samples (NDJSON, CSV, over a WebSocket), counts, limits.

The samples are the surface signals of a simulated rig (the drive-case two-inertia rig on a
DC motor's line) in drillers' units; the truth is the same batches through the core's online
filter (simcore.estimate.online), which the stream must reproduce, and the count of every
sample sent.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from simcore import OutputOptions, simulate
from simcore.estimate import EstimateOptions
from simcore.results.figures import measured_from_result
from simcore.results.measured import MeasuredSeries
from simcore.spec.model_plain import model_to_dict
from simcore.units import RAD_S_PER_RPM
from tests.service.helpers import (
    STREAM_CASE,
    STREAM_HZ,
    designed,
    ndjson,
    open_body,
    streamed_by_the_core,
)

with warnings.catch_warnings():  # starlette asks for httpx2 instead of httpx: not a failure
    warnings.simplefilter("ignore")
    from starlette.testclient import TestClient


@pytest.fixture(scope="module")
def surface() -> MeasuredSeries:
    return measured_from_result(
        simulate(STREAM_CASE, output=OutputOptions(sample_hz=STREAM_HZ))
    ).window(15, 30)


def csv(s: MeasuredSeries, a: int, b: int) -> str:
    lines = ["surface_torque,t,top_speed"]
    for t, w, q in zip(s.t_s[a:b], s.top_speed_rad_s[a:b], s.surface_torque_nm[a:b], strict=True):
        lines.append(f"{float(q)!r},{float(t)!r},{float(w) / RAD_S_PER_RPM!r}")
    return "\n".join(lines)


def test_batches_in_ndjson_and_csv_are_counted_and_estimated(service, surface) -> None:
    c = service.client
    r = c.post("/v1/streams", json=open_body())
    assert r.status_code == 201, r.text
    sid = r.json()["id"]
    sent = 0
    for a in range(0, 600, 50):
        text, kind = (ndjson(surface, a, a + 50), "application/x-ndjson") if a % 100 else (
            csv(surface, a, a + 50), "text/csv")  # fmt: skip
        r = c.post(f"/v1/streams/{sid}/samples", content=text, headers={"content-type": kind})
        assert r.status_code == 200, r.text
        sent += 50
        if a == 0:  # no sample waits for a design: the first batch runs on the provisional
            # filter at once while the full design is made off the loop
            assert r.json()["used"] == 50 and r.json()["waiting"] == 0
            view = designed(c, sid)
            assert view["counts"]["waiting"] == 0 and view["design"] in ("provisional", "full")
        if a == 50:  # the full design, done before this batch, runs it
            view = c.get(f"/v1/streams/{sid}").json()
            assert view["design"] == "full" and view["refined_from_s"] == pytest.approx(
                float(surface.t_s[50]), abs=1e-9
            )
    # a batch that repeats 5 samples already used, with 3 rows out of order and a repeat
    rows = ndjson(surface, 595, 610).splitlines()
    new = rows[5:]
    rows = rows[:5] + [new[2], new[0], new[1]] + new[3:] + [new[-1]]
    r = c.post(f"/v1/streams/{sid}/samples", content="\n".join(rows),
               headers={"content-type": "application/x-ndjson"})  # fmt: skip
    got = r.json()
    sent += len(rows)
    assert got["late"] == 5 and got["repeated"] == 1 and got["out_of_order"] >= 1
    counts = c.get(f"/v1/streams/{sid}").json()["counts"]
    assert counts["received"] == sent
    assert counts["used"] + counts["repeated"] + counts["late"] + counts["incomplete"] + \
        counts["waiting"] == sent  # fmt: skip
    assert counts["used"] == 610 and counts["missing"] == 0
    closed = c.delete(f"/v1/streams/{sid}")
    assert closed.status_code == 200 and closed.json()["closed"]
    assert c.get(f"/v1/streams/{sid}").status_code == 404


def test_limits_name_themselves(make_service, surface) -> None:
    svc = make_service(max_streams=1, max_stream_sample_hz=200.0, max_stream_batch_samples=20)
    c = svc.client
    r = c.post("/v1/streams", json=open_body(sample_hz=500.0))
    assert (
        r.status_code == 413 and "200 Hz" in r.text and "STICKSLIP_MAX_STREAM_SAMPLE_HZ" in r.text
    )
    sid = c.post("/v1/streams", json=open_body()).json()["id"]
    r = c.post("/v1/streams", json=open_body())
    assert r.status_code == 503 and "limit is 1" in r.text and "STICKSLIP_MAX_STREAMS" in r.text
    r = c.post(f"/v1/streams/{sid}/samples", content=ndjson(surface, 0, 21),
               headers={"content-type": "application/x-ndjson"})  # fmt: skip
    assert r.status_code == 413 and "limit of 20 samples" in r.text
    r = c.post(f"/v1/streams/{sid}/samples", content='{"t": 1, "top_speed": "fast"}',
               headers={"content-type": "application/x-ndjson"})  # fmt: skip
    assert r.status_code == 422 and "samples[line 1].top_speed" in r.text
    assert "np.float64" not in r.text
    c.delete(f"/v1/streams/{sid}")
    r = c.post("/v1/streams", json={**open_body(), "units": {"top_speed": "kN"}})
    assert r.status_code == 422 and "units.top_speed" in r.text
    long = {**model_to_dict(STREAM_CASE), "string": {"preset": "field_5in_8half"}}
    r = c.post("/v1/streams", json=open_body(model=long))
    assert r.status_code in (422,) and "at most 12 elements" in r.text, r.text


def test_a_websocket_carries_batches_in_and_events_out(service, surface) -> None:
    """The events over the socket are the core filter's output for the same batches."""
    client = TestClient(service.app)
    sid = client.post("/v1/streams", json=open_body()).json()["id"]
    batches = [(a, min(a + 40, 1500)) for a in range(0, 1500, 40)]
    estimates, onsets, accepted, designs = [], 0, 0, []
    with client.websocket_connect(f"/v1/streams/{sid}/ws") as ws:
        for a, b in batches:
            ws.send_text(ndjson(surface, a, b))
        while accepted < len(batches):
            msg = ws.receive_json()
            accepted += msg["event"] == "accepted"
            onsets += msg["event"] == "stick_onset"
            if msg["event"] == "estimate":
                estimates.append(msg["data"])
            if msg["event"] in ("started", "design"):
                designs.append(msg["data"])
    client.delete(f"/v1/streams/{sid}")
    t = np.concatenate([e["t_s"] for e in estimates])
    w = np.concatenate([e["bit_speed_rad_s"] for e in estimates])
    assert len(t) == 1500 and onsets >= 10
    # started on the provisional filter, on the full design from the sample it names (the
    # first batch after the designer's thread finished: when, the machine's timing decides)
    assert [d["design"] for d in designs] == ["provisional", "full"]
    assert designs[1]["from_s"] in {float(x) for x in surface.t_s[40:1500:40]}
    # the core's filters on the same samples: the provisional of the first batch, then the
    # full design of the first batch (40 samples, the stream's first 32+)
    want_t, want_w, _ = streamed_by_the_core(STREAM_CASE.string, STREAM_HZ, surface, 1500, 40,
                                             40, designs[1]["from_s"],
                                             EstimateOptions(method="kalman"))  # fmt: skip
    np.testing.assert_allclose(t, want_t, atol=1e-9)
    np.testing.assert_allclose(w, want_w, rtol=1e-9, atol=1e-9)


def test_a_closed_stream_leaves_a_complete_archive(service, surface) -> None:
    """Read back by the official reader with its summary: every sample and estimate."""
    from mcap.reader import make_reader

    c = service.client
    sid = c.post("/v1/streams", json=open_body(archive=True)).json()["id"]
    for a in range(0, 500, 100):
        c.post(f"/v1/streams/{sid}/samples", content=ndjson(surface, a, a + 100),
               headers={"content-type": "application/x-ndjson"})  # fmt: skip
    name = c.delete(f"/v1/streams/{sid}").json()["archive"]
    path = service.settings.archive_dir / "streams" / name
    with open(path, "rb") as f:
        reader = make_reader(f)
        stats = reader.get_summary().statistics
        topics = [ch.topic for _, ch, _ in reader.iter_messages()]
    assert name == f"stream-{sid}.mcap"
    assert topics.count("/surface") == 500 and topics.count("/estimate") == 500
    assert stats.message_count == len(topics)
