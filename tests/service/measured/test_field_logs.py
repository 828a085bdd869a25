"""Logs as they come from a well: no header, -999.25 rows, repeated and out-of-order times,
gaps, LAS files written by lasio (its NULL, its units). Every count in ``quality`` is
checked against what the file was built to hold."""

from __future__ import annotations

import math
from pathlib import Path

import duckdb
import numpy as np
import pytest
import scipy.io

from service.measured import parse_map, read_log, read_measured
from simcore.errors import ParameterError
from simcore.results.log_report import log_report
from tests.service.helpers import write_las

RPM = 2 * math.pi / 60
FT_LBF = 0.3048 * 0.45359237 * 9.80665
KLBF = 1000 * 0.45359237 * 9.80665
PSI = 0.45359237 * 9.80665 / 0.0254**2
GPM = 231 * 0.0254**3 / 60
NULL_ROWS = range(1000, 1040)  # the logger lost its rotary encoder for 40 s
REPEATED = (2300, 4100)  # the logger wrote these two rows twice


def surface_rows(n: int) -> list[list[str]]:
    """A 1 Hz surface log like a top drive's export: time [s], speed [r/min], torque
    [ft lbf], hook load [klbf]; drilling 20 min, a connection of 5 min, and again."""
    rows = []
    for i in range(n):
        on = (i % 1500) < 1200
        rpm = 120.0 + 10.0 * math.sin(2 * math.pi * i / 7) if on else 0.0
        tq = 12_000.0 + 3_000.0 * math.sin(2 * math.pi * i / 7) if on else 150.0
        hook = 260.0 if on else 95.0
        row = [f"{23000.5 + i:.1f}", f"{rpm:.2f}", f"{tq:.1f}", f"{hook:.1f}"]
        if i in NULL_ROWS:
            row[1] = row[2] = "-999.25"
        rows.append(row)
    return rows


@pytest.fixture
def headerless_csv(tmp_path: Path) -> Path:
    rows = surface_rows(5000)
    lines = []
    for i, row in enumerate(rows):
        lines.append(",".join(row))
        if i in REPEATED:
            lines.append(",".join(row))
    path = tmp_path / "well_1hz.csv"
    path.write_text("\n".join(lines) + "\n")
    return path


SURFACE_MAP = ["time=#1:s,top_speed=#2:rpm,surface_torque=#3:ft lbf,hook_load=#4:klbf"]


def test_headerless_1hz_csv_with_nulls_and_repeated_times(headerless_csv: Path) -> None:
    log = read_log(headerless_csv, parse_map(SURFACE_MAP), header=False)
    q = log.quality
    assert q.rows_read == 5002
    assert q.repeated_timestamps == 2 and q.out_of_order == 0 and q.gaps == 0
    assert q.missing == {"top_speed": 40, "surface_torque": 40, "hook_load": 0}
    assert q.sample_hz == pytest.approx(1.0, rel=1e-12)
    assert len(log.t_s) == 5000 and np.all(np.diff(log.t_s) > 0)
    speed = log.signal("top_speed")
    assert np.all(np.isnan(speed[1000:1040]))
    # no null taken as data: the slowest speed logged is at rest, not -104.6 rad/s
    assert np.nanmin(speed) == 0.0
    written = [float(r[2]) for r in surface_rows(5000) if r[2] != "-999.25"]
    assert np.nanmax(log.signal("surface_torque")) == pytest.approx(max(written) * FT_LBF)
    # detected without --no-header too (the first row is all numbers)
    assert read_log(headerless_csv, parse_map(SURFACE_MAP)).quality.rows_read == 5002


def test_the_nulls_are_the_users_to_change(tmp_path: Path) -> None:
    path = tmp_path / "log.csv"
    path.write_text("t,rpm\n0,10\n1,-999\n2,-999.25\n3,-1\n4,\n5,NaN\n6,N/A\n7,12\n")
    m = parse_map(["time=t,top_speed=rpm:rpm"])
    assert read_log(path, m).quality.missing == {"top_speed": 5}
    log = read_log(path, m, nulls=(-1.0,))
    assert log.quality.missing == {"top_speed": 4}  # -999 and -999.25 are data now
    assert log.signal("top_speed")[1] == pytest.approx(-999 * RPM)


def test_out_of_order_and_repeated_rows(tmp_path: Path) -> None:
    path = tmp_path / "shuffled.csv"
    # rows 3 and 2 swapped; time 4 written twice, the first time with a null speed
    path.write_text("t,rpm,tq\n0,10,1\n1,11,1\n3,13,1\n2,12,1\n4,-999.25,1\n4,14,9\n5,15,1\n")
    log = read_log(path, parse_map(["time=t,top_speed=rpm:rpm,surface_torque=tq:N m"]))
    assert log.quality.out_of_order == 1 and log.quality.repeated_timestamps == 1
    assert list(log.t_s) == [0, 1, 2, 3, 4, 5]
    # per signal, the first value of a repeated time that is not missing
    assert log.signal("top_speed") / RPM == pytest.approx([10, 11, 12, 13, 14, 15])
    assert list(log.signal("surface_torque")) == [1, 1, 1, 1, 1, 1]
    assert log.quality.missing == {"top_speed": 0, "surface_torque": 0}


def stick_slip_rpm(t: np.ndarray) -> np.ndarray:
    ph = np.mod(t, 2.0)
    return np.where(ph < 0.5, 0.0, 90.0 * np.sin(np.pi * (ph - 0.5) / 1.5))


def test_a_gap_is_kept_and_no_figure_reaches_across_it(tmp_path: Path) -> None:
    t = np.arange(0, 60, 0.01)
    keep = (t < 20) | (t >= 25.5)  # 5.5 s without a row
    path = tmp_path / "gap.csv"
    lines = ["t,w"] + [
        f"{a:.2f},{b:.5f}" for a, b in zip(t[keep], stick_slip_rpm(t[keep]), strict=True)
    ]
    path.write_text("\n".join(lines) + "\n")
    m = parse_map(["time=t,bit_speed=w:rpm"])
    log = read_log(path, m)
    q = log.quality
    assert q.gaps == 1 and q.longest_gap_s == pytest.approx(5.51, abs=1e-9)
    assert q.sample_hz == pytest.approx(100.0, rel=1e-9)
    pieces = log.pieces()
    assert [(p.t_s[0], p.t_s[-1]) for p in pieces] == [(0.0, 19.99), (25.5, 59.99)]
    with pytest.raises(ParameterError, match=r"1 gaps.*from t = 19.99 s to 25.5 s"):
        read_measured(path, m)
    report = log_report(log, stick_threshold_rad_s=2 * RPM)
    assert report.figures.window_s == (25.5, 59.99)  # the longest stretch, not across
    assert report.figures.bit.period_s == pytest.approx(2.0, rel=1e-3)
    kinds = [(a.activity.kind, a.activity.start_s, a.activity.end_s) for a in report.activities]
    assert ("no_data", 20.0, 25.5) in kinds


LAS_MAP = [
    "top_speed=RPM,surface_torque=TQ,hook_load=HKLD,bit_depth=BDEP,hole_depth=HDEP",
    "standpipe_pressure=SPP,flow_in=FLWI",
]


def test_las_by_mnemonic_with_its_units_and_null(tmp_path: Path) -> None:
    path = tmp_path / "well.las"
    x = write_las(path, null=-9999.0)
    log = read_log(path, parse_map(LAS_MAP))
    assert "NULL" in path.read_text()[:2000] and "-9999" in path.read_text()[:2000]
    q = log.quality
    assert q.rows_read == 600 and q.missing["top_speed"] == 10 and q.sample_hz == 1.0
    assert -9999.0 in q.nulls  # the file's own NULL, beside the default ones
    ok = np.isfinite(log.signal("top_speed"))
    assert np.count_nonzero(~ok) == 10 and not ok[100:110].any()
    assert log.signal("top_speed")[ok] == pytest.approx(x["rpm"][ok] * RPM, rel=1e-5)
    assert log.signal("surface_torque") == pytest.approx(x["tq"] * 1000 * FT_LBF, rel=1e-5)
    assert log.signal("hook_load") == pytest.approx(x["hook"] * KLBF, rel=1e-6)
    assert log.signal("bit_depth") == pytest.approx(x["bit"] * 0.3048, rel=1e-6)
    assert log.signal("standpipe_pressure") == pytest.approx(x["spp"] * PSI, rel=1e-6)
    assert log.signal("flow_in") == pytest.approx(x["flow"] * GPM, rel=1e-6)
    # a unit in the map wins over the file's (here a wrong one, to see it taken)
    over = read_log(path, parse_map(["top_speed=RPM:rad/s"]))
    assert np.nanmax(over.signal("top_speed")) == pytest.approx(120.0, rel=1e-3)


def test_las_activities_from_its_depths_and_pumps(tmp_path: Path) -> None:
    path = tmp_path / "well.las"
    write_las(path)
    report = log_report(read_log(path, parse_map(LAS_MAP)))
    got = [(a.activity.kind, a.activity.start_s, a.activity.end_s) for a in report.activities]
    assert got == [
        ("drilling", 0.0, 100.0),
        ("no_data", 100.0, 110.0),
        ("drilling", 110.0, 300.0),
        ("rotating_off_bottom", 300.0, 599.0),
    ]
    assert (
        report.basis.on_bottom == "bit_depth/hole_depth" and report.basis.circulating == "flow_in"
    )


def test_las_unknown_unit_is_refused_naming_it(tmp_path: Path) -> None:
    path = tmp_path / "odd.las"
    write_las(path, rpm_unit="RPMX")
    with pytest.raises(
        ParameterError, match=r"map.top_speed.unit = 'RPMX' .*angular_speed unit.*declares for RPM"
    ):
        read_log(path, parse_map(["top_speed=RPM"]))
    with pytest.raises(
        ParameterError, match=r"map.top_speed = 'ROP' .*mnemonic of odd.las.*TQ \[KFT.LBF\]"
    ):
        read_log(path, parse_map(["top_speed=ROP"]))


def test_a_csv_without_units_needs_them_in_the_map(tmp_path: Path) -> None:
    path = tmp_path / "plain.csv"
    path.write_text("t,rpm\n0,1\n1,2\n")
    with pytest.raises(
        ParameterError, match=r"map.top_speed.unit .*plain.csv declares none for rpm"
    ):
        read_log(path, parse_map(["time=t,top_speed=rpm"]))
    # a units row under the header, as rig exports write it, gives them
    path.write_text("Time,Rotary Speed,Torque\ns,rpm,kft.lbf\n0,60,10\n1,61,11\n")
    log = read_log(path, parse_map(["time=Time,top_speed=Rotary Speed,surface_torque=Torque"]))
    assert log.signal("top_speed")[0] == pytest.approx(60 * RPM)
    assert log.signal("surface_torque")[1] == pytest.approx(11_000 * FT_LBF)


def test_damaged_files_name_line_and_column(tmp_path: Path) -> None:
    m = parse_map(["time=#1:s,top_speed=#2:rpm"])
    short = tmp_path / "short.csv"
    short.write_text("0,1.5,2\n1,2,3\n2,3\n3,4,5\n")
    with pytest.raises(
        ParameterError, match=r"file short.csv, line 3 = '2 fields' .*3 fields like line 1"
    ):
        read_log(short, m)
    text = tmp_path / "text.csv"
    text.write_text("0,1.5\n1,2.5\n2,#ERR\n")
    with pytest.raises(ParameterError, match=r"line 3, column 2 \(column1\) holds '#ERR'") as e:
        read_log(text, m)
    assert "np." not in str(e.value) and "Traceback" not in str(e.value)
    # an infinite time names its row
    inf = tmp_path / "inf.csv"
    inf.write_text("0,1\ninf,2\n2,3\n")
    with pytest.raises(ParameterError, match=r"time\[row 2\] in inf.csv = inf"):
        read_log(inf, m)


def test_parquet_and_mat_nulls_are_missing(tmp_path: Path) -> None:
    pq = tmp_path / "log.parquet"
    duckdb.sql(
        "SELECT i::DOUBLE AS t, CASE WHEN i % 10 = 3 THEN NULL WHEN i % 10 = 4 THEN -999.25 "
        "ELSE 60.0 END AS rpm FROM range(100) r(i)"
    ).write_parquet(str(pq))
    log = read_log(pq, parse_map(["time=t,top_speed=rpm:rpm"]))
    assert log.quality.missing == {"top_speed": 20}
    mat = tmp_path / "log.mat"
    w = np.full(50, 5.0)
    w[[3, 7]] = np.nan
    w[9] = -999.0
    scipy.io.savemat(mat, {"t": np.arange(50.0), "w": w})
    assert read_log(mat, parse_map(["time=t,bit_speed=w:rad/s"])).quality.missing == {
        "bit_speed": 3
    }


def test_a_first_row_of_empty_cells_is_data_not_units(tmp_path: Path) -> None:
    path = tmp_path / "empty_first.csv"
    path.write_text("t,rpm\n,\n1,20\n2,30\n")
    log = read_log(path, parse_map(["time=t,top_speed=rpm:rpm"]))
    assert log.quality.rows_read == 3 and log.quality.rows_without_time == 1


def test_a_series_refusing_a_repeated_time_says_it_in_plain_numbers() -> None:
    from simcore.results.measured import MeasuredSeries

    with pytest.raises(
        ParameterError, match=r"time\[2\] = 23008.5 s .*> time\[1\] = 23008.5 s"
    ) as e:
        MeasuredSeries(t_s=np.array([23007.5, 23008.5, 23008.5]), top_speed_rad_s=np.ones(3))
    assert "np." not in str(e.value)
