"""A live stream against a real ``stickslip serve``: events by SSE as the samples come, and
an archive that survives a kill -9 of the server, read back by the official MCAP reader,
closed properly at the next start."""

from __future__ import annotations

import json
import threading
from pathlib import Path

import httpx
from mcap.reader import NonSeekingReader, make_reader

from simcore import OutputOptions, SimulationCase, simulate
from simcore.results.figures import measured_from_result
from simcore.spec.drive import MotorLineDrive
from simcore.spec.model_plain import model_to_dict
from simcore.units import RAD_S_PER_RPM
from tests.simcore.drive_cases import STRIBECK, WOB, rig

from .conftest import Server

HZ = 100.0
CASE = SimulationCase(rig(), STRIBECK, MotorLineDrive(10.0, 3.0), WOB, 25.0)
NDJSON = {"content-type": "application/x-ndjson"}


def batches(n_batch: int, size: int) -> list[str]:
    m = measured_from_result(simulate(CASE, output=OutputOptions(sample_hz=HZ))).window(10, 25)
    out = []
    for a in range(0, n_batch * size, size):
        rows = zip(m.t_s[a : a + size], m.top_speed_rad_s[a : a + size],
                   m.surface_torque_nm[a : a + size], strict=True)  # fmt: skip
        out.append("\n".join(json.dumps({"t": float(t), "top_speed": float(w) / RAD_S_PER_RPM,
                                         "surface_torque": float(q)}) for t, w, q in rows))  # fmt: skip
    return out


def read_sse(url: str, got: list[tuple[str, dict]], ready: threading.Event) -> None:
    with httpx.stream("GET", url, timeout=30.0) as r:
        kind = None
        for line in r.iter_lines():
            if line.startswith("event: "):
                kind = line[7:]
            elif line.startswith("data: ") and kind:
                got.append((kind, json.loads(line[6:])))
                if kind == "stream":
                    ready.set()
                if kind == "closed":
                    return


def test_sse_then_kill_9_then_the_archive_is_closed(tmp_path: Path) -> None:
    srv = Server(tmp_path / "data", tmp_path / "server.log",
                 STICKSLIP_STREAM_ARCHIVE_CHUNK_BYTES="4096")  # fmt: skip
    srv.migrate()
    srv.start()
    c = httpx.Client(base_url=srv.url, timeout=30.0)
    try:
        body = {"model": model_to_dict(CASE), "sample_hz": HZ}
        # one stream watched by SSE to its end
        sid = c.post("/v1/streams", json=body).json()["id"]
        got: list[tuple[str, dict]] = []
        ready = threading.Event()
        reader = threading.Thread(target=read_sse, args=(f"{srv.url}/v1/streams/{sid}/events",
                                                         got, ready), daemon=True)  # fmt: skip
        reader.start()
        assert ready.wait(30)
        data = batches(60, 20)
        for text in data:
            assert c.post(f"/v1/streams/{sid}/samples", content=text, headers=NDJSON).is_success
        c.delete(f"/v1/streams/{sid}")
        reader.join(30)
        kinds = [k for k, _ in got]
        estimated = sum(len(d["t_s"]) for k, d in got if k == "estimate")
        assert estimated == 1200
        assert kinds.count("stick_onset") >= 5 and "severity" in kinds and kinds[-1] == "closed"
        first_sid = sid
        # a second stream, the server killed while it runs
        sid = c.post("/v1/streams", json=body).json()["id"]
        for text in data:
            assert c.post(f"/v1/streams/{sid}/samples", content=text, headers=NDJSON).is_success
        srv.kill_hard()
        part = srv.data_dir / "archive" / "streams" / f"stream-{sid}.mcap.part"
        with open(part, "rb") as f:
            cut = [ch.topic for _, ch, _ in _until_cut(NonSeekingReader(f))]
        # every complete chunk is there: all but the open one (at most 4096 bytes of JSON)
        assert 1200 - 40 <= cut.count("/estimate") < 1200
        assert cut.count("/surface") >= 1200 - 40
        srv.start()
        assert not part.exists()
        with open(part.with_name(f"stream-{sid}.mcap"), "rb") as f:
            r = make_reader(f)
            topics = [ch.topic for _, ch, _ in r.iter_messages(log_time_order=False)]
            assert r.get_summary().statistics.message_count == len(cut)
        assert topics == cut
        # both recorded as runs: the one closed by request, the one the restart closed
        c.close()
        c = httpx.Client(base_url=srv.url, timeout=30.0)  # the restarted server's port
        runs = {r["id"]: r for r in c.get("/v1/runs", params={"kind": "stream"}).json()["runs"]}
        assert set(runs) == {first_sid, sid}
        assert runs[first_sid]["status"] == "closed" and runs[sid]["status"] == "recovered"
        assert all(r["regime"] == "stick_slip" and r["viewer_url"] for r in runs.values())
        mcap = c.get(runs[sid]["mcap_url"])
        assert mcap.status_code == 200 and len(mcap.content) == runs[sid]["archive_bytes"]
    finally:
        c.close()
        srv.stop()


def _until_cut(reader: NonSeekingReader):
    it = reader.iter_messages(log_time_order=False)
    while True:
        try:
            yield next(it)
        except StopIteration:
            return
        except Exception:  # the cut the kill left: the reader stops there
            return
