"""Every kind of archive the service writes, replayed in a real Lichtblick (headless Chromium).

A real ``stickslip serve`` stores the runs and serves the Lichtblick web build it ships
(``service/viewer/``) at ``/viewer/``; each run is opened as the dashboard opens it, by its
``viewer_url`` (a redirect to the viewer with the archive's and layout's URLs), in one
Chromium session driven by playwright (``tests/js/view_in_lichtblick.mjs``). So the test
needs no file outside the repository. A calibration's run is also opened with its
measurement (``overlay_viewer_url``: two files, each measured series plotted against the
simulated one), and an estimate's run by the same link (its one archive: the estimate, its
band and the measured bit speed and torque on bit on the same axes). A case fails on any
viewer alert, on any console or page error, when a topic the layout reads is missing from
the viewer's topic list, when a panel is not titled as the layout says, when a plot has not drawn each of its series across most of its width
(pixels of the series' colour in a screenshot of the plot), and when the browser sent a
request to any origin but the service's (and, for the archive the CLI wrote, the local file
server holding it): nothing leaves the machine. Screenshots are kept in
``tests/artifacts/viewer/``.
"""

from __future__ import annotations

import base64
import functools
import http.server
import io
import json
import os
import re
import shutil
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any
from urllib.parse import urlencode

import httpx
import numpy as np
import pytest

from service.archive.layout import panel_topics
from service.measured.archive import measured_run, save_measured_archive, save_measured_layout
from simcore.results.figures import measured_figures
from simcore.results.measured import MeasuredSeries
from simcore.spec.model_plain import model_to_dict
from simcore.studies.lab_rig import measure, rig_case
from tests.real_data import UFRJ_MAP, UFRJ_RIG_CSV, UFRJ_TIME
from tests.service.helpers import HINDCAST_LOG_MAP as LOG_MAP
from tests.service.helpers import HINDCAST_RIG as RIG_TRUE
from tests.service.helpers import UFRJ_HINDCAST_MODEL as UFRJ_MODEL
from tests.service.helpers import calibration_request
from tests.service.helpers import hindcast_rig_csv as logged_rig_csv

from .conftest import JS_DIR

pytestmark = pytest.mark.slow

REPO = Path(__file__).resolve().parents[3]
ARTIFACTS = REPO / "tests" / "artifacts" / "viewer"
STICKSLIP = str(Path(sys.executable).parent / "stickslip")
# Colours of the drawn string (service.archive.messages._COLORS): pipe, collar, bit (the
# drive's grey is the viewer's own grey).
SCENE_COLOURS = ["#3373d9", "#f29926", "#d92626"]

BASE = {"torque_nm": 10000, "wob_n": 97347, "sample_hz": 10}
SOFT = {"formation": "soft", "sample_hz": 10}
LONG_STRING = {
    "kind": "geometry",
    "pipe": {"length_m": 2800, "outer_diameter_m": 0.127, "inner_diameter_m": 0.1086,
             "n_elements": 12},
    "collar": {"length_m": 200, "outer_diameter_m": 0.1651, "inner_diameter_m": 0.0714,
               "n_elements": 4},
}  # fmt: skip


def succeeded(c: httpx.Client, job_id: str, timeout_s: float = 240.0) -> dict[str, Any]:
    """The job once it has left the queue and finished, asserted succeeded."""
    deadline = time.monotonic() + timeout_s
    while (job := c.get(f"/v1/jobs/{job_id}").json())["status"] in ("queued", "running"):
        assert time.monotonic() < deadline, job
        time.sleep(0.2)
    assert job["status"] == "succeeded", job["error"]
    return job


def rig_calibration(*, sample_hz: float) -> dict[str, Any]:
    """A calibration of the lab rig's synthetic record (logged at 1 kHz, kept at
    ``sample_hz``). 50 Hz: under the 60 Hz above which the viewer raises a "High frequency
    topics" alert (the best fit runs at the record's rate), and ~30 samples a stick-slip
    period of ~0.6 s."""
    m = measure(rig_case(), (5.0, 10.0))
    every = round(1000.0 / sample_hz)
    table = np.column_stack([m.t_s, m.top_speed_rad_s, m.surface_torque_nm, m.bit_speed_rad_s,
                             m.bit_torque_nm])[::every]  # fmt: skip
    out = io.StringIO()
    np.savetxt(out, table, delimiter=",", header="t,top,tq,bit,tob", comments="", fmt="%.6g")
    body = calibration_request(fit=["mu_c", "mu_s"], popsize=1, maxiter=0, local_nfev=0,
                               window="6:10", warmup_s=1.0)  # fmt: skip
    data = base64.b64encode(out.getvalue().encode()).decode()
    return {**body, "measurement": {**body["measurement"], "data_base64": data}}


def rig_estimate(*, sample_hz: float) -> dict[str, Any]:
    """An estimate of the lab rig's synthetic record (5-10 s, kept at ``sample_hz``, under the
    viewer's 60 Hz) from its surface signals, with its measured bit speed and torque on bit:
    the archive holds all three, the overlay plots them on the same axes."""
    m = measure(rig_case(), (5.0, 10.0))
    every = round(1000.0 / sample_hz)
    table = np.column_stack([m.t_s, m.top_speed_rad_s, m.surface_torque_nm, m.bit_speed_rad_s,
                             m.bit_torque_nm])[::every]  # fmt: skip
    out = io.StringIO()
    np.savetxt(out, table, delimiter=",", header="t,top,tq,bit,tob", comments="", fmt="%.6g")
    columns = ["time=t:s", "top_speed=top:rad/s", "surface_torque=tq:N.m", "bit_speed=bit:rad/s",
               "bit_torque=tob:N.m"]  # fmt: skip
    data = base64.b64encode(out.getvalue().encode()).decode()
    model = model_to_dict(rig_case())
    # a name of its own: the calibration case records other coefficients under "rig"
    model["formation"]["name"] = "rig-estimated"
    return {"measurement": {"format": "csv", "map": columns, "data_base64": data},
            "model": model}  # fmt: skip


# One run of each kind: name -> (POST path, body).
CASES: dict[str, tuple[str, dict[str, Any]]] = {
    "stick_slip": ("/v1/simulations", {**BASE, "duration_s": 40}),
    "stuck": ("/v1/simulations", {**BASE, "torque_nm": 6000, "duration_s": 20}),
    "smooth_with_rop": (
        "/v1/simulations",
        {**SOFT, "torque_nm": 3900, "wob_n": 86000, "duration_s": 30},
    ),  # fmt: skip
    "speed_controlled": (
        "/v1/simulations",
        {**BASE, "torque_nm": None, "speed_rpm": 60, "duration_s": 40},
    ),  # fmt: skip
    "long_string": (
        "/v1/simulations",
        {**SOFT, "string": LONG_STRING, "torque_nm": 9000, "wob_n": 60000, "duration_s": 30},
    ),  # fmt: skip
    "optimisation_cell": (
        "/v1/optimisations",
        {"formation": "soft", "torque_nm": [3000], "wob_n": [93000], "duration_s": 60},
    ),  # fmt: skip
    # the lab rig's synthetic record (simcore/studies/lab_rig.py), its friction fitted by the
    # linear stage alone (no search: a second of work); a 1 s warm-up, so the measured
    # window (4 s) spans most of the plots' 5 s
    "calibration": ("/v1/calibrations", rig_calibration(sample_hz=50.0)),
    # the estimate of the same record: its one archive holds surface, estimate and measurement
    "estimate": ("/v1/estimates", rig_estimate(sample_hz=50.0)),
}
# opened with its measurement (the overlay) rather than alone (as the others are)
OVERLAID = {"calibration", "estimate"}
NO_SCENE = {"estimate"}  # plots only: an estimate's archive draws no string


def chromium_binary() -> str | None:
    """The real browser binary (Debian's ``chromium`` on PATH is a wrapper script)."""
    for candidate in ("/usr/lib/chromium/chromium", shutil.which("chromium") or ""):
        if candidate and Path(candidate).is_file() and os.access(candidate, os.X_OK):
            return candidate
    return None


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, format: str, *args: object) -> None:  # noqa: A002 - the base's name
        pass


class _FileHandler(_QuietHandler):
    """Files with Range and CORS, as the service serves archives (the viewer reads them by
    Range from another origin): for an archive the CLI wrote, ``stickslip measure --archive``."""

    def end_headers(self) -> None:
        self.send_header("Access-Control-Allow-Origin", "*")
        self.send_header("Access-Control-Allow-Headers", "*")
        self.send_header(
            "Access-Control-Expose-Headers", "Accept-Ranges, Content-Range, Content-Length"
        )
        self.send_header("Accept-Ranges", "bytes")
        super().end_headers()

    def do_OPTIONS(self) -> None:  # noqa: N802 - the base's naming
        self.send_response(204)
        self.end_headers()

    def do_GET(self) -> None:  # noqa: N802 - the base's naming
        wanted = re.fullmatch(r"bytes=(\d+)-(\d*)", self.headers.get("Range", ""))
        path = Path(self.translate_path(self.path))
        if wanted is None or not path.is_file():
            super().do_GET()
            return
        data = path.read_bytes()
        start = int(wanted[1])
        end = min(int(wanted[2]) if wanted[2] else len(data) - 1, len(data) - 1)
        self.send_response(206)
        self.send_header("Content-Type", "application/octet-stream")
        self.send_header("Content-Range", f"bytes {start}-{end}/{len(data)}")
        self.send_header("Content-Length", str(end - start + 1))
        self.end_headers()
        self.wfile.write(data[start : end + 1])


def _serve_files(root: Path) -> Iterator[str]:
    server = http.server.ThreadingHTTPServer(
        ("127.0.0.1", 0), functools.partial(_FileHandler, directory=str(root))
    )
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{server.server_address[1]}"
    server.shutdown()
    server.server_close()


@pytest.fixture(scope="module")
def measured_case(
    tmp_path_factory: pytest.TempPathFactory, service_url: str
) -> Iterator[dict[str, Any]]:
    """A measurement of the surface only (no bit speed, no torque on bit), archived with its
    layout as the CLI writes them (its speed field is keyed by element name), on a local
    file server of its own, opened in the service's viewer by URL."""
    root = tmp_path_factory.mktemp("measured")
    t = np.arange(0.0, 30.0, 0.02)
    series = MeasuredSeries(
        t_s=t,
        top_speed_rad_s=6.0 + 2.0 * np.sin(2 * np.pi * t / 4.0),
        surface_torque_nm=9000.0 + 1500.0 * np.sin(2 * np.pi * t / 4.0 + 1.0),
        source="surface.csv",
    )
    run = measured_run(series, measured_figures(series))
    save_measured_archive(run, root, run_id="surface", epoch_ns=1_767_225_600_000_000_000)
    save_measured_layout(run, root, run_id="surface")
    for url in _serve_files(root):
        layout = json.loads((root / "run-surface.json").read_text())
        # the keyed field (the bit was not measured) is what its speed plot reads
        speed = [p["value"] for p in layout["configById"]["Plot!speed"]["paths"]]
        assert speed == ["/string.speed_rad_s.drive"]
        query = urlencode({"ds": "remote-file", "ds.url": f"{url}/run-surface.mcap",
                           "layoutUrl": f"{url}/run-surface.json"})  # fmt: skip
        yield _case_of(
            "measured_surface_only", f"{service_url}/viewer/?{query}", layout,
            scene=[SCENE_COLOURS[-1]],  # the bit (the drive's grey is the viewer's own)
            origins=[service_url, url],
        )  # fmt: skip


@pytest.fixture(scope="module")
def service_url(tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    """A real ``stickslip serve`` on a free port, as people run it."""
    data = tmp_path_factory.mktemp("viewer-data")
    env = {**os.environ, "STICKSLIP_WORKERS": "2"}
    subprocess.run([STICKSLIP, "migrate", "--data-dir", str(data)], check=True, env=env,
                   capture_output=True)  # fmt: skip
    log = open(data / "server.log", "ab")  # noqa: SIM115 - the child writes to it until it ends
    # port 0 is not an option of `serve`: ask the OS for a free one first
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    proc = subprocess.Popen(
        [STICKSLIP, "serve", "--host", "127.0.0.1", "--port", str(port), "--data-dir", str(data),
         "--log-level", "warning"],
        env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True,
    )  # fmt: skip
    log.close()
    url = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + 60
        while True:
            try:
                if httpx.get(f"{url}/readyz", timeout=1.0).status_code == 200:
                    break
            except httpx.HTTPError:
                pass
            if proc.poll() is not None or time.monotonic() > deadline:
                pytest.fail(f"server did not start: {(data / 'server.log').read_text()[-2000:]}")
            time.sleep(0.1)
        yield url
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait(timeout=10)


def _stored_runs(url: str) -> dict[str, dict[str, Any]]:
    """Submit every case, wait for the jobs, return each case's (first) stored run."""
    with httpx.Client(base_url=url, timeout=30) as c:
        jobs = {}
        for name, (path, body) in CASES.items():
            r = c.post(path, json={k: v for k, v in body.items() if v is not None})
            assert r.status_code == 202, (name, r.text)
            jobs[name] = r.json()["id"]
        deadline = time.monotonic() + 240
        runs = {}
        for name, jid in jobs.items():
            while (job := c.get(f"/v1/jobs/{jid}").json())["status"] in ("queued", "running"):
                assert time.monotonic() < deadline, f"{name}: job {jid} unfinished"
                time.sleep(0.2)
            assert job["status"] == "succeeded", (name, job["error"])
            runs[name] = c.get(f"/v1/runs/{job['run_ids'][0]}").json()
        return runs


def _case(url: str, name: str, run: dict[str, Any]) -> dict[str, Any]:
    """The case of a stored run, opened as the dashboard opens it: by its ``viewer_url``, or
    a calibration's with its measurement by ``overlay_viewer_url``."""
    rid = run["id"]
    overlaid = name in OVERLAID
    link = run["overlay_viewer_url" if overlaid else "viewer_url"]
    assert link is not None, (name, run)
    opened = httpx.get(f"{url}{link}")
    assert opened.status_code == 307, (name, opened.text)
    target = httpx.URL(opened.headers["location"])
    assert str(target).startswith(f"{url}/viewer/?"), target  # the service's own viewer
    files = target.params.get_list("ds.url")
    # the viewer picks its reader by the extension: every file's path ends in .mcap
    expected = [f"{url}{run['mcap_url']}"] + (
        [f"{url}{run['measured_mcap_url']}"] if overlaid and run["measured_mcap_url"] else []
    )
    assert files == expected and all(f.endswith(".mcap") for f in files), files
    assert files[0].endswith(f"/run-{rid}.mcap")
    layout = httpx.get(target.params["layoutUrl"]).json()
    # a lumped rig string has a drive and a bit only
    scene = [SCENE_COLOURS[-1]] if len(run["string_spec"]["inertia_kg_m2"]) == 2 else SCENE_COLOURS
    if name in NO_SCENE:
        scene = []
    return _case_of(name, f"{url}{link}", layout, scene=scene, origins=[url])


def _case_of(
    name: str, url: str, layout: dict[str, Any], *, scene: list[str], origins: list[str]
) -> dict[str, Any]:
    plots = {
        pid: [p["color"] for p in config["paths"] if p["enabled"]]
        for pid, config in layout["configById"].items()
        if pid.startswith("Plot!")
    }
    titles = {pid: config["lichtblickPanelTitle"] for pid, config in layout["configById"].items()}
    return {
        "name": name,
        "url": url,
        "topics": sorted(panel_topics(layout)),
        "titles": titles,
        "plots": plots,
        "scene": scene,
        "has_rop": "Plot!rop" in plots,
        "origins": origins,
    }


@pytest.fixture(scope="module")
def profile(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """One Chromium profile for the module's viewer runs: the viewer's scripts are fetched and
    compiled once, its HTTP and code caches kept (each case's site data is cleared)."""
    return tmp_path_factory.mktemp("chromium-profile")


def _view(cases: list[dict[str, Any]], work: Path, profile: Path) -> list[dict[str, Any]]:
    chromium = chromium_binary()
    if chromium is None:
        pytest.fail("chromium is not installed: `make install-test` installs it (apt-get)")
    if not (JS_DIR / "node_modules" / "playwright-core").is_dir():
        pytest.fail("tests/js/node_modules/playwright-core is missing: run `make install-test`")
    spec = work / "viewer-spec.json"
    options = {"chromium": chromium, "outDir": str(ARTIFACTS), "profileDir": str(profile)}
    spec.write_text(json.dumps({**options, "cases": cases}))
    # 150 s a case, scaled by the load past the core count (a case ran out at a load of 29 on
    # 2 cores with its plots drawn: the driver waits on a crowded machine, it is not stuck)
    crowding = max(1.0, os.getloadavg()[0] / (os.cpu_count() or 1))
    done = subprocess.run(["node", str(JS_DIR / "view_in_lichtblick.mjs"), str(spec)],
                          capture_output=True, text=True,
                          timeout=150 * len(cases) * crowding)  # fmt: skip
    assert done.returncode == 0, f"viewer driver failed:\n{done.stderr[-4000:]}"
    (ARTIFACTS / "driver.log").write_text(done.stderr)
    results = json.loads(done.stdout)["results"]
    (ARTIFACTS / "results.json").write_text(json.dumps(results, indent=1))
    return results


def _problems(case: dict[str, Any], seen: dict[str, Any]) -> list[str]:
    out = [f"console error: {e}" for e in seen["consoleErrors"]]
    out += [f"page error: {e}" for e in seen["pageErrors"]]
    if seen["alertsTab"] != "Alerts":  # the tab carries a count when there are alerts
        out.append(f"alerts ({seen['alertsTab']!r}): {seen['alertsText'][:1500]}")
    listed = set(seen["topicsText"].split())
    out += [f"topic {t} not in the viewer's topic list" for t in case["topics"] if t not in listed]
    for pid, title in case["titles"].items():
        if seen["panelTitles"].get(pid) != title:
            out.append(f"panel {pid} is titled {seen['panelTitles'].get(pid)!r}, not {title!r}")
    for pid, stats in seen["plots"].items():
        if stats is None:
            out.append(f"plot {pid} has no canvas")
            continue
        for colour, s in stats.items():
            if s["columnFraction"] < 0.5:
                out.append(f"plot {pid}: series {colour} drawn over {s['columnFraction']:.0%}")
    if not case["scene"]:
        pass  # no 3D panel in the layout
    elif seen["scene"] is None or any(s["pixels"] < 20 for s in seen["scene"].values()):
        out.append(f"3D view does not show every kind of element: {seen['scene']}")
    # nothing fetched from elsewhere: the app, its workers and wasm, the files, the layout
    out += [f"{n} requests to {o}" for o, n in seen["origins"].items() if o not in case["origins"]]
    if seen["origins"].get(case["origins"][0], 0) < 50:  # the app's own scripts, for a start
        out.append(f"too few requests to the service: {seen['origins']}")
    return out


def test_every_kind_of_archive_replays_in_lichtblick(
    service_url: str, measured_case: dict[str, Any], profile: Path, tmp_path: Path
) -> None:
    runs = _stored_runs(service_url)
    cases = [_case(service_url, name, run) for name, run in runs.items()] + [measured_case]
    assert [c["has_rop"] for c in cases] == [False, False, True, False, True, True, False, False,
                                             False]  # fmt: skip
    # the overlay plots each measured series against the simulated one on the same axes
    overlay = cases[list(CASES).index("calibration")]
    assert {pid: len(colours) for pid, colours in overlay["plots"].items()} == {
        "Plot!speed": 4, "Plot!torque": 4}  # fmt: skip
    assert "/measured/string" in overlay["topics"] and "/string" in overlay["topics"]
    # the estimate's: measured, estimated, the band's two edges and the surface signal
    estimated = cases[list(CASES).index("estimate")]
    assert {pid: len(colours) for pid, colours in estimated["plots"].items()} == {
        "Plot!estimate_speed": 5, "Plot!estimate_torque": 5}  # fmt: skip
    assert {"/estimate/bit", "/estimate/measured", "/estimate/surface"} <= set(estimated["topics"])
    names = [*CASES, measured_case["name"]]
    t0 = time.monotonic()
    results = _view(cases, tmp_path, profile)
    viewer_s = time.monotonic() - t0
    assert [r["name"] for r in results] == names
    problems = {r["name"]: _problems(c, r) for c, r in zip(cases, results, strict=True)}
    assert not any(problems.values()), json.dumps(problems, indent=1)
    for name in names:
        assert (ARTIFACTS / f"{name}.png").stat().st_size > 10_000, name
    # about 10-45 s a case on a 2-core machine: the app starts again in each case's page (its
    # scripts cached after the first), then the archive is read and drawn. With other work on
    # the machine the browser gets its share of the cores only (739 s seen at a load of 16
    # on 2 cores): the budget is scaled by the load past the core count.
    cores = os.cpu_count() or 1
    crowding = max(1.0, os.getloadavg()[0] / cores)
    budget_s = 45 * len(cases) * crowding
    assert viewer_s < budget_s, (
        f"the viewer check took {viewer_s:.0f} s, budget {budget_s:.0f} s"
        f" (load {os.getloadavg()[0]:.1f} on {cores} cores)"
    )


# a 1 s warm-up: the record spans most of each plot's width (the driver waits for that);
# logged at 50 Hz: above 60 Hz a topic raises the viewer's "high frequency topics" alert
# (a 1 kHz record's does, as a run's archive at 200 Hz does)
def test_a_hindcasts_run_opens_with_its_record_in_lichtblick(
    service_url: str, profile: Path, tmp_path: Path
) -> None:
    params = [("model", json.dumps(RIG_TRUE)), ("warmup_s", "1"), ("sample_hz", "50"),
              *(("map", m) for m in LOG_MAP)]  # fmt: skip
    with httpx.Client(base_url=service_url, timeout=30) as c:
        r = c.post("/v1/simulations/hindcast", params=params, content=logged_rig_csv(50.0),
                   headers={"Content-Type": "text/csv"})  # fmt: skip
        assert r.status_code == 202, r.text
        job = succeeded(c, r.json()["id"])
        run = c.get(f"/v1/runs/{job['run_ids'][0]}").json()
        opened = c.get(run["overlay_viewer_url"])
        assert opened.status_code == 307, opened.text
        target = httpx.URL(opened.headers["location"])
        assert target.params.get_list("ds.url") == [f"{service_url}{run['mcap_url']}",
                                                    f"{service_url}{run['measured_mcap_url']}"]  # fmt: skip
        layout = httpx.get(target.params["layoutUrl"]).json()
    case = _case_of("hindcast", f"{service_url}{run['overlay_viewer_url']}", layout,
                    scene=[SCENE_COLOURS[-1]], origins=[service_url])  # fmt: skip
    # top and bit speed, measured and simulated; the torque on bit, measured and simulated
    assert len(case["plots"]["Plot!speed"]) == 4 and len(case["plots"]["Plot!torque"]) >= 2
    assert "/measured/string" in case["topics"] and "/string" in case["topics"]
    (seen,) = _view([case], tmp_path, profile)
    problems = _problems(case, seen)
    assert not problems, json.dumps(problems, indent=1)


def _record_at_1_khz() -> tuple[str, bytes, dict[str, Any], list[str]]:
    """(name, CSV bytes, model, map) of a 1 kHz record: 8-12 s of the UFRJ rig's record
    where tests/real_data.py finds it (cut there: the request body limit), else the
    synthetic rig's log at 1 kHz (5-10 s)."""
    if UFRJ_RIG_CSV.is_file():
        lines = UFRJ_RIG_CSV.read_text(encoding="utf-8").splitlines(keepends=True)
        column = lines[0].strip().split(",").index(UFRJ_TIME)
        rows = [r for r in lines[1:] if 8.0 - 1e-9 <= float(r.split(",")[column]) <= 12.0 + 1e-9]
        cut = "".join([lines[0], *rows]).encode()
        return "hindcast_ufrj_1khz", cut, UFRJ_MODEL, UFRJ_MAP.split(",")
    return "hindcast_1khz", logged_rig_csv(1000.0), RIG_TRUE, LOG_MAP


# The overlay of a 1 kHz record: the record goes to the viewer in 20 ms bins with their
# lowest and highest value (service/archive/display.py), so no topic passes the viewer's
# 60 Hz and no alert is raised; each measured series, its envelope and the simulated one
# drawn. The run's own archive is at 50 Hz (its sample_hz).
def test_a_hindcast_of_a_1_khz_record_opens_without_an_alert_in_lichtblick(
    service_url: str, profile: Path, tmp_path: Path
) -> None:
    name, record, model, columns = _record_at_1_khz()
    params = [("model", json.dumps(model)), ("warmup_s", "1"), ("sample_hz", "50"),
              *(("map", m) for m in columns)]  # fmt: skip
    with httpx.Client(base_url=service_url, timeout=30) as c:
        r = c.post("/v1/simulations/hindcast", params=params, content=record,
                   headers={"Content-Type": "text/csv"})  # fmt: skip
        assert r.status_code == 202, r.text
        job = succeeded(c, r.json()["id"])
        run = c.get(f"/v1/runs/{job['run_ids'][0]}").json()
        target = httpx.URL(c.get(run["overlay_viewer_url"]).headers["location"])
        layout = httpx.get(target.params["layoutUrl"]).json()
    case = _case_of(name, f"{service_url}{run['overlay_viewer_url']}", layout,
                    scene=[SCENE_COLOURS[-1]], origins=[service_url])  # fmt: skip
    speed = [p["value"] for p in layout["configById"]["Plot!speed"]["paths"]]
    assert "/measured/envelope.bit_speed_min_rad_s" in speed, speed
    assert "/measured/envelope" in case["topics"] and "/measured/string" in case["topics"]
    (seen,) = _view([case], tmp_path, profile)
    problems = _problems(case, seen)
    assert not problems, json.dumps(problems, indent=1)


# A simulation archived at 200 Hz: its /string passes the viewer's 60 Hz, so its viewer link
# hands the viewer a display copy in 20 ms bins with an envelope
# (service/archive/display_copy.py); no alert, each series and its envelope drawn. The
# run's own archive stays at 200 Hz.
def test_a_run_archived_at_200_hz_opens_without_an_alert_in_lichtblick(
    service_url: str, profile: Path, tmp_path: Path
) -> None:
    with httpx.Client(base_url=service_url, timeout=30) as c:
        r = c.post("/v1/simulations", json={**BASE, "sample_hz": 200, "duration_s": 10})
        assert r.status_code == 202, r.text
        job = succeeded(c, r.json()["id"])
        run = c.get(f"/v1/runs/{job['run_ids'][0]}").json()
        rid = run["id"]
        target = httpx.URL(c.get(run["viewer_url"]).headers["location"])
        assert target.params.get_list("ds.url") == [
            f"{service_url}/v1/runs/{rid}/display-{rid}.mcap"
        ]
        layout = httpx.get(target.params["layoutUrl"]).json()
    case = _case_of("simulation_200hz", f"{service_url}{run['viewer_url']}", layout,
                    scene=SCENE_COLOURS, origins=[service_url])  # fmt: skip
    speed = [p["value"] for p in layout["configById"]["Plot!speed"]["paths"]]
    assert "/envelope.speed_min_rad_s[0]" in speed, speed
    assert "/envelope" in case["topics"] and "/string" in case["topics"]
    (seen,) = _view([case], tmp_path, profile)
    problems = _problems(case, seen)
    assert not problems, json.dumps(problems, indent=1)
