"""Estimates of the bit's speed from the surface against truth: ``python -m bench
estimate``.

Synthetic: the three strings of tests/simcore/test_estimate_synthetic.py (a two-inertia rig
on a motor line, Wang et al. 2023 Table 1 under a PI drive at 30 r/min, the 3.3 km field
preset at 18 m elements under a PI drive at 30 r/min), the surface signals through a
first-order sensor filter with white noise at 1x and 3x the tests' levels. Real: the UFRJ
rig record on 12-27.8 s with the NOTE's model (the drive inertia fitted on 0.5-7.5 s), when
``../shared/data`` has it. Each line: stick fraction and period estimated / true, the
waveform's correlation, RMS error, the share of the truth inside the 2-sigma band, CPU
seconds of ``estimate``. Then the Kalman's stuck passes (0, 1, 2, 4) on the rig.
"""

from __future__ import annotations

import os
import time
from pathlib import Path

import numpy as np

from simcore import Bit, DrillString, OutputOptions, SimulationCase, SpeedControlledDrive, simulate
from simcore.estimate import EstimateOptions, estimate
from simcore.estimate import kalman as kalman_module
from simcore.results.figures import measured_from_result
from simcore.results.measured import MeasuredSeries
from simcore.spec.drive import MotorLineDrive
from simcore.spec.field_string import field_5in_8half
from simcore.spec.formation import Formation
from simcore.spec.presets import wang2023, wang2023_base

RIG = DrillString.from_lumped(
    drive_inertia_kg_m2=0.5, bit_inertia_kg_m2=0.1, stiffness_nm_per_rad=[10.0],
    damping_nms_per_rad=[0.0], drive_damping_nms_per_rad=0.0,
    bit=Bit(radius_m=0.02, damping_nms_per_rad=0.5), name="two-inertia rig",
)  # fmt: skip
RIG_FORMATION = Formation("rig", mu_c=0.5, mu_s=0.8, stribeck_gamma_s_per_rad=0.9)
# name -> (case, window [s], sample rate [Hz], sensor tau [s], speed noise [rad/s], torque noise [N m])
CASES = {
    "rig": (SimulationCase(RIG, RIG_FORMATION, MotorLineDrive(10.0, 3.0), 500.0, 40.0),
            (20.0, 40.0), 200.0, 0.02, 0.02, 0.05),
    "wang2023": (SimulationCase(wang2023(), wang2023_base(), SpeedControlledDrive.from_rpm(30.0),
                                97_347.0, 150.0), (50.0, 150.0), 20.0, 0.1, 0.01, 20.0),
    "field_201": (SimulationCase(field_5in_8half(18.0), wang2023_base(),
                                 SpeedControlledDrive.from_rpm(30.0), 80e3, 60.0),
                  (20.0, 60.0), 50.0, 0.1, 0.005, 50.0),
}  # fmt: skip


def sensed(truth: MeasuredSeries, tau: float, sn: float, tn: float, seed: int) -> MeasuredSeries:
    rng = np.random.default_rng(seed)
    a = np.exp(-float(truth.t_s[1] - truth.t_s[0]) / tau)

    def lag(x: np.ndarray) -> np.ndarray:
        y = np.empty_like(x)
        y[0] = x[0]
        for i in range(1, len(x)):
            y[i] = a * y[i - 1] + (1 - a) * x[i - 1]
        return y

    n = len(truth.t_s)
    return MeasuredSeries(
        t_s=truth.t_s,
        top_speed_rad_s=lag(np.asarray(truth.top_speed_rad_s)) + rng.normal(0, sn, n),
        surface_torque_nm=lag(np.asarray(truth.surface_torque_nm)) + rng.normal(0, tn, n),
        bit_speed_rad_s=truth.bit_speed_rad_s,
        source="sensed",
    )


def line(name: str, string: DrillString, series: MeasuredSeries, options: EstimateOptions) -> None:
    t0 = time.process_time()
    est = estimate(string, series, options=options)
    cpu = time.process_time() - t0
    c = est.comparisons[0]
    got, true = est.figures, c.measured
    assert got.bit is not None and true.bit is not None
    print(
        f"{name}: method={est.method} stick_fraction={got.bit.stick_fraction:.3f}/"
        f"{true.bit.stick_fraction:.3f} period_s={got.bit.period_s or float('nan'):.4g}/"
        f"{true.bit.period_s or float('nan'):.4g} oscillation_s={got.oscillation_period_s or 0:.4g}/"
        f"{true.oscillation_period_s or 0:.4g} corr={c.correlation:.4f} "
        f"rms_rad_s={c.rms_error:.4g} in_band={c.band_coverage:.3f} cpu_s={cpu:.2f}",
        flush=True,
    )


def ufrj() -> None:
    shared = Path(
        os.environ.get(
            "STICKSLIP_SHARED_DATA", Path(__file__).resolve().parents[2] / "shared" / "data"
        )
    )
    csv = shared / "ufrj-rig" / "record_0-29.5s.csv"
    if not csv.is_file():
        print(f"# ufrj: {csv} not found, skipped", flush=True)
        return
    from service.measured import parse_map, read_measured

    cols = "time=Time_Sample_175_complete:s,top_speed=Top_Speed_Sample_175_complete:rpm,bit_speed=Bit_Speed_Sample_175_complete:rpm"
    read = read_measured(str(csv), parse_map([cols]), header=None, drop_empty=False)
    w = np.asarray(read.top_speed_rad_s)[::5]
    rec = MeasuredSeries(t_s=read.t_s[::5], top_speed_rad_s=w, surface_torque_nm=0.21 * (18.3 - w),
                         bit_speed_rad_s=np.asarray(read.bit_speed_rad_s)[::5], source="ufrj")  # fmt: skip

    def rig(j: float) -> DrillString:
        return DrillString.from_lumped(
            drive_inertia_kg_m2=j, bit_inertia_kg_m2=0.003, stiffness_nm_per_rad=[3.2],
            damping_nms_per_rad=[0.046], drive_damping_nms_per_rad=0.0,
            bit=Bit(radius_m=0.01, damping_nms_per_rad=0.0), name="ufrj",
        )  # fmt: skip

    fits = {j: estimate(rig(j), rec.window(0.5, 7.5)).comparisons[0].rms_error
            for j in (1e-4, 3e-4, 1e-3, 3e-3, 1e-2)}  # fmt: skip
    best = min(fits, key=fits.__getitem__)
    print("# ufrj drive inertia fit on 0.5-7.5 s, RMS [rad/s] per J [kg m^2]: "
          + " ".join(f"{j:g}:{r:.3f}" for j, r in fits.items()) + f" -> {best:g}", flush=True)  # fmt: skip
    line("ufrj_12_27.8", rig(best), rec.window(12.0, 27.8), EstimateOptions())


def main() -> None:
    for name, (case, window, hz, tau, sn, tn) in CASES.items():
        truth = measured_from_result(simulate(case, output=OutputOptions(sample_hz=hz))).window(
            *window
        )
        for factor in (1.0, 3.0):
            series = sensed(truth, tau, factor * sn, factor * tn, seed=0)
            line(f"{name}_noise_x{factor:g}", case.string, series,
                 EstimateOptions(sensor_time_constant_s=tau))  # fmt: skip
        if name == "rig":
            kept = kalman_module.STUCK_PASSES
            try:
                for passes in (0, 1, 2, 4):
                    kalman_module.STUCK_PASSES = passes
                    line(f"rig_stuck_passes_{passes}", case.string, sensed(truth, tau, sn, tn, 0),
                         EstimateOptions(sensor_time_constant_s=tau))  # fmt: skip
            finally:
                kalman_module.STUCK_PASSES = kept
    ufrj()


if __name__ == "__main__":
    main()
