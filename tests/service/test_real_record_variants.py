"""The user path on records made from the UFRJ rig's, as other real files come: a slice
whose time starts at 12 s, a stopped rig, the record decimated to a field log's rate, LAS
with NULLs and a gap, another separator with a units row in rad/s.

The record: F.F. Real, D.M. Lobo, T.G. Ritto, F.A.N.C. Pinto, J. Petroleum Sci. Eng. 170
(2018) 755-762 (``../shared/data/ufrj-rig/``, read through ``tests/real_data.py``; the
variants are written to the test's temporary folder, never kept). The reference figures
are the 1 kHz record's own, as ``stickslip measure`` gives them, and NOTE.md's table.
"""

from __future__ import annotations

import json
import math
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from service.cli import main
from service.measured import parse_map, read_measured
from simcore.spec.model_plain import case_from_model
from simcore.studies.calibrate import CalibrationOptions, calibrate
from simcore.studies.calibrate_hindcast import angle_kept_clip, hindcast_case
from simcore.studies.calibrate_quality import assess
from simcore.units import rpm_to_rad_s
from tests.real_data import UFRJ_MAP, ufrj_rig_csv
from tests.validation.ufrj_calib import IMPOSED  # the record's template, its top speed imposed

HEADER = ("Time_Sample_175_complete,Top_Speed_Sample_175_complete,Bit_Speed_Sample_175_complete,"
          "Bit_Torque_Sample_175_complete,WOB_Sample_175_complete")  # fmt: skip
SHORT_MAP = "time=TIME,top_speed=RPMT,bit_speed=RPMB,bit_torque=TOB,wob=WOB"


@cache
def rows() -> np.ndarray:
    return np.loadtxt(ufrj_rig_csv(), delimiter=",", skiprows=1)


def part(a: float, b: float, hz: float = 1000.0) -> np.ndarray:
    d = rows()[:: int(round(1000.0 / hz))]
    return d[(d[:, 0] >= a - 1e-9) & (d[:, 0] <= b + 1e-9)]


def write_csv(path: Path, data: np.ndarray, header: str = HEADER, sep: str = ",") -> Path:
    body = "\n".join(sep.join(f"{v:.6f}" for v in r) for r in data)
    path.write_text(f"{header}\n{body}\n", encoding="utf-8")
    return path


def measure(capsys: pytest.CaptureFixture[str], path: Path, *extra: str) -> dict[str, Any]:
    code = main(["measure", str(path), "--json", *extra])
    out = capsys.readouterr()
    assert code == 0, out.err

    def no_nan(token: str) -> float:
        raise AssertionError(f"{token} in the JSON")

    return json.loads(out.out, parse_constant=no_nan)


def test_a_slice_that_starts_at_12_s_keeps_its_own_clock(capsys, tmp_path) -> None:  # noqa: ANN001
    """The window is in the file's own times (absolute): 12-20 s of a slice that starts at
    12 s is the record's 12-20 s, and a window before its start is refused by name."""
    path = write_csv(tmp_path / "from12.csv", part(12.0, 20.0, 100.0))
    sliced = measure(capsys, path, "--map", UFRJ_MAP, "--window", "12:20")
    whole = measure(capsys, write_csv(tmp_path / "all.csv", part(0.0, 29.5, 100.0)),
                    "--map", UFRJ_MAP, "--window", "12:20")  # fmt: skip
    assert sliced["window_s"] == whole["window_s"]
    assert sliced["bit"]["stick_fraction"] == whole["bit"]["stick_fraction"]
    assert main(["measure", str(path), "--map", UFRJ_MAP, "--window", "0:5"]) == 2
    err = capsys.readouterr().err
    assert "window" in err and "[12, 20]" in err and "Traceback" not in err


@pytest.mark.parametrize("hz", [100.0, 50.0, 10.0])
def test_a_field_logs_rate_keeps_the_default_stick_threshold(capsys, tmp_path, hz) -> None:  # noqa: ANN001
    """0.5-7.5 s decimated: the default threshold is derived from the noise, not from the
    motion between two samples (which grows as the rate falls). Before, it was 1.55 rad/s
    at 50 Hz (stick fraction 0.18 against 0.082 at 1 kHz) and 24 rad/s at 10 Hz, above
    the bit's mean speed: the turning bit read "stuck", stick fraction 1."""
    ref = measure(capsys, ufrj_rig_csv(), "--map", UFRJ_MAP, "--window", "0.5:7.5")
    low = measure(capsys, write_csv(tmp_path / f"d{hz:g}.csv", part(0.0, 29.5, hz)),
                  "--map", UFRJ_MAP, "--window", "0.5:7.5")  # fmt: skip
    assert low["stick_threshold_rad_s"] < 2.0 * ref["stick_threshold_rad_s"]
    assert low["bit"]["regime"] == "stick_slip"
    assert low["oscillation_period_s"] == pytest.approx(ref["oscillation_period_s"], rel=0.05)
    if hz >= 50.0:  # at 10 Hz a 30 ms stick falls between two samples
        assert low["bit"]["stick_fraction"] == pytest.approx(ref["bit"]["stick_fraction"],
                                                             abs=0.03)  # fmt: skip


def test_a_stopped_rig_has_no_severity_period_or_nan(capsys, tmp_path) -> None:  # noqa: ANN001
    """28.2-29.4 s (stopped) on its own: stuck, stick fraction 1, no period, no SSI (the
    readout's noise over its offset gave 2.09), and strict JSON."""
    out = measure(capsys, write_csv(tmp_path / "stuck.csv", part(28.2, 29.4)), "--map",
                  UFRJ_MAP, "--stick-threshold-rpm", "2")  # fmt: skip
    bit = out["bit"]
    assert bit["regime"] == "stuck" and bit["stick_fraction"] == 1.0
    assert bit["period_s"] is None and bit["ssi"] is None


def test_a_stopped_rig_is_assessed_without_its_noises_spectrum() -> None:
    """A still bit's readout has no spectrum or waveform worth a figure: the assessment
    has neither, so no z of 1e13 (the spectrum's spread was 1e-12 Hz with no cycles), no
    correlation with a still simulated bit (numpy's 0/0 warning) and a model that stays
    stuck too is not refused."""
    stuck = read_measured(ufrj_rig_csv(), parse_map([UFRJ_MAP])).window(28.2, 29.4)
    still = stuck.__class__(**{**stuck.__dict__, "bit_speed_rad_s": 0.0 * stuck.bit_speed_rad_s})
    q = assess(stuck, still, rpm_to_rad_s(2.0), waveform=True)  # as a hindcast: no warning
    assert not any(f.name.startswith(("spectrum", "waveform")) for f in q.figures)
    assert all(f.error_in_spread is None or abs(f.error_in_spread) < 1e3 for f in q.figures)
    assert q.figure("stick_fraction").simulated == 1.0
    assert not q.verdict.startswith("does not fit")  # its max: the readout's noise


def test_a_stopped_tops_noisy_speed_is_replayed_without_turning_it() -> None:
    """The stopped motor's readout swings -100..+50 r/min about zero; clipped at the
    imposed speed's lower bound it turned the top at 2.5 rad/s on average and wound the
    shaft by 3 rad in 1.2 s. With the angle kept it turns by no more than the readout's
    own largest excursion of angle (a few hundredths of a radian)."""
    stuck = read_measured(ufrj_rig_csv(), parse_map([UFRJ_MAP])).window(28.2, 29.4)
    case = hindcast_case(case_from_model(IMPOSED, 1.0), stuck, warmup_s=0.5)
    sched = case.drive.schedule
    angle = float(np.trapezoid(sched.values, sched.times_s))
    assert angle < 0.05


def test_the_angle_is_kept_through_a_clip() -> None:
    t = np.arange(0.0, 1.0, 0.01)
    # a third of the time below 0, the last sixth above it: the angle ahead is paid back
    w = 5.0 - 20.0 * np.sin(2 * np.pi * 3 * t)
    out = angle_kept_clip(t, w, 1e-3, 100.0)
    assert out.min() >= 1e-3
    assert np.all(np.cumsum(out) >= np.cumsum(w) - 1e-9)  # never behind the record
    assert np.sum(out) * 0.01 == pytest.approx(np.sum(w) * 0.01, abs=1e-6)
    assert np.array_equal(angle_kept_clip(t, w + 30.0, 1e-3, 100.0), w + 30.0)


def test_a_calibrated_model_runs_on_another_record(capsys, tmp_path) -> None:  # noqa: ANN001
    """A replayed calibration's model is the fit without the window's inputs: before, it
    carried the window's replayed WOB and speed (1400 points on 0.5-7.5 s at 1 kHz, over
    the 1000 a schedule may hold: `simulate --model` refused it) on the fit's own clock."""
    series = read_measured(write_csv(tmp_path / "d100.csv", part(0.5, 3.5, 100.0)),
                           parse_map([UFRJ_MAP]))  # fmt: skip
    cal = calibrate(case_from_model(IMPOSED, 1.0), series, fit=["mu_s", "mu_c"],
                    options=CalibrationOptions(replay_inputs=True, equations=("bit",),
                                               warmup_s=0.5))  # fmt: skip
    model = cal.to_dict()["model"]
    assert "wob_schedule" not in model and "schedule" not in model["drive"]
    assert model["wob_n"] == pytest.approx(float(np.mean(series.wob_n)))
    path = tmp_path / "model.json"
    path.write_text(json.dumps(model), encoding="utf-8")
    later = write_csv(tmp_path / "later.csv", part(20.0, 22.0, 100.0))
    code = main(["simulate", "--model", str(path), "--inputs", str(later), "--map", UFRJ_MAP,
                 "--warmup", "0.5", "--json"])  # fmt: skip
    out = capsys.readouterr()
    assert code == 0, out.err
    assert json.loads(out.out)["hindcast"]["replayed"] == ["wob", "top_speed"]


def test_a_short_log_that_turns_reads_as_turning(capsys, tmp_path) -> None:  # noqa: ANN001
    """20-29.5 s: turning but for 1.2 s stopped at its end, the top speed's readout
    flickering below 5 r/min in the slips; shorter than the 10 s an activity must last.
    Before, its short runs were relabelled in time order and it read 100 % not rotating."""
    out = measure(capsys, write_csv(tmp_path / "from20.csv", part(20.0, 29.5, 100.0)),
                  "--map", UFRJ_MAP, "--on-bottom-wob-kn", "0.1")  # fmt: skip
    assert [a["kind"] for a in out["activities"]] == ["drilling"]


def test_las_with_nulls_and_a_gap_and_a_semicolon_csv_in_rad_s(capsys, tmp_path) -> None:  # noqa: ANN001
    """The same 100 Hz data as LAS 2.0 (NULL -999.25, a null row, a 0.3 s gap) and as a
    `;` CSV with a units row in rad/s: the figures over 12.5-27.8 s are the CSV's."""
    d = part(0.0, 29.5, 100.0)
    ref = measure(capsys, write_csv(tmp_path / "ref.csv", d), "--map", UFRJ_MAP,
                  "--window", "12.5:27.8")  # fmt: skip
    las = np.delete(d, np.s_[1200:1230], axis=0)  # 12.0-12.3 s missing
    las[300, 1:] = -999.25
    lines = ["~Version", " VERS. 2.0 : CWLS LOG ASCII STANDARD - VERSION 2.0", " WRAP. NO : -",
             "~Well", " NULL. -999.25 : NULL VALUE", "~Curve", " TIME.s : time",
             " RPMT.rpm : top speed", " RPMB.rpm : bit speed", " TOB.N.m : torque on bit",
             " WOB.N : weight on bit", "~A", *(" ".join(f"{v:.6f}" for v in r) for r in las)]  # fmt: skip
    (tmp_path / "rig.las").write_text("\n".join(lines) + "\n", encoding="utf-8")
    from_las = measure(capsys, tmp_path / "rig.las", "--map", SHORT_MAP.replace("time=TIME,", ""),
                       "--window", "12.5:27.8")  # fmt: skip
    rad = d.copy()
    rad[:, 1:3] *= math.pi / 30.0
    semi = tmp_path / "semi.csv"
    write_csv(semi, rad, header="TIME;RPMT;RPMB;TOB;WOB\ns;rad/s;rad/s;N.m;N", sep=";")
    from_semi = measure(capsys, semi, "--map", SHORT_MAP, "--window", "12.5:27.8")
    assert from_las["quality"]["gaps"] == 1
    for other in (from_las, from_semi):
        assert other["bit"]["stick_fraction"] == pytest.approx(ref["bit"]["stick_fraction"],
                                                               abs=1e-3)  # fmt: skip
        assert other["oscillation_period_s"] == pytest.approx(ref["oscillation_period_s"],
                                                              rel=1e-3)  # fmt: skip


def test_a_10_hz_record_is_calibrated_with_a_note_on_its_sticks(tmp_path) -> None:  # noqa: ANN001
    """At 10 Hz the 0.37 s cycle is sampled 3.7 times: the search has its period (before,
    the motion between two samples counted as noise, no peak stood out from it, and the
    calibration refused the 7 s window as shorter than two periods), and the calibration
    says that the stick fraction it fits is a lower bound."""
    from simcore.studies.calibrate_loss import Target

    series = read_measured(write_csv(tmp_path / "d10.csv", part(0.5, 7.5, 10.0)),
                           parse_map([UFRJ_MAP]))  # fmt: skip
    target = Target.of(series, rpm_to_rad_s(2.0))
    assert target.period_s == pytest.approx(0.374, rel=0.05)
    cal = calibrate(case_from_model(IMPOSED, 1.0), series, fit=["mu_s", "mu_c"],
                    options=CalibrationOptions(replay_inputs=True, equations=("bit",),
                                               warmup_s=0.5))  # fmt: skip
    assert any("lower bound" in n and "10 Hz" in n for n in cal.notes), cal.notes


def test_an_estimate_over_http_takes_the_motor_line_as_a_list(service, tmp_path) -> None:  # noqa: ANN001
    """POST /v1/estimates with ``motor_line: [A, B]`` (a JSON body has no tuples): before,
    every such request was a 422 "Input should be a valid tuple"."""
    import base64

    from tests.service.helpers import job, submit

    data = write_csv(tmp_path / "e.csv", part(12.0, 14.0, 100.0)).read_bytes()
    model = {**IMPOSED, "drive": {"kind": "motor_line", "stall_torque_nm": 3.84,
                                  "no_load_speed_rad_s": 18.3}}  # fmt: skip
    body = {"measurement": {"format": "csv", "map": UFRJ_MAP.split(","),
                            "data_base64": base64.b64encode(data).decode()},
            "model": model, "motor_line": [0.21, 18.3]}  # fmt: skip
    jid = submit(service, "/v1/estimates", body)
    service.drain(timeout_s=120)
    done = job(service, jid)
    assert done["status"] == "succeeded", done["error"]
    assert done["result"]["figures"]["bit"]["regime"] == "stick_slip"


def test_a_cli_hindcast_samples_the_run_as_the_apis_does(capsys, tmp_path) -> None:  # noqa: ANN001
    """`simulate --inputs` without --sample-hz samples the run at the API's hindcast rate
    (200 Hz), not at plain simulate's 50 Hz: its stick fraction is compared with the
    record's, and at 50 Hz a 30 ms stick falls between two samples."""
    model = tmp_path / "model.json"
    model.write_text(json.dumps({**IMPOSED, "formation": {**IMPOSED["formation"], "mu_s": 0.09,
                                                           "mu_c": 0.045}}), encoding="utf-8")  # fmt: skip
    record = write_csv(tmp_path / "r.csv", part(12.0, 14.5, 1000.0))

    def stick(*extra: str) -> float:
        code = main(["simulate", "--model", str(model), "--inputs", str(record), "--map",
                     UFRJ_MAP, "--warmup", "0.5", "--stick-threshold-rpm", "2", "--json",
                     *extra])  # fmt: skip
        out = capsys.readouterr()
        assert code == 0, out.err
        return json.loads(out.out)["hindcast"]["figures"]["stick_fraction"]["simulated"]

    at_200 = stick("--sample-hz", "200")
    assert stick() == at_200 != stick("--sample-hz", "50")  # the rate shows in the figure


def test_a_calibration_on_a_stopped_rig_is_refused_saying_so(capsys, tmp_path) -> None:  # noqa: ANN001
    """28.2-29.4 s: no cycle to fit; the refusal names the window and says the bit does
    not move (before: "at least two oscillation periods", as for a window too short)."""
    stuck = write_csv(tmp_path / "stuck.csv", part(28.2, 29.4))
    model = tmp_path / "m.json"
    model.write_text(json.dumps(IMPOSED), encoding="utf-8")
    code = main(["calibrate", str(stuck), "--map", UFRJ_MAP, "--model", str(model), "--fit",
                 "mu_s,mu_c", "--replay-inputs", "--equations", "bit", "--warmup", "0.5"])  # fmt: skip
    err = capsys.readouterr().err
    assert code == 2, err
    assert "window" in err and "the bit moves" in err and "stick fraction 1" in err


def test_a_coarse_record_and_a_fine_run_are_compared_at_the_records_rate(tmp_path) -> None:  # noqa: ANN001
    """The 1 kHz record standing in for a perfect model's run, against its own 10 Hz
    decimation: the run is taken at the record's times, so the two stick fractions agree
    (before: 0.073 against 0.004, "does not fit: the model sticks")."""
    fine = read_measured(ufrj_rig_csv(), parse_map([UFRJ_MAP])).window(0.5, 7.5)
    coarse = read_measured(write_csv(tmp_path / "d10.csv", part(0.5, 7.5, 10.0)),
                           parse_map([UFRJ_MAP]))  # fmt: skip
    q = assess(coarse, fine, rpm_to_rad_s(2.0), waveform=True)
    stick = q.figure("stick_fraction")
    assert stick.simulated == pytest.approx(stick.measured, abs=1e-6)
    assert not q.verdict.startswith("does not fit"), q.verdict


def test_a_log_that_turns_then_stops_at_its_end_is_not_stuck(capsys, tmp_path) -> None:  # noqa: ANN001
    """The record at 1 Hz: turning from its first sample (mean 9.7 rad/s), stuck only at
    its last (29 s, the stopped tail), no stick before. Before it read ``stuck``: "a bit
    that never broke away never turned", true of a run from rest, not of a record that
    opens turning."""
    out = measure(capsys, write_csv(tmp_path / "d1.csv", part(0.0, 29.5, 1.0)), "--map",
                  UFRJ_MAP)  # fmt: skip
    assert out["bit"]["stick_fraction"] < 0.01
    assert out["bit"]["regime"] != "stuck"


def test_a_las_row_without_a_time_is_dropped_not_sorted_to_the_front(capsys, tmp_path) -> None:  # noqa: ANN001
    """A NULL in a time-indexed LAS file's index: a missing time, as in a CSV (before:
    read as t = -999.25 s, sorted to the front, a gap of 999 s and a row out of order)."""
    d = part(0.0, 10.0, 100.0)
    d[500, 0] = -999.25
    lines = ["~Version", " VERS. 2.0 : CWLS", " WRAP. NO : -", "~Well", " NULL. -999.25 : NULL",
             "~Curve", " TIME.s : time", " RPMT.rpm : top", " RPMB.rpm : bit", " TOB.N.m : tob",
             " WOB.N : wob", "~A", *(" ".join(f"{v:.6f}" for v in r) for r in d)]  # fmt: skip
    (tmp_path / "t.las").write_text("\n".join(lines) + "\n", encoding="utf-8")
    out = measure(capsys, tmp_path / "t.las", "--map", SHORT_MAP.replace("time=TIME,", ""))
    q = out["quality"]
    assert q["out_of_order"] == 0 and q["longest_gap_s"] < 0.05, q
    assert out["window_s"][0] >= 0.0
