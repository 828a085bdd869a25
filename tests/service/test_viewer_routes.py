"""``/viewer/``: the Lichtblick build the package ships, served by the service; and a run
opened in it (``viewer_url``), alone or with its measurement (``overlay_viewer_url``).

The static files are checked against what they are, not what the code says: each file's
magic number for its content type (wasm ``\\0asm``, PNG, TrueType), the bytes on disk for a
range, the names the build's own scripts ask for. The overlay's measurement archive is read
back with the ``mcap`` reader and compared with the CSV the calibration was given.
"""

from __future__ import annotations

import base64
import csv
import io
import json
import re

import httpx
import numpy as np
import pytest
from mcap.reader import make_reader

from service.api.routes.viewer import FILES, IMMUTABLE, REVALIDATE
from service.archive.display import display_bins
from service.archive.layout import panel_topics
from service.archive.messages import Resolution
from service.config import Settings
from service.viewer import BUILD_DIR, VIEWER_DIR
from tests.service.helpers import calibration_request, job, submit

RESOLUTION = Resolution()  # the archives' default
# what a file of each type starts with (its format's own magic number)
MAGIC = {
    "application/wasm": b"\x00asm",
    "image/png": b"\x89PNG\r\n\x1a\n",
    "font/ttf": b"\x00\x01\x00\x00",
}


def test_the_build_is_shipped_with_its_licence_and_source() -> None:
    assert (BUILD_DIR / "index.html").is_file() and len(FILES) > 200
    assert "Mozilla Public License" in (VIEWER_DIR / "LICENSE").read_text()
    readme = (VIEWER_DIR / "README.md").read_text()
    assert re.search(r"lichtblick-suite/lichtblick at commit\s+`[0-9a-f]{40}`", readme)


def test_viewer_index_and_the_slash(service) -> None:
    r = service.client.get("/viewer?ds=remote-file")
    assert r.status_code == 308 and r.headers["location"] == "http://test/viewer/?ds=remote-file"
    r = service.client.get("/viewer/")
    assert r.status_code == 200
    assert r.headers["content-type"] == "text/html; charset=utf-8"
    assert r.headers["cache-control"] == REVALIDATE  # it names the current main.<hash>.js
    assert r.content == (BUILD_DIR / "index.html").read_bytes()
    main = re.search(r'src="(main\.[0-9a-f]+\.js)"', r.text)
    assert main is not None
    js = service.client.get(f"/viewer/{main[1]}")
    assert js.status_code == 200 and js.headers["content-type"].startswith("text/javascript")
    assert js.headers["cache-control"] == IMMUTABLE


def test_every_file_has_its_type_and_caching(service) -> None:
    by_type: dict[str, int] = {}
    for name, path in FILES.items():
        r = service.client.request("HEAD", f"/viewer/{name}")
        assert r.status_code == 200, name
        kind = r.headers["content-type"].split(";")[0]
        assert kind != "application/octet-stream", name
        assert int(r.headers["content-length"]) == path.stat().st_size and r.content == b""
        assert r.headers["x-content-type-options"] == "nosniff"
        hashed = bool(re.search(r"(^|\.)[0-9a-f]{16,}\.", name))
        assert r.headers["cache-control"] == (IMMUTABLE if hashed else REVALIDATE), name
        if kind in MAGIC:
            assert path.read_bytes().startswith(MAGIC[kind]), (name, kind)
        by_type[kind] = by_type.get(kind, 0) + 1
    # the build's decoders, workers, font and images are all among them
    assert by_type["application/wasm"] == 5 and by_type["font/ttf"] == 1
    assert by_type["text/javascript"] > 150 and by_type["image/png"] >= 8


def test_every_asset_the_scripts_name_is_there() -> None:
    """The wasm, font and image names in the build's scripts (webpack emits them by content
    hash) are all shipped: a missing one would only show when a panel needs it."""
    named: set[str] = set()
    for name, path in FILES.items():
        if name.endswith(".js"):
            text = path.read_text(encoding="utf-8", errors="replace")
            named |= set(re.findall(r"[0-9a-f]{20}\.(?:wasm|png|ttf)", text))
    assert len(named) >= 10
    assert named <= set(FILES), sorted(named - set(FILES))


def test_range_etag_and_304(service) -> None:
    wasm = next(n for n in FILES if n.endswith(".wasm"))
    data = FILES[wasm].read_bytes()
    r = service.client.get(f"/viewer/{wasm}", headers={"Range": "bytes=0-3"})
    assert r.status_code == 206 and r.content == b"\x00asm"
    assert r.headers["content-range"] == f"bytes 0-3/{len(data)}"
    r = service.client.get(f"/viewer/{wasm}", headers={"Range": "bytes=-100"})
    assert r.status_code == 206 and r.content == data[-100:]
    whole = service.client.get(f"/viewer/{wasm}")
    assert whole.headers["content-type"] == "application/wasm" and whole.content == data
    again = service.client.get(f"/viewer/{wasm}", headers={"If-None-Match": whole.headers["etag"]})
    assert again.status_code == 304 and again.content == b""
    assert again.headers["cache-control"] == IMMUTABLE


@pytest.mark.parametrize(
    "path",
    [
        "/viewer/../config.py",
        "/viewer/%2e%2e/config.py",
        "/viewer/..%2f..%2fservice%2fconfig.py",
        "/viewer/lichtblick/index.html",
        "/viewer//etc/passwd",
        "/viewer/%2fetc%2fpasswd",
        "/viewer/index.html%00.png",
        "/viewer/nothing.js",
    ],
)
def test_nothing_but_the_build_is_reachable(service, path: str) -> None:
    r = service.client.get(path)
    assert r.status_code == 404, (path, r.status_code)
    assert "root:" not in r.text and "BaseSettings" not in r.text


def _stored_simulation(service) -> dict:
    jid = submit(service, "/v1/simulations",
                 {"torque_nm": 10000, "wob_n": 97347, "duration_s": 5, "sample_hz": 10})  # fmt: skip
    service.drain()
    return service.client.get(f"/v1/runs/{job(service, jid)['run_ids'][0]}").json()


def test_a_runs_viewer_url_opens_it_in_the_services_viewer(service) -> None:
    run = _stored_simulation(service)
    rid = run["id"]
    assert run["viewer_url"] == f"/v1/runs/{rid}/viewer"
    assert run["measured_mcap_url"] is None and run["overlay_viewer_url"] is None
    listed = service.client.get("/v1/runs").json()["runs"]
    assert [r["viewer_url"] for r in listed] == [run["viewer_url"]]
    r = service.client.get(run["viewer_url"])
    assert r.status_code == 307
    target = httpx.URL(r.headers["location"])
    assert str(target).startswith("http://test/viewer/?")
    assert target.params["ds"] == "remote-file"
    assert target.params.get_list("ds.url") == [f"http://test{run['mcap_url']}"]
    assert target.params["layoutUrl"] == f"http://test/v1/runs/{rid}/run-{rid}.json"
    # what the viewer then reads: the archive (by Range) and the layout
    head = service.client.get(target.params["ds.url"].removeprefix("http://test"),
                              headers={"Range": "bytes=0-7"})  # fmt: skip
    assert head.status_code == 206 and head.content == b"\x89MCAP0\r\n"
    layout = service.client.get(target.params["layoutUrl"].removeprefix("http://test")).json()
    assert layout["configById"]["Plot!speed"]["paths"]
    # under another host name, the redirect names that one
    r = service.client.get(run["viewer_url"], headers={"Host": "rig-pc.local:8000"})
    assert r.headers["location"].startswith("http://rig-pc.local:8000/viewer/?ds=remote-file")
    assert service.client.get(f"/v1/runs/{rid}/overlay").status_code == 404


def test_another_viewer_when_set(make_service) -> None:
    public = "https://lichtblick-suite.github.io/lichtblick/"
    service = make_service(viewer_url=public)
    run = _stored_simulation(service)
    location = service.client.get(run["viewer_url"]).headers["location"]
    assert location.startswith(f"{public}?ds=remote-file&ds.url=http%3A%2F%2Ftest%2Fv1%2Fruns")
    assert service.client.get("/dashboard/config.json").json()["viewer_url"] == public


def test_a_viewer_url_that_is_neither_a_path_nor_http_is_refused() -> None:
    with pytest.raises(ValueError, match="viewer_url must be a path"):
        Settings(viewer_url="lichtblick.local/viewer")


def test_a_calibrations_run_opens_with_its_measurement(service) -> None:
    body = calibration_request(fit=["mu_c", "mu_s"], popsize=1, maxiter=0, local_nfev=0,
                               window="6:10", warmup_s=1.5)  # fmt: skip
    jid = submit(service, "/v1/calibrations", body)
    service.drain(timeout_s=300)
    done = job(service, jid)
    assert done["status"] == "succeeded", done["error"]
    rid = done["run_ids"][0]
    run = service.client.get(f"/v1/runs/{rid}").json()
    assert run["measured_mcap_url"] == f"/v1/runs/{rid}/measured-{rid}.mcap"
    assert run["overlay_viewer_url"] == f"/v1/runs/{rid}/overlay"
    r = service.client.get(run["overlay_viewer_url"])
    assert r.status_code == 307
    target = httpx.URL(r.headers["location"])
    # the best fit is archived at the record's rate, above the viewer's 60 Hz: the viewer is
    # handed its display copy (service/archive/display_copy.py)
    assert target.params.get_list("ds.url") == [f"http://test/v1/runs/{rid}/display-{rid}.mcap",
                                                f"http://test{run['measured_mcap_url']}"]  # fmt: skip
    layout = service.client.get(target.params["layoutUrl"].removeprefix("http://test")).json()

    sim = make_reader(io.BytesIO(service.client.get(f"/v1/runs/{rid}/display-{rid}.mcap").content))
    meas_bytes = service.client.get(run["measured_mcap_url"]).content
    meas = make_reader(io.BytesIO(meas_bytes))
    summary = meas.get_summary()
    assert summary is not None
    # faster than the viewer plots: in 20 ms bins with their envelope (archive/display.py)
    assert sorted(c.topic for c in summary.channels.values()) == [
        "/measured/envelope", "/measured/events", "/measured/string"]  # fmt: skip
    assert {s.name for s in summary.schemas.values()} >= {"stickslip.MeasuredStringState"}
    # every topic the layout reads is in one of the two files, the measured ones in the second
    sim_summary = sim.get_summary()
    assert sim_summary is not None
    sim_topics = {c.topic for c in sim_summary.channels.values()}
    assert panel_topics(layout) <= sim_topics | {"/measured/string", "/measured/envelope"}
    for pid in ("Plot!speed", "Plot!torque"):
        paths = [p["value"] for p in layout["configById"][pid]["paths"]]
        assert [p.split(".")[0] for p in paths] == [
            "/measured/string", "/measured/envelope", "/measured/envelope", "/string", "/envelope",
            "/envelope"] * 2, paths  # fmt: skip

    # The measurement's time 0 is the simulated run's 1.5 s (its warm-up); its bins are the
    # CSV's rows from 6 s, 20 ms each: the mean at the bin's first row, its extremes beside.
    sim_start = min(m.log_time for _, _, m in sim.iter_messages(topics=["/string"]))
    rows = [m for _, _, m in meas.iter_messages(topics=["/measured/string"], log_time_order=True)]
    envelope = [json.loads(m.data) for _, _, m in meas.iter_messages(
        topics=["/measured/envelope"], log_time_order=True)]  # fmt: skip
    assert rows[0].log_time - sim_start == 1_500_000_000
    raw = base64.b64decode(body["measurement"]["data_base64"]).decode()
    table = [r for r in csv.DictReader(io.StringIO(raw))
             if 6.0 - 1e-9 <= float(r["t"]) <= 10.0 + 1e-9]  # fmt: skip
    bins = display_bins(np.array([float(r["t"]) for r in table]))
    assert bins is not None and len(rows) == len(envelope) == len(bins.starts)
    bit = np.array([float(r["bit"]) for r in table])
    tq = bins.mean(np.array([float(r["tq"]) for r in table]))
    for k in (0, 1, len(rows) // 2, len(rows) - 1):
        got = json.loads(rows[k].data)
        t_ns = rows[k].log_time - rows[0].log_time
        first = table[int(bins.starts[k])]
        assert t_ns == pytest.approx((float(first["t"]) - 6.0) * 1e9, abs=2e3)
        # the bin's mean, to the archive's resolution (half a step, and the CSV's 6 digits)
        speed, torque = (0.5 * RESOLUTION.step(q) + 1e-6 for q in ("speed_rad_s", "torque_nm"))
        assert got["speed_rad_s"][1] == pytest.approx(bins.mean(bit)[k], rel=1e-6, abs=speed)
        assert got["motor_torque_nm"] == pytest.approx(tq[k], rel=1e-6, abs=torque)
        assert envelope[k]["bit_speed_min_rad_s"] == pytest.approx(bins.low(bit)[k])
        assert envelope[k]["bit_speed_max_rad_s"] == pytest.approx(bins.high(bit)[k])

    # served as the run's archive is (Range, ETag); made once, removed with its run
    part = service.client.get(run["measured_mcap_url"], headers={"Range": "bytes=0-7"})
    assert part.status_code == 206 and part.content == meas_bytes[:8]
    kept = service.settings.data_dir / "measured" / f"run-{rid}.mcap"
    assert kept.is_file()
    assert service.client.delete(f"/v1/runs/{rid}").status_code == 204
    assert not kept.exists()
