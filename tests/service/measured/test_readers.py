"""Every reader on files written by others' tools (DuckDB, scipy, the mcap writer, a hand-
written oilfield CSV) and by ours (the run archive), and errors that name the problem."""

from __future__ import annotations

import json
import math
from pathlib import Path

import duckdb
import numpy as np
import pytest
import scipy.io
from mcap.writer import Writer

from service.archive import write_run_archive
from service.measured import default_map, parse_map, read_measured
from simcore import OutputOptions, simulate
from simcore.errors import ParameterError
from tests.helpers import base_case

RPM = 2 * math.pi / 60
KFT_LBF = 1000 * 0.3048 * 0.45359237 * 9.80665
KLBF = 1000 * 0.45359237 * 9.80665
EPOCH_NS = 1_767_225_600_000_000_000


@pytest.fixture
def oilfield_csv(tmp_path: Path) -> Path:
    """A rig log as a spreadsheet exports it: a header, r/min, kft lbf, klbf, ms."""
    path = tmp_path / "rig.csv"
    rows = ["Time_ms,Surface RPM,Bit_Speed,TQ,WOB"]
    rows += [f"{i * 10},{120 + i},{100 + 2 * i},{12.5 + i / 10},{25 + i}" for i in range(50)]
    path.write_text("\n".join(rows) + "\n")
    return path


def test_csv_with_a_header_in_oilfield_units(oilfield_csv: Path) -> None:
    m = parse_map(
        ["time=Time_ms:ms", "top_speed=Surface RPM:rpm,bit_speed=Bit_Speed:r/min",
         "surface_torque=TQ:kft lbf", "wob=WOB:klbf"]
    )  # fmt: skip
    s = read_measured(oilfield_csv, m)
    i = np.arange(50)
    assert np.allclose(s.t_s, i * 0.010, rtol=0, atol=1e-15)
    assert np.allclose(s.top_speed_rad_s, (120 + i) * RPM, rtol=1e-14)
    assert np.allclose(s.bit_speed_rad_s, (100 + 2 * i) * RPM, rtol=1e-14)
    assert np.allclose(s.surface_torque_nm, (12.5 + i / 10) * KFT_LBF, rtol=1e-14)
    assert np.allclose(s.wob_n, (25 + i) * KLBF, rtol=1e-14)
    assert s.bit_torque_nm is None and s.source == "rig.csv"


def test_headerless_csv_by_column_number_and_a_sample_rate(tmp_path: Path) -> None:
    path = tmp_path / "daq.csv"
    path.write_text("".join(f"{5 + i * 0.5},{1000 + i}\n" for i in range(20)))
    s = read_measured(
        path, parse_map(["bit_speed=#1:rad/s,bit_torque=#2:N m"], sample_hz=1000.0), header=False
    )
    assert len(s.t_s) == 20  # no row taken for a header
    assert s.t_s[-1] == pytest.approx(19e-3)
    assert s.bit_speed_rad_s[0] == 5.0 and s.bit_torque_nm[-1] == 1019.0


def test_parquet_written_by_duckdb(tmp_path: Path) -> None:
    path = tmp_path / "log.parquet"
    duckdb.sql(
        "SELECT i / 100.0 AS t, 50.0 + i AS rpm, 3.0 * i AS torque_knm FROM range(200) r(i)"
    ).write_parquet(str(path))
    s = read_measured(path, parse_map(["time=t,top_speed=rpm:rpm,surface_torque=torque_knm:kN m"]))
    assert len(s.t_s) == 200 and s.t_s[1] == pytest.approx(0.01)
    assert s.top_speed_rad_s[10] == pytest.approx(60.0 * RPM)
    assert s.surface_torque_nm[10] == pytest.approx(30_000.0)


def test_mat_written_by_scipy(tmp_path: Path) -> None:
    path = tmp_path / "rig.mat"
    t = np.arange(100) / 1000.0
    data = np.column_stack([np.sin(t), np.cos(t), t * 2])
    scipy.io.savemat(path, {"time": t, "data": data, "rig": {"wob_kN": np.full(100, 1.5)}})
    s = read_measured(
        path, parse_map(["time=time:s,bit_speed=data#2:rad/s,top_speed=#1:rpm,wob=rig.wob_kN:kN"])
    )
    assert np.allclose(s.t_s, t) and np.allclose(s.bit_speed_rad_s, np.cos(t))
    assert np.allclose(s.top_speed_rad_s, np.sin(t) * RPM)
    assert np.allclose(s.wob_n, 1500.0)
    with pytest.raises(ParameterError, match=r"map.bit_speed = 'data' .*data#N"):
        read_measured(path, parse_map(["time=time,bit_speed=data:rad/s"]))
    with pytest.raises(ParameterError, match=r"'nope' .*a variable of rig.mat.*'time'"):
        read_measured(path, parse_map(["time=time,bit_speed=nope:rad/s"]))


def test_mcap_written_by_our_archive_writer(tmp_path: Path) -> None:
    r = simulate(base_case(10_000.0, duration_s=20.0), output=OutputOptions(sample_hz=50.0))
    path = tmp_path / "run-1.mcap"
    path.write_bytes(write_run_archive(r, run_id="1", epoch_ns=EPOCH_NS, options=None))  # type: ignore[arg-type]
    entries = default_map(path)
    assert entries is not None
    s = read_measured(path, parse_map(entries))
    series = r.series
    assert series is not None
    assert np.allclose(s.t_s, series.t_s, rtol=0, atol=1e-9)
    # the archive keeps 7 significant digits
    # archive format 3 keeps 1e-3 rad/s and 0.1 N m: half a step
    assert np.allclose(s.bit_speed_rad_s, series.speed_rad_s[:, -1], rtol=0, atol=5e-4 + 1e-9)
    assert np.allclose(s.top_speed_rad_s, series.speed_rad_s[:, 0], rtol=0, atol=5e-4 + 1e-9)
    assert np.allclose(s.surface_torque_nm, series.drive_torque_nm, rtol=0, atol=0.05 + 1e-6)
    assert np.allclose(s.bit_torque_nm, series.link_torque_nm[:, -1], rtol=0, atol=0.05 + 1e-6)


def test_mcap_json_channels_written_by_the_mcap_library(tmp_path: Path) -> None:
    """Another logger's file: two JSON topics at different rates, a nested field."""
    path = tmp_path / "other.mcap"
    with path.open("wb") as f:
        w = Writer(f)
        w.start()
        schema = w.register_schema("rig.State", "jsonschema", b"{}")
        fast = w.register_channel("/rig/bit", "json", schema)
        slow = w.register_channel("/rig/top", "json", schema)
        for i in range(1001):  # 1 kHz for 1 s
            ns = EPOCH_NS + i * 1_000_000
            w.add_message(fast, ns, json.dumps({"omega": {"rpm": 60.0 + i * 0.01}}).encode(), ns)
            if i % 10 == 0:  # 100 Hz
                w.add_message(slow, ns, json.dumps({"torque_knm": 2.0 + i * 0.001}).encode(), ns)
        w.finish()
    s = read_measured(
        path,
        parse_map(["bit_speed=/rig/bit.omega.rpm:rpm,surface_torque=/rig/top.torque_knm:kN m"]),
    )
    assert len(s.t_s) == 1001 and s.t_s[0] == 0.0 and s.t_s[-1] == pytest.approx(1.0)
    assert s.bit_speed_rad_s[500] == pytest.approx(65.0 * RPM)
    # the 100 Hz topic is interpolated onto the 1 kHz base: linear data, so exactly
    assert s.surface_torque_nm[505] == pytest.approx((2.0 + 0.505) * 1000.0)
    with pytest.raises(ParameterError, match=r"'/rig/nope.x' .*a topic of other.mcap.*'/rig/bit'"):
        read_measured(path, parse_map(["bit_speed=/rig/nope.x:rpm"]))
    with pytest.raises(ParameterError, match=r"'/rig/bit.rpm' .*numeric field.*\['omega'\]"):
        read_measured(path, parse_map(["bit_speed=/rig/bit.rpm:rpm"]))


@pytest.mark.parametrize(
    ("entries", "match"),
    [
        (
            ["time=Time_ms:ms,bit_speed=Bit_Speeed:rpm"],
            r"map.bit_speed = 'Bit_Speeed' .*a column of rig.csv: one of \['Time_ms'",
        ),
        (["time=Time_ms:ms,bit_speed=#9:rpm"], r"map.bit_speed = '#9' .*\[1, 5\] of rig.csv"),
        (
            ["time=Time_ms:ms,bit_speed=Bit_Speed:furlong/s"],
            r"map.bit_speed.unit = 'furlong/s' .*angular_speed",
        ),
        (["time=Time_ms:ms,wob=WOB:kN m"], r"map.wob.unit = 'kN m' .*a force unit"),
        (["time=Time_ms:ms,wob=WOB"], r"map.wob.unit .*a unit after the column"),
        (["bit_speed=Bit_Speed:rpm"], r"map.time .*a time column"),
        (["time=Time_ms:ms,spin=Bit_Speed:rpm"], r"map = 'spin' .*one of \['bit_speed'"),
    ],
)
def test_bad_maps_name_the_column_or_unit(
    oilfield_csv: Path, entries: list[str], match: str
) -> None:
    with pytest.raises(ParameterError, match=match):
        read_measured(oilfield_csv, parse_map(entries))


def test_bad_files_are_named(tmp_path: Path) -> None:
    m = parse_map(["time=t,bit_speed=w:rpm"])
    with pytest.raises(ParameterError, match=r"file = '.*missing.csv' .*an existing"):
        read_measured(tmp_path / "missing.csv", m)
    with pytest.raises(ParameterError, match=r"file = '.*log.xlsx' .*one of the types"):
        (tmp_path / "log.xlsx").write_bytes(b"PK")
        read_measured(tmp_path / "log.xlsx", m)
    for name, kind in (("bad.parquet", "Parquet"), ("bad.mat", "MATLAB"), ("bad.mcap", "MCAP")):
        (tmp_path / name).write_bytes(b"not this format at all")
        with pytest.raises(ParameterError, match=rf"file = '.*{name}' .*a readable {kind}"):
            read_measured(
                tmp_path / name,
                parse_map(["bit_speed=/rig/bit.w:rpm"]) if name.endswith(".mcap") else m,
            )
    text = tmp_path / "text.csv"
    text.write_text("t,w\n0,fast\n1,slow\n")
    with pytest.raises(
        ParameterError,
        match=r"map.bit_speed = 'w' .*numeric column of text.csv: line 2, column 2 \(w\) holds 'fast'",
    ):
        read_measured(text, m)
    # an empty cell is a missing value: one MeasuredSeries cannot hold it (read_log can)
    gap = tmp_path / "gap.csv"
    gap.write_text("t,w\n0,1\n1,\n2,3\n")
    with pytest.raises(
        ParameterError, match=r"bit_speed in gap.csv = '1 missing values' .*t = 1 s"
    ):
        read_measured(gap, m)
