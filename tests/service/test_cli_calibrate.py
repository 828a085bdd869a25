"""``stickslip calibrate`` on a CSV a rig would write (r/min, N m), then the fitted model
run by ``stickslip simulate --model`` as printed."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from service.cli import main
from simcore.studies.lab_rig import TRUE, measure, rig_case
from simcore.units import rad_s_to_rpm
from tests.service.helpers import stickslip

MAP = "time=time:s,top_speed=top_rpm:rpm,surface_torque=tq:N.m,bit_speed=bit_rpm:rpm,bit_torque=tob:N.m"
GUESS = json.dumps({"kind": "lumped",
    "drive_inertia_kg_m2": 0.5, "bit_inertia_kg_m2": 0.1, "stiffness_nm_per_rad": [8.0],
    "damping_nms_per_rad": [0.05], "drive_damping_nms_per_rad": 0.1, "bit_radius_m": 0.02,
    "bit_damping_nms_per_rad": 0.5})  # fmt: skip
TEMPLATE = ["--string", GUESS, "--formation", '{"name": "rig", "mu_c": 0.6, "mu_s": 0.65}',
            "--speed-rad-s", "1.5", "--kp", "0.8", "--ki", "1.5", "--torque-limit-nm", "12",
            "--wob-n", "500"]  # fmt: skip


def write_csv(path: Path) -> Path:
    m = measure(rig_case(), (0.0, 10.0))
    rpm = rad_s_to_rpm
    table = np.column_stack([m.t_s, rpm(m.top_speed_rad_s), m.surface_torque_nm,
                             rpm(m.bit_speed_rad_s), m.bit_torque_nm])  # fmt: skip
    np.savetxt(path, table, delimiter=",", header="time,top_rpm,tq,bit_rpm,tob", comments="")
    return path


def test_calibrate_a_csv_in_two_processes_and_simulate_the_fitted_model(tmp_path: Path) -> None:
    csv = write_csv(tmp_path / "rig.csv")
    out = stickslip("calibrate", str(csv), "--map", MAP, "--window", "6:10",
                    "--fit", "mu_s,mu_c,stiffness,ki", *TEMPLATE, "--popsize", "6",
                    "--maxiter", "8", "--local-nfev", "10", "--workers", "2",
                    "--archive", str(tmp_path / "runs"), "--json")  # fmt: skip
    assert out.returncode == 0, out.stderr
    cal = json.loads(out.stdout)
    for name, row in cal["fitted"].items():
        assert row["value"] == pytest.approx(TRUE[name], rel=0.05), name
    assert sorted(p.name for p in (tmp_path / "runs").iterdir()) == [
        "run-calibrated-rig.mcap", "run-measured-rig.mcap"]  # fmt: skip
    sim = stickslip("simulate", "--model", json.dumps(cal["model"]), "--duration", "10",
                    "--sample-hz", "1000", "--json")  # fmt: skip
    assert sim.returncode == 0, sim.stderr
    run = json.loads(sim.stdout)
    measured = cal["comparison"]["measured"]
    assert run["period_s"] == pytest.approx(measured["period_s"], rel=0.05)  # the run's own figures
    assert run["drive"]["ki_nm_per_rad"] == cal["fitted"]["ki"]["value"]


@pytest.mark.parametrize(
    ("extra", "field"),
    [
        (["--fit", "mu_q"], "fit"),
        (["--fit", "mu_s", "--bounds", "mu_s=0.9"], "bounds"),
        (["--fit", "mu_s", "--workers", "0"], "workers"),
        (["--fit", "mu_s", "--model", "{}", "--wob-n", "3"], "wob"),
        (["--fit", "bristle_stiffness"], "fit"),  # the default law has no bristles
    ],
)
def test_bad_options_are_refused_naming_the_field(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], extra: list[str], field: str
) -> None:
    csv = write_csv(tmp_path / "rig.csv")
    code = main(["calibrate", str(csv), "--map", MAP, "--window", "6:10", *extra])
    assert code == 2
    assert f"error: {field}" in capsys.readouterr().err


def test_calibrate_with_the_lugre_law_fits_the_bristles_from_a_first_guess(tmp_path: Path) -> None:
    """The template has no bristles: the result says where they started, holds the fitted
    ones in its model and names the law the model is to be run with."""
    csv = write_csv(tmp_path / "rig.csv")
    out = stickslip("calibrate", str(csv), "--map", MAP, "--window", "6:10", *TEMPLATE,
                    "--fit", "bristle_stiffness", "--friction-law", "lugre", "--popsize", "2",
                    "--maxiter", "1", "--local-nfev", "0", "--json")  # fmt: skip
    assert out.returncode == 0, out.stderr
    cal = json.loads(out.stdout)
    assert cal["friction_law"] == "lugre"
    assert cal["notes"][0].startswith("bristles: none on the template's formation")
    row = cal["fitted"]["bristle_stiffness"]
    lo, hi = row["bounds"]
    assert (lo, hi) == pytest.approx((0.65 / 0.1, 0.65 / 1e-4))  # presliding 0.1 .. 1e-4 rad
    assert lo <= row["value"] <= hi
    assert cal["model"]["formation"]["bristles"]["stiffness_per_rad"] == row["value"]


def test_an_unknown_friction_law_is_exit_2_naming_the_option(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    csv = write_csv(tmp_path / "rig.csv")
    with pytest.raises(SystemExit) as out:
        main(["calibrate", str(csv), "--map", MAP, "--fit", "mu_s", "--friction-law", "stribeck"])
    assert out.value.code == 2
    err = capsys.readouterr().err
    assert "--friction-law" in err and "lugre" in err  # the choices, from the law table


def test_calibrate_with_windows_prints_their_std(tmp_path: Path, capsys) -> None:
    csv = write_csv(tmp_path / "rig.csv")
    code = main(["calibrate", str(csv), "--map", MAP, "--window", "4:10", "--fit",
                 "mu_s,mu_c,ki", *TEMPLATE, "--windows", "3"])  # fmt: skip
    assert code == 0
    text = capsys.readouterr().out
    rows = [line for line in text.splitlines() if line.startswith(("mu_s", "mu_c", "ki"))]
    assert len(rows) == 3 and all("(linear, windows +- " in r for r in rows), text
