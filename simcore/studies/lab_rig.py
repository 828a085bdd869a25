"""Synthetic measurements of a two-inertia laboratory rig with known parameters.

The rig is simulated from rest under a PI speed drive, and what its sensors would log is
corrupted the way real sensors corrupt it: white noise of a given fraction of each signal's
range, then a causal second-order Butterworth low-pass (the sensor's anti-alias filter)
run over the whole record, then the window cut. The calibration's tests, its benchmarks
and its validation (docs/validation.md) fit this rig, whose true values are :data:`TRUE`.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from scipy.signal import butter, lfilter

from ..results.figures import measured_from_result
from ..results.measured import MeasuredSeries
from ..solvers.dispatch import simulate
from ..spec.case import SimulationCase
from ..spec.drillstring import Bit, DrillString
from ..spec.drive import SpeedControlledDrive
from ..spec.formation import Formation
from ..spec.options import OutputOptions

SENSOR_CUTOFF_HZ = 40.0
# the rig's parameters, named as simcore.studies.calibrate_params.FITTABLE names them
TRUE = {
    "mu_s": 0.8,
    "mu_c": 0.5,
    "stiffness": 10.0,
    "drive_inertia": 0.5,
    "bit_inertia": 0.1,
    "ki": 2.0,
}


def rig_case(
    speed_rad_s: float = 1.5, wob_n: float = 500.0, duration_s: float = 10.0
) -> SimulationCase:
    """The rig under its PI speed drive at ``speed_rad_s`` and ``wob_n``, from rest."""
    string = DrillString.from_lumped(
        drive_inertia_kg_m2=0.5,
        bit_inertia_kg_m2=0.1,
        stiffness_nm_per_rad=[10.0],
        damping_nms_per_rad=[0.05],
        drive_damping_nms_per_rad=0.1,
        bit=Bit(radius_m=0.02, damping_nms_per_rad=0.5),
        name="lab rig",
    )
    friction = Formation("rig", mu_c=0.5, mu_s=0.8, stribeck_gamma_s_per_rad=0.9)
    drive = SpeedControlledDrive(
        speed_rad_s=speed_rad_s, kp_nms_per_rad=0.8, ki_nm_per_rad=2.0, torque_limit_nm=12.0
    )
    return SimulationCase(string, friction, drive, wob_n, duration_s)


def measure(
    case: SimulationCase,
    window_s: tuple[float, float],
    *,
    noise: float = 0.01,
    sample_hz: float = 1000.0,
    surface_only: bool = False,
    seed: int = 1,
) -> MeasuredSeries:
    """What the rig's sensors log of ``case`` in ``window_s``."""
    case = replace(case, duration_s=window_s[1])
    run = simulate(case, output=OutputOptions(sample_hz=sample_hz))
    clean = measured_from_result(run)
    rng = np.random.default_rng(seed)
    b, a = butter(2, SENSOR_CUTOFF_HZ, fs=sample_hz)

    def sensor(x: np.ndarray) -> np.ndarray:
        return lfilter(b, a, x + noise * np.ptp(x) * rng.standard_normal(len(x)))

    names = ["top_speed_rad_s", "surface_torque_nm"]
    if not surface_only:
        names += ["bit_speed_rad_s", "bit_torque_nm"]
    logged = {n: sensor(getattr(clean, n)) for n in names}
    return MeasuredSeries(t_s=clean.t_s, source="synthetic rig", **logged).window(*window_s)
