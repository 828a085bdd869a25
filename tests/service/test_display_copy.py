"""A run archived above the viewer's 60 Hz opens in the viewer from a display copy.

The copy is read back with the official ``mcap`` reader and checked against the run's own
archive, read the same way: every topic the viewer counts is within 60 Hz, each full-rate
sample lies within its bin's envelope, the archive itself keeps every sample. The copy
goes with the run (``DELETE``, retention) and a concurrent first open makes one file.
"""

from __future__ import annotations

import io
import json
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from datetime import timedelta
from typing import Any

import httpx
import numpy as np
from mcap.reader import make_reader

from service.archive.display import VIEWER_LIMIT_HZ
from service.archive.display_copy import DISPLAY_DIR, ensure_display_copy
from service.db import runs_table
from tests.service.helpers import job, submit

MAGIC = b"\x89MCAP0\r\n"
DURATION_S = 2.0


def _run_at(svc, sample_hz: float) -> dict[str, Any]:
    jid = submit(svc, "/v1/simulations", {"torque_nm": 10000, "wob_n": 97347,
                                          "duration_s": DURATION_S, "sample_hz": sample_hz})  # fmt: skip
    svc.drain(600.0)  # a crowded machine: the first run compiles the kernel
    return svc.client.get(f"/v1/runs/{job(svc, jid)['run_ids'][0]}").json()


def _messages(data: bytes) -> tuple[dict[str, list[tuple[int, Any]]], dict[str, str], list]:
    """Per topic its (log time, decoded message); each topic's schema name; the metadata."""
    reader = make_reader(io.BytesIO(data))
    topics: dict[str, list[tuple[int, Any]]] = {}
    schemas: dict[str, str] = {}
    for schema, channel, message in reader.iter_messages(log_time_order=True):
        topics.setdefault(channel.topic, []).append((message.log_time, json.loads(message.data)))
        schemas[channel.topic] = schema.name if schema else ""
    return topics, schemas, [(m.name, dict(m.metadata)) for m in reader.iter_metadata()]


def _rate_hz(log_ns: list[int]) -> float:
    """As the viewer counts a topic's rate: (n - 1) over the first to last log time."""
    return (len(log_ns) - 1) / ((log_ns[-1] - log_ns[0]) / 1e9)


def _opened(svc, link: str) -> httpx.URL:
    r = svc.client.get(link)
    assert r.status_code == 307, r.text
    return httpx.URL(r.headers["location"])


def _get(svc, url: str) -> httpx.Response:
    r = svc.client.get(url.removeprefix("http://test"))
    assert r.status_code == 200, r.text
    return r


def test_a_200_hz_run_opens_from_a_copy_within_60_hz_whose_envelope_bounds_the_record(
    service,
) -> None:
    run = _run_at(service, 200.0)
    rid = run["id"]
    target = _opened(service, run["viewer_url"])
    assert target.params.get_list("ds.url") == [f"http://test/v1/runs/{rid}/display-{rid}.mcap"]
    assert target.params["layoutUrl"] == f"http://test/v1/runs/{rid}/display-{rid}.json"
    copy, schemas, metadata = _messages(_get(service, target.params["ds.url"]).content)
    full, _, full_metadata = _messages(_get(service, run["mcap_url"]).content)
    # the run's archive keeps every sample; the copy's topics are within the viewer's limit
    assert len(full["/string"]) == round(DURATION_S * 200) + 1
    for topic, rows in copy.items():
        if schemas[topic] != "foxglove.Log" and len(rows) > 1:
            assert _rate_hz([t for t, _ in rows]) <= VIEWER_LIMIT_HZ, topic
    assert len(copy["/string"]) == len(copy["/envelope"]) == round(DURATION_S * 50) + 1
    assert copy.get("/events") == full.get("/events") and copy["/tf"] == full["/tf"]
    display = dict(metadata)["stickslip.display"]
    assert display["record_hz"] == "200" and display["display_hz"] == "50"
    assert dict(metadata)["stickslip.run"] == dict(full_metadata)["stickslip.run"]
    # each full-rate sample within its bin's envelope, each bin's mean within it too
    starts = np.array([t for t, _ in copy["/string"]])
    bin_of = np.searchsorted(starts, [t for t, _ in full["/string"]], side="right") - 1
    fields = [("speed_rad_s", "speed_min_rad_s", "speed_max_rad_s"),
              ("link_torque_nm", "link_torque_min_nm", "link_torque_max_nm")]  # fmt: skip
    checked = 0
    for (_, sample), k in zip(full["/string"], bin_of.tolist(), strict=True):
        envelope, mean = copy["/envelope"][k][1], copy["/string"][k][1]
        for name, low, high in fields:
            assert np.all(np.array(envelope[low]) <= sample[name]), (k, name)
            assert np.all(np.array(sample[name]) <= envelope[high]), (k, name)
            assert np.all(np.array(envelope[low]) <= np.array(mean[name]) + 1e-9)
            assert np.all(np.array(mean[name]) <= np.array(envelope[high]) + 1e-9)
        c, e = sample["contact"]["resisting_torque_nm"], envelope["contact"]
        assert e["resisting_torque_min_nm"] <= c <= e["resisting_torque_max_nm"]
        checked += 1
    assert checked == len(full["/string"])
    # the envelope is reached: its edges are samples of the bin (4 samples a bin)
    speeds = np.array([s["speed_rad_s"][-1] for _, s in full["/string"]])
    lows = np.array([e["speed_min_rad_s"][-1] for _, e in copy["/envelope"]])
    assert np.array_equal(
        lows, np.minimum.reduceat(speeds, np.flatnonzero(np.diff(bin_of, prepend=-1)))
    )
    # the layout draws each plotted simulated series with its envelope, on paths that exist
    layout = _get(service, target.params["layoutUrl"]).json()
    speed = [p["value"] for p in layout["configById"]["Plot!speed"]["paths"]]
    bit = len(full["/string"][0][1]["speed_rad_s"]) - 1
    assert speed == ["/string.speed_rad_s[0]", "/envelope.speed_min_rad_s[0]",
                     "/envelope.speed_max_rad_s[0]", f"/string.speed_rad_s[{bit}]",
                     f"/envelope.speed_min_rad_s[{bit}]", f"/envelope.speed_max_rad_s[{bit}]"]  # fmt: skip
    for config in layout["configById"].values():
        for p in config.get("paths", ()):
            if p["value"].startswith("/envelope."):
                value: Any = copy["/envelope"][0][1]
                for part in p["value"].removeprefix("/envelope.").replace("]", "").split("."):
                    key, _, index = part.partition("[")
                    value = value[key][int(index)] if index else value[key]
                assert isinstance(value, float), p["value"]


def test_a_run_at_50_hz_opens_its_own_archive_and_makes_no_copy(service) -> None:
    run = _run_at(service, 50.0)
    rid = run["id"]
    target = _opened(service, run["viewer_url"])
    assert target.params.get_list("ds.url") == [f"http://test{run['mcap_url']}"]
    assert target.params["layoutUrl"] == f"http://test/v1/runs/{rid}/run-{rid}.json"
    assert not (service.settings.data_dir / DISPLAY_DIR).exists()


def test_the_copy_goes_with_its_run_deleted_or_retired(make_service) -> None:
    svc = make_service(retention_days=1)
    deleted, retired = _run_at(svc, 200.0), _run_at(svc, 200.0)
    copies = svc.settings.data_dir / DISPLAY_DIR
    for run in (deleted, retired):
        _opened(svc, run["viewer_url"])
        assert (copies / f"run-{run['id']}.mcap").is_file()
    assert svc.client.delete(f"/v1/runs/{deleted['id']}").status_code == 204
    assert not (copies / f"run-{deleted['id']}.mcap").exists()
    with svc.state.db.transaction() as conn:  # two days old: retention removes it
        conn.execute("UPDATE runs SET created_at = created_at - ? WHERE id = ?",
                     [timedelta(days=2), retired["id"]])  # fmt: skip
    svc.state.runner._next_prune = 0.0
    svc.state.runner.step()
    assert runs_table.get_run(svc.state.db, retired["id"]) is None
    assert list(copies.iterdir()) == []


def test_a_concurrent_first_open_makes_one_whole_file(service) -> None:
    run = _run_at(service, 200.0)
    rid = run["id"]
    archive = service.settings.data_dir / runs_table.get_run(service.state.db, rid)["archive_path"]
    copies = service.settings.data_dir / DISPLAY_DIR
    final = copies / f"run-{rid}.mcap"
    seen: list[bytes] = []
    done = threading.Event()

    def watch() -> None:  # whatever is under the final name is a whole file
        while not done.is_set():
            if final.is_file():
                seen.append(final.read_bytes())
            time.sleep(0.001)

    watcher = threading.Thread(target=watch)
    watcher.start()
    with ThreadPoolExecutor(8) as pool:
        made = list(pool.map(lambda _: ensure_display_copy(archive, service.settings.data_dir,
                                                           rid), range(8)))  # fmt: skip
        opened = list(pool.map(lambda _: service.client.get(run["viewer_url"]).status_code,
                               range(4)))  # fmt: skip
    done.set()
    watcher.join()
    assert made == [final] * 8 and opened == [307] * 4
    assert [p.name for p in copies.iterdir()] == [final.name]  # no temporary file left
    whole = final.read_bytes()
    assert whole.startswith(MAGIC) and whole.endswith(MAGIC)
    assert seen and all(s == whole for s in seen)
