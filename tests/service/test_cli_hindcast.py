"""``stickslip simulate --inputs``: the UFRJ rig's record replayed (its top speed imposed, its
WOB), the verdict on the first line, and both archives read back by the MCAP reader."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
from mcap.reader import make_reader

from tests.real_data import UFRJ_BIT_SPEED, UFRJ_MAP, UFRJ_TIME, ufrj_rig_csv
from tests.service.helpers import UFRJ_HINDCAST_MODEL as MODEL
from tests.service.helpers import stickslip


def test_a_record_is_replayed_and_archived_beside_the_run(tmp_path) -> None:  # noqa: ANN001
    csv = ufrj_rig_csv()
    out = stickslip("simulate", "--model", json.dumps(MODEL), "--inputs", str(csv),
                    "--map", UFRJ_MAP, "--window", "8:10", "--warmup", "1",
                    "--sample-hz", "500", "--stick-threshold-rpm", "2", "--json",
                    "--archive", str(tmp_path))  # fmt: skip
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    hind = data["hindcast"]
    assert hind["replayed"] == ["wob", "top_speed"]
    assert hind["verdict"].startswith(("fits", "does not fit"))
    top = hind["figures"]["top_speed_mean_rad_s"]
    assert abs(top["simulated"] - top["measured"]) < 0.01 * top["measured"]  # imposed: its own
    # side by side: the run on /string, the record on /measured/string (Lichtblick merges
    # same-named topics of files opened together), the record's first sample at the run's 1 s
    paths = data["archive"]
    with open(paths["hindcast"], "rb") as f:
        sim = [m for _, _, m in make_reader(f).iter_messages(topics=["/string"],
                                                             log_time_order=True)]  # fmt: skip
    with open(paths["measured"], "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        assert summary is not None
        # the 1 kHz record in 20 ms bins with their envelope (service/archive/display.py)
        assert sorted(c.topic for c in summary.channels.values()) == [
            "/measured/envelope", "/measured/events", "/measured/string"]  # fmt: skip
        meas = [m for _, _, m in reader.iter_messages(topics=["/measured/string"],
                                                      log_time_order=True)]  # fmt: skip
    assert meas[0].log_time - sim[0].log_time == 1_000_000_000
    assert len(meas) == 101  # 8-10 s of the 1 kHz record: 100 bins of 20 samples, and one
    first_bin = [float(r[UFRJ_BIT_SPEED]) for r in _rows_from(csv, 8.0, 20)]
    assert json.loads(meas[0].data)["speed_rad_s"][1] == pytest.approx(
        sum(first_bin) / 20 * math.pi / 30, rel=1e-4, abs=1e-3
    )
    layout = json.loads(Path(paths["layout"]).read_text(encoding="utf-8"))
    plotted = [p["value"] for p in layout["configById"]["Plot!speed"]["paths"]]
    assert [p.split(".")[0] for p in plotted] == [
        "/measured/string", "/measured/envelope", "/measured/envelope", "/string"] * 2, plotted  # fmt: skip


def _rows_from(path, t_s: float, n: int) -> list[dict]:  # noqa: ANN001
    import csv as csv_module

    with open(path, encoding="utf-8") as f:
        rows = [r for r in csv_module.DictReader(f) if float(r[UFRJ_TIME]) >= t_s - 1e-9]
    return rows[:n]


def test_inputs_without_any_the_model_can_take_are_refused() -> None:
    csv = ufrj_rig_csv()
    model = {**MODEL, "drive": {"kind": "motor_line", "stall_torque_nm": 3.84,
                                "no_load_speed_rad_s": 18.3}}  # fmt: skip
    bit_only = "time=Time_Sample_175_complete:s,bit_speed=Bit_Speed_Sample_175_complete:rpm"
    out = stickslip("simulate", "--model", json.dumps(model), "--inputs", str(csv),
                    "--map", bit_only, "--window", "8:9")  # fmt: skip
    assert out.returncode == 2 and "inputs" in out.stderr and "Traceback" not in out.stderr


def test_without_a_stick_threshold_the_records_own_is_used() -> None:
    """No --stick-threshold-rpm: the record's rule (3 x its bit speed's noise floor, at
    least 1 r/min) for record and run alike, as `stickslip measure` states it."""
    csv = ufrj_rig_csv()
    out = stickslip("simulate", "--model", json.dumps(MODEL), "--inputs", str(csv),
                    "--map", UFRJ_MAP, "--window", "8:9", "--warmup", "1", "--json")  # fmt: skip
    assert out.returncode == 0, out.stderr
    hind = json.loads(out.stdout)["hindcast"]
    measured = stickslip("measure", str(csv), "--map", UFRJ_MAP, "--window", "8:9", "--json")
    assert measured.returncode == 0, measured.stderr
    threshold = json.loads(measured.stdout)["stick_threshold_rad_s"]
    assert hind["stick_threshold_rad_s"] == pytest.approx(threshold, rel=1e-12)
    assert hind["stick_threshold_rad_s"] >= math.pi / 30  # the 1 r/min floor
