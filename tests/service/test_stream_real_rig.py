"""A live stream of the UFRJ rig's real record, against its measured bit speed.

The record (tests/real_data.py; Real et al. 2018, Lobo et al. 2020) has the top speed and the
bit speed; its NOTE.md gives the motor's line T = 0.21 (18.3 - w_top) N m for the surface
torque. Its 12-27.8 s window, averaged onto 200 Hz, is sent to a stream of the NOTE's rig
in batches of 0.1 s, as a rig's logger would; only the surface signals go. The stream's
estimate (the causal filter: provisional, then the full design) is held to the measured bit:
the oscillation's period within 5 %, the waveform's correlation at least 0.8. A causal
filter of this rig does not see the stops: while the measured bit is stuck its estimate
sits near 2.7 rad/s, and its stick threshold, raised to twice the estimate's standard
deviation, is 89 r/min at a surface speed of 85 r/min; the stream's stick figures on this
rig are wrong (docs/model.md, "Seeing downhole live"), and this test does not hold them.
Measured: correlation 0.89, period 0.361 s against 0.372 s.
"""

from __future__ import annotations

import io
import json

import numpy as np
import pytest
from mcap.reader import make_reader

from service.measured import parse_map, read_measured
from simcore import Bit, DrillString
from simcore.results.figures import measured_figures
from simcore.results.measured import MeasuredSeries
from simcore.spec.model_plain import model_to_dict
from simcore.units import RAD_S_PER_RPM
from tests.real_data import UFRJ_MAP, ufrj_rig_csv

HZ = 200.0
AVERAGE = 5  # 1 kHz -> 200 Hz, each sample the mean of five
BATCH = 20  # 0.1 s
MEASURED_STOP_RAD_S = 2.0 * np.pi / 60.0  # NOTE.md's stick: below 2 r/min


def note_rig() -> DrillString:
    """The NOTE's rig; the drive side's inertia, which it does not give, is the one the
    offline estimate's grid picks on the 0.5-7.5 s window (tests/simcore/test_estimate_ufrj.py,
    1e-4 kg m^2 measured)."""
    return DrillString.from_lumped(
        drive_inertia_kg_m2=1e-4, bit_inertia_kg_m2=0.003, stiffness_nm_per_rad=[3.2],
        damping_nms_per_rad=[0.046], drive_damping_nms_per_rad=0.0,
        bit=Bit(radius_m=0.01, damping_nms_per_rad=0.0), name="ufrj-rig (NOTE.md)",
    )  # fmt: skip


@pytest.fixture(scope="module")
def window() -> MeasuredSeries:
    read = read_measured(str(ufrj_rig_csv()), parse_map([UFRJ_MAP]), header=None, drop_empty=False)
    keep = (read.t_s >= 12.0) & (read.t_s <= 27.8)
    n = int(keep.sum()) // AVERAGE * AVERAGE

    def mean(x) -> np.ndarray:
        return np.asarray(x)[keep][:n].reshape(-1, AVERAGE).mean(axis=1)

    t = read.t_s[keep][:n][::AVERAGE]
    w = mean(read.top_speed_rad_s)
    return MeasuredSeries(t_s=t, top_speed_rad_s=w, surface_torque_nm=0.21 * (18.3 - w),
                          bit_speed_rad_s=mean(read.bit_speed_rad_s))  # fmt: skip


def test_a_stream_of_the_real_rig_follows_its_bit(service, window) -> None:
    from simcore import SimulationCase
    from simcore.spec.drive import MotorLineDrive
    from tests.simcore.drive_cases import STRIBECK

    c = service.client
    model = model_to_dict(SimulationCase(note_rig(), STRIBECK, MotorLineDrive(18.3, 0.21), 590.0,
                                         1.0))  # fmt: skip
    r = c.post("/v1/streams", json={"model": model, "sample_hz": HZ, "archive": True})
    assert r.status_code == 201, r.text
    sid = r.json()["id"]
    s = window
    for a in range(0, len(s.t_s), BATCH):
        rows = zip(s.t_s[a : a + BATCH], s.top_speed_rad_s[a : a + BATCH],
                   s.surface_torque_nm[a : a + BATCH], strict=True)  # fmt: skip
        body = "\n".join(json.dumps({"t": float(t), "top_speed": float(w) / RAD_S_PER_RPM,
                                     "surface_torque": float(q)}) for t, w, q in rows)  # fmt: skip
        r = c.post(f"/v1/streams/{sid}/samples", content=body,
                   headers={"content-type": "application/x-ndjson"})  # fmt: skip
        assert r.status_code == 200, r.text
    view = c.get(f"/v1/streams/{sid}").json()
    assert view["counts"]["used"] == len(s.t_s) and view["design"] == "full"
    assert c.delete(f"/v1/streams/{sid}").status_code == 200
    (run,) = [r for r in c.get("/v1/runs", params={"kind": "stream"}).json()["runs"]
              if r["id"] == sid]  # fmt: skip
    # the archived estimate, as the official reader reads the run's file
    reader = make_reader(io.BytesIO(c.get(run["mcap_url"]).content))
    rows = [json.loads(m.data) for _, ch, m in reader.iter_messages() if ch.topic == "/estimate"]
    est_t = np.array([row["t_s"] for row in rows])
    est_w = np.array([row["bit_speed_rad_s"] for row in rows])
    assert len(est_t) == len(s.t_s)
    measured = np.asarray(s.bit_speed_rad_s)
    corr = float(np.corrcoef(est_w, np.interp(est_t, s.t_s, measured))[0, 1])
    got = measured_figures(MeasuredSeries(t_s=est_t, bit_speed_rad_s=est_w),
                           stick_threshold_rad_s=MEASURED_STOP_RAD_S)  # fmt: skip
    want = measured_figures(MeasuredSeries(t_s=s.t_s, bit_speed_rad_s=measured),
                            stick_threshold_rad_s=MEASURED_STOP_RAD_S)  # fmt: skip
    assert corr >= 0.8, corr
    assert got.oscillation_period_s == pytest.approx(want.oscillation_period_s, rel=0.05)
