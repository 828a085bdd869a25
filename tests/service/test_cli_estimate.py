"""``stickslip estimate`` end to end: a CSV of surface signals (a simulated rig's, with its
bit speed beside them), a model as JSON, text and --json output, and the MCAP archive read
back by the official reader."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest
from mcap.reader import make_reader

from service.cli import main
from simcore import OutputOptions, SimulationCase, simulate
from simcore.results.figures import measured_from_result
from simcore.spec.drive import MotorLineDrive
from simcore.spec.model_plain import model_to_dict
from tests.simcore.drive_cases import STRIBECK, WOB, rig


@pytest.fixture(scope="module")
def rig_csv(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, str]:
    case = SimulationCase(rig(), STRIBECK, MotorLineDrive(10.0, 3.0), WOB, 30.0)
    r = simulate(case, output=OutputOptions(sample_hz=100.0))
    m = measured_from_result(r).window(15.0, 30.0)
    path = tmp_path_factory.mktemp("est") / "rig.csv"
    rows = np.column_stack([m.t_s, m.top_speed_rad_s * 60 / (2 * np.pi), m.surface_torque_nm,
                            m.bit_speed_rad_s * 60 / (2 * np.pi)])  # fmt: skip
    np.savetxt(path, rows, delimiter=",", header="t,rpm,tq,bit_rpm", comments="")
    # the name as the API's name rule has it (the drive cases call it "two-inertia rig")
    return path, json.dumps(model_to_dict(case)).replace("two-inertia rig", "two-inertia-rig")


MAP = "time=t:s,top_speed=rpm:rpm,surface_torque=tq:N m,bit_speed=bit_rpm:rpm"


def test_json_is_si_and_compares_with_the_bit_speed(rig_csv, capsys, tmp_path) -> None:
    path, model = rig_csv
    assert main(["estimate", str(path), "--model", model, "--map", MAP, "--json",
                 "--archive", str(tmp_path)]) == 0  # fmt: skip
    out = json.loads(capsys.readouterr().out)
    assert out["method"] == "kalman"
    (cmp,) = out["comparisons"]
    assert cmp["signal"] == "bit_speed" and cmp["correlation"] >= 0.9
    stuck = out["figures"]["bit"]["stick_fraction"]
    assert abs(stuck - cmp["measured"]["bit"]["stick_fraction"]) <= 0.03
    with open(out["archive"], "rb") as fh:
        reader = make_reader(fh)
        topics = {ch.topic for ch in reader.get_summary().channels.values()}
        assert {"/estimate/surface", "/estimate/bit", "/estimate/measured"} <= topics
        bits = [json.loads(m.data) for _, ch, m in reader.iter_messages(topics=["/estimate/bit"])]
    # 100 Hz: shown in 20 ms bins (service/archive/display.py), 2 samples each
    assert len(bits) == (out["samples"] + 1) // 2
    assert all(b["bit_speed_lo_rpm"] <= b["bit_speed_rpm"] <= b["bit_speed_hi_rpm"] for b in bits)


def test_text_is_in_drillers_units(rig_csv, capsys) -> None:
    path, model = rig_csv
    assert main(["estimate", str(path), "--model", model, "--map", MAP]) == 0
    text = capsys.readouterr().out
    assert "r/min" in text and " N m" in text and "correlation" in text  # a rig: N m


def test_a_record_without_surface_torque_is_refused_by_name(rig_csv, capsys) -> None:
    path, model = rig_csv
    code = main(["estimate", str(path), "--model", model, "--map", "time=t:s,top_speed=rpm:rpm"])
    err = capsys.readouterr().err
    assert code == 2 and "surface_torque" in err and "Traceback" not in err


def test_a_motor_line_gives_the_surface_torque(rig_csv, capsys) -> None:
    path, model = rig_csv
    # the rig's own motor line: T = 10 (1 - w / 3) = (10/3) (3 - w)
    assert main(["estimate", str(path), "--model", model, "--json", "--map",
                 "time=t:s,top_speed=rpm:rpm,bit_speed=bit_rpm:rpm",
                 "--motor-line", f"{10 / 3}:3"]) == 0  # fmt: skip
    out = json.loads(capsys.readouterr().out)
    assert out["comparisons"][0]["correlation"] >= 0.9


def test_a_model_name_without_a_database_is_refused_by_name(rig_csv, capsys, tmp_path) -> None:
    path, _ = rig_csv
    code = main(["estimate", str(path), "--model", "rig", "--data-dir", str(tmp_path),
                 "--map", MAP])  # fmt: skip
    err = capsys.readouterr().err
    assert code == 2 and "model" in err and "stickslip.duckdb" in err and "Traceback" not in err


def test_the_static_capacity_reaches_the_estimator_in_either_unit(tmp_path, capsys) -> None:
    """On the UFRJ rig's record (every 5th sample: 200 Hz, 12-16 s; the surface torque from
    its NOTE's motor line) ``--static-torque-knm`` and ``--static-torque-nm`` give the same
    estimate, the one simcore makes with that ``static_torque_nm``; a capacity below the
    rig's torques rules out the stops the smoother rounded off, so it changes the estimate
    (the option is not ignored)."""
    from service.measured import parse_map, read_measured
    from simcore import Bit, DrillString
    from simcore.estimate import EstimateOptions, estimate
    from simcore.spec.model_plain import model_from_dict
    from tests.real_data import UFRJ_MAP, ufrj_rig_csv

    read = read_measured(str(ufrj_rig_csv()), parse_map([UFRJ_MAP]), header=None)
    path = tmp_path / "ufrj-200hz.csv"
    rows = np.column_stack([read.t_s, read.top_speed_rad_s, read.bit_speed_rad_s])[::5]
    np.savetxt(path, rows, delimiter=",", header="t,top,bit", comments="", fmt="%.9g")
    string = DrillString.from_lumped(
        drive_inertia_kg_m2=1e-3, bit_inertia_kg_m2=0.003, stiffness_nm_per_rad=[3.2],
        damping_nms_per_rad=[0.046], drive_damping_nms_per_rad=0.0,
        bit=Bit(radius_m=0.05, damping_nms_per_rad=0.0), name="ufrj-rig",
    )  # fmt: skip
    model = json.dumps(model_to_dict(SimulationCase(string, STRIBECK, MotorLineDrive(3.84, 18.3),
                                                    WOB, 4.0)))  # fmt: skip
    args = ["estimate", str(path), "--model", model, "--map",
            "time=t:s,top_speed=top:rad/s,bit_speed=bit:rad/s", "--motor-line", "0.21:18.3",
            "--window", "12:16", "--json"]  # fmt: skip

    def figures(*extra: str) -> dict:
        assert main([*args, *extra]) == 0
        return json.loads(capsys.readouterr().out)["figures"]

    in_knm = figures("--static-torque-knm", "1e-6")  # 1e-3 N m: below any torque of the rig
    assert figures("--static-torque-nm", "1e-3") == in_knm
    series = read_measured(path, parse_map(["time=t:s,top_speed=top:rad/s,bit_speed=bit:rad/s"]))
    series = series.window(12.0, 16.0)
    line = 0.21 * (18.3 - np.asarray(series.top_speed_rad_s))
    direct = estimate(model_from_dict(json.loads(model))[0],
                      dataclasses.replace(series, surface_torque_nm=line),
                      options=EstimateOptions(static_torque_nm=1e-3))  # fmt: skip
    assert direct.figures.bit is not None
    assert in_knm["bit"]["stick_fraction"] == pytest.approx(direct.figures.bit.stick_fraction)
    free = figures()  # without it a rounded stop ends where the smoothed speed leaves zero
    assert free["bit"]["stick_fraction"] > in_knm["bit"]["stick_fraction"] + 0.005


@pytest.mark.parametrize("option, value, field", [
    ("--static-torque-knm", "-2", "static_torque_knm"),
    ("--static-torque-knm", "nan", "static_torque_knm"),
    ("--static-torque-nm", "0", "static_torque_nm"),
    ("--static-torque-knm", "5000", "static_torque_knm"),  # over 1000 kN m
])  # fmt: skip
def test_a_bad_static_capacity_is_refused_naming_field_unit_and_bound(
    rig_csv, capsys, option: str, value: str, field: str
) -> None:
    path, model = rig_csv
    code = main(["estimate", str(path), "--model", model, "--map", MAP, option, value])
    assert code == 2
    err = capsys.readouterr().err
    unit = "kN m" if field.endswith("knm") else "N m"
    assert field in err and unit in err and "(0, " in err, err
