"""Rig activities on a log whose intervals are known by construction, and the severity in
time against closed forms."""

from __future__ import annotations

import math

import numpy as np
import pytest

from simcore.errors import ParameterError
from simcore.results.activities import ActivityRules, activities
from simcore.results.log import tidy_log
from simcore.results.log_report import log_report
from simcore.results.severity import speed_ssi, torque_index, window_samples

RPM = 2 * math.pi / 60
GPM = 231 * 0.0254**3 / 60

# (kind, duration [s], top r/min, off bottom [m], flow [gal/min]): one stand drilled, a
# connection, reaming back down, circulating bottoms up, drilling on
PLAN = [
    ("drilling", 1800, 140.0, 0.0, 700.0),
    ("rotating_off_bottom", 300, 60.0, 9.0, 700.0),  # backreaming before the connection
    ("not_rotating", 420, 0.0, 9.0, 0.0),  # the connection: pumps off, in slips
    ("circulating", 600, 0.0, 3.0, 650.0),  # bottoms up, not rotating
    ("rotating_off_bottom", 240, 80.0, 1.5, 700.0),  # washing down to bottom
    ("drilling", 2400, 150.0, 0.05, 700.0),
]


def plan_log(*, rng: np.random.Generator | None = None, surface_only: bool = False):  # type: ignore[no-untyped-def]
    rng = rng or np.random.default_rng(7)
    t, rpm, off, flow = [], [], [], []
    start = 0.0
    for _, duration, r, o, q in PLAN:
        ts = start + np.arange(duration, dtype=float)
        t.append(ts)
        # sensor noise; a 4 s stick-slip swing while drilling
        swing = 25.0 * np.sin(2 * np.pi * ts / 4.0) if r > 100 else 0.0
        rpm.append(
            np.maximum(r + swing + rng.normal(0, 0.8, duration), 0.0)
            if r
            else np.abs(rng.normal(0, 0.3, duration))
        )
        off.append(o + rng.normal(0, 0.01, duration))
        flow.append(q + rng.normal(0, 5.0, duration))
        start += duration
    t_s = np.concatenate(t)
    bit_depth = 2500.0 + 0.002 * t_s
    values = {
        "top_speed": np.concatenate(rpm) * RPM,
        "surface_torque": 15_000.0 + 500.0 * np.concatenate(rpm) / 100.0,
    }
    if not surface_only:
        values |= {
            "bit_depth": bit_depth,
            "hole_depth": bit_depth + np.concatenate(off),
            "flow_in": np.concatenate(flow) * GPM,
        }
    return tidy_log(t_s, values, source="plan")


def planned() -> list[tuple[str, float, float]]:
    out, start = [], 0.0
    for kind, duration, *_ in PLAN:
        out.append((kind, start, start + duration))
        start += duration
    out[-1] = (out[-1][0], out[-1][1], out[-1][2] - 1.0)  # the last sample ends the log
    return out


def test_activities_of_a_known_plan() -> None:
    got = [(a.kind, a.start_s, a.end_s) for a in activities(plan_log())]
    assert got == planned()


def test_surface_only_tells_rotating_from_not_only() -> None:
    got = [(a.kind, a.start_s, a.end_s) for a in activities(plan_log(surface_only=True))]
    assert got == [("rotating", 0.0, 2100.0), ("not_rotating", 2100.0, 3120.0),
                   ("rotating", 3120.0, 5759.0)]  # fmt: skip


def test_a_flicker_shorter_than_the_minimum_joins_its_neighbour() -> None:
    log = plan_log()
    speed = np.array(log.values["top_speed"])
    speed[500:503] = 0.0  # 3 s below the threshold while drilling: a sensor drop, not a stop
    values = dict(log.values) | {"top_speed": speed}
    flick = tidy_log(log.t_s, values)
    assert [(a.kind, a.start_s, a.end_s) for a in activities(flick)] == planned()
    fine = activities(flick, ActivityRules(min_duration_s=0.0))
    assert [(a.kind, a.start_s) for a in fine[:3]] == [
        ("drilling", 0.0), ("circulating", 500.0), ("drilling", 503.0)
    ]  # fmt: skip


def test_a_gap_is_no_data_and_missing_speed_too() -> None:
    log = plan_log()
    keep = (log.t_s < 1000) | (log.t_s >= 1060)
    values = {k: np.array(v)[keep] for k, v in log.values.items()}
    values["top_speed"][1200 - 60 : 1230 - 60] = np.nan  # t = 1200 .. 1229 s
    gappy = tidy_log(log.t_s[keep], values)
    got = [(a.kind, a.start_s, a.end_s) for a in activities(gappy)][:5]
    assert got == [
        ("drilling", 0.0, 1000.0),
        ("no_data", 1000.0, 1060.0),
        ("drilling", 1060.0, 1200.0),
        ("no_data", 1200.0, 1230.0),
        ("drilling", 1230.0, 1800.0),
    ]


def test_report_figures_per_drilling_interval_and_severity_closed_form() -> None:
    report = log_report(plan_log(), severity_window_s=8.0)
    drilling = [r for r in report.activities if r.activity.kind == "drilling"]
    assert len(drilling) == 2 and all(r.figures is not None for r in drilling)
    assert drilling[0].figures.window_s == (0.0, 1799.0)
    # torque 15000 + 5 rpm: swing 25 r/min x 5 N m/(r/min) -> (max - min) / mean
    # = 2 x 125 / (15000 + 5 x 140) over windows of whole 4 s periods, noise aside
    assert drilling[0].torque_index_mean == pytest.approx(250 / 15_700, rel=0.05)
    assert drilling[1].torque_index_mean == pytest.approx(250 / 15_750, rel=0.05)
    not_rotating = [r for r in report.activities if r.activity.kind == "not_rotating"]
    assert not_rotating[0].torque_index_mean is None  # no severity at rest
    assert report.totals()["drilling"]["duration_s"] == pytest.approx(4200.0 - 1.0)


def sampled(rate_hz: float, duration_s: float) -> np.ndarray:
    return np.arange(int(round(duration_s * rate_hz)) + 1) / rate_hz


def test_torque_index_of_a_sinusoid() -> None:
    # T = T0 + A sin(2 pi t / P); a window of one period holds max T0 + A and min T0 - A
    # (sampled at their peaks), and its mean is T0 (1 + e), |e| <= A / (T0 k) (k samples over
    # one period and one more): (max - min) / mean = 2 A / T0 to e / (1 - e)
    t = sampled(100.0, 30.0)
    t0, a, period = 10_000.0, 3_000.0, 2.0
    tq = t0 + a * np.sin(2 * np.pi * t / period)
    gap = np.zeros(len(t), dtype=bool)
    k = window_samples(period, 0.01)
    assert k == 201
    index = torque_index(tq, gap, window_s=period, step_s=0.01)
    inside = index[k // 2 : len(t) - k // 2]
    assert np.all(np.isfinite(inside)) and np.all(np.isnan(index[: k // 2]))
    e = a / t0 / k
    assert inside == pytest.approx(2 * a / t0, rel=e / (1 - e) + 1e-9)  # the bound is reached
    # the speed SSI of w0 + a sin is a / w0
    w = 8.0 + 2.0 * np.sin(2 * np.pi * t / period)
    assert speed_ssi(w, gap, window_s=period, step_s=0.01)[k // 2 : -(k // 2)] == pytest.approx(
        2.0 / 8.0, rel=1 / k
    )


def test_severity_is_not_computed_across_a_gap() -> None:
    t = sampled(10.0, 100.0)
    tq = 100.0 + 10.0 * np.sin(2 * np.pi * t / 3.0)
    gap = np.zeros(len(t), dtype=bool)
    gap[500] = True  # the step after t = 50 s is a gap
    index = torque_index(tq, gap, window_s=3.0, step_s=0.1)
    half = window_samples(3.0, 0.1) // 2
    assert np.all(np.isnan(index[500 - half + 1 : 501 + half]))
    assert np.all(np.isfinite(index[half : 500 - half + 1]))
    with pytest.raises(ParameterError, match="severity_window_s"):
        torque_index(tq, gap, window_s=0.0, step_s=0.1)
