"""``stickslip measure`` through the installed console script, on files it did not write."""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import numpy as np
import pytest
import scipy.io

from tests.service.helpers import FIELD_MAP, field_log, stickslip

PERIOD, STUCK, PEAK_RPM = 2.0, 0.5, 90.0


@pytest.fixture
def rig_csv(tmp_path: Path) -> Path:
    """30 s at 500 Hz: the bit stuck 0.5 s, then a half sine of 90 r/min, every 2 s; the
    surface torque oscillates with the same period (kft lbf)."""
    t = np.arange(15_001) / 500.0
    ph = np.mod(t, PERIOD)
    rpm = np.where(ph < STUCK, 0.0, PEAK_RPM * np.sin(np.pi * (ph - STUCK) / (PERIOD - STUCK)))
    tq = 9.0 + np.sin(2 * np.pi * t / PERIOD)
    path = tmp_path / "rig.csv"
    lines = ["Time,Bit RPM,Surface Torque"] + [
        f"{a:.4f},{b:.6f},{c:.6f}" for a, b, c in zip(t, rpm, tq, strict=True)
    ]
    path.write_text("\n".join(lines) + "\n")
    return path


def test_measure_json_by_hand(rig_csv: Path) -> None:
    out = stickslip(
        "measure", str(rig_csv), "--map", "bit_speed=Bit RPM:rpm,surface_torque=Surface Torque:kft lbf",
        "--map", "time=Time:s", "--window", "10:", "--stick-threshold-rpm", "2", "--json",
    )  # fmt: skip
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert data["window_s"] == [10.0, 30.0] and data["signals"] == ["bit_speed", "surface_torque"]
    bit = data["bit"]
    slip = PERIOD - STUCK
    stuck = STUCK + 2 * slip / math.pi * math.asin(2.0 / PEAK_RPM)
    assert bit["regime"] == "stick_slip"
    assert bit["stick_fraction"] == pytest.approx(stuck / PERIOD, rel=1e-4)
    assert bit["period_s"] == pytest.approx(PERIOD, rel=1e-6)
    assert bit["stick_threshold_rad_s"] == pytest.approx(2.0 * 2 * math.pi / 60)
    assert bit["bit_speed_max_rad_s"] == pytest.approx(PEAK_RPM * 2 * math.pi / 60, rel=1e-6)
    assert data["oscillation_period_s"] == pytest.approx(PERIOD, rel=1e-4)
    kft_lbf = 1000 * 0.3048 * 0.45359237 * 9.80665
    assert data["levels"]["surface_torque_nm"]["max"] == pytest.approx(10.0 * kft_lbf, rel=1e-6)


def test_measure_surface_only_mat(tmp_path: Path) -> None:
    t = np.arange(4000) / 100.0
    path = tmp_path / "surface.mat"
    scipy.io.savemat(
        path, {"t": t, "tq": 5.0 + np.sin(2 * np.pi * t / 4.0), "rpm": np.full(len(t), 60.0)}
    )
    out = stickslip(
        "measure", str(path), "--map", "time=t,surface_torque=tq:kN m,top_speed=rpm:rpm"
    )
    assert out.returncode == 0, out.stderr
    assert "no bit speed" in out.stdout and "top_speed" in out.stdout


def test_measure_errors_name_the_column_and_exit_2(rig_csv: Path) -> None:
    out = stickslip("measure", str(rig_csv), "--map", "time=Time,bit_speed=Bit_RPM:rpm")
    assert out.returncode == 2
    assert "map.bit_speed = 'Bit_RPM'" in out.stderr and "'Bit RPM'" in out.stderr
    out = stickslip(
        "measure", str(rig_csv), "--map", "time=Time,bit_speed=Bit RPM:rpm", "--window", "50:60"
    )
    assert out.returncode == 2 and "window" in out.stderr


def test_measure_the_real_ufrj_record_reads_every_row() -> None:
    """The UFRJ rig record (Real et al. 2018, J. Petrol. Sci. Eng. 170; tests/real_data.py):
    29,500 rows at 1 kHz, nothing missing, repeated, reordered or lost."""
    from tests.real_data import UFRJ_MAP, ufrj_rig_csv

    out = stickslip("measure", str(ufrj_rig_csv()), "--map", UFRJ_MAP, "--json")
    assert out.returncode == 0, out.stderr
    q = json.loads(out.stdout)["quality"]
    assert q["rows_read"] == 29_500 and q["rows_without_time"] == 0
    assert q["missing"] == {"bit_speed": 0, "top_speed": 0, "bit_torque": 0, "wob": 0}
    assert q["repeated_timestamps"] == 0 and q["out_of_order"] == 0 and q["gaps"] == 0
    assert q["sample_hz"] == pytest.approx(1000.0, rel=1e-6)


def test_measure_a_field_log_per_activity(tmp_path: Path) -> None:
    path = field_log(tmp_path / "well.csv")
    out = stickslip("measure", str(path), "--map", FIELD_MAP, "--no-header", "--json")
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    q = data["quality"]
    assert q["rows_read"] == 7202 and q["repeated_timestamps"] == 2 and q["out_of_order"] == 1
    assert q["missing"]["top_speed"] == 20 and q["missing"]["standpipe_pressure"] == 0
    assert data["activity_basis"] == {
        "rotating": "top_speed", "on_bottom": None, "circulating": "standpipe_pressure"
    }  # fmt: skip
    kinds = [(a["kind"], a["start_s"], a["end_s"]) for a in data["activities"]]
    assert kinds == [
        ("rotating", 0.0, 2000.0), ("not_rotating", 2000.0, 2301.0),
        ("circulating", 2301.0, 2400.0), ("rotating", 2400.0, 3000.0),
        ("no_data", 3000.0, 3020.0), ("rotating", 3020.0, 4400.0),
        ("not_rotating", 4400.0, 4701.0), ("circulating", 4701.0, 4800.0),
        ("rotating", 4800.0, 6800.0), ("not_rotating", 6800.0, 7101.0),
        ("circulating", 7101.0, 7199.0),
    ]  # fmt: skip
    rotating = [a for a in data["activities"] if a["kind"] == "rotating"]
    assert all(a["figures"]["levels"]["top_speed_rad_s"]["min"] > 0 for a in rotating)
    # the torque index at 1 Hz of a 5 s swing of +-4000 ft lbf about 14000: over a window of
    # 11 samples, the samples' max - min is 2 sin(72 deg) x 4000; the mean is 14000 but for
    # one sample beyond two whole periods (at most 4000 sin(72 deg) / 11)
    swing = 2 * 4000 * math.sin(math.radians(72))
    bound = 4000 * math.sin(math.radians(72)) / 11 / 14_000
    assert rotating[0]["torque_index_mean"] == pytest.approx(swing / 14_000, rel=bound)
    text = stickslip("measure", str(path), "--map", FIELD_MAP, "--no-header")
    assert text.returncode == 0, text.stderr
    assert re.search(r"\n  rotating +4 intervals +99.7 min +83.1 %\n", text.stdout)
    assert "figures over         3020 .. 7199 s (the longest stretch" in text.stdout
    assert "repeated times       2 (first value kept); out of order 1 (sorted)" in text.stdout
    assert text.stdout.count("\n  0:") + text.stdout.count("\n  1:") >= 4  # one line each


def test_measure_archive_of_a_log_carries_activity_and_severity(tmp_path: Path) -> None:
    from mcap.reader import make_reader

    path = field_log(tmp_path / "well.csv")
    out = stickslip(
        "measure",
        str(path),
        "--map",
        FIELD_MAP,
        "--no-header",
        "--archive",
        str(tmp_path),
        "--json",
    )
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    rig = []
    with open(data["archive"], "rb") as f:
        for _, _channel, message in make_reader(f).iter_messages(topics=["/rig"]):
            rig.append((message.log_time, json.loads(message.data)))
    assert len(rig) == 7200
    t0 = rig[0][0]
    at = {round((ns - t0) / 1e9): m for ns, m in rig}
    assert at[1000]["activity"] == "rotating" and at[2100]["activity"] == "not_rotating"
    assert at[3010]["activity"] == "no_data" and at[3010]["torque_index"] is None
    assert at[1000]["torque_index"] == pytest.approx(
        data["activities"][0]["torque_index_mean"], rel=1e-3
    )
    layout = json.loads(Path(data["layout"]).read_text())
    paths = json.dumps(layout["configById"])
    assert "/rig.torque_index" in paths and "/rig.activity" in paths


def test_measure_of_a_stored_runs_archive_agrees_with_its_stored_figures(
    service, tmp_path: Path
) -> None:
    # 13 kN m at 97 kN from rest: stuck, one slip at ~5 s, then smooth; the run's figures are
    # those of its settled window (20..40 s), not of the whole record with its start-up
    body = {"torque_nm": 13000, "wob_n": 97000, "duration_s": 40, "sample_hz": 50}
    jid = service.client.post("/v1/simulations", json=body).json()["id"]
    service.drain()
    (run_id,) = service.client.get(f"/v1/jobs/{jid}").json()["run_ids"]
    stored = service.client.get(f"/v1/runs/{run_id}").json()
    path = tmp_path / f"run-{run_id}.mcap"
    path.write_bytes(service.client.get(f"/v1/runs/{run_id}/mcap").content)
    got = stickslip("measure", str(path), "--json")
    assert got.returncode == 0, got.stderr
    out = json.loads(got.stdout)
    assert out["window_s"] == pytest.approx(stored["settled_window_s"], abs=0.03)
    bit = out["bit"]
    assert bit["regime"] == stored["regime"] == "smooth"
    assert bit["stick_fraction"] == pytest.approx(stored["stick_fraction"], abs=1e-9)
    assert bit["ssi"] == pytest.approx(stored["ssi"], rel=0.02)
    assert bit["bit_speed_mean_rad_s"] == pytest.approx(stored["bit_speed_mean_rad_s"], rel=1e-3)
    assert out["stick_threshold_rad_s"] == pytest.approx(stored["stick_threshold_rad_s"])
    # the whole record (--window 0:) is another answer: the start-up's stuck bit is in it
    whole = json.loads(stickslip("measure", str(path), "--json", "--window", "0:").stdout)
    assert whole["bit"]["ssi"] > 2 * stored["ssi"]
    text = stickslip("measure", str(path)).stdout
    assert "the run archive's settled window" in text
