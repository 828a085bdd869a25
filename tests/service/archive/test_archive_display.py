"""Archives a viewer opens stay within Lichtblick's 60 Hz a topic, without hiding a stick.

The rule is the viewer's own (``isTopicHighFrequency``: ``(n - 1) / (last - first log
time) > 60`` raises "High frequency topics detected"), applied here to every topic of the
archives a 1 kHz record feeds: the overlay's ``/measured/*`` (a hindcast's, a
calibration's) and an estimate's. A record of stops shorter than a bin is read back: each
stop reaches zero on the envelope's low edge, every sample lies within its bin's envelope,
and the bins' rate and rule are in the ``stickslip.display`` metadata.
"""

from __future__ import annotations

import io
import json
from collections import defaultdict

import numpy as np
import pytest
from mcap.reader import make_reader

from service.archive.display import DISPLAY_HZ, VIEWER_LIMIT_HZ, display_bins
from service.archive.estimate_archive import estimate_archive
from service.measured.archive import measured_run
from service.measured.overlay import overlay_archive, overlay_paths
from simcore import OutputOptions, SimulationCase, simulate
from simcore.estimate import estimate
from simcore.results.figures import measured_figures, measured_from_result
from simcore.results.measured import MeasuredSeries
from simcore.spec.drive import MotorLineDrive
from tests.simcore.drive_cases import STRIBECK, WOB, rig

EPOCH_NS = 1_767_225_600_000_000_000


def read(data: bytes) -> tuple[dict[str, list], dict[str, dict[str, str]]]:
    reader = make_reader(io.BytesIO(data))
    topics: dict[str, list] = defaultdict(list)
    for _, channel, message in reader.iter_messages(log_time_order=True):
        topics[channel.topic].append(message)
    return dict(topics), {m.name: dict(m.metadata) for m in reader.iter_metadata()}


def viewer_rate_hz(messages: list) -> float:
    """Lichtblick's ``calculateStaticItemFrequency`` of a topic: (n - 1) / span [Hz]."""
    t = np.array([m.log_time for m in messages], dtype=np.int64)
    return 0.0 if len(t) < 2 else (len(t) - 1) / ((t[-1] - t[0]) * 1e-9)


def short_stops(hz: float = 1000.0) -> MeasuredSeries:
    """6 s of a bit stopping for 12 ms every 0.3 s (shorter than a 20 ms bin), at ``hz``."""
    t = np.arange(0.0, 6.0, 1.0 / hz)
    phase = np.mod(t, 0.3)
    bit = np.where(phase < 0.012, 0.0, 5.0 + 3.0 * np.sin(2 * np.pi * t / 0.3))
    return MeasuredSeries(t_s=t, bit_speed_rad_s=bit, top_speed_rad_s=np.full(len(t), 5.0),
                          bit_torque_nm=2.0 + np.cos(2 * np.pi * t), source="stops.csv")  # fmt: skip


def test_the_overlay_of_a_1_khz_record_stays_within_the_viewers_limit_and_shows_each_stop() -> None:
    m = short_stops()
    run = measured_run(m, measured_figures(m))
    topics, metadata = read(overlay_archive(run, run_id="r", epoch_ns=EPOCH_NS))
    assert set(topics) == {"/measured/string", "/measured/events", "/measured/envelope"}
    rates = {topic: viewer_rate_hz(ms) for topic, ms in topics.items()}
    assert all(rate <= VIEWER_LIMIT_HZ for rate in rates.values()), rates
    assert rates["/measured/string"] == pytest.approx(DISPLAY_HZ, rel=0.01)
    display = metadata["stickslip.display"]
    assert float(display["record_hz"]) == pytest.approx(1000.0)
    assert float(display["display_hz"]) == DISPLAY_HZ and "full_rate" in display
    # every sample within its bin's envelope, the string's value the bin's mean
    envelope = [json.loads(x.data) for x in topics["/measured/envelope"]]
    shown = [json.loads(x.data) for x in topics["/measured/string"]]
    bins = display_bins(m.t_s)
    assert bins is not None and len(envelope) == len(shown) == len(bins.starts)
    bit = np.asarray(m.bit_speed_rad_s)
    for k, (lo, hi) in enumerate(zip(bins.starts, [*bins.starts[1:], len(bit)], strict=True)):
        assert envelope[k]["bit_speed_min_rad_s"] == pytest.approx(bit[lo:hi].min())
        assert envelope[k]["bit_speed_max_rad_s"] == pytest.approx(bit[lo:hi].max())
        assert shown[k]["speed_rad_s"][1] == pytest.approx(bit[lo:hi].mean(), abs=1e-3)
    # 20 stops of 12 ms: the bins' means never reach zero, their envelope does at each stop
    means = np.array([s["speed_rad_s"][1] for s in shown])
    lows = np.array([e["bit_speed_min_rad_s"] for e in envelope])
    assert means.min() > 1.0
    at_zero = lows == 0.0
    assert int(np.sum(at_zero[1:] & ~at_zero[:-1]) + at_zero[0]) == 20
    # the bit's mode: stuck in a bin when any of its samples is, as the events say
    modes = [s["contact"]["mode"] for s in shown]
    assert modes.count("stick") == int(at_zero.sum())
    stick_events = [json.loads(x.data) for x in topics["/measured/events"]]
    assert sum("stick" in e["message"].lower() for e in stick_events) >= 19
    # the layout's envelope paths are on the archive's topics and fields
    paths = overlay_paths(run)
    assert paths["bit_speed_min"] == "/measured/envelope.bit_speed_min_rad_s"
    assert all(p.split(".", 1)[1] in envelope[0] for q, p in paths.items() if q.endswith("_max"))


def test_a_record_the_viewer_plots_as_it_is_is_written_as_it_is() -> None:
    m = short_stops(hz=50.0)
    run = measured_run(m, measured_figures(m))
    topics, metadata = read(overlay_archive(run, run_id="r", epoch_ns=EPOCH_NS))
    assert set(topics) == {"/measured/string", "/measured/events"}
    assert len(topics["/measured/string"]) == len(m.t_s) and "stickslip.display" not in metadata
    assert not any(q.endswith(("_min", "_max")) for q in overlay_paths(run))


def test_an_estimates_archive_of_a_1_khz_record_stays_within_the_limit_its_band_bounding() -> None:
    case = SimulationCase(rig(), STRIBECK, MotorLineDrive(10.0, 3.0), WOB, 12.0)
    m = measured_from_result(simulate(case, output=OutputOptions(sample_hz=1000.0))).window(8, 12)
    est = estimate(rig(), m)
    topics, metadata = read(estimate_archive(est, m, epoch_ns=EPOCH_NS))
    rates = {topic: viewer_rate_hz(ms) for topic, ms in topics.items()}
    assert all(rate <= VIEWER_LIMIT_HZ for rate in rates.values()), rates
    assert float(metadata["stickslip.display"]["record_hz"]) == pytest.approx(1000.0, rel=1e-6)
    bit = [json.loads(x.data) for x in topics["/estimate/bit"]]
    measured = [json.loads(x.data) for x in topics["/estimate/measured"]]
    bins = display_bins(est.t_s)
    assert bins is not None and len(bit) == len(bins.starts)
    rpm = est.values["bit_speed"] * 60 / (2 * np.pi)
    lo, hi = (x * 60 / (2 * np.pi) for x in est.band("bit_speed"))
    truth = np.interp(est.t_s, m.t_s, np.asarray(m.bit_speed_rad_s)) * 60 / (2 * np.pi)
    ends = [*bins.starts[1:], len(rpm)]
    for k, (a, b) in enumerate(zip(bins.starts, ends, strict=True)):
        # the band still bounds every sample of the bin; the envelope is the bin's extremes
        assert bit[k]["bit_speed_lo_rpm"] == pytest.approx(lo[a:b].min())
        assert bit[k]["bit_speed_hi_rpm"] == pytest.approx(hi[a:b].max())
        assert bit[k]["bit_speed_rpm"] == pytest.approx(rpm[a:b].mean())
        assert measured[k]["bit_speed_min_rpm"] == pytest.approx(truth[a:b].min())
        assert measured[k]["bit_speed_max_rpm"] == pytest.approx(truth[a:b].max())
