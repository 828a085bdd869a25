"""What the service tests share: requests and their checks, the CLI as a user runs it, the
bodies and files several suites send. Test modules import from here, never from each other.
"""

from __future__ import annotations

import base64
import io
import json
import math
import shutil
import subprocess
import sys
import time
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import Any

import lasio
import numpy as np

from service.jobs.work.job import run_id_for
from simcore import OutputOptions, SimulationCase, simulate
from simcore.results.figures import measured_from_result
from simcore.results.measured import MeasuredSeries
from simcore.spec.drive import ImposedSpeedDrive, MotorLineDrive
from simcore.spec.model_plain import case_from_model, model_to_dict
from simcore.spec.schedule import Schedule
from simcore.studies.lab_rig import measure, rig_case
from simcore.units import RAD_S_PER_RPM
from tests.simcore.drive_cases import STRIBECK, WOB
from tests.simcore.drive_cases import rig as two_inertia_rig

# --- the HTTP API -------------------------------------------------------------------------

BASE = {"torque_nm": 10000, "wob_n": 97347, "duration_s": 100}
SMALL_OPT = {"formation": "soft", "torque_nm": [3000, 4500], "wob_n": [93000, 58000],
             "duration_s": 150, "sample_hz": 10}  # fmt: skip
# the recommendation tests' grid in the soft formation (2 WOBs x 3 torques)
RECOMMEND_GRID = {"torque_nm": [3600.0, 3900.0, 4200.0], "wob_n": [93000.0, 86000.0],
                  "duration_s": 100.0}  # fmt: skip


def submit(svc, path: str, body: dict) -> str:
    """POST ``body`` to ``path``; the job's id (the answer must be 202)."""
    r = svc.client.post(path, json=body)
    assert r.status_code == 202, r.text
    return r.json()["id"]


def job(svc, job_id: str) -> dict:
    r = svc.client.get(f"/v1/jobs/{job_id}")
    assert r.status_code == 200
    return r.json()


def field_of(r) -> str:
    """The field a 422 names (its first error's location, dotted)."""
    assert r.status_code == 422, r.text
    body = r.json()
    assert body["message"]
    return ".".join(str(p) for p in body["detail"][0]["loc"])


class FlagAfter:
    """A channel whose cancel flag goes up after ``n`` progress reports."""

    def __init__(self, n: int) -> None:
        self.n = n
        self.reports: list[float] = []

    def report(self, fraction: float, phase: object = None) -> None:
        self.reports.append(fraction)

    def cancelled(self) -> bool:
        return len(self.reports) >= self.n


# --- the CLI ------------------------------------------------------------------------------


def stickslip(*args: str, timeout_s: float = 600.0) -> subprocess.CompletedProcess[str]:
    """The installed console script (``python -m service.cli`` where it is not installed)."""
    exe = shutil.which("stickslip", path=str(Path(sys.executable).parent))
    cmd = [exe] if exe else [sys.executable, "-m", "service.cli"]
    return subprocess.run(
        [*cmd, *args], capture_output=True, text=True, timeout=timeout_s, check=False
    )


# --- the laboratory rig (simcore.studies.lab_rig) as the API and the CLI take it ----------

RIG = {
    "kind": "lumped",
    "name": "rig",
    "drive_inertia_kg_m2": 0.5,
    "bit_inertia_kg_m2": 0.1,
    "stiffness_nm_per_rad": [10.0],
    "damping_nms_per_rad": [0.0],
    "drive_damping_nms_per_rad": 0.0,
    "bit_radius_m": 0.02,
    "bit_damping_nms_per_rad": 0.5,
}
RIG_ROCK = {"name": "rig", "mu_c": 0.5, "mu_s": 0.8, "stribeck_gamma_s_per_rad": 0.9}


def rig(*extra: str) -> list[str]:
    """``stickslip simulate`` arguments of the rig at 500 N WOB, then ``extra``."""
    string = json.dumps({k: v for k, v in RIG.items() if k != "name"})
    return ["simulate", "--string", string, "--formation", json.dumps(RIG_ROCK),
            "--wob-n", "500", *extra]  # fmt: skip


# --- a calibration of the rig from its synthetic record -----------------------------------

CALIBRATION_MAP = ["time=t:s", "top_speed=top:rad/s", "surface_torque=tq:N.m",
                   "bit_speed=bit:rad/s", "bit_torque=tob:N.m"]  # fmt: skip
CALIBRATION_TEMPLATE = {
    "string": {"lumped": {"drive_inertia_kg_m2": 0.5, "bit_inertia_kg_m2": 0.1,
                          "stiffness_nm_per_rad": [8.0], "damping_nms_per_rad": [0.05],
                          "drive_damping_nms_per_rad": 0.1, "bit_radius_m": 0.02,
                          "bit_damping_nms_per_rad": 0.5}},
    "formation": {"name": "rig", "mu_c": 0.6, "mu_s": 0.65, "stribeck_gamma_s_per_rad": 0.9},
    "drive": {"kind": "speed_pi", "speed_rad_s": 1.5, "kp_nms_per_rad": 0.8,
              "ki_nm_per_rad": 1.5, "torque_limit_nm": 12.0},
    "wob_n": 500.0,
}  # fmt: skip


def calibration_csv() -> bytes:
    """The rig's synthetic record, 5-10 s, as a CSV of :data:`CALIBRATION_MAP`'s columns."""
    m = measure(rig_case(), (5.0, 10.0))
    out = io.StringIO()
    table = np.column_stack([m.t_s, m.top_speed_rad_s, m.surface_torque_nm, m.bit_speed_rad_s,
                             m.bit_torque_nm])  # fmt: skip
    np.savetxt(out, table, delimiter=",", header="t,top,tq,bit,tob", comments="", fmt="%.6g")
    return out.getvalue().encode()


def calibration_request(**over: object) -> dict:
    """A small calibration of the rig (POST /v1/calibrations), fields ``over`` replaced."""
    body = {
        "name": "lab-rig-calibrated",
        "measurement": {"format": "csv", "map": CALIBRATION_MAP,
                        "data_base64": base64.b64encode(calibration_csv()).decode()},
        "window": "6:10",
        "model": CALIBRATION_TEMPLATE,
        "fit": ["mu_s", "mu_c", "stiffness", "ki"],
        "popsize": 5, "maxiter": 6, "local_nfev": 8,
    }  # fmt: skip
    return {**body, **over}


# --- a live stream's rig: the drive cases' two-inertia rig on a DC motor's line -------------

STREAM_HZ = 100.0
STREAM_CASE = SimulationCase(two_inertia_rig(), STRIBECK, MotorLineDrive(10.0, 3.0), WOB, 30.0)


def ndjson(s: MeasuredSeries, a: int, b: int) -> str:
    """Samples ``a:b`` of ``s`` as a stream's NDJSON batch, in drillers' units."""
    rows = zip(s.t_s[a:b], s.top_speed_rad_s[a:b], s.surface_torque_nm[a:b], strict=True)
    return "\n".join(json.dumps({"t": float(t), "top_speed": float(w) / RAD_S_PER_RPM,
                                 "surface_torque": float(q)}) for t, w, q in rows)  # fmt: skip


def open_body(**over: object) -> dict:
    """A stream's opening body for :data:`STREAM_CASE`, fields ``over`` replaced."""
    return {"model": model_to_dict(STREAM_CASE), "sample_hz": STREAM_HZ, "archive": False, **over}


def designed(c, sid: str, timeout_s: float = 60.0) -> dict:
    """The stream once its filter's full design (on the designer's thread) is done."""
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        view = c.get(f"/v1/streams/{sid}").json()
        if not view["designing"]:
            return view
        time.sleep(0.01)
    raise TimeoutError("the design did not finish")


def streamed_by_the_core(string, hz: float, s: MeasuredSeries, n: int, first_batch: int,
                         design_samples: int, refined_from_s: float | None, options):  # fmt: skip
    """The core's filters over samples ``:n`` of ``s`` as a stream runs them: the
    provisional filter of its first batch (``first_batch`` samples) up to the sample at
    ``refined_from_s`` (None: all), the full design of the first ``design_samples`` from
    there on, the state carried across. Returns ``(t_s, bit_speed_rad_s, full filter)``."""
    from simcore.estimate.online import carry_state, open_filter, provisional_filter, step

    def head(m: int) -> MeasuredSeries:
        return MeasuredSeries(t_s=s.t_s[:m], top_speed_rad_s=s.top_speed_rad_s[:m],
                              surface_torque_nm=s.surface_torque_nm[:m])  # fmt: skip

    prov, state = provisional_filter(string, hz, head(first_batch), options)
    full, _ = open_filter(string, hz, head(design_samples), options)
    k = n if refined_from_s is None else int(np.searchsorted(s.t_s[:n], refined_from_s - 1e-9))
    t, w, q = s.t_s, s.top_speed_rad_s, s.surface_torque_nm
    state, before = step(prov, state, t[:k], w[:k], q[:k])
    _, after = step(full, carry_state(prov, state, full), t[k:n], w[k:n], q[k:n])
    return (np.concatenate([before.t_s, after.t_s]),
            np.concatenate([before.values["bit_speed"], after.values["bit_speed"]]), full)  # fmt: skip


# --- a many-section field string ----------------------------------------------------------

SECTIONS = [
    {"label": "dp", "length_m": 3000.0, "outer_diameter_m": 0.127,
     "inner_diameter_m": 0.1086, "element_length_m": 30.0, "extra_inertia_kg_m2": 78.0},
    {"label": "hwdp", "length_m": 140.0, "outer_diameter_m": 0.127,
     "inner_diameter_m": 0.0762, "n_elements": 7},
    {"label": "dc", "length_m": 180.0, "outer_diameter_m": 0.1651,
     "inner_diameter_m": 0.0714, "element_length_m": 9.0},
]  # fmt: skip
GEOMETRY = {
    "sections": SECTIONS,
    "drive_inertia_kg_m2": 930.0,
    "bit_inertia_kg_m2": 0.5,
    "bit": {"radius_m": 0.10795, "damping_nms_per_rad": 50.0},
    "drive_damping_nms_per_rad": 425.0,
    "damping": {"kind": "distributed", "wall_nms_per_rad_per_m": 0.01, "per_stiffness_s": 0.002},
}
FIELD_BODY = {"speed_rpm": 60, "wob_n": 80000, "duration_s": 10, "sample_hz": 10}

# --- field logs as wells write them -------------------------------------------------------


def field_log(path: Path) -> Path:
    """2 h at 1 Hz, no header: r/min, ft lbf, klbf, psi; three stands drilled with their
    connections; -999.25 rows, two repeated times, one row out of order."""
    lines = []
    for i in range(7200):
        on = (i % 2400) < 2000
        rpm = 130 + 20 * math.sin(2 * math.pi * i / 5) if on else 0.0
        tq = 14_000 + 4_000 * math.sin(2 * math.pi * i / 5) if on else 100.0
        spp = 3100.0 if on or (i % 2400) > 2300 else 20.0
        row = f"{i:.1f},{rpm:.2f},{tq:.1f},{255 if on else 90:.1f},{spp:.0f}"
        if 3000 <= i < 3020:
            row = f"{i:.1f},-999.25,-999.25,-999.25,{spp:.0f}"
        lines.append(row)
        if i in (100, 5000):
            lines.append(row)
    lines[10], lines[11] = lines[11], lines[10]
    path.write_text("\n".join(lines) + "\n")
    return path


FIELD_MAP = (
    "time=#1,top_speed=#2:rpm,surface_torque=#3:ft lbf,hook_load=#4:klbf,standpipe_pressure=#5:psi"
)


def write_las(path: Path, *, null: float = -999.25, rpm_unit: str = "RPM") -> dict[str, np.ndarray]:
    """A LAS 2.0 file written by lasio: 600 s at 1 Hz, ten rotary speeds lost to ``null``;
    the curves as written."""
    n = 600
    t = np.arange(n, dtype=float)
    rpm = 100 + 20 * np.sin(2 * np.pi * t / 8)
    tq = 9.5 + 2 * np.sin(2 * np.pi * t / 8)
    hook = np.full(n, 230.0)
    bit = 8000 + t * 0.01
    hole = bit + np.where(t < 300, 0.0, 30.0)
    spp = np.where(t < 500, 2800.0, 0.0)
    flow = np.where(t < 500, 650.0, 0.0)
    rpm_logged = rpm.copy()
    rpm_logged[100:110] = null
    las = lasio.LASFile()
    las.well.NULL.value = null
    las.well.WELL.value = "TEST-1"
    las.append_curve("TIME", t, unit="s", descr="elapsed time")
    for mnem, x, unit in (
        ("RPM", rpm_logged, rpm_unit), ("TQ", tq, "KFT.LBF"), ("HKLD", hook, "KLB"),
        ("BDEP", bit, "F"), ("HDEP", hole, "F"), ("SPP", spp, "PSI"), ("FLWI", flow, "GPM"),
    ):  # fmt: skip
        las.append_curve(mnem, x, unit=unit)
    with path.open("w") as f:
        las.write(f, version=2.0)
    return {"t": t, "rpm": rpm, "tq": tq, "hook": hook, "bit": bit, "hole": hole, "spp": spp,
            "flow": flow}  # fmt: skip


# --- an optimisation fanned out over the workers ------------------------------------------

# 8 x 4 = 32 cells kept in full (archives built on the workers), plus their robustness
# restarts and the bisection of 4 rows: a few seconds on two workers
FANNED_OPT = {"formation": "soft", "torque_nm": [3000, 3300, 3600, 3900, 4200, 4500, 4800, 5100],
              "wob_n": [93000, 79000, 65000, 58000], "duration_s": 150,
              "sample_hz": 10}  # fmt: skip
N_CELLS = 32


def stored_once(svc, jid: str) -> None:
    """Every cell of a :data:`FANNED_OPT` job stored once, with its run and its archive."""
    cells = svc.state.db.rows(
        "SELECT cell_index, count(*) AS n FROM optimisation_cells WHERE job_id = ?"
        " GROUP BY cell_index ORDER BY cell_index",
        [jid],
    )
    assert [c["cell_index"] for c in cells] == list(range(N_CELLS))
    assert all(c["n"] == 1 for c in cells)
    runs = svc.state.db.rows(
        "SELECT id, count(*) AS n FROM runs WHERE job_id = ? GROUP BY id", [jid]
    )
    assert sorted(r["id"] for r in runs) == sorted(run_id_for(jid, i) for i in range(N_CELLS))
    assert all(r["n"] == 1 for r in runs)
    files = {p.name for p in svc.settings.archive_dir.iterdir()}
    assert files == {f"run-{r['id']}.mcap" for r in runs}  # none missing, no orphan left


def run_until(svc, jid: str, condition: Callable[[], Any], timeout_s: float = 60.0) -> None:
    deadline = time.monotonic() + timeout_s
    while not condition():
        assert time.monotonic() < deadline, "the condition never came"
        svc.state.runner.step()
        time.sleep(0.005)


def control_of(svc, jid: str):
    return svc.state.executor._jobs.get(jid)  # the coordinator's live view of the job


def cancelled_cleanly(service, jid: str, *, within_s: float, quick_s: float) -> None:
    """Cancel a running fanned-out job: it ends within ``within_s`` cancelled, with no run
    and no archive (written chunks removed), and the pool's processes are free again at
    once (a quick job after it runs within ``quick_s``, not stuck behind chunks)."""
    cancelled_at = time.monotonic()
    assert service.client.delete(f"/v1/jobs/{jid}").json()["status"] == "cancelled"
    service.drain()  # the coordinator returned: no chunk of the job is left to wait for
    assert time.monotonic() - cancelled_at < within_s
    j = job(service, jid)
    assert j["status"] == "cancelled" and j["run_ids"] == []
    assert service.state.db.rows("SELECT id FROM runs WHERE job_id = ?", [jid]) == []
    archive = service.settings.archive_dir
    assert not archive.exists() or list(archive.iterdir()) == []
    quick = submit(service, "/v1/simulations", {"duration_s": 20, "sample_hz": 0})
    started = time.monotonic()
    service.drain()
    assert job(service, quick)["status"] == "succeeded" and time.monotonic() - started < quick_s


# --- hindcasts: the laboratory rig (simcore.studies.lab_rig), its top speed imposed ---------
HINDCAST_RIG = {
    "string": {"lumped": {"drive_inertia_kg_m2": 0.5, "bit_inertia_kg_m2": 0.1,
                          "stiffness_nm_per_rad": [10.0], "damping_nms_per_rad": [0.05],
                          "drive_damping_nms_per_rad": 0.1, "bit_radius_m": 0.02,
                          "bit_damping_nms_per_rad": 0.5}},
    "formation": {"name": "rig-replayed", "mu_c": 0.5, "mu_s": 0.8, "stribeck_gamma_s_per_rad": 0.9},
    "drive": {"kind": "imposed_speed", "speed_rad_s": 1.5},
    "wob_n": 500.0,
}  # fmt: skip


def hindcast_rig_csv(sample_hz: float = 1000.0) -> bytes:
    """A 1 kHz (or ``sample_hz``) log of 5-10 s of the rig run from rest at 1.5 rad/s, its top speed ramped to
    2.5 rad/s from 5 s: a hindcast with a 5 s warm-up (inputs held at their first values:
    1.5 rad/s, as the run had them) starts where the run was, and must follow it."""
    case = case_from_model(HINDCAST_RIG, 10.0)
    ramp = Schedule((5.0, 10.0), (1.5, 2.5), "drive.speed_rad_s")
    run = simulate(replace(case, drive=ImposedSpeedDrive(speed_rad_s=1.5, schedule=ramp)),
                   output=OutputOptions(sample_hz=sample_hz))  # fmt: skip
    m = measured_from_result(run).window(5.0, 10.0)
    out = io.StringIO()
    table = np.column_stack([m.t_s, m.top_speed_rad_s, m.bit_speed_rad_s, m.bit_torque_nm,
                             np.full(len(m.t_s), 500.0)])  # fmt: skip
    np.savetxt(out, table, delimiter=",", header="t,top,bit,tob,wob", comments="", fmt="%.9g")
    return out.getvalue().encode()


HINDCAST_LOG_MAP = ["time=t:s", "top_speed=top:rad/s", "bit_speed=bit:rad/s", "bit_torque=tob:N.m",
           "wob=wob:N"]  # fmt: skip


# a model of the UFRJ rig as a calibration through the hindcast route fitted it
UFRJ_HINDCAST_MODEL = {
    "string": {"lumped": {"drive_inertia_kg_m2": 0.03, "bit_inertia_kg_m2": 0.00428,
                          "stiffness_nm_per_rad": [0.336], "damping_nms_per_rad": [0.206],
                          "drive_damping_nms_per_rad": 0.0, "bit_radius_m": 0.05,
                          "bit_damping_nms_per_rad": 0.0}},
    "formation": {"name": "ufrj", "mu_s": 0.0913, "mu_c": 0.0453,
                  "curve": {"kind": "generalised_stribeck", "stribeck_speed_rad_s": 8.91,
                            "shape_exponent": 5.18}},
    "drive": {"kind": "imposed_speed", "speed_rad_s": 8.5},
    "wob_n": 552.0,
}  # fmt: skip
