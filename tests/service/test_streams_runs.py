"""A live stream recorded as a run (kind stream): at its close, and at the restart after a
crash, never a row before its whole file.

Truths the service cannot bias: the core's online filter on the same samples, whose bit
speed through the code ``measure`` uses gives the figures the run must carry; the
simulated bit's own figures, which the live estimate must come near; the official MCAP
reader on the file the row points to.
"""

from __future__ import annotations

import io
import json
from collections import Counter

import numpy as np
import pytest
from mcap.reader import make_reader
from mcap.records import Channel, Message

from simcore import OutputOptions, simulate
from simcore.estimate import EstimateOptions
from simcore.results.figures import measured_figures, measured_from_result
from simcore.results.measured import MeasuredSeries
from tests.service.helpers import STREAM_CASE as CASE
from tests.service.helpers import STREAM_HZ as HZ
from tests.service.helpers import designed, ndjson, open_body, streamed_by_the_core

NDJSON = {"content-type": "application/x-ndjson"}
N = 1500  # 15 s at 100 Hz: about ten stick-slip cycles of the rig


@pytest.fixture(scope="module")
def surface() -> MeasuredSeries:
    return measured_from_result(simulate(CASE, output=OutputOptions(sample_hz=HZ))).window(15, 30)


def post_all(c, sid: str, surface: MeasuredSeries, n: int = N, size: int = 100) -> None:
    for a in range(0, n, size):
        r = c.post(f"/v1/streams/{sid}/samples", content=ndjson(surface, a, a + size),
                   headers=NDJSON)  # fmt: skip
        assert r.status_code == 200, r.text
        if a == 0:
            designed(c, sid)


def test_a_closed_stream_is_a_run_with_the_figures_of_its_estimate(service, surface) -> None:
    c = service.client
    sid = c.post("/v1/streams", json=open_body(archive=True)).json()["id"]
    post_all(c, sid, surface)
    closed = c.delete(f"/v1/streams/{sid}").json()
    assert closed["run_id"] == sid
    runs = c.get("/v1/runs", params={"kind": "stream"}).json()["runs"]
    assert [r["id"] for r in runs] == [sid]
    run = runs[0]
    assert run["kind"] == "stream" and run["job_id"] == sid and run["status"] == "closed"
    assert run["viewer_url"] == f"/v1/runs/{sid}/viewer" and run["mcap_url"]
    assert c.get("/v1/runs", params={"kind": "simulation"}).json()["runs"] == []
    # the core's filters on the same samples: the first batch (100) on the provisional
    # filter, the rest on the full design of those 100, ready before the second batch
    s = surface
    # and the archive says so, for a replay to give the same estimate
    reader = make_reader(io.BytesIO(c.get(run["mcap_url"]).content))
    designs = [json.loads(m.data) for _, ch, m in reader.iter_messages(log_time_order=True)
               if ch.topic == "/events" and json.loads(m.data)["kind"] == "design"]  # fmt: skip
    assert [(d["design"], d["t_s"]) for d in designs] == [
        ("provisional", float(s.t_s[0])),
        ("full", pytest.approx(float(s.t_s[100]), abs=1e-9)),
    ]
    t, w, filt = streamed_by_the_core(CASE.string, HZ, s, N, 100, 100, float(s.t_s[100]),
                                      EstimateOptions(method="kalman"))  # fmt: skip
    est = MeasuredSeries(t_s=t, bit_speed_rad_s=w)
    want = measured_figures(est, stick_threshold_rad_s=filt.threshold_rad_s).bit
    assert want is not None and want.regime == "stick_slip"
    assert run["regime"] == "stick_slip"
    for k in ("stick_fraction", "period_s", "ssi"):
        assert run[k] == pytest.approx(getattr(want, k), rel=1e-9), k
    # and the simulated bit's own, which a live estimate must come near
    truth = measured_figures(MeasuredSeries(t_s=s.t_s[:N], bit_speed_rad_s=s.bit_speed_rad_s[:N]),
                             stick_threshold_rad_s=filt.threshold_rad_s).bit  # fmt: skip
    assert truth is not None
    assert abs(run["stick_fraction"] - truth.stick_fraction) < 0.05
    assert run["period_s"] == pytest.approx(truth.period_s, rel=0.05)
    # the row points to the whole file: the official reader's summary counts every sample
    body = c.get(run["mcap_url"]).content
    reader = make_reader(io.BytesIO(body))
    topics = [ch.topic for _, ch, _ in reader.iter_messages()]
    assert topics.count("/surface") == N and topics.count("/estimate") == N
    # the viewer's layout plots what the archive holds, not a simulated run's topics
    from service.archive.layout import panel_topics

    shown = panel_topics(c.get(f"/v1/runs/{sid}/layout").json())
    assert {"/surface", "/estimate"} <= shown <= set(topics)
    detail = c.get(f"/v1/runs/{sid}").json()
    assert detail["result"]["kind"] == "stream" and detail["result"]["estimates"] == N


def _topics_before_the_cut(path) -> list[str]:
    """The topics of a cut MCAP file's messages, as the official streaming reader reads
    them up to where the file ends mid-chunk."""
    from mcap.exceptions import McapError
    from mcap.stream_reader import StreamReader

    topics, channels = [], {}
    with open(path, "rb") as f:
        try:
            for record in StreamReader(f).records:
                if isinstance(record, Channel):
                    channels[record.id] = record.topic
                elif isinstance(record, Message):
                    topics.append(channels[record.channel_id])
        except (McapError, EOFError, ValueError):
            pass  # the cut
    return topics


def test_a_restart_closes_and_records_what_a_crash_left(make_service, tmp_path, surface) -> None:
    """Two crashes: one while the stream ran (a .part, cut at its last flushed chunk), one
    between the finished file's rename and its row. The next start records both, once."""
    data = tmp_path / "data"
    first = make_service(data_dir=data, stream_archive_chunk_bytes=4096)
    c = first.client
    running = c.post("/v1/streams", json=open_body(archive=True)).json()["id"]
    post_all(c, running, surface, n=800)
    renamed = c.post("/v1/streams", json=open_body(archive=True)).json()["id"]
    post_all(c, renamed, surface, n=600)
    streams = first.app.state.streams
    streams.streams[renamed].archive.finish()  # the file whole, the process gone before its row
    part = data / "archive" / "streams" / f"stream-{running}.mcap.part"
    assert part.exists()
    # what a kill leaves: the flushed bytes only (the writer's open chunk is in its memory)
    out = streams.streams[running].archive.out
    written = out.messages
    out.file.close()
    first.state.close()  # the database let go, as a killed process's is
    flushed = _topics_before_the_cut(part)

    second = make_service(data_dir=data)
    runs = {
        r["id"]: r for r in second.client.get("/v1/runs", params={"kind": "stream"}).json()["runs"]
    }
    assert set(runs) == {running, renamed}
    assert runs[running]["status"] == "recovered" and runs[renamed]["status"] == "closed"
    assert not part.exists()
    with open(part.with_name(f"stream-{running}.mcap"), "rb") as f:
        topics = [ch.topic for _, ch, _ in make_reader(f).iter_messages()]
    # every complete chunk (4096 bytes) is there, as the official reader read the cut file,
    # and the open one (in the killed writer's memory) is not
    assert Counter(topics) == Counter(flushed) and len(topics) < written
    assert 800 - 60 <= topics.count("/estimate") <= 800
    assert runs[running]["regime"] == "stick_slip" and runs[running]["period_s"] > 0
    third = make_service(data_dir=data)  # a later start records nothing twice
    again = third.client.get("/v1/runs", params={"kind": "stream"}).json()["runs"]
    assert sorted(r["id"] for r in again) == sorted(runs)
    assert np.isfinite(runs[renamed]["stick_fraction"])
