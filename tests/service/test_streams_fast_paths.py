"""The stream's fast paths give what the general ones give: a batch in order parsed as
tidying would leave it, the archive's messages the bytes ``json.dumps`` writes."""

from __future__ import annotations

import json

import numpy as np
import pytest

from service.streams import body
from service.streams.archive import CHANNELS, _messages
from simcore.results.log import tidy_log
from simcore.results.measured import MAP_SIGNALS
from simcore.units import unit_named

UNITS = {
    k: unit_named(v, "time" if k == "time" else MAP_SIGNALS[k][1], k)
    for k, v in {"time": "s", "top_speed": "rpm", "surface_torque": "N m"}.items()
}


def _ndjson(t: list[float]) -> str:
    rng = np.random.default_rng(3)
    return "\n".join(
        json.dumps({"t": x, "top_speed": float(60 + rng.normal()), "surface_torque": 4e3 + i})
        for i, x in enumerate(t)
    )


def test_a_batch_in_order_is_what_tidying_gives() -> None:
    text = _ndjson([0.01 * i for i in range(10)])
    fast = body.parse_batch(text, "application/x-ndjson", UNITS, 100)
    log = tidy_log(fast.t_s, {"top_speed": fast.top_speed_rad_s,
                              "surface_torque": fast.surface_torque_nm})  # fmt: skip
    np.testing.assert_array_equal(fast.t_s, log.t_s)
    np.testing.assert_array_equal(fast.top_speed_rad_s, log.values["top_speed"])
    np.testing.assert_array_equal(fast.surface_torque_nm, log.values["surface_torque"])
    assert (log.quality.repeated_timestamps, log.quality.out_of_order) == (0, 0)
    assert (fast.rows, fast.repeated, fast.out_of_order, fast.incomplete) == (10, 0, 0, 0)
    first = json.loads(text.split("\n")[0])
    assert fast.top_speed_rad_s[0] == pytest.approx(first["top_speed"] * 2 * np.pi / 60, 1e-15)


def test_a_batch_out_of_order_is_still_tidied() -> None:
    text = _ndjson([0.0, 0.02, 0.01, 0.02, 0.03])
    b = body.parse_batch(text, "application/x-ndjson", UNITS, 100)
    np.testing.assert_array_equal(b.t_s, [0.0, 0.01, 0.02, 0.03])
    assert (b.rows, b.repeated, b.out_of_order) == (5, 1, 1)
    assert b.surface_torque_nm[2] == 4e3 + 1  # the first of the repeated time's rows


@pytest.mark.parametrize("bad", ["Infinity", "-Infinity", "true"])
def test_a_value_that_is_not_a_finite_number_is_refused(bad: str) -> None:
    text = f'{{"t": 0.0, "top_speed": {bad}, "surface_torque": 1.0}}'
    with pytest.raises(body.ParameterError, match="top_speed"):
        body.parse_batch(text, "application/x-ndjson", UNITS, 100)


@pytest.mark.parametrize(
    "column", [[0.01, 1 / 3, 1e-7, 5e-324, 1e22, -0.0, 12345678.9], [0.5, float("nan"), 1.0]]
)
def test_archive_messages_are_the_bytes_json_dumps_gives(column: list[float]) -> None:
    fields = CHANNELS["/surface"]
    cols = (np.array(column), np.array(column) * 7.1, np.array(column) - 3.0)
    got = _messages(fields, cols)
    assert len(got) == len(column)
    for (t, data), row in zip(got, zip(*cols, strict=True), strict=True):
        want = json.dumps(dict(zip(fields, (float(x) for x in row), strict=True))).encode()
        assert data == want
        assert t == float(row[0]) or np.isnan(t)


def test_archive_messages_written_in_one_loop_are_the_official_writers_bytes(tmp_path) -> None:
    """A batch's messages written at once give the file ``add_message`` one by one gives,
    chunks closed at the same messages (a small chunk size closes many), read back whole."""
    from mcap.reader import make_reader

    from service.streams.archive import ArchiveWriter

    rng = np.random.default_rng(5)
    batches = [[(0.01 * (10 * b + i), json.dumps({"x": float(rng.normal())}).encode())
                for i in range(int(rng.integers(0, 12)))] for b in range(300)]  # fmt: skip
    files = []
    for name, fast in (("one.mcap", False), ("many.mcap", True)):
        out = ArchiveWriter(tmp_path / name, 2048, {"k": "v"})
        for k, batch in enumerate(batches):
            topic = "/surface" if k % 3 else "/estimate"
            if fast:
                out.write_many(topic, batch)
            else:
                for t, data in batch:
                    out.write_bytes(topic, t, data)
            out.flush()
        assert out.messages == sum(len(b) for b in batches)
        out.finish()
        files.append((tmp_path / name).read_bytes())
    assert files[0] == files[1]
    with open(tmp_path / "many.mcap", "rb") as f:
        reader = make_reader(f)
        got = [m.data for _, _, m in reader.iter_messages(log_time_order=False)]
        assert reader.get_summary().statistics.chunk_count > 10
    assert got == [d for b in batches for _, d in b]


def test_the_compiled_filter_run_is_the_sample_by_sample_loop_to_the_last_bit() -> None:
    """A batch of consecutive grid samples goes through the compiled recursion; the same
    batch through the general loop (the one that also takes late and missing samples)."""
    from simcore import OutputOptions, SimulationCase, simulate
    from simcore.estimate import EstimateOptions
    from simcore.estimate.online import _filter_loop, open_filter, step
    from simcore.results.figures import measured_from_result
    from simcore.spec.drive import MotorLineDrive
    from tests.simcore.drive_cases import STRIBECK, WOB, rig

    case = SimulationCase(rig(), STRIBECK, MotorLineDrive(10.0, 3.0), WOB, 12.0)
    m = measured_from_result(simulate(case, output=OutputOptions(sample_hz=100.0))).window(6, 12)
    t, w, tq = m.t_s, np.asarray(m.top_speed_rad_s), np.asarray(m.surface_torque_nm)
    filt, state = open_filter(rig(), 100.0, m.window(6, 6.4), EstimateOptions())
    for start in range(0, 400, 10):
        sl = slice(start, start + 10)
        k_of = np.rint((t[sl] - filt.t0_s) / filt.dt_s).astype(np.int64)
        ref = np.empty((10, len(state.x)))
        x_ref, *_ = _filter_loop(filt, state.x, state.k_next, k_of,
                                 np.column_stack([w[sl], tq[sl]]), ref)  # fmt: skip
        state, out = step(filt, state, t[sl], w[sl], tq[sl])
        np.testing.assert_array_equal(out.values["bit_speed"], (ref @ filt.rows.T)[:, 0])
        np.testing.assert_array_equal(state.x, x_ref)
