"""``stickslip estimate`` end to end: a CSV of surface signals (a simulated rig's, with its
bit speed beside them), a model as JSON, text and --json output, and the MCAP archive read
back by the official reader."""

from __future__ import annotations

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
    assert len(bits) == out["samples"]
    assert all(b["bit_speed_lo_rpm"] <= b["bit_speed_rpm"] <= b["bit_speed_hi_rpm"] for b in bits)


def test_text_is_in_drillers_units(rig_csv, capsys) -> None:
    path, model = rig_csv
    assert main(["estimate", str(path), "--model", model, "--map", MAP]) == 0
    text = capsys.readouterr().out
    assert "r/min" in text and " N m" in text and "correlation" in text  # a rig: N m


def test_a_record_without_surface_torque_is_refused_by_name(rig_csv, capsys) -> None:
    path, model = rig_csv
    code = main(
        ["estimate", str(path), "--model", model, "--map", "time=t:s,top_speed=rpm:rpm"]
    )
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
