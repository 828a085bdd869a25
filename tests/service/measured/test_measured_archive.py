"""A measured run archived with the run archive's writer: a simulated run's topics, and the
measurement read back from it."""

from __future__ import annotations

import io
import json
import math
from pathlib import Path
from typing import Any

import jsonschema_rs
import numpy as np
import pytest
from mcap.reader import make_reader

from service.archive import write_run_archive
from service.archive.layout import panel_topics
from service.measured import ARCHIVE_MAP, parse_map, read_measured
from service.measured.archive import measured_run, save_measured_archive, save_measured_layout
from simcore import OutputOptions, simulate
from simcore.results.figures import measured_figures
from simcore.results.measured import MeasuredSeries
from tests.helpers import base_case

EPOCH_NS = 1_767_225_600_000_000_000


def topics(data: bytes | Path) -> set[str]:
    raw = data.read_bytes() if isinstance(data, Path) else data
    summary = make_reader(io.BytesIO(raw)).get_summary()
    assert summary is not None
    return {c.topic for c in summary.channels.values()}


def lab_record() -> MeasuredSeries:
    t = np.arange(0.0, 6.0, 1e-3) + 100.0  # a logger's clock: starts at 100 s
    ph = np.mod(t, 1.0)
    bit = np.where(ph < 0.3, 0.0, 8.0 * np.sin(np.pi * (ph - 0.3) / 0.7))
    return MeasuredSeries(
        t_s=t,
        bit_speed_rad_s=bit,
        top_speed_rad_s=np.full(len(t), 4.0),
        bit_torque_nm=12.0 + np.cos(2 * np.pi * t),
        surface_torque_nm=15.0 + np.sin(2 * np.pi * t),
        source="lab.csv",
    )


def test_measured_archive_has_the_topics_of_a_simulated_run(tmp_path: Path) -> None:
    sim = simulate(base_case(10_000.0, duration_s=10.0), output=OutputOptions(sample_hz=20.0))
    simulated = topics(write_run_archive(sim, run_id="s", epoch_ns=EPOCH_NS)) - {"/rop"}
    m = lab_record()
    path = save_measured_archive(
        measured_run(m, measured_figures(m)), tmp_path, run_id="m", epoch_ns=EPOCH_NS
    )
    measured = topics(path) - {"/rop"}
    # format 3: one /string topic for every element, so the topics are the same
    assert measured == simulated
    assert {"/string", "/events", "/tf", "/scene"} <= measured


def test_measured_archive_reads_back(tmp_path: Path) -> None:
    m = lab_record()
    figures = measured_figures(m)
    path = save_measured_archive(measured_run(m, figures), tmp_path, run_id="m", epoch_ns=EPOCH_NS)
    back = read_measured(path, parse_map(ARCHIVE_MAP), drop_empty=True)
    assert np.allclose(back.t_s, m.t_s - 100.0, rtol=0, atol=1e-9)
    # the archive keeps 1e-3 rad/s and 0.1 N m (service/archive/encode.py): half a step
    for name, step in (("bit_speed", 1e-3), ("top_speed", 1e-3), ("bit_torque", 0.1),
                       ("surface_torque", 0.1)):  # fmt: skip
        assert np.allclose(back.signal(name), m.signal(name), rtol=0, atol=step / 2 + 1e-9), name
    again = measured_figures(back).bit
    assert again is not None and figures.bit is not None
    assert again.period_s is not None and math.isclose(again.period_s, 1.0, rel_tol=1e-6)
    assert math.isclose(
        again.stick_fraction, figures.bit.stick_fraction, rel_tol=1e-4
    )  # 1e-3 rad/s steps move the threshold crossings
    with path.open("rb") as f:
        n_events = sum(1 for _ in make_reader(f).iter_messages(topics=["/events"]))
    assert n_events == figures.bit.n_events


@pytest.mark.parametrize("measured", ["surface", "downhole"])
def test_a_partial_measurement_keeps_what_was_measured_and_leaves_out_the_rest(
    tmp_path: Path, measured: str
) -> None:
    """Surface only: the drive's speed is kept, the bit's left out (and the reverse for a
    downhole sub alone), in messages valid against their schema, with no null anywhere and
    no union type (Lichtblick drops a channel with one)."""
    t = np.arange(0.0, 5.0, 0.01)
    speed, torque = 3.0 + 0.5 * np.sin(t), 5.0 + np.sin(t)
    if measured == "surface":
        m = MeasuredSeries(t_s=t, surface_torque_nm=torque, top_speed_rad_s=speed)
        kept = {"top_speed": speed, "surface_torque": torque}
    else:
        m = MeasuredSeries(t_s=t, bit_torque_nm=torque, bit_speed_rad_s=speed)
        kept = {"bit_speed": speed, "bit_torque": torque}
    path = save_measured_archive(
        measured_run(m, measured_figures(m)), tmp_path, run_id="s", epoch_ns=EPOCH_NS
    )
    back = read_measured(path, parse_map(ARCHIVE_MAP), drop_empty=True)
    assert set(back.signals) == set(kept)
    for name, values in kept.items():  # at the archive's resolution: half a step
        step = 1e-3 if name.endswith("speed") else 0.1
        assert np.allclose(back.signal(name), values, rtol=0, atol=step / 2 + 1e-9), name
    with path.open("rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        assert summary is not None
        (channel,) = [c for c in summary.channels.values() if c.topic == "/string"]
        schema = json.loads(summary.schemas[channel.schema_id].data)
        validator = jsonschema_rs.validator_for(schema)
        gone, there = ("bit", "drive") if measured == "surface" else ("drive", "bit")
        n = 0
        for _, _, message in reader.iter_messages(topics=["/string"]):
            assert b"null" not in message.data and b"NaN" not in message.data
            msg = json.loads(message.data)
            validator.validate(msg)
            assert gone not in msg["speed_rad_s"] and there in msg["speed_rad_s"]
            n += 1
    assert n == len(t)
    assert json.loads(channel.metadata["field_keys"])["speed_rad_s"] == ["drive", "bit"]
    assert all(isinstance(t, str) for t in _types(schema)), _types(schema)


def _types(schema: dict[str, Any]) -> list[object]:
    """The ``type`` of a schema and of every schema nested in it."""
    nested = [*schema.get("properties", {}).values()]
    if "items" in schema:
        nested.append(schema["items"])
    return [schema.get("type"), *(t for sub in nested for t in _types(sub))]


def _at(message: dict[str, Any], path: str) -> object:
    """The value at a viewer message path such as ``/string.speed_rad_s[1]`` (None: absent)."""
    value: object = message
    for part in path.split(".")[1:]:
        name, _, index = part.partition("[")
        if not isinstance(value, dict) or name not in value:
            return None
        value = value[name]
        if index:
            assert isinstance(value, list)
            value = value[int(index.rstrip("]"))]
    return value


@pytest.mark.parametrize("measured", ["everything", "surface"])
def test_the_layout_plots_what_was_measured_at_paths_every_message_has(
    tmp_path: Path, measured: str
) -> None:
    if measured == "everything":
        m = lab_record()
        speeds = ["/string.speed_rad_s[0]", "/string.speed_rad_s[1]"]
        torques = ["/string.motor_torque_nm", "/string.link_torque_nm[0]"]
    else:
        t = np.arange(0.0, 5.0, 0.01)
        m = MeasuredSeries(t_s=t, surface_torque_nm=5.0 + np.sin(t), top_speed_rad_s=3.0 + t)
        speeds, torques = ["/string.speed_rad_s.drive"], ["/string.motor_torque_nm"]
    run = measured_run(m, measured_figures(m))
    path = save_measured_archive(run, tmp_path, run_id="m", epoch_ns=EPOCH_NS)
    layout_path = save_measured_layout(run, tmp_path, run_id="m")
    assert layout_path.name == "run-m.json"
    layout = json.loads(layout_path.read_text())
    plotted = {pid: [p["value"] for p in c["paths"]] for pid, c in layout["configById"].items()
               if pid.startswith("Plot!")}  # fmt: skip
    assert plotted == {"Plot!speed": speeds, "Plot!torque": torques}
    titles = {pid: layout["configById"][pid]["lichtblickPanelTitle"] for pid in plotted}
    # what was measured, not a simulated run's "Drive and bit speed" over a drive alone
    assert titles == {"Plot!speed": "Measured speeds", "Plot!torque": "Measured torques"}
    assert panel_topics(layout) <= topics(path)
    with path.open("rb") as f:
        rows = [json.loads(msg.data) for _, _, msg in make_reader(f).iter_messages(["/string"])]
    for p in speeds + torques:
        assert all(isinstance(_at(row, p), float) for row in rows), p
